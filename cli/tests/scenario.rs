//! `swingarm scenario` as a user runs it: an arm loses a joint and still reaches its target.

#![allow(clippy::panic, reason = "a test fails by panicking")]

mod common;

use common::{json, keys, number, stderr, stdout, swingarm};

#[test]
fn planar_fig5_prints_its_timeline() {
    let output = swingarm(&["scenario", "planar-fig5"]);
    assert!(output.status.success(), "{}", stderr(&output));
    let text = stdout(&output);
    let order = [
        "joint 1 loses its torque (locked)",
        "failure of joint 1 detected",
        "lock value chosen in K_1",
        "brake of joint 1 released, free-swinging",
        "brake applied at q1 =",
        "line ended, holding",
        "final hand: [ -2.500000,   0.000000,",
    ];
    let mut from = 0;
    for expected in order {
        let at = text[from..]
            .find(expected)
            .unwrap_or_else(|| panic!("{expected:?} missing or out of order:\n{text}"));
        from += at + expected.len();
    }
}

#[test]
fn json_has_the_events_and_a_hand_at_the_target() {
    for (name, failed) in [("planar-line", 1), ("k1207i-joint2", 2)] {
        let report = json(&swingarm(&["scenario", name, "--json"]));
        assert_eq!(
            keys(&report),
            [
                "scenario",
                "summary",
                "robot",
                "failed",
                "failure",
                "failure_time",
                "events",
                "samples",
                "final_q",
                "final_hand",
                "hand_error",
                "worst_step_us",
                "mean_step_us"
            ]
        );
        assert_eq!(number(&report["failed"]) as usize, failed);
        assert_eq!(report["failure"], "free-swinging");
        let events: Vec<&str> = report["events"]
            .as_array()
            .map(|e| e.iter().filter_map(|e| e["event"].as_str()).collect())
            .unwrap_or_default();
        assert_eq!(
            events,
            [
                "failure",
                "detected",
                "lock-chosen",
                "brake-released",
                "brake-applied",
                "arrived"
            ],
            "{name}"
        );
        assert!(number(&report["hand_error"]) < 1e-6, "{name}");
        let samples = report["samples"].as_array().map_or(0, Vec::len);
        assert!(samples > 100, "{name}: {samples} samples");
    }
}

#[test]
fn svg_writes_the_timeline_and_the_arm() {
    let dir = std::env::temp_dir().join(format!("swingarm-scenario-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap_or_else(|why| panic!("{why}"));
    let svg = dir.join("line.svg");
    let output = swingarm(&[
        "scenario",
        "planar-line",
        "--svg",
        &svg.display().to_string(),
    ]);
    assert!(output.status.success(), "{}", stderr(&output));
    let plot = std::fs::read_to_string(&svg).unwrap_or_default();
    for expected in ["q1 (rad)", "swing angle", "brake 1", "t (s)"] {
        assert!(plot.contains(expected), "the timeline lacks {expected:?}");
    }
    let arm = std::fs::read_to_string(dir.join("line_arm.svg")).unwrap_or_default();
    for phase in ["tracking", "balancing", "swinging", "approaching"] {
        assert!(arm.contains(phase), "the snapshots lack {phase}");
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn an_unknown_scenario_is_named_with_the_bundled_ones() {
    let output = swingarm(&["scenario", "planar-fig9"]);
    assert!(!output.status.success());
    let message = stderr(&output);
    assert!(
        message.contains("planar-fig9")
            && message.contains("k1207i-joint2")
            && !message.contains("panicked"),
        "{message}"
    );
}

#[test]
fn the_k1207i_grasps_a_payload_and_locks_joint_2_inside_the_loaded_k2() {
    // Issue 19, §2: both K_2 shown, the lock value chosen in the loaded arm's.
    let output = swingarm(&["scenario", "k1207i-grasp", "--json"]);
    assert!(output.status.success(), "{}", stderr(&output));
    let report = json(&output);
    let grasp = &report["grasp"];
    let range = |key: &str| {
        let pair = grasp[key].as_array().unwrap_or_else(|| panic!("{grasp}"));
        (number(&pair[0]), number(&pair[1]))
    };
    let (empty, loaded) = (range("empty_range"), range("loaded_range"));
    assert!(
        (empty.0 - -2.2801).abs() < 1e-3 && (empty.1 - -1.2477).abs() < 1e-3,
        "{empty:?}"
    );
    assert!(
        loaded.0 < empty.0 && loaded.1 > empty.1,
        "{loaded:?} against {empty:?}"
    );
    let events = report["events"]
        .as_array()
        .unwrap_or_else(|| panic!("{report}"));
    assert!(events.iter().any(|e| e["event"] == "grasp"));
    assert!(events.iter().any(|e| e["event"] == "arrived"));
    assert!(number(&report["hand_error"]) < 1e-3);
    let text = stdout(&swingarm(&["scenario", "k1207i-grasp"]));
    assert!(
        text.contains("K_2 empty hand [-2.2801, -1.2477], loaded ["),
        "{text}"
    );
    // §2's "done when": the controller ran on generated code holding its payload.
    assert!(
        text.contains("controller: 1 kHz on the generated parameterised K1207i code"),
        "{text}"
    );
}
