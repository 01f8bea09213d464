//! Computed torque with a failed joint (Eq. 9): the healthy joints get the accelerations
//! asked for exactly, a locked joint none, a free-swinging one what gravity, friction and
//! the coupling give it with `τ_i = 0`; and the dynamics of an arm whose braked joints
//! are held still.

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
    *joint.entry_mut(&mut wanted) = 0.0;
    if let FailedDynamics::Free(_) = failed {
        let column = terms.mass.column(joint.index()).into_owned();
        let inertia = joint.entry(&column);
        if !(inertia.is_finite() && inertia > 0.0) {
            return Err(DynamicsError::ZeroInertia {
                joint: joint.number(),
            });
        }
        let coupled = column.dot(&wanted);
        *joint.entry_mut(&mut wanted) = -(coupled + joint.entry(&terms.bias())) / inertia;
    }
    let mut tau = terms.torques(&wanted);
    *joint.entry_mut(&mut tau) = 0.0;
    Ok(tau)
}

/// Forward dynamics with the joints of `braked` held by their brakes: their rows and
/// columns of `M` replaced by the identity's and their bias by zero, so `q̈_i = 0` for
/// each and the others solve the reduced Eq. 9 exactly.
pub(super) fn braked_accelerations<const N: usize>(
    mut terms: MotionTerms<N>,
    braked: &[bool; N],
    mut tau: JointVector<N>,
) -> Result<JointVector<N>, DynamicsError> {
    for joint in Joint::<N>::all().filter(|joint| *joint.of(braked)) {
        let i = joint.index();
        terms.mass.row_mut(i).fill(0.0);
        terms.mass.column_mut(i).fill(0.0);
        *joint.pair_mut(joint, &mut terms.mass) = 1.0;
        for v in [
            &mut terms.coriolis,
            &mut terms.gravity,
            &mut terms.friction,
            &mut tau,
        ] {
            *joint.entry_mut(v) = 0.0;
        }
    }
    terms.accelerations(&tau)
}
