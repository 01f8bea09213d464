//! The compiled fixture set: a handful of random arms from fixed seeds, their
//! descriptions in `tests/fixtures/random_arm_K.toml` and the code the compiler emits for
//! them in `tests/fixtures/random_arm_K.rs`, both checked in.

use super::Sampler;
use super::random_arm::ArmSpec;

/// `(seed, joints)` of each fixture; fixture `K` is entry `K − 1`.
pub const FIXTURES: [(u64, usize); 4] = [(11, 2), (23, 3), (37, 4), (41, 5)];

/// The command that rewrites the fixtures (the freshness test does, when they are stale).
pub const COMMAND: &str = "cargo test --test fixtures_fresh";

/// One fixture: its type name, files (relative to the workspace root) and contents.
pub struct Fixture {
    /// The generated type's name, `RandomArmK`.
    pub name: String,
    /// The description's path.
    pub toml_path: String,
    /// The generated code's path.
    pub rust_path: String,
    /// The description.
    pub toml: String,
    /// The code the compiler emits for it now.
    pub rust: String,
}

/// Fixture `number` (from 1) as the compiler makes it now.
pub fn fixture(number: usize, (seed, joints): (u64, usize)) -> Fixture {
    let name = format!("RandomArm{number}");
    let spec = ArmSpec::sampled(&mut Sampler::new(seed), joints);
    let toml_path = format!("tests/fixtures/random_arm_{number}.toml");
    let rust_path = format!("tests/fixtures/random_arm_{number}.rs");
    let rust = swingarm_codegen::source_file(&spec.model(&name), &toml_path, COMMAND)
        .unwrap_or_else(|e| e.to_string());
    Fixture {
        toml: spec.toml(&name),
        name,
        toml_path,
        rust_path,
        rust,
    }
}
