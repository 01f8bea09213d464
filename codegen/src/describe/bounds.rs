//! The admissible ranges of a description's numbers, in SI units, the same for every
//! front end (TOML, `robot!`, URDF, a TOML pointing to a URDF).
//!
//! Outside them the arithmetic of the later stages breaks (masses of 1e308 overflow the
//! first moments, gravity of 1e-170 underflows its square, joint limits of ±1e9 make the
//! range search unbounded); inside them every derived quantity is finite. Each front end
//! refuses a value outside its range at the place it was written, with a message that
//! gives the range and the unit:
//!
//! | quantity | admissible |
//! |---|---|
//! | lengths: D-H `a`, `d`; URDF origins; centres of mass | `|x| <= 1e3 m` ([`MAX_LENGTH`]) |
//! | link mass | `0`, or `1e-6 kg <= m <= 1e6 kg` ([`MIN_MASS`], [`MAX_MASS`]) |
//! | inertia entries | `|I_jk| <= 1e6 kg m²` ([`MAX_INERTIA`]) |
//! | gravity | `1e-6 m/s² <= |g| <= 1e3 m/s²` ([`MIN_GRAVITY`], [`MAX_GRAVITY`]) |
//! | viscous friction | `0 <= f <= 1e6 N m s/rad` ([`MAX_FRICTION`]) |
//! | joint limits | finite, `lower <= upper`, both within `[-4pi, 4pi]` rad ([`MAX_TURNS`] turns either way), or free |
//!
//! A URDF's links are folded into the moving links that carry them (masses added,
//! inertias moved to the common centre, origins composed): [`model`] checks the folded
//! numbers against the same ranges, so a model that leaves `describe` is inside them
//! whatever front end made it.

use crate::angle::Angle;
use crate::model::{Geometry, Limits, Model};

/// The largest length (m): D-H `a` and `d`, origins, centres of mass, each component.
pub const MAX_LENGTH: f64 = 1e3;
/// The smallest non-zero link mass (kg).
pub const MIN_MASS: f64 = 1e-6;
/// The largest link mass (kg).
pub const MAX_MASS: f64 = 1e6;
/// The largest inertia tensor entry, in absolute value (kg m²).
pub const MAX_INERTIA: f64 = 1e6;
/// The smallest length of the gravity vector (m/s²).
pub const MIN_GRAVITY: f64 = 1e-6;
/// The largest length of the gravity vector (m/s²).
pub const MAX_GRAVITY: f64 = 1e3;
/// The largest viscous friction coefficient (N m s/rad).
pub const MAX_FRICTION: f64 = 1e6;
/// How many turns either way a joint limit may reach: limits lie within `[-4π, 4π]` rad.
pub const MAX_TURNS: i64 = 2;

/// The quantities with a range of their own.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Quantity {
    /// A length or a component of a position (m).
    Length,
    /// A link's mass (kg).
    Mass,
    /// An entry of an inertia tensor (kg m²).
    Inertia,
    /// A joint's viscous friction (N m s/rad).
    Friction,
}

impl Quantity {
    /// The unit, as messages print it.
    pub fn unit(self) -> &'static str {
        match self {
            Quantity::Length => "m",
            Quantity::Mass => "kg",
            Quantity::Inertia => "kg m²",
            Quantity::Friction => "N m s/rad",
        }
    }

    /// The admissible range, as messages print it.
    pub fn range(self) -> &'static str {
        match self {
            Quantity::Length => "|x| <= 1e3 m",
            Quantity::Mass => "0, or 1e-6 kg <= m <= 1e6 kg",
            Quantity::Inertia => "|I| <= 1e6 kg m²",
            Quantity::Friction => "0 <= f <= 1e6 N m s/rad",
        }
    }

    /// Whether the finite `x` is admissible.
    pub fn admits(self, x: f64) -> bool {
        match self {
            Quantity::Length => x.abs() <= MAX_LENGTH,
            Quantity::Mass => x == 0.0 || (MIN_MASS..=MAX_MASS).contains(&x),
            Quantity::Inertia => x.abs() <= MAX_INERTIA,
            Quantity::Friction => (0.0..=MAX_FRICTION).contains(&x),
        }
    }

    /// `x` when admissible; otherwise the message: `label` (e.g. "`a`") with the value,
    /// the unit and the range.
    pub fn check(self, x: f64, label: &str) -> Result<f64, String> {
        if self.admits(x) {
            return Ok(x);
        }
        let (unit, range) = (self.unit(), self.range());
        Err(format!(
            "{label} = {} {unit} is outside the admissible range {range}",
            number(x)
        ))
    }
}

