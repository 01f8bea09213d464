//! The user's files are never lost, command by command: an output that is an input (by
//! its own path, a symbolic or hard link, the URDF a TOML pointer names) is refused
//! before anything is computed, naming both; a report never writes two arms into one
//! folder nor into a folder holding an input; a write cut short leaves the old file; and
//! no code writes a file except through `files`.

#![allow(clippy::panic, reason = "a test fails by panicking")]

mod common;

use std::fs;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

use common::{stderr, swingarm};

/// A fresh folder holding copies of the bundled planar arm and the Panda pointer and
/// URDF; removed when dropped.
struct Scratch(PathBuf);

impl Scratch {
    fn new(name: &str) -> Scratch {
        let dir =
            std::env::temp_dir().join(format!("swingarm-files-{name}-{}", std::process::id()));
        let _ = fs::remove_dir_all(&dir);
        let robots = Path::new(env!("CARGO_MANIFEST_DIR")).join("../robots");
        let copied = fs::create_dir_all(&dir).and_then(|()| {
            for file in ["planar3r.toml", "panda.toml", "panda.urdf"] {
                fs::copy(robots.join(file), dir.join(file))?;
            }
            Ok(())
        });
        assert!(copied.is_ok(), "{copied:?}");
        Scratch(dir)
    }

    fn path(&self, name: &str) -> String {
        self.0.join(name).display().to_string()
    }

    fn read(&self, name: &str) -> Vec<u8> {
        fs::read(self.0.join(name)).unwrap_or_default()
    }
}

impl Drop for Scratch {
    fn drop(&mut self) {
        let _ = fs::remove_dir_all(&self.0);
    }
}

/// Asserts the run was refused with exit status 1, naming `names`, without a panic.
fn refused(output: &Output, names: &[&str]) {
    let message = stderr(output);
    assert_eq!(output.status.code(), Some(1), "{message}");
    for name in names {
        assert!(message.contains(name), "{name} missing in:\n{message}");
    }
    assert!(!message.contains("panicked"), "{message}");
}

/// The planar arm's start for `plan` and `trace`.
const START: &str = "-1.2,0.4,0.3";

#[test]
fn output_same_as_input_every_command() {
    let dir = Scratch::new("every");
    let arm = dir.path("planar3r.toml");
    let before = dir.read("planar3r.toml");
    let runs: Vec<Vec<&str>> = vec![
        vec!["table", &arm, "-o", &arm],
        vec!["compile", &arm, "-o", &arm],
        vec!["workspace", &arm, "--svg", &arm],
        vec![
            "plan", &arm, "--failed", "1", "--start", START, "--target", "-2.5,0", "--svg", &arm,
        ],
        vec![
            "trace", &arm, "--failed", "1", "--mode", "locked", "--start", START, "--to", "1,1",
            "--svg", &arm,
        ],
        vec![
            "release", &arm, "--joint", "1", "--q", "0,0,0", "--csv", &arm,
        ],
        vec![
            "release", &arm, "--joint", "1", "--q", "0,0,0", "--svg", &arm,
        ],
    ];
    for args in &runs {
        let output = swingarm(args);
        refused(&output, &["is the same file as the input", &arm]);
        assert_eq!(
            dir.read("planar3r.toml"),
            before,
            "{args:?} touched the input"
        );
    }
}

