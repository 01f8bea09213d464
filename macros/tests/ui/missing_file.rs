// The path is relative to the crate's Cargo.toml; there is no such file.
swingarm::robot!(pub struct K1207i = "robots/no_such_arm.toml");

fn main() {
    let _ = K1207i;
}
