//! The traits generated code implements, and the numeric reference too: an arm's
//! parameters, its forward kinematics and Jacobian, and its swing angles.

use nalgebra::{Matrix3, SMatrix, SVector, Vector3};

use crate::chain::Chain;
use crate::joint::Joint;
use crate::parameter::ParameterError;
use crate::swing::{Derivatives, Gradient, Swing, Terms};

/// A configuration `q = [q_1 … q_N]ᵀ` (Eq. 1), in radians.
pub type Config<const N: usize> = SVector<f64, N>;

/// The geometric Jacobian `J = [j_1 … j_N]` (Eq. 17): rows 0–2 map `q̇` to the hand's
/// linear velocity, rows 3–5 to its angular velocity, both in the base frame.
pub type Jacobian<const N: usize> = SMatrix<f64, 6, N>;

/// The hand's pose: the origin and axes of frame `N` in the base frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Pose {
    /// Hand position (m).
    pub position: Vector3<f64>,
    /// Hand orientation: column `k` is axis `k` of frame `N`.
    pub rotation: Matrix3<f64>,
}

/// An arm with `N` joints: its name and parameters.
pub trait Arm<const N: usize> {
    /// The name its description gives.
    fn name(&self) -> &str;

    /// Geometry, masses, limits and gravity.
    fn chain(&self) -> &Chain<N>;
}

/// Forward kinematics and the geometric Jacobian.
pub trait Kinematics<const N: usize>: Arm<N> {
    /// The hand pose `f(q)` (Eq. 16).
    fn hand_pose(&self, q: &Config<N>) -> Pose;

    /// The geometric Jacobian at `q` (Eq. 17).
    fn jacobian(&self, q: &Config<N>) -> Jacobian<N>;
}

/// Swing angles (Eq. 6), their gradients (Eq. 8) and Hessians.
///
/// The single-joint methods are required; the all-joint methods default to calling them
/// joint by joint, and implementations that share work between joints override them.
pub trait SwingAngles<const N: usize>: Arm<N> {
    /// The terms of Eq. 6, `u_i1` and `u_i2` (Eqs. 4–5), with `‖s*_{i−1}‖ ‖g‖`. Their
    /// magnitude `|(u_i1, u_i2)| = ‖s*_{i−1} × ẑ_{i−1}‖ ‖ẑ_{i−1} × g‖` is the gravity
    /// stiffness of the joint, which Eqs. 11–14 and 30 use.
    fn swing_terms(&self, joint: Joint<N>, q: &Config<N>) -> Terms;

    /// `θ̂_i` alone.
    fn swing_angle(&self, joint: Joint<N>, q: &Config<N>) -> Swing<()>;

    /// `θ̂_i` and `∇θ̂_i`.
    fn swing_gradient(&self, joint: Joint<N>, q: &Config<N>) -> Swing<Gradient<N>>;

    /// `θ̂_i`, `∇θ̂_i` and `H(θ̂_i)`.
    fn swing_hessian(&self, joint: Joint<N>, q: &Config<N>) -> Swing<Derivatives<N>>;

    /// Every joint's `θ̂_i`, base to hand.
    fn swing_angles(&self, q: &Config<N>) -> [Swing<()>; N] {
        Joint::each(|joint| self.swing_angle(joint, q))
    }

    /// Every joint's `θ̂_i` and `∇θ̂_i`, base to hand.
    fn swing_gradients(&self, q: &Config<N>) -> [Swing<Gradient<N>>; N] {
        Joint::each(|joint| self.swing_gradient(joint, q))
    }

    /// Every joint's `θ̂_i`, `∇θ̂_i` and `H(θ̂_i)`, base to hand.
    fn swing_hessians(&self, q: &Config<N>) -> [Swing<Derivatives<N>>; N] {
        Joint::each(|joint| self.swing_hessian(joint, q))
    }

    /// `θ̂_i` of `joint` at every configuration of `q`, written to `out` in order: the
    /// batch entry point of the analyses. Defaults to one configuration at a time;
    /// `swingarm::batch::BatchReference` evaluates several per call in vector registers.
    /// An error, with nothing written, when `out` is not as long as `q`.
    fn swing_angles_batch(
        &self,
        joint: Joint<N>,
        q: &[Config<N>],
        out: &mut [Swing<()>],
    ) -> Result<(), ParameterError> {
        batch_length(q.len(), out.len())?;
        for (q, out) in q.iter().zip(out) {
            *out = self.swing_angle(joint, q);
        }
        Ok(())
    }

    /// `θ̂_i` and `∇θ̂_i` of `joint` at every configuration of `q`, written to `out`.
    fn swing_gradients_batch(
        &self,
        joint: Joint<N>,
        q: &[Config<N>],
        out: &mut [Swing<Gradient<N>>],
    ) -> Result<(), ParameterError> {
        batch_length(q.len(), out.len())?;
        for (q, out) in q.iter().zip(out) {
            *out = self.swing_gradient(joint, q);
        }
        Ok(())
    }

    /// `θ̂_i`, `∇θ̂_i` and `H(θ̂_i)` of `joint` at every configuration of `q`, written to
    /// `out`.
    fn swing_hessians_batch(
        &self,
        joint: Joint<N>,
        q: &[Config<N>],
        out: &mut [Swing<Derivatives<N>>],
    ) -> Result<(), ParameterError> {
        batch_length(q.len(), out.len())?;
        for (q, out) in q.iter().zip(out) {
            *out = self.swing_hessian(joint, q);
        }
        Ok(())
    }
}

/// `Ok` when a batch's output has one entry per configuration.
pub(crate) fn batch_length(configurations: usize, out: usize) -> Result<(), ParameterError> {
    ParameterError::check(
        "swing batch output length",
        out as f64,
        "one entry per configuration",
        out == configurations,
    )
    .map(|_| ())
}
