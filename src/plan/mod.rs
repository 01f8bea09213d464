//! The switching planner (Sec. 4, Sec. 6.1.2, Fig. 5): reach a hand target after a joint
//! has failed by locking it where the target is reachable.
//!
//! From a locked failure the plan has three steps: (1) locked, drive the swing angle to
//! zero with Eq. 29 and release the brake; (2) free-swinging, drive the failed joint to
//! the lock value `ℓ` with Eq. 32 and apply the brake; (3) locked at `ℓ`, move the hand
//! along a straight line to the target with Eq. 21 — or, where that line would take a
//! joint beyond its limits, along a straight line in joint space to a configuration
//! that puts the hand on the target (a witness of the spatial workspaces' search), which
//! stays within the limits since they are a box.
//!
//! Step 3 keeps away from the limits too: after each sample of the hand line the same
//! avoidance, projected onto the null space of the locked hand's position Jacobian,
//! moves the healthy joints, and Newton corrections put the hand back on the line (none
//! of it while every joint is outside its band); the joint-space line's witness is first
//! moved the same way on the target, so the line does not end on a limit.
//!
//! Steps 1 and 2 are limit-aware (`limits.rs`): Eq. 29 or 32 is the primary task, a
//! joint within a band of its limits is pushed away from them in the task's null space,
//! and one the task still drives there is saturated 0.05 rad short of the limit while the
//! other healthy joints take up the task. The term is exactly zero while every joint is
//! farther than the band and the margin (at most 0.3 rad) from its limits, so on an arm
//! whose joints are free (Fig. 5's planar arm) the steps are the paper's.
//! [`plan_locked`] is step 3 alone, for a target reachable where the joint failed.
//!
//! Every joint stays within its limits on every step: a candidate lock value is usable
//! only when its zeroed swing angle and its reach of the target (by Eq. 21's local
//! search, or a witness) are within them, and
//! steps 2 and 3 are tried at the usable candidates, best first, until a plan keeps every
//! joint within its limits (a limit checked only after planning would refuse plans that
//! another lock value makes possible).
//!
//! Bounded work (each sample of steps 1 and 2 solves the task at most `N` times, once
//! per saturated joint): each candidate lock value costs at most `50 · max_iterations` steps of
//! Eq. 29 and one Newton search of 400 iterations; step 1 at most `50 · max_iterations`
//! steps; steps 2 and 3, at each of at most 16 candidates, `50 · max_iterations` steps
//! and `approach_samples` samples of at most `2 · max_iterations` Newton steps (the
//! second after the self-motion away from the limits); the witness searches (of a usable
//! candidate, and of step 3 in joint space) at most 17 searches of 40 steps each, and
//! that witness at most 50 self-motions of `max_iterations` Newton steps.
//! [`PlanOptions::check`] bounds every count.

mod limits;
mod steps;

use nalgebra::Vector3;

use crate::admissible::{MAX_HAND_DISTANCE, MAX_LOCK_CANDIDATES, MAX_PATH_SAMPLES, MAX_TRAVEL};
use crate::chain::ChainError;
use crate::failure::{FailedJoint, FailureError, FailureKinematics, Mode, Tolerances, Weight};
use crate::joint::Joint;
use crate::parameter::ParameterError;
use crate::traits::Config;
use crate::trajectory::{Segment, TraceError, Tracer, Trapezoid};
use limits::Limits;
use steps::Planner;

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

/// Step sizes and tolerances of a plan; [`PlanOptions::check`] gives their bounds.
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

impl PlanOptions {
    /// `Ok` when every option is within its bounds: the tolerances
    /// ([`Tolerances::check`]), `swing_step` and
    /// `joint_step` from 1e-6 to π rad, `approach_samples` from 1 to
    /// [`MAX_PATH_SAMPLES`], `candidates` from 2 to [`MAX_LOCK_CANDIDATES`].
    pub fn check(&self) -> Result<(), ParameterError> {
        self.tolerances.check()?;
        let step = (1e-6, core::f64::consts::PI);
        let admissible = "from 1e-6 to pi rad";
        ParameterError::within("PlanOptions::swing_step", self.swing_step, step, admissible)?;
        ParameterError::within("PlanOptions::joint_step", self.joint_step, step, admissible)?;
        let samples = (1, MAX_PATH_SAMPLES);
        let name = "PlanOptions::approach_samples";
        ParameterError::count(name, self.approach_samples, samples, "from 1 to 100000")?;
        let candidates = (2, MAX_LOCK_CANDIDATES);
        let name = "PlanOptions::candidates";
        ParameterError::count(name, self.candidates, candidates, "from 2 to 1000")?;
        Ok(())
    }
}

