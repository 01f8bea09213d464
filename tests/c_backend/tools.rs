//! The system's C and C++ compilers, found once: `cc` (or `$CC`), `clang` where present,
//! `c++` (or `$CXX`, or `g++`). A missing C compiler skips the test with one line, unless
//! `SWINGARM_CI` is set (`.ci/run` installs gcc and g++), when it fails.

use std::path::Path;
use std::process::{Command, Stdio};

/// The flags generated C is held to: ISO C99, every warning an error, and no
/// contraction of products into fused multiply-adds (gcc's default in ISO mode; clang
/// contracts within an expression unless told not to), so that C rounds as Rust does.
pub const STRICT: [&str; 6] = [
    "-std=c99",
    "-ffp-contract=off",
    "-Wall",
    "-Wextra",
    "-Wpedantic",
    "-Werror",
];

/// The flags a header is held to under C++.
pub const STRICT_CXX: [&str; 7] = [
    "-x",
    "c++",
    "-std=c++11",
    "-Wall",
    "-Wextra",
    "-Wpedantic",
    "-Werror",
];

/// Whether `program --version` runs.
fn runs(program: &str) -> bool {
    Command::new(program)
        .arg("--version")
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .status()
        .is_ok_and(|s| s.success())
}

/// The compilers present.
pub struct Tools {
    /// C compilers: `cc` (or `$CC`) first, `clang` after it where present.
    pub c: Vec<String>,
    /// A C++ compiler, if any.
    pub cxx: Option<String>,
}

/// The compilers, or `None` after saying what is skipped (a failure under `SWINGARM_CI`).
pub fn tools(what: &str) -> Option<Tools> {
    let cc = std::env::var("CC").unwrap_or_else(|_| "cc".to_string());
    if !runs(&cc) {
        if std::env::var_os("SWINGARM_CI").is_some() {
            panic!("SWINGARM_CI is set but there is no C compiler (`{cc}`) for {what}");
        }
        eprintln!("skipped {what}: no C compiler (`{cc}`)");
        return None;
    }
    let mut c = vec![cc];
    if runs("clang") && !c.iter().any(|p| p == "clang") {
        c.push("clang".to_string());
    }
    let cxx = [
        std::env::var("CXX").ok(),
        Some("c++".into()),
        Some("g++".into()),
    ]
    .into_iter()
    .flatten()
    .find(|p| runs(p));
    if cxx.is_none() && std::env::var_os("SWINGARM_CI").is_some() {
        panic!("SWINGARM_CI is set but there is no C++ compiler for {what}");
    }
    Some(Tools { c, cxx })
}

/// Runs `program args…` in `dir`; its standard error on failure.
pub fn run(dir: &Path, program: &str, args: &[&str]) -> Result<(), String> {
    let output = Command::new(program)
        .args(args)
        .current_dir(dir)
        .output()
        .map_err(|e| format!("{program}: {e}"))?;
    if output.status.success() {
        Ok(())
    } else {
        Err(format!(
            "`{program} {}` failed:\n{}{}",
            args.join(" "),
            String::from_utf8_lossy(&output.stdout),
            String::from_utf8_lossy(&output.stderr)
        ))
    }
}
