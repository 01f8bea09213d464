//! How the controller runs, and the bounds every setting is checked against when the
//! controller is built.

use nalgebra::Cholesky;

use super::ControlError;
use crate::dynamics::Motor;
use crate::failure::Weight;

/// The shortest control period (s): 1 µs.
pub const MIN_PERIOD: f64 = 1e-6;
/// The longest control period (s): 1 s.
pub const MAX_PERIOD: f64 = 1.0;
/// The most lock values tried in `K_i`, one per tick: 10 s at 1 kHz.
pub const MAX_CANDIDATES: usize = 10_000;
/// The finest sensor resolution (rad): far above the rounding of an `f64` joint value
/// within two turns (`4π · 2⁻⁵²` ≈ 3e-15 rad), so a frozen reading is told from one that
/// rounds to itself.
pub const MIN_RESOLUTION: f64 = 1e-12;
/// The largest motor inertia and friction: the admissible ranges of a link's inertia
/// (kg·m²) and of friction (N·m·s/rad).
const MAX_MOTOR: f64 = 1e6;

/// Feedback gains of the joint loop on top of the computed torque:
/// `q̈* = stiffness (q_ref − q) + damping (q̇_ref − q̇)`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Gains {
    /// Position gain (1/s²), `0 ≤ stiffness ≤ 1/T²`.
    pub stiffness: f64,
    /// Velocity gain (1/s), `0 ≤ damping ≤ 1/T`.
    pub damping: f64,
}

/// What the arm can do and what its sensors resolve: the bounds of a plausible
/// measurement (see the module's safe state). Set them from the arm's data sheet, with
/// margin; a measurement beyond them is a fault.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SensorBounds {
    /// The fastest any joint moves, `v` (rad/s), `0 < v ≤ 1000`.
    pub max_rate: f64,
    /// The largest acceleration actuators and gravity give any joint, `a` (rad/s²),
    /// `0 < a ≤ 1e6`; a brake may stop a joint faster.
    pub max_acceleration: f64,
    /// The finest step of the joint sensors, `r` (rad), `MIN_RESOLUTION ≤ r ≤ 0.01`.
    pub resolution: f64,
}

/// How the controller runs. [`Controller::new`](super::Controller::new) checks every
/// setting against the bound its documentation gives.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Settings<const N: usize> {
    /// The control period `T` (s), [`MIN_PERIOD`] to [`MAX_PERIOD`].
    pub period: f64,
    /// The joint-rate weight `W` (Eq. 19): finite, symmetric, positive definite.
    pub weight: Weight<N>,
    /// The joint loop's gains. Their bounds ask no more than correcting the whole
    /// position error (`stiffness T² ≤ 1`) or rate error (`damping T ≤ 1`) within one
    /// period: beyond them the loop over-corrects.
    pub gains: Gains,
    /// What each joint's motor adds to the arm's inertia and friction, in the controller's
    /// model as in the arm: each `0 ≤ x ≤ 1e6`.
    pub motor: Motor,
    /// Torque residual of a joint that counts as its actuator's failure (N·m), positive:
    /// the part of the last command that Eq. 9 says did not act.
    pub detection: f64,
    /// The largest `|θ̂_i|` at which the brake is released (rad, Sec. 4), `0 < x ≤ π`.
    pub release: f64,
    /// How near `ℓ`, and how slow, the failed joint must be for the brake to be applied
    /// (rad, rad/s), `0 < x ≤ π`; and how slow every joint must be to resume.
    pub lock_tolerance: f64,
    /// Top speed of the swing angle in step 3 and of the failed joint in step 4 (rad/s),
    /// positive, at most the sensors' `max_rate`.
    pub joint_speed: f64,
    /// Their acceleration (rad/s²), positive, at most the sensors' `max_acceleration`.
    pub joint_acceleration: f64,
    /// Hand speed of the final approach (m/s), on a trapezoidal profile, 1e-6 to 1000.
    pub hand_speed: f64,
    /// Lock values tried in `K_i`, 1 to [`MAX_CANDIDATES`].
    pub candidates: usize,
    /// The bounds of a plausible measurement.
    pub sensors: SensorBounds,
    /// How long the brakes take to hold the arm (s), 0 to 10: after a fault the torque
    /// holds the arm against gravity this long, then it is zero.
    pub brake_time: f64,
}