/// The length of `g`, computed without overflow or underflow.
pub fn norm(g: &[f64; 3]) -> f64 {
    let scale = g.iter().fold(0.0_f64, |m, x| m.max(x.abs()));
    if scale == 0.0 || !scale.is_finite() {
        return scale;
    }
    scale
        * g.iter()
            .map(|x| (x / scale) * (x / scale))
            .sum::<f64>()
            .sqrt()
}

/// `g` when its length is admissible; otherwise the message (`label` names it).
pub fn gravity(g: [f64; 3], label: &str) -> Result<[f64; 3], String> {
    let length = norm(&g);
    if (MIN_GRAVITY..=MAX_GRAVITY).contains(&length) {
        return Ok(g);
    }
    Err(format!(
        "{label} has length {} m/s², outside the admissible range 1e-6 m/s² <= |g| <= 1e3 m/s²",
        number(length)
    ))
}

/// Whether `angle` lies within `[-4π, 4π]`, decided exactly for an exact angle.
pub fn limit_admits(angle: Angle) -> bool {
    match angle {
        Angle::PiRational { num, den } => {
            i128::from(num).abs() <= 2 * i128::from(MAX_TURNS) * i128::from(den)
        }
        Angle::Radians(x) => x.abs() <= 2.0 * MAX_TURNS as f64 * core::f64::consts::PI,
    }
}

/// The message for a joint limit `angle` outside `[-4π, 4π]` (`label` names it).
pub fn limit_message(angle: Angle, label: &str) -> String {
    format!(
        "{label} = {angle} rad is outside the admissible range [-4pi, 4pi] rad (two turns \
         either way)"
    )
}

/// Where a model's number lies.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Site {
    /// The arm as a whole (its joint count, its gravity).
    Arm,
    /// Frame 0 in the base.
    Base,
    /// Link `i` (0-based) or its joint.
    Link(usize),
}

/// Every number of `model` outside its range (and a joint count outside 1 to
/// [`MAX_JOINTS`](super::MAX_JOINTS)), with where it is. Front ends refuse values where
/// they were written; this is what a URDF's folded masses, centres, inertias and composed
/// origins are checked with, and what a model from any source can be checked with.
pub fn model(model: &Model) -> Vec<(Site, String)> {
    let mut problems = Vec::new();
    if !(1..=super::MAX_JOINTS).contains(&model.dof()) {
        let message = format!(
            "{} joints, outside the admissible 1 to {}",
            model.dof(),
            super::MAX_JOINTS
        );
        problems.push((Site::Arm, message));
    }
    if let Err(message) = gravity(model.gravity_up, "gravity") {
        problems.push((Site::Arm, message));
    }
    let translation = |site: Site, t: &[f64; 3], what: &str, problems: &mut Vec<_>| {
        for (x, axis) in t.iter().zip(["x", "y", "z"]) {
            if let Err(message) =
                Quantity::Length.check(*x, &format!("the {axis} component of {what}"))
            {
                problems.push((site, message));
            }
        }
    };
    translation(
        Site::Base,
        &model.base.translation,
        "the first joint's origin in the base",
        &mut problems,
    );
    for (i, link) in model.links.iter().enumerate() {
        let site = Site::Link(i);
        if let Geometry::Transform(fixed) = &link.geometry {
            translation(
                site,
                &fixed.translation,
                "the origin of the next frame",
                &mut problems,
            );
        }
        translation(
            site,
            &link.com,
            "the centre of mass of the links it moves",
            &mut problems,
        );
        if let Err(message) = Quantity::Mass.check(link.mass, "the mass of the links it moves") {
            problems.push((site, message));
        }
        let entries = link.inertia.iter().flatten().flatten();
        if let Some(&worst) = entries.max_by(|a, b| a.abs().total_cmp(&b.abs())) {
            let label = "the largest inertia entry of the links it moves, about their centre,";
            if let Err(message) = Quantity::Inertia.check(worst, label) {
                problems.push((site, message));
            }
        }
        if let Limits::Range { lower, upper } = link.limits {
            for (angle, which) in [(lower, "lower"), (upper, "upper")] {
                if !limit_admits(angle) {
                    problems.push((site, limit_message(angle, &format!("the {which} limit"))));
                }
            }
        }
    }
    problems
}

/// A number as a message quotes it: `nan`, `inf` and `-inf` as TOML writes them, others
/// in Rust's shortest round-trip form (`-1.0`, `1e-7`).
pub fn number(x: f64) -> String {
    if x.is_nan() {
        "nan".to_owned()
    } else if x.is_infinite() {
        if x > 0.0 { "inf" } else { "-inf" }.to_owned()
    } else {
        format!("{x:?}")
    }
}
