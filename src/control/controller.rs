//! The controller's state machine: one [`Controller::step`] per control tick, a bounded
//! amount of allocation-free work each.

use nalgebra::{Matrix3, Vector3};

use super::phase::Phase;
use super::search::LockSearch;
use super::torque::{computed_torque, terms};
use super::{Brake, Command, ControlError, Event, LockRange, Measurement, Settings, entry, set};
use crate::dynamics::{JointVector, MotionTerms};
use crate::failure::{
    FailedJoint, FailureKinematics, Mode, Task, Tolerances, locked_weight, rates_for_joint_rate,
    rates_for_swing_rate, reduced_gradient, weighted_min_norm,
};
use crate::joint::Joint;
use crate::traits::{Config, Pose};
use crate::trajectory::{HandPath, Segment, Trapezoid};

/// What one tick decided: a brake switch, an event, and the reference for the next tick.
type Decision<const N: usize> = (Option<Brake<N>>, Option<Event<N>>, Config<N>);

/// Newton iterations a tick may spend keeping the hand on its line.
const LINE_ITERATIONS: usize = 4;
/// How close the reference must come to the lock value (rad).
const ARRIVED: f64 = 1e-9;

/// A failure-tolerant controller of the arm `A` (usually generated code): a hand line to
/// a target, and the switching plan of Sec. 4 when a joint fails. See the module docs.
#[derive(Debug)]
pub struct Controller<'a, A, const N: usize> {
    arm: &'a A,
    settings: Settings<N>,
    ranges: [Option<LockRange>; N],
    line: Segment,
    profile: Trapezoid,
    phase: Phase<N>,
    ticks: u64,
    reference: Config<N>,
    speed: f64,
    search: LockSearch,
    last: Option<(JointVector<N>, JointVector<N>)>,
}

// Copied (to try a step from the same state) whatever `A` is: only a reference to it is held.
impl<A, const N: usize> Clone for Controller<'_, A, N> {
    fn clone(&self) -> Self {
        *self
    }
}

impl<A, const N: usize> Copy for Controller<'_, A, N> {}

impl<'a, A: FailureKinematics<N>, const N: usize> Controller<'a, A, N> {
    /// A controller moving the hand of `arm` from where `start` puts it to `target` in
    /// `duration` seconds (trapezoidal profile), with `ranges[k]` the `K_i` of joint
    /// `k + 1` (`None`: it cannot be recovered).
    pub fn new(
        arm: &'a A,
        settings: Settings<N>,
        ranges: [Option<LockRange>; N],
        start: &Config<N>,
        target: Vector3<f64>,
        duration: f64,
    ) -> Result<Self, ControlError> {
        validate(&settings)?;
        if !(start.iter().all(|x| x.is_finite()) && target.iter().all(|x| x.is_finite())) {
            return Err(ControlError::Invalid {
                what: "the start and the target must be finite",
            });
        }
        let line = Segment {
            from: arm.hand_pose(start).position,
            to: target,
        };
        Ok(Controller {
            arm,
            settings,
            ranges,
            line,
            profile: Trapezoid::new(duration)?,
            phase: Phase::Tracking,
            ticks: 0,
            reference: *start,
            speed: 0.0,
            search: LockSearch::new(
                LockRange {
                    lower: 0.0,
                    upper: 0.0,
                },
                1,
            ),
            last: None,
        })
    }

    /// Where it is in the plan.
    pub fn phase(&self) -> Phase<N> {
        self.phase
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
        self.line.to
    }

    /// One control tick: reads the measurement, advances the plan, and returns the torques
    /// and any brake switch for the next period. An error holds the arm (a failed joint
    /// braked) and is reported once as [`Event::Fault`].
    pub fn step(&mut self, measured: &Measurement<N>) -> Command<N> {
        let t = self.time();
        self.ticks += 1;
        let model = terms(
            self.arm.chain(),
            self.settings.motor,
            &measured.q,
            &measured.qd,
        );
        let decided = model.map_err(ControlError::from).and_then(|model| {
            // A plan that fails holds the measured configuration under computed torque.
            let (brake, event, next) = self.advance(measured, &model, t).unwrap_or_else(|error| {
                let (brake, event, next, _) = self.fault(error, measured);
                (brake, event, next)
            });
            Ok((brake, event, next, self.torque(measured, &model, &next)?))
        });
        let (brake, event, next, torque) =
            decided.unwrap_or_else(|error| self.fault(error, measured));
        self.reference = next;
        self.last = Some((torque, measured.qd));
        Command {
            torque,
            brake,
            event,
        }
    }

