//! The brake switches a command carries: one per joint, so that one tick can apply every
//! brake (the safe state) or release all but one (resuming after a fault).

use crate::joint::Joint;

/// A switch of one joint's brake.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Brake {
    /// Apply the brake: the joint stops where it is and is held there. Applying a brake
    /// that holds already changes nothing.
    Apply,
    /// Release it: the joint moves under its actuator's torque (or freely, if that
    /// actuator failed).
    Release,
}

/// The brake switches of one tick: entry `i` for joint `i + 1`, `None` leaving that brake
/// as it is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Brakes<const N: usize> {
    switches: [Option<Brake>; N],
}

impl<const N: usize> Brakes<N> {
    /// No switch: every brake stays as it is.
    pub const NONE: Self = Brakes {
        switches: [None; N],
    };

    /// Every brake applied: the safe state.
    pub const APPLY_ALL: Self = Brakes {
        switches: [Some(Brake::Apply); N],
    };

    /// These switches with `joint`'s set to `brake`.
    pub fn with(mut self, joint: Joint<N>, brake: Brake) -> Self {
        *joint.of_mut(&mut self.switches) = Some(brake);
        self
    }

    /// `joint`'s switch, if any.
    pub fn get(&self, joint: Joint<N>) -> Option<Brake> {
        *joint.of(&self.switches)
    }

    /// Every switch, base to hand.
    pub fn switches(&self) -> impl Iterator<Item = (Joint<N>, Brake)> + '_ {
        Joint::<N>::all().filter_map(|joint| self.get(joint).map(|brake| (joint, brake)))
    }

    /// Whether no brake is switched.
    pub fn is_empty(&self) -> bool {
        self.switches.iter().all(Option::is_none)
    }

    /// Whether every brake is applied.
    pub fn applies_all(&self) -> bool {
        self.switches.iter().all(|s| *s == Some(Brake::Apply))
    }

    /// The switches that take the brakes engaged as in `before` to `after`; with
    /// `reassert`, every brake of `after` is applied again, engaged or not.
    pub(super) fn between(before: &[bool; N], after: &[bool; N], reassert: bool) -> Self {
        let mut brakes = Brakes::NONE;
        for joint in Joint::<N>::all() {
            let (was, is) = (*joint.of(before), *joint.of(after));
            if is && (reassert || !was) {
                brakes = brakes.with(joint, Brake::Apply);
            } else if was && !is {
                brakes = brakes.with(joint, Brake::Release);
            }
        }
        brakes
    }
}