impl<const N: usize> Default for Settings<N> {
    /// 1 kHz, `W = I`, a joint loop critically damped at 20 rad/s, no motor; joints no
    /// faster than one turn a second and 100 rad/s², sensors resolving 1 nrad; brakes
    /// that hold within 0.1 s.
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
            sensors: SensorBounds {
                max_rate: core::f64::consts::TAU,
                max_acceleration: 100.0,
                resolution: 1e-9,
            },
            brake_time: 0.1,
        }
    }
}

impl<const N: usize> Settings<N> {
    /// `Ok` when every setting is within its bound; else the first that is not, named.
    pub fn validate(&self) -> Result<(), ControlError> {
        let period = self.period;
        let within = |x: f64, low: f64, high: f64| low <= x && x <= high;
        let positive_to = |x: f64, high: f64| 0.0 < x && x <= high;
        let sensors = self.sensors;
        let pi = core::f64::consts::PI;
        let checks = [
            (
                within(period, MIN_PERIOD, MAX_PERIOD),
                "Settings::period must be 1e-6 s to 1 s",
            ),
            (
                within(self.gains.stiffness * period * period, 0.0, 1.0),
                "Settings::gains.stiffness must be 0 to 1/period²",
            ),
            (
                within(self.gains.damping * period, 0.0, 1.0),
                "Settings::gains.damping must be 0 to 1/period",
            ),
            (
                within(self.motor.inertia, 0.0, MAX_MOTOR)
                    && within(self.motor.friction, 0.0, MAX_MOTOR),
                "Settings::motor's inertia and friction must be 0 to 1e6",
            ),
            (
                positive_to(self.detection, f64::MAX),
                "Settings::detection must be positive and finite",
            ),
            (
                positive_to(self.release, pi) && positive_to(self.lock_tolerance, pi),
                "Settings::release and lock_tolerance must be above 0 and at most pi",
            ),
            (
                positive_to(sensors.max_rate, 1e3)
                    && positive_to(sensors.max_acceleration, 1e6)
                    && within(sensors.resolution, MIN_RESOLUTION, 1e-2),
                "Settings::sensors must have 0 < max_rate <= 1000 rad/s, 0 < max_acceleration <= 1e6 rad/s², 1e-12 <= resolution <= 0.01 rad",
            ),
            (
                positive_to(self.joint_speed, sensors.max_rate)
                    && positive_to(self.joint_acceleration, sensors.max_acceleration),
                "Settings::joint_speed and joint_acceleration must be positive and within the sensors' max_rate and max_acceleration",
            ),
            (
                within(self.hand_speed, 1e-6, 1e3),
                "Settings::hand_speed must be 1e-6 m/s to 1000 m/s",
            ),
            (
                (1..=MAX_CANDIDATES).contains(&self.candidates),
                "Settings::candidates must be 1 to 10000",
            ),
            (
                within(self.brake_time, 0.0, 10.0),
                "Settings::brake_time must be 0 s to 10 s",
            ),
            (
                positive_definite(&self.weight),
                "Settings::weight must be finite, symmetric and positive definite",
            ),
        ];
        match checks.iter().find(|(ok, _)| !ok) {
            Some(&(_, what)) => Err(ControlError::Invalid { what }),
            None => Ok(()),
        }
    }
}

/// Whether `W` is finite, symmetric (to 1e-12 of its largest entry) and positive definite.
fn positive_definite<const N: usize>(weight: &Weight<N>) -> bool {
    let scale = weight.abs().max();
    scale.is_finite()
        && scale > 0.0
        && (weight - weight.transpose()).abs().max() <= 1e-12 * scale
        && Cholesky::new(*weight).is_some()
}
