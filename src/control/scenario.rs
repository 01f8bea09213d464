//! End-to-end scenarios: a [`Controller`] at 1 kHz driving a simulated [`Plant`] along a
//! hand line, a joint failing on the way, the switching plan carrying the hand to the
//! target anyway; the bundled cases, a recorded timeline, and [`Run`], the same loop tick
//! by tick for a caller that alters what the controller reads.

mod grasp;

use std::time::Instant;

use nalgebra::Vector3;

use super::{
    Brake, Command, ControlError, Controller, Event, FailureKind, LockRange, Measurement, Phase,
    Plant, Settings,
};
use crate::dynamics::Motor;
use crate::failure::{FailureKinematics, Weight};
use crate::joint::Joint;
use crate::ranges::{RangeOptions, joint_range};
use crate::traits::{Config, SwingAngles};

pub use grasp::{GraspScenario, K1207I_GRASP};

/// A task and the failure that interrupts it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Scenario<const N: usize> {
    /// Its name on the command line.
    pub name: &'static str,
    /// What it shows.
    pub summary: &'static str,
    /// Where the arm starts, at rest (rad).
    pub start: [f64; N],
    /// The hand's target (m).
    pub target: [f64; 3],
    /// How long the healthy arm's line to the target takes (s).
    pub duration: f64,
    /// The joint that fails, numbered from 1.
    pub failed: usize,
    /// When (s).
    pub failure_time: f64,
    /// How.
    pub failure: FailureKind,
    /// The diagonal of the joint-rate weight `W`.
    pub weights: [f64; N],
    /// What every joint's motor adds to its inertia and friction.
    pub motor: Motor,
    /// The longest the scenario may run (s), above 0 and at most [`MAX_TIME_LIMIT`].
    pub time_limit: f64,
}

/// The longest a scenario may run (s): 600 000 ticks at 1 kHz.
pub const MAX_TIME_LIMIT: f64 = 600.0;

/// Fig. 5's task: the planar arm of Sec. 6.1 from `(−1.2, 0.4, 0.3)` toward `(−2.5, 0)`
/// with `W = diag(9, 4, 1)` (Eq. 48); joint 1 fails and its brake locks it half a second
/// in, and the plan of Fig. 5 finishes the task.
pub const PLANAR_FIG5: Scenario<3> = Scenario {
    name: "planar-fig5",
    summary: "Planar3R (Sec. 6.1) reaching for (-2.5, 0); joint 1 fails locked at 0.5 s (Fig. 5)",
    start: [-1.2, 0.4, 0.3],
    target: [-2.5, 0.0, 0.0],
    duration: 20.0,
    failed: 1,
    failure_time: 0.5,
    failure: FailureKind::Locked,
    weights: [9.0, 4.0, 1.0],
    motor: Motor::NONE,
    time_limit: 90.0,
};

/// Sec. 6.1.3's line: the planar arm hanging with its hand at `(−0.75, −2)`, raising it to
/// `(−0.75, 0)` in 8 s; joint 1 loses its torque 2 s in and swings freely until braked.
pub const PLANAR_LINE: Scenario<3> = Scenario {
    name: "planar-line",
    summary: "Planar3R (Sec. 6.1.3) raising its hand from (-0.75, -2) to (-0.75, 0); joint 1 fails free-swinging at 2 s",
    start: [
        -1.445344724925507,
        -0.000371306315941414,
        -1.6802048967686498,
    ],
    target: [-0.75, 0.0, 0.0],
    duration: 8.0,
    failed: 1,
    failure_time: 2.0,
    failure: FailureKind::FreeSwinging,
    weights: [1.0, 1.0, 1.0],
    motor: Motor::NONE,
    time_limit: 90.0,
};

