//! Single-mode kinematics (Sec. 3) and the switches' building blocks (Sec. 4) on both
//! bundled robots: the reduced Jacobians and weights of Eqs. 21–27, the resolved rates,
//! the errors callers match on, Eq. 30 against the gravity torque, and the brake.

#![allow(clippy::panic, reason = "a test fails by panicking")]

mod common;

use common::{Sampler, reference};
use nalgebra::{SVector, Vector3};
use swingarm::failure::{
    FailedJoint, FailureError, FailureKinematics, Mode, Task, Weight, free_weight, locked_weight,
    rates_for_swing_rate, reduced_gradient, swing_from_torque,
};
use swingarm::trajectory::{HandPath, Polyline, Trapezoid};
use swingarm::{Arm, Config, Joint, Kinematics, Reference, SwingAngles};
use swingarm_generated::Planar3R;

/// A symmetric positive-definite weight with off-diagonal terms.
fn weight<const N: usize>() -> Weight<N> {
    Weight::from_fn(|r, c| {
        if r == c {
            2.0 + r as f64
        } else {
            0.3 / (1.0 + (r + c) as f64)
        }
    })
}

fn velocity(sampler: &mut Sampler) -> SVector<f64, 6> {
    SVector::from_fn(|_, _| sampler.between(-1.0, 1.0))
}

/// Eqs. 21–27 at random configurations: the rates give the requested hand velocity, the
/// failed joint's rate is 0 (locked) or `ⁱ∇θ̂ᵀ ⁱq̇` (Eq. 24), and the induced weights
/// measure the rates as `W` does.
fn check_modes<const N: usize>(arm: &Reference<N>, task: Task, seed: u64) {
    let mut sampler = Sampler::new(seed);
    let limits = arm.chain().limits();
    let w = weight::<N>();
    let mut checked = 0;
    for _ in 0..100 {
        let q = sampler.config(&limits);
        let xdot = match task {
            Task::Position => {
                let v = velocity(&mut sampler);
                SVector::<f64, 6>::new(v[0], v[1], 0.0, 0.0, 0.0, 0.0)
            }
            Task::Pose => velocity(&mut sampler),
        };
        for joint in Joint::<N>::all() {
            let i = joint.index();
            let Ok(gradient) = arm.swing_gradient_of(joint, &q) else {
                continue;
            };
            for mode in [Mode::Locked { at: q[i] }, Mode::FreeSwinging] {
                let failed = FailedJoint { joint, mode };
                let rates = match arm.failure_rates(&failed, &q, &w, task, &xdot, None) {
                    Ok(rates) => rates,
                    // Near singular configurations a 6-D task may be out of reach.
                    Err(FailureError::RankDeficient { .. }) => continue,
                    Err(other) => panic!("{joint} {mode:?} at {q:?}: {other}"),
                };
                let achieved = arm.jacobian(&q) * rates;
                let rows = if task == Task::Position { 2 } else { 6 };
                for r in 0..rows {
                    assert!(
                        (achieved[r] - xdot[r]).abs() < 1e-8 * (1.0 + xdot.norm()),
                        "{joint} {mode:?}: row {r}"
                    );
                }
                let g = reduced_gradient(&gradient, joint);
                let mut healthy = rates;
                healthy[i] = 0.0;
                match mode {
                    Mode::Locked { .. } => {
                        assert_eq!(rates[i], 0.0);
                        let induced = locked_weight(&w, joint);
                        assert!(
                            ((healthy.transpose() * induced * healthy)[0]
                                - (rates.transpose() * w * rates)[0])
                                .abs()
                                < 1e-9
                        );
                    }
                    Mode::FreeSwinging => {
                        assert!((rates[i] - g.dot(&healthy)).abs() < 1e-12, "Eq. 24");
                        let induced = free_weight(&w, joint, &gradient);
                        let measured = (healthy.transpose() * induced * healthy)[0]
                            - (healthy[i] * healthy[i]);
                        let full = (rates.transpose() * w * rates)[0];
                        assert!(
                            (measured - full).abs() < 1e-9 * (1.0 + full),
                            "Eq. 27: {measured} vs {full}"
                        );
                        assert!(
                            free_weight(&w, joint, &gradient).cholesky().is_some(),
                            "ⁱŴ is positive definite"
                        );
                    }
                }
                checked += 1;
            }
        }
    }
    assert!(checked > 100, "only {checked} cases checked");
}

#[test]
fn planar_arm_position_task_in_both_modes() {
    check_modes(&reference::<3>("planar3r.toml"), Task::Position, 21);
}

#[test]
fn k1207i_full_pose_task_in_both_modes() {
    check_modes(&reference::<7>("k1207i.toml"), Task::Pose, 26);
}

