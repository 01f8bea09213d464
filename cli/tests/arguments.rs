//! Property tests (proptest) of the command line on hostile argument lists: valid
//! invocations of the cheap commands on the planar arm, mutated (an argument replaced by
//! a hostile value, dropped, repeated, or a flag added), and random vectors of flags and
//! values. Every run must exit 0, 1 or 2 (never a panic's 101, a hang or a signal), and
//! write nothing but the files its arguments name, inside its own scratch folder, leaving
//! its inputs as they were and no temporary file behind. The runner is deterministic and
//! bounded (a few dozen runs, each killed after 30 s) so CI stays fast and repeatable.

#![allow(clippy::panic, reason = "a test fails by panicking")]

use std::collections::BTreeSet;
use std::fs;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

use proptest::prelude::*;
use proptest::test_runner::{Config, RngAlgorithm, TestCaseError, TestRng, TestRunner};

/// Valid invocations, in a folder holding `arm.toml` (the planar arm) and `arm.table`.
const BASES: &[&[&str]] = &[
    &["eval", "arm.toml", "--q", "0,0,0"],
    &["eval", "arm.toml", "--q", "-pi/2,0,90deg", "--json"],
    &["formulas", "arm.toml", "--joint", "1", "--latex"],
    &["compile", "arm.toml", "-o", "out.rs"],
    &[
        "plan",
        "arm.toml",
        "--failed",
        "1",
        "--start",
        "-1.2,0.4,0.3",
        "--target",
        "-2.5,0",
        "--weights",
        "9,4,1",
        "--lock",
        "-2.4",
        "--svg",
        "plan.svg",
    ],
    &[
        "trace",
        "arm.toml",
        "--failed",
        "1",
        "--mode",
        "locked",
        "--start",
        "-1.2,0.6,-1.1",
        "--to",
        "0.5,-1.2",
        "--steps",
        "20",
        "--duration",
        "2",
        "--svg",
        "line.svg",
    ],
    &[
        "settle", "arm.toml", "--joint", "1", "--q", "0,0,0", "--json",
    ],
    &[
        "release",
        "arm.toml",
        "--joint",
        "1",
        "--q",
        "0,0,0",
        "--duration",
        "1",
        "--csv",
        "release.csv",
    ],
    &[
        "lookup",
        "arm.table",
        "--description",
        "arm.toml",
        "--joint",
        "1",
        "--value",
        "-2",
    ],
];

/// Values an adversary tries: non-numbers, non-finite, huge, subnormal, negative, wrong
/// counts, special files, the inputs themselves as outputs, flags where values go.
const HOSTILE: &[&str] = &[
    "",
    "-",
    "x",
    "nan",
    "NaN,0,0",
    "inf",
    "-inf",
    "1e308",
    "-1e308",
    "5e-324",
    "0",
    "-1",
    "1e5",
    "18446744073709551616",
    "0,0",
    "0,0,0,0",
    "0,,0",
    "pi/0",
    "1e300,0",
    "1e300,1,1",
    "é",
    "/dev/null",
    "/dev/full",
    "/dev/zero",
    "arm.toml",
    "arm.table",
    "out.rs",
    "--json",
    "-o",
    "--svg",
    "9,-4,1",
    "-0.6,-2.5",
    "3",
    "13",
    "4,4",
];

/// Flags of the commands above, for random vectors and insertions.
const FLAGS: &[&str] = &[
    "--q",
    "--json",
    "--joint",
    "--latex",
    "-o",
    "--stats",
    "--failed",
    "--start",
    "--target",
    "--weights",
    "--lock",
    "--lock-range",
    "--svg",
    "--mode",
    "--to",
    "--duration",
    "--steps",
    "--dynamics",
    "--durations",
    "--csv",
    "--motor-inertia",
    "--offset-deg",
    "--description",
    "--value",
    "--robot-name",
];

/// Commands for random vectors (the cheap ones).
const COMMANDS: &[&str] = &[
    "eval", "formulas", "compile", "plan", "trace", "settle", "release", "lookup",
];

/// How long one run may take.
const LIMIT: Duration = Duration::from_secs(30);

