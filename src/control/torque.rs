//! Computed torque with a failed joint (Eq. 9): the healthy joints get the accelerations
//! asked for exactly, a locked joint none, a free-swinging one what gravity, friction and
//! the coupling give it with `τ_i = 0`; and the dynamics of an arm whose failed joint is
//! held by its brake.

use super::{entry, set};
use crate::chain::Chain;
use crate::dynamics::{DynamicsError, JointVector, MassMatrix, MotionTerms, Motor, motion_terms};
use crate::joint::Joint;
use crate::traits::Config;

/// How the failed joint, if any, moves in Eq. 9.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FailedDynamics<const N: usize> {
    /// Every joint is driven.
    None,
    /// The joint is held by its brake: `q̈_i = q̇_i = 0`, `τ_i` whatever the brake takes.
    Locked(Joint<N>),
    /// The joint has no torque: `τ_i = 0`.
    Free(Joint<N>),
}

/// The terms of Eq. 9 at `(q, qd)` with what `motor` adds to every joint.
pub(super) fn terms<const N: usize>(
    chain: &Chain<N>,
    motor: Motor,
    q: &Config<N>,
    qd: &JointVector<N>,
) -> Result<MotionTerms<N>, DynamicsError> {
    let mut terms = motion_terms(chain, q, qd)?;
    terms.mass += MassMatrix::<N>::identity() * motor.inertia;
    terms.friction += qd * motor.friction;
    Ok(terms)
}

/// The torques giving the driven joints the accelerations `wanted`: `τ = M q̈ + C q̇ + V q̇
/// + g` with `q̈_i = 0` for a locked joint and, for a free one,
/// `q̈_i = −(Σ_{j≠i} M_ij q̈_j + c_i + v_i + g_i) / M_ii`; the failed joint's torque is 0.
pub fn computed_torque<const N: usize>(
    terms: &MotionTerms<N>,
    failed: FailedDynamics<N>,
    mut wanted: JointVector<N>,
) -> Result<JointVector<N>, DynamicsError> {
    let joint = match failed {
        FailedDynamics::None => return Ok(terms.torques(&wanted)),
        FailedDynamics::Locked(joint) | FailedDynamics::Free(joint) => joint,
    };
    set(&mut wanted, joint, 0.0);
    if let FailedDynamics::Free(_) = failed {
        let column = terms.mass.column(joint.index()).into_owned();
        let inertia = entry(&column, joint);
        if !(inertia.is_finite() && inertia > 0.0) {
            return Err(DynamicsError::ZeroInertia {
                joint: joint.number(),
            });
        }
        let coupled = column.dot(&wanted);
        set(
            &mut wanted,
            joint,
            -(coupled + entry(&terms.bias(), joint)) / inertia,
        );
    }
    let mut tau = terms.torques(&wanted);
    set(&mut tau, joint, 0.0);
    Ok(tau)
}

/// Forward dynamics with `locked` held by its brake: its row and column of `M` replaced by
/// the identity's and its bias by zero, so `q̈_i = 0` and the others solve the reduced
/// Eq. 9 exactly.
pub(super) fn locked_accelerations<const N: usize>(
    mut terms: MotionTerms<N>,
    locked: Joint<N>,
    mut tau: JointVector<N>,
) -> Result<JointVector<N>, DynamicsError> {
    let i = locked.index();
    terms.mass.row_mut(i).fill(0.0);
    terms.mass.column_mut(i).fill(0.0);
    if let Some(m) = terms.mass.get_mut((i, i)) {
        *m = 1.0;
    }
    for v in [
        &mut terms.coriolis,
        &mut terms.gravity,
        &mut terms.friction,
        &mut tau,
    ] {
        set(v, locked, 0.0);
    }
    terms.accelerations(&tau)
}
