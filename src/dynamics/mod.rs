//! Rigid-body dynamics of a serial chain (Eq. 9), the settling figures of a free-swinging
//! joint (Eqs. 13–15) and, with `analysis`, simulations of Figs. 3, 6 and 7.
//!
//! Everything works from a [`Chain`], so it runs for the numeric reference and for any
//! generated arm through [`Arm::chain`](crate::Arm::chain). The sign convention is that of
//! Eq. 9:
//!
//! `τ = M(q) q̈ + C(q, q̇) q̇ + V q̇ + g(q)`,
//!
//! where `τ` is the torque the actuators apply, `V = diag(V_ii)` holds each link's viscous
//! [`friction`](crate::Link::friction) and `g(q) = ∂P/∂q` is the torque that holds the arm
//! still against gravity, `P = Σ m_k g·c_k` being the potential energy (the chain's `g` is
//! the paper's *upward*-pointing vector, so gravity accelerates bodies by `−g`). Seen from
//! the swing angle (Eqs. 4–6), `g_i = −‖s*_{i−1} × ẑ_{i−1}‖ ‖ẑ_{i−1} × g‖ sin θ̂_i`.
//!
//! [`mass_matrix`] is the composite-rigid-body algorithm, [`rnea`] the recursive
//! Newton–Euler algorithm, [`forward_dynamics`] solves Eq. 9 for `q̈` by Cholesky. They
//! allocate nothing and are `no_std`. Degenerate input (a non-finite number, a singular
//! mass matrix, a joint without inertia or without gravity stiffness) is a
//! [`DynamicsError`], never NaN.

mod regressor;
mod rigid;
mod settle;

// The simulations run off-line, not at control rate: the real-time lints stop here.
#[cfg(feature = "analysis")]
#[allow(clippy::indexing_slicing, reason = "an off-line simulation, not control rate")]
mod release;
#[cfg(feature = "analysis")]
#[allow(clippy::indexing_slicing, reason = "an off-line simulation, not control rate")]
mod simulate;
#[cfg(feature = "analysis")]
#[allow(clippy::indexing_slicing, reason = "an off-line spline fit, not control rate")]
mod spline;

use core::fmt;

use nalgebra::{SMatrix, SVector};

use crate::chain::{Chain, ChainError};
use crate::joint::Joint;
use crate::parameter::ParameterError;
use crate::traits::Config;
use rigid::{Geometry, cholesky, solve_cholesky};

#[cfg(feature = "analysis")]
pub use release::{Release, ReleaseOptions, release};
pub use regressor::{GravityRegressor, Moments, gravity_regressor, moments};
pub use settle::{Motor, Settling, settling};
#[cfg(feature = "analysis")]
pub use simulate::{Gains, SimulationOptions, Tracking, oscillation_period, track};
#[cfg(feature = "analysis")]
pub use spline::JointSpline;

/// A vector with one entry per joint: rates, accelerations or torques.
pub type JointVector<const N: usize> = SVector<f64, N>;

/// The joint-space inertia matrix `M(q)` of Eq. 9, symmetric.
pub type MassMatrix<const N: usize> = SMatrix<f64, N, N>;

/// Relative size, against the largest diagonal entry of `M`, below which a Cholesky pivot
/// or a diagonal entry `M_ii` counts as zero: the arm has a direction of motion without
/// inertia (a point mass on its own joint axis, as the K-1207i's link 7).
pub const SINGULAR_TOLERANCE: f64 = 1e-12;

/// Whether [`rnea`] includes gravity.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Gravity {
    /// The base is accelerated upward by the chain's `g`: the result includes `g(q)`.
    On,
    /// No gravity: the result is `M q̈ + C q̇`.
    Off,
}

/// Why a dynamics computation has no answer; never NaN. Joints are numbered from 1.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum DynamicsError {
    /// An input, or a result computed from the chain's numbers, is not finite.
    NonFinite {
        /// What was not finite (`"q"`, `"q̇"`, `"q̈"`, `"τ"`, `"result"`, …).
        what: &'static str,
    },
    /// `M(q)` is not positive definite: the Cholesky pivot of `joint` vanished.
    SingularMass {
        /// The joint whose pivot vanished (1-based).
        joint: usize,
    },
    /// `M_ii = 0`: the links beyond the joint have no inertia about its axis (Eq. 12
    /// divides by it).
    ZeroInertia {
        /// The joint (1-based).
        joint: usize,
    },
    /// `‖s*_{i−1} × ẑ_{i−1}‖ ‖ẑ_{i−1} × g‖ = 0` (Eq. 7): gravity does not restore the
    /// joint, so it has no natural frequency.
    ZeroStiffness {
        /// The joint (1-based).
        joint: usize,
    },
    /// A parameter is out of range (a step, a duration, a gain, a motor, a trajectory).
    Parameter(ParameterError),
    /// The chain is outside the admissible ranges.
    Chain(ChainError),
}

