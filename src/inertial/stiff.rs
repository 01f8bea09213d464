//! [`Stiff`]: an arm whose swing angles count only where gravity holds the joint firmly
//! enough — its gravity stiffness `|(u_i1, u_i2)| = ‖s*_{i−1} × ẑ_{i−1}‖ ‖ẑ_{i−1} × g‖`
//! (Eqs. 4–5, 11) at least a bound. Elsewhere it answers [`Swing::AxisAligned`], the case
//! of Eq. 7, so the range finder, run on it as it is, finds the `K_i` a joint can be
//! brought to with at least that stiffness. With a bound of zero it is the arm itself.

use crate::chain::Chain;
use crate::joint::Joint;
use crate::swing::{Derivatives, Gradient, Swing, Terms};
use crate::traits::{Arm, Config, SwingAngles};

/// `arm` with swing angles only where the gravity stiffness is at least `least` (N·m/rad).
#[derive(Clone, Copy, Debug)]
pub struct Stiff<'a, A> {
    /// The arm.
    pub arm: &'a A,
    /// The least gravity stiffness (N·m/rad), 0 or more.
    pub least: f64,
}

impl<A> Stiff<'_, A> {
    /// Whether the stiffness of `joint` at `q` is below the bound.
    fn soft<const N: usize>(&self, joint: Joint<N>, q: &Config<N>) -> bool
    where
        A: SwingAngles<N>,
    {
        if self.least <= 0.0 {
            return false;
        }
        let terms = self.arm.swing_terms(joint, q);
        libm::hypot(terms.u1, terms.u2) < self.least
    }

    /// `swing`, or [`Swing::AxisAligned`] where the joint is too soft.
    fn filtered<D, const N: usize>(
        &self,
        joint: Joint<N>,
        q: &Config<N>,
        swing: Swing<D>,
    ) -> Swing<D>
    where
        A: SwingAngles<N>,
    {
        match swing {
            Swing::Invalid => Swing::Invalid,
            _ if self.soft(joint, q) => Swing::AxisAligned,
            other => other,
        }
    }
}

impl<A: Arm<N>, const N: usize> Arm<N> for Stiff<'_, A> {
    fn name(&self) -> &str {
        self.arm.name()
    }

    fn chain(&self) -> &Chain<N> {
        self.arm.chain()
    }
}

impl<A: SwingAngles<N>, const N: usize> SwingAngles<N> for Stiff<'_, A> {
    fn swing_terms(&self, joint: Joint<N>, q: &Config<N>) -> Terms {
        self.arm.swing_terms(joint, q)
    }

    fn swing_angle(&self, joint: Joint<N>, q: &Config<N>) -> Swing<()> {
        self.filtered(joint, q, self.arm.swing_angle(joint, q))
    }

    fn swing_gradient(&self, joint: Joint<N>, q: &Config<N>) -> Swing<Gradient<N>> {
        self.filtered(joint, q, self.arm.swing_gradient(joint, q))
    }

    fn swing_hessian(&self, joint: Joint<N>, q: &Config<N>) -> Swing<Derivatives<N>> {
        self.filtered(joint, q, self.arm.swing_hessian(joint, q))
    }
}
