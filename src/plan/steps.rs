//! The planner's parts: the choice of the lock value and the first two steps, Eq. 29 with
//! the joint locked and Eq. 32 with it free-swinging.

use nalgebra::{Matrix3, SVector, Vector3};

use super::limits::{Limits, limited_step};
use super::{LockChoice, PlanError, PlanOptions};
use crate::failure::{
    FailedJoint, FailureError, FailureKinematics, Mode, Task, Tolerances, Weight, locked_weight,
    reduced_gradient,
};
use crate::joint::Joint;
use crate::traits::{Config, Pose};
use crate::workspace::spatial::{Hold, witness_near};

/// Steps of Eq. 29 or Eq. 32 per iteration of the tolerances, before giving up.
const STEPS_PER_ITERATION: usize = 50;

/// Random starts of the witness search of [`Planner::witness`].
const WITNESS_STARTS: usize = 16;

/// Self-motions of a step 3 witness away from the limits, at most `joint_step` rad a
/// joint each (rad; enough to cross the band next to a limit at its widest).
const CLEARING_STEPS: usize = 50;

/// How close the failed joint comes to the lock value in step 2 (rad).
const LOCK_REACHED: f64 = 1e-9;

/// One planning problem: the arm, its failed joint, the target, the weight and options
/// (all checked).
pub(super) struct Planner<'a, A, const N: usize> {
    pub(super) arm: &'a A,
    pub(super) failed: Joint<N>,
    pub(super) target: Vector3<f64>,
    pub(super) weight: &'a Weight<N>,
    pub(super) options: &'a PlanOptions,
}

