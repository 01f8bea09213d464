//! `swingarm plan` and `swingarm trace` as a user runs them: Fig. 5 and Sec. 6.1.3 from the
//! command line, the JSON shapes scripts depend on, the SVG drawings, and clear errors
//! with a non-zero exit for bad arguments.

#![allow(clippy::panic, reason = "a test helper fails the test by panicking")]

mod common;

use common::{SEC_6_1_3_START, json, keys, number, sec_6_1_3, stderr, stdout, swingarm};

use std::path::PathBuf;
use std::process::Output;

use serde_json::Value;

/// Where a test writes a drawing.
fn svg_path(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join(name)
}

/// Reads a drawing the command said it wrote, and checks it is SVG.
fn read_svg(output: &Output, path: &PathBuf) -> String {
    assert!(
        stderr(output).contains(&path.display().to_string()),
        "the path is reported on stderr:\n{}",
        stderr(output)
    );
    let text = std::fs::read_to_string(path)
        .unwrap_or_else(|why| panic!("no drawing at {}: {why}", path.display()));
    assert!(text.starts_with("<svg"), "{}", &text[..text.len().min(200)]);
    assert!(text.trim_end().ends_with("</svg>"));
    text
}

/// Fig. 5 (Sec. 6.1.2): joint 1 failed, W = diag(9, 4, 1) (Eq. 48), the target (−2.5, 0),
/// the lock value chosen in K_1 = [atan(3/4) − π, −atan(3/4)] (Sec. 6.1.1, the printed
/// −atan(−3/4) being a misprint).
const FIG_5: &[&str] = &[
    "plan",
    "robots/planar3r.toml",
    "--failed",
    "1",
    "--start",
    "-1.2,0.4,0.3",
    "--target",
    "-2.5,0",
    "--weights",
    "9,4,1",
    "--lock-range",
    "-2.498091544796509,-0.6435011087932844",
];

#[test]
fn fig_5_plan_from_the_command_line() {
    let path = svg_path("fig5.svg");
    let _ = std::fs::remove_file(&path);
    let mut args = FIG_5.to_vec();
    let svg = path.display().to_string();
    args.extend_from_slice(&["--json", "--svg", &svg]);
    let output = swingarm(&args);
    let json = json(&output);
    assert_eq!(
        keys(&json),
        [
            "failed",
            "lock_value",
            "steps",
            "final_q",
            "final_hand",
            "hand_error"
        ]
    );
    assert_eq!(json["failed"], 1, "joints are numbered from 1");
    // cos q1 ≤ −13/20 for the hand to reach (−2.5, 0), and q1 ∈ K_1 (see tests/paper_switching.rs).
    let lock = number(&json["lock_value"]);
    assert!((-2.4981..=-2.2784).contains(&lock), "locked at {lock}");
    assert!(number(&json["hand_error"]) < 1e-3);
    let steps = json["steps"].as_array().cloned().unwrap_or_default();
    let modes: Vec<&Value> = steps.iter().map(|s| &s["mode"]).collect();
    assert_eq!(modes, ["locked", "free", "locked"]);
    let brakes: Vec<&Value> = steps.iter().map(|s| &s["brake_after"]).collect();
    assert_eq!(
        brakes,
        [&Value::from("release"), &"apply".into(), &Value::Null]
    );
    for step in &steps {
        assert_eq!(keys(step), ["mode", "brake_after", "path"]);
        let path = step["path"].as_array().cloned().unwrap_or_default();
        assert!(!path.is_empty());
        assert!(path.iter().all(|q| q.as_array().map(Vec::len) == Some(3)));
    }
    assert_eq!(
        number(&steps[0]["path"][0][0]),
        -1.2,
        "step 1 starts at --start"
    );
    for q in steps[2]["path"].as_array().cloned().unwrap_or_default() {
        assert_eq!(number(&q[0]), lock, "step 3 keeps joint 1 locked");
    }
    assert_eq!(json["final_q"].as_array().map(Vec::len), Some(3));
    let hand = &json["final_hand"];
    assert!((number(&hand[0]) + 2.5).abs() < 1e-3 && number(&hand[1]).abs() < 1e-3);
    assert_eq!(number(&hand[2]), 0.0);
    // Three configurations per step, each one polyline (links), as in Fig. 5.
    let text = read_svg(&output, &path);
    assert_eq!(text.matches("<polyline").count(), 9);
    assert!(text.contains("step 3"), "panels are titled");
}

