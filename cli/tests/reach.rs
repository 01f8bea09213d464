//! `swingarm reach` as a user runs it: Sec. 6.1.2's target after joint 1 of the planar
//! arm fails (reachable by switching, with a plan), a target beyond the reach (the
//! nearest point instead), a spatial arm, the JSON shape, and arguments refused.

#![allow(clippy::panic, reason = "a test helper fails the test by panicking")]

mod common;

use common::{json, keys, number, stderr, stdout, swingarm};

#[test]
fn sec_6_1_2_target_is_reached_by_switching_with_a_plan() {
    let out = swingarm(&[
        "reach",
        "robots/planar3r.toml",
        "--failed",
        "1",
        "--target",
        "-2.5,0",
        "--json",
    ]);
    let v = json(&out);
    assert_eq!(
        keys(&v),
        [
            "robot",
            "failed",
            "target",
            "reachable",
            "modes",
            "locked",
            "free_swinging",
            "switching",
            "nearest"
        ]
    );
    assert_eq!(v["reachable"], true);
    assert_eq!(v["modes"], serde_json::json!(["locked", "switching"]));
    assert!(v["nearest"].is_null() && v["free_swinging"].is_null());
    // Locked: cos q1 ≤ −13/20 (Sec. 6.1.2), two runs about ±π.
    let runs = v["locked"]["runs"].as_array().cloned().unwrap_or_default();
    assert_eq!(runs.len(), 2);
    let edge = (-13.0f64 / 20.0).acos();
    let step = number(&v["locked"]["lock_step"]);
    assert!((number(&runs[1]["lower"]) - edge).abs() <= step);
    // K_1 = [atan(3/4) − π, −atan(3/4)] (Sec. 6.1.1), and a plan locking q1 in it.
    let k = &v["switching"]["k_segments"][0];
    assert!((number(&k[0]) - (0.75f64.atan() - std::f64::consts::PI)).abs() < 1e-6);
    let plan = &v["switching"]["plan"];
    assert_eq!(plan["steps"].as_array().map(Vec::len), Some(3));
    let lock = number(&plan["lock_value"]);
    assert!(lock.cos() <= -0.65 && lock >= number(&k[0]), "{lock}");
    assert!(number(&plan["hand_error"]) < 1e-6);
    let text = stdout(&swingarm(&[
        "reach",
        "robots/planar3r.toml",
        "--failed",
        "1",
        "--target",
        "-2.5,0",
    ]));
    assert!(
        text.contains("reachable: locked, switching") && text.contains("plan:"),
        "{text}"
    );
}

#[test]
fn a_target_beyond_the_reach_is_unreachable_with_the_nearest_point() {
    let args = [
        "reach",
        "robots/planar3r.toml",
        "--failed",
        "1",
        "--target",
        "4,0",
    ];
    let text = stdout(&swingarm(&args));
    assert!(
        text.contains("unreachable") && text.contains("nearest reachable point"),
        "{text}"
    );
    let mut with_json = args.to_vec();
    with_json.push("--json");
    let v = json(&swingarm(&with_json));
    assert_eq!(v["reachable"], false);
    assert_eq!(v["modes"], serde_json::json!([]));
    let p = &v["nearest"]["point"];
    // Two metres (links 2 and 3 stretched) from link 1's end at the end of K_1 nearest
    // the target, q1 = −atan(3/4): (0.8, −0.6).
    let r = (number(&p[0]) - 0.8).hypot(number(&p[1]) + 0.6);
    assert!((r - 2.0).abs() < 1e-6, "links 2 and 3 stretched: {p}");
    assert!((number(&v["nearest"]["distance"]) - 1.2558).abs() < 1e-3);
}

#[test]
fn a_spatial_arm_answers_in_every_mode() {
    let v = json(&swingarm(&[
        "reach",
        "robots/k1207i.toml",
        "--failed",
        "1",
        "--target",
        "0.5,0.3,0.4",
        "--json",
    ]));
    assert_eq!(
        v["modes"],
        serde_json::json!(["locking", "locked", "free-swinging", "switching"])
    );
    assert_eq!(v["locked"]["every_lock_value"], true);
    assert!(number(&v["switching"]["plan"]["hand_error"]) < 1e-6);
    // Joint 7's swing angle is undefined everywhere (Eq. 7): no free swinging, no K_7.
    let v = json(&swingarm(&[
        "reach",
        "robots/k1207i.toml",
        "--failed",
        "7",
        "--target",
        "0.5,0.3,0.4",
        "--json",
    ]));
    assert_eq!(v["modes"], serde_json::json!(["locking", "locked"]));
    assert_eq!(v["switching"]["k_segments"], serde_json::json!([]));
}

#[test]
fn bad_arguments_are_refused_with_their_names() {
    for (args, expected) in [
        (vec!["--failed", "0", "--target", "1,0"], "--failed"),
        (vec!["--failed", "4", "--target", "1,0"], "--failed"),
        (vec!["--failed", "1", "--target", "1,0,0,0"], "--target"),
        (vec!["--failed", "1", "--target", "1e9,0"], "--target"),
        (vec!["--failed", "1", "--target", "nan,0"], "--target"),
        (
            vec!["--failed", "1", "--target", "1,0", "--start", "0,0"],
            "--start",
        ),
    ] {
        let mut all = vec!["reach", "robots/planar3r.toml"];
        all.extend(args.iter().copied());
        let out = swingarm(&all);
        assert!(!out.status.success(), "{all:?}");
        assert!(stderr(&out).contains(expected), "{all:?}: {}", stderr(&out));
    }
    let out = swingarm(&[
        "reach",
        "robots/missing.toml",
        "--failed",
        "1",
        "--target",
        "1,0",
    ]);
    assert!(!out.status.success() && stderr(&out).contains("missing.toml"));
}

/// The switching planner keeps every joint within its limits while it chooses the lock
/// value: on the K-1207i it plans to a target after joint 4 or joint 6 fails, where a
/// limit checked only after planning refused the only candidate it planned with.
#[test]
fn the_k1207i_plans_within_its_limits_after_joints_4_and_6_fail() {
    for joint in ["1", "3", "4", "6"] {
        let out = swingarm(&[
            "reach",
            "robots/k1207i.toml",
            "--failed",
            joint,
            "--target",
            "0.4,0.3,0.6",
            "--json",
        ]);
        let v = json(&out);
        let plan = &v["switching"]["plan"];
        assert!(
            !plan.is_null(),
            "joint {joint}: {}",
            v["switching"]["plan_error"]
        );
        assert!(number(&plan["hand_error"]) < 1e-6, "joint {joint}");
    }
}

#[test]
fn k1207i_joint_5_plans_from_a_witness_inside_the_limits() {
    // Home's plan drives joint 6 past its upper limit; a switching witness well inside
    // the limits gives a plan (issue 22 §3).
    let v = json(&swingarm(&[
        "reach",
        "robots/k1207i.toml",
        "--failed",
        "5",
        "--target",
        "0.5,0.3,0.4",
        "--json",
    ]));
    assert_eq!(v["reachable"], true);
    let interior = v["switching"]["interior"]
        .as_array()
        .cloned()
        .unwrap_or_default();
    assert!(!interior.is_empty() && interior.len() <= 4, "{interior:?}");
    let plan = &v["switching"]["plan"];
    assert!(
        number(&plan["hand_error"]) < 1e-6,
        "{}",
        v["switching"]["plan_error"]
    );
    let start = v["switching"]["plan_start"].clone();
    assert!(
        interior.contains(&start),
        "{start} is one of the interior witnesses"
    );
}
