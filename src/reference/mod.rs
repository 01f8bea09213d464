//! The numeric reference: every runtime trait implemented from a [`Chain`]'s numbers at
//! run time, following the paper directly — composite masses (Eq. 2), the `s*` recursion
//! (Eq. 3), `u_i1` and `u_i2` (Eqs. 4–5) and Atan2 (Eq. 6).
//!
//! Gradients and Hessians are exact: the same code runs on num-dual's forward-mode dual
//! numbers (first order for gradients, second order for Hessians), never on finite
//! differences. It allocates nothing. It is the independent cross-check of the code the
//! compiler emits, and the baseline of its benchmarks.

mod scalar;

use nalgebra::{Const, Matrix3, U1, Vector3};
use num_dual::{Derivative, Dual2SVec64, DualSVec64};

use crate::chain::{Chain, Frame};
use crate::joint::Joint;
use crate::parameter::ParameterError;
use crate::payload::{Carry, Payload};
use crate::swing::{Derivatives, Gradient, Swing, Terms};
use crate::traits::{Arm, Config, Jacobian, Kinematics, Pose, SwingAngles};
pub(crate) use scalar::Normalised;
use scalar::{Recursion, Scalar, SwingTerms, atan2};

/// An arm evaluated from its numbers at run time.
///
/// ```
/// use swingarm::{Chain, Config, Frame, JointLimits, Link, Reference, SwingAngles, Joint};
/// // One link of 1 m and 1 kg turning about a horizontal axis (gravity up along y).
/// let link = Link {
///     fixed: Frame::dh(1.0, 0.0, (1.0, 0.0), (1.0, 0.0)),
///     mass: 1.0,
///     com: [-0.5, 0.0, 0.0],
///     inertia: [[0.0; 3]; 3],
///     limits: JointLimits::Free,
///     friction: 0.0,
/// };
/// let arm = Reference::new("Pendulum", Chain { base: Frame::IDENTITY, links: [link], gravity_up: [0.0, 9.8, 0.0] });
/// let joint = Joint::new(1).expect("one joint");
/// // Held horizontal, the pendulum would swing down through −π/2.
/// let swing = arm.swing_angle(joint, &Config::from([0.0]));
/// assert!((swing.angle() + core::f64::consts::FRAC_PI_2).abs() < 1e-15);
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct Reference<const N: usize> {
    name: String,
    /// The arm with the payload held now: what every evaluation reads.
    chain: Chain<N>,
    /// The arm as described, with the empty hand.
    empty: Chain<N>,
    payload: Payload,
}

impl<const N: usize> Reference<N> {
    /// The reference for `chain`, reporting `name`.
    pub fn new(name: impl Into<String>, chain: Chain<N>) -> Self {
        Reference {
            name: name.into(),
            chain,
            empty: chain,
            payload: Payload::NONE,
        }
    }

    /// The transforms of frames `1..=N` in the base frame at `q` (frame 0 is `chain.base`).
    pub fn frames(&self, q: &Config<N>) -> [Frame; N] {
        let mut current = self.chain.base;
        core::array::from_fn(|k| {
            current = compose(&current, q[k], &self.chain.links[k].fixed);
            current
        })
    }
}

/// `parent · RotZ(q) · fixed`.
fn compose(parent: &Frame, q: f64, fixed: &Frame) -> Frame {
    let (s, c) = libm::sincos(q);
    let parent_r = Matrix3::from(parent.rotation).transpose();
    let turn = Matrix3::new(c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0);
    let fixed_r = Matrix3::from(fixed.rotation).transpose();
    let r = parent_r * turn;
    let t = Vector3::from(parent.translation) + r * Vector3::from(fixed.translation);
    let rotation = (r * fixed_r).transpose();
    Frame {
        rotation: rotation.into(),
        translation: t.into(),
    }
}

impl<const N: usize> Arm<N> for Reference<N> {
    fn name(&self) -> &str {
        &self.name
    }

    fn chain(&self) -> &Chain<N> {
        &self.chain
    }
}

impl<const N: usize> Carry<N> for Reference<N> {
    fn payload(&self) -> &Payload {
        &self.payload
    }

    fn carry(&mut self, payload: Payload) -> Result<(), ParameterError> {
        payload.check()?;
        self.chain = self.empty.carrying(&payload);
        self.payload = payload;
        Ok(())
    }
}

impl<const N: usize> Kinematics<N> for Reference<N> {
    fn hand_pose(&self, q: &Config<N>) -> Pose {
        let hand = match self.frames(q).last() {
            Some(frame) => *frame,
            None => self.chain.base,
        };
        Pose {
            position: Vector3::from(hand.translation),
            rotation: Matrix3::from(hand.rotation).transpose(),
        }
    }