#[test]
fn plan_text_names_the_steps_and_the_brake() {
    let output = swingarm(FIG_5);
    assert!(output.status.success(), "{}", stderr(&output));
    let text = stdout(&output);
    assert!(text.starts_with("Planar3R: joint 1 failed"), "{text}");
    for expected in [
        "lock value: q1 = -2.",
        "locked at q1 = -1.200000",
        "release the brake (swing angle",
        "free-swinging",
        "apply the brake at q1 = -2.",
        "final q:",
        "final hand: [-2.500000,  0.000000,  0.000000]",
        "hand error:",
    ] {
        assert!(text.contains(expected), "{expected:?} missing in:\n{text}");
    }
}

#[test]
fn sec_6_1_3_trace_from_the_command_line() {
    let path = svg_path("trace.svg");
    let _ = std::fs::remove_file(&path);
    let svg = path.display().to_string();
    let output = sec_6_1_3(&["--json", "--svg", &svg]);
    let json = json(&output);
    assert_eq!(
        keys(&json),
        [
            "failed",
            "mode",
            "samples",
            "max_path_error",
            "max_swing_angle"
        ]
    );
    assert_eq!(json["failed"], 1);
    assert_eq!(json["mode"], "free");
    let samples = json["samples"].as_array().cloned().unwrap_or_default();
    assert_eq!(samples.len(), 201, "200 steps by default, and t = 0");
    for sample in &samples {
        assert_eq!(keys(sample), ["t", "q", "hand", "swing_angle"]);
        assert!(
            (number(&sample["hand"][0]) + 0.75).abs() < 1e-6,
            "on x = -0.75"
        );
    }
    assert_eq!(number(&samples[0]["t"]), 0.0);
    assert_eq!(number(&samples[200]["t"]), 8.0, "8 s by default");
    assert!(
        (number(&samples[0]["hand"][1]) + 2.0).abs() < 1e-9,
        "from y = -2"
    );
    assert!(number(&samples[200]["hand"][1]).abs() < 1e-9, "to y = 0");
    assert!(number(&json["max_path_error"]) < 1e-6);
    assert!(number(&json["max_swing_angle"]) < 1e-6, "θ̂_1 stays at zero");
    // About five configurations, each a polyline, and the hand's path.
    let text = read_svg(&output, &path);
    assert_eq!(text.matches("<polyline").count(), 5 + 1);
}

#[test]
fn locked_trace_keeps_the_failed_joint_still() {
    let output = swingarm(&[
        "trace",
        "robots/planar3r.toml",
        "--failed",
        "1",
        "--mode",
        "locked",
        "--start",
        "-1.2,0.6,-1.1",
        "--to",
        "0.5,-1.2",
        "--duration",
        "2",
        "--steps",
        "50",
        "--json",
    ]);
    let json = json(&output);
    assert_eq!(json["mode"], "locked");
    let samples = json["samples"].as_array().cloned().unwrap_or_default();
    assert_eq!(samples.len(), 51);
    for sample in &samples {
        assert_eq!(number(&sample["q"][0]), -1.2, "Eq. 20");
    }
    assert!(number(&json["max_path_error"]) < 1e-6);
}

#[test]
fn trace_table_shows_every_tenth_sample_and_the_maxima() {
    let output = sec_6_1_3(&["--steps", "25"]);
    assert!(output.status.success(), "{}", stderr(&output));
    let text = stdout(&output);
    assert!(
        text.starts_with("Planar3R: joint 1 free-swinging"),
        "{text}"
    );
    assert!(text.contains("swing angle"), "{text}");
    let rows = text
        .lines()
        .filter(|line| line.trim_start().starts_with(|c: char| c.is_ascii_digit()))
        .count();
    assert_eq!(rows, 4, "samples 0, 10, 20 and 25:\n{text}");
    assert!(text.contains("max hand-path error:"), "{text}");
    assert!(text.contains("max |swing angle|:"), "{text}");
}

