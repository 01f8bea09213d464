//! Failure-mode kinematics (Sec. 3): once joint `i` has failed, move the arm with it
//! locked by its brake or swinging freely under gravity.
//!
//! Reduced quantities keep the arm's size `N` rather than `N − 1` (stable Rust cannot
//! write `N − 1` in a type): a "column removed" is a column of zeros, a "row and column
//! removed" weight keeps a 1 on the failed joint's diagonal, and a reduced joint-rate
//! vector has a 0 in the failed joint's entry. Solutions are exactly those of the
//! paper's reduced equations, with the failed joint's healthy rate 0.

mod motion;
mod solve;

pub use motion::{FailureKinematics, Tolerances};
pub use solve::{Task, TaskRows, rates_for_joint_rate, rates_for_swing_rate, weighted_min_norm};

use core::fmt;

use nalgebra::SMatrix;

use crate::joint::Joint;
use crate::swing::Gradient;
use crate::traits::Jacobian;

/// A joint-rate weighting matrix `W` (Eq. 19): symmetric positive definite.
pub type Weight<const N: usize> = SMatrix<f64, N, N>;

/// How a failed joint moves.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Mode {
    /// Held by its brake at `at` (Eq. 20).
    Locked {
        /// The locked value `ℓ_i` (rad).
        at: f64,
    },
    /// Brake released: gravity keeps its swing angle at zero (Eq. 23).
    FreeSwinging,
}

/// A failed joint and its mode.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FailedJoint<const N: usize> {
    /// Which joint failed.
    pub joint: Joint<N>,
    /// How it moves now.
    pub mode: Mode,
}

/// Why a failure-mode computation has no answer; never NaN.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum FailureError {
    /// `W` is not symmetric positive definite.
    IndefiniteWeight,
    /// The task asks for motion the reduced Jacobian cannot give (it lost rank in that
    /// direction); `residual` is the part of the request left unmet.
    RankDeficient {
        /// `‖J q̇ − ẋ‖` of the best joint rates.
        residual: f64,
    },
    /// `ⁱ∇θ̂_i = 0`: the healthy joints cannot change the swing angle or, free-swinging,
    /// the failed joint (Eqs. 29 and 32 do not apply; an endpoint of `K_i`).
    ZeroReducedGradient,
    /// The swing angle has no gradient here (Eq. 7, or `θ̂_i = π`).
    SwingUndefined,
    /// The brake may not be released: `|θ̂_i|` is above the tolerance (Sec. 4).
    SwingTooLarge {
        /// The swing angle (rad).
        swing_angle: f64,
        /// The tolerance (rad).
        tolerance: f64,
    },
    /// The measured torque exceeds the gravity stiffness, so Eq. 30 has no solution.
    TorqueOutOfRange {
        /// `−g_i / (‖s* × ẑ‖ ‖ẑ × g‖)`.
        ratio: f64,
    },
    /// An iteration did not converge.
    NoConvergence {
        /// What remained (m or rad).
        remaining: f64,
    },
}

impl fmt::Display for FailureError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            FailureError::IndefiniteWeight => write!(
                f,
                "the weighting matrix W is not symmetric positive definite"
            ),
            FailureError::RankDeficient { residual } => {
                write!(
                    f,
                    "the reduced Jacobian has lost rank in a direction the task asks for (unmet part {residual:.3e})"
                )
            }
            FailureError::ZeroReducedGradient => {
                write!(
                    f,
                    "the reduced swing-angle gradient is zero: the healthy joints cannot move the failed one (Eqs. 29, 32)"
                )
            }
            FailureError::SwingUndefined => write!(
                f,
                "the swing angle has no gradient here (Eq. 7 or swing angle pi)"
            ),
            FailureError::SwingTooLarge {
                swing_angle,
                tolerance,
            } => {
                write!(
                    f,
                    "the brake may not be released: |swing angle| = {:.3e} rad exceeds {tolerance:.1e}",
                    swing_angle.abs()
                )
            }
            FailureError::TorqueOutOfRange { ratio } => {
                write!(
                    f,
                    "the measured torque is {ratio:.3} times the gravity stiffness; Eq. 30 needs at most 1"
                )
            }
            FailureError::NoConvergence { remaining } => write!(
                f,
                "the iteration did not converge ({remaining:.3e} remained)"
            ),
        }
    }
}