/// Why there is no plan.
#[derive(Clone, Copy, Debug, PartialEq, thiserror::Error)]
pub enum PlanError {
    /// The chain is outside the admissible ranges.
    #[error(transparent)]
    Chain(#[from] ChainError),
    /// A parameter is out of range: an option, the start, the target, the weight or the
    /// lock choice.
    #[error(transparent)]
    Parameter(#[from] ParameterError),
    /// No candidate lock value lets the failed joint be locked there and the hand reach
    /// the target.
    #[error(
        "the target is unreachable: no lock value of joint {joint} in [{lower:.4}, {upper:.4}] both zeroes its swing angle and lets the hand reach the target"
    )]
    Unreachable {
        /// The failed joint's number, from 1.
        joint: usize,
        /// The values tried.
        lower: f64,
        /// The values tried.
        upper: f64,
    },
    /// A step failed.
    #[error("step {step} failed: {error}")]
    Step {
        /// Which step, from 1.
        step: usize,
        /// What went wrong.
        error: FailureError,
    },
    /// A healthy joint would leave its limits.
    #[error("joint {joint} would leave its limits (at {value:.4} rad)")]
    JointLimit {
        /// The joint's number, from 1.
        joint: usize,
        /// The value it would take.
        value: f64,
    },
}

impl From<TraceError> for PlanError {
    fn from(error: TraceError) -> Self {
        match error {
            TraceError::Chain(error) => PlanError::Chain(error),
            TraceError::Parameter(error) => PlanError::Parameter(error),
        }
    }
}

/// `Ok` when `value` is finite and at most `bound` in magnitude.
fn bounded(
    name: &'static str,
    value: f64,
    bound: f64,
    admissible: &'static str,
) -> Result<(), ParameterError> {
    ParameterError::within(name, value, (-bound, bound), admissible).map(|_| ())
}

/// `Ok` when the start, target, weight and lock choice are admissible: finite, the start
/// and the lock values within ±4π rad, the target within [`MAX_HAND_DISTANCE`].
fn check_inputs<const N: usize>(
    start: &Config<N>,
    target: &Vector3<f64>,
    weight: &Weight<N>,
    lock: LockChoice,
) -> Result<(), ParameterError> {
    let travel = "finite, within [-4pi, 4pi] rad";
    for &x in start.iter() {
        bounded("plan_switching start", x, MAX_TRAVEL, travel)?;
    }
    for &x in target.iter() {
        bounded(
            "plan_switching target",
            x,
            MAX_HAND_DISTANCE,
            "within 1e5 m of the base",
        )?;
    }
    for &x in weight.iter() {
        bounded("plan_switching weight", x, f64::MAX, "finite")?;
    }
    let (lower, upper) = match lock {
        LockChoice::Value(v) => (v, v),
        LockChoice::Within { lower, upper } => (lower, upper),
    };
    bounded("LockChoice lower", lower, MAX_TRAVEL, travel)?;
    bounded("LockChoice upper", upper, MAX_TRAVEL, travel)
}

/// Plans the three steps from `start`, where `failed` is locked at its current value,
/// to the hand position `target`, with joint-rate weight `weight` (Eq. 48 for Fig. 5),
/// after checking the chain, the options and every input.
pub fn plan_switching<A: FailureKinematics<N>, const N: usize>(
    arm: &A,
    failed: Joint<N>,
    start: &Config<N>,
    target: Vector3<f64>,
    weight: &Weight<N>,
    lock: LockChoice,
    options: &PlanOptions,
) -> Result<Plan<N>, PlanError> {
    arm.chain().check()?;
    options.check()?;
    check_inputs(start, &target, weight, lock)?;
    let planner = Planner {
        arm,
        failed,
        target,
        weight,
        options,
    };
    let i = failed.index();
    let candidates = planner.lock_candidates(start, lock)?;
    let at = |step: usize| move |error: FailureError| PlanError::Step { step, error };
    // Step 1: locked where it failed, swing angle to zero (Eq. 29), release.
    let mut state = FailedJoint {
        joint: failed,
        mode: Mode::Locked { at: start[i] },
    };
    let first = planner.zero_swing(start).map_err(at(1))?;
    planner.check_limits(&first)?;
    let released_at = first.last().copied().unwrap_or(*start);
    let swing_angle = arm.swing_angle(failed, &released_at).angle();
    arm.release_brake(&mut state, &released_at, options.tolerances.release)
        .map_err(at(1))?;
    let first = Step {
        mode: Mode::Locked { at: start[i] },
        brake_after: Some(BrakeEvent::Release { swing_angle }),
        path: first,
    };
    // Steps 2 and 3 at each candidate lock value, best first, until one keeps every joint
    // within its limits; else the first candidate's failure.
    let mut first_failure = None;
    for &lock_value in candidates.iter().take(MAX_TRIED) {
        match finish(&planner, state, &released_at, lock_value) {
            Ok((second, third)) => {
                return Ok(planner.assemble(vec![first, second, third], &released_at));
            }
            Err(error) => {
                first_failure.get_or_insert(error);
            }
        }
    }
    Err(first_failure.unwrap_or(PlanError::Unreachable {
        joint: failed.number(),
        lower: start[i],
        upper: start[i],
    }))
}

