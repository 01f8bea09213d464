//! The safe core of the interface: the bundled arms by code, a controller and a plant of
//! any of them (an enum over the arms, each with its `N`), and the conversions between
//! the C types and the runtime's. Nothing here reads a pointer.

use swingarm::control::{
    Brake, Brakes, Command, Controller, Event, FailureKind, Gains, LockRange, Measurement, Phase,
    Plant, SensorBounds, Settings, scenario::lock_ranges,
};
use swingarm::dynamics::{JointVector, Motor};
use swingarm::failure::{
    FailedJoint, FailureKinematics, Mode, Task, Weight, free_weight, locked_weight,
    rates_for_joint_rate, rates_for_swing_rate, reduced_gradient,
};
use swingarm::{Arm, Config, Joint, Kinematics};
use swingarm_generated::{K1207i, Panda, Planar3R, UR5, XArm7};

use crate::error::CapiError;
use crate::types::*;

static PLANAR3R: Planar3R = Planar3R;
static K1207I: K1207i = K1207i;
static PANDA: Panda = Panda;
static UR5_ARM: UR5 = UR5;
static XARM7: XArm7 = XArm7;

/// A bundled arm.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ArmId {
    /// `ARM_PLANAR3R`.
    Planar3R,
    /// `ARM_K1207I`.
    K1207i,
    /// `ARM_PANDA`.
    Panda,
    /// `ARM_UR5`.
    UR5,
    /// `ARM_XARM7`.
    XArm7,
}

impl ArmId {
    /// The arm of a code, or an argument error.
    pub fn of(code: i32) -> Result<ArmId, CapiError> {
        match code {
            ARM_PLANAR3R => Ok(ArmId::Planar3R),
            ARM_K1207I => Ok(ArmId::K1207i),
            ARM_PANDA => Ok(ArmId::Panda),
            ARM_UR5 => Ok(ArmId::UR5),
            ARM_XARM7 => Ok(ArmId::XArm7),
            _ => Err(CapiError::Argument(
                "arm is not one of SWINGARM_ARM_PLANAR3R … SWINGARM_ARM_XARM7",
            )),
        }
    }

    /// Its number of joints.
    pub fn dof(self) -> usize {
        match self {
            ArmId::Planar3R => 3,
            ArmId::UR5 => 6,
            ArmId::K1207i | ArmId::Panda | ArmId::XArm7 => 7,
        }
    }
}

/// Runs `$body` with `$arm` bound to the `&'static` generated arm of `$id`.
macro_rules! with_arm {
    ($id:expr, $arm:ident => $body:expr) => {
        match $id {
            ArmId::Planar3R => {
                let $arm = &PLANAR3R;
                $body
            }
            ArmId::K1207i => {
                let $arm = &K1207I;
                $body
            }
            ArmId::Panda => {
                let $arm = &PANDA;
                $body
            }
            ArmId::UR5 => {
                let $arm = &UR5_ARM;
                $body
            }
            ArmId::XArm7 => {
                let $arm = &XARM7;
                $body
            }
        }
    };
}

/// Runs `$body` with `$x` bound to what each variant of `$value` holds.
macro_rules! each {
    ($kind:ident, $value:expr, $x:ident => $body:expr) => {
        match $value {
            $kind::Planar3R($x) => $body,
            $kind::K1207i($x) => $body,
            $kind::Panda($x) => $body,
            $kind::UR5($x) => $body,
            $kind::XArm7($x) => $body,
        }
    };
}

/// The default settings of the runtime (`Settings::default`), as C sees them.
pub fn default_settings() -> SwingarmSettings {
    let s = Settings::<MAX_JOINTS>::default();
    SwingarmSettings {
        period: s.period,
        weights: [1.0; MAX_JOINTS],
        stiffness: s.gains.stiffness,
        damping: s.gains.damping,
        motor_inertia: s.motor.inertia,
        motor_friction: s.motor.friction,
        detection: s.detection,
        release: s.release,
        lock_tolerance: s.lock_tolerance,
        joint_speed: s.joint_speed,
        joint_acceleration: s.joint_acceleration,
        hand_speed: s.hand_speed,
        candidates: u32::try_from(s.candidates).unwrap_or(u32::MAX),
        max_rate: s.sensors.max_rate,
        max_acceleration: s.sensors.max_acceleration,
        resolution: s.sensors.resolution,
        brake_time: s.brake_time,
    }
}

