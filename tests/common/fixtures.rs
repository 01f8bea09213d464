//! The compiled fixture set: a handful of random arms from fixed seeds, their
//! descriptions in `tests/fixtures/random_arm_K.toml` and the code the compiler emits for
//! them in `tests/fixtures/random_arm_K.rs`, both checked in.

use super::Sampler;
use super::random_arm::ArmSpec;

/// `(seed, joints)` of each fixture; fixture `K` is entry `K − 1`.
pub const FIXTURES: [(u64, usize); 4] = [(11, 2), (23, 3), (37, 4), (41, 5)];

/// The environment variable that makes the freshness test rewrite the fixtures.
pub const UPDATE: &str = "SWINGARM_UPDATE_FIXTURES";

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
    let command = format!("{UPDATE}=1 cargo test --test fixtures_fresh");
    let rust = swingarm_codegen::emit::source_file(&spec.model(&name), &toml_path, &command);
    Fixture {
        toml: spec.toml(&name),
        name,
        toml_path,
        rust_path,
        rust,
    }
}