/// Candidate lock values whose steps 2 and 3 are tried before the planner gives up.
const MAX_TRIED: usize = 16;

/// Plans one step from `start`, `failed` locked where it is, to the hand position
/// `target`: step 3 of [`plan_switching`] without the switching (Eq. 21's straight hand
/// line, or a joint-space line to a witness where that line would leave the limits),
/// after the same checks. For a target reachable locked where the joint failed.
pub fn plan_locked<A: FailureKinematics<N>, const N: usize>(
    arm: &A,
    failed: Joint<N>,
    start: &Config<N>,
    target: Vector3<f64>,
    weight: &Weight<N>,
    options: &PlanOptions,
) -> Result<Plan<N>, PlanError> {
    arm.chain().check()?;
    options.check()?;
    let lock_value = start[failed.index()];
    check_inputs(start, &target, weight, LockChoice::Value(lock_value))?;
    let planner = Planner {
        arm,
        failed,
        target,
        weight,
        options,
    };
    let state = FailedJoint {
        joint: failed,
        mode: Mode::Locked { at: lock_value },
    };
    let path = approach(&planner, state, start)?;
    let step = Step {
        mode: Mode::Locked { at: lock_value },
        brake_after: None,
        path,
    };
    Ok(planner.assemble(vec![step], start))
}

impl<A: FailureKinematics<N>, const N: usize> Planner<'_, A, N> {
    /// The plan of `steps`: it ends where the last step's path ends (at `otherwise` when
    /// that is empty), locked at that configuration's value of the failed joint.
    fn assemble(&self, steps: Vec<Step<N>>, otherwise: &Config<N>) -> Plan<N> {
        let final_q = steps
            .last()
            .and_then(|step| step.path.last())
            .copied()
            .unwrap_or(*otherwise);
        let final_hand = self.arm.hand_pose(&final_q).position;
        Plan {
            failed: self.failed,
            lock_value: final_q[self.failed.index()],
            steps,
            final_q,
            final_hand,
            hand_error: (final_hand - self.target).norm(),
        }
    }
}

/// Steps 2 and 3 from the configuration the brake was released at: free-swinging, the
/// failed joint to `lock_value` (Eq. 32) and the brake applied; locked, to the target
/// ([`approach`]). Every joint must stay within its limits.
fn finish<A: FailureKinematics<N>, const N: usize>(
    planner: &Planner<'_, A, N>,
    mut state: FailedJoint<N>,
    released_at: &Config<N>,
    lock_value: f64,
) -> Result<(Step<N>, Step<N>), PlanError> {
    let i = planner.failed.index();
    let second = planner
        .move_free_joint(released_at, lock_value)
        .map_err(|error| PlanError::Step { step: 2, error })?;
    planner.check_limits(&second)?;
    let locked_at = second.last().copied().unwrap_or(*released_at);
    planner.arm.apply_brake(&mut state, &locked_at);
    let third = approach(planner, state, &locked_at)?;
    Ok((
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
    ))
}

/// Step 3, the joint locked (`state`) at `locked_at`: the hand along a straight line to
/// the target with Eq. 21; where that line leaves the limits (or Eq. 21 fails), a
/// straight line in joint space to a configuration on the target, when there is one.
/// Every configuration within the limits.
fn approach<A: FailureKinematics<N>, const N: usize>(
    planner: &Planner<'_, A, N>,
    state: FailedJoint<N>,
    locked_at: &Config<N>,
) -> Result<Vec<Config<N>>, PlanError> {
    let (arm, options) = (planner.arm, planner.options);
    let failed_step = PlanError::Step {
        step: 3,
        error: FailureError::NoConvergence { remaining: 0.0 },
    };
    let from = arm.hand_pose(locked_at).position;
    let line = Segment {
        from,
        to: planner.target,
    };
    let profile = Trapezoid::new(1.0).map_err(|_| failed_step)?;
    let mut tracer = Tracer::new(
        arm,
        &line,
        profile,
        state,
        *planner.weight,
        *locked_at,
        options.approach_samples,
    )?
    .with_tolerances(options.tolerances)?;
    let limits = Limits::new(&arm.chain().limits());
    let mut trace = || -> Result<Vec<Config<N>>, FailureError> {
        let mut path = Vec::with_capacity(options.approach_samples + 1);
        while let Some(sample) = tracer.next() {
            let sample = sample?;
            let q = planner.clear_of_limits(&state, &limits, &sample.q, &sample.target)?;
            tracer.continue_from(q);
            path.push(q);
        }
        Ok(path)
    };
    let traced = trace()
        .map_err(|error| PlanError::Step { step: 3, error })
        .and_then(|path| planner.check_limits(&path).map(|()| path));
    match traced {
        Ok(path) => Ok(path),
        Err(error) => {
            let line = planner.joint_line(locked_at).ok_or(error)?;
            planner.check_limits(&line)?;
            Ok(line)
        }
    }
}