#[cfg(unix)]
#[test]
fn output_same_as_input_through_links_and_pointers() {
    use std::os::unix::fs::symlink;
    let dir = Scratch::new("links");
    let arm = dir.path("planar3r.toml");
    let before = dir.read("planar3r.toml");
    let (soft, hard, dangling) = (
        dir.path("soft.rs"),
        dir.path("hard.rs"),
        dir.path("dangling.rs"),
    );
    assert!(symlink(&arm, &soft).is_ok() && fs::hard_link(&arm, &hard).is_ok());
    assert!(symlink("made.rs", &dangling).is_ok());
    for out in [&soft, &hard] {
        refused(&swingarm(&["compile", &arm, "-o", out]), &[out, &arm]);
    }
    assert_eq!(dir.read("planar3r.toml"), before);
    // The URDF a pointer names is an input too.
    let (pointer, urdf) = (dir.path("panda.toml"), dir.path("panda.urdf"));
    let urdf_before = dir.read("panda.urdf");
    refused(&swingarm(&["compile", &pointer, "-o", &urdf]), &[&urdf]);
    assert_eq!(dir.read("panda.urdf"), urdf_before);
    // A dangling link is written through: the file it names is made, the link stays.
    let output = swingarm(&["compile", &arm, "-o", &dangling]);
    assert!(output.status.success(), "{}", stderr(&output));
    assert!(dir.read("made.rs").starts_with(b"// @generated"));
    // Two outputs of one run that are one file.
    let svg = dir.path("run.svg");
    let output = swingarm(&[
        "release", &arm, "--joint", "1", "--q", "0,0,0", "--svg", &svg, "--csv", &svg,
    ]);
    refused(&output, &["are the same file"]);
    assert!(
        !Path::new(&svg).exists(),
        "nothing is written when a run is refused"
    );
}

#[test]
fn output_same_as_input_report_folders() {
    let dir = Scratch::new("report");
    let arm = dir.path("planar3r.toml");
    let shouting = dir.path("shouting.toml");
    let text =
        String::from_utf8_lossy(&dir.read("planar3r.toml")).replace("\"Planar3R\"", "\"PLANAR3R\"");
    assert!(fs::write(&shouting, text).is_ok());
    let out = dir.path("out");
    refused(
        &swingarm(&["report", &arm, &shouting, "-o", &out]),
        &[&arm, &shouting, "PLANAR3R"],
    );
    refused(
        &swingarm(&["report", &arm, &arm, "-o", &out]),
        &[&arm, "both name an arm"],
    );
    assert!(!Path::new(&out).exists(), "a refused report writes nothing");
    let here = dir.0.display().to_string();
    refused(
        &swingarm(&["report", &arm, "-o", &here]),
        &["contains the input", &arm],
    );
}

#[cfg(unix)]
#[test]
fn atomic_write_cut_short_leaves_the_old_file() {
    let dir = Scratch::new("cut");
    let out = dir.path("out.rs");
    assert!(fs::write(&out, "the user's file").is_ok());
    // A file-size limit of 1 KiB, its signal ignored, makes the write fail part-way.
    let script = "ulimit -f 1; trap '' XFSZ; exec \"$0\" compile \"$1\" -o \"$2\"";
    let output = Command::new("sh")
        .args([
            "-c",
            script,
            env!("CARGO_BIN_EXE_swingarm"),
            &dir.path("planar3r.toml"),
            &out,
        ])
        .output();
    let Ok(output) = output else {
        panic!("cannot run sh: {output:?}");
    };
    refused(&output, &["cannot write", &out]);
    assert_eq!(dir.read("out.rs"), b"the user's file");
    let left: Vec<String> = fs::read_dir(&dir.0)
        .map(|entries| {
            entries
                .filter_map(Result::ok)
                .map(|e| e.file_name().to_string_lossy().into_owned())
                .collect()
        })
        .unwrap_or_default();
    assert!(
        left.iter().all(|name| !name.contains("swingarm-tmp")),
        "{left:?}"
    );
}

#[test]
fn atomic_write_is_the_only_writer() {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let mut offenders = Vec::new();
    let mut folders = vec![src.clone()];
    while let Some(folder) = folders.pop() {
        for entry in fs::read_dir(&folder)
            .into_iter()
            .flatten()
            .filter_map(Result::ok)
        {
            let path = entry.path();
            if path.is_dir() {
                folders.push(path);
                continue;
            }
            if path.starts_with(src.join("files")) {
                continue;
            }
            let text = fs::read_to_string(&path).unwrap_or_default();
            for writer in [
                "fs::write",
                "File::create",
                "OpenOptions",
                "create_dir",
                "println!",
                "print!(",
            ] {
                if text.contains(writer) {
                    offenders.push(format!("{}: {writer}", path.display()));
                }
            }
        }
    }
    assert!(
        offenders.is_empty(),
        "files written or results printed outside `files` and `main`: {offenders:?}"
    );
}