    /// Stops on `error`: holds the measured configuration (with no torque when the
    /// dynamics failed), a swinging joint braked, and reports the error once.
    fn fault(
        &mut self,
        error: ControlError,
        measured: &Measurement<N>,
    ) -> (
        Option<Brake<N>>,
        Option<Event<N>>,
        Config<N>,
        JointVector<N>,
    ) {
        let joint = self.phase.failed();
        let first = !matches!(self.phase, Phase::Faulted { .. });
        let brake = match self.phase {
            Phase::Swinging { joint, .. } => Some(Brake::Apply(joint)),
            _ => None,
        };
        self.phase = Phase::Faulted { joint, error };
        let event = first.then_some(Event::Fault(error));
        (brake, event, measured.q, JointVector::zeros())
    }

    /// The plan's next reference, with the phase's brake switch and event.
    fn advance(
        &mut self,
        measured: &Measurement<N>,
        model: &MotionTerms<N>,
        t: f64,
    ) -> Result<Decision<N>, ControlError> {
        let decision = match self.phase {
            Phase::Tracking => self.track(measured, model, t)?,
            Phase::Balancing { joint, at } => self.balance(measured, joint, at)?,
            Phase::Swinging { joint, lock } => self.swing(measured, joint, lock, t)?,
            Phase::Approaching {
                joint,
                at,
                line,
                profile,
                start,
            } => self.approach(measured, joint, at, &line, &profile, t - start)?,
            Phase::Holding { .. } | Phase::Faulted { .. } => (None, None, self.reference),
        };
        self.within_limits(&decision.2)?;
        Ok(decision)
    }

    /// Tracking: a joint whose actuator failed is braked; else the hand moves on its line.
    fn track(
        &mut self,
        measured: &Measurement<N>,
        model: &MotionTerms<N>,
        t: f64,
    ) -> Result<Decision<N>, ControlError> {
        if let Some((joint, error)) = self.failing(measured, model) {
            let range = self.ranges.get(joint.index()).copied().flatten();
            let range = range.ok_or(ControlError::NoRange {
                joint: joint.number(),
            })?;
            let at = entry(&measured.q, joint);
            self.phase = Phase::Balancing { joint, at };
            self.search = LockSearch::new(range, self.settings.candidates);
            self.speed = 0.0;
            let event = Event::FailureDetected { joint, error };
            return Ok((Some(Brake::Apply(joint)), Some(event), measured.q));
        }
        let progress = self.profile.progress(t + self.settings.period);
        let point = self.line.point(progress * self.line.length());
        Ok((None, None, self.healthy_reach(point)?))
    }

    /// Balancing (step 1 of Fig. 5): one lock candidate tried, the swing angle moved toward
    /// zero (Eq. 29); the brake released once a lock value is chosen, `|θ̂_i| ≤ release`
    /// at the measured configuration and the arm is still.
    fn balance(
        &mut self,
        measured: &Measurement<N>,
        joint: Joint<N>,
        at: f64,
    ) -> Result<Decision<N>, ControlError> {
        let mut next = self.reference;
        set(&mut next, joint, at);
        let mut event = None;
        if let Some(candidate) = self.search.pending() {
            let usable = self.lockable(joint, &next, candidate);
            self.search.record(usable);
            if self.search.pending().is_none() {
                let value = self.search.chosen().ok_or(ControlError::Unreachable {
                    joint: joint.number(),
                })?;
                event = Some(Event::LockChosen { joint, value });
            }
        }
        let theta = self.arm.swing_angle(joint, &next).angle();
        let change = self.ramp(-theta);
        if change != 0.0 {
            let gradient = reduced_gradient(&self.arm.swing_gradient_of(joint, &next)?, joint);
            let weight = locked_weight(&self.settings.weight, joint);
            next += rates_for_swing_rate(&weight, &gradient, change)?;
        }
        let (release, still) = (self.settings.release, self.settings.lock_tolerance);
        let measured_swing = self.arm.swing_angle(joint, &measured.q).angle();
        let balanced = self.arm.swing_angle(joint, &next).angle().abs() <= 1e-3 * release;
        let ready = event.is_none()
            && balanced
            && measured_swing.abs() <= release
            && measured.qd.abs().max() <= still;
        if let (true, Some(lock)) = (ready, self.search.chosen()) {
            self.phase = Phase::Swinging { joint, lock };
            self.speed = 0.0;
            let event = Event::Released {
                joint,
                swing_angle: measured_swing,
            };
            return Ok((Some(Brake::Release(joint)), Some(event), next));
        }
        Ok((None, event, next))
    }

