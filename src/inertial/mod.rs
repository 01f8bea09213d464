//! Run-time inertial parameters: the numbers of an arm that change in service (a payload
//! picked up, a link's mass or centre of mass corrected) as typed values, and, with
//! `analysis`, the analyses over them — `K_i` swept against a parameter (`sweep`), the
//! smallest change of one that gives `K_i` a width (`design`), and the parameters fitted
//! to measured static torques (`identify`).
//!
//! A parameter is named as descriptions and generated parameter types name it:
//! `payload_mass`, `payload_com.x` (`.y`, `.z`), and for link `i` (from 1)
//! `link{i}_mass`, `link{i}_com.x`. Each is one scalar of an [`Inertials`]: an arm's
//! empty-hand [`Chain`] and the [`Payload`] it holds, whose [`Inertials::loaded`] chain
//! (the payload merged into link `N`, [`Chain::carrying`]) is what every evaluation reads.
//! The first moment `s*` of Eq. 3 is linear in the links' masses and first moments, so
//! the swing angles of every joint follow these numbers at run time.

#[cfg(feature = "analysis")]
pub mod design;
#[cfg(feature = "analysis")]
#[allow(
    clippy::indexing_slicing,
    reason = "an off-line fit on matrices of checked shapes"
)]
pub mod identify;
mod stiff;
#[cfg(feature = "analysis")]
pub mod sweep;

pub use stiff::Stiff;

use core::fmt;

use crate::admissible::{MAX_LENGTH, MAX_MASS, MIN_MASS};
use crate::chain::Chain;
use crate::joint::Joint;
use crate::parameter::ParameterError;
use crate::payload::Payload;

/// One coordinate of a centre of mass.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Axis {
    /// `x`.
    X,
    /// `y`.
    Y,
    /// `z`.
    Z,
}

impl Axis {
    /// The three, in order.
    pub const ALL: [Axis; 3] = [Axis::X, Axis::Y, Axis::Z];

    /// Its index in a `[f64; 3]`.
    pub const fn index(self) -> usize {
        match self {
            Axis::X => 0,
            Axis::Y => 1,
            Axis::Z => 2,
        }
    }

    /// `x`, `y` or `z`.
    pub const fn name(self) -> &'static str {
        match self {
            Axis::X => "x",
            Axis::Y => "y",
            Axis::Z => "z",
        }
    }
}

/// One scalar inertial parameter of an `N`-joint arm.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Inertial<const N: usize> {
    /// `payload_mass` (kg).
    PayloadMass,
    /// `payload_com.x|y|z`: the payload's centre of mass in frame `N` (m).
    PayloadCom(Axis),
    /// `link{i}_mass` (kg).
    LinkMass(Joint<N>),
    /// `link{i}_com.x|y|z`: link `i`'s centre of mass in frame `i` (m).
    LinkCom(Joint<N>, Axis),
}

/// An arm's inertial numbers: its empty-hand chain and the payload it holds.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Inertials<const N: usize> {
    /// The arm with an empty hand.
    pub chain: Chain<N>,
    /// What it holds.
    pub payload: Payload,
}

impl<const N: usize> Inertials<N> {
    /// `chain` with an empty hand.
    pub fn empty(chain: Chain<N>) -> Self {
        Inertials {
            chain,
            payload: Payload::NONE,
        }
    }

    /// The chain every evaluation reads: the payload merged into link `N`.
    pub fn loaded(&self) -> Chain<N> {
        self.chain.carrying(&self.payload)
    }

    /// The value of `parameter`.
    pub fn get(&self, parameter: Inertial<N>) -> f64 {
        match parameter {
            Inertial::PayloadMass => self.payload.mass,
            Inertial::PayloadCom(axis) => *axis_of(&self.payload.com, axis),
            Inertial::LinkMass(joint) => joint.of(&self.chain.links).mass,
            Inertial::LinkCom(joint, axis) => *axis_of(&joint.of(&self.chain.links).com, axis),
        }
    }

