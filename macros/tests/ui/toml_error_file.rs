// trybuild compiles this file in a crate of its own, under
// `<target dir>/tests/trybuild/swingarm-macros/`, and `robot!` resolves the path relative
// to that crate's Cargo.toml; so this path assumes the workspace's default `target/`.
swingarm::robot!(pub struct Arm = "../../../../macros/tests/ui/fixtures/negative_mass.toml");

fn main() {
    let _ = Arm;
}