impl From<ParameterError> for DynamicsError {
    fn from(error: ParameterError) -> Self {
        DynamicsError::Parameter(error)
    }
}

impl From<ChainError> for DynamicsError {
    fn from(error: ChainError) -> Self {
        DynamicsError::Chain(error)
    }
}

impl fmt::Display for DynamicsError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            DynamicsError::NonFinite { what } => write!(f, "{what} is not finite"),
            DynamicsError::SingularMass { joint } => write!(
                f,
                "the mass matrix is singular: no inertia is left for joint {joint}"
            ),
            DynamicsError::ZeroInertia { joint } => write!(
                f,
                "joint {joint} has no inertia about its axis (M_ii = 0, Eq. 12)"
            ),
            DynamicsError::ZeroStiffness { joint } => write!(
                f,
                "gravity does not restore joint {joint}: its axis or the links' first moment is vertical (Eq. 7)"
            ),
            DynamicsError::Parameter(error) => error.fmt(f),
            DynamicsError::Chain(error) => error.fmt(f),
        }
    }
}

impl core::error::Error for DynamicsError {}

/// The terms of Eq. 9 at one state `(q, q̇)`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MotionTerms<const N: usize> {
    /// `M(q)`.
    pub mass: MassMatrix<N>,
    /// `C(q, q̇) q̇`: centrifugal and Coriolis torques.
    pub coriolis: JointVector<N>,
    /// `g(q)`: the torques that hold the arm against gravity.
    pub gravity: JointVector<N>,
    /// `V q̇`: viscous friction.
    pub friction: JointVector<N>,
}

impl<const N: usize> MotionTerms<N> {
    /// Everything but the inertial term: `C q̇ + V q̇ + g`.
    pub fn bias(&self) -> JointVector<N> {
        self.coriolis + self.friction + self.gravity
    }

    /// Inverse dynamics, Eq. 9: the torques that give the accelerations `qdd`.
    pub fn torques(&self, qdd: &JointVector<N>) -> JointVector<N> {
        self.mass * qdd + self.bias()
    }

    /// The same terms with what `motor` adds to `joint`: its inertia to `M_ii`, its
    /// friction to `V_ii` (so `qd`, the rates the terms were computed at, is needed).
    pub fn with_motor(mut self, joint: Joint<N>, qd: &JointVector<N>, motor: Motor) -> Self {
        *joint.pair_mut(joint, &mut self.mass) += motor.inertia;
        *joint.entry_mut(&mut self.friction) += motor.friction * joint.entry(qd);
        self
    }

    /// Forward dynamics: `q̈ = M⁻¹ (τ − C q̇ − V q̇ − g)`, by Cholesky.
    pub fn accelerations(&self, tau: &JointVector<N>) -> Result<JointVector<N>, DynamicsError> {
        finite(tau, "τ")?;
        let lower = cholesky(&self.mass)?;
        finite(&solve_cholesky(&lower, &(tau - self.bias())), "result")
    }
}

/// `Ok(v)` when every entry is finite.
fn finite<const R: usize, const C: usize>(
    v: &SMatrix<f64, R, C>,
    what: &'static str,
) -> Result<SMatrix<f64, R, C>, DynamicsError> {
    if v.iter().all(|x| x.is_finite()) {
        Ok(*v)
    } else {
        Err(DynamicsError::NonFinite { what })
    }
}

/// The frames, axes and centres of mass at `q`, once `q` is known to be finite.
fn geometry<const N: usize>(chain: &Chain<N>, q: &Config<N>) -> Result<Geometry<N>, DynamicsError> {
    finite(q, "q")?;
    Ok(Geometry::new(chain, q))
}

/// The recursive Newton–Euler algorithm: `M q̈ + C q̇ (+ g with [`Gravity::On`])`, the
/// torques that give `qdd` at `(q, qd)` without friction. With `qd = 0` and gravity off
/// it is `M q̈`; with `qd = qdd = 0` and gravity on it is `g(q)`.
pub fn rnea<const N: usize>(
    chain: &Chain<N>,
    q: &Config<N>,
    qd: &JointVector<N>,
    qdd: &JointVector<N>,
    gravity: Gravity,
) -> Result<JointVector<N>, DynamicsError> {
    let geometry = geometry(chain, q)?;
    finite(qd, "q̇")?;
    finite(qdd, "q̈")?;
    finite(&geometry.rnea(chain, qd, qdd, gravity), "result")
}

/// `M(q)` by the composite-rigid-body algorithm.
pub fn mass_matrix<const N: usize>(
    chain: &Chain<N>,
    q: &Config<N>,
) -> Result<MassMatrix<N>, DynamicsError> {
    finite(&geometry(chain, q)?.mass_matrix(chain), "result")
}

