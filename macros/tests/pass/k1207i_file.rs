//! The file form on the bundled K-1207i (Sec. 6.2), from its TOML and from its URDF,
//! named by identifiers of their own: `name()` and the formulas say those names, not the
//! file's (`K1207i`, `k1207i`).
//!
//! trybuild compiles this file in a crate of its own, under
//! `<target dir>/tests/trybuild/swingarm-macros/`, and `robot!` resolves the path relative
//! to that crate's Cargo.toml; so this path assumes the workspace's default `target/`.

use swingarm::Arm;

swingarm::robot!(pub struct Kinematic = "../../../../robots/k1207i.toml");
swingarm::robot!(pub struct FromUrdf = "../../../../robots/k1207i.urdf");

fn main() {
    assert_eq!(Kinematic.name(), "Kinematic");
    assert!(Kinematic::formulas().starts_with("Kinematic: swing angles"));
    assert_eq!(FromUrdf.name(), "FromUrdf");
    assert!(FromUrdf::formulas().starts_with("FromUrdf: swing angles"));
}
