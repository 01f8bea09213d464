//! An arm whose swing angles are degraded on purpose, to hold the analyses to what they
//! must do when the numbers are not usable: `NaN` where the value or the derivatives
//! would be, as non-finite arithmetic or an overflowing description would give them.

use swingarm::{
    Arm, Chain, Config, Derivatives, Gradient, Joint, Kinematics, Pose, Swing, SwingAngles, Terms,
};

/// Which numbers of the swing angles are spoiled.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Spoil {
    /// The value is NaN (a "regular" NaN) where `q2 > 2`.
    ValueAbove2,
    /// The gradients and Hessians are NaN everywhere; values stay right.
    Derivatives,
}

/// `arm` with its swing angles spoiled as `spoil` says.
pub struct Degraded<A> {
    /// The arm.
    pub arm: A,
    /// What is spoiled.
    pub spoil: Spoil,
}

impl<A> Degraded<A> {
    fn spoiled<const N: usize>(&self, q: &Config<N>) -> bool {
        match self.spoil {
            Spoil::ValueAbove2 => N > 1 && q[1] > 2.0,
            Spoil::Derivatives => false,
        }
    }
}

impl<A: Arm<N>, const N: usize> Arm<N> for Degraded<A> {
    fn name(&self) -> &str {
        self.arm.name()
    }

    fn chain(&self) -> &Chain<N> {
        self.arm.chain()
    }
}

impl<A: Kinematics<N>, const N: usize> Kinematics<N> for Degraded<A> {
    fn hand_pose(&self, q: &Config<N>) -> Pose {
        self.arm.hand_pose(q)
    }

    fn jacobian(&self, q: &Config<N>) -> swingarm::Jacobian<N> {
        self.arm.jacobian(q)
    }
}

/// `swing` with NaN for its value when `value`, and NaN derivatives when `derivatives`.
fn spoil<D>(swing: Swing<D>, value: bool, derivatives: Option<D>) -> Swing<D> {
    match swing {
        Swing::Regular {
            angle,
            derivatives: d,
        } => Swing::Regular {
            angle: if value { f64::NAN } else { angle },
            derivatives: derivatives.unwrap_or(d),
        },
        other => other,
    }
}

impl<A: SwingAngles<N>, const N: usize> SwingAngles<N> for Degraded<A> {
    fn swing_terms(&self, joint: Joint<N>, q: &Config<N>) -> Terms {
        self.arm.swing_terms(joint, q)
    }

    fn swing_angle(&self, joint: Joint<N>, q: &Config<N>) -> Swing<()> {
        spoil(self.arm.swing_angle(joint, q), self.spoiled(q), None)
    }

    fn swing_gradient(&self, joint: Joint<N>, q: &Config<N>) -> Swing<Gradient<N>> {
        let nan = (self.spoil == Spoil::Derivatives).then(|| Gradient::repeat(f64::NAN));
        spoil(self.arm.swing_gradient(joint, q), self.spoiled(q), nan)
    }

    fn swing_hessian(&self, joint: Joint<N>, q: &Config<N>) -> Swing<Derivatives<N>> {
        let nan = (self.spoil == Spoil::Derivatives).then(|| Derivatives {
            gradient: Gradient::repeat(f64::NAN),
            hessian: nalgebra::SMatrix::repeat(f64::NAN),
        });
        spoil(self.arm.swing_hessian(joint, q), self.spoiled(q), nan)
    }
}
