//! A payload change between two ticks (a grasp or a release): the controller lends its
//! arm back ([`Controller::pause`]), the payload changes through [`Paused::carry`] with the
//! lock ranges `K_i` of the arm as it now is, and [`Paused::attach`] makes it a controller
//! again. From the next tick every torque (the gravity it holds, in the safe state too),
//! swing angle and lock choice is the loaded arm's. Nothing allocates; an inadmissible
//! payload is refused with [`ControlError::Payload`] and the arm keeps the old one.

use core::marker::PhantomData;

use nalgebra::Vector3;

use super::controller::{Controller, Last};
use super::phase::Phase;
use super::search::LockSearch;
use super::torque::terms;
use super::{ControlError, LockRange, Settings, finite};
use crate::dynamics::JointVector;
use crate::failure::FailureKinematics;
use crate::payload::{Carry, Payload};
use crate::traits::Config;

/// A controller between two ticks, without its arm: what [`Controller::pause`] leaves.
/// Copy it to keep the state before a change.
#[derive(Debug)]
pub struct Paused<A, const N: usize> {
    pub(super) settings: Settings<N>,
    pub(super) ranges: [Option<LockRange>; N],
    pub(super) target: Vector3<f64>,
    pub(super) phase: Phase<N>,
    pub(super) ticks: u64,
    pub(super) reference: Config<N>,
    pub(super) last: Last<N>,
    pub(super) gravity: JointVector<N>,
    pub(super) engaged: [bool; N],
    /// The payload the arm held when paused, or was given by [`Paused::carry`].
    payload: Payload,
    arm: PhantomData<fn() -> A>,
}

impl<A, const N: usize> Clone for Paused<A, N> {
    fn clone(&self) -> Self {
        *self
    }
}

impl<A, const N: usize> Copy for Paused<A, N> {}

impl<'a, A: Carry<N> + FailureKinematics<N>, const N: usize> Controller<'a, A, N> {
    /// The controller's state without the arm, so the arm's payload can change
    /// ([`Paused::carry`]) before the next tick.
    pub fn pause(self) -> Paused<A, N> {
        let payload = *self.arm.payload();
        self.into_paused(payload)
    }
}

impl<A: Carry<N> + FailureKinematics<N>, const N: usize> Paused<A, N> {
    /// The payload the controller knows the arm to hold.
    pub fn payload(&self) -> &Payload {
        &self.payload
    }

    /// The lock ranges it will choose in.
    pub fn ranges(&self) -> &[Option<LockRange>; N] {
        &self.ranges
    }

    /// Has `arm` hold `payload` from the next tick on, with `ranges` the `K_i` of the arm
    /// so loaded (found before, as for [`Controller::new`], and checked as there). The
    /// gravity held in the safe state is the loaded arm's at the last measurement; the
    /// failure detection skips the next tick's residual (the last torque was the old
    /// arm's). While balancing, the lock value is chosen again in the new `K_i`; while
    /// swinging free, the brake is applied where the joint is and the plan balances it
    /// again (the lock value chosen before may not be reachable with the load); a locked
    /// joint stays where it is. On an error (the payload inadmissible, a range that
    /// cannot be used, no `K_i` for a failed joint) nothing changes: the arm keeps the
    /// payload it held.
    pub fn carry(
        &mut self,
        arm: &mut A,
        payload: Payload,
        ranges: [Option<LockRange>; N],
    ) -> Result<(), ControlError> {
        payload.check().map_err(ControlError::Payload)?;
        super::controller::check_ranges(arm.chain(), &ranges)?;
        let phase = self.replanned(&ranges)?;
        let before = *arm.payload();
        arm.carry(payload).map_err(ControlError::Payload)?;
        let measured = &self.last.measured;
        let gravity = terms(arm.chain(), self.settings.motor, &measured.q, &measured.qd)
            .map_err(ControlError::from)
            .and_then(|model| finite(&model.gravity, "gravity torque").map(|()| model.gravity));
        let gravity = match gravity {
            Ok(gravity) => gravity,
            Err(error) => {
                // `before` was held, so it is admissible: the arm takes it back.
                let _ = arm.carry(before);
                return Err(error);
            }
        };
        self.phase = phase;
        self.ranges = ranges;
        self.gravity = gravity;
        self.last.torque = None;
        self.payload = payload;
        Ok(())
    }

    /// The phase with the new ranges: the lock search started again where one is under
    /// way or its value not yet reached.
    fn replanned(&self, ranges: &[Option<LockRange>; N]) -> Result<Phase<N>, ControlError> {
        let search = |joint: crate::joint::Joint<N>| {
            joint
                .of(ranges)
                .map(|range| LockSearch::new(range, self.settings.candidates))
                .ok_or(ControlError::NoRange {
                    joint: joint.number(),
                })
        };
        Ok(match self.phase {
            Phase::Balancing { joint, at, .. } => Phase::Balancing {
                joint,
                at,
                search: search(joint)?,
                speed: 0.0,
            },
            Phase::Swinging { joint, .. } => Phase::Balancing {
                joint,
                at: joint.entry(&self.last.measured.q),
                search: search(joint)?,
                speed: 0.0,
            },
            other => other,
        })
    }

    /// The controller again, on `arm`, which must hold the payload this state knows
    /// (the arm's payload changed otherwise is [`ControlError::Invalid`], and nothing is
    /// attached).
    pub fn attach(self, arm: &A) -> Result<Controller<'_, A, N>, ControlError> {
        if *arm.payload() != self.payload {
            return Err(ControlError::Invalid {
                what: "the arm's payload changed while the controller was paused, not by Paused::carry",
            });
        }
        Ok(Controller::from_paused(arm, self))
    }
}

impl<A, const N: usize> Paused<A, N> {
    /// The state of a controller, for [`Controller::pause`].
    #[allow(clippy::too_many_arguments, reason = "the controller's fields, moved")]
    pub(super) fn new(
        settings: Settings<N>,
        ranges: [Option<LockRange>; N],
        target: Vector3<f64>,
        phase: Phase<N>,
        ticks: u64,
        reference: Config<N>,
        last: Last<N>,
        gravity: JointVector<N>,
        engaged: [bool; N],
        payload: Payload,
    ) -> Self {
        Paused {
            settings,
            ranges,
            target,
            phase,
            ticks,
            reference,
            last,
            gravity,
            engaged,
            payload,
            arm: PhantomData,
        }
    }
}
