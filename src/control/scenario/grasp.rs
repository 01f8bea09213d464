//! A scenario with a grasp: the arm picks up a payload on its way (the controller paused
//! between two ticks, [`Paused::carry`](crate::control::Paused::carry), the plant
//! simulating the loaded chain from then on), and then a joint fails; the lock value is
//! chosen in the `K_i` of the loaded arm.

use std::time::Instant;

use super::{HOLD, Scenario, ScenarioError, Timeline};
use crate::control::{Brake, Controller, LockRange, Phase, Plant};
use crate::failure::FailureKinematics;
use crate::joint::Joint;
use crate::payload::{Carry, Payload};
use crate::traits::Config;

/// A [`Scenario`] whose arm grasps `payload` at `grasp_time`, before its joint fails.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GraspScenario<const N: usize> {
    /// The task and the failure.
    pub scenario: Scenario<N>,
    /// What the hand picks up.
    pub payload: Payload,
    /// When (s), finite and not negative.
    pub grasp_time: f64,
}

/// The K-1207i task of [`super::K1207I_JOINT2`] with a 2 kg tool grasped at 0.5 s (its
/// centre 0.1 m beyond the flange, on joint 7's axis); joint 2 fails free-swinging at
/// 1.5 s and is locked inside the loaded arm's `K_2`.
pub const K1207I_GRASP: GraspScenario<7> = GraspScenario {
    scenario: Scenario {
        name: "k1207i-grasp",
        summary: "K1207i (Sec. 6.2) grasps a 2 kg payload at 0.5 s; joint 2 fails free-swinging at 1.5 s and is locked inside the loaded arm's K_2",
        failure_time: 1.5,
        ..super::K1207I_JOINT2
    },
    payload: Payload::point(2.0, [0.0, 0.0, 0.1]),
    grasp_time: 0.5,
};

impl<const N: usize> GraspScenario<N> {
    /// Runs it on `arm` (which must start with an empty hand): `empty` are the lock
    /// ranges of the arm as described, `loaded` those of the arm holding the payload,
    /// recorded every `record_interval` seconds. The arm holds the payload afterwards.
    pub fn run<A: Carry<N> + FailureKinematics<N>>(
        &self,
        arm: &mut A,
        empty: [Option<LockRange>; N],
        loaded: [Option<LockRange>; N],
        record_interval: f64,
    ) -> Result<Timeline<N>, ScenarioError> {
        let scenario = &self.scenario;
        scenario.validate()?;
        if !(record_interval.is_finite() && record_interval > 0.0) {
            return Err(ScenarioError::Invalid {
                what: "the record interval must be positive and finite",
            });
        }
        if !(self.grasp_time.is_finite() && self.grasp_time >= 0.0) {
            return Err(ScenarioError::Invalid {
                what: "the grasp time must be finite and not negative",
            });
        }
        if *arm.payload() != Payload::NONE {
            return Err(ScenarioError::Invalid {
                what: "the arm must start with an empty hand",
            });
        }
        let at = |t: f64| move |error| ScenarioError::Control { t, error };
        let failed = Joint::new(scenario.failed).ok_or(ScenarioError::NoJoint(scenario.failed))?;
        let empty_chain = *arm.chain();
        let loaded_chain = empty_chain.carrying(&self.payload);
        let start = Config::from(scenario.start);
        let mut plant = Plant::new(&empty_chain, scenario.motor, start, 1)
            .map_err(|why| at(0.0)(why.into()))?;
        let mut controller = Controller::new(
            &*arm,
            scenario.settings(),
            empty,
            &start,
            scenario.target.into(),
            scenario.duration,
        )
        .map_err(at(0.0))?;
        let period = controller.settings().period;
        let every = (record_interval / period).round().max(1.0) as u64;
        let mut timeline = Timeline::new(failed, scenario.failure_time);
        let (mut arrived, mut total, mut grasped) = (None::<f64>, 0.0, false);
        for tick in 0u64.. {
            let t = tick as f64 * period;
            if !grasped && t >= self.grasp_time {
                let mut paused = controller.pause();
                paused.carry(arm, self.payload, loaded).map_err(at(t))?;
                plant
                    .rechain(&loaded_chain)
                    .map_err(|why| at(t)(why.into()))?;
                controller = paused.attach(&*arm).map_err(at(t))?;
                grasped = true;
            }
            if plant.failed().is_none() && t >= scenario.failure_time {
                plant.fail(failed, scenario.failure);
            }
            let measured = plant.measure();
            let clock = Instant::now();
            let command = controller.step(&measured);
            let spent = clock.elapsed().as_secs_f64();
            timeline.worst_step = timeline.worst_step.max(spent);
            total += spent;
            timeline.log(t, &command);
            if tick % every == 0 || command.event.is_some() || !command.brakes.is_empty() {
                let braked = match command.brakes.get(failed) {
                    Some(brake) => brake == Brake::Apply,
                    None => plant.braked(failed),
                };
                timeline.record(&*arm, t, &measured.q, braked, &controller.phase());
            }
            let phase = controller.phase();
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
            if t > scenario.time_limit {
                return Err(ScenarioError::TimeLimit(scenario.time_limit));
            }
            plant
                .advance(&command, period)
                .map_err(|why| at(t)(why.into()))?;
        }
        let target = controller.target();
        timeline.finish(&*arm, &plant.measure().q, target);
        Ok(timeline)
    }
}
