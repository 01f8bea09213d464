//! [`Chain::check`]: a chain's numbers against the admissible ranges of
//! [`admissible`](crate::admissible), the check every analysis makes first.

use core::fmt;

use super::{Chain, Frame, JointLimits, Link};
use crate::admissible::{
    MAX_FRICTION, MAX_GRAVITY, MAX_INERTIA, MAX_JOINTS, MAX_LENGTH, MAX_MASS, MAX_TRAVEL,
    MIN_GRAVITY, MIN_MASS, ROTATION_TOLERANCE,
};

/// Which number of a chain is out of range.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Quantity {
    /// An entry of a fixed frame's translation (D-H `a`, `d`; an origin) (m).
    Translation,
    /// A link's mass (kg).
    Mass,
    /// An entry of a link's centre of mass (m).
    CentreOfMass,
    /// An entry of a link's inertia tensor (kg·m²).
    Inertia,
    /// A joint's viscous friction (N·m·s/rad).
    Friction,
    /// The magnitude of gravity (m/s²).
    Gravity,
}

impl Quantity {
    /// Its name in messages.
    pub const fn name(self) -> &'static str {
        match self {
            Quantity::Translation => "translation",
            Quantity::Mass => "mass",
            Quantity::CentreOfMass => "centre of mass",
            Quantity::Inertia => "inertia",
            Quantity::Friction => "friction",
            Quantity::Gravity => "gravity",
        }
    }

    /// What it admits, in words.
    pub const fn admissible(self) -> &'static str {
        match self {
            Quantity::Translation | Quantity::CentreOfMass => "finite, |x| <= 1e3 m",
            Quantity::Mass => "0, or from 1e-6 to 1e6 kg",
            Quantity::Inertia => "finite, |I_jk| <= 1e6 kg m^2",
            Quantity::Friction => "from 0 to 1e6 N m s/rad",
            Quantity::Gravity => "a magnitude from 1e-6 to 1e3 m/s^2",
        }
    }

    /// Whether `x` is admissible (for gravity, `x` is the magnitude).
    fn admits(self, x: f64) -> bool {
        match self {
            Quantity::Translation | Quantity::CentreOfMass => x.abs() <= MAX_LENGTH,
            Quantity::Mass => x == 0.0 || (MIN_MASS..=MAX_MASS).contains(&x),
            Quantity::Inertia => x.abs() <= MAX_INERTIA,
            Quantity::Friction => (0.0..=MAX_FRICTION).contains(&x),
            Quantity::Gravity => (MIN_GRAVITY..=MAX_GRAVITY).contains(&x),
        }
    }
}

/// Where in a chain a number sits.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Place {
    /// The base frame.
    Base,
    /// Link (and joint) `number`, from 1.
    Link(usize),
    /// The chain as a whole (gravity).
    Chain,
}

impl fmt::Display for Place {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Place::Base => f.write_str("the base frame"),
            Place::Link(number) => write!(f, "link {number}"),
            Place::Chain => f.write_str("the chain"),
        }
    }
}

/// Why a chain is outside the admissible ranges; joints and links are numbered from 1.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum ChainError {
    /// More joints than [`MAX_JOINTS`], or none.
    Joints {
        /// How many the chain has.
        count: usize,
    },
    /// A number is not finite or out of its range.
    OutOfRange {
        /// Where it is.
        place: Place,
        /// Which number it is.
        quantity: Quantity,
        /// Its value (the magnitude, for gravity).
        value: f64,
    },
    /// A fixed frame's rotation is not a rotation (not finite, not orthonormal, or a
    /// reflection).
    NotARotation {
        /// Where it is.
        place: Place,
    },
    /// A joint's limits are not finite, not ordered, or beyond two turns either way.
    Limits {
        /// The joint, from 1.
        joint: usize,
        /// The lower limit (rad).
        lower: f64,
        /// The upper limit (rad).
        upper: f64,
    },
}

impl fmt::Display for ChainError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ChainError::Joints { count } => write!(
                f,
                "the chain has {count} joints; swingarm analyses chains of 1 to {MAX_JOINTS}"
            ),
            ChainError::OutOfRange {
                place,
                quantity,
                value,
            } => write!(
                f,
                "{place}: {} {value:e} is out of range (admissible: {})",
                quantity.name(),
                quantity.admissible()
            ),
            ChainError::NotARotation { place } => write!(
                f,
                "{place}: the fixed rotation is not a rotation (finite, orthonormal to \
                 {ROTATION_TOLERANCE:e}, determinant +1)"
            ),
            ChainError::Limits {
                joint,
                lower,
                upper,
            } => write!(
                f,
                "joint {joint}: limits [{lower:e}, {upper:e}] must be finite, ordered and \
                 within [-4pi, 4pi] rad (or free)"
            ),
        }
    }
}