/// The K-1207i of Sec. 6.2 moving its hand 0.3 m; joint 2 fails free-swinging 1 s in and
/// is recovered by locking it inside Table 5's `K_2 = [−2.2801, −1.2477]`. Its motors add
/// 0.05 kg·m² and 5 N·m·s/rad to each joint (the description has point masses and no
/// friction: link 7 alone has no inertia about its axis, and a free joint would never
/// stop swinging).
pub const K1207I_JOINT2: Scenario<7> = Scenario {
    name: "k1207i-joint2",
    summary: "K1207i (Sec. 6.2) moving its hand; joint 2 fails free-swinging at 1 s and is locked inside K_2 (Table 5)",
    start: [0.0, -1.5, -5.6128, -0.7699, -0.7894, -0.9096, 0.0],
    target: [-1.05, -0.1, -0.25],
    duration: 6.0,
    failed: 2,
    failure_time: 1.0,
    failure: FailureKind::FreeSwinging,
    weights: [1.0; 7],
    motor: Motor {
        inertia: 0.05,
        friction: 5.0,
    },
    time_limit: 90.0,
};

/// One recorded sample of a run.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Record<const N: usize> {
    /// Time (s).
    pub t: f64,
    /// The arm's configuration (rad).
    pub q: Config<N>,
    /// The failed joint's swing angle at `q` (rad).
    pub swing_angle: f64,
    /// Whether the failed joint's brake holds it.
    pub braked: bool,
    /// The controller's phase.
    pub phase: &'static str,
}

/// One event of a run.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EventRecord<const N: usize> {
    /// When (s).
    pub t: f64,
    /// What happened.
    pub event: Event<N>,
}

/// One brake switch a run commanded.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BrakeRecord<const N: usize> {
    /// When (s).
    pub t: f64,
    /// The joint.
    pub joint: Joint<N>,
    /// The switch.
    pub brake: Brake,
}

/// What a run did.
#[derive(Clone, Debug, PartialEq)]
pub struct Timeline<const N: usize> {
    /// The failed joint.
    pub failed: Joint<N>,
    /// When it failed (s).
    pub failure_time: f64,
    /// Every `record_interval`, and at each event.
    pub records: Vec<Record<N>>,
    /// The controller's events.
    pub events: Vec<EventRecord<N>>,
    /// The brake switches it commanded.
    pub brakes: Vec<BrakeRecord<N>>,
    /// The final configuration.
    pub final_q: Config<N>,
    /// The final hand position.
    pub final_hand: Vector3<f64>,
    /// Its distance from the target (m).
    pub hand_error: f64,
    /// The slowest controller step (s), wall-clock.
    pub worst_step: f64,
    /// The mean controller step (s), wall-clock.
    pub mean_step: f64,
}

/// Why a scenario did not run to its end.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum ScenarioError {
    /// The controller faulted at time `t` (or could not be built, at 0).
    Control {
        /// When (s).
        t: f64,
        /// Why.
        error: ControlError,
    },
    /// The failed joint does not exist.
    NoJoint(usize),
    /// The time limit passed before the controller arrived.
    TimeLimit(f64),
    /// A parameter of the scenario or the run is out of range.
    Invalid {
        /// Which, and what it must be.
        what: &'static str,
    },
}

impl core::fmt::Display for ScenarioError {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        match self {
            ScenarioError::Control { t, error } => write!(f, "at t = {t:.3} s: {error}"),
            ScenarioError::NoJoint(joint) => write!(f, "the arm has no joint {joint}"),
            ScenarioError::TimeLimit(limit) => {
                write!(f, "the controller had not arrived after {limit} s")
            }
            ScenarioError::Invalid { what } => write!(f, "invalid scenario: {what}"),
        }
    }
}

impl std::error::Error for ScenarioError {}

/// How long a run goes on after the controller arrives, holding (s).
const HOLD: f64 = 1.0;

/// The largest segment of every joint's `K_i` (Sec. 5.1) by the range finder.
pub fn lock_ranges<A: SwingAngles<N>, const N: usize>(arm: &A) -> [Option<LockRange>; N] {
    Joint::each(|joint| {
        joint_range(arm, joint, &RangeOptions::default())
            .ok()?
            .segments
            .iter()
            .map(|s| LockRange {
                lower: s.lower,
                upper: s.upper,
            })
            .max_by(|a, b| (a.upper - a.lower).total_cmp(&(b.upper - b.lower)))
    })
}

