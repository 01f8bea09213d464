//! Sec. 6.1.3 kinematically: the planar arm with joint 1 free-swinging traces the line
//! from (−0.75, −2.0) to (−0.75, 0.0) from its natural hanging configuration, and locked
//! tracing keeps the locked joint still (Sec. 3.1).

#![allow(clippy::panic, reason = "a test fails by panicking")]

mod common;

use common::{hanging_start, joint_one, sec_6_1_3_line};
use nalgebra::Vector3;
use swingarm::Config;
use swingarm::failure::{FailedJoint, Mode, Weight};
use swingarm::trajectory::{Segment, Tracer, Trapezoid};
use swingarm_generated::Planar3R;

#[test]
fn hanging_configuration_is_near_the_papers() {
    let q = hanging_start();
    // Sec. 6.1.3 / Fig. 1: links 1–2 nearly in line, link 3 bent back, q ≈ (−1.445, 0.000, −1.680).
    for (k, expected) in [-1.445, 0.000, -1.680].into_iter().enumerate() {
        assert!(
            (q[k] - expected).abs() < 0.01,
            "q{} = {} vs about {expected}",
            k + 1,
            q[k]
        );
    }
}

#[test]
fn free_swinging_joint_one_traces_the_line_of_sec_6_1_3() {
    let start = hanging_start();
    let line = sec_6_1_3_line();
    let profile = Trapezoid::new(8.0).expect("a valid profile");
    let free = FailedJoint {
        joint: joint_one(),
        mode: Mode::FreeSwinging,
    };
    let weight = Weight::from_diagonal(&Vector3::new(9.0, 4.0, 1.0));
    let mut samples = 0;
    let tracer = Tracer::new(&Planar3R, &line, profile, free, weight, start, 400);
    for sample in tracer.unwrap_or_else(|why| panic!("a valid tracer: {why}")) {
        let sample = sample.unwrap_or_else(|why| panic!("tracing failed: {why}"));
        assert!(
            (sample.hand - sample.target).norm() < 1e-6,
            "t = {}: hand {:?} off the path",
            sample.t,
            sample.hand
        );
        assert!(
            (sample.hand.x + 0.75).abs() < 1e-6,
            "t = {}: hand left the line x = -0.75",
            sample.t
        );
        assert!(
            sample.swing_angle.abs() < 1e-6,
            "t = {}: θ̂_1 = {}",
            sample.t,
            sample.swing_angle
        );
        samples += 1;
    }
    assert_eq!(samples, 401);
}

#[test]
fn locked_joint_one_stays_put_while_tracing() {
    let start = Config::<3>::new(-1.2, 0.6, -1.1);
    let hand = swingarm::Kinematics::hand_pose(&Planar3R, &start).position;
    let line = Segment {
        from: hand,
        to: hand + Vector3::new(0.3, 0.4, 0.0),
    };
    let locked = FailedJoint {
        joint: joint_one(),
        mode: Mode::Locked { at: -1.2 },
    };
    let profile = Trapezoid::new(2.0).expect("a valid profile");
    let tracer = Tracer::new(
        &Planar3R,
        &line,
        profile,
        locked,
        Weight::identity(),
        start,
        100,
    );
    for sample in tracer.unwrap_or_else(|why| panic!("a valid tracer: {why}")) {
        let sample = sample.unwrap_or_else(|why| panic!("tracing failed: {why}"));
        assert_eq!(
            sample.q[0], -1.2,
            "Eq. 20: the locked joint keeps its value"
        );
        assert!((sample.hand - sample.target).norm() < 1e-9);
    }
}
