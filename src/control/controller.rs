//! The controller's state machine: one [`Controller::step`] per control tick, a bounded
//! amount of allocation-free work each ([`super::STEP_WORK`]); a fault takes it to the
//! safe state, which only [`Controller::resume`] leaves.

use nalgebra::Vector3;

use super::carry::Paused;
use super::phase::{Line, Phase};
use super::search::LockSearch;
use super::sensing;
use super::torque::{computed_torque, terms};
use super::{Brakes, Command, ControlError, Event, LockRange, Measurement, Settings, finite};
use crate::chain::Chain;
use crate::dynamics::{JointVector, MotionTerms};
use crate::failure::FailureKinematics;
use crate::joint::Joint;
use crate::traits::Config;
use crate::trajectory::{Segment, Trapezoid};

/// The last measurement the controller accepted, and the torque it commanded then.
#[derive(Clone, Copy, Debug)]
pub(super) struct Last<const N: usize> {
    pub(super) measured: Measurement<N>,
    /// `None` until a torque was commanded under the plan's brakes (at the start, and
    /// after resuming): the failure detection has no residual then.
    pub(super) torque: Option<JointVector<N>>,
}

/// A failure-tolerant controller of the arm `A` (usually generated code): a hand line to
/// a target, and the switching plan of Sec. 4 when a joint fails. See the module docs.
#[derive(Debug)]
pub struct Controller<'a, A, const N: usize> {
    pub(super) arm: &'a A,
    pub(super) settings: Settings<N>,
    ranges: [Option<LockRange>; N],
    pub(super) target: Vector3<f64>,
    pub(super) phase: Phase<N>,
    ticks: u64,
    pub(super) reference: Config<N>,
    pub(super) last: Last<N>,
    /// `g(q)` at the last accepted measurement: what the safe state holds the arm with.
    gravity: JointVector<N>,
    /// The brakes as the commands so far left them (all released at the start).
    engaged: [bool; N],
}

// Copied (to try a step from the same state) whatever `A` is: only a reference to it is held.
impl<A, const N: usize> Clone for Controller<'_, A, N> {
    fn clone(&self) -> Self {
        *self
    }
}

impl<A, const N: usize> Copy for Controller<'_, A, N> {}

impl<'a, A: FailureKinematics<N>, const N: usize> Controller<'a, A, N> {
    /// A controller moving the hand of `arm` from where `start` puts it, at rest, to
    /// `target` in `duration` seconds (trapezoidal profile, at least one period), with
    /// `ranges[k]` the `K_i` of joint `k + 1` (`None`: it cannot be recovered). Every
    /// setting, every range and the start are checked here (see [`Settings`] and
    /// [`LockRange`]); the start is within the joints' limits.
    pub fn new(
        arm: &'a A,
        settings: Settings<N>,
        ranges: [Option<LockRange>; N],
        start: &Config<N>,
        target: Vector3<f64>,
        duration: f64,
    ) -> Result<Self, ControlError> {
        settings.validate()?;
        check_ranges(arm.chain(), &ranges)?;
        if !start.iter().all(|x| x.is_finite()) {
            return Err(ControlError::Invalid {
                what: "the start configuration must be finite",
            });
        }
        let at_rest = Measurement {
            q: *start,
            qd: JointVector::zeros(),
        };
        let gravity = at_rest_gravity(arm, &settings, &at_rest, None)?;
        let line = line_to(arm, &settings, start, target, duration, 0.0)?;
        Ok(Controller {
            arm,
            settings,
            ranges,
            target,
            phase: Phase::Tracking { line },
            ticks: 0,
            reference: *start,
            last: Last {
                measured: at_rest,
                torque: None,
            },
            gravity,
            engaged: [false; N],
        })
    }

    /// Its state without the arm, knowing the arm to hold `payload`.
    pub(super) fn into_paused(self, payload: crate::payload::Payload) -> Paused<A, N> {
        Paused::new(
            self.settings,
            self.ranges,
            self.target,
            self.phase,
            self.ticks,
            self.reference,
            self.last,
            self.gravity,
            self.engaged,
            payload,
        )
    }

    /// The controller of a paused state on `arm`.
    pub(super) fn from_paused(arm: &'a A, paused: Paused<A, N>) -> Self {
        Controller {
            arm,
            settings: paused.settings,
            ranges: paused.ranges,
            target: paused.target,
            phase: paused.phase,
            ticks: paused.ticks,
            reference: paused.reference,
            last: paused.last,
            gravity: paused.gravity,
            engaged: paused.engaged,
        }
    }

    /// The lock ranges `K_i` it chooses in.
    pub fn ranges(&self) -> &[Option<LockRange>; N] {
        &self.ranges
    }

    /// Where it is in the plan.
    pub fn phase(&self) -> Phase<N> {
        self.phase
    }

