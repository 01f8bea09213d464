//! Batch evaluation of swing angles for any chain read at run time: [`BatchReference`],
//! the numeric reference's recursions run on [`LANES`] configurations per call, laid out
//! as a structure of arrays so that every operation is a vector instruction, with the
//! gradient and the Hessian carried structurally instead of by dual numbers.
//!
//! `θ̂_i = arg G − arg S + π`, where `G` (gravity in frame `i − 1`) depends on the joints
//! before `i` and `S` (`s*_{i−1}`, Eq. 3) on `i` and the joints after it: each vector's
//! partials are the recursion's own rotations applied to partials (a rotation about `z`
//! differentiates into a quarter turn), and the Hessian is block-diagonal. `u_i1`, `u_i2` and
//! the scale are computed operation for operation as [`Reference`] computes them, from
//! the sines and cosines generated code takes (`math::sin_cos_all`, four lanes a call):
//! the swing angle agrees with the reference's to rounding, and so do the gradients and
//! Hessians with its dual numbers.
//!
//! [`BatchReference`] implements [`SwingAngles`] (one configuration: the same kernel on
//! one lane) and [`Kinematics`] (the reference's), so every analysis runs on it; the
//! range finder and the table use it from the command line. Its batch methods (the
//! `*_batch` methods of [`SwingAngles`], which other arms answer one configuration at a
//! time) take a slice of configurations and fill a slice of answers, [`LANES`] at a
//! time; [`BatchReference::swing_gradients_into`] takes and fills flat row-major arrays:
//!
//! ```
//! use swingarm::batch::BatchReference;
//! use swingarm::{Chain, Config, Frame, Joint, JointLimits, Link, Swing, SwingAngles};
//! let link = |a: f64| Link {
//!     fixed: Frame::dh(a, 0.0, (1.0, 0.0), (1.0, 0.0)),
//!     mass: 1.0,
//!     com: [-0.5 * a, 0.0, 0.0],
//!     inertia: [[0.0; 3]; 3],
//!     limits: JointLimits::Free,
//!     friction: 0.0,
//! };
//! let chain = Chain { base: Frame::IDENTITY, links: [link(1.0), link(0.5)], gravity_up: [0.0, 9.81, 0.0] };
//! let arm = BatchReference::new("Double pendulum", chain);
//! let configurations: Vec<Config<2>> = (0..10).map(|k| Config::from([0.1 * k as f64, 0.2])).collect();
//! let mut swings = vec![Swing::Invalid; configurations.len()];
//! let joint = Joint::new(1).expect("joint 1");
//! arm.swing_gradients_batch(joint, &configurations, &mut swings).expect("one answer each");
//! assert!(swings.iter().all(|s| s.gradient().is_some()));
//! ```

mod lanes;

use crate::chain::Chain;
use crate::joint::Joint;
use crate::parameter::ParameterError;
use crate::reference::Reference;
use crate::swing::{Derivatives, Gradient, Swing, Terms};
use crate::traits::{Arm, Config, Jacobian, Kinematics, Pose, SwingAngles, batch_length};
use lanes::{Lane, Prepared};

/// Configurations evaluated per kernel call: four `f64` lanes fill an AVX register (two
/// SSE registers on a baseline build).
pub const LANES: usize = 4;

/// An arm evaluated from its numbers at run time, [`LANES`] configurations at a time;
/// the same answers as [`Reference`] to rounding, tens of times faster for gradients and
/// Hessians even one at a time.
#[derive(Clone, Debug, PartialEq)]
pub struct BatchReference<const N: usize> {
    reference: Reference<N>,
    prepared: Prepared<N>,
}

impl<const N: usize> BatchReference<N> {
    /// The evaluator for `chain`, reporting `name`.
    pub fn new(name: impl Into<String>, chain: Chain<N>) -> Self {
        Self::from_reference(Reference::new(name, chain))
    }

    /// The evaluator of the same arm as `reference`.
    pub fn from_reference(reference: Reference<N>) -> Self {
        let prepared = Prepared::new(reference.chain());
        BatchReference {
            reference,
            prepared,
        }
    }

    /// The numeric reference of the same arm.
    pub fn reference(&self) -> &Reference<N> {
        &self.reference
    }

