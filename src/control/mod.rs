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
//! Each tick costs a bounded amount of work ([`STEP_WORK`]) and allocates nothing: the
//! controller uses [`crate::failure`], [`crate::trajectory`] and [`crate::dynamics`] only,
//! on fixed-size arrays. The post-failure ranges `K_i` ([`crate::ranges`], which needs
//! `std`) are found before the loop and handed in as [`LockRange`]s. [`Plant`] simulates
//! the arm (Eq. 9) with actuators that can fail and brakes; with `std`, [`scenario`] runs
//! the two together and records a timeline.
//!
//! # The safe state
//!
//! Whatever it is fed, the controller never commands a non-finite torque. A **fault** is
//! anything after which its plan cannot be trusted:
//!
//! - a measurement that is not finite, or not plausible for an arm within
//!   [`SensorBounds`] (`v` its fastest joint rate, `a` its largest acceleration, `r` its
//!   sensors' resolution, `T` the control period): a rate `|q̇_i| > v`; a value that moved
//!   `|Δq_i| > v T + r` since the last tick; a rate that changed `|Δq̇_i| > a T` without
//!   coming to rest (`|q̇_i| ≤ a T`: a brake stops a joint faster than any actuator);
//!   a **frozen sensor**, `q_i` and `q̇_i` repeated bit for bit while
//!   `|q̇_i| T − a T²/4 > r` — a joint moving at `q̇_i` at both ends of a tick covers at
//!   least `|q̇_i| T − a T²/4`, so its reading must have changed (a sensor frozen while
//!   its joint is slower than that cannot be told from a healthy one at rest, and is not
//!   reported). The first measurement is compared with the start, at rest;
//! - a numerical failure: the dynamics, a swing angle that is not a finite regular value
//!   (Eq. 7's degenerate case is the value 0), a reference or a torque that is not finite,
//!   or a failure-mode computation without an answer ([`ControlError`]);
//! - a plan that cannot go on: no `K_i` for the failed joint, no lock value in it that lets
//!   the hand reach the target, a healthy joint's reference leaving its limits.
//!
//! On the tick of the fault the controller enters [`Phase::Faulted`]: the command of that
//! tick applies **every** brake ([`Brakes::APPLY_ALL`]), and so does every later command,
//! so a lost command cannot leave a brake released. The torque is the one that holds the
//! arm against gravity at the last valid measurement (the failed joint's entry zero), for
//! [`Settings::brake_time`], the time the brakes take to hold; from then on it is exactly
//! zero. This is a stop in the manner of IEC 60204-1's category 1: the actuators carry the
//! arm's weight while the brakes engage, so it does not drop, and then they are switched
//! off, so no stale or corrupt measurement can drive them; the torques come from a
//! configuration that passed every check, never from the faulty input. The fault is
//! reported once, as [`Event::Fault`] in the command of that tick, and latched: only
//! [`Controller::resume`], with the arm at rest under its brakes, leaves it.
//!
//! Parameters are checked when the controller and the plant are built
//! ([`Settings`]' bounds, the lock ranges against the joints' limits, [`Plant::new`]),
//! never later.

#![deny(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::indexing_slicing,
    clippy::panic
)]

mod brake;
mod carry;
mod controller;
mod error;
mod phase;
mod plant;
#[cfg(feature = "analysis")]
pub mod scenario;
mod search;
mod sensing;
mod settings;
mod switching;
mod torque;
mod work;

pub use brake::{Brake, Brakes};
pub use carry::Paused;
pub use controller::Controller;
pub use error::{ControlError, SensorFault};
pub use phase::{Line, Phase};
pub use plant::{FailureKind, MAX_PLANT_PERIOD, MAX_SUBSTEPS, Plant};
pub use search::LockSearch;
pub use settings::{
    Gains, MAX_CANDIDATES, MAX_PERIOD, MIN_PERIOD, MIN_RESOLUTION, SensorBounds, Settings,
};
pub use torque::{FailedDynamics, computed_torque};
pub use work::{LINE_ITERATIONS, LOCK_ITERATIONS, STEP_CALLS, STEP_WORK, Work};

use crate::dynamics::JointVector;
use crate::joint::Joint;
use crate::traits::Config;

/// The values a failed joint can be locked at after switching: one segment of `K_i`
/// (Sec. 5.1), found by the range finder before the loop. [`Controller::new`] requires
/// both ends finite, `lower ≤ upper`, and inside the joint's limits.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LockRange {
    /// Lower end (rad).
    pub lower: f64,
    /// Upper end (rad).
    pub upper: f64,
}

/// What the controller reads each tick.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Measurement<const N: usize> {
    /// Joint values (rad), continuous (not wrapped to `(−π, π]`).
    pub q: Config<N>,
    /// Joint rates (rad/s), at the same instant.
    pub qd: JointVector<N>,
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
    /// The controller faulted: every brake is applied and the fault is latched (see the
    /// module's safe state). Reported once, on the tick of the fault.
    Fault(ControlError),
}

/// What the controller commands each tick.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Command<const N: usize> {
    /// Joint torques (N·m), always finite; a failed joint's entry is 0.
    pub torque: JointVector<N>,
    /// The brake switches, one per joint, applied before the torques.
    pub brakes: Brakes<N>,
    /// What happened, if anything.
    pub event: Option<Event<N>>,
}

/// `Ok` when every entry of `v` is finite, else a numerical failure naming `what`.
fn finite<const N: usize>(v: &JointVector<N>, what: &'static str) -> Result<(), ControlError> {
    if v.iter().all(|x| x.is_finite()) {
        Ok(())
    } else {
        Err(ControlError::Numerical { what })
    }
}
