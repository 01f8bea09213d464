//! Why a controller cannot be built, or why it faulted: values, never NaN, each naming the
//! joint (from 1) or the parameter.

use core::fmt;

use crate::dynamics::DynamicsError;
use crate::failure::FailureError;
use crate::parameter::ParameterError;
use crate::trajectory::ProfileError;

/// Why the controller stopped, or could not be built.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum ControlError {
    /// A parameter is out of range.
    Invalid {
        /// Which, and what it must be.
        what: &'static str,
    },
    /// A lock range handed to [`super::Controller::new`] cannot be used.
    Range {
        /// The joint's number, from 1 (`ranges[joint − 1]`).
        joint: usize,
        /// Its lower end as given (rad).
        lower: f64,
        /// Its upper end as given (rad).
        upper: f64,
        /// What is wrong with it.
        problem: &'static str,
    },
    /// A measurement that no arm within the settings' [`super::SensorBounds`] can give.
    Sensor {
        /// The joint's number, from 1.
        joint: usize,
        /// What is wrong with its reading.
        fault: SensorFault,
    },
    /// [`super::Controller::resume`] was asked to start from an arm that moves.
    NotAtRest {
        /// The joint's number, from 1.
        joint: usize,
        /// Its rate (rad/s).
        rate: f64,
    },
    /// A computation inside the controller gave a value that is not finite.
    Numerical {
        /// What was not finite.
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
    /// A payload the arm cannot carry ([`crate::Payload::check`]): refused, the one held
    /// before kept.
    Payload(ParameterError),
    /// A healthy joint's configuration would leave its limits.
    JointLimit {
        /// The joint's number, from 1.
        joint: usize,
        /// The value it would take (rad).
        value: f64,
    },
}

/// What is wrong with one joint's reading (see the module's safe state for the bounds).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum SensorFault {
    /// `q_i` is NaN or infinite.
    NonFiniteValue,
    /// `q̇_i` is NaN or infinite.
    NonFiniteRate,
    /// `|q̇_i|` is above the fastest rate `v`.
    TooFast {
        /// The rate measured (rad/s).
        rate: f64,
        /// `v` (rad/s).
        bound: f64,
    },
    /// `q_i` moved more than `v T + r` in one tick.
    Jump {
        /// `|Δq_i|` (rad).
        change: f64,
        /// `v T + r` (rad).
        bound: f64,
    },
    /// `q̇_i` changed by more than `a T` in one tick without coming to rest.
    RateJump {
        /// `|Δq̇_i|` (rad/s).
        change: f64,
        /// `a T` (rad/s).
        bound: f64,
    },
    /// `q_i` and `q̇_i` repeat bit for bit, though at that rate the joint moved more
    /// than the sensor resolves.
    Frozen {
        /// The repeated rate (rad/s).
        rate: f64,
        /// The least rate at which a repeated reading is a frozen sensor (rad/s).
        bound: f64,
    },
}

impl ControlError {
    /// The same error, or [`ControlError::Numerical`] when a number it carries is NaN (a
    /// failure-mode computation fed NaN reports it so): a latched fault always equals
    /// itself and never prints NaN.
    pub(super) fn without_nan(self) -> Self {
        let carried = match self {
            ControlError::Failure(FailureError::RankDeficient { residual }) => residual,
            ControlError::Failure(FailureError::SwingTooLarge { swing_angle, .. }) => swing_angle,
            ControlError::Failure(FailureError::TorqueOutOfRange { ratio }) => ratio,
            ControlError::Failure(FailureError::NoConvergence { remaining }) => remaining,
            ControlError::JointLimit { value, .. } => value,
            ControlError::Payload(error) => error.value,
            _ => 0.0,
        };
        if carried.is_nan() {
            ControlError::Numerical {
                what: "result of a failure-mode computation",
            }
        } else {
            self
        }
    }
}

impl fmt::Display for ControlError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ControlError::Invalid { what } => write!(f, "invalid parameter: {what}"),
            ControlError::Range {
                joint,
                lower,
                upper,
                problem,
            } => write!(
                f,
                "the lock range of joint {joint} (`ranges[{}]`), [{lower}, {upper}], {problem}",
                joint.saturating_sub(1)
            ),
            ControlError::Sensor { joint, fault } => {
                write!(f, "implausible measurement of joint {joint}: {fault}")
            }
            ControlError::NotAtRest { joint, rate } => write!(
                f,
                "cannot resume while joint {joint} moves ({rate:.3e} rad/s): the arm must be at rest"
            ),
            ControlError::Numerical { what } => {
                write!(f, "numerical failure: the {what} is not finite")
            }
            ControlError::Failure(error) => write!(f, "{error}"),
            ControlError::Dynamics(error) => write!(f, "{error}"),
            ControlError::NoRange { joint } => write!(
                f,
                "no post-failure range K_{joint} was given for joint {joint}"
            ),
            ControlError::Unreachable { joint } => write!(
                f,
                "the target is unreachable: no lock value of joint {joint} in K_{joint} lets the hand reach it"
            ),
            ControlError::JointLimit { joint, value } => {
                write!(f, "joint {joint} would leave its limits (at {value:.4} rad)")
            }
            ControlError::Payload(error) => {
                write!(f, "payload refused, the one held before kept: {error}")
            }
        }
    }
}

impl fmt::Display for SensorFault {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SensorFault::NonFiniteValue => write!(f, "its value q is not finite"),
            SensorFault::NonFiniteRate => write!(f, "its rate q̇ is not finite"),
            SensorFault::TooFast { rate, bound } => write!(
                f,
                "its rate {rate:.4e} rad/s is above the fastest possible, {bound:.4e} rad/s"
            ),
            SensorFault::Jump { change, bound } => write!(
                f,
                "its value jumped {change:.4e} rad in one tick, more than the {bound:.4e} rad possible"
            ),
            SensorFault::RateJump { change, bound } => write!(
                f,
                "its rate changed {change:.4e} rad/s in one tick, more than the {bound:.4e} rad/s possible"
            ),
            SensorFault::Frozen { rate, bound } => write!(
                f,
                "its reading repeated exactly at {rate:.4e} rad/s (above {bound:.4e} rad/s it must change): the sensor is frozen"
            ),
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
            what: "the task's duration must be positive and finite",
        }
    }
}
