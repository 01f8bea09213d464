//! The checked-in files are what the compiler emits now — the Rust of `generated/src/`
//! and the C of `generated/c/` — a stale one is rewritten and the test fails naming it
//! (`swingarm_codegen::fresh`), so that the next run passes.

#![allow(clippy::panic, reason = "a test fails by panicking")]

use std::path::{Path, PathBuf};

/// (description, checked-in file), both relative to the workspace root.
const BUNDLED: [(&str, &str); 5] = [
    ("robots/planar3r.toml", "generated/src/planar3r.rs"),
    ("robots/k1207i.toml", "generated/src/k1207i.rs"),
    ("robots/panda.toml", "generated/src/panda.rs"),
    ("robots/ur5.toml", "generated/src/ur5.rs"),
    ("robots/xarm7.toml", "generated/src/xarm7.rs"),
];

/// Where the C of every bundled robot is, relative to the workspace root.
const C_FOLDER: &str = "generated/c";

#[test]
fn checked_in_code_is_fresh() {
    let manifest = Path::new(env!("CARGO_MANIFEST_DIR"));
    let root = manifest.parent().unwrap_or(manifest);
    let files: Vec<(PathBuf, String, String)> = BUNDLED
        .iter()
        .map(|(description, file)| {
            let command = format!("cargo swingarm compile {description} -o {file}");
            let model = match swingarm_codegen::load(&root.join(description)) {
                Ok(described) => described.model,
                Err(errors) => panic!("{description} must load:\n{errors}"),
            };
            match swingarm_codegen::source_file(&model, description, &command) {
                Ok(text) => (root.join(file), text, command),
                Err(error) => panic!("{description} must compile:\n{error}"),
            }
        })
        .collect();
    let mut files = files;
    for (description, _) in BUNDLED {
        let command = format!("cargo swingarm compile {description} --lang c -o {C_FOLDER}");
        let model = match swingarm_codegen::load(&root.join(description)) {
            Ok(described) => described.model,
            Err(errors) => panic!("{description} must load:\n{errors}"),
        };
        let c = match swingarm_codegen::c_files(&model, description, &command) {
            Ok(c) => c,
            Err(error) => panic!("{description} must compile to C:\n{error}"),
        };
        let folder = root.join(C_FOLDER);
        let (header, source) = (folder.join(c.header_name()), folder.join(c.source_name()));
        files.push((header, c.header, command.clone()));
        files.push((source, c.source, command));
    }
    let fresh = swingarm_codegen::fresh::ensure_all(
        files
            .iter()
            .map(|(p, t, c)| (p.as_path(), t.as_str(), c.as_str())),
    );
    if let Err(stale) = fresh {
        panic!("{stale}");
    }
}
