//! The switching planner (Sec. 4, Sec. 6.1.2, Fig. 5): reach a hand target after a joint
//! has failed by locking it where the target is reachable.
//!
//! From a locked failure the plan has three steps: (1) locked, drive the swing angle to
//! zero with Eq. 29 and release the brake; (2) free-swinging, drive the failed joint to
//! the lock value `ℓ` with Eq. 32 and apply the brake; (3) locked at `ℓ`, move the hand
//! along a straight line to the target with Eq. 21.

use std::fmt;

use nalgebra::{Matrix3, Vector3};

use crate::failure::{
    FailedJoint, FailureError, FailureKinematics, Mode, Task, Tolerances, Weight, locked_weight,
    rates_for_joint_rate, rates_for_swing_rate, reduced_gradient,
};
use crate::joint::Joint;
use crate::traits::{Config, Pose};
use crate::trajectory::{Segment, Tracer, Trapezoid};

/// Where the lock value may be chosen.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum LockChoice {
    /// Exactly this value.
    Value(f64),
    /// Somewhere in `[lower, upper]` (typically `K_i` from the range finder, or a part
    /// of it): the planner tries evenly spaced candidates.
    Within {
        /// Lower end (rad).
        lower: f64,
        /// Upper end (rad).
        upper: f64,
    },
}

/// Step sizes and tolerances of a plan.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PlanOptions {
    /// Tolerances (brake release, hand, Newton steps).
    pub tolerances: Tolerances,
    /// Largest change of the swing angle per sample in step 1 (rad).
    pub swing_step: f64,
    /// Largest change of the failed joint per sample in step 2 (rad).
    pub joint_step: f64,
    /// Samples of the straight-line approach in step 3.
    pub approach_samples: usize,
    /// Candidates tried for a [`LockChoice::Within`].
    pub candidates: usize,
}

impl Default for PlanOptions {
    fn default() -> Self {
        PlanOptions {
            tolerances: Tolerances::default(),
            swing_step: 0.02,
            joint_step: 0.02,
            approach_samples: 100,
            candidates: 61,
        }
    }
}

/// What the brake does at the end of a step.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum BrakeEvent {
    /// Released, with the swing angle it was released at.
    Release {
        /// `θ̂_i` at release (rad).
        swing_angle: f64,
    },
    /// Applied, freezing the joint at `at`.
    Apply {
        /// The locked value (rad).
        at: f64,
    },
}

/// One step of a plan.
#[derive(Clone, Debug, PartialEq)]
pub struct Step<const N: usize> {
    /// The failed joint's mode during the step.
    pub mode: Mode,
    /// The brake event that ends it, if any.
    pub brake_after: Option<BrakeEvent>,
    /// The configurations it passes through, first to last.
    pub path: Vec<Config<N>>,
}

/// A complete plan.
#[derive(Clone, Debug, PartialEq)]
pub struct Plan<const N: usize> {
    /// The failed joint.
    pub failed: Joint<N>,
    /// The value it ends locked at.
    pub lock_value: f64,
    /// The steps, in order.
    pub steps: Vec<Step<N>>,
    /// The final configuration.
    pub final_q: Config<N>,
    /// The final hand position.
    pub final_hand: Vector3<f64>,
    /// Distance from the final hand to the target (m).
    pub hand_error: f64,
}

/// Why there is no plan.
#[derive(Clone, Debug, PartialEq)]
pub enum PlanError {
    /// No candidate lock value lets the failed joint be locked there and the hand reach
    /// the target.
    Unreachable {
        /// The failed joint's number, from 1.
        joint: usize,
        /// The values tried.
        lower: f64,
        /// The values tried.
        upper: f64,
    },
    /// A step failed.
    Step {
        /// Which step, from 1.
        step: usize,
        /// What went wrong.
        error: FailureError,
    },
    /// A healthy joint would leave its limits.
    JointLimit {
        /// The joint's number, from 1.
        joint: usize,
        /// The value it would take.
        value: f64,
    },
}

impl fmt::Display for PlanError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            PlanError::Unreachable {
                joint,
                lower,
                upper,
            } => write!(
                f,
                "the target is unreachable: no lock value of joint {joint} in [{lower:.4}, {upper:.4}] both zeroes its swing angle and lets the hand reach the target"
            ),
            PlanError::Step { step, error } => write!(f, "step {step} failed: {error}"),
            PlanError::JointLimit { joint, value } => write!(
                f,
                "joint {joint} would leave its limits (at {value:.4} rad)"
            ),
        }
    }
}

