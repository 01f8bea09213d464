//! Snapshots of formatted compiler output, one fixture per case as logos keeps them:
//! each description in `tests/emit/` and the code emitted for it, and what a failed
//! expansion emits (its errors, then the stub of the arm).

#![allow(clippy::panic, reason = "a test fails by panicking")]

use std::path::{Path, PathBuf};

use proc_macro2::TokenStream;

fn fixture(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/emit")
        .join(name)
}

/// The source file the compiler writes for `tests/emit/CASE.toml`.
fn emitted(case: &str) -> String {
    let path = fixture(&format!("{case}.toml"));
    let model = match swingarm_codegen::load(&path) {
        Ok(described) => described.model,
        Err(errors) => panic!("{errors}"),
    };
    let source = format!("{case}.toml");
    let command = format!("cargo swingarm compile {source}");
    swingarm_codegen::source_file(&model, &source, &command).unwrap_or_else(|e| panic!("{e}"))
}

/// One test and one snapshot per description.
macro_rules! cases {
    ($($case:ident),* $(,)?) => {$(
        #[test]
        fn $case() {
            insta::assert_snapshot!(stringify!($case), emitted(stringify!($case)));
        }
    )*};
}

cases!(pendulum, axis_aligned);

/// `tests/emit/broken.tokens` expanded: its errors, then the stub of the arm.
#[test]
fn broken() {
    let text = std::fs::read_to_string(fixture("broken.tokens")).unwrap_or_else(|e| panic!("{e}"));
    let input: TokenStream = text.parse().unwrap_or_else(|e| panic!("{e}"));
    let expanded = swingarm_codegen::robot_macro(input);
    let file = syn::parse2::<syn::File>(expanded).map(|f| prettyplease::unparse(&f));
    insta::assert_snapshot!(
        "broken",
        file.unwrap_or_else(|e| format!("not a file: {e}"))
    );
}
