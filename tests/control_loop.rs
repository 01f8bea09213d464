//! The failure-tolerant controller end to end (Sec. 4, Fig. 5; Sec. 6.1.3; Sec. 6.2 with
//! Table 5): at 1 kHz on the generated code, a joint fails and the hand still reaches the
//! target (the loop's allocations and step times: `tests/control_alloc.rs`).

#![allow(clippy::panic, reason = "a test fails by panicking")]

use swingarm::Config;
use swingarm::control::scenario::{
    K1207I_JOINT2, PLANAR_FIG5, PLANAR_LINE, Scenario, ScenarioError, Timeline, lock_ranges,
};
use swingarm::control::{ControlError, Controller, Event, LockRange, Settings};
use swingarm::failure::FailureKinematics;
use swingarm_generated::{K1207i, Planar3R};

/// `K_1` of the planar arm, `[atan(3/4) − π, −atan(3/4)]` (Sec. 6.1.1; the paper's
/// `−atan(−3/4)` is a misprint), and full ranges for joints 2 and 3.
fn planar_ranges() -> [Option<LockRange>; 3] {
    let pi = std::f64::consts::PI;
    let full = Some(LockRange {
        lower: -pi,
        upper: pi,
    });
    [
        Some(LockRange {
            lower: 0.75f64.atan() - pi,
            upper: -0.75f64.atan(),
        }),
        full,
        full,
    ]
}

fn run<A: FailureKinematics<N>, const N: usize>(
    arm: &A,
    scenario: &Scenario<N>,
    ranges: [Option<LockRange>; N],
) -> Timeline<N> {
    scenario
        .run(arm, ranges, 0.05)
        .unwrap_or_else(|why| panic!("{}: {why}", scenario.name))
}

/// The events in order, without their data.
fn names<const N: usize>(timeline: &Timeline<N>) -> Vec<&'static str> {
    timeline
        .events
        .iter()
        .map(|record| match record.event {
            Event::FailureDetected { .. } => "detected",
            Event::LockChosen { .. } => "lock chosen",
            Event::Released { .. } => "released",
            Event::Locked { .. } => "locked",
            Event::Arrived { .. } => "arrived",
            Event::Fault(_) => "fault",
        })
        .collect()
}

/// The lock value the brake finally holds.
fn locked_at<const N: usize>(timeline: &Timeline<N>) -> f64 {
    timeline
        .events
        .iter()
        .find_map(|record| match record.event {
            Event::Locked { at, .. } => Some(at),
            _ => None,
        })
        .unwrap_or(f64::NAN)
}

/// Checks a recovered run: the plan's events in order, the failure found within 20 ms in
/// the right joint, the hand at the target.
fn check_recovery<const N: usize>(timeline: &Timeline<N>, failed: usize) {
    assert_eq!(
        names(timeline),
        ["detected", "lock chosen", "released", "locked", "arrived"]
    );
    let (t, detected) = (timeline.events[0].t, timeline.events[0].event);
    let Event::FailureDetected { joint, .. } = detected else {
        panic!("{detected:?}")
    };
    assert_eq!(joint.number(), failed, "the failed joint is the one found");
    assert!(
        (timeline.failure_time..timeline.failure_time + 0.02).contains(&t),
        "detected at {t} s"
    );
    assert!(
        timeline.hand_error < 1e-6,
        "hand error {}",
        timeline.hand_error
    );
}

#[test]
fn planar_arm_fails_locked_and_reaches_the_fig_5_target() {
    let timeline = run(&Planar3R, &PLANAR_FIG5, planar_ranges());
    check_recovery(&timeline, 1);
    let lock = locked_at(&timeline);
    // Fig. 5: the target (−2.5, 0) is reachable with q1 locked where cos q1 ≤ −13/20
    // (the hand reaches 2 m beyond joint 2), within K_1.
    assert!((-2.4981..=-2.2784).contains(&lock), "locked at {lock}");
}

#[test]
fn planar_arm_fails_free_swinging_on_the_sec_6_1_3_line() {
    let timeline = run(&Planar3R, &PLANAR_LINE, planar_ranges());
    check_recovery(&timeline, 1);
    let lock = locked_at(&timeline);
    assert!(
        (-2.4981..=-0.6435).contains(&lock),
        "locked at {lock} in K_1"
    );
    // Free-swinging, the failed joint's brake is off and its swing angle stays small.
    let free: Vec<_> = timeline
        .records
        .iter()
        .filter(|r| r.phase == "swinging")
        .collect();
    assert!(!free.is_empty() && free.iter().all(|r| !r.braked));
    assert!(free.iter().all(|r| r.swing_angle.abs() < 0.05));
}

#[test]
fn k1207i_recovers_joint_2_inside_table_5s_k2() {
    let ranges = lock_ranges(&K1207i);
    let k2 = ranges[1].unwrap_or_else(|| panic!("K_2 is not empty"));
    // Table 5: K_2 = [−2.2801, −1.2477] (printed −1.2476; it is −1.24767).
    assert!(
        (k2.lower + 2.2801).abs() < 1e-4 && (k2.upper + 1.2477).abs() < 1e-4,
        "{k2:?}"
    );
    let timeline = run(&K1207i, &K1207I_JOINT2, ranges);
    check_recovery(&timeline, 2);
    let lock = locked_at(&timeline);
    assert!((k2.lower..=k2.upper).contains(&lock), "locked at {lock}");
}

#[test]
fn an_unreachable_target_is_a_fault_not_a_panic() {
    let far = Scenario {
        target: [-3.5, 0.0, 0.0],
        duration: 2.0,
        ..PLANAR_FIG5
    };
    // The healthy arm cannot reach 3.5 m either: its line fails first.
    let error = far.run(&Planar3R, planar_ranges(), 0.05);
    assert!(
        matches!(error, Err(ScenarioError::Control { .. })),
        "{error:?}"
    );
    let no_range = PLANAR_FIG5.run(&Planar3R, [None; 3], 0.05);
    let Err(ScenarioError::Control { error, .. }) = no_range else {
        panic!("{no_range:?}")
    };
    assert_eq!(error, ControlError::NoRange { joint: 1 });
    assert!(error.to_string().contains("joint 1"), "{error}");
}

#[test]
fn bad_settings_are_errors() {
    let settings = Settings {
        period: 0.0,
        ..Settings::default()
    };
    let start = Config::from(PLANAR_FIG5.start);
    let made = Controller::new(
        &Planar3R,
        settings,
        planar_ranges(),
        &start,
        PLANAR_FIG5.target.into(),
        1.0,
    );
    assert!(
        matches!(made, Err(ControlError::Invalid { what }) if what.contains("period")),
        "{made:?}"
    );
    let nan = Controller::new(
        &Planar3R,
        Settings::default(),
        planar_ranges(),
        &start,
        [f64::NAN, 0.0, 0.0].into(),
        1.0,
    );
    assert!(matches!(nan, Err(ControlError::Invalid { .. })), "{nan:?}");
}