impl<const N: usize> Scenario<N> {
    /// The controller's settings for this scenario: 1 kHz, its weight and motors.
    pub fn settings(&self) -> Settings<N> {
        Settings {
            weight: Weight::from_diagonal(&self.weights.into()),
            motor: self.motor,
            ..Settings::default()
        }
    }

    /// Runs the scenario on `arm` (controller and plant alike; the plant integrates Eq. 9
    /// with the arm's chain) with the lock ranges `ranges`, recording every
    /// `record_interval` seconds (positive; at least every tick).
    pub fn run<A: FailureKinematics<N>>(
        &self,
        arm: &A,
        ranges: [Option<LockRange>; N],
        record_interval: f64,
    ) -> Result<Timeline<N>, ScenarioError> {
        if !(record_interval.is_finite() && record_interval > 0.0) {
            return Err(ScenarioError::Invalid {
                what: "the record interval must be positive and finite",
            });
        }
        let mut run = Run::new(self, arm, ranges)?;
        let failed = run.failed();
        let period = run.controller().settings().period;
        let every = (record_interval / period).round().max(1.0) as u64;
        let mut timeline = Timeline::new(failed, self.failure_time);
        let (mut arrived, mut total) = (None::<f64>, 0.0);
        loop {
            let (tick, t) = (run.tick(), run.time());
            let measured = run.measure();
            let clock = Instant::now();
            let command = run.step(&measured);
            let spent = clock.elapsed().as_secs_f64();
            timeline.worst_step = timeline.worst_step.max(spent);
            total += spent;
            timeline.log(t, &command);
            if tick % every == 0 || command.event.is_some() || !command.brakes.is_empty() {
                // The brake as it is for the coming period, after this tick's switch.
                let braked = match command.brakes.get(failed) {
                    Some(brake) => brake == Brake::Apply,
                    None => run.plant().braked(failed),
                };
                timeline.record(arm, t, &measured.q, braked, &run.controller().phase());
            }
            let phase = run.controller().phase();
            if let Phase::Faulted { error, .. } = phase {
                return Err(ScenarioError::Control { t, error });
            }
            if matches!(phase, Phase::Holding { .. }) {
                arrived = arrived.or(Some(t));
            }
            if arrived.is_some_and(|at| t >= at + HOLD) {
                timeline.mean_step = total / (tick + 1) as f64;
                break;
            }
            if t > self.time_limit {
                return Err(ScenarioError::TimeLimit(self.time_limit));
            }
            run.actuate(&command)?;
        }
        timeline.finish(arm, &run.plant().measure().q, run.controller().target());
        Ok(timeline)
    }

    /// `Ok` when the failure time is finite and not negative and the time limit within
    /// `(0, MAX_TIME_LIMIT]`; the rest is checked by the controller and the plant.
    fn validate(&self) -> Result<(), ScenarioError> {
        if !(self.failure_time.is_finite() && self.failure_time >= 0.0) {
            return Err(ScenarioError::Invalid {
                what: "the failure time must be finite and not negative",
            });
        }
        if !(self.time_limit > 0.0 && self.time_limit <= MAX_TIME_LIMIT) {
            return Err(ScenarioError::Invalid {
                what: "the time limit must be above 0 s and at most 600 s",
            });
        }
        Ok(())
    }
}

/// A scenario run tick by tick: [`Run::measure`], [`Run::step`] (on that measurement or
/// one altered, to inject a fault), [`Run::actuate`]. The joint fails when its time comes.
#[derive(Debug)]
pub struct Run<'a, A, const N: usize> {
    scenario: Scenario<N>,
    failed: Joint<N>,
    controller: Controller<'a, A, N>,
    plant: Plant<'a, N>,
    tick: u64,
}

// Copied (to go on from the same tick twice) whatever `A` is: only a reference to it is held.
impl<A, const N: usize> Clone for Run<'_, A, N> {
    fn clone(&self) -> Self {
        *self
    }
}

impl<A, const N: usize> Copy for Run<'_, A, N> {}

