//! The `#[repr(C)]` types and the constants of the interface, as `include/swingarm.h`
//! declares them (a test holds the two to each other): fixed-size arrays of
//! [`MAX_JOINTS`] entries, of which an arm of `n` joints reads and writes the first `n`.

/// The most joints of a bundled arm: the length of every per-joint array.
pub const MAX_JOINTS: usize = 7;

/// The bundled arms, by the code C passes.
pub const ARM_PLANAR3R: i32 = 0;
/// The K-1207i of Sec. 6.2.
pub const ARM_K1207I: i32 = 1;
/// The Franka Panda.
pub const ARM_PANDA: i32 = 2;
/// The UR5.
pub const ARM_UR5: i32 = 3;
/// The xArm7.
pub const ARM_XARM7: i32 = 4;

/// No brake switch this tick.
pub const BRAKE_NONE: i32 = 0;
/// Apply the brake.
pub const BRAKE_APPLY: i32 = 1;
/// Release the brake.
pub const BRAKE_RELEASE: i32 = 2;

/// Nothing happened.
pub const EVENT_NONE: i32 = 0;
/// A joint's actuator failed (`value`: its torque residual, N·m).
pub const EVENT_FAILURE_DETECTED: i32 = 1;
/// The lock value was chosen in `K_i` (`value`: `ℓ`, rad).
pub const EVENT_LOCK_CHOSEN: i32 = 2;
/// The brake was released (`value`: the swing angle, rad).
pub const EVENT_RELEASED: i32 = 3;
/// The brake was applied at the lock value (`value`: where, rad).
pub const EVENT_LOCKED: i32 = 4;
/// The hand arrived (`value`: its distance from the target, m).
pub const EVENT_ARRIVED: i32 = 5;
/// The controller faulted: every brake applied, latched (`swingarm_controller_fault`).
pub const EVENT_FAULT: i32 = 6;

/// Every joint healthy, the hand on its line.
pub const PHASE_TRACKING: i32 = 0;
/// Locked, its swing angle driven to zero (Eq. 29).
pub const PHASE_BALANCING: i32 = 1;
/// Free-swinging toward the lock value (Eq. 32).
pub const PHASE_SWINGING: i32 = 2;
/// Locked at the lock value, the hand on its line (Eq. 21).
pub const PHASE_APPROACHING: i32 = 3;
/// At the target.
pub const PHASE_HOLDING: i32 = 4;
/// Stopped by a fault, every brake applied.
pub const PHASE_FAULTED: i32 = 5;

/// The failed joint is held by its brake at a lock value.
pub const MODE_LOCKED: i32 = 0;
/// The failed joint swings freely under gravity.
pub const MODE_FREE_SWINGING: i32 = 1;

/// The controller's settings (the runtime's `Settings`, the weight as its diagonal).
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SwingarmSettings {
    /// The control period (s).
    pub period: f64,
    /// The diagonal of the joint-rate weight `W` (Eq. 19).
    pub weights: [f64; MAX_JOINTS],
    /// Position gain of the joint loop (1/s²).
    pub stiffness: f64,
    /// Velocity gain of the joint loop (1/s).
    pub damping: f64,
    /// Inertia each joint's motor adds (kg·m²).
    pub motor_inertia: f64,
    /// Viscous friction each joint's motor adds (N·m·s/rad).
    pub motor_friction: f64,
    /// The torque residual that counts as a failure (N·m).
    pub detection: f64,
    /// The largest swing angle at which a brake is released (rad).
    pub release: f64,
    /// How near and how slow the failed joint must be to be locked (rad, rad/s).
    pub lock_tolerance: f64,
    /// Top speed of the swing angle and of the failed joint (rad/s).
    pub joint_speed: f64,
    /// Their acceleration (rad/s²).
    pub joint_acceleration: f64,
    /// Hand speed of the final approach (m/s).
    pub hand_speed: f64,
    /// Lock values tried in `K_i`.
    pub candidates: u32,
    /// The fastest any joint moves (rad/s).
    pub max_rate: f64,
    /// The largest joint acceleration (rad/s²).
    pub max_acceleration: f64,
    /// The joint sensors' resolution (rad).
    pub resolution: f64,
    /// How long the brakes take to hold (s).
    pub brake_time: f64,
}

/// What the controller reads each tick.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SwingarmMeasurement {
    /// Joint values (rad).
    pub q: [f64; MAX_JOINTS],
    /// Joint rates (rad/s).
    pub qd: [f64; MAX_JOINTS],
}

/// What happened in a tick.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SwingarmEvent {
    /// `EVENT_…`.
    pub kind: i32,
    /// The joint it concerns, from 1 (0 for none).
    pub joint: i32,
    /// Its number (see each kind), 0 for none.
    pub value: f64,
}

/// What the controller commands each tick.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SwingarmCommand {
    /// Joint torques (N·m), always finite.
    pub torque: [f64; MAX_JOINTS],
    /// `BRAKE_…` per joint, applied before the torques.
    pub brakes: [i32; MAX_JOINTS],
    /// What happened.
    pub event: SwingarmEvent,
}

impl SwingarmCommand {
    /// No torque, no switch, no event.
    pub const ZERO: SwingarmCommand = SwingarmCommand {
        torque: [0.0; MAX_JOINTS],
        brakes: [BRAKE_NONE; MAX_JOINTS],
        event: SwingarmEvent {
            kind: EVENT_NONE,
            joint: 0,
            value: 0.0,
        },
    };
}
