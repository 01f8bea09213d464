//! `swingarm settle`, `swingarm release` and `swingarm trace --dynamics` as a user runs
//! them: Eqs. 13–15 and Figs. 3, 6 and 7 from the command line, the JSON shapes, the CSV
//! and SVG files, and clear errors with a non-zero exit.

#![allow(clippy::panic, reason = "a test helper fails the test by panicking")]

mod common;

use common::{SEC_6_1_3_START, json, keys, number, sec_6_1_3, stderr, stdout, swingarm};

use std::path::PathBuf;
use std::process::Output;

use serde_json::Value;

/// `x` rounded to `places` decimals, as the paper prints it.
fn round(x: f64, places: i32) -> f64 {
    (x * 10f64.powi(places)).round() / 10f64.powi(places)
}

/// Where a test writes its files (its own directory, so tests do not race).
fn out_dir(name: &str) -> PathBuf {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join(name);
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap_or_else(|why| panic!("{why}"));
    dir
}

fn read(path: &PathBuf) -> String {
    std::fs::read_to_string(path).unwrap_or_else(|why| panic!("no {}: {why}", path.display()))
}

fn settle(joint: &str, extra: &[&str]) -> Output {
    let mut args = vec![
        "settle",
        "robots/planar3r.toml",
        "--joint",
        joint,
        "--q",
        SEC_6_1_3_START,
    ];
    args.extend_from_slice(extra);
    swingarm(&args)
}

#[test]
fn eqs_13_15_settle_at_the_start_of_sec_6_1_3() {
    let json = json(&settle("1", &["--json"]));
    assert_eq!(
        keys(&json),
        ["joint", "zeta", "omega_n", "tau_c", "m_ii", "stiffness"]
    );
    assert_eq!(json["joint"], 1);
    // Sec. 6.1.3's low ends: ζ = 0.046, ω_n = 2.40 rad/s; τ_c = 2 M_11 / 15 (Eq. 15).
    assert_eq!(round(number(&json["zeta"]), 3), 0.046);
    assert_eq!(round(number(&json["omega_n"]), 2), 2.40);
    let tau = number(&json["tau_c"]);
    assert!((tau - 2.0 * number(&json["m_ii"]) / 15.0).abs() < 1e-9);
    let text = stdout(&settle("1", &[]));
    for expected in ["ζ", "0.046136", "rad/s", "kg·m²", "damped period", "2.62"] {
        assert!(text.contains(expected), "{expected:?} missing in:\n{text}");
    }
}

#[test]
fn a_joint_without_friction_has_no_time_constant() {
    // Joint 2 of the planar arm has V_22 = 0: ζ = 0 and τ_c is infinite, printed null.
    let output = settle("2", &["--json"]);
    assert!(!stdout(&output).contains("NaN") && !stdout(&output).contains("inf"));
    let json = json(&output);
    assert_eq!(json["tau_c"], Value::Null);
    assert_eq!(number(&json["zeta"]), 0.0);
    // A motor's friction gives it one (Sec. 2.2).
    let json = self::json(&settle("2", &["--motor-friction", "2", "--json"]));
    assert!((number(&json["tau_c"]) - number(&json["m_ii"])).abs() < 1e-9);
}

#[test]
fn figs_6_7_trace_dynamics_for_four_durations() {
    let dir = out_dir("dynamics-trace");
    let svg = dir.join("line.svg");
    let (csv, svg_arg) = (dir.display().to_string(), svg.display().to_string());
    let output = sec_6_1_3(&[
        "--dynamics",
        "--durations",
        "4,8,16,32",
        "--json",
        "--csv",
        &csv,
        "--svg",
        &svg_arg,
    ]);
    let json = json(&output);
    assert_eq!(
        keys(&json),
        [
            "failed",
            "mode",
            "samples",
            "max_path_error",
            "max_swing_angle",
            "zeta_range",
            "omega_n_range",
            "max_joint_error",
            "max_hand_error",
            "simulations"
        ]
    );
    // Sec. 6.1.3: ζ ∈ [0.046, 0.145], ω_n ∈ [2.40, 3.08].
    let range = |key: &str, places| {
        let pair = &json[key];
        [
            round(number(&pair[0]), places),
            round(number(&pair[1]), places),
        ]
    };
    assert_eq!(range("zeta_range", 3), [0.046, 0.145]);
    assert_eq!(range("omega_n_range", 2), [2.40, 3.08]);
    let runs = json["simulations"].as_array().cloned().unwrap_or_default();
    let durations: Vec<f64> = runs.iter().map(|r| number(&r["duration"])).collect();
    assert_eq!(durations, [4.0, 8.0, 16.0, 32.0]);
    for run in &runs {
        assert_eq!(
            keys(run),
            ["duration", "max_joint_error", "max_hand_error", "period"]
        );
        // After the stop: 2π / (ω_n √(1 − ζ²)) at the end, 2.06 s.
        assert!((number(&run["period"]) - 2.06).abs() < 0.03, "{run}");
    }
    for pair in runs.windows(2) {
        for key in ["max_joint_error", "max_hand_error"] {
            assert!(
                number(&pair[1][key]) < number(&pair[0][key]),
                "{key} shrinks"
            );
        }
    }
    // The trace's own 8 s at the top level.
    assert_eq!(json["max_joint_error"], runs[1]["max_joint_error"]);
    for duration in ["4", "8", "16", "32"] {
        let text = read(&dir.join(format!("trace_T{duration}s.csv")));
        let mut lines = text.lines();
        assert_eq!(
            lines.next(),
            Some("t,q1,q2,q3,failed_error,hand_x,hand_y,hand_z,planned_x,planned_y,planned_z")
        );
        assert!(lines.all(|line| line.split(',').count() == 11));
    }
    for (name, lines) in [("line.svg", 0), ("line_error.svg", 4), ("line_hand.svg", 5)] {
        let path = dir.join(name);
        assert!(stderr(&output).contains(&path.display().to_string()));
        let text = read(&path);
        assert!(text.starts_with("<svg"), "{name}");
        assert!(text.matches("<polyline").count() >= lines, "{name}");
    }
    assert!(read(&dir.join("line_error.svg")).contains("16 s trajectory"));
}