impl<'a, A: FailureKinematics<N>, const N: usize> Run<'a, A, N> {
    /// The scenario at its start on `arm`, with the lock ranges `ranges`.
    pub fn new(
        scenario: &Scenario<N>,
        arm: &'a A,
        ranges: [Option<LockRange>; N],
    ) -> Result<Self, ScenarioError> {
        scenario.validate()?;
        let failed = Joint::new(scenario.failed).ok_or(ScenarioError::NoJoint(scenario.failed))?;
        let start = Config::from(scenario.start);
        let at_start = |error| ScenarioError::Control { t: 0.0, error };
        let controller = Controller::new(
            arm,
            scenario.settings(),
            ranges,
            &start,
            scenario.target.into(),
            scenario.duration,
        )
        .map_err(at_start)?;
        let plant = Plant::new(arm.chain(), scenario.motor, start, 1)
            .map_err(|why| at_start(why.into()))?;
        Ok(Run {
            scenario: *scenario,
            failed,
            controller,
            plant,
            tick: 0,
        })
    }

    /// The tick, from 0.
    pub fn tick(&self) -> u64 {
        self.tick
    }

    /// The time of this tick (s).
    pub fn time(&self) -> f64 {
        self.tick as f64 * self.controller.settings().period
    }

    /// The joint that fails.
    pub fn failed(&self) -> Joint<N> {
        self.failed
    }

    /// The controller.
    pub fn controller(&self) -> &Controller<'a, A, N> {
        &self.controller
    }

    /// The controller, to resume it.
    pub fn controller_mut(&mut self) -> &mut Controller<'a, A, N> {
        &mut self.controller
    }

    /// The simulated arm.
    pub fn plant(&self) -> &Plant<'a, N> {
        &self.plant
    }

    /// What the controller measures at this tick; the joint fails first if its time has
    /// come.
    pub fn measure(&mut self) -> Measurement<N> {
        if self.plant.failed().is_none() && self.time() >= self.scenario.failure_time {
            self.plant.fail(self.failed, self.scenario.failure);
        }
        self.plant.measure()
    }

    /// The controller's step on `measured`.
    pub fn step(&mut self, measured: &Measurement<N>) -> Command<N> {
        self.controller.step(measured)
    }

    /// The plant under `command` for one period; then the next tick.
    pub fn actuate(&mut self, command: &Command<N>) -> Result<(), ScenarioError> {
        let period = self.controller.settings().period;
        self.plant
            .advance(command, period)
            .map_err(|why| ScenarioError::Control {
                t: self.time(),
                error: why.into(),
            })?;
        self.tick += 1;
        Ok(())
    }
}

impl<const N: usize> Timeline<N> {
    /// An empty timeline.
    fn new(failed: Joint<N>, failure_time: f64) -> Self {
        Timeline {
            failed,
            failure_time,
            records: Vec::new(),
            events: Vec::new(),
            brakes: Vec::new(),
            final_q: Config::zeros(),
            final_hand: Vector3::zeros(),
            hand_error: 0.0,
            worst_step: 0.0,
            mean_step: 0.0,
        }
    }

    /// Logs the event and brake switches of the command of time `t`.
    fn log(&mut self, t: f64, command: &Command<N>) {
        self.brakes.extend(
            command
                .brakes
                .switches()
                .map(|(joint, brake)| BrakeRecord { t, joint, brake }),
        );
        if let Some(event) = command.event {
            self.events.push(EventRecord { t, event });
        }
    }

    /// Records the state at `t`.
    fn record<A: FailureKinematics<N>>(
        &mut self,
        arm: &A,
        t: f64,
        q: &Config<N>,
        braked: bool,
        phase: &Phase<N>,
    ) {
        self.records.push(Record {
            t,
            q: *q,
            swing_angle: arm.swing_angle(self.failed, q).angle(),
            braked,
            phase: phase.name(),
        });
    }

    /// The final state and hand error.
    fn finish<A: FailureKinematics<N>>(&mut self, arm: &A, q: &Config<N>, target: Vector3<f64>) {
        self.final_q = *q;
        self.final_hand = arm.hand_pose(q).position;
        self.hand_error = (self.final_hand - target).norm();
    }
}
