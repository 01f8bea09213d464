//! Fig. 5 (Sec. 6.1.2): the planar arm, joint 1 failed and locked, W = diag(9, 4, 1)
//! (Eq. 48), reaches (−2.5, 0) by switching: zero the swing angle locked (Eq. 29),
//! release, move joint 1 free-swinging (Eq. 32), lock, approach (Eq. 21).
//!
//! The admissible lock values: the hand reaches (−2.5, 0) only if cos q1 ≤ −13/20, and
//! q1 must lie in K_1 = [atan(3/4) − π, −atan(3/4)] (Sec. 6.1.1, whose printed upper end
//! −atan(−3/4) is a misprint: physics and Fig. 4's 19.8 m² give −atan(3/4)). So
//! q1 ∈ [atan(3/4) − π, acos(13/20) − π] = [−2.4981, −2.2784]; the paper's printed
//! interval is garbled.

#![allow(clippy::panic, reason = "a test fails by panicking")]

mod common;

use common::joint_one;
use nalgebra::Vector3;
use swingarm::failure::{Mode, Weight};
use swingarm::plan::{BrakeEvent, LockChoice, PlanError, PlanOptions, plan_switching};
use swingarm::{Config, SwingAngles};
use swingarm_generated::Planar3R;

fn k1() -> LockChoice {
    LockChoice::Within {
        lower: (0.75f64).atan() - std::f64::consts::PI,
        upper: -(0.75f64).atan(),
    }
}

#[test]
fn fig_5_reaches_the_target_from_several_starts() {
    let weight = Weight::from_diagonal(&Vector3::new(9.0, 4.0, 1.0)); // Eq. 48
    let target = Vector3::new(-2.5, 0.0, 0.0);
    let admissible = (
        (0.75f64).atan() - std::f64::consts::PI,
        (13.0f64 / 20.0).acos() - std::f64::consts::PI,
    );
    for start in [
        [-1.2, 0.4, 0.3],
        [-0.9, -0.5, 1.0],
        [-2.0, 1.0, -0.5],
        [-1.6, 0.1, 0.1],
        [-0.8, 1.2, 0.9],
    ] {
        let start = Config::<3>::from(start);
        let swing = Planar3R.swing_angle(joint_one(), &start).angle();
        assert!(
            swing.abs() > 1e-3,
            "start {start:?} should have a non-zero swing angle"
        );
        let plan = plan_switching(
            &Planar3R,
            joint_one(),
            &start,
            target,
            &weight,
            k1(),
            &PlanOptions::default(),
        )
        .unwrap_or_else(|why| panic!("no plan from {start:?}: {why}"));
        assert!(
            plan.hand_error < 1e-3,
            "from {start:?}: hand ends {} m from the target",
            plan.hand_error
        );
        assert!(
            admissible.0 <= plan.lock_value && plan.lock_value <= admissible.1,
            "from {start:?}: q1 locked at {} outside [{}, {}]",
            plan.lock_value,
            admissible.0,
            admissible.1
        );
        // The three steps of Fig. 5, with the brake released only at zero swing angle.
        assert_eq!(plan.steps.len(), 3);
        assert!(matches!(plan.steps[0].mode, Mode::Locked { at } if at == start[0]));
        match plan.steps[0].brake_after {
            Some(BrakeEvent::Release { swing_angle }) => {
                assert!(swing_angle.abs() < 1e-6, "released at θ̂_1 = {swing_angle}")
            }
            other => panic!("step 1 must end releasing the brake, not {other:?}"),
        }
        assert_eq!(plan.steps[1].mode, Mode::FreeSwinging);
        for q in &plan.steps[1].path {
            let swing = Planar3R.swing_angle(joint_one(), q).angle();
            assert!(swing.abs() < 1e-6, "free-swinging with θ̂_1 = {swing}");
        }
        assert_eq!(
            plan.steps[1].brake_after,
            Some(BrakeEvent::Apply {
                at: plan.lock_value
            })
        );
        for q in &plan.steps[2].path {
            assert_eq!(q[0], plan.lock_value, "step 3 keeps joint 1 locked");
        }
    }
}

