//! A controller that survives a joint failure, stepped once per control tick.
//!
//! [`Controller`] is a state machine over the switching plan of Sec. 4 (Fig. 5), run at a
//! fixed control rate on any arm with the runtime's traits — the generated code of the
//! bundled robots, typically:
//!
//! 1. **tracking**: every joint healthy, the hand follows a straight line to the target
//!    (Eq. 18, weighted minimum-norm rates), computed torque on the arm's dynamics;
//! 2. **failure detected** from the tracking error: the joint that lags is braked where it
//!    is (locked, Eq. 20);
//! 3. **balancing**, locked: the healthy joints drive its swing angle to zero (Eq. 29)
//!    while the lock value `ℓ` is chosen inside `K_i` (one candidate per tick); then the
//!    brake is released;
//! 4. **swinging**, free: the healthy joints move the failed one to `ℓ` (Eq. 32, with the
//!    free-swinging correction of Sec. 3.2) and the brake is applied when it gets there;
//! 5. **approaching**, locked at `ℓ`: the hand follows a straight line to the target
//!    (Eq. 21);
//! 6. **holding** at the target.
//!
//! Each tick costs a bounded amount of work and allocates nothing: the controller uses
//! [`crate::failure`], [`crate::trajectory`] and [`crate::dynamics`] only, on fixed-size
//! arrays. The post-failure ranges `K_i` ([`crate::ranges`], which needs `std`) are found
//! before the loop and handed in as [`LockRange`]s. [`Plant`] simulates the arm (Eq. 9)
//! with actuators that can fail and brakes; with `std`, [`scenario`] runs the two
//! together and records a timeline.

#![deny(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::indexing_slicing,
    clippy::panic
)]

mod controller;
mod phase;
mod plant;
#[cfg(feature = "analysis")]
pub mod scenario;
mod search;
mod torque;

pub use controller::Controller;
pub use phase::Phase;
pub use plant::{FailureKind, Plant};
pub use torque::{FailedDynamics, computed_torque};

use core::fmt;

use crate::dynamics::{DynamicsError, JointVector, Motor};
use crate::failure::{FailureError, Weight};
use crate::joint::Joint;
use crate::traits::Config;
use crate::trajectory::ProfileError;

/// The values a failed joint can be locked at after switching: one segment of `K_i`
/// (Sec. 5.1), found by the range finder before the loop.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LockRange {
    /// Lower end (rad).
    pub lower: f64,
    /// Upper end (rad).
    pub upper: f64,
}

/// Feedback gains of the joint loop on top of the computed torque:
/// `q̈* = stiffness (q_ref − q) + damping (q̇_ref − q̇)`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Gains {
    /// Position gain (1/s²).
    pub stiffness: f64,
    /// Velocity gain (1/s).
    pub damping: f64,
}

/// How the controller runs.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Settings<const N: usize> {
    /// The control period (s).
    pub period: f64,
    /// The joint-rate weight `W` (Eq. 19).
    pub weight: Weight<N>,
    /// The joint loop's gains.
    pub gains: Gains,
    /// What each joint's motor adds to the arm's inertia and friction, in the controller's
    /// model as in the arm.
    pub motor: Motor,
    /// Torque residual of a joint that counts as its actuator's failure (N·m): the part of
    /// the last command that Eq. 9 says did not act.
    pub detection: f64,
    /// The largest `|θ̂_i|` at which the brake is released (rad, Sec. 4).
    pub release: f64,
    /// How near `ℓ`, and how slow, the failed joint must be for the brake to be applied
    /// (rad, rad/s).
    pub lock_tolerance: f64,
    /// Top speed of the swing angle in step 3 and of the failed joint in step 4 (rad/s).
    pub joint_speed: f64,
    /// Their acceleration (rad/s²).
    pub joint_acceleration: f64,
    /// Hand speed of the final approach (m/s), on a trapezoidal profile.
    pub hand_speed: f64,
    /// Lock values tried in `K_i`.
    pub candidates: usize,
}

impl<const N: usize> Default for Settings<N> {
    /// 1 kHz, `W = I`, a joint loop critically damped at 20 rad/s, no motor.
    fn default() -> Self {
        Settings {
            period: 1e-3,
            weight: Weight::identity(),
            gains: Gains {
                stiffness: 400.0,
                damping: 40.0,
            },
            motor: Motor::NONE,
            detection: 5.0,
            release: 2e-3,
            lock_tolerance: 5e-3,
            joint_speed: 0.25,
            joint_acceleration: 0.25,
            hand_speed: 0.25,
            candidates: 41,
        }
    }
}

