//! The failure-mode operations on any arm that implements the runtime's traits: reduced
//! Jacobians and weights, resolved rates, the free-swinging correction, Newton steps
//! toward a hand target, and the brake.

use core::f64::consts::{PI, TAU};

use nalgebra::{Rotation3, SVector, Vector3};

use super::solve::{Task, weighted_min_norm};
use super::{
    FailedJoint, FailureError, Mode, Weight, free_jacobian, free_weight, locked_jacobian,
    locked_weight, reduced_gradient,
};
use crate::admissible::MAX_ITERATIONS;
use crate::joint::Joint;
use crate::parameter::ParameterError;
use crate::swing::{Gradient, Swing};
use crate::traits::{Config, Jacobian, Kinematics, Pose, SwingAngles};

/// Tolerances of the iterative operations.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Tolerances {
    /// The largest `|θ̂_i|` at which the brake may be released (rad).
    pub release: f64,
    /// Hand error at which a Newton iteration stops (m, and rad for orientation).
    pub hand: f64,
    /// The largest joint step of one Newton iteration (rad).
    pub max_step: f64,
    /// Iterations before giving up.
    pub max_iterations: usize,
}

impl Tolerances {
    /// `Ok` when every tolerance is within its bounds: `release` from 0 to π rad, `hand`
    /// from 1e-15 to 1, `max_step` from 1e-9 to 2π rad, `max_iterations` from 1 to
    /// [`MAX_ITERATIONS`].
    pub fn check(&self) -> Result<(), ParameterError> {
        let within = ParameterError::within;
        within("Tolerances::release", self.release, (0.0, PI), "from 0 to pi rad")?;
        within("Tolerances::hand", self.hand, (1e-15, 1.0), "from 1e-15 to 1 (m, rad)")?;
        let step = "from 1e-9 to 2 pi rad";
        within("Tolerances::max_step", self.max_step, (1e-9, TAU), step)?;
        let iterations = "from 1 to 1000";
        let bounds = (1, MAX_ITERATIONS);
        ParameterError::count("Tolerances::max_iterations", self.max_iterations, bounds, iterations)?;
        Ok(())
    }
}

impl Default for Tolerances {
    fn default() -> Self {
        Tolerances {
            release: 1e-6,
            hand: 1e-10,
            max_step: 0.2,
            max_iterations: 200,
        }
    }
}

/// The hand error `target − f(q)` as the task sees it: position, then orientation as a
/// rotation vector.
fn hand_error(task: Task, pose: &Pose, target: &Pose) -> SVector<f64, 6> {
    let dp = target.position - pose.position;
    let dw = match task {
        Task::Position => Vector3::zeros(),
        Task::Pose => Rotation3::from_matrix_unchecked(target.rotation * pose.rotation.transpose())
            .scaled_axis(),
    };
    SVector::<f64, 6>::new(dp.x, dp.y, dp.z, dw.x, dw.y, dw.z)
}

/// The rows of a task.
fn task_rates<const N: usize>(
    task: Task,
    jacobian: &Jacobian<N>,
    weight: &Weight<N>,
    xdot: &SVector<f64, 6>,
    null: Option<&Config<N>>,
) -> Result<Config<N>, FailureError> {
    match task {
        Task::Position => {
            let rows = jacobian.fixed_rows::<3>(0).into_owned();
            weighted_min_norm(&rows, weight, &xdot.fixed_rows::<3>(0).into_owned(), null)
        }
        Task::Pose => weighted_min_norm(jacobian, weight, xdot, null),
    }
}

/// Failure-mode kinematics of an arm; implemented for every arm with [`Kinematics`] and
/// [`SwingAngles`], generated or the reference.
pub trait FailureKinematics<const N: usize>: Kinematics<N> + SwingAngles<N> {
    /// `∇θ̂_i` at `q`, or why it is undefined.
    fn swing_gradient_of(
        &self,
        joint: Joint<N>,
        q: &Config<N>,
    ) -> Result<Gradient<N>, FailureError> {
        match self.swing_gradient(joint, q) {
            Swing::Regular { angle, derivatives }
                if angle.is_finite() && derivatives.iter().all(|x| x.is_finite()) =>
            {
                Ok(derivatives)
            }
            // Eq. 7, `θ̂_i = π`, or no finite answer.
            _ => Err(FailureError::SwingUndefined),
        }
    }

    /// The mode's Jacobian of the healthy rates: `ⁱJ` (Eq. 22) or `ⁱĴ` (Eq. 26).
    fn failure_jacobian(
        &self,
        failed: &FailedJoint<N>,
        q: &Config<N>,
    ) -> Result<Jacobian<N>, FailureError> {
        let jacobian = self.jacobian(q);
        Ok(match failed.mode {
            Mode::Locked { .. } => locked_jacobian(&jacobian, failed.joint),
            Mode::FreeSwinging => free_jacobian(
                &jacobian,
                failed.joint,
                &self.swing_gradient_of(failed.joint, q)?,
            ),
        })
    }

