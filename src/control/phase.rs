//! Where the controller is in the switching plan of Sec. 4 (Fig. 5).

use super::ControlError;
use super::torque::FailedDynamics;
use crate::joint::Joint;
use crate::trajectory::{Segment, Trapezoid};

/// Where the controller is in the switching plan.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Phase<const N: usize> {
    /// Every joint healthy: the hand follows the task's line.
    Tracking,
    /// `joint` failed and is locked at `at`: its swing angle is driven to zero (Eq. 29)
    /// while the lock value is chosen.
    Balancing {
        /// The failed joint.
        joint: Joint<N>,
        /// Where its brake holds it (rad).
        at: f64,
    },
    /// Brake released: the failed joint is moved to `lock` free-swinging (Eq. 32).
    Swinging {
        /// The failed joint.
        joint: Joint<N>,
        /// The lock value `ℓ` (rad).
        lock: f64,
    },
    /// Locked at `at`: the hand follows `line` to the target on `profile` (Eq. 21),
    /// starting at time `start`.
    Approaching {
        /// The failed joint.
        joint: Joint<N>,
        /// Where its brake holds it (rad).
        at: f64,
        /// The hand's line.
        line: Segment,
        /// Its timing.
        profile: Trapezoid,
        /// When it started (s).
        start: f64,
    },
    /// At the target, holding; `joint` is the failed joint, locked.
    Holding {
        /// The failed joint, if one failed.
        joint: Option<Joint<N>>,
    },
    /// Stopped by `error`, holding; a failed joint is locked.
    Faulted {
        /// The failed joint, if known.
        joint: Option<Joint<N>>,
        /// Why.
        error: ControlError,
    },
}

impl<const N: usize> Phase<N> {
    /// The failed joint, once detected.
    pub fn failed(&self) -> Option<Joint<N>> {
        match *self {
            Phase::Tracking => None,
            Phase::Balancing { joint, .. }
            | Phase::Swinging { joint, .. }
            | Phase::Approaching { joint, .. } => Some(joint),
            Phase::Holding { joint } | Phase::Faulted { joint, .. } => joint,
        }
    }

    /// How the controller models the failed joint: locked by its brake except while
    /// swinging.
    pub(super) fn dynamics(&self) -> FailedDynamics<N> {
        FailedDynamics::of(self.failed(), !matches!(self, Phase::Swinging { .. }))
    }

    /// A short name: `tracking`, `balancing`, `swinging`, `approaching`, `holding`,
    /// `faulted`.
    pub fn name(&self) -> &'static str {
        match self {
            Phase::Tracking => "tracking",
            Phase::Balancing { .. } => "balancing",
            Phase::Swinging { .. } => "swinging",
            Phase::Approaching { .. } => "approaching",
            Phase::Holding { .. } => "holding",
            Phase::Faulted { .. } => "faulted",
        }
    }
}