#[test]
fn null_space_motion_keeps_the_hand_velocity() {
    let arm = reference::<7>("k1207i.toml");
    let q = Config::<7>::from([0.3, -1.2, -2.0, -1.5, 0.4, -1.0, 0.2]);
    let failed = FailedJoint {
        joint: Joint::new(4).expect("joint 4"),
        mode: Mode::Locked { at: q[3] },
    };
    let xdot = SVector::<f64, 6>::new(0.1, -0.2, 0.05, 0.0, 0.0, 0.0);
    let z = Config::<7>::from([1.0, -1.0, 0.5, 0.3, 0.2, -0.4, 0.7]);
    let plain = arm.failure_rates(
        &failed,
        &q,
        &Weight::identity(),
        Task::Position,
        &xdot,
        None,
    );
    let with_null = arm.failure_rates(
        &failed,
        &q,
        &Weight::identity(),
        Task::Position,
        &xdot,
        Some(&z),
    );
    let (Ok(plain), Ok(with_null)) = (plain, with_null) else {
        panic!("rates must exist here")
    };
    let jacobian = arm.jacobian(&q).fixed_rows::<3>(0).into_owned();
    assert!((jacobian * with_null - jacobian * plain).norm() < 1e-10);
    assert!(
        (with_null - plain).norm() > 1e-3,
        "the null-space motion moves the joints"
    );
    assert_eq!(with_null[3], 0.0, "the locked joint stays");
    // Minimum norm: the plain rates are the shortest.
    assert!(plain.norm() < with_null.norm());
}

#[test]
fn errors_are_values_the_caller_can_match() {
    let planar = reference::<3>("planar3r.toml");
    let q = Config::<3>::new(-1.2, 0.4, 0.3);
    let one = Joint::<3>::new(1).expect("joint 1");
    let locked = FailedJoint {
        joint: one,
        mode: Mode::Locked { at: q[0] },
    };
    let up = SVector::<f64, 6>::new(0.0, 0.0, 1.0, 0.0, 0.0, 0.0);
    // The planar arm cannot move its hand out of its plane.
    let result = planar.failure_rates(&locked, &q, &Weight::identity(), Task::Position, &up, None);
    assert!(
        matches!(result, Err(FailureError::RankDeficient { residual }) if (residual - 1.0).abs() < 1e-9),
        "{result:?}"
    );
    // An indefinite weight.
    let bad = Weight::from_diagonal(&Vector3::new(1.0, -1.0, 1.0));
    let result = planar.failure_rates(&locked, &q, &bad, Task::Position, &SVector::zeros(), None);
    assert_eq!(result, Err(FailureError::IndefiniteWeight));
    // Eq. 29 needs a non-zero reduced gradient.
    assert_eq!(
        rates_for_swing_rate(&Weight::<3>::identity(), &SVector::zeros(), 0.1),
        Err(FailureError::ZeroReducedGradient)
    );
    // Joint 7 of the K-1207i has no swing-angle gradient (Eq. 7 everywhere).
    let k = reference::<7>("k1207i.toml");
    let seven = FailedJoint {
        joint: Joint::new(7).expect("joint 7"),
        mode: Mode::FreeSwinging,
    };
    let result = k.failure_rates(
        &seven,
        &Config::<7>::zeros(),
        &Weight::identity(),
        Task::Position,
        &SVector::zeros(),
        None,
    );
    assert_eq!(result, Err(FailureError::SwingUndefined));
}

/// The holding torque of joint `i`, `g_i = ∂V/∂q_i` (Eq. 9's gravity term), by central
/// differences of the potential energy `V = Σ m_k g·c_k` (g upward).
fn gravity_torque<const N: usize>(arm: &Reference<N>, q: &Config<N>, i: usize) -> f64 {
    let potential = |q: &Config<N>| -> f64 {
        let g = Vector3::from(arm.chain().gravity_up);
        arm.frames(q)
            .iter()
            .zip(arm.chain().links.iter())
            .map(|(frame, link)| {
                let rotation = nalgebra::Matrix3::from(frame.rotation).transpose();
                let com = Vector3::from(frame.translation) + rotation * Vector3::from(link.com);
                link.mass * g.dot(&com)
            })
            .sum()
    };
    let h = 1e-6;
    let (mut plus, mut minus) = (*q, *q);
    plus[i] += h;
    minus[i] -= h;
    (potential(&plus) - potential(&minus)) / (2.0 * h)
}

#[test]
fn eq_30_recovers_the_swing_angle_from_the_gravity_torque() {
    let planar = reference::<3>("planar3r.toml");
    let k1207i = reference::<7>("k1207i.toml");
    let mut sampler = Sampler::new(30);
    let mut checked = 0;
    for _ in 0..50 {
        checked += check_torque(&planar, &sampler.config(&planar.chain().limits()));
        checked += check_torque(&k1207i, &sampler.config(&k1207i.chain().limits()));
    }
    assert!(checked > 80, "only {checked} joints had |θ̂| < 1.4");
}

