//! [`Payload`]: a rigid body held in the hand, and [`Carry`]: an arm whose payload can
//! change between evaluations (a grasp or a release) without a rebuild.
//!
//! A payload is fixed to frame `N`, so it adds to link `N`: the swing angles of every
//! joint change (the first moment `s*` of Eq. 3 is linear in the links' masses and first
//! moments), while the kinematics do not.

use crate::admissible::{MAX_INERTIA, MAX_LENGTH, MAX_MASS, MIN_MASS};
use crate::chain::{Chain, Link};
use crate::parameter::ParameterError;
use crate::traits::Arm;

/// A rigid body held in the hand: its mass, its centre of mass in frame `N` and its
/// inertia tensor about that centre in frame `N`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Payload {
    /// Mass (kg): zero, or from 1e-6 to 1e6.
    pub mass: f64,
    /// Centre of mass in frame `N` (m), each coordinate within 1e3 m.
    pub com: [f64; 3],
    /// Inertia tensor about the centre of mass in frame `N` (kg·m²), row-major; zero
    /// for a point mass.
    pub inertia: [[f64; 3]; 3],
}

impl Payload {
    /// The empty hand.
    pub const NONE: Payload = Payload {
        mass: 0.0,
        com: [0.0; 3],
        inertia: [[0.0; 3]; 3],
    };

    /// A point mass `mass` at `com` in frame `N`.
    pub const fn point(mass: f64, com: [f64; 3]) -> Payload {
        Payload {
            mass,
            com,
            inertia: [[0.0; 3]; 3],
        }
    }

    /// `Ok` when every number is within the admissible ranges of an arm's numbers
    /// ([`crate::admissible`]), else the first one that is not, named.
    pub fn check(&self) -> Result<(), ParameterError> {
        let mass = self.mass;
        ParameterError::check(
            "Payload::mass",
            mass,
            "zero or a finite number from 1e-6 to 1e6 kg",
            mass == 0.0 || (MIN_MASS..=MAX_MASS).contains(&mass),
        )?;
        for coordinate in self.com {
            ParameterError::within(
                "Payload::com",
                coordinate,
                (-MAX_LENGTH, MAX_LENGTH),
                "a finite number from -1e3 to 1e3 m",
            )?;
        }
        for entry in self.inertia.iter().flatten().copied() {
            ParameterError::within(
                "Payload::inertia",
                entry,
                (-MAX_INERTIA, MAX_INERTIA),
                "a finite number from -1e6 to 1e6 kg·m²",
            )?;
        }
        Ok(())
    }
}

impl Default for Payload {
    fn default() -> Self {
        Payload::NONE
    }
}

impl<const N: usize> Chain<N> {
    /// This chain with `payload` held in the hand: link `N`'s mass, centre of mass and
    /// inertia (about the new centre, by the parallel-axis theorem) become those of the
    /// link and the payload together. Kinematics, limits and friction are unchanged; a
    /// chain of no joints has no hand and is returned as it is.
    pub fn carrying(&self, payload: &Payload) -> Chain<N> {
        let mut chain = *self;
        if let Some(hand) = chain.links.last_mut() {
            *hand = combined(hand, payload);
        }
        chain
    }
}

/// Link `link` and `payload` as one body in the link's frame.
fn combined(link: &Link, payload: &Payload) -> Link {
    let mass = link.mass + payload.mass;
    if payload.mass == 0.0 || mass == 0.0 {
        let mut inertia = link.inertia;
        add(&mut inertia, &payload.inertia, 1.0);
        return Link { inertia, ..*link };
    }
    let mut com = [0.0; 3];
    for ((x, l), p) in com.iter_mut().zip(link.com).zip(payload.com) {
        *x = (link.mass * l + payload.mass * p) / mass;
    }
    let mut inertia = [[0.0; 3]; 3];
    for (body_mass, body_com, body_inertia) in [
        (link.mass, link.com, &link.inertia),
        (payload.mass, payload.com, &payload.inertia),
    ] {
        add(&mut inertia, body_inertia, 1.0);
        let mut d = [0.0; 3];
        for ((x, b), c) in d.iter_mut().zip(body_com).zip(com) {
            *x = b - c;
        }
        let squared: f64 = d.iter().map(|x| x * x).sum();
        for (r, (row, dr)) in inertia.iter_mut().zip(d).enumerate() {
            for (c, (entry, dc)) in row.iter_mut().zip(d).enumerate() {
                let identity = if r == c { squared } else { 0.0 };
                *entry += body_mass * (identity - dr * dc);
            }
        }
    }
    Link {
        mass,
        com,
        inertia,
        ..*link
    }
}

/// `into += scale · term`, entry by entry.
fn add(into: &mut [[f64; 3]; 3], term: &[[f64; 3]; 3], scale: f64) {
    for (row, term_row) in into.iter_mut().zip(term) {
        for (entry, term_entry) in row.iter_mut().zip(term_row) {
            *entry += scale * term_entry;
        }
    }
}

/// An arm whose payload can change at run time.
///
/// [`Arm::chain`] and every evaluation reflect the payload held now; a change takes
/// effect from the next call and allocates nothing, so a controller may grasp or release
/// between two ticks.
pub trait Carry<const N: usize>: Arm<N> {
    /// The payload held now ([`Payload::NONE`] for the empty hand).
    fn payload(&self) -> &Payload;

    /// Hold `payload` from the next evaluation on. An inadmissible payload is refused
    /// ([`Payload::check`]) and the one held before is kept.
    fn carry(&mut self, payload: Payload) -> Result<(), ParameterError>;
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::chain::{Frame, JointLimits};

    fn link(mass: f64, com: [f64; 3]) -> Link {
        Link {
            fixed: Frame::IDENTITY,
            mass,
            com,
            inertia: [[0.1, 0.0, 0.0], [0.0, 0.2, 0.0], [0.0, 0.0, 0.3]],
            limits: JointLimits::Free,
            friction: 0.0,
        }
    }

    #[test]
    fn a_payload_adds_its_first_moment_and_its_parallel_axis_inertia() {
        let chain = Chain {
            base: Frame::IDENTITY,
            links: [link(2.0, [1.0, 0.0, 0.0])],
            gravity_up: [0.0, 0.0, 9.8],
        };
        let held = chain.carrying(&Payload::point(2.0, [3.0, 0.0, 0.0]));
        let hand = held.links[0];
        assert_eq!(hand.mass, 4.0);
        assert_eq!(hand.com, [2.0, 0.0, 0.0]);
        // Each body is 1 m from the common centre along x: 2·1² added about y and z.
        assert_eq!(hand.inertia[0][0], 0.1);
        assert_eq!(hand.inertia[1][1], 0.2 + 2.0 * 1.0 * 1.0 + 2.0 * 1.0 * 1.0);
        assert_eq!(hand.inertia[2][2], 0.3 + 4.0);
        assert_eq!(chain.carrying(&Payload::NONE), chain);
    }

    #[test]
    fn an_inadmissible_payload_is_named() {
        let error = Payload::point(f64::NAN, [0.0; 3]).check().unwrap_err();
        assert_eq!(error.name, "Payload::mass");
        let error = Payload::point(1.0, [0.0, 2e3, 0.0]).check().unwrap_err();
        assert_eq!(error.name, "Payload::com");
        assert!(Payload::point(1.0, [0.0, 0.1, 0.0]).check().is_ok());
    }
}
