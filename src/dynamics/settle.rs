//! How a free-swinging joint settles (Sec. 2.2): the linear model of Eq. 12 and its
//! damping ratio, natural frequency and time constant (Eqs. 13–15).

use super::rigid::zero_inertia;
use crate::admissible::{MAX_FRICTION, MAX_INERTIA};
use crate::parameter::ParameterError;
use super::{DynamicsError, MassMatrix, mass_matrix};
use crate::joint::Joint;
use crate::swing::Swing;
use crate::traits::{Config, SwingAngles};

/// What a motor still engaged with a free-swinging joint adds to it (Sec. 2.2: "if joint
/// `i` is free swinging with the motor engaged, `M_ii` and `V_ii` should reflect the
/// motor inertia and friction"). [`Motor::NONE`] for a disconnected motor, as in
/// Sec. 6.1.3.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Motor {
    /// Inertia reflected to the joint, added to `M_ii` (kg·m²).
    pub inertia: f64,
    /// Viscous friction reflected to the joint, added to `V_ii` (N·m·s/rad).
    pub friction: f64,
}

impl Motor {
    /// No motor: the link inertia and the joint's own friction only.
    pub const NONE: Motor = Motor {
        inertia: 0.0,
        friction: 0.0,
    };

    /// `Ok` when the inertia is from 0 to [`MAX_INERTIA`] and the friction from 0 to
    /// [`MAX_FRICTION`].
    pub(super) fn validated(self) -> Result<Motor, DynamicsError> {
        let inertia = "from 0 to 1e6 kg m^2";
        ParameterError::within("Motor::inertia", self.inertia, (0.0, MAX_INERTIA), inertia)?;
        let friction = "from 0 to 1e6 N m s/rad";
        ParameterError::within("Motor::friction", self.friction, (0.0, MAX_FRICTION), friction)?;
        Ok(self)
    }
}

/// `M_ii` (zero-based `i`), or [`DynamicsError::ZeroInertia`] unless it is above
/// [`SINGULAR_TOLERANCE`](super::SINGULAR_TOLERANCE) times the largest diagonal entry of `M`.
pub(super) fn joint_inertia<const N: usize>(
    mass: &MassMatrix<N>,
    i: usize,
) -> Result<f64, DynamicsError> {
    let inertia = mass[(i, i)];
    if inertia > zero_inertia(mass) {
        Ok(inertia)
    } else {
        Err(DynamicsError::ZeroInertia { joint: i + 1 })
    }
}

/// The linear settling model of a free-swinging joint `i` at one configuration,
/// `0 ≈ ε̈ + (V_ii/M_ii) ε̇ + (k/M_ii) ε` (Eq. 12).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Settling {
    /// `M_ii`, with the motor's inertia (kg·m²).
    pub inertia: f64,
    /// `V_ii*`, with the motor's friction (N·m·s/rad).
    pub friction: f64,
    /// The gravity stiffness `k = ‖s*_{i−1} × ẑ_{i−1}‖ ‖ẑ_{i−1} × g‖ = |(u_i1, u_i2)|`
    /// (N·m/rad).
    pub stiffness: f64,
    /// `ζ = V_ii / (2 √(M_ii k))` (Eq. 13, with `k` under the root beside `M_ii`: the
    /// paper's text shows only `M_ii` there, but `ζ` is dimensionless only with both, and
    /// only with both does Sec. 6.1.3's `ζ ∈ [0.046, 0.145]` come out).
    pub damping_ratio: f64,
    /// `ω_n = √(k / M_ii)` (rad/s, Eq. 14).
    pub natural_frequency: f64,
    /// `τ_c = 2 M_ii / V_ii` (s, Eq. 15); [`f64::INFINITY`] without friction, when the
    /// oscillation never decays.
    pub time_constant: f64,
}

impl Settling {
    /// The linear model from its three numbers; `joint` (1-based) names errors.
    fn new(
        joint: usize,
        inertia: f64,
        friction: f64,
        stiffness: f64,
    ) -> Result<Settling, DynamicsError> {
        if !(inertia.is_finite() && friction.is_finite() && stiffness.is_finite()) {
            return Err(DynamicsError::NonFinite { what: "result" });
        }
        if inertia <= 0.0 {
            return Err(DynamicsError::ZeroInertia { joint });
        }
        if stiffness <= 0.0 {
            return Err(DynamicsError::ZeroStiffness { joint });
        }
        if friction < 0.0 {
            return Err(DynamicsError::Parameter(ParameterError {
                name: "Link::friction",
                value: friction,
                admissible: "not negative",
            }));
        }
        Ok(Settling {
            inertia,
            friction,
            stiffness,
            damping_ratio: friction / (2.0 * libm::sqrt(inertia * stiffness)),
            natural_frequency: libm::sqrt(stiffness / inertia),
            time_constant: if friction > 0.0 {
                2.0 * inertia / friction
            } else {
                f64::INFINITY
            },
        })
    }

    /// The damped frequency `ω_d = ω_n √(1 − ζ²)` (rad/s); `None` unless underdamped
    /// (`ζ < 1`).
    pub fn damped_frequency(&self) -> Option<f64> {
        let zeta = self.damping_ratio;
        (zeta < 1.0).then(|| self.natural_frequency * libm::sqrt(1.0 - zeta * zeta))
    }

    /// The period of the decaying oscillation, `2π / ω_d` (s); `None` unless underdamped.
    pub fn damped_period(&self) -> Option<f64> {
        self.damped_frequency()
            .map(|w| 2.0 * core::f64::consts::PI / w)
    }
}

/// Eqs. 12–15 for `joint` free-swinging at `q`: `M_ii` from `M(q)` (Eq. 9), `V_ii` the
/// chain's friction of the joint, `k = |(u_i1, u_i2)|` from the swing terms (Eqs. 4–5),
/// each with what `motor` adds.
///
/// Errors: a non-finite `q`; [`DynamicsError::ZeroInertia`] when `M_ii` is not above
/// [`SINGULAR_TOLERANCE`](super::SINGULAR_TOLERANCE) times the largest diagonal entry of `M` (a point mass on its
/// own axis); [`DynamicsError::ZeroStiffness`] where Eq. 7 applies.
pub fn settling<A: SwingAngles<N>, const N: usize>(
    arm: &A,
    joint: Joint<N>,
    q: &Config<N>,
    motor: Motor,
) -> Result<Settling, DynamicsError> {
    let motor = motor.validated()?;
    let chain = arm.chain();
    let mut mass = mass_matrix(chain, q)?;
    *joint.pair_mut(joint, &mut mass) += motor.inertia;
    let inertia = joint_inertia(&mass, joint.index())?;
    let terms = arm.swing_terms(joint, q);
    if Swing::from_terms(terms).is_axis_aligned() {
        return Err(DynamicsError::ZeroStiffness {
            joint: joint.number(),
        });
    }
    Settling::new(
        joint.number(),
        inertia,
        joint.of(&chain.links).friction + motor.friction,
        libm::hypot(terms.u1, terms.u2),
    )
}
