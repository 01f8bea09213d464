//! Issue 17 §1: a joint vertical only to within the rounding of `rpy="3.14159"` is
//! degenerate to within the description's precision, and `eval`, `formulas`, `compile`
//! (Rust and C) and `ranges` all say so, with its conditioning, and print no noise range.

#![allow(clippy::panic, reason = "a test fails by panicking")]

mod common;

use common::{json, number, stderr, stdout, swingarm};

const ROUNDED: &str = "cli/tests/data/rounded_vertical.urdf";

/// The rounding of `3.14159` (five decimals) is 5e-6, and the chain rounds one angle.
const BOUND: f64 = 5e-6;

#[test]
fn eval_json_names_the_joint_and_its_conditioning() {
    let report = json(&swingarm(&[
        "eval",
        ROUNDED,
        "--q",
        "0.3,0.5,-0.4",
        "--json",
    ]));
    let first = &report["joints"][0];
    let conditioning = number(&first["conditioning"]);
    // The axis is tilted by |π − 3.14159| = 2.65e-6 rad: the conditioning is at most that.
    assert!(
        conditioning > 0.0 && conditioning <= 2.66e-6,
        "{conditioning}"
    );
    assert_eq!(first["degenerate"], true);
    assert_eq!(first["swing_angle"], 0.0);
    assert!(first["gradient"].is_null() && first["hessian"].is_null());
    let why = first["degeneracy"].as_str().unwrap_or_default();
    assert!(
        why.contains("to within the description's precision") && why.contains("5.0e-6"),
        "{why}"
    );
    for joint in [&report["joints"][1], &report["joints"][2]] {
        assert_eq!(joint["degenerate"], false);
        assert!(joint["degeneracy"].is_null());
        assert!(number(&joint["conditioning"]) > 0.5);
    }
}

#[test]
fn every_command_agrees_on_the_classification() {
    let conditioning = {
        let report = json(&swingarm(&["eval", ROUNDED, "--q", "0,0,0", "--json"]));
        format!("{:.1e}", number(&report["joints"][0]["conditioning"]))
    };
    let words = "to within the description's precision";
    let eval = swingarm(&["eval", ROUNDED, "--q", "0.3,0.5,-0.4"]);
    let text = stdout(&eval);
    assert!(
        text.contains("degenerate*") && text.contains(words) && text.contains(&conditioning),
        "{text}"
    );
    let formulas = stdout(&swingarm(&["formulas", ROUNDED]));
    assert!(
        formulas.contains("θ̂_1 ≡ 0")
            && formulas.contains(words)
            && formulas.contains(&conditioning)
            && !formulas.contains("θ̂_1 = Atan2"),
        "{formulas}"
    );
    let compiled = swingarm(&["compile", ROUNDED]);
    let code = stdout(&compiled);
    assert!(
        code.contains("SWING_DEFINED: [bool; 3] = [false, true, true]"),
        "joint 1 compiled as degenerate"
    );
    assert!(
        code.contains(words),
        "the generated file's formulas name it"
    );
    assert!(stderr(&compiled).contains("joint 1: degenerate to within"));
    let dir = std::env::temp_dir().join(format!("swingarm-precision-{}", std::process::id()));
    let c = swingarm(&[
        "compile",
        ROUNDED,
        "--lang",
        "c",
        "-o",
        &dir.display().to_string(),
    ]);
    assert!(c.status.success(), "{}", stderr(&c));
    let source = std::fs::read_to_string(dir.join("roundedvertical.c")).unwrap_or_default();
    let _ = std::fs::remove_dir_all(&dir);
    assert!(
        source.contains("_swing_defined[3] = {0, 1, 1}"),
        "{source:.400}"
    );
    let ranges = json(&swingarm(&["ranges", ROUNDED, "--json"]));
    let first = &ranges["joints"][0];
    let why = first["degenerate"].as_str().unwrap_or_default();
    assert!(why.contains(words) && why.contains(&conditioning), "{why}");
    assert_eq!(
        first["postfailure"].as_array().map(Vec::len),
        Some(0),
        "no noise range"
    );
    assert_eq!(first["full_range"], false);
    assert!(!ranges["joints"][1]["degenerate"].is_string());
    let text = stdout(&swingarm(&["ranges", ROUNDED]));
    assert!(text.contains("none, degenerate: to within"), "{text}");
}

#[test]
fn snapping_makes_it_exact_and_a_meant_tilt_is_not_degenerate() {
    let snapped = json(&swingarm(&[
        "eval", ROUNDED, "--q", "0,0,0", "--json", "--snap", "1e-4",
    ]));
    let first = &snapped["joints"][0];
    assert_eq!(number(&first["conditioning"]), 0.0);
    assert_eq!(
        first["degeneracy"].as_str(),
        Some("its axis is parallel to gravity")
    );
    // Written to one decimal, 3.1 is meant: 0.04 rad from π, far above any rounding.
    let dir = std::env::temp_dir().join(format!("swingarm-meant-{}", std::process::id()));
    let _ = std::fs::create_dir_all(&dir);
    let file = dir.join("meant.urdf");
    let text = std::fs::read_to_string(ROUNDED_FROM_HERE).unwrap_or_default();
    let _ = std::fs::write(&file, text.replace("3.14159", "3.1"));
    let meant = json(&swingarm(&[
        "eval",
        &file.display().to_string(),
        "--q",
        "0,0,0",
        "--json",
    ]));
    let _ = std::fs::remove_dir_all(&dir);
    let first = &meant["joints"][0];
    assert!(number(&first["conditioning"]) > 10.0 * BOUND);
    assert!(first["degeneracy"].is_null() && first["gradient"].is_array());
}

const ROUNDED_FROM_HERE: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/tests/data/rounded_vertical.urdf"
);