#[test]
fn bad_arguments_fail_with_a_clear_message() {
    let plan = |change: &[(&str, &str)], drop: &[&str]| -> Vec<String> {
        let mut args: Vec<String> = FIG_5.iter().map(|s| (*s).to_owned()).collect();
        for (flag, value) in change {
            match args.iter().position(|a| a == flag) {
                Some(k) => args[k + 1] = (*value).to_owned(),
                None => args.extend([(*flag).to_owned(), (*value).to_owned()]),
            }
        }
        for flag in drop {
            if let Some(k) = args.iter().position(|a| a == flag) {
                args.drain(k..k + 2);
            }
        }
        args
    };
    let trace = |change: &[(&str, &str)]| -> Vec<String> {
        let mut args: Vec<String> = [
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
        ]
        .iter()
        .map(|s| (*s).to_owned())
        .collect();
        for (flag, value) in change {
            match args.iter().position(|a| a == flag) {
                Some(k) => args[k + 1] = (*value).to_owned(),
                None => args.extend([(*flag).to_owned(), (*value).to_owned()]),
            }
        }
        args
    };
    let cases: Vec<(Vec<String>, &str)> = vec![
        (plan(&[("--failed", "4")], &[]), "--failed 4"),
        (plan(&[("--failed", "4")], &[]), "1 to 3"),
        (plan(&[("--failed", "0")], &[]), "--failed 0"),
        (plan(&[("--failed", "-1")], &[]), "--failed"),
        (plan(&[("--start", "0,0")], &[]), "--start gives 2"),
        (
            plan(&[("--start", "0,zero,0")], &[]),
            "for '--start <Q1,Q2,…>': value 2",
        ),
        (plan(&[("--target", "-2.5")], &[]), "--target"),
        (plan(&[("--target", "a,b")], &[]), "--target"),
        (plan(&[("--target", "1,2,3,4")], &[]), "--target"),
        (
            plan(&[("--weights", "9,-4,1")], &[]),
            "for '--weights <W1,W2,…>': value 2",
        ),
        (
            plan(&[("--weights", "9,0,1")], &[]),
            "for '--weights <W1,W2,…>': value 2",
        ),
        (plan(&[("--weights", "9,4")], &[]), "--weights gives 2"),
        (plan(&[("--lock-range", "-0.6,-2.5")], &[]), "--lock-range"),
        (plan(&[("--lock-range", "-2.5")], &[]), "--lock-range"),
        (
            plan(&[("--lock-range", "-2.5,x")], &[]),
            "for '--lock-range <LO,HI>': value 2",
        ),
        (plan(&[("--lock", "x")], &["--lock-range"]), "--lock"),
        (plan(&[("--lock", "1,2")], &["--lock-range"]), "--lock"),
        (plan(&[("--lock", "-2.4")], &[]), "--lock"),
        // (0, 3.5) is out of the arm's reach whatever joint 1 does: the planner's own error.
        (
            plan(&[("--target", "0,3.5")], &[]),
            "the target is unreachable",
        ),
        (trace(&[("--failed", "7")]), "--failed 7"),
        (trace(&[("--start", "0")]), "--start gives 1"),
        (trace(&[("--to", "1;2")]), "--to"),
        (trace(&[("--duration", "0")]), "--duration"),
        (trace(&[("--duration", "-8")]), "--duration"),
        (trace(&[("--steps", "0")]), "--steps"),
        (trace(&[("--mode", "loose")]), "--mode"),
        (
            vec!["plan".into(), "robots/nowhere.toml".into()],
            "--failed",
        ),
        (
            FIG_5
                .iter()
                .map(|a| a.replace("planar3r", "nowhere"))
                .collect(),
            "robots/nowhere.toml",
        ),
    ];
    for (args, expected) in &cases {
        let output = swingarm(&args.iter().map(String::as_str).collect::<Vec<_>>());
        let message = stderr(&output);
        assert!(!output.status.success(), "{args:?} succeeded");
        assert!(
            message.contains(expected),
            "{args:?}: expected {expected:?} in:\n{message}"
        );
        assert!(
            !message.contains("panicked"),
            "{args:?} panicked:\n{message}"
        );
    }
}