impl<A: FailureKinematics<N>, const N: usize> Planner<'_, A, N> {
    /// The iterations of step 1 or 2 before giving up.
    fn step_budget(&self) -> usize {
        self.options.tolerances.max_iterations * STEPS_PER_ITERATION
    }

    /// `Ok` when every configuration of `path` is within the chain's limits.
    pub(super) fn check_limits(&self, path: &[Config<N>]) -> Result<(), PlanError> {
        let limits = self.arm.chain().limits();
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

    /// The lock values to try, best first: the given one, or the candidates at which the
    /// swing angle can be zeroed with the joint locked there (so the value is in `K_i`)
    /// and the hand can then reach the target, every joint within its limits on the
    /// way — the middle of the longest run of them first, then the others by their
    /// distance from it.
    pub(super) fn lock_candidates(
        &self,
        start: &Config<N>,
        lock: LockChoice,
    ) -> Result<Vec<f64>, PlanError> {
        let (lower, upper) = match lock {
            LockChoice::Value(v) => (v, v),
            LockChoice::Within { lower, upper } => (lower.min(upper), lower.max(upper)),
        };
        let count = if lower == upper {
            1
        } else {
            self.options.candidates
        };
        let candidate = |k: usize| {
            if count == 1 {
                lower
            } else {
                lower + (upper - lower) * k as f64 / (count - 1) as f64
            }
        };
        let usable: Vec<bool> = (0..count)
            .map(|k| self.lockable(start, candidate(k)))
            .collect();
        let unreachable = PlanError::Unreachable {
            joint: self.failed.number(),
            lower,
            upper,
        };
        let (a, b) = longest_run(&usable).ok_or(unreachable)?;
        let best = (a + b - 1) / 2;
        let mut order: Vec<usize> = (0..count).filter(|&k| usable[k]).collect();
        order.sort_by_key(|&k| (k.abs_diff(best), k));
        Ok(order.into_iter().map(candidate).collect())
    }

    /// Whether every joint of `q` is within its limits.
    fn within_limits(&self, q: &Config<N>) -> bool {
        let limits = self.arm.chain().limits();
        limits.iter().enumerate().all(|(k, l)| l.contains(q[k]))
    }

    /// Whether the joint can be locked at `value` with zero swing angle and the hand then
    /// reach the target.
    fn lockable(&self, start: &Config<N>, value: f64) -> bool {
        let mut seed = *start;
        seed[self.failed.index()] = value;
        let Ok(path) = self.zero_swing(&seed) else {
            return false;
        };
        if !path.iter().all(|q| self.within_limits(q)) {
            return false;
        }
        let balanced = path.last().copied().unwrap_or(seed);
        let locked = FailedJoint {
            joint: self.failed,
            mode: Mode::Locked { at: value },
        };
        let goal = Pose {
            position: self.target,
            rotation: Matrix3::identity(),
        };
        let tolerances = Tolerances {
            max_iterations: 400,
            ..self.options.tolerances
        };
        let reached = self.arm.reach(
            &locked,
            &balanced,
            self.weight,
            Task::Position,
            &goal,
            &tolerances,
        );
        reached.is_ok_and(|q| self.within_limits(&q)) || self.witness(&balanced, value).is_some()
    }

    /// A configuration within every limit, the joint locked at `value`, whose hand is on
    /// the target: searched from `from`, then from [`WITNESS_STARTS`] random starts.
    pub(super) fn witness(&self, from: &Config<N>, value: f64) -> Option<Config<N>> {
        let t = self.target;
        let hold = Hold::Locked(value);
        witness_near(
            self.arm,
            self.failed,
            hold,
            [t.x, t.y, t.z],
            from,
            WITNESS_STARTS,
        )
    }

    /// Step 3 when the straight hand line would leave the limits: locked, a straight line
    /// in joint space from `from` to a [`Planner::witness`] at the lock value, in
    /// `approach_samples` steps; within the limits all the way, as they are a box. The
    /// witness is first moved away from the limits on the target ([`Planner::clear_of_limits`],
    /// at most [`CLEARING_STEPS`] times), so the line does not end on a limit.
    pub(super) fn joint_line(&self, from: &Config<N>) -> Option<Vec<Config<N>>> {
        let i = self.failed.index();
        let mut to = self.witness(from, from[i])?;
        let state = FailedJoint {
            joint: self.failed,
            mode: Mode::Locked { at: from[i] },
        };
        let limits = Limits::new(&self.arm.chain().limits());
        for _ in 0..CLEARING_STEPS {
            match self.clear_of_limits(&state, &limits, &to, &self.target) {
                Ok(next) if next != to && self.within_limits(&next) => to = next,
                _ => break,
            }
        }
        let n = self.options.approach_samples;
        Some(
            (0..=n)
                .map(|k| from + (to - from) * (k as f64 / n as f64))
                .collect(),
        )
    }

    /// Step 3's self-motion at a sample `q` whose hand is on `target`: the avoidance of
    /// `limits` (at most `joint_step` rad a joint, in a band next to a limit) projected
    /// onto the null space of the locked hand's position Jacobian (Eq. 21's, in `W`'s
    /// metric), then Newton corrections back onto `target` for what the projection leaves
    /// to second order. `q` itself, bit for bit, while no joint is within its band.
    pub(super) fn clear_of_limits(
        &self,
        state: &FailedJoint<N>,
        limits: &Limits<N>,
        q: &Config<N>,
        target: &Vector3<f64>,
    ) -> Result<Config<N>, FailureError> {
        let push = limits.avoidance(q, self.options.joint_step);
        if push.iter().all(|&p| p == 0.0) {
            return Ok(*q);
        }
        let still = SVector::<f64, 6>::zeros();
        let arm = self.arm;
        let motion =
            arm.failure_rates(state, q, self.weight, Task::Position, &still, Some(&push))?;
        let pose = Pose {
            position: *target,
            rotation: Matrix3::identity(),
        };
        let tolerances = &self.options.tolerances;
        arm.reach(
            state,
            &(q + motion),
            self.weight,
            Task::Position,
            &pose,
            tolerances,
        )
    }

    /// Step 1: with the joint locked, Eq. 29 in steps of at most `swing_step` until the
    /// swing angle is below a thousandth of the release tolerance; the healthy joints
    /// kept within their limits in the task's null space ([`limited_step`]).
    pub(super) fn zero_swing(&self, start: &Config<N>) -> Result<Vec<Config<N>>, FailureError> {
        let (arm, failed, options) = (self.arm, self.failed, self.options);
        let reduced_weight = locked_weight(self.weight, failed);
        let limits = Limits::new(&arm.chain().limits());
        let mut q = *start;
        let mut path = vec![q];
        let goal = options.tolerances.release * 1e-3;
        for _ in 0..self.step_budget() {
            let theta = arm.swing_angle(failed, &q).angle();
            if theta.abs() <= goal {
                return Ok(path);
            }
            let gradient = reduced_gradient(&arm.swing_gradient_of(failed, &q)?, failed);
            let change = (-theta).clamp(-options.swing_step, options.swing_step);
            let push = options.swing_step;
            q = limited_step(
                &q,
                &reduced_weight,
                &gradient,
                change,
                failed,
                &limits,
                push,
            )?;
            path.push(q);
        }
        Err(FailureError::NoConvergence {
            remaining: arm.swing_angle(failed, &q).angle().abs(),
        })
    }

    /// Step 2: free-swinging, Eq. 32 in steps of at most `joint_step`, each followed by
    /// the free-swinging correction, until the joint is within 1e-9 rad of `value`; the
    /// healthy joints kept within their limits in the task's null space ([`limited_step`]).
    pub(super) fn move_free_joint(
        &self,
        start: &Config<N>,
        value: f64,
    ) -> Result<Vec<Config<N>>, FailureError> {
        let (arm, failed, options) = (self.arm, self.failed, self.options);
        let i = failed.index();
        let free = FailedJoint {
            joint: failed,
            mode: Mode::FreeSwinging,
        };
        let limits = Limits::new(&arm.chain().limits());
        let mut q = *start;
        let mut path = vec![q];
        for _ in 0..self.step_budget() {
            let left = value - q[i];
            if left.abs() <= LOCK_REACHED {
                return Ok(path);
            }
            let gradient = reduced_gradient(&arm.swing_gradient_of(failed, &q)?, failed);
            let induced = arm.failure_weight(&free, &q, self.weight)?;
            let change = left.clamp(-options.joint_step, options.joint_step);
            let push = options.joint_step;
            q = limited_step(&q, &induced, &gradient, change, failed, &limits, push)?;
            q = arm.settle(failed, &q);
            path.push(q);
        }
        Err(FailureError::NoConvergence {
            remaining: (value - q[i]).abs(),
        })
    }
}

/// The longest run of `true` in `usable`, as `(first, one past the last)`; the first of
/// equally long runs.
fn longest_run(usable: &[bool]) -> Option<(usize, usize)> {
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
    best
}