#[test]
fn an_unreachable_target_is_an_error_not_a_plan() {
    let weight = Weight::from_diagonal(&Vector3::new(9.0, 4.0, 1.0));
    // (0, 3.5) is out of the arm's reach whatever joint 1 does.
    let result = plan_switching(
        &Planar3R,
        joint_one(),
        &Config::<3>::new(-1.2, 0.4, 0.3),
        Vector3::new(0.0, 3.5, 0.0),
        &weight,
        k1(),
        &PlanOptions::default(),
    );
    assert!(
        matches!(result, Err(PlanError::Unreachable { joint: 1, .. })),
        "{result:?}"
    );
    let message = result.err().map(|e| e.to_string()).unwrap_or_default();
    assert!(message.contains("joint 1"), "{message}");
}

#[test]
fn options_and_inputs_out_of_range_are_errors() {
    // Each used to panic in `clamp` or overflow; each is now an error naming the parameter.
    let weight = Weight::from_diagonal(&Vector3::new(9.0, 4.0, 1.0));
    let start = Config::from([-1.2, 0.4, 0.3]);
    let target = Vector3::new(-2.5, 0.0, 0.0);
    let default = PlanOptions::default();
    let iterations = swingarm::failure::Tolerances {
        max_iterations: usize::MAX,
        ..default.tolerances
    };
    let options = [
        (
            PlanOptions {
                swing_step: -0.02,
                ..default
            },
            "PlanOptions::swing_step",
        ),
        (
            PlanOptions {
                swing_step: f64::NAN,
                ..default
            },
            "PlanOptions::swing_step",
        ),
        (
            PlanOptions {
                joint_step: 0.0,
                ..default
            },
            "PlanOptions::joint_step",
        ),
        (
            PlanOptions {
                candidates: usize::MAX,
                ..default
            },
            "PlanOptions::candidates",
        ),
        (
            PlanOptions {
                approach_samples: 0,
                ..default
            },
            "PlanOptions::approach_samples",
        ),
        (
            PlanOptions {
                tolerances: iterations,
                ..default
            },
            "Tolerances::max_iterations",
        ),
    ];
    let plan = |start: &Config<3>, target, lock, options: &PlanOptions| {
        plan_switching(
            &Planar3R,
            joint_one(),
            start,
            target,
            &weight,
            lock,
            options,
        )
    };
    for (options, name) in options {
        match plan(&start, target, k1(), &options) {
            Err(PlanError::Parameter(p)) => {
                assert_eq!(p.name, name);
                assert!(p.to_string().starts_with(name), "{p}");
            }
            other => panic!("{name}: {other:?}"),
        }
    }
    let inputs = [
        (
            Config::from([f64::NAN, 0.4, 0.3]),
            target,
            k1(),
            "plan_switching start",
        ),
        (
            start,
            Vector3::new(1e300, 0.0, 0.0),
            k1(),
            "plan_switching target",
        ),
        (
            start,
            target,
            LockChoice::Value(f64::NAN),
            "LockChoice lower",
        ),
    ];
    for (start, target, lock, name) in inputs {
        match plan(&start, target, lock, &default) {
            Err(PlanError::Parameter(p)) => assert_eq!(p.name, name),
            other => panic!("{name}: {other:?}"),
        }
    }
    // A chain with NaN limits, built by hand.
    let mut chain = *swingarm::Arm::chain(&Planar3R);
    chain.links[1].limits = swingarm::JointLimits::Range {
        lower: f64::NAN,
        upper: f64::NAN,
    };
    let broken = swingarm::Reference::new("Broken", chain);
    let planned = plan_switching(
        &broken,
        joint_one(),
        &start,
        target,
        &weight,
        k1(),
        &default,
    );
    assert!(
        matches!(
            planned,
            Err(PlanError::Chain(swingarm::ChainError::Limits {
                joint: 2,
                ..
            }))
        ),
        "{planned:?}"
    );
}