    /// The latched fault, if the controller is in its safe state.
    pub fn fault(&self) -> Option<ControlError> {
        match self.phase {
            Phase::Faulted { error, .. } => Some(error),
            _ => None,
        }
    }

    /// The configuration the joints are driven toward now.
    pub fn reference(&self) -> Config<N> {
        self.reference
    }

    /// The time of the next tick (s).
    pub fn time(&self) -> f64 {
        self.ticks as f64 * self.settings.period
    }

    /// The task's target.
    pub fn target(&self) -> Vector3<f64> {
        self.target
    }

    /// The settings it runs with.
    pub fn settings(&self) -> &Settings<N> {
        &self.settings
    }

    /// One control tick: checks the measurement, advances the plan, and returns the
    /// torques (always finite) and the brake switches for the next period. A fault
    /// applies every brake in this command and every later one, is reported once as
    /// [`Event::Fault`], and is latched (the module's safe state).
    pub fn step(&mut self, measured: &Measurement<N>) -> Command<N> {
        let t = self.time();
        self.ticks += 1;
        let mut command = match self.phase {
            Phase::Faulted { since, .. } => Command {
                torque: self.safe_torque(t - since),
                brakes: Brakes::NONE,
                event: None,
            },
            _ => match self.plan(measured, t) {
                Ok(command) => command,
                Err(error) => self.enter_fault(error, t),
            },
        };
        let faulted = matches!(self.phase, Phase::Faulted { .. });
        let engaged = self.phase.engaged();
        command.brakes = Brakes::between(&self.engaged, &engaged, faulted);
        self.engaged = engaged;
        command
    }

    /// Leaves the safe state (or ends a task) and starts a new task from `measured`: the
    /// hand to `target` in `duration` seconds. The measurement must be finite and at rest
    /// (every `|q̇_i| ≤ lock_tolerance`: the brakes hold the arm), the healthy joints
    /// within their limits. With no failed joint known the controller tracks the new
    /// line; with one, it balances it again and chooses a lock value for the new target
    /// (the switching plan from its step 1). The next command releases every brake the
    /// new phase does not hold. On an error nothing changes.
    pub fn resume(
        &mut self,
        measured: &Measurement<N>,
        target: Vector3<f64>,
        duration: f64,
    ) -> Result<(), ControlError> {
        let failed = self.phase.failed();
        let gravity = at_rest_gravity(self.arm, &self.settings, measured, failed)?;
        let now = self.time();
        let line = line_to(
            self.arm,
            &self.settings,
            &measured.q,
            target,
            duration,
            now,
        )?;
        self.phase = match failed {
            None => Phase::Tracking { line },
            Some(joint) => Phase::Balancing {
                joint,
                at: joint.entry(&measured.q),
                search: LockSearch::new(self.range(joint)?, self.settings.candidates),
                speed: 0.0,
            },
        };
        self.target = target;
        self.reference = measured.q;
        self.last = Last {
            measured: *measured,
            torque: None,
        };
        self.gravity = gravity;
        Ok(())
    }

    /// A tick of the plan on a measurement that passes every check, or why not.
    fn plan(&mut self, measured: &Measurement<N>, t: f64) -> Result<Command<N>, ControlError> {
        let settings = &self.settings;
        sensing::check(
            &settings.sensors,
            settings.period,
            &self.last.measured,
            measured,
        )?;
        let model = terms(self.arm.chain(), settings.motor, &measured.q, &measured.qd)?;
        finite(&model.gravity, "gravity torque")?;
        self.gravity = model.gravity;
        let decision = self.advance(measured, &model, t)?;
        finite(&decision.next, "reference")?;
        self.within_limits(&decision.next)?;
        let torque = self.torque(measured, &model, &decision.next)?;
        finite(&torque, "torque")?;
        self.reference = decision.next;
        self.last = Last {
            measured: *measured,
            torque: Some(torque),
        };
        Ok(Command {
            torque,
            brakes: Brakes::NONE,
            event: decision.event,
        })
    }

    /// Enters the safe state on `error` at time `t`, and reports it.
    fn enter_fault(&mut self, error: ControlError, t: f64) -> Command<N> {
        let error = error.without_nan();
        self.phase = Phase::Faulted {
            joint: self.phase.failed(),
            error,
            since: t,
        };
        Command {
            torque: self.safe_torque(0.0),
            brakes: Brakes::NONE,
            event: Some(Event::Fault(error)),
        }
    }

    /// The safe state's torque `elapsed` seconds into a fault: `g(q)` at the last accepted
    /// measurement (the failed joint's entry zero) while the brakes engage, then zero.
    fn safe_torque(&self, elapsed: f64) -> JointVector<N> {
        if elapsed >= self.settings.brake_time {
            return JointVector::zeros();
        }
        let mut hold = self.gravity;
        if let Some(joint) = self.phase.failed() {
            *joint.entry_mut(&mut hold) = 0.0;
        }
        hold
    }