    fn jacobian(&self, q: &Config<N>) -> Jacobian<N> {
        let frames = self.frames(q);
        let hand = Vector3::from(
            frames
                .last()
                .map_or(self.chain.base.translation, |f| f.translation),
        );
        let mut jacobian = Jacobian::<N>::zeros();
        let mut previous = self.chain.base;
        for (k, frame) in frames.iter().enumerate() {
            // Joint k + 1 turns about z of frame k, through that frame's origin.
            let axis = Vector3::new(
                previous.rotation[0][2],
                previous.rotation[1][2],
                previous.rotation[2][2],
            );
            let linear = axis.cross(&(hand - Vector3::from(previous.translation)));
            jacobian.fixed_view_mut::<3, 1>(0, k).copy_from(&linear);
            jacobian.fixed_view_mut::<3, 1>(3, k).copy_from(&axis);
            previous = *frame;
        }
        jacobian
    }
}

/// `q` lifted to first-order dual numbers, seeded along each joint.
fn seed_first<const N: usize>(q: &Config<N>) -> [DualSVec64<N>; N] {
    core::array::from_fn(|k| {
        DualSVec64::new(q[k], Derivative::derivative_generic(Const::<N>, U1, k))
    })
}

/// `q` lifted to second-order dual numbers, seeded along each joint.
fn seed_second<const N: usize>(q: &Config<N>) -> [Dual2SVec64<N>; N] {
    core::array::from_fn(|k| {
        Dual2SVec64::new(
            q[k],
            Derivative::derivative_generic(U1, Const::<N>, k),
            Derivative::none(),
        )
    })
}

/// Eq. 6 with Eq. 7 and `θ̂ = π` as values; `extract` reads derivatives off the dual result.
fn swing<D: Scalar, T>(terms: SwingTerms<D>, extract: impl FnOnce(D) -> T) -> Swing<T> {
    Swing::classify(terms.u1.re(), terms.u2.re(), terms.scale, |angle| {
        extract(atan2(terms.u1, terms.u2, angle))
    })
}

fn gradient_of<const N: usize>(theta: DualSVec64<N>) -> Gradient<N> {
    theta.eps.unwrap_generic(Const::<N>, U1)
}

fn derivatives_of<const N: usize>(theta: Dual2SVec64<N>) -> Derivatives<N> {
    let gradient = theta.v1.unwrap_generic(U1, Const::<N>).transpose();
    let hessian = theta.v2.unwrap_generic(Const::<N>, Const::<N>);
    Derivatives { gradient, hessian }
}

/// Whether every joint angle of `q` is finite; the reference answers [`Swing::Invalid`]
/// for every joint of any other configuration.
fn finite<const N: usize>(q: &Config<N>) -> bool {
    q.iter().all(|x| x.is_finite())
}

impl<const N: usize> SwingAngles<N> for Reference<N> {
    /// The physical terms (torques, Eq. 30): the recursion's, for unit gravity and mass
    /// fractions, times `‖g‖` and the total mass. NaN for a configuration that is not
    /// finite.
    fn swing_terms(&self, joint: Joint<N>, q: &Config<N>) -> Terms {
        let q: [f64; N] = (*q).into();
        let recursion = Recursion::new(&self.chain, &q);
        let (t, physical) = (recursion.joint(joint.index()), recursion.physical());
        Terms {
            u1: t.u1 * physical,
            u2: t.u2 * physical,
            scale: t.scale * physical,
        }
    }

    fn swing_angle(&self, joint: Joint<N>, q: &Config<N>) -> Swing<()> {
        if !finite(q) {
            return Swing::Invalid;
        }
        let q: [f64; N] = (*q).into();
        swing(Recursion::new(&self.chain, &q).joint(joint.index()), |_| ())
    }

    fn swing_gradient(&self, joint: Joint<N>, q: &Config<N>) -> Swing<Gradient<N>> {
        if !finite(q) {
            return Swing::Invalid;
        }
        let q = seed_first(q);
        swing(
            Recursion::new(&self.chain, &q).joint(joint.index()),
            gradient_of,
        )
    }

    fn swing_hessian(&self, joint: Joint<N>, q: &Config<N>) -> Swing<Derivatives<N>> {
        if !finite(q) {
            return Swing::Invalid;
        }
        let q = seed_second(q);
        swing(
            Recursion::new(&self.chain, &q).joint(joint.index()),
            derivatives_of,
        )
    }

    fn swing_angles(&self, q: &Config<N>) -> [Swing<()>; N] {
        if !finite(q) {
            return [Swing::Invalid; N];
        }
        let q: [f64; N] = (*q).into();
        Recursion::new(&self.chain, &q)
            .all()
            .map(|terms| swing(terms, |_| ()))
    }

    fn swing_gradients(&self, q: &Config<N>) -> [Swing<Gradient<N>>; N] {
        if !finite(q) {
            return [Swing::Invalid; N];
        }
        let q = seed_first(q);
        Recursion::new(&self.chain, &q)
            .all()
            .map(|terms| swing(terms, gradient_of))
    }

    fn swing_hessians(&self, q: &Config<N>) -> [Swing<Derivatives<N>>; N] {
        if !finite(q) {
            return [Swing::Invalid; N];
        }
        let q = seed_second(q);
        Recursion::new(&self.chain, &q)
            .all()
            .map(|terms| swing(terms, derivatives_of))
    }
}
