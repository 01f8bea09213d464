//! The phases of the switching plan (Sec. 4, Fig. 5), one tick each: the reference for
//! the next tick and the phase after it, from the measurement and the phase's data.

use core::f64::consts::PI;

use nalgebra::{Matrix3, Vector3};

use super::controller::Controller;
use super::phase::{Line, Phase};
use super::search::LockSearch;
use super::work::{LINE_ITERATIONS, LOCK_ITERATIONS};
use super::{ControlError, Event, Measurement, Settings, finite};
use crate::dynamics::MotionTerms;
use crate::failure::{
    FailedJoint, FailureKinematics, Mode, Task, Tolerances, locked_weight, rates_for_joint_rate,
    rates_for_swing_rate, reduced_gradient, weighted_min_norm,
};
use crate::joint::Joint;
use crate::swing::Swing;
use crate::traits::{Config, Pose};
use crate::trajectory::{HandPath, Segment, Trapezoid};

/// How close the reference must come to the lock value (rad).
const ARRIVED: f64 = 1e-9;

/// What one tick of the plan decided: the reference for the next tick, and an event.
#[derive(Clone, Copy, Debug)]
pub(super) struct Decision<const N: usize> {
    pub(super) next: Config<N>,
    pub(super) event: Option<Event<N>>,
}

impl<const N: usize> Decision<N> {
    /// On toward `next`, nothing to report.
    fn to(next: Config<N>) -> Self {
        Decision { next, event: None }
    }
}

/// A joint's torque residual above the detection threshold.
#[derive(Clone, Copy, Debug)]
struct Residual<const N: usize> {
    joint: Joint<N>,
    error: f64,
}

