//! The file form on the bundled K-1207i (Sec. 6.2), named by a different identifier.
//!
//! trybuild compiles this file in a crate of its own, under
//! `<target dir>/tests/trybuild/swingarm-macros/`, and `robot!` resolves the path relative
//! to that crate's Cargo.toml; so this path assumes the workspace's default `target/`.

swingarm::robot!(pub struct Kinematic = "../../../../robots/k1207i.toml");

fn main() {
    let _ = Kinematic;
}