/// Eq. 30 at every joint of `q` with a small enough swing angle; returns how many.
fn check_torque<const N: usize>(arm: &Reference<N>, q: &Config<N>) -> usize {
    let mut checked = 0;
    for joint in Joint::<N>::all() {
        let theta = arm.swing_angle(joint, q).angle();
        if theta.abs() >= 1.4 || arm.swing_angle(joint, q).is_axis_aligned() {
            continue;
        }
        let terms = arm.swing_terms(joint, q);
        let stiffness = terms.u1.hypot(terms.u2);
        let torque = gravity_torque(arm, q, joint.index());
        let recovered =
            swing_from_torque(torque, stiffness).unwrap_or_else(|why| panic!("{joint}: {why}"));
        assert!(
            (recovered - theta).abs() < 1e-6,
            "{joint} at {q:?}: Eq. 30 gives {recovered}, θ̂ = {theta}"
        );
        checked += 1;
    }
    checked
}

#[test]
fn the_brake_releases_only_at_zero_swing_angle() {
    let arm = reference::<3>("planar3r.toml");
    let one = Joint::<3>::new(1).expect("joint 1");
    let tilted = Config::<3>::new(-1.2, 0.4, 0.3);
    let mut failed = FailedJoint {
        joint: one,
        mode: Mode::Locked { at: tilted[0] },
    };
    let refused = arm.release_brake(&mut failed, &tilted, 1e-6);
    assert!(
        matches!(refused, Err(FailureError::SwingTooLarge { .. })),
        "{refused:?}"
    );
    assert_eq!(
        failed.mode,
        Mode::Locked { at: tilted[0] },
        "a refused release leaves the joint locked"
    );
    let hanging = Config::<3>::new(-std::f64::consts::FRAC_PI_2, 0.0, 0.0);
    assert_eq!(arm.release_brake(&mut failed, &hanging, 1e-6), Ok(()));
    assert_eq!(failed.mode, Mode::FreeSwinging);
    arm.apply_brake(&mut failed, &tilted);
    assert_eq!(
        failed.mode,
        Mode::Locked { at: -1.2 },
        "applying the brake freezes q_i"
    );
    assert_eq!(
        swing_from_torque(20.0, 10.0),
        Err(FailureError::TorqueOutOfRange { ratio: -2.0 })
    );
    // A swing angle that is not finite never releases the brake (NaN compares false
    // with any tolerance); nor has it a gradient.
    let spoiled = common::degraded::Degraded {
        arm: Planar3R,
        spoil: common::degraded::Spoil::ValueAbove2,
    };
    let beyond = Config::<3>::new(-1.2, 2.5, 0.3);
    let mut failed = FailedJoint {
        joint: one,
        mode: Mode::Locked { at: -1.2 },
    };
    let refused = spoiled.release_brake(&mut failed, &beyond, 1e-6);
    assert_eq!(refused, Err(FailureError::SwingUndefined));
    assert_eq!(failed.mode, Mode::Locked { at: -1.2 });
    let gradient = spoiled.swing_gradient_of(one, &beyond);
    assert_eq!(gradient, Err(FailureError::SwingUndefined));
}

#[test]
fn trapezoid_and_polyline() {
    let profile = Trapezoid::new(10.0).expect("valid");
    assert_eq!(profile.progress(0.0), 0.0);
    assert!((profile.progress(10.0) - 1.0).abs() < 1e-15);
    assert!(
        (profile.progress(5.0) - 0.5).abs() < 1e-12,
        "symmetric profile"
    );
    // Speed is the derivative of progress; constant in the middle 60 %.
    for t in [1.0, 2.0, 3.0, 7.0, 9.5] {
        let numeric = (profile.progress(t + 1e-6) - profile.progress(t - 1e-6)) / 2e-6;
        assert!((numeric - profile.speed(t)).abs() < 1e-6, "t = {t}");
    }
    assert_eq!(profile.speed(3.0), profile.speed(7.0));
    assert!(Trapezoid::new(0.0).is_err() && Trapezoid::with_fractions(1.0, 0.7, 0.5).is_err());
    let corners = [
        Vector3::new(0.0, 0.0, 0.0),
        Vector3::new(1.0, 0.0, 0.0),
        Vector3::new(1.0, 2.0, 0.0),
    ];
    let path = Polyline { points: &corners };
    assert_eq!(path.length(), 3.0);
    assert_eq!(path.point(0.5), Vector3::new(0.5, 0.0, 0.0));
    assert_eq!(path.point(2.0), Vector3::new(1.0, 1.0, 0.0));
    assert_eq!(path.point(9.0), corners[2]);
}