/// The first `N` entries of a C array.
fn first<const N: usize>(values: &[f64; MAX_JOINTS]) -> [f64; N] {
    core::array::from_fn(|k| values.get(k).copied().unwrap_or(0.0))
}

/// The runtime's settings (checked by `Controller::new`, not here).
fn settings<const N: usize>(c: &SwingarmSettings) -> Settings<N> {
    Settings {
        period: c.period,
        weight: Weight::from_diagonal(&first::<N>(&c.weights).into()),
        gains: Gains {
            stiffness: c.stiffness,
            damping: c.damping,
        },
        motor: Motor {
            inertia: c.motor_inertia,
            friction: c.motor_friction,
        },
        detection: c.detection,
        release: c.release,
        lock_tolerance: c.lock_tolerance,
        joint_speed: c.joint_speed,
        joint_acceleration: c.joint_acceleration,
        hand_speed: c.hand_speed,
        candidates: usize::try_from(c.candidates).unwrap_or(usize::MAX),
        sensors: SensorBounds {
            max_rate: c.max_rate,
            max_acceleration: c.max_acceleration,
            resolution: c.resolution,
        },
        brake_time: c.brake_time,
    }
}

/// A controller of one bundled arm.
#[derive(Debug)]
pub enum AnyController {
    /// Of the planar arm.
    Planar3R(Controller<'static, Planar3R, 3>),
    /// Of the K-1207i.
    K1207i(Controller<'static, K1207i, 7>),
    /// Of the Panda.
    Panda(Controller<'static, Panda, 7>),
    /// Of the UR5.
    UR5(Controller<'static, UR5, 6>),
    /// Of the xArm7.
    XArm7(Controller<'static, XArm7, 7>),
}

/// What a controller is built from, as C gives it (`ranges` as `[lower, upper]` per
/// joint, NaN for a joint without a range; `None` to find them by the range finder).
pub struct ControllerSpec<'a> {
    /// The settings.
    pub settings: &'a SwingarmSettings,
    /// The lock ranges, `2 n` numbers, or `None`.
    pub ranges: Option<&'a [f64]>,
    /// The start (`n` numbers).
    pub start: &'a [f64],
    /// The hand's target (m).
    pub target: [f64; 3],
    /// How long the line to it takes (s).
    pub duration: f64,
}

fn build<A: FailureKinematics<N>, const N: usize>(
    arm: &'static A,
    spec: &ControllerSpec<'_>,
) -> Result<Controller<'static, A, N>, CapiError> {
    let ranges: [Option<LockRange>; N] = match spec.ranges {
        None => lock_ranges(arm),
        Some(given) => core::array::from_fn(|k| {
            let (lower, upper) = (given.get(2 * k).copied()?, given.get(2 * k + 1).copied()?);
            (!(lower.is_nan() && upper.is_nan())).then_some(LockRange { lower, upper })
        }),
    };
    let start = Config::<N>::from_fn(|k, _| spec.start.get(k).copied().unwrap_or(f64::NAN));
    Ok(Controller::new(
        arm,
        settings::<N>(spec.settings),
        ranges,
        &start,
        spec.target.into(),
        spec.duration,
    )?)
}

impl AnyController {
    /// The controller of `id` from `spec`, every number checked by the runtime.
    pub fn new(id: ArmId, spec: &ControllerSpec<'_>) -> Result<AnyController, CapiError> {
        Ok(match id {
            ArmId::Planar3R => AnyController::Planar3R(build(&PLANAR3R, spec)?),
            ArmId::K1207i => AnyController::K1207i(build(&K1207I, spec)?),
            ArmId::Panda => AnyController::Panda(build(&PANDA, spec)?),
            ArmId::UR5 => AnyController::UR5(build(&UR5_ARM, spec)?),
            ArmId::XArm7 => AnyController::XArm7(build(&XARM7, spec)?),
        })
    }

    /// One tick.
    pub fn step(&mut self, measured: &SwingarmMeasurement) -> SwingarmCommand {
        each!(AnyController, self, c => command(&c.step(&measurement(measured))))
    }

    /// The phase, as `PHASE_…`.
    pub fn phase(&self) -> i32 {
        each!(AnyController, self, c => phase(&c.phase()))
    }

    /// The controller's time (s).
    pub fn time(&self) -> f64 {
        each!(AnyController, self, c => c.time())
    }

    /// The latched fault, if any.
    pub fn fault(&self) -> Option<swingarm::control::ControlError> {
        each!(AnyController, self, c => c.fault())
    }
}

fn measurement<const N: usize>(m: &SwingarmMeasurement) -> Measurement<N> {
    Measurement {
        q: first::<N>(&m.q).into(),
        qd: first::<N>(&m.qd).into(),
    }
}

fn joint_number<const N: usize>(joint: Joint<N>) -> i32 {
    i32::try_from(joint.number()).unwrap_or(0)
}

fn command<const N: usize>(c: &Command<N>) -> SwingarmCommand {
    let mut out = SwingarmCommand::ZERO;
    for (k, t) in c.torque.iter().enumerate() {
        if let Some(slot) = out.torque.get_mut(k) {
            *slot = *t;
        }
    }
    for (joint, brake) in c.brakes.switches() {
        if let Some(slot) = out.brakes.get_mut(joint.index()) {
            *slot = match brake {
                Brake::Apply => BRAKE_APPLY,
                Brake::Release => BRAKE_RELEASE,
            };
        }
    }
    out.event = match c.event {
        None => out.event,
        Some(event) => {
            let (kind, joint, value) = match event {
                Event::FailureDetected { joint, error } => {
                    (EVENT_FAILURE_DETECTED, joint_number(joint), error)
                }
                Event::LockChosen { joint, value } => {
                    (EVENT_LOCK_CHOSEN, joint_number(joint), value)
                }
                Event::Released { joint, swing_angle } => {
                    (EVENT_RELEASED, joint_number(joint), swing_angle)
                }
                Event::Locked { joint, at } => (EVENT_LOCKED, joint_number(joint), at),
                Event::Arrived { hand_error } => (EVENT_ARRIVED, 0, hand_error),
                Event::Fault(_) => (EVENT_FAULT, 0, 0.0),
            };
            SwingarmEvent { kind, joint, value }
        }
    };
    out
}

fn phase<const N: usize>(p: &Phase<N>) -> i32 {
    match p {
        Phase::Tracking { .. } => PHASE_TRACKING,
        Phase::Balancing { .. } => PHASE_BALANCING,
        Phase::Swinging { .. } => PHASE_SWINGING,
        Phase::Approaching { .. } => PHASE_APPROACHING,
        Phase::Holding { .. } => PHASE_HOLDING,
        Phase::Faulted { .. } => PHASE_FAULTED,
    }
}

/// A simulated bundled arm (Eq. 9 with failing actuators and ideal brakes).
#[derive(Debug)]
pub enum AnyPlant {
    /// The planar arm.
    Planar3R(Plant<'static, 3>),
    /// The K-1207i.
    K1207i(Plant<'static, 7>),
    /// The Panda.
    Panda(Plant<'static, 7>),
    /// The UR5.
    UR5(Plant<'static, 6>),
    /// The xArm7.
    XArm7(Plant<'static, 7>),
}

fn plant<A: Arm<N>, const N: usize>(
    arm: &'static A,
    motor: Motor,
    start: &[f64],
    substeps: usize,
) -> Result<Plant<'static, N>, CapiError> {
    let q = Config::<N>::from_fn(|k, _| start.get(k).copied().unwrap_or(f64::NAN));
    Ok(Plant::new(arm.chain(), motor, q, substeps)?)
}

impl AnyPlant {
    /// The arm `id` at rest at `start`, each period in `substeps` RK4 steps.
    pub fn new(
        id: ArmId,
        motor: Motor,
        start: &[f64],
        substeps: usize,
    ) -> Result<AnyPlant, CapiError> {
        Ok(match id {
            ArmId::Planar3R => AnyPlant::Planar3R(plant(&PLANAR3R, motor, start, substeps)?),
            ArmId::K1207i => AnyPlant::K1207i(plant(&K1207I, motor, start, substeps)?),
            ArmId::Panda => AnyPlant::Panda(plant(&PANDA, motor, start, substeps)?),
            ArmId::UR5 => AnyPlant::UR5(plant(&UR5_ARM, motor, start, substeps)?),
            ArmId::XArm7 => AnyPlant::XArm7(plant(&XARM7, motor, start, substeps)?),
        })
    }

    /// Joint `joint` (from 1) fails: `MODE_LOCKED` (its brake engages) or
    /// `MODE_FREE_SWINGING`.
    pub fn fail(&mut self, joint: i32, mode: i32) -> Result<(), CapiError> {
        let kind = match mode {
            MODE_LOCKED => FailureKind::Locked,
            MODE_FREE_SWINGING => FailureKind::FreeSwinging,
            _ => {
                return Err(CapiError::Argument(
                    "mode is not MODE_LOCKED or MODE_FREE_SWINGING",
                ));
            }
        };
        each!(AnyPlant, self, p => {
            p.fail(joint_of(joint)?, kind);
            Ok(())
        })
    }

    /// What a controller measures.
    pub fn measure(&self) -> SwingarmMeasurement {
        let mut out = SwingarmMeasurement {
            q: [0.0; MAX_JOINTS],
            qd: [0.0; MAX_JOINTS],
        };
        each!(AnyPlant, self, p => {
            let m = p.measure();
            for (k, (q, qd)) in m.q.iter().zip(m.qd.iter()).enumerate() {
                if let (Some(a), Some(b)) = (out.q.get_mut(k), out.qd.get_mut(k)) {
                    (*a, *b) = (*q, *qd);
                }
            }
        });
        out
    }

    /// One period under `command`.
    pub fn advance(&mut self, c: &SwingarmCommand, period: f64) -> Result<(), CapiError> {
        each!(AnyPlant, self, p => {
            let command = runtime_command(c)?;
            Ok(p.advance(&command, period)?)
        })
    }
}

/// A C command as the runtime's (its event dropped: the plant does not read it).
fn runtime_command<const N: usize>(c: &SwingarmCommand) -> Result<Command<N>, CapiError> {
    let mut brakes = Brakes::<N>::NONE;
    for joint in Joint::<N>::all() {
        let brake = match c.brakes.get(joint.index()).copied().unwrap_or(BRAKE_NONE) {
            BRAKE_NONE => continue,
            BRAKE_APPLY => Brake::Apply,
            BRAKE_RELEASE => Brake::Release,
            _ => {
                return Err(CapiError::Argument(
                    "a brake switch is not BRAKE_NONE, _APPLY or _RELEASE",
                ));
            }
        };
        brakes = brakes.with(joint, brake);
    }
    Ok(Command {
        torque: JointVector::<N>::from(first::<N>(&c.torque)),
        brakes,
        event: None,
    })
}

/// Joint `number` (from 1) of an arm of `N` joints, or an argument error.
fn joint_of<const N: usize>(number: i32) -> Result<Joint<N>, CapiError> {
    usize::try_from(number)
        .ok()
        .and_then(Joint::new)
        .ok_or(CapiError::Argument(
            "joint is not one of the arm's, numbered from 1",
        ))
}

/// The hand's position at `q` (`n` numbers).
pub fn hand_position(id: ArmId, q: &[f64]) -> [f64; 3] {
    with_arm!(id, arm => {
        let q = Config::from_fn(|k, _| q.get(k).copied().unwrap_or(f64::NAN));
        let p = arm.hand_pose(&q).position;
        [p.x, p.y, p.z]
    })
}

/// Which failure-mode rates are asked for.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Rates {
    /// Eqs. 21 and 25: the hand at `velocity` (m/s), least in `W`'s metric, the failed
    /// joint locked at its value in `q` or free-swinging.
    Hand {
        /// `MODE_LOCKED` or `MODE_FREE_SWINGING`.
        mode: i32,
        /// The hand's velocity.
        velocity: [f64; 3],
    },
    /// Eq. 29: locked, the healthy joints change its swing angle at this rate (rad/s).
    SwingRate(f64),
    /// Eq. 32: free-swinging, the healthy joints move it at this rate (rad/s).
    JointRate(f64),
}

/// The joint rates of `rates` for arm `id` with joint `joint` (from 1) failed, at `q`
/// (`n` numbers) with the weight's diagonal `weights`.
pub fn failure_rates(
    id: ArmId,
    joint: i32,
    q: &[f64],
    weights: &[f64],
    rates: Rates,
) -> Result<[f64; MAX_JOINTS], CapiError> {
    if !(q.iter().chain(weights).all(|x| x.is_finite())) {
        return Err(CapiError::Argument("q and the weights must be finite"));
    }
    with_arm!(id, arm => rates_of(arm, joint, q, weights, rates))
}

fn rates_of<A: FailureKinematics<N>, const N: usize>(
    arm: &A,
    joint: i32,
    q: &[f64],
    weights: &[f64],
    rates: Rates,
) -> Result<[f64; MAX_JOINTS], CapiError> {
    let joint = joint_of::<N>(joint)?;
    let q = Config::<N>::from_fn(|k, _| q.get(k).copied().unwrap_or(0.0));
    let w = Weight::<N>::from_diagonal(&Config::<N>::from_fn(|k, _| {
        weights.get(k).copied().unwrap_or(1.0)
    }));
    let solved: Config<N> = match rates {
        Rates::Hand { mode, velocity } => {
            let mode = match mode {
                MODE_LOCKED => Mode::Locked {
                    at: joint.entry(&q),
                },
                MODE_FREE_SWINGING => Mode::FreeSwinging,
                _ => {
                    return Err(CapiError::Argument(
                        "mode is not MODE_LOCKED or MODE_FREE_SWINGING",
                    ));
                }
            };
            if !velocity.iter().all(|v| v.is_finite()) {
                return Err(CapiError::Argument("the hand velocity must be finite"));
            }
            let xdot = nalgebra_xdot(velocity);
            arm.failure_rates(
                &FailedJoint { joint, mode },
                &q,
                &w,
                Task::Position,
                &xdot,
                None,
            )?
        }
        Rates::SwingRate(rate) | Rates::JointRate(rate) if !rate.is_finite() => {
            return Err(CapiError::Argument("the rate must be finite"));
        }
        Rates::SwingRate(rate) => {
            let gradient = arm.swing_gradient_of(joint, &q)?;
            let reduced = reduced_gradient(&gradient, joint);
            rates_for_swing_rate(&locked_weight(&w, joint), &reduced, rate)?
        }
        Rates::JointRate(rate) => {
            let gradient = arm.swing_gradient_of(joint, &q)?;
            let reduced = reduced_gradient(&gradient, joint);
            rates_for_joint_rate(&free_weight(&w, joint, &gradient), &reduced, rate)?
        }
    };
    let mut out = [0.0; MAX_JOINTS];
    for (slot, x) in out.iter_mut().zip(solved.iter()) {
        *slot = *x;
    }
    Ok(out)
}

fn nalgebra_xdot(v: [f64; 3]) -> swingarm::nalgebra::SVector<f64, 6> {
    swingarm::nalgebra::SVector::<f64, 6>::new(v[0], v[1], v[2], 0.0, 0.0, 0.0)
}