/// An edit of a valid argument list.
#[derive(Clone, Debug)]
enum Mutation {
    Replace(usize, &'static str),
    Drop(usize),
    Repeat(usize),
    Insert(usize, &'static str, &'static str),
    /// Every output named (after `-o`, `--svg`, `--csv`) becomes this input.
    OutputIsInput(&'static str),
}

/// The flags whose values are outputs.
const OUTPUTS: &[&str] = &["-o", "--svg", "--csv"];

fn mutated() -> impl Strategy<Value = Vec<String>> {
    let hostile = prop::sample::select(HOSTILE);
    let flag = prop::sample::select(FLAGS);
    let mutation = prop_oneof![
        4 => (any::<usize>(), hostile.clone()).prop_map(|(k, v)| Mutation::Replace(k, v)),
        1 => any::<usize>().prop_map(Mutation::Drop),
        1 => any::<usize>().prop_map(Mutation::Repeat),
        2 => (any::<usize>(), flag, hostile).prop_map(|(k, f, v)| Mutation::Insert(k, f, v)),
        2 => prop::sample::select(&["arm.toml", "arm.table"][..]).prop_map(Mutation::OutputIsInput),
    ];
    (
        prop::sample::select(BASES),
        prop::collection::vec(mutation, 1..4),
    )
        .prop_map(|(base, edits)| {
            let mut args: Vec<String> = base.iter().map(|s| (*s).to_owned()).collect();
            for edit in edits {
                // Keep the subcommand: mutate what follows it.
                let at = |k: usize| 1 + k % (args.len() - 1).max(1);
                match edit {
                    Mutation::Replace(k, value) => {
                        let k = at(k).min(args.len() - 1);
                        args[k] = value.to_owned();
                    }
                    Mutation::Drop(k) if args.len() > 1 => {
                        let k = at(k).min(args.len() - 1);
                        args.remove(k);
                    }
                    Mutation::Repeat(k) => {
                        let k = at(k).min(args.len() - 1);
                        let value = args[k].clone();
                        args.insert(k, value);
                    }
                    Mutation::Insert(k, flag, value) => {
                        let k = at(k).min(args.len());
                        args.insert(k, value.to_owned());
                        args.insert(k, flag.to_owned());
                    }
                    Mutation::OutputIsInput(input) => {
                        for k in 1..args.len() {
                            if OUTPUTS.contains(&args[k - 1].as_str()) {
                                args[k] = input.to_owned();
                            }
                        }
                    }
                    Mutation::Drop(_) => {}
                }
            }
            args
        })
}

fn random() -> impl Strategy<Value = Vec<String>> {
    let token = prop_oneof![
        prop::sample::select(FLAGS),
        prop::sample::select(HOSTILE),
        Just("arm.toml"),
    ];
    (
        prop::sample::select(COMMANDS),
        prop::collection::vec(token, 0..8),
    )
        .prop_map(|(command, rest)| {
            std::iter::once(command)
                .chain(rest)
                .map(str::to_owned)
                .collect()
        })
}

/// The folder every run starts from: the planar arm and its table.
fn template(tag: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("swingarm-arguments-{tag}-{}", std::process::id()));
    let _ = fs::remove_dir_all(&dir);
    let robots = Path::new(env!("CARGO_MANIFEST_DIR")).join("../robots");
    let made = fs::create_dir_all(&dir)
        .and_then(|()| fs::copy(robots.join("planar3r.toml"), dir.join("arm.toml")));
    assert!(made.is_ok(), "{made:?}");
    let table = Command::new(env!("CARGO_BIN_EXE_swingarm"))
        .args(["table", "arm.toml", "-o", "arm.table"])
        .current_dir(&dir)
        .output();
    assert!(
        table.is_ok_and(|o| o.status.success()),
        "cannot build the table"
    );
    dir
}

/// Every file under `dir`, relative.
fn files(dir: &Path) -> BTreeSet<PathBuf> {
    let mut found = BTreeSet::new();
    let mut folders = vec![dir.to_path_buf()];
    while let Some(folder) = folders.pop() {
        for entry in fs::read_dir(&folder)
            .into_iter()
            .flatten()
            .filter_map(Result::ok)
        {
            let path = entry.path();
            if path.is_dir() {
                folders.push(path.clone());
            }
            if let Ok(relative) = path.strip_prefix(dir) {
                found.insert(relative.to_path_buf());
            }
        }
    }
    found
}

/// Whether `args` name `name` only as an output (after `-o`, `--svg` or `--csv`): then
/// the run may replace it; a file the run reads never changes.
fn output_only(args: &[String], name: &str) -> bool {
    let mut as_output = false;
    for (k, arg) in args.iter().enumerate() {
        if arg == name {
            let after_flag = k > 0 && OUTPUTS.contains(&args[k - 1].as_str());
            if !after_flag {
                return false;
            }
            as_output = true;
        }
    }
    as_output
}

/// Runs `args` in a copy of `template` and checks the run's guarantees.
fn check(template: &Path, case: usize, args: &[String]) -> Result<(), TestCaseError> {
    let dir = template.with_extension(case.to_string());
    let _ = fs::remove_dir_all(&dir);
    let copied = fs::create_dir_all(&dir).and_then(|()| {
        for name in ["arm.toml", "arm.table"] {
            fs::copy(template.join(name), dir.join(name))?;
        }
        Ok(())
    });
    prop_assert!(copied.is_ok(), "{copied:?}");
    let inputs: Vec<Vec<u8>> = ["arm.toml", "arm.table"]
        .iter()
        .map(|name| fs::read(dir.join(name)).unwrap_or_default())
        .collect();
    let before = files(&dir);
    let child = Command::new(env!("CARGO_BIN_EXE_swingarm"))
        .args(args)
        .current_dir(&dir)
        .stdin(Stdio::null())
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn();
    let Ok(mut child) = child else {
        return Err(TestCaseError::fail(format!(
            "cannot run swingarm: {child:?}"
        )));
    };
    let started = Instant::now();
    let status = loop {
        match child.try_wait() {
            Ok(Some(status)) => break status,
            Ok(None) if started.elapsed() < LIMIT => std::thread::sleep(Duration::from_millis(5)),
            _ => {
                let _ = child.kill();
                return Err(TestCaseError::fail(format!(
                    "{args:?} ran longer than {LIMIT:?}"
                )));
            }
        }
    };
    let stderr = child
        .wait_with_output()
        .map(|o| String::from_utf8_lossy(&o.stderr).into_owned())
        .unwrap_or_default();
    prop_assert!(
        matches!(status.code(), Some(0..=2)) && !stderr.contains("panicked"),
        "{args:?}: {status}\n{stderr}"
    );
    for (name, contents) in ["arm.toml", "arm.table"].iter().zip(&inputs) {
        let changed = fs::read(dir.join(name)).unwrap_or_default() != *contents;
        prop_assert!(
            !changed || output_only(args, name),
            "{args:?} changed {name}"
        );
    }
    for made in files(&dir).difference(&before) {
        let text = made.display().to_string();
        let named = args.iter().any(|arg| {
            let stem = Path::new(arg)
                .file_stem()
                .map(|s| s.to_string_lossy().into_owned());
            !arg.is_empty()
                && (text.starts_with(arg.as_str())
                    || stem.is_some_and(|s| !s.is_empty() && text.starts_with(&s)))
        });
        prop_assert!(
            named && !text.contains("swingarm-tmp"),
            "{args:?} wrote {text}"
        );
    }
    let _ = fs::remove_dir_all(&dir);
    Ok(())
}

fn run(tag: &str, strategy: impl Strategy<Value = Vec<String>>, cases: u32) {
    let template = template(tag);
    let config = Config {
        cases,
        failure_persistence: None,
        max_shrink_iters: 32,
        ..Config::default()
    };
    let rng = TestRng::deterministic_rng(RngAlgorithm::ChaCha);
    let mut runner = TestRunner::new_with_rng(config, rng);
    let case = std::sync::atomic::AtomicUsize::new(0);
    let result = runner.run(&strategy, |args| {
        check(
            &template,
            case.fetch_add(1, std::sync::atomic::Ordering::Relaxed),
            &args,
        )
    });
    let _ = fs::remove_dir_all(&template);
    if let Err(failure) = result {
        panic!("{failure}");
    }
}

#[test]
fn mutated_argument_lists_end_cleanly() {
    run("mutated", mutated(), 64);
}

#[test]
fn random_argument_lists_end_cleanly() {
    run("random", random(), 48);
}