/// `C(q, q̇) q̇`, the centrifugal and Coriolis torques.
pub fn coriolis<const N: usize>(
    chain: &Chain<N>,
    q: &Config<N>,
    qd: &JointVector<N>,
) -> Result<JointVector<N>, DynamicsError> {
    rnea(chain, q, qd, &JointVector::zeros(), Gravity::Off)
}

/// `g(q)`, the torques that hold the arm still against gravity.
pub fn gravity_torques<const N: usize>(
    chain: &Chain<N>,
    q: &Config<N>,
) -> Result<JointVector<N>, DynamicsError> {
    let zero = JointVector::zeros();
    rnea(chain, q, &zero, &zero, Gravity::On)
}

/// `V q̇` with `V = diag(V_ii)`, each link's viscous friction.
pub fn friction_torques<const N: usize>(
    chain: &Chain<N>,
    qd: &JointVector<N>,
) -> Result<JointVector<N>, DynamicsError> {
    finite(qd, "q̇")?;
    finite(
        &JointVector::from(chain.links.map(|link| link.friction)).component_mul(qd),
        "result",
    )
}

/// All terms of Eq. 9 at `(q, qd)`, sharing the kinematics.
pub fn motion_terms<const N: usize>(
    chain: &Chain<N>,
    q: &Config<N>,
    qd: &JointVector<N>,
) -> Result<MotionTerms<N>, DynamicsError> {
    let geometry = geometry(chain, q)?;
    let zero = JointVector::zeros();
    let terms = MotionTerms {
        mass: geometry.mass_matrix(chain),
        coriolis: geometry.rnea(chain, &finite(qd, "q̇")?, &zero, Gravity::Off),
        gravity: geometry.rnea(chain, &zero, &zero, Gravity::On),
        friction: friction_torques(chain, qd)?,
    };
    finite(&terms.mass, "result")?;
    finite(&terms.bias(), "result")?;
    Ok(terms)
}

/// Forward dynamics, Eq. 9 solved for `q̈`: `M⁻¹ (τ − C q̇ − V q̇ − g)`.
pub fn forward_dynamics<const N: usize>(
    chain: &Chain<N>,
    q: &Config<N>,
    qd: &JointVector<N>,
    tau: &JointVector<N>,
) -> Result<JointVector<N>, DynamicsError> {
    motion_terms(chain, q, qd)?.accelerations(tau)
}

/// The kinetic energy `½ q̇ᵀ M(q) q̇`.
pub fn kinetic_energy<const N: usize>(
    chain: &Chain<N>,
    q: &Config<N>,
    qd: &JointVector<N>,
) -> Result<f64, DynamicsError> {
    finite(qd, "q̇")?;
    Ok(0.5 * qd.dot(&(mass_matrix(chain, q)? * qd)))
}

/// The potential energy `Σ m_k g·c_k` of gravity (zero at the world origin's height).
pub fn potential_energy<const N: usize>(
    chain: &Chain<N>,
    q: &Config<N>,
) -> Result<f64, DynamicsError> {
    let energy = geometry(chain, q)?.potential_energy(chain);
    finite(&nalgebra::Vector1::new(energy), "result").map(|e| e.x)
}

/// A state `(q, q̇)`.
pub type State<const N: usize> = (Config<N>, JointVector<N>);

/// One classical Runge–Kutta step of length `dt` from `state` at time `t` for
/// `q̈ = f(t, q, q̇)`; an error of `f` ends it.
pub fn rk4<const N: usize>(
    t: f64,
    dt: f64,
    (q, qd): State<N>,
    f: impl Fn(f64, &Config<N>, &JointVector<N>) -> Result<JointVector<N>, DynamicsError>,
) -> Result<State<N>, DynamicsError> {
    let k1 = (qd, f(t, &q, &qd)?);
    let (q2, v2) = (q + k1.0 * (0.5 * dt), qd + k1.1 * (0.5 * dt));
    let k2 = (v2, f(t + 0.5 * dt, &q2, &v2)?);
    let (q3, v3) = (q + k2.0 * (0.5 * dt), qd + k2.1 * (0.5 * dt));
    let k3 = (v3, f(t + 0.5 * dt, &q3, &v3)?);
    let (q4, v4) = (q + k3.0 * dt, qd + k3.1 * dt);
    let k4 = (v4, f(t + dt, &q4, &v4)?);
    let sixth = dt / 6.0;
    Ok((
        q + (k1.0 + k2.0 * 2.0 + k3.0 * 2.0 + k4.0) * sixth,
        qd + (k1.1 + k2.1 * 2.0 + k3.1 * 2.0 + k4.1) * sixth,
    ))
}
