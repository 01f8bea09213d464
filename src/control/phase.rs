//! Where the controller is in the switching plan of Sec. 4 (Fig. 5), each phase with the
//! data only it needs, and which brakes it holds.

use nalgebra::Vector3;

use super::ControlError;
use super::search::LockSearch;
use super::torque::FailedDynamics;
use crate::joint::Joint;
use crate::trajectory::{HandPath, Segment, Trapezoid};

/// A straight hand line being followed: the path, its timing, and when it started.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Line {
    /// The hand's path.
    pub path: Segment,
    /// Its timing.
    pub profile: Trapezoid,
    /// When it started (s, controller time).
    pub start: f64,
}

impl Line {
    /// Where the hand should be at time `t` (s).
    pub fn point(&self, t: f64) -> Vector3<f64> {
        let progress = self.profile.progress(t - self.start);
        self.path.point(progress * self.path.length())
    }

    /// Whether the line has ended by time `t` (s).
    pub fn ended(&self, t: f64) -> bool {
        t - self.start >= self.profile.duration()
    }
}

/// Where the controller is in the switching plan.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Phase<const N: usize> {
    /// Every joint healthy: the hand follows the task's line.
    Tracking {
        /// The line.
        line: Line,
    },
    /// `joint` failed and is locked at `at`: its swing angle is driven to zero (Eq. 29)
    /// while the lock value is chosen.
    Balancing {
        /// The failed joint.
        joint: Joint<N>,
        /// Where its brake holds it (rad).
        at: f64,
        /// The choice of the lock value so far.
        search: LockSearch,
        /// The swing angle's rate on its ramp toward zero (rad/s).
        speed: f64,
    },
    /// Brake released: the failed joint is moved to `lock` free-swinging (Eq. 32).
    Swinging {
        /// The failed joint.
        joint: Joint<N>,
        /// The lock value `ℓ` (rad).
        lock: f64,
        /// The failed joint's rate on its ramp toward `lock` (rad/s).
        speed: f64,
    },
    /// Locked at `at`: the hand follows `line` to the target (Eq. 21).
    Approaching {
        /// The failed joint.
        joint: Joint<N>,
        /// Where its brake holds it (rad).
        at: f64,
        /// The hand's line.
        line: Line,
    },
    /// At the target, holding; `joint` is the failed joint, locked.
    Holding {
        /// The failed joint, if one failed.
        joint: Option<Joint<N>>,
    },
    /// Stopped by `error` at time `since`: every brake applied, the fault latched (see
    /// the module's safe state).
    Faulted {
        /// The failed joint, if one was known.
        joint: Option<Joint<N>>,
        /// Why.
        error: ControlError,
        /// When (s, controller time).
        since: f64,
    },
}

impl<const N: usize> Phase<N> {
    /// The failed joint, once detected.
    pub fn failed(&self) -> Option<Joint<N>> {
        match *self {
            Phase::Tracking { .. } => None,
            Phase::Balancing { joint, .. }
            | Phase::Swinging { joint, .. }
            | Phase::Approaching { joint, .. } => Some(joint),
            Phase::Holding { joint } | Phase::Faulted { joint, .. } => joint,
        }
    }

    /// The brakes this phase holds applied: the failed joint's except while it swings,
    /// every one when faulted.
    pub fn engaged(&self) -> [bool; N] {
        match self {
            Phase::Faulted { .. } => [true; N],
            Phase::Tracking { .. } | Phase::Swinging { .. } => [false; N],
            Phase::Balancing { .. } | Phase::Approaching { .. } | Phase::Holding { .. } => {
                let failed = self.failed();
                Joint::each(|joint| Some(joint) == failed)
            }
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
            Phase::Tracking { .. } => "tracking",
            Phase::Balancing { .. } => "balancing",
            Phase::Swinging { .. } => "swinging",
            Phase::Approaching { .. } => "approaching",
            Phase::Holding { .. } => "holding",
            Phase::Faulted { .. } => "faulted",
        }
    }
}
