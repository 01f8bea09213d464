//! What the command-line tests share: running the binary from the workspace root and
//! reading what it printed.
#![allow(
    dead_code,
    clippy::panic,
    reason = "each test crate uses a part; a test helper fails the test by panicking"
)]

use std::process::{Command, Output};

use serde_json::Value;

/// Runs `swingarm ARGS` from the workspace root, where `robots/` is.
pub(crate) fn swingarm(args: &[&str]) -> Output {
    let root = concat!(env!("CARGO_MANIFEST_DIR"), "/..");
    match Command::new(env!("CARGO_BIN_EXE_swingarm"))
        .args(args)
        .current_dir(root)
        .output()
    {
        Ok(output) => output,
        Err(why) => panic!("cannot run swingarm: {why}"),
    }
}

/// What it printed on stdout.
pub(crate) fn stdout(output: &Output) -> String {
    String::from_utf8_lossy(&output.stdout).into_owned()
}

/// What it printed on stderr.
pub(crate) fn stderr(output: &Output) -> String {
    String::from_utf8_lossy(&output.stderr).into_owned()
}

/// Its stdout as JSON, after checking it succeeded.
pub(crate) fn json(output: &Output) -> Value {
    assert!(output.status.success(), "{}", stderr(output));
    match serde_json::from_str(&stdout(output)) {
        Ok(json) => json,
        Err(why) => panic!("not JSON ({why}):\n{}", stdout(output)),
    }
}

/// An object's keys, in order.
pub(crate) fn keys(value: &Value) -> Vec<&str> {
    value
        .as_object()
        .map(|o| o.keys().map(String::as_str).collect())
        .unwrap_or_default()
}

/// A JSON number.
pub(crate) fn number(value: &Value) -> f64 {
    value
        .as_f64()
        .unwrap_or_else(|| panic!("{value} is not a number"))
}

/// Sec. 6.1.3's start: the hanging configuration with the hand at (−0.75, −2.0) and
/// θ̂_1 = 0, found once by `FailureKinematics::reach` free-swinging (W = I) from the paper's
/// Fig. 1 guess (−1.445, 0, −1.680), as tests/paper_trace.rs does, printed with `{:?}`.
pub(crate) const SEC_6_1_3_START: &str =
    "-1.445344724925507,-0.000371306315941414,-1.6802048967686498";

/// `swingarm trace` of Sec. 6.1.3's line with joint 1 free-swinging, plus `extra` arguments.
pub(crate) fn sec_6_1_3(extra: &[&str]) -> Output {
    let mut args = vec![
        "trace",
        "robots/planar3r.toml",
        "--failed",
        "1",
        "--mode",
        "free",
        "--start",
        SEC_6_1_3_START,
        "--to",
        "-0.75,0",
    ];
    args.extend_from_slice(extra);
    swingarm(&args)
}