    /// `θ̂_i` and `∇θ̂_i` of `joint` for `n` configurations given as flat row-major
    /// arrays (an `n × N` array, as numpy hands them over): `q[N·r + k]` is joint `k + 1`
    /// of configuration `r`; writes `theta[r]` (the angle of [`Swing::angle`]: 0 by
    /// Eq. 7, π when inverted, NaN for a configuration that is not finite) and the
    /// gradient's row `gradient[N·r..N·r + N]` (zeros where it is undefined). An error,
    /// with nothing written, unless `q` holds whole configurations and `theta` and
    /// `gradient` one entry and one row for each.
    pub fn swing_gradients_into(
        &self,
        joint: Joint<N>,
        q: &[f64],
        theta: &mut [f64],
        gradient: &mut [f64],
    ) -> Result<(), ParameterError> {
        let n = theta.len();
        let whole = N > 0 && q.len() == n * N && gradient.len() == n * N;
        ParameterError::check(
            "BatchReference::swing_gradients_into q",
            q.len() as f64,
            "N values per entry of theta, and as many in gradient",
            whole,
        )?;
        for ((q, theta), gradient) in q
            .chunks(LANES * N)
            .zip(theta.chunks_mut(LANES))
            .zip(gradient.chunks_mut(LANES * N))
        {
            let lanes = transposed_flat::<N>(q);
            let swings = lanes::gradients(&self.prepared, joint.index(), &lanes);
            for ((swing, theta), row) in swings.iter().zip(theta).zip(gradient.chunks_mut(N)) {
                *theta = match swing {
                    Swing::Invalid => f64::NAN,
                    swing => swing.angle(),
                };
                match swing.gradient() {
                    Some(g) => row.copy_from_slice(g.as_slice()),
                    None => row.fill(0.0),
                }
            }
        }
        Ok(())
    }

    /// `q` and `out` in chunks of [`LANES`], each transposed into lanes and evaluated by
    /// `kernel` (a short last chunk repeats its last configuration in the unused lanes).
    fn batch<T: Copy>(
        q: &[Config<N>],
        out: &mut [T],
        kernel: impl Fn(&[Lane<LANES>; N]) -> [T; LANES],
    ) -> Result<(), ParameterError> {
        batch_length(q.len(), out.len())?;
        for (q, out) in q.chunks(LANES).zip(out.chunks_mut(LANES)) {
            let answers = kernel(&transposed(q));
            out.copy_from_slice(&answers[..out.len()]);
        }
        Ok(())
    }
}

/// Up to [`LANES`] configurations as lanes: `lanes[k][l]` is joint `k` of configuration
/// `l`; missing configurations repeat the last one.
fn transposed<const N: usize>(q: &[Config<N>]) -> [Lane<LANES>; N] {
    core::array::from_fn(|k| core::array::from_fn(|l| q.get(l).or(q.last()).map_or(0.0, |q| q[k])))
}

/// Up to [`LANES`] row-major configurations of `N` values as lanes.
fn transposed_flat<const N: usize>(q: &[f64]) -> [Lane<LANES>; N] {
    let rows = q.len() / N.max(1);
    core::array::from_fn(|k| {
        core::array::from_fn(|l| {
            let row = l.min(rows.saturating_sub(1));
            q.get(row * N + k).copied().unwrap_or(0.0)
        })
    })
}

/// One configuration as one lane.
fn single<const N: usize>(q: &Config<N>) -> [Lane<1>; N] {
    core::array::from_fn(|k| [q[k]])
}

impl<const N: usize> Arm<N> for BatchReference<N> {
    fn name(&self) -> &str {
        self.reference.name()
    }

    fn chain(&self) -> &Chain<N> {
        self.reference.chain()
    }
}

impl<const N: usize> Kinematics<N> for BatchReference<N> {
    fn hand_pose(&self, q: &Config<N>) -> Pose {
        self.reference.hand_pose(q)
    }

    fn jacobian(&self, q: &Config<N>) -> Jacobian<N> {
        self.reference.jacobian(q)
    }
}

impl<const N: usize> SwingAngles<N> for BatchReference<N> {
    fn swing_terms(&self, joint: Joint<N>, q: &Config<N>) -> Terms {
        self.reference.swing_terms(joint, q)
    }

    fn swing_angle(&self, joint: Joint<N>, q: &Config<N>) -> Swing<()> {
        let [swing] = lanes::angles(&self.prepared, joint.index(), &single(q));
        swing
    }

    fn swing_gradient(&self, joint: Joint<N>, q: &Config<N>) -> Swing<Gradient<N>> {
        let [swing] = lanes::gradients(&self.prepared, joint.index(), &single(q));
        swing
    }

    fn swing_hessian(&self, joint: Joint<N>, q: &Config<N>) -> Swing<Derivatives<N>> {
        let [swing] = lanes::hessians(&self.prepared, joint.index(), &single(q));
        swing
    }

    fn swing_angles_batch(
        &self,
        joint: Joint<N>,
        q: &[Config<N>],
        out: &mut [Swing<()>],
    ) -> Result<(), ParameterError> {
        Self::batch(q, out, |lanes| {
            lanes::angles(&self.prepared, joint.index(), lanes)
        })
    }

    fn swing_gradients_batch(
        &self,
        joint: Joint<N>,
        q: &[Config<N>],
        out: &mut [Swing<Gradient<N>>],
    ) -> Result<(), ParameterError> {
        Self::batch(q, out, |lanes| {
            lanes::gradients(&self.prepared, joint.index(), lanes)
        })
    }

    fn swing_hessians_batch(
        &self,
        joint: Joint<N>,
        q: &[Config<N>],
        out: &mut [Swing<Derivatives<N>>],
    ) -> Result<(), ParameterError> {
        Self::batch(q, out, |lanes| {
            lanes::hessians(&self.prepared, joint.index(), lanes)
        })
    }
}
