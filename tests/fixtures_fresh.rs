//! The compiled fixture set (`tests/fixtures/`) is what the random-arm generator and the
//! compiler make now; with `SWINGARM_UPDATE_FIXTURES=1` the test rewrites it instead.

#![allow(clippy::panic, reason = "a test fails by panicking")]

mod common;

use std::path::Path;

use common::fixtures::{FIXTURES, UPDATE, fixture};

#[test]
fn the_compiled_fixtures_are_fresh() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let update = std::env::var_os(UPDATE).is_some();
    let mut stale = Vec::new();
    for (k, &seeded) in FIXTURES.iter().enumerate() {
        let f = fixture(k + 1, seeded);
        for (path, expected) in [(&f.toml_path, &f.toml), (&f.rust_path, &f.rust)] {
            let path = root.join(path);
            if std::fs::read_to_string(&path).unwrap_or_default() == *expected {
                continue;
            }
            if update {
                std::fs::write(&path, expected)
                    .unwrap_or_else(|e| panic!("{}: {e}", path.display()));
            } else {
                stale.push(path.display().to_string());
            }
        }
    }
    assert!(
        stale.is_empty(),
        "the compiled fixtures are stale:\n{}\nregenerate them with `{UPDATE}=1 cargo test --test fixtures_fresh`",
        stale.join("\n")
    );
}