impl std::error::Error for PlanError {}

/// Plans the three steps from `start`, where `failed` is locked at its current value,
/// to the hand position `target`, with joint-rate weight `weight` (Eq. 48 for Fig. 5).
pub fn plan_switching<A: FailureKinematics<N>, const N: usize>(
    arm: &A,
    failed: Joint<N>,
    start: &Config<N>,
    target: Vector3<f64>,
    weight: &Weight<N>,
    lock: LockChoice,
    options: &PlanOptions,
) -> Result<Plan<N>, PlanError> {
    let i = failed.index();
    let lock_value = choose_lock(arm, failed, start, target, weight, lock, options)?;
    let at = |step: usize| move |error: FailureError| PlanError::Step { step, error };
    // Step 1: locked where it failed, swing angle to zero (Eq. 29), release.
    let mut state = FailedJoint {
        joint: failed,
        mode: Mode::Locked { at: start[i] },
    };
    let first = zero_swing(arm, failed, start, weight, options).map_err(at(1))?;
    let released_at = first.last().copied().unwrap_or(*start);
    let swing_angle = arm.swing_angle(failed, &released_at).angle();
    arm.release_brake(&mut state, &released_at, options.tolerances.release)
        .map_err(at(1))?;
    // Step 2: free-swinging, the failed joint to the lock value (Eq. 32), apply.
    let second =
        move_free_joint(arm, failed, &released_at, lock_value, weight, options).map_err(at(2))?;
    let locked_at = second.last().copied().unwrap_or(released_at);
    arm.apply_brake(&mut state, &locked_at);
    // Step 3: locked, a straight hand line to the target (Eq. 21).
    let from = arm.hand_pose(&locked_at).position;
    let line = Segment { from, to: target };
    let profile = Trapezoid::new(1.0).map_err(|_| PlanError::Step {
        step: 3,
        error: FailureError::NoConvergence { remaining: 0.0 },
    })?;
    let third = Tracer::new(
        arm,
        &line,
        profile,
        state,
        *weight,
        locked_at,
        options.approach_samples,
    )
    .with_tolerances(options.tolerances)
    .map(|sample| sample.map(|s| s.q))
    .collect::<Result<Vec<_>, _>>()
    .map_err(at(3))?;
    let final_q = third.last().copied().unwrap_or(locked_at);
    let final_hand = arm.hand_pose(&final_q).position;
    let steps = vec![
        Step {
            mode: Mode::Locked { at: start[i] },
            brake_after: Some(BrakeEvent::Release { swing_angle }),
            path: first,
        },
        Step {
            mode: Mode::FreeSwinging,
            brake_after: Some(BrakeEvent::Apply { at: locked_at[i] }),
            path: second,
        },
        Step {
            mode: Mode::Locked { at: locked_at[i] },
            brake_after: None,
            path: third,
        },
    ];
    for step in &steps {
        check_limits(arm, &step.path)?;
    }
    Ok(Plan {
        failed,
        lock_value: locked_at[i],
        steps,
        final_q,
        final_hand,
        hand_error: (final_hand - target).norm(),
    })
}

/// Every configuration of `path` within the chain's limits.
fn check_limits<A: FailureKinematics<N>, const N: usize>(
    arm: &A,
    path: &[Config<N>],
) -> Result<(), PlanError> {
    let limits = arm.chain().limits();
    for q in path {
        for (k, limit) in limits.iter().enumerate() {
            if !limit.contains(q[k]) {
                return Err(PlanError::JointLimit {
                    joint: k + 1,
                    value: q[k],
                });
            }
        }
    }
    Ok(())
}

