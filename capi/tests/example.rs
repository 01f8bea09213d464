//! `examples/c/fig5.c` builds with the system C compiler against the static library and
//! the header (`-std=c99 -Wall -Wextra -Wpedantic -Werror`), runs Fig. 5's scenario and
//! ends with the hand error of the Rust scenario `planar-fig5` (`Scenario::run` on the
//! generated planar arm). A C++ compiler accepts the header. Without a C compiler the
//! test says what it skipped; under `SWINGARM_CI` (`.ci/run` installs gcc) it fails.

#![allow(clippy::panic, reason = "a test fails by panicking")]

use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};

use swingarm::control::scenario::{PLANAR_FIG5, lock_ranges};
use swingarm_generated::Planar3R;

fn runs(program: &str) -> bool {
    Command::new(program)
        .arg("--version")
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .status()
        .is_ok_and(|s| s.success())
}

/// The C compiler, or `None` after saying what is skipped.
fn cc(what: &str) -> Option<String> {
    let cc = std::env::var("CC").unwrap_or_else(|_| "cc".to_string());
    if runs(&cc) {
        return Some(cc);
    }
    if std::env::var_os("SWINGARM_CI").is_some() {
        panic!("SWINGARM_CI is set but there is no C compiler (`{cc}`) for {what}");
    }
    eprintln!("skipped {what}: no C compiler (`{cc}`)");
    None
}

/// The workspace root.
fn root() -> PathBuf {
    let manifest = Path::new(env!("CARGO_MANIFEST_DIR"));
    manifest.parent().unwrap_or(manifest).to_path_buf()
}

/// The static library, built now: `cargo test` links the tests against the rlib and
/// leaves the staticlib unbuilt, so this builds it with the cargo that runs the tests,
/// into a target folder of its own (the test run holds the lock on its own).
fn library() -> PathBuf {
    let target = Path::new(env!("CARGO_TARGET_TMPDIR")).join("capi-target");
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".to_string());
    let manifest = root().join("Cargo.toml");
    let status = Command::new(&cargo)
        .args([
            "build",
            "--quiet",
            "--offline",
            "-p",
            "swingarm-capi",
            "--lib",
        ])
        .arg("--manifest-path")
        .arg(&manifest)
        .arg("--target-dir")
        .arg(&target)
        .status()
        .unwrap_or_else(|e| panic!("{cargo}: {e}"));
    assert!(status.success(), "`cargo build -p swingarm-capi` failed");
    let lib = target.join("debug").join("libswingarm_capi.a");
    assert!(lib.is_file(), "{} was not built", lib.display());
    lib
}

fn run(program: &str, args: &[&str], dir: &Path) -> String {
    let output = Command::new(program)
        .args(args)
        .current_dir(dir)
        .output()
        .unwrap_or_else(|e| panic!("{program}: {e}"));
    let text = String::from_utf8_lossy(&output.stdout).to_string();
    assert!(
        output.status.success(),
        "`{program} {}` failed:\n{text}{}",
        args.join(" "),
        String::from_utf8_lossy(&output.stderr)
    );
    text
}

#[test]
fn the_c_example_runs_fig_5_to_the_rust_scenarios_hand_error() {
    let Some(cc) = cc("the C example of the C interface") else {
        return;
    };
    let root = root();
    let out = Path::new(env!("CARGO_TARGET_TMPDIR")).join("capi-example");
    std::fs::create_dir_all(&out).unwrap_or_else(|e| panic!("{e}"));
    let (lib, exe) = (library(), out.join("fig5"));
    let include = format!("-I{}", root.join("capi/include").display());
    let source = root.join("examples/c/fig5.c");
    let mut args = vec![
        "-std=c99",
        "-Wall",
        "-Wextra",
        "-Wpedantic",
        "-Werror",
        &include,
    ];
    let (source, lib, exe_arg) = (
        source.display().to_string(),
        lib.display().to_string(),
        exe.display().to_string(),
    );
    args.extend([
        source.as_str(),
        lib.as_str(),
        "-lpthread",
        "-ldl",
        "-lm",
        "-o",
        exe_arg.as_str(),
    ]);
    run(&cc, &args, &out);
    let printed = run(&exe_arg, &[], &out);
    let c_error: f64 = printed
        .lines()
        .find_map(|l| l.strip_prefix("final hand error: "))
        .and_then(|l| l.trim_end_matches(" m").parse().ok())
        .unwrap_or_else(|| panic!("no final hand error in:\n{printed}"));
    let timeline = PLANAR_FIG5
        .run(&Planar3R, lock_ranges(&Planar3R), 0.1)
        .unwrap_or_else(|e| panic!("the Rust scenario: {e}"));
    let rust_error = timeline.hand_error;
    assert!(
        (c_error - rust_error).abs() <= 1e-12 * rust_error.abs().max(c_error.abs()),
        "C {c_error:e} m, Rust {rust_error:e} m"
    );
    // Fig. 5's task is done: the hand is at the target.
    assert!(rust_error < 1e-6, "{rust_error:e} m");
    for event in [
        "event 1, joint 1",
        "event 2, joint 1",
        "event 3, joint 1",
        "event 4, joint 1",
        "event 5",
    ] {
        assert!(printed.contains(event), "{event} in:\n{printed}");
    }
}

#[test]
fn the_header_compiles_as_c_and_as_cxx() {
    let Some(cc) = cc("the C interface's header") else {
        return;
    };
    let out = Path::new(env!("CARGO_TARGET_TMPDIR")).join("capi-header");
    std::fs::create_dir_all(&out).unwrap_or_else(|e| panic!("{e}"));
    let include = format!("-I{}", root().join("capi/include").display());
    let text = "#include \"swingarm.h\"\n#include \"swingarm.h\"\nint main(void) { return SWINGARM_OK; }\n";
    std::fs::write(out.join("header.c"), text).unwrap_or_else(|e| panic!("{e}"));
    std::fs::write(out.join("header.cpp"), text.replace("(void)", "()"))
        .unwrap_or_else(|e| panic!("{e}"));
    let strict = ["-Wall", "-Wextra", "-Wpedantic", "-Werror", "-fsyntax-only"];
    let mut args = vec!["-std=c99", &include];
    args.extend(strict);
    args.push("header.c");
    run(&cc, &args, &out);
    let cxx = ["c++", "g++"].into_iter().find(|p| runs(p));
    match cxx {
        Some(cxx) => {
            let mut args = vec!["-std=c++11", &include];
            args.extend(strict);
            args.push("header.cpp");
            run(cxx, &args, &out);
        }
        None if std::env::var_os("SWINGARM_CI").is_some() => {
            panic!("SWINGARM_CI is set but there is no C++ compiler")
        }
        None => eprintln!("skipped the C interface's header under C++: no C++ compiler"),
    }
}