impl core::error::Error for FailureError {}

/// `ⁱJ` (Eq. 22): `J` with column `i` removed (here: zeroed).
pub fn locked_jacobian<const N: usize>(jacobian: &Jacobian<N>, joint: Joint<N>) -> Jacobian<N> {
    let mut reduced = *jacobian;
    reduced.column_mut(joint.index()).fill(0.0);
    reduced
}

/// `ⁱW`: `W` with row and column `i` removed (here: replaced by those of the identity).
pub fn locked_weight<const N: usize>(weight: &Weight<N>, joint: Joint<N>) -> Weight<N> {
    let i = joint.index();
    let mut reduced = *weight;
    reduced.row_mut(i).fill(0.0);
    reduced.column_mut(i).fill(0.0);
    *joint.pair_mut(joint, &mut reduced) = 1.0;
    reduced
}

/// `ⁱ∇θ̂_i`: the gradient with entry `i` removed (here: zeroed).
pub fn reduced_gradient<const N: usize>(gradient: &Gradient<N>, joint: Joint<N>) -> Gradient<N> {
    let mut reduced = *gradient;
    *joint.entry_mut(&mut reduced) = 0.0;
    reduced
}

/// `ⁱĴ = ⁱJ + j_i ⁱ∇θ̂_iᵀ` (Eq. 26): the free-swinging Jacobian.
pub fn free_jacobian<const N: usize>(
    jacobian: &Jacobian<N>,
    joint: Joint<N>,
    gradient: &Gradient<N>,
) -> Jacobian<N> {
    let g = reduced_gradient(gradient, joint);
    let column = jacobian.column(joint.index()).into_owned();
    locked_jacobian(jacobian, joint) + column * g.transpose()
}

/// `ⁱŴ = ⁱW + W_ii ⁱ∇θ̂ ⁱ∇θ̂ᵀ + ⁱW_i ⁱ∇θ̂ᵀ + ⁱ∇θ̂ ⁱW_iᵀ` (Eq. 27): the weight the
/// free-swinging joint induces on the healthy rates.
pub fn free_weight<const N: usize>(
    weight: &Weight<N>,
    joint: Joint<N>,
    gradient: &Gradient<N>,
) -> Weight<N> {
    let i = joint.index();
    let g = reduced_gradient(gradient, joint);
    let mut w_i = weight.column(i).into_owned();
    *joint.entry_mut(&mut w_i) = 0.0;
    // Entry i of g and of w_i is 0, so the failed joint's row and column stay the identity's.
    locked_weight(weight, joint)
        + g * g.transpose() * joint.pair(joint, weight)
        + w_i * g.transpose()
        + g * w_i.transpose()
}

/// Eq. 30: the swing angle of a locked joint from its measured gravity torque `g_i`,
/// valid for `|θ̂_i| ≤ π/2`; `stiffness` is `‖s*_{i−1} × ẑ_{i−1}‖ ‖ẑ_{i−1} × g‖`, the
/// magnitude of [`crate::Terms`]' `(u1, u2)`.
pub fn swing_from_torque(torque: f64, stiffness: f64) -> Result<f64, FailureError> {
    if stiffness <= 0.0 || !stiffness.is_finite() || !torque.is_finite() {
        return Err(FailureError::SwingUndefined);
    }
    let ratio = -torque / stiffness;
    if ratio.abs() > 1.0 {
        return Err(FailureError::TorqueOutOfRange { ratio });
    }
    Ok(libm::asin(ratio))
}
