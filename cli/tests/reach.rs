//! `swingarm reach` as a user runs it: Sec. 6.1.2's target after joint 1 of the planar
//! arm fails (reachable by switching, with a plan), a target beyond the reach (the
//! nearest point instead), a spatial arm, the JSON shape, plans within the K-1207i's
//! limits (Table 3), a target reachable locked where the joint failed, and arguments
//! refused.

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
    // Home puts q1 at the middle of K_1, −π/2, where the target is not reachable locked.
    let here = &v["locked"]["where_failed"];
    assert!((number(&here["value"]) + std::f64::consts::FRAC_PI_2).abs() < 1e-12);
    assert_eq!(here["reaches"], false);
    assert!(here["plan"].is_null() && here["plan_error"].is_null());
    let text = stdout(&swingarm(&[
        "reach",
        "robots/planar3r.toml",
        "--failed",
        "1",
        "--target",
        "-2.5,0",
    ]));
    assert!(
        text.contains("reachable: locked, switching")
            && text.contains("plan:")
            && text.contains("not reachable locked at q1 = -1.570796: switching needed"),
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
fn k1207i_joint_5_plans_from_home_within_the_limits() {
    // Eq. 29 alone drove joint 6 past its upper limit from home; with the limits avoided
    // in its null space (and saturated short of them) home gives a plan (issue 22 §3).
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
    // Home: 0, or mid-range where 0 is within 0.3 rad of a limit (joints 2, 3, 4).
    let home = TABLE_3.map(|[lower, upper]| {
        if lower + 0.3 < 0.0 && 0.3 < upper {
            0.0
        } else {
            0.5 * (lower + upper)
        }
    });
    let start = numbers(&v["switching"]["plan_start"]);
    assert_eq!(start.len(), 7);
    let apart = start.iter().zip(home).map(|(a, b)| (a - b).abs());
    assert!(apart.fold(0.0, f64::max) < 1e-12, "{start:?}");
    within_table_3(plan, 0.0);
}

/// The K-1207i's joint limits, Table 3 (rad), `[lower, upper]`.
#[allow(
    clippy::approx_constant,
    reason = "Table 3's limits as printed, to four decimals; they are not pi"
)]
const TABLE_3: [[f64; 2]; 7] = [
    [-3.1410, 3.1410],
    [-3.0510, -0.0543],
    [-6.2800, 0.0],
    [-3.0510, 0.0],
    [-6.28, 6.28],
    [-2.967, 0.61],
    [-6.28, 6.28],
];

/// The numbers of a JSON array.
fn numbers(v: &serde_json::Value) -> Vec<f64> {
    v.as_array()
        .map(|a| a.iter().map(number).collect())
        .unwrap_or_default()
}

/// The least distance of a joint to one of its Table 3 limits over `steps`' paths (rad).
fn clearance(steps: &[serde_json::Value]) -> f64 {
    steps
        .iter()
        .flat_map(|step| step["path"].as_array().cloned().unwrap_or_default())
        .flat_map(|q| {
            numbers(&q)
                .into_iter()
                .zip(TABLE_3)
                .map(|(x, [lower, upper])| (x - lower).min(upper - x))
                .collect::<Vec<_>>()
        })
        .fold(f64::INFINITY, f64::min)
}

/// Every configuration of `plan` at least `margin` inside Table 3's limits.
fn within_table_3(plan: &serde_json::Value, margin: f64) {
    let steps = plan["steps"].as_array().cloned().unwrap_or_default();
    assert!(!steps.is_empty(), "{plan}");
    let least = clearance(&steps);
    assert!(
        least >= margin,
        "a joint comes within {least} rad of a limit"
    );
}

/// Joint 2 fails: from home every lock value's Eq. 29 drove joint 3 or 4 past its upper
/// limit 0. With the limits avoided in the task's null space and saturated 0.05 rad
/// short of them, steps 1 and 2 keep every joint that far inside Table 3's limits; step 3
/// (here a joint-space line to a witness cleared of the limits on the target) too; and the
/// target is reachable locked where the joint failed.
#[test]
fn k1207i_joint_2_plans_within_its_limits_and_reaches_locked_where_it_failed() {
    let args = [
        "reach",
        "robots/k1207i.toml",
        "--failed",
        "2",
        "--target",
        "0.5,0.3,0.4",
    ];
    let mut with_json = args.to_vec();
    with_json.push("--json");
    let v = json(&swingarm(&with_json));
    let plan = &v["switching"]["plan"];
    assert!(!plan.is_null(), "{}", v["switching"]["plan_error"]);
    assert_eq!(plan["steps"].as_array().map(Vec::len), Some(3));
    assert!(number(&plan["hand_error"]) < 1e-9);
    within_table_3(plan, 0.05 - 1e-12);
    // Home has q2 at the middle of K_2, inside the run of lock values that reach it.
    let here = &v["locked"]["where_failed"];
    assert_eq!(here["reaches"], true);
    let locked = &here["plan"];
    assert_eq!(locked["steps"].as_array().map(Vec::len), Some(1));
    assert_eq!(locked["steps"][0]["mode"], "locked");
    assert!(number(&locked["hand_error"]) < 1e-9);
    within_table_3(locked, 0.0);
    let value = number(&here["value"]);
    let path = locked["steps"][0]["path"]
        .as_array()
        .cloned()
        .unwrap_or_default();
    assert!(
        path.iter().all(|q| number(&q[1]) == value),
        "q2 stays locked"
    );
    let text = stdout(&swingarm(&args));
    assert!(
        text.contains("reachable locked where it failed (q2 = ")
            && text.contains("1 step, no switching")
            && text.contains("plan:          3 steps"),
        "{text}"
    );
}

/// Joint 4 fails: step 3's straight hand line would leave the limits, and the witness its
/// joint-space line ended at had joint 6 on its upper limit (0.61 rad). Cleared of the
/// limits on the target first, every step keeps every joint 0.05 rad inside Table 3's
/// limits.
#[test]
fn k1207i_joint_4_plan_ends_clear_of_the_limits() {
    let v = json(&swingarm(&[
        "reach",
        "robots/k1207i.toml",
        "--failed",
        "4",
        "--target",
        "0.5,0.3,0.4",
        "--json",
    ]));
    let plan = &v["switching"]["plan"];
    assert!(!plan.is_null(), "{}", v["switching"]["plan_error"]);
    assert!(number(&plan["hand_error"]) < 1e-9);
    within_table_3(plan, 0.05 - 1e-12);
}
