//! The checked-in files are what the compiler emits now.

#![allow(clippy::panic, reason = "a test fails by panicking")]

use std::path::Path;

/// (description, checked-in file), both relative to the workspace root.
const BUNDLED: [(&str, &str); 5] = [
    ("robots/planar3r.toml", "generated/src/planar3r.rs"),
    ("robots/k1207i.toml", "generated/src/k1207i.rs"),
    ("robots/panda.toml", "generated/src/panda.rs"),
    ("robots/ur5.toml", "generated/src/ur5.rs"),
    ("robots/xarm7.toml", "generated/src/xarm7.rs"),
];

#[test]
fn checked_in_code_is_fresh() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    let mut stale = Vec::new();
    for (description, file) in BUNDLED {
        let command = format!("cargo swingarm compile {description} -o {file}");
        let model = match swingarm_codegen::load(&root.join(description)) {
            Ok(described) => described.model,
            Err(errors) => panic!("{description} must load:\n{errors}"),
        };
        let expected = swingarm_codegen::emit::source_file(&model, description, &command);
        let actual = std::fs::read_to_string(root.join(file)).unwrap_or_default();
        if actual != expected {
            stale.push(command);
        }
    }
    assert!(
        stale.is_empty(),
        "generated code is stale; regenerate it from the workspace root with:\n{}",
        stale.join("\n")
    );
}
