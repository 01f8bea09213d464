//! The arm a controller drives, simulated: Eq. 9 integrated with fixed RK4 steps, the
//! torque held over each control period, actuators that can fail and brakes that hold a
//! joint still. Allocation-free; every parameter checked.

use super::torque::{FailedDynamics, braked_accelerations, terms};
use super::{Brake, Command, Measurement};
use crate::chain::Chain;
use crate::dynamics::{DynamicsError, JointVector, Motor, rk4};
use crate::joint::Joint;
use crate::parameter::ParameterError;
use crate::traits::Config;

/// The most RK4 steps per control period [`Plant::new`] accepts.
pub const MAX_SUBSTEPS: usize = 1000;
/// The longest period [`Plant::advance`] integrates at once (s).
pub const MAX_PLANT_PERIOD: f64 = 1.0;
/// The largest motor inertia (kg·m²) and friction (N·m·s/rad), as for the links.
const MAX_MOTOR: f64 = 1e6;

/// How a joint fails.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FailureKind {
    /// Its actuator stops and its brake engages where it is (a fail-safe brake).
    Locked,
    /// Its actuator stops and the joint swings freely under gravity.
    FreeSwinging,
}

/// A simulated arm: the state `(q, q̇)`, which actuator has failed and which brakes hold.
/// Brakes are ideal: applied, they stop the joint within the step and hold it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Plant<'a, const N: usize> {
    chain: &'a Chain<N>,
    motor: Motor,
    steps: usize,
    q: Config<N>,
    qd: JointVector<N>,
    failed: Option<Joint<N>>,
    braked: [bool; N],
}

impl<'a, const N: usize> Plant<'a, N> {
    /// The arm of `chain` at rest at `q`, every joint driven through a `motor` (its
    /// inertia and friction, each 0 to 1e6, added to every joint's), each control period
    /// integrated in `steps` RK4 steps (1 to [`MAX_SUBSTEPS`]); `q` finite.
    pub fn new(
        chain: &'a Chain<N>,
        motor: Motor,
        q: Config<N>,
        steps: usize,
    ) -> Result<Self, DynamicsError> {
        chain.check()?;
        ParameterError::count(
            "Plant::new steps",
            steps,
            (1, MAX_SUBSTEPS),
            "1 to 1000 RK4 steps per period",
        )?;
        for &x in q.iter() {
            ParameterError::check("Plant::new q", x, "finite", x.is_finite())?;
        }
        for (name, x) in [
            ("Plant::new motor.inertia", motor.inertia),
            ("Plant::new motor.friction", motor.friction),
        ] {
            ParameterError::within(name, x, (0.0, MAX_MOTOR), "0 to 1e6")?;
        }
        Ok(Plant {
            chain,
            motor,
            steps,
            q,
            qd: JointVector::zeros(),
            failed: None,
            braked: [false; N],
        })
    }

    /// Simulates `chain` from now on (checked as by [`Plant::new`]): the same arm after a
    /// grasp or a release, its payload merged into link `N` ([`Chain::carrying`]). The
    /// state, the failed actuator and the brakes stay; on an error nothing changes.
    pub fn rechain(&mut self, chain: &'a Chain<N>) -> Result<(), DynamicsError> {
        chain.check()?;
        self.chain = chain;
        Ok(())
    }

    /// What a controller measures: the joint values and rates.
    pub fn measure(&self) -> Measurement<N> {
        Measurement {
            q: self.q,
            qd: self.qd,
        }
    }

    /// The joint whose actuator has failed, if any.
    pub fn failed(&self) -> Option<Joint<N>> {
        self.failed
    }

    /// Whether `joint`'s brake holds it.
    pub fn braked(&self, joint: Joint<N>) -> bool {
        *joint.of(&self.braked)
    }

    /// `joint`'s actuator fails now, in the manner of `kind`.
    pub fn fail(&mut self, joint: Joint<N>, kind: FailureKind) {
        self.failed = Some(joint);
        match kind {
            FailureKind::Locked => self.hold(joint),
            FailureKind::FreeSwinging => *joint.of_mut(&mut self.braked) = false,
        }
    }

    /// Applies `command` for `period` seconds (positive, at most [`MAX_PLANT_PERIOD`]):
    /// its brake switches first, then its torques (finite; a failed actuator's ignored)
    /// held while Eq. 9 is integrated. An error leaves the state as it was.
    pub fn advance(&mut self, command: &Command<N>, period: f64) -> Result<(), DynamicsError> {
        if !(period > 0.0 && period <= MAX_PLANT_PERIOD) {
            return Err(DynamicsError::Parameter(ParameterError {
                name: "Plant::advance period",
                value: period,
                admissible: "above 0 s and at most 1 s",
            }));
        }
        if !command.torque.iter().all(|x| x.is_finite()) {
            return Err(DynamicsError::NonFinite {
                what: "the commanded τ",
            });
        }
        let mut switched = *self;
        for (joint, brake) in command.brakes.switches() {
            match brake {
                Brake::Apply => switched.hold(joint),
                Brake::Release => *joint.of_mut(&mut switched.braked) = false,
            }
        }
        let mut tau = command.torque;
        if let Some(joint) = self.failed {
            *joint.entry_mut(&mut tau) = 0.0;
        }
        let (chain, motor, braked) = (self.chain, self.motor, switched.braked);
        let accelerations = |_: f64, q: &Config<N>, qd: &JointVector<N>| {
            braked_accelerations(terms(chain, motor, q, qd)?, &braked, tau)
        };
        let dt = period / self.steps as f64;
        let mut state = (switched.q, switched.qd);
        for step in 0..self.steps {
            state = rk4(step as f64 * dt, dt, state, accelerations)?;
        }
        if !(state.0.iter().chain(state.1.iter())).all(|x| x.is_finite()) {
            return Err(DynamicsError::NonFinite {
                what: "the integrated state",
            });
        }
        (switched.q, switched.qd) = state;
        *self = switched;
        Ok(())
    }

    /// Engages `joint`'s brake: it stops now.
    fn hold(&mut self, joint: Joint<N>) {
        *joint.of_mut(&mut self.braked) = true;
        *joint.entry_mut(&mut self.qd) = 0.0;
    }
}

impl<const N: usize> FailedDynamics<N> {
    /// How a controller that knows `failed` and whether it is braked models it.
    pub fn of(failed: Option<Joint<N>>, braked: bool) -> Self {
        match (failed, braked) {
            (None, _) => FailedDynamics::None,
            (Some(joint), true) => FailedDynamics::Locked(joint),
            (Some(joint), false) => FailedDynamics::Free(joint),
        }
    }
}