    /// Swinging (step 2 of Fig. 5): the failed joint moved toward `lock` (Eq. 32, then the
    /// free-swinging correction); the brake applied when it is there and still.
    fn swing(
        &mut self,
        measured: &Measurement<N>,
        joint: Joint<N>,
        lock: f64,
        t: f64,
    ) -> Result<Decision<N>, ControlError> {
        let mut next = self.reference;
        let change = self.ramp(lock - entry(&next, joint));
        if change != 0.0 {
            let free = FailedJoint {
                joint,
                mode: Mode::FreeSwinging,
            };
            let gradient = reduced_gradient(&self.arm.swing_gradient_of(joint, &next)?, joint);
            let weight = self
                .arm
                .failure_weight(&free, &next, &self.settings.weight)?;
            next += rates_for_joint_rate(&weight, &gradient, change)?;
        }
        next = self.arm.settle(joint, &next);
        let tolerance = self.settings.lock_tolerance;
        let (q, qd) = (entry(&measured.q, joint), entry(&measured.qd, joint));
        let there = (lock - entry(&next, joint)).abs() <= ARRIVED
            && (q - lock).abs() <= tolerance
            && qd.abs() <= tolerance;
        if !there {
            return Ok((None, None, next));
        }
        set(&mut next, joint, q);
        let line = Segment {
            from: self.arm.hand_pose(&next).position,
            to: self.line.to,
        };
        // A trapezoid whose cruise is `hand_speed`: duration = length / (0.8 speed).
        let duration = (line.length() / (0.8 * self.settings.hand_speed)).max(0.5);
        self.phase = Phase::Approaching {
            joint,
            at: q,
            line,
            profile: Trapezoid::new(duration)?,
            start: t,
        };
        let event = Event::Locked { joint, at: q };
        Ok((Some(Brake::Apply(joint)), Some(event), next))
    }

    /// Approaching (step 3 of Fig. 5): the hand along its line with the joint locked
    /// (Eq. 21); holding when the line ends.
    fn approach(
        &mut self,
        measured: &Measurement<N>,
        joint: Joint<N>,
        at: f64,
        line: &Segment,
        profile: &Trapezoid,
        elapsed: f64,
    ) -> Result<Decision<N>, ControlError> {
        let progress = profile.progress(elapsed + self.settings.period);
        let goal = hand_goal(line.point(progress * line.length()));
        let locked = FailedJoint {
            joint,
            mode: Mode::Locked { at },
        };
        let tolerances = Tolerances {
            max_iterations: LINE_ITERATIONS,
            ..Tolerances::default()
        };
        let next = self.arm.reach(
            &locked,
            &self.reference,
            &self.settings.weight,
            Task::Position,
            &goal,
            &tolerances,
        )?;
        if elapsed < profile.duration() {
            return Ok((None, None, next));
        }
        self.phase = Phase::Holding { joint: Some(joint) };
        let hand_error = (self.arm.hand_pose(&measured.q).position - self.line.to).norm();
        Ok((None, Some(Event::Arrived { hand_error }), next))
    }

    /// The joint whose actuator did not deliver the last command, if any: the torque
    /// residual `M(q) Δq̇/Δt + C q̇ + V q̇ + g − τ_commanded` (Eq. 9 over the last period) is
    /// zero for a working arm, and a failed actuator or an engaged brake puts all of it in
    /// that joint's entry. The largest entry above `detection` (N·m) names the joint.
    fn failing(
        &self,
        measured: &Measurement<N>,
        model: &MotionTerms<N>,
    ) -> Option<(Joint<N>, f64)> {
        let (torque, rate) = self.last?;
        let accelerations = (measured.qd - rate) / self.settings.period;
        let residual = (model.torques(&accelerations) - torque).abs();
        Joint::<N>::all()
            .map(|joint| (joint, entry(&residual, joint)))
            .filter(|&(_, error)| error > self.settings.detection)
            .max_by(|a, b| a.1.total_cmp(&b.1))
    }

