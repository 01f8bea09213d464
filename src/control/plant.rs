//! The arm a controller drives, simulated: Eq. 9 integrated with fixed RK4 steps, the
//! torque held over each control period, actuators that can fail and brakes that hold a
//! joint still. Allocation-free.

use super::torque::{FailedDynamics, locked_accelerations, terms};
use super::{Brake, Command, Measurement, set};
use crate::chain::Chain;
use crate::dynamics::{DynamicsError, JointVector, Motor, rk4};
use crate::joint::Joint;
use crate::traits::Config;

/// How a joint fails.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FailureKind {
    /// Its actuator stops and its brake engages where it is (a fail-safe brake).
    Locked,
    /// Its actuator stops and the joint swings freely under gravity.
    FreeSwinging,
}

/// A simulated arm: the state `(q, q̇)`, which actuator has failed and whose brake holds.
/// Brakes are ideal: applied, they stop the joint within the step and hold it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Plant<'a, const N: usize> {
    chain: &'a Chain<N>,
    motor: Motor,
    steps: usize,
    q: Config<N>,
    qd: JointVector<N>,
    failed: Option<Joint<N>>,
    braked: Option<Joint<N>>,
}

impl<'a, const N: usize> Plant<'a, N> {
    /// The arm of `chain` at rest at `q`, every joint driven through a `motor` (its
    /// inertia and friction added to every joint's), each control period integrated in
    /// `steps` RK4 steps.
    pub fn new(chain: &'a Chain<N>, motor: Motor, q: Config<N>, steps: usize) -> Self {
        Plant {
            chain,
            motor,
            steps: steps.max(1),
            q,
            qd: JointVector::zeros(),
            failed: None,
            braked: None,
        }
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

    /// The joint whose brake holds it, if any.
    pub fn braked(&self) -> Option<Joint<N>> {
        self.braked
    }

    /// `joint`'s actuator fails now, in the manner of `kind`.
    pub fn fail(&mut self, joint: Joint<N>, kind: FailureKind) {
        self.failed = Some(joint);
        match kind {
            FailureKind::Locked => self.hold(joint),
            FailureKind::FreeSwinging => self.braked = None,
        }
    }

    /// Applies `command` for `period` seconds: its brake switch first, then the torques
    /// (a failed actuator's ignored) held while Eq. 9 is integrated.
    pub fn advance(&mut self, command: &Command<N>, period: f64) -> Result<(), DynamicsError> {
        match command.brake {
            Some(Brake::Apply(joint)) => self.hold(joint),
            Some(Brake::Release(joint)) if self.braked == Some(joint) => self.braked = None,
            Some(Brake::Release(_)) | None => {}
        }
        let mut tau = command.torque;
        if let Some(joint) = self.failed {
            set(&mut tau, joint, 0.0);
        }
        let (chain, motor, braked) = (self.chain, self.motor, self.braked);
        let accelerations = |_: f64, q: &Config<N>, qd: &JointVector<N>| {
            let terms = terms(chain, motor, q, qd)?;
            match braked {
                Some(joint) => locked_accelerations(terms, joint, tau),
                None => terms.accelerations(&tau),
            }
        };
        let dt = period / self.steps as f64;
        let mut state = (self.q, self.qd);
        for step in 0..self.steps {
            state = rk4(step as f64 * dt, dt, state, accelerations)?;
        }
        (self.q, self.qd) = state;
        Ok(())
    }

    /// Engages `joint`'s brake: it stops now.
    fn hold(&mut self, joint: Joint<N>) {
        self.braked = Some(joint);
        set(&mut self.qd, joint, 0.0);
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