    /// The mode's weight of the healthy rates: `ⁱW` or `ⁱŴ` (Eq. 27).
    fn failure_weight(
        &self,
        failed: &FailedJoint<N>,
        q: &Config<N>,
        weight: &Weight<N>,
    ) -> Result<Weight<N>, FailureError> {
        Ok(match failed.mode {
            Mode::Locked { .. } => locked_weight(weight, failed.joint),
            Mode::FreeSwinging => free_weight(
                weight,
                failed.joint,
                &self.swing_gradient_of(failed.joint, q)?,
            ),
        })
    }

    /// Joint rates giving the hand velocity `xdot` (`[v; ω]`; only `v` for
    /// [`Task::Position`]) in the failure mode, least in `W`'s metric (Eqs. 21, 25), plus
    /// the null-space part of `null`. Entry `i` is 0 when locked, and `ⁱ∇θ̂_iᵀ ⁱq̇`
    /// (Eq. 24) when free-swinging.
    fn failure_rates(
        &self,
        failed: &FailedJoint<N>,
        q: &Config<N>,
        weight: &Weight<N>,
        task: Task,
        xdot: &SVector<f64, 6>,
        null: Option<&Config<N>>,
    ) -> Result<Config<N>, FailureError> {
        let joint = failed.joint;
        let null = null.map(|z| {
            let mut z = *z;
            *joint.entry_mut(&mut z) = 0.0;
            z
        });
        let jacobian = self.failure_jacobian(failed, q)?;
        let induced = self.failure_weight(failed, q, weight)?;
        let mut rates = task_rates(task, &jacobian, &induced, xdot, null.as_ref())?;
        *joint.entry_mut(&mut rates) = match failed.mode {
            Mode::Locked { .. } => 0.0,
            Mode::FreeSwinging => {
                reduced_gradient(&self.swing_gradient_of(joint, q)?, joint).dot(&rates)
            }
        };
        Ok(rates)
    }

    /// The free-swinging correction of Sec. 3.2: `q_i` plus the swing angle at `q`, where
    /// gravity settles it (`∂θ̂_i/∂q_i = −1`, so the new swing angle is zero).
    fn settle(&self, joint: Joint<N>, q: &Config<N>) -> Config<N> {
        let mut settled = *q;
        *joint.entry_mut(&mut settled) += self.swing_angle(joint, q).angle();
        settled
    }

    /// Newton iterations in the failure mode from `q` until the hand reaches `target`
    /// (position only for [`Task::Position`]), each step limited to `tol.max_step`; a
    /// free-swinging joint is settled after every step.
    fn reach(
        &self,
        failed: &FailedJoint<N>,
        q: &Config<N>,
        weight: &Weight<N>,
        task: Task,
        target: &Pose,
        tol: &Tolerances,
    ) -> Result<Config<N>, FailureError> {
        let mut q = match failed.mode {
            Mode::Locked { at } => {
                let mut q = *q;
                *failed.joint.entry_mut(&mut q) = at;
                q
            }
            Mode::FreeSwinging => self.settle(failed.joint, q),
        };
        let mut remaining = f64::INFINITY;
        for _ in 0..tol.max_iterations {
            let error = hand_error(task, &self.hand_pose(&q), target);
            remaining = error.norm();
            if remaining <= tol.hand {
                return Ok(q);
            }
            let mut step = self.failure_rates(failed, &q, weight, task, &error, None)?;
            let length = step.abs().max();
            if length > tol.max_step {
                step *= tol.max_step / length;
            }
            q += step;
            if failed.mode == Mode::FreeSwinging {
                q = self.settle(failed.joint, &q);
            }
        }
        Err(FailureError::NoConvergence { remaining })
    }

    /// Releases the brake of a locked joint: allowed only when `|θ̂_i| ≤ tolerance`
    /// (Sec. 4), else the joint stays locked; a swing angle that is not finite never
    /// releases it.
    fn release_brake(
        &self,
        failed: &mut FailedJoint<N>,
        q: &Config<N>,
        tolerance: f64,
    ) -> Result<(), FailureError> {
        let swing_angle = self.swing_angle(failed.joint, q).angle();
        if !swing_angle.is_finite() {
            return Err(FailureError::SwingUndefined);
        }
        if swing_angle.abs() > tolerance {
            return Err(FailureError::SwingTooLarge {
                swing_angle,
                tolerance,
            });
        }
        failed.mode = Mode::FreeSwinging;
        Ok(())
    }

    /// Applies the brake: the joint is frozen at its current value.
    fn apply_brake(&self, failed: &mut FailedJoint<N>, q: &Config<N>) {
        failed.mode = Mode::Locked {
            at: failed.joint.entry(q),
        };
    }
}

impl<const N: usize, A: Kinematics<N> + SwingAngles<N>> FailureKinematics<N> for A {}
