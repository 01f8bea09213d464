//! `swingarm compile FILE --lang c -o DIR`: the header and source file written into the
//! folder (created when missing) as `generated/c/` holds them for the same description
//! (the banner's command aside); `-o` naming a file, or missing, is refused.

#![allow(clippy::panic, reason = "a test fails by panicking")]

mod common;

use std::fs;
use std::path::Path;

use common::{stderr, swingarm};

/// The text after the banner (its first comment, which names the command).
fn body(text: &str) -> &str {
    text.find(" */\n").map_or(text, |k| &text[k..])
}

#[test]
fn the_c_files_are_written_into_the_folder() {
    let dir = std::env::temp_dir().join(format!("swingarm-compile-c-{}", std::process::id()));
    let _ = fs::remove_dir_all(&dir);
    let out = dir.join("made"); // missing: the command creates it
    let shown = out.display().to_string();
    let output = swingarm(&[
        "compile",
        "robots/planar3r.toml",
        "--lang",
        "c",
        "-o",
        &shown,
    ]);
    assert!(output.status.success(), "{}", stderr(&output));
    let checked_in = Path::new(env!("CARGO_MANIFEST_DIR")).join("../generated/c");
    for name in ["planar3r.h", "planar3r.c"] {
        let made = fs::read_to_string(out.join(name)).unwrap_or_default();
        let expected = fs::read_to_string(checked_in.join(name)).unwrap_or_default();
        assert!(!expected.is_empty(), "generated/c/{name}");
        assert_eq!(body(&made), body(&expected), "{name}");
        assert!(
            made.contains(&format!("--lang c -o {shown}`.")),
            "{name}: the banner"
        );
        assert!(stderr(&output).contains(&format!("wrote {}", out.join(name).display())));
    }
    let _ = fs::remove_dir_all(&dir);
}

#[test]
fn a_file_or_no_folder_is_refused() {
    let output = swingarm(&[
        "compile",
        "robots/planar3r.toml",
        "--lang",
        "c",
        "-o",
        "robots/planar3r.toml",
    ]);
    assert_eq!(output.status.code(), Some(1), "{}", stderr(&output));
    assert!(
        stderr(&output).contains("not a folder"),
        "{}",
        stderr(&output)
    );
    let output = swingarm(&["compile", "robots/planar3r.toml", "--lang", "c"]);
    assert_eq!(output.status.code(), Some(2), "{}", stderr(&output));
    assert!(stderr(&output).contains("--output"), "{}", stderr(&output));
}