    /// These numbers with `parameter` set to `value`, or the error naming it when the
    /// value is outside the admissible ranges of an arm's numbers (a mass zero or from
    /// 1e-6 to 1e6 kg, a coordinate within 1e3 m).
    pub fn with(&self, parameter: Inertial<N>, value: f64) -> Result<Self, ParameterError> {
        let mut changed = *self;
        match parameter {
            Inertial::PayloadMass | Inertial::LinkMass(_) => {
                ParameterError::check(
                    "an inertial parameter's mass",
                    value,
                    "zero or a finite number from 1e-6 to 1e6 kg",
                    value == 0.0 || (MIN_MASS..=MAX_MASS).contains(&value),
                )?;
            }
            Inertial::PayloadCom(_) | Inertial::LinkCom(..) => {
                ParameterError::within(
                    "an inertial parameter's centre of mass",
                    value,
                    (-MAX_LENGTH, MAX_LENGTH),
                    "a finite number from -1e3 to 1e3 m",
                )?;
            }
        }
        match parameter {
            Inertial::PayloadMass => changed.payload.mass = value,
            Inertial::PayloadCom(axis) => *axis_of_mut(&mut changed.payload.com, axis) = value,
            Inertial::LinkMass(joint) => joint.of_mut(&mut changed.chain.links).mass = value,
            Inertial::LinkCom(joint, axis) => {
                *axis_of_mut(&mut joint.of_mut(&mut changed.chain.links).com, axis) = value;
            }
        }
        Ok(changed)
    }
}

/// `v[axis]`.
fn axis_of(v: &[f64; 3], axis: Axis) -> &f64 {
    match axis {
        Axis::X => &v[0],
        Axis::Y => &v[1],
        Axis::Z => &v[2],
    }
}

/// `v[axis]`, to change.
fn axis_of_mut(v: &mut [f64; 3], axis: Axis) -> &mut f64 {
    match axis {
        Axis::X => &mut v[0],
        Axis::Y => &mut v[1],
        Axis::Z => &mut v[2],
    }
}

/// What is wrong with a parameter's name.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum NameProblem {
    /// Not a parameter's name at all.
    Unknown,
    /// `link{i}` names a link the arm does not have.
    NoLink {
        /// The number written.
        number: usize,
    },
    /// A centre of mass named without the coordinate (`payload_com`).
    Vector,
    /// A coordinate other than `x`, `y` or `z`.
    Coordinate,
}

/// A parameter's name that could not be read: what is wrong, and where in the name
/// (byte offsets, from 0, of the part that is wrong).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct NameError {
    /// What is wrong.
    pub problem: NameProblem,
    /// Where the wrong part starts.
    pub start: usize,
    /// Where it ends (exclusive).
    pub end: usize,
    /// The arm's joint count.
    pub dof: usize,
}

impl fmt::Display for NameError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "at column {}: ", self.start + 1)?;
        match self.problem {
            NameProblem::Unknown => write!(
                f,
                "no such parameter; the parameters are payload_mass, payload_com.x|y|z, link<i>_mass and link<i>_com.x|y|z"
            ),
            NameProblem::NoLink { number } => write!(
                f,
                "there is no link {number}: the arm's links are numbered 1 to {}",
                self.dof
            ),
            NameProblem::Vector => write!(
                f,
                "a centre of mass has three coordinates: name one, as in `payload_com.x`"
            ),
            NameProblem::Coordinate => write!(f, "a coordinate is `x`, `y` or `z`"),
        }
    }
}

