//! Standard output as Unix tools treat it: a reader that goes away (`swingarm ranges … |
//! head`) ends the run quietly with status 0; a write that fails (`> /dev/full`) is an
//! error message and status 1; help and version go to stdout the same way.

#![allow(clippy::panic, reason = "a test fails by panicking")]

use std::fs::OpenOptions;
use std::io::Read;
use std::process::{Command, Stdio};

fn swingarm() -> Command {
    let mut command = Command::new(env!("CARGO_BIN_EXE_swingarm"));
    command.current_dir(concat!(env!("CARGO_MANIFEST_DIR"), "/.."));
    command
}

#[test]
fn closed_pipe_ends_quietly() {
    for args in [
        // 150 KB, more than a pipe holds: the write meets the closed pipe.
        &["compile", "robots/k1207i.toml"][..],
        &["ranges", "robots/planar3r.toml"][..],
        &["--help"][..],
    ] {
        let child = swingarm()
            .args(args)
            .stdout(Stdio::piped())
            .stderr(Stdio::piped())
            .spawn();
        let Ok(mut child) = child else {
            panic!("cannot run swingarm: {child:?}");
        };
        // Read one byte, then close the pipe, as `head -c 1` does.
        let mut byte = [0u8; 1];
        if let Some(mut stdout) = child.stdout.take() {
            assert!(stdout.read_exact(&mut byte).is_ok());
        }
        let output = child.wait_with_output();
        let Ok(output) = output else {
            panic!("{output:?}");
        };
        let stderr = String::from_utf8_lossy(&output.stderr);
        assert_eq!(output.status.code(), Some(0), "{args:?}: {stderr}");
        assert!(stderr.is_empty(), "{args:?} said: {stderr}");
    }
}

#[cfg(unix)]
#[test]
fn failed_write_is_an_error() {
    for args in [
        &["eval", "robots/planar3r.toml", "--q", "0,0,0"][..],
        &["--version"][..],
    ] {
        let full = OpenOptions::new().write(true).open("/dev/full");
        let Ok(full) = full else {
            return;
        };
        let output = swingarm().args(args).stdout(full).output();
        let Ok(output) = output else {
            panic!("{output:?}");
        };
        let stderr = String::from_utf8_lossy(&output.stderr);
        assert_eq!(output.status.code(), Some(1), "{args:?}: {stderr}");
        assert!(
            stderr.starts_with("error: cannot write to standard output:")
                && !stderr.contains("panicked"),
            "{stderr}"
        );
    }
}