impl<A: FailureKinematics<N>, const N: usize> Controller<'_, A, N> {
    /// The plan's next reference, with the phase's event.
    pub(super) fn advance(
        &mut self,
        measured: &Measurement<N>,
        model: &MotionTerms<N>,
        t: f64,
    ) -> Result<Decision<N>, ControlError> {
        match self.phase {
            Phase::Tracking { line } => self.track(measured, model, &line, t),
            Phase::Balancing {
                joint,
                at,
                search,
                speed,
            } => self.balance(measured, joint, at, search, speed),
            Phase::Swinging { joint, lock, speed } => self.swing(measured, joint, lock, speed, t),
            Phase::Approaching { joint, at, line } => self.approach(measured, joint, at, &line, t),
            Phase::Holding { .. } | Phase::Faulted { .. } => Ok(Decision::to(self.reference)),
        }
    }

    /// Tracking: a joint whose actuator failed is braked; else the hand moves on its line.
    fn track(
        &mut self,
        measured: &Measurement<N>,
        model: &MotionTerms<N>,
        line: &Line,
        t: f64,
    ) -> Result<Decision<N>, ControlError> {
        if let Some(Residual { joint, error }) = self.failing(measured, model) {
            self.phase = Phase::Balancing {
                joint,
                at: joint.entry(&measured.q),
                search: LockSearch::new(self.range(joint)?, self.settings.candidates),
                speed: 0.0,
            };
            return Ok(Decision {
                next: measured.q,
                event: Some(Event::FailureDetected { joint, error }),
            });
        }
        let point = line.point(t + self.settings.period);
        Ok(Decision::to(self.healthy_reach(point)?))
    }

    /// Balancing (step 1 of Fig. 5): one lock candidate tried, the swing angle moved toward
    /// zero (Eq. 29); the brake released once a lock value is chosen, `|θ̂_i| ≤ release`
    /// at the measured configuration and the arm is still.
    fn balance(
        &mut self,
        measured: &Measurement<N>,
        joint: Joint<N>,
        at: f64,
        mut search: LockSearch,
        mut speed: f64,
    ) -> Result<Decision<N>, ControlError> {
        let mut next = self.reference;
        *joint.entry_mut(&mut next) = at;
        let mut event = None;
        if let Some(candidate) = search.pending() {
            search.record(self.lockable(joint, &next, candidate));
            if search.pending().is_none() {
                let value = search.chosen().ok_or(ControlError::Unreachable {
                    joint: joint.number(),
                })?;
                event = Some(Event::LockChosen { joint, value });
            }
        }
        let change = ramp(&self.settings, &mut speed, -self.swing_angle(joint, &next)?);
        if change != 0.0 {
            let gradient = reduced_gradient(&self.arm.swing_gradient_of(joint, &next)?, joint);
            let weight = locked_weight(&self.settings.weight, joint);
            next += rates_for_swing_rate(&weight, &gradient, change)?;
        }
        let (release, still) = (self.settings.release, self.settings.lock_tolerance);
        let measured_swing = self.swing_angle(joint, &measured.q)?;
        let balanced = self.swing_angle(joint, &next)?.abs() <= 1e-3 * release;
        let ready = event.is_none()
            && balanced
            && measured_swing.abs() <= release
            && measured.qd.abs().max() <= still;
        if let (true, Some(lock)) = (ready, search.chosen()) {
            self.phase = Phase::Swinging {
                joint,
                lock,
                speed: 0.0,
            };
            let event = Event::Released {
                joint,
                swing_angle: measured_swing,
            };
            return Ok(Decision {
                next,
                event: Some(event),
            });
        }
        self.phase = Phase::Balancing {
            joint,
            at,
            search,
            speed,
        };
        Ok(Decision { next, event })
    }

    /// Swinging (step 2 of Fig. 5): the failed joint moved toward `lock` (Eq. 32, then the
    /// free-swinging correction); the brake applied when it is there and still.
    fn swing(
        &mut self,
        measured: &Measurement<N>,
        joint: Joint<N>,
        lock: f64,
        mut speed: f64,
        t: f64,
    ) -> Result<Decision<N>, ControlError> {
        let mut next = self.reference;
        let change = ramp(&self.settings, &mut speed, lock - joint.entry(&next));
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
        // The free-swinging correction: gravity settles the joint where `θ̂_i = 0`.
        *joint.entry_mut(&mut next) += self.swing_angle(joint, &next)?;
        let tolerance = self.settings.lock_tolerance;
        let (q, qd) = (joint.entry(&measured.q), joint.entry(&measured.qd));
        let there = (lock - joint.entry(&next)).abs() <= ARRIVED
            && (q - lock).abs() <= tolerance
            && qd.abs() <= tolerance;
        if !there {
            self.phase = Phase::Swinging { joint, lock, speed };
            return Ok(Decision::to(next));
        }
        *joint.entry_mut(&mut next) = q;
        let path = Segment {
            from: self.arm.hand_pose(&next).position,
            to: self.target,
        };
        // A trapezoid whose cruise is `hand_speed`: duration = length / (0.8 speed).
        let duration = (path.length() / (0.8 * self.settings.hand_speed)).max(0.5);
        let profile = Trapezoid::new(duration)?;
        self.phase = Phase::Approaching {
            joint,
            at: q,
            line: Line {
                path,
                profile,
                start: t,
            },
        };
        Ok(Decision {
            next,
            event: Some(Event::Locked { joint, at: q }),
        })
    }

    /// Approaching (step 3 of Fig. 5): the hand along its line with the joint locked
    /// (Eq. 21); holding when the line ends.
    fn approach(
        &mut self,
        measured: &Measurement<N>,
        joint: Joint<N>,
        at: f64,
        line: &Line,
        t: f64,
    ) -> Result<Decision<N>, ControlError> {
        let goal = hand_goal(line.point(t + self.settings.period));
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
        if !line.ended(t) {
            return Ok(Decision::to(next));
        }
        self.phase = Phase::Holding { joint: Some(joint) };
        let hand_error = (self.arm.hand_pose(&measured.q).position - self.target).norm();
        Ok(Decision {
            next,
            event: Some(Event::Arrived { hand_error }),
        })
    }

    /// The joint whose actuator did not deliver the last command, if any: the torque
    /// residual `M(q) Δq̇/Δt + C q̇ + V q̇ + g − τ_commanded` (Eq. 9 over the last period) is
    /// zero for a working arm, and a failed actuator or an engaged brake puts all of it in
    /// that joint's entry. The largest entry above `detection` (N·m) names the joint.
    fn failing(&self, measured: &Measurement<N>, model: &MotionTerms<N>) -> Option<Residual<N>> {
        let torque = self.last.torque?;
        let accelerations = (measured.qd - self.last.measured.qd) / self.settings.period;
        let residual = (model.torques(&accelerations) - torque).abs();
        Joint::<N>::all()
            .map(|joint| Residual {
                joint,
                error: joint.entry(&residual),
            })
            .filter(|r| r.error > self.settings.detection)
            .max_by(|a, b| a.error.total_cmp(&b.error))
    }

    /// `θ̂_i` at `q`: Eq. 6's value, 0 where Eq. 7 holds (every `q_i` balances), π when
    /// inverted. Any other answer (not finite, or a case without a usable angle) is a
    /// numerical failure.
    fn swing_angle(&self, joint: Joint<N>, q: &Config<N>) -> Result<f64, ControlError> {
        match self.arm.swing_angle(joint, q) {
            Swing::Regular { angle, .. } if angle.is_finite() => Ok(angle),
            Swing::AxisAligned => Ok(0.0),
            Swing::Inverted => Ok(PI),
            _ => Err(ControlError::Numerical {
                what: "swing angle",
            }),
        }
    }

    /// Whether, locked at `value`, the hand can reach the target from near `q`: Newton
    /// with the joint locked (Eq. 21) converges within the healthy joints' limits.
    fn lockable(&self, joint: Joint<N>, q: &Config<N>, value: f64) -> bool {
        let mut seed = *q;
        *joint.entry_mut(&mut seed) = value;
        let locked = FailedJoint {
            joint,
            mode: Mode::Locked { at: value },
        };
        let tolerances = Tolerances {
            max_iterations: LOCK_ITERATIONS,
            ..Tolerances::default()
        };
        self.arm
            .reach(
                &locked,
                &seed,
                &self.settings.weight,
                Task::Position,
                &hand_goal(self.target),
                &tolerances,
            )
            .is_ok_and(|reached| {
                finite(&reached, "reached").is_ok() && self.within_limits(&reached).is_ok()
            })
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
}

/// A change toward `left` (rad) this tick, `speed` ramped up and down with
/// `joint_acceleration` up to `joint_speed`; exactly `left` once within reach.
fn ramp<const N: usize>(settings: &Settings<N>, speed: &mut f64, left: f64) -> f64 {
    let (dt, top, accel) = (
        settings.period,
        settings.joint_speed,
        settings.joint_acceleration,
    );
    let wanted = left.signum() * top.min(libm::sqrt(2.0 * accel * left.abs()));
    *speed += (wanted - *speed).clamp(-accel * dt, accel * dt);
    let change = *speed * dt;
    if change.abs() >= left.abs() {
        *speed = 0.0;
        return left;
    }
    change
}

/// A hand position as a pose for the position task.
fn hand_goal(position: Vector3<f64>) -> Pose {
    Pose {
        position,
        rotation: Matrix3::identity(),
    }
}

