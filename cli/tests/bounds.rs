//! Bounded work and honest messages: every number that sizes work is refused beyond its
//! documented bound, naming the argument; numbers that used to reach the arithmetic and
//! come back as a misleading "W is not symmetric positive definite" are refused at the
//! command line with the real problem; table files are regular files of at most 1 MiB,
//! so a pipe or a device never blocks or floods `lookup`.

#![allow(clippy::panic, reason = "a test fails by panicking")]

mod common;

use common::{stderr, swingarm};

/// `trace` on the planar arm with `extra` arguments, each replacing the same flag.
fn trace(extra: &[&str]) -> Vec<String> {
    let mut args = [
        "trace",
        "robots/planar3r.toml",
        "--failed",
        "1",
        "--mode",
        "free",
        "--start",
        common::SEC_6_1_3_START,
        "--to",
        "-0.75,0",
    ]
    .map(str::to_owned)
    .to_vec();
    let mut extra = extra.iter();
    while let Some(flag) = extra.next() {
        let value = extra.next().map(|v| (*v).to_owned());
        match (args.iter().position(|a| a == flag), value) {
            (Some(k), Some(value)) => args[k + 1] = value,
            (_, value) => args.extend(std::iter::once((*flag).to_owned()).chain(value)),
        }
    }
    args
}

/// Asserts a usage error (status 2) whose message has every one of `parts`.
fn refused(args: &[String], parts: &[&str]) {
    let output = swingarm(&args.iter().map(String::as_str).collect::<Vec<_>>());
    let message = stderr(&output);
    assert_eq!(output.status.code(), Some(2), "{args:?}: {message}");
    for part in parts {
        assert!(
            message.contains(part),
            "{args:?}: {part:?} missing in:\n{message}"
        );
    }
    assert!(
        !message.contains("panicked") && !message.contains("positive definite"),
        "{message}"
    );
}

#[test]
fn bounded_work_every_sizing_number() {
    let cases: Vec<(Vec<String>, &[&str])> = vec![
        (
            trace(&["--dynamics", "--durations", "1e5"]),
            &["'--durations", "0.1 to 600 s"],
        ),
        (
            trace(&["--dynamics", "--durations", &vec!["1"; 17].join(",")]),
            &["'--durations", "at most 16"],
        ),
        (trace(&["--duration", "1e5"]), &["'--duration", "600"]),
        (trace(&["--steps", "100001"]), &["'--steps", "100000"]),
        (
            [
                "release",
                "robots/planar3r.toml",
                "--joint",
                "1",
                "--q",
                "0,0,0",
                "--duration",
                "1e9",
            ]
            .map(str::to_owned)
            .to_vec(),
            &["'--duration", "600"],
        ),
    ];
    for (args, parts) in &cases {
        refused(args, parts);
    }
}

#[test]
fn misleading_message_names_the_real_problem() {
    let plan = |extra: &[&str]| {
        let mut args = ["plan", "robots/planar3r.toml", "--failed", "1"]
            .map(str::to_owned)
            .to_vec();
        args.extend(extra.iter().map(|s| (*s).to_owned()));
        args
    };
    let cases: Vec<(Vec<String>, &[&str])> = vec![
        (
            trace(&["--duration", "5e-324"]),
            &["'--duration", "outside 0.1 to 600 s"],
        ),
        (
            trace(&["--to", "1e300,0"]),
            &["'--to", "outside -1000 to 1000 m"],
        ),
        (
            plan(&[
                "--start",
                "-1.2,0.4,0.3",
                "--target",
                "-2.5,0",
                "--weights",
                "1e300,1,1",
            ]),
            &["'--weights", "value 1"],
        ),
        (
            plan(&["--target", "-2.5,0", "--start", "1e300,0,0"]),
            &["'--start", "beyond two turns"],
        ),
        (trace(&["--start", "nan,0,0"]), &["'--start", "value 1"]),
    ];
    for (args, parts) in &cases {
        refused(args, parts);
    }
}

#[cfg(unix)]
#[test]
fn special_files_are_not_read_as_tables() {
    let dir = std::env::temp_dir().join(format!("swingarm-bounds-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    assert!(std::fs::create_dir_all(&dir).is_ok());
    let fifo = dir.join("table.fifo");
    let made = std::process::Command::new("mkfifo").arg(&fifo).status();
    let big = dir.join("big.table");
    let grown = std::fs::File::create(&big).and_then(|f| f.set_len(2 << 20));
    assert!(grown.is_ok());
    let mut tables = vec![
        ("/dev/zero".to_owned(), "a device, pipe or socket"),
        (big.display().to_string(), "more than the 1048576 bytes"),
    ];
    if made.is_ok_and(|s| s.success()) {
        tables.push((fifo.display().to_string(), "a device, pipe or socket"));
    }
    for (table, expected) in &tables {
        let args = [
            "lookup",
            table,
            "--description",
            "robots/planar3r.toml",
            "--joint",
            "1",
            "--value",
            "-2",
        ];
        let output = swingarm(&args);
        let message = stderr(&output);
        assert_eq!(output.status.code(), Some(1), "{table}: {message}");
        assert!(
            message.contains(expected) && message.contains(table.as_str()),
            "{message}"
        );
    }
    let _ = std::fs::remove_dir_all(&dir);
}