#[test]
fn trace_keys_stay_without_dynamics_and_text_shows_them_with() {
    let json = json(&sec_6_1_3(&["--steps", "20", "--json"]));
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
    let output = sec_6_1_3(&["--steps", "40", "--duration", "16", "--dynamics"]);
    assert!(output.status.success(), "{}", stderr(&output));
    let text = stdout(&output);
    for expected in ["along the path: ζ from 0.0461", "simulated (Eq. 9), 16 s"] {
        assert!(text.contains(expected), "{expected:?} missing in:\n{text}");
    }
}

#[test]
fn fig_3_release_periods_match_eqs_13_14() {
    let dir = out_dir("dynamics-release");
    let (svg, csv) = (dir.join("fig3.svg"), dir.join("fig3.csv"));
    let (svg_arg, csv_arg) = (svg.display().to_string(), csv.display().to_string());
    let output = swingarm(&[
        "release",
        "robots/planar3r.toml",
        "--joint",
        "1",
        "--q",
        SEC_6_1_3_START,
        "--json",
        "--svg",
        &svg_arg,
        "--csv",
        &csv_arg,
    ]);
    let json = json(&output);
    let figures = &json["settling"];
    let (zeta, omega) = (number(&figures["zeta"]), number(&figures["omega_n"]));
    let predicted = std::f64::consts::TAU / (omega * (1.0 - zeta * zeta).sqrt());
    assert!((number(&json["predicted_period"]) / predicted - 1.0).abs() < 1e-12);
    for key in ["linear_period", "nonlinear_period"] {
        let period = number(&json[key]);
        assert!(
            (period / predicted - 1.0).abs() < 0.05,
            "{key} {period} vs {predicted}"
        );
    }
    assert!((number(&json["offset"]) - 25f64.to_radians()).abs() < 1e-12);
    assert!(read(&svg).starts_with("<svg"));
    assert!(read(&csv).starts_with("t,nonlinear,linear\n"));
}

#[test]
fn dynamics_errors_name_the_argument() {
    let cases: Vec<(Output, &str)> = vec![
        (
            swingarm(&[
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
                "--dynamics",
            ]),
            "--mode free",
        ),
        (
            sec_6_1_3(&["--dynamics", "--durations", "4,x"]),
            "for '--durations <T1,T2,…>': value 2",
        ),
        (
            sec_6_1_3(&["--dynamics", "--durations", "4,-8"]),
            "for '--durations <T1,T2,…>': value 2",
        ),
        (sec_6_1_3(&["--dynamics", "--durations", "4,4"]), "repeats"),
        (sec_6_1_3(&["--durations", "4"]), "--dynamics"),
        (settle("4", &[]), "--joint 4"),
        (settle("0", &[]), "--joint 0"),
        (
            swingarm(&[
                "settle",
                "robots/planar3r.toml",
                "--joint",
                "1",
                "--q",
                "0,1",
            ]),
            "--q gives 2",
        ),
        (settle("1", &["--motor-inertia", "-1"]), "--motor-inertia"),
        (
            swingarm(&[
                "release",
                "robots/planar3r.toml",
                "--joint",
                "1",
                "--q",
                "0,0,0",
                "--duration",
                "0",
            ]),
            "--duration",
        ),
        (
            // The K-1207i's joint 7 carries a point mass on its own axis (Eq. 12 divides by M_77).
            swingarm(&[
                "settle",
                "robots/k1207i.toml",
                "--joint",
                "7",
                "--q",
                "0.3,-1.5,-1,-1.2,0.4,-1,0.2",
            ]),
            "M_ii = 0",
        ),
    ];
    for (output, expected) in cases {
        let message = stderr(&output);
        assert!(!output.status.success(), "{expected}: succeeded");
        assert!(
            message.contains(expected),
            "{expected:?} missing in:\n{message}"
        );
        assert!(!message.contains("panicked"), "{message}");
    }
}