/// What the controller reads each tick.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Measurement<const N: usize> {
    /// Joint values (rad).
    pub q: Config<N>,
    /// Joint rates (rad/s).
    pub qd: JointVector<N>,
}

/// A brake switch.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Brake<const N: usize> {
    /// Apply the joint's brake: it stops where it is.
    Apply(Joint<N>),
    /// Release it.
    Release(Joint<N>),
}

/// What happened in a tick.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Event<const N: usize> {
    /// A joint's actuator stopped delivering its torque.
    FailureDetected {
        /// The joint.
        joint: Joint<N>,
        /// Its torque residual when it was noticed (N·m).
        error: f64,
    },
    /// The lock value was chosen in `K_i`.
    LockChosen {
        /// The failed joint.
        joint: Joint<N>,
        /// `ℓ` (rad).
        value: f64,
    },
    /// The swing angle is zero and the brake was released.
    Released {
        /// The failed joint.
        joint: Joint<N>,
        /// Its swing angle at release (rad).
        swing_angle: f64,
    },
    /// The failed joint reached `ℓ` and the brake was applied.
    Locked {
        /// The failed joint.
        joint: Joint<N>,
        /// Where it is held (rad).
        at: f64,
    },
    /// The hand's straight line ended; the controller holds.
    Arrived {
        /// Distance from the measured hand to the target (m).
        hand_error: f64,
    },
    /// The controller cannot go on; it holds where it is.
    Fault(ControlError),
}

/// What the controller commands each tick.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Command<const N: usize> {
    /// Joint torques (N·m); a failed joint's entry is 0.
    pub torque: JointVector<N>,
    /// A brake switch, if any.
    pub brake: Option<Brake<N>>,
    /// What happened, if anything.
    pub event: Option<Event<N>>,
}

/// Why the controller stopped; never NaN.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum ControlError {
    /// A setting is out of range.
    Invalid {
        /// Which, and what it must be.
        what: &'static str,
    },
    /// A failure-mode computation had no answer.
    Failure(FailureError),
    /// The dynamics had no answer.
    Dynamics(DynamicsError),
    /// No `K_i` was handed in for the failed joint.
    NoRange {
        /// The joint's number, from 1.
        joint: usize,
    },
    /// No lock value in `K_i` lets the hand reach the target.
    Unreachable {
        /// The failed joint's number, from 1.
        joint: usize,
    },
    /// A healthy joint's reference would leave its limits.
    JointLimit {
        /// The joint's number, from 1.
        joint: usize,
        /// The value it would take (rad).
        value: f64,
    },
}

impl fmt::Display for ControlError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ControlError::Invalid { what } => write!(f, "invalid setting: {what}"),
            ControlError::Failure(error) => write!(f, "{error}"),
            ControlError::Dynamics(error) => write!(f, "{error}"),
            ControlError::NoRange { joint } => {
                write!(
                    f,
                    "no post-failure range K_{joint} was given for joint {joint}"
                )
            }
            ControlError::Unreachable { joint } => write!(
                f,
                "the target is unreachable: no lock value of joint {joint} in K_{joint} lets the hand reach it"
            ),
            ControlError::JointLimit { joint, value } => {
                write!(
                    f,
                    "joint {joint} would leave its limits (at {value:.4} rad)"
                )
            }
        }
    }
}

impl core::error::Error for ControlError {}

impl From<FailureError> for ControlError {
    fn from(error: FailureError) -> Self {
        ControlError::Failure(error)
    }
}

impl From<DynamicsError> for ControlError {
    fn from(error: DynamicsError) -> Self {
        ControlError::Dynamics(error)
    }
}

impl From<ProfileError> for ControlError {
    fn from(_: ProfileError) -> Self {
        ControlError::Invalid {
            what: "the task's duration must be positive",
        }
    }
}

/// Entry `joint` of a joint vector (a [`Joint`] is always in range).
fn entry<const N: usize>(v: &JointVector<N>, joint: Joint<N>) -> f64 {
    v.get(joint.index()).copied().unwrap_or(0.0)
}

/// Sets entry `joint` of a joint vector.
fn set<const N: usize>(v: &mut JointVector<N>, joint: Joint<N>, value: f64) {
    if let Some(x) = v.get_mut(joint.index()) {
        *x = value;
    }
}