    /// Whether, locked at `value`, the hand can reach the target from near `q`: Newton
    /// with the joint locked (Eq. 21) converges within the healthy joints' limits.
    fn lockable(&self, joint: Joint<N>, q: &Config<N>, value: f64) -> bool {
        let mut seed = *q;
        set(&mut seed, joint, value);
        let locked = FailedJoint {
            joint,
            mode: Mode::Locked { at: value },
        };
        let tolerances = Tolerances {
            max_iterations: 100,
            ..Tolerances::default()
        };
        let goal = hand_goal(self.line.to);
        self.arm
            .reach(
                &locked,
                &seed,
                &self.settings.weight,
                Task::Position,
                &goal,
                &tolerances,
            )
            .is_ok_and(|reached| self.within_limits(&reached).is_ok())
    }

    /// Newton steps of the healthy arm (Eq. 18, position rows) from the reference toward
    /// `point`.
    fn healthy_reach(&self, point: Vector3<f64>) -> Result<Config<N>, ControlError> {
        let mut q = self.reference;
        for _ in 0..LINE_ITERATIONS {
            let error = point - self.arm.hand_pose(&q).position;
            if error.norm() <= Tolerances::default().hand {
                break;
            }
            let rows = self.arm.jacobian(&q).fixed_rows::<3>(0).into_owned();
            q += weighted_min_norm(&rows, &self.settings.weight, &error, None)?;
        }
        Ok(q)
    }

    /// A change toward `left` (rad) this tick, the speed ramped up and down with
    /// `joint_acceleration` up to `joint_speed`; exactly `left` once within reach.
    fn ramp(&mut self, left: f64) -> f64 {
        let (dt, top, accel) = (
            self.settings.period,
            self.settings.joint_speed,
            self.settings.joint_acceleration,
        );
        let wanted = left.signum() * top.min(libm::sqrt(2.0 * accel * left.abs()));
        self.speed += (wanted - self.speed).clamp(-accel * dt, accel * dt);
        let change = self.speed * dt;
        if change.abs() >= left.abs() {
            self.speed = 0.0;
            return left;
        }
        change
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

    /// `Ok` when every healthy joint of `q` is within its limits.
    fn within_limits(&self, q: &Config<N>) -> Result<(), ControlError> {
        let failed = self.phase.failed();
        let limits = self.arm.chain().limits();
        for (joint, limit) in Joint::<N>::all().zip(limits) {
            let value = entry(q, joint);
            if Some(joint) != failed && !limit.contains(value) {
                return Err(ControlError::JointLimit {
                    joint: joint.number(),
                    value,
                });
            }
        }
        Ok(())
    }
}

/// A hand position as a pose for the position task.
fn hand_goal(position: Vector3<f64>) -> Pose {
    Pose {
        position,
        rotation: Matrix3::identity(),
    }
}

/// `Ok` when every setting is in range.
fn validate<const N: usize>(settings: &Settings<N>) -> Result<(), ControlError> {
    let positive = |x: f64| x.is_finite() && x > 0.0;
    let checks = [
        (positive(settings.period), "the period must be positive"),
        (
            settings.gains.stiffness.is_finite()
                && settings.gains.damping.is_finite()
                && settings.gains.stiffness >= 0.0
                && settings.gains.damping >= 0.0,
            "the gains must be finite and not negative",
        ),
        (
            [settings.motor.inertia, settings.motor.friction]
                .iter()
                .all(|x| x.is_finite() && *x >= 0.0),
            "the motor's inertia and friction must be finite and not negative",
        ),
        (
            positive(settings.detection)
                && positive(settings.release)
                && positive(settings.lock_tolerance),
            "the detection, release and lock tolerances must be positive",
        ),
        (
            positive(settings.joint_speed)
                && positive(settings.joint_acceleration)
                && positive(settings.hand_speed),
            "the speeds and the acceleration must be positive",
        ),
        (settings.candidates >= 1, "at least one lock candidate"),
        (
            settings.weight.iter().all(|x| x.is_finite()),
            "the weight must be finite",
        ),
    ];
    match checks.iter().find(|(ok, _)| !ok) {
        Some(&(_, what)) => Err(ControlError::Invalid { what }),
        None => Ok(()),
    }
}