/// The lock value: the given one, or the middle of the longest run of candidates at which
/// the swing angle can be zeroed with the joint locked there (so the value is in `K_i`)
/// and the hand can then reach the target.
fn choose_lock<A: FailureKinematics<N>, const N: usize>(
    arm: &A,
    failed: Joint<N>,
    start: &Config<N>,
    target: Vector3<f64>,
    weight: &Weight<N>,
    lock: LockChoice,
    options: &PlanOptions,
) -> Result<f64, PlanError> {
    let (lower, upper) = match lock {
        LockChoice::Value(v) => (v, v),
        LockChoice::Within { lower, upper } => (lower.min(upper), lower.max(upper)),
    };
    let count = if lower == upper {
        1
    } else {
        options.candidates.max(2)
    };
    let candidates = (0..count).map(|k| {
        if count == 1 {
            lower
        } else {
            lower + (upper - lower) * k as f64 / (count - 1) as f64
        }
    });
    let usable: Vec<bool> = candidates
        .clone()
        .map(|l| lockable(arm, failed, start, target, weight, l, options))
        .collect();
    // The longest run of usable candidates, and its middle.
    let (mut best, mut run_start) = (None::<(usize, usize)>, None);
    for (k, &ok) in usable.iter().chain([false].iter()).enumerate() {
        match (ok, run_start) {
            (true, None) => run_start = Some(k),
            (false, Some(s)) => {
                if best.is_none_or(|(a, b)| k - s > b - a) {
                    best = Some((s, k));
                }
                run_start = None;
            }
            _ => {}
        }
    }
    let joint = failed.number();
    let (a, b) = best.ok_or(PlanError::Unreachable {
        joint,
        lower,
        upper,
    })?;
    candidates
        .clone()
        .nth((a + b - 1) / 2)
        .ok_or(PlanError::Unreachable {
            joint,
            lower,
            upper,
        })
}

/// Whether the joint can be locked at `value` with zero swing angle and the hand then
/// reach `target`.
fn lockable<A: FailureKinematics<N>, const N: usize>(
    arm: &A,
    failed: Joint<N>,
    start: &Config<N>,
    target: Vector3<f64>,
    weight: &Weight<N>,
    value: f64,
    options: &PlanOptions,
) -> bool {
    let mut seed = *start;
    seed[failed.index()] = value;
    let Ok(path) = zero_swing(arm, failed, &seed, weight, options) else {
        return false;
    };
    let balanced = path.last().copied().unwrap_or(seed);
    let locked = FailedJoint {
        joint: failed,
        mode: Mode::Locked { at: value },
    };
    let goal = Pose {
        position: target,
        rotation: Matrix3::identity(),
    };
    let tolerances = Tolerances {
        max_iterations: 400,
        ..options.tolerances
    };
    arm.reach(
        &locked,
        &balanced,
        weight,
        Task::Position,
        &goal,
        &tolerances,
    )
    .is_ok()
}

/// Step 1: with the joint locked, Eq. 29 in steps of at most `swing_step` until the swing
/// angle is below a thousandth of the release tolerance.
fn zero_swing<A: FailureKinematics<N>, const N: usize>(
    arm: &A,
    failed: Joint<N>,
    start: &Config<N>,
    weight: &Weight<N>,
    options: &PlanOptions,
) -> Result<Vec<Config<N>>, FailureError> {
    let reduced_weight = locked_weight(weight, failed);
    let mut q = *start;
    let mut path = vec![q];
    let goal = options.tolerances.release * 1e-3;
    for _ in 0..options.tolerances.max_iterations.max(1) * 50 {
        let theta = arm.swing_angle(failed, &q).angle();
        if theta.abs() <= goal {
            return Ok(path);
        }
        let gradient = reduced_gradient(&arm.swing_gradient_of(failed, &q)?, failed);
        let change = (-theta).clamp(-options.swing_step, options.swing_step);
        q += rates_for_swing_rate(&reduced_weight, &gradient, change)?;
        path.push(q);
    }
    Err(FailureError::NoConvergence {
        remaining: arm.swing_angle(failed, &q).angle().abs(),
    })
}

/// Step 2: free-swinging, Eq. 32 in steps of at most `joint_step`, each followed by the
/// free-swinging correction, until the joint is within 1e-9 rad of `value`.
fn move_free_joint<A: FailureKinematics<N>, const N: usize>(
    arm: &A,
    failed: Joint<N>,
    start: &Config<N>,
    value: f64,
    weight: &Weight<N>,
    options: &PlanOptions,
) -> Result<Vec<Config<N>>, FailureError> {
    let i = failed.index();
    let free = FailedJoint {
        joint: failed,
        mode: Mode::FreeSwinging,
    };
    let mut q = *start;
    let mut path = vec![q];
    for _ in 0..options.tolerances.max_iterations.max(1) * 50 {
        let left = value - q[i];
        if left.abs() <= 1e-9 {
            return Ok(path);
        }
        let gradient = reduced_gradient(&arm.swing_gradient_of(failed, &q)?, failed);
        let induced = arm.failure_weight(&free, &q, weight)?;
        let change = left.clamp(-options.joint_step, options.joint_step);
        q += rates_for_joint_rate(&induced, &gradient, change)?;
        q = arm.settle(failed, &q);
        path.push(q);
    }
    Err(FailureError::NoConvergence {
        remaining: (value - q[i]).abs(),
    })
}