impl<const N: usize> Inertial<N> {
    /// Reads a parameter's name: `payload_mass`, `payload_com.x`, `link3_mass`,
    /// `link7_com.y` (links numbered from 1 to `N`).
    pub fn parse(name: &str) -> Result<Self, NameError> {
        let error = |problem, start, end| NameError {
            problem,
            start,
            end,
            dof: N,
        };
        let (owner, quantity) =
            name.split_once('_')
                .ok_or(error(NameProblem::Unknown, 0, name.len()))?;
        let at = owner.len() + 1;
        let link = if owner == "payload" {
            None
        } else if let Some(digits) = owner.strip_prefix("link") {
            let number: usize = digits
                .parse()
                .ok()
                .filter(|_| digits.bytes().all(|b| b.is_ascii_digit()))
                .ok_or(error(NameProblem::Unknown, 0, owner.len()))?;
            let joint =
                Joint::new(number).ok_or(error(NameProblem::NoLink { number }, 4, owner.len()))?;
            Some(joint)
        } else {
            return Err(error(NameProblem::Unknown, 0, owner.len()));
        };
        let (what, coordinate) = match quantity.split_once('.') {
            Some((what, coordinate)) => (what, Some(coordinate)),
            None => (quantity, None),
        };
        let axis = |coordinate: Option<&str>| -> Result<Axis, NameError> {
            let start = at + what.len() + 1;
            match coordinate {
                None => Err(error(NameProblem::Vector, at, name.len())),
                Some("x") => Ok(Axis::X),
                Some("y") => Ok(Axis::Y),
                Some("z") => Ok(Axis::Z),
                Some(_) => Err(error(NameProblem::Coordinate, start, name.len())),
            }
        };
        match (what, link) {
            ("mass", None) if coordinate.is_none() => Ok(Inertial::PayloadMass),
            ("mass", Some(joint)) if coordinate.is_none() => Ok(Inertial::LinkMass(joint)),
            ("com", None) => Ok(Inertial::PayloadCom(axis(coordinate)?)),
            ("com", Some(joint)) => Ok(Inertial::LinkCom(joint, axis(coordinate)?)),
            _ => Err(error(NameProblem::Unknown, at, name.len())),
        }
    }

    /// Whether it is a mass (kg), else a coordinate (m).
    pub fn is_mass(self) -> bool {
        matches!(self, Inertial::PayloadMass | Inertial::LinkMass(_))
    }

    /// Its unit: `kg` or `m`.
    pub fn unit(self) -> &'static str {
        if self.is_mass() { "kg" } else { "m" }
    }
}

impl<const N: usize> fmt::Display for Inertial<N> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Inertial::PayloadMass => write!(f, "payload_mass"),
            Inertial::PayloadCom(axis) => write!(f, "payload_com.{}", axis.name()),
            Inertial::LinkMass(joint) => write!(f, "link{}_mass", joint.number()),
            Inertial::LinkCom(joint, axis) => {
                write!(f, "link{}_com.{}", joint.number(), axis.name())
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_read_back_as_written() {
        for name in [
            "payload_mass",
            "payload_com.x",
            "payload_com.z",
            "link1_mass",
            "link7_com.y",
        ] {
            let parameter = Inertial::<7>::parse(name).unwrap();
            assert_eq!(format!("{parameter}"), name);
        }
    }

    #[test]
    fn a_bad_name_is_located() {
        let check = |name: &str, problem, start| {
            let error = Inertial::<7>::parse(name).unwrap_err();
            assert_eq!((error.problem, error.start), (problem, start), "{name}");
        };
        check("link8_mass", NameProblem::NoLink { number: 8 }, 4);
        check("link0_com.x", NameProblem::NoLink { number: 0 }, 4);
        check("payload_com", NameProblem::Vector, 8);
        check("link3_com.w", NameProblem::Coordinate, 10);
        check("payload_inertia", NameProblem::Unknown, 8);
        check("tool_mass", NameProblem::Unknown, 0);
        check("link+3_mass", NameProblem::Unknown, 0);
        check("mass", NameProblem::Unknown, 0);
        check("payload_mass.x", NameProblem::Unknown, 8);
        let message = Inertial::<7>::parse("link9_mass").unwrap_err().to_string();
        assert!(
            message.contains("no link 9") && message.contains("1 to 7"),
            "{message}"
        );
    }
}
