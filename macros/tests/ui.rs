//! The `robot!` macro through the compiler: each file under `tests/ui/` holds one mistake
//! and the diagnostics it must give (`.stderr`; regenerate with `TRYBUILD=overwrite cargo
//! test -p swingarm-macros --test ui`, then read them); each under `tests/pass/` must
//! compile.

#[test]
fn ui() {
    let cases = trybuild::TestCases::new();
    cases.compile_fail("tests/ui/*.rs");
    cases.pass("tests/pass/*.rs");
}