    /// The torques for the next period: computed torque toward the reference (rates from
    /// the reference's change) on the arm's dynamics, the failed joint as the plan has it.
    fn torque(
        &self,
        measured: &Measurement<N>,
        model: &MotionTerms<N>,
        next: &Config<N>,
    ) -> Result<JointVector<N>, ControlError> {
        let (gains, period) = (self.settings.gains, self.settings.period);
        let rate = (next - self.reference) / period;
        let wanted =
            (self.reference - measured.q) * gains.stiffness + (rate - measured.qd) * gains.damping;
        Ok(computed_torque(model, self.phase.dynamics(), wanted)?)
    }

    /// `K_i` of `joint`, or the error that none was given.
    pub(super) fn range(&self, joint: Joint<N>) -> Result<LockRange, ControlError> {
        joint.of(&self.ranges).ok_or(ControlError::NoRange {
            joint: joint.number(),
        })
    }

    /// `Ok` when every healthy joint of `q` is within its limits.
    pub(super) fn within_limits(&self, q: &Config<N>) -> Result<(), ControlError> {
        within_limits(self.arm.chain(), q, self.phase.failed())
    }
}

/// `Ok` when every joint of `q` but `failed` is within its limits.
fn within_limits<const N: usize>(
    chain: &Chain<N>,
    q: &Config<N>,
    failed: Option<Joint<N>>,
) -> Result<(), ControlError> {
    let limits = chain.limits();
    for joint in Joint::<N>::all().filter(|joint| Some(*joint) != failed) {
        let value = joint.entry(q);
        if !joint.of(&limits).contains(value) {
            return Err(ControlError::JointLimit {
                joint: joint.number(),
                value,
            });
        }
    }
    Ok(())
}

/// `Ok` when every lock range is finite, ordered and inside its joint's limits.
pub(super) fn check_ranges<const N: usize>(
    chain: &Chain<N>,
    ranges: &[Option<LockRange>; N],
) -> Result<(), ControlError> {
    let limits = chain.limits();
    for joint in Joint::<N>::all() {
        let Some(LockRange { lower, upper }) = *joint.of(ranges) else {
            continue;
        };
        let limit = joint.of(&limits);
        let problem = if !(lower.is_finite() && upper.is_finite()) {
            "is not finite"
        } else if lower > upper {
            "is not ordered: its lower end is above its upper end"
        } else if !(limit.contains(lower) && limit.contains(upper)) {
            "leaves the joint's limits"
        } else {
            continue;
        };
        return Err(ControlError::Range {
            joint: joint.number(),
            lower,
            upper,
            problem,
        });
    }
    Ok(())
}

/// `g(q)` at a measurement a task may start from: finite, at rest (every
/// `|q̇_i| ≤ lock_tolerance`), every joint but `failed` within its limits.
fn at_rest_gravity<A: FailureKinematics<N>, const N: usize>(
    arm: &A,
    settings: &Settings<N>,
    measured: &Measurement<N>,
    failed: Option<Joint<N>>,
) -> Result<JointVector<N>, ControlError> {
    sensing::check_finite(measured)?;
    if let Some(joint) = Joint::<N>::all()
        .find(|joint| joint.entry(&measured.qd).abs() > settings.lock_tolerance)
    {
        return Err(ControlError::NotAtRest {
            joint: joint.number(),
            rate: joint.entry(&measured.qd),
        });
    }
    within_limits(arm.chain(), &measured.q, failed)?;
    let model = terms(arm.chain(), settings.motor, &measured.q, &measured.qd)?;
    finite(&model.gravity, "gravity torque")?;
    Ok(model.gravity)
}

/// The hand line from where `q` puts it to `target` (finite) in `duration` seconds (at
/// least one period), starting at time `start`.
fn line_to<A: FailureKinematics<N>, const N: usize>(
    arm: &A,
    settings: &Settings<N>,
    q: &Config<N>,
    target: Vector3<f64>,
    duration: f64,
    start: f64,
) -> Result<Line, ControlError> {
    if !target.iter().all(|x| x.is_finite()) {
        return Err(ControlError::Invalid {
            what: "the target must be finite",
        });
    }
    if duration.is_nan() || duration < settings.period {
        return Err(ControlError::Invalid {
            what: "the task's duration must be at least one period and finite",
        });
    }
    let from = arm.hand_pose(q).position;
    if !from.iter().all(|x| x.is_finite()) {
        return Err(ControlError::Numerical {
            what: "hand position",
        });
    }
    Ok(Line {
        path: Segment { from, to: target },
        profile: Trapezoid::new(duration)?,
        start,
    })
}