impl core::error::Error for ChainError {}

/// `Ok` when every entry of `values` is admissible as `quantity`.
fn each(
    place: Place,
    quantity: Quantity,
    values: impl IntoIterator<Item = f64>,
) -> Result<(), ChainError> {
    match values.into_iter().find(|&x| !quantity.admits(x)) {
        Some(value) => Err(ChainError::OutOfRange {
            place,
            quantity,
            value,
        }),
        None => Ok(()),
    }
}

/// Whether `r` is a proper rotation: finite, `RᵀR = I` and `det R = +1` to
/// [`ROTATION_TOLERANCE`].
fn is_rotation(r: &[[f64; 3]; 3]) -> bool {
    let [[a0, b0, c0], [a1, b1, c1], [a2, b2, c2]] = *r;
    let columns = [[a0, a1, a2], [b0, b1, b2], [c0, c1, c2]];
    let dot = |a: [f64; 3], b: [f64; 3]| a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    let orthonormal = columns.iter().enumerate().all(|(j, a)| {
        columns.iter().enumerate().all(|(k, b)| {
            let expected = if j == k { 1.0 } else { 0.0 };
            (dot(*a, *b) - expected).abs() <= ROTATION_TOLERANCE
        })
    });
    let [a, b, c] = columns;
    let cross = [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ];
    // Comparisons are false for NaN, so a NaN entry fails both tests.
    orthonormal && dot(cross, c) > 0.0
}

/// `Ok` when `frame` is a rotation with an admissible translation.
fn frame(place: Place, frame: &Frame) -> Result<(), ChainError> {
    if !is_rotation(&frame.rotation) {
        return Err(ChainError::NotARotation { place });
    }
    each(place, Quantity::Translation, frame.translation)
}

/// `Ok` when `limits` of joint `number` are free, or finite, ordered and within
/// [`MAX_TRAVEL`].
fn limits(number: usize, limits: JointLimits) -> Result<(), ChainError> {
    match limits {
        JointLimits::Free => Ok(()),
        JointLimits::Range { lower, upper }
            if -MAX_TRAVEL <= lower && lower <= upper && upper <= MAX_TRAVEL =>
        {
            Ok(())
        }
        JointLimits::Range { lower, upper } => Err(ChainError::Limits {
            joint: number,
            lower,
            upper,
        }),
    }
}

/// `Ok` when every number of link `number` is admissible.
fn link(number: usize, link: &Link) -> Result<(), ChainError> {
    let place = Place::Link(number);
    frame(place, &link.fixed)?;
    each(place, Quantity::Mass, [link.mass])?;
    each(place, Quantity::CentreOfMass, link.com)?;
    each(place, Quantity::Inertia, link.inertia.iter().flatten().copied())?;
    limits(number, link.limits)?;
    each(place, Quantity::Friction, [link.friction])
}

impl<const N: usize> Chain<N> {
    /// `Ok` when every number of the chain is within the admissible ranges of
    /// [`admissible`](crate::admissible): 1 to 12 joints; fixed frames that are rotations
    /// with translations of at most 1e3 m; masses of 0 or 1e-6 to 1e6 kg; centres of mass
    /// within 1e3 m; inertia entries of at most 1e6 kg·m²; friction from 0 to 1e6
    /// N·m·s/rad; limits free, or finite, ordered and within ±4π rad; gravity of 1e-6 to
    /// 1e3 m/s². Every analysis calls it first; the first number out of range is the error.
    pub fn check(&self) -> Result<(), ChainError> {
        if N == 0 || N > MAX_JOINTS {
            return Err(ChainError::Joints { count: N });
        }
        frame(Place::Base, &self.base)?;
        for (k, l) in self.links.iter().enumerate() {
            link(k + 1, l)?;
        }
        let [x, y, z] = self.gravity_up;
        let magnitude = libm::sqrt(x * x + y * y + z * z);
        each(Place::Chain, Quantity::Gravity, [magnitude])
    }
}
