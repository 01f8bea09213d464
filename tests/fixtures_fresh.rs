//! The compiled fixture set (`tests/fixtures/`) is what the random-arm generator and the
//! compiler make now: a stale file is rewritten and the test fails naming it
//! (`swingarm_codegen::fresh`, as for `generated/`), so that the next run passes.

#![allow(clippy::panic, reason = "a test fails by panicking")]

mod common;

use std::path::Path;

use common::fixtures::{COMMAND, FIXTURES, fixture};

#[test]
fn the_compiled_fixtures_are_fresh() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let fixtures: Vec<_> = (FIXTURES.iter().enumerate())
        .map(|(k, &seeded)| fixture(k + 1, seeded))
        .collect();
    let files = fixtures.iter().flat_map(|f| {
        [(&f.toml_path, &f.toml), (&f.rust_path, &f.rust)]
            .map(|(path, text)| (root.join(path), text.as_str()))
    });
    let files: Vec<_> = files.collect();
    let fresh = swingarm_codegen::fresh::ensure_all(
        files
            .iter()
            .map(|(path, text)| (path.as_path(), *text, COMMAND)),
    );
    if let Err(stale) = fresh {
        panic!("{stale}");
    }
}
