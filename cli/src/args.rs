//! The typed values of the command line, each parsed once by its clap `value_parser` and
//! bounded: joint values and lock values (the angle syntax), hand positions, weights,
//! durations, step counts, motor figures, names. A value out of its documented range is
//! refused by clap, which names the argument; exit status 2.

use swingarm_codegen::angle::Angle;
use swingarm_codegen::describe::Choice;
use swingarm_codegen::describe::snap::{MAX_SNAP, Snap};

/// The largest joint value accepted (rad): two turns either way, as joint limits.
pub const MAX_ANGLE: f64 = 4.0 * std::f64::consts::PI;
/// The largest hand coordinate accepted (m), as lengths in a description.
pub const MAX_DISTANCE: f64 = 1e3;
/// The smallest and largest joint-rate weight.
pub const WEIGHTS: (f64, f64) = (1e-6, 1e6);
/// The shortest and longest trajectory or simulation (s): a simulation's work grows with
/// its duration (4 ms RK4 steps).
pub const DURATIONS: (f64, f64) = (0.1, 600.0);
/// The most `--durations` values.
pub const MAX_RUNS: usize = 16;
/// The most time steps of a trace.
pub const MAX_STEPS: usize = 100_000;
/// The largest release offset (degrees): half a turn from the equilibrium.
pub const MAX_OFFSET_DEG: f64 = 180.0;
/// The largest motor inertia (kg·m²) and friction (N·m·s/rad), as in a description.
pub const MAX_MOTOR: f64 = 1e6;
/// The longest robot name a table records (characters).
pub const MAX_NAME: usize = 64;

/// Why one entry of a value is refused.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum EntryError {
    /// Not in the angle syntax (the compiler's message, with the forms it accepts).
    #[error("{0}")]
    NotAnAngle(String),
    /// An angle beyond two turns.
    #[error("{} rad is beyond two turns; give a joint value within ±4π (±{MAX_ANGLE:.4} rad)", shown(*.0))]
    BeyondTwoTurns(f64),
    /// A number outside its range.
    #[error("{} is outside {lower} to {upper} {unit}", shown(*.value))]
    Outside {
        /// The number.
        value: f64,
        /// The smallest accepted.
        lower: f64,
        /// The largest accepted.
        upper: f64,
        /// What it measures.
        unit: &'static str,
    },
    /// Not a finite number, or not a number at all.
    #[error("not a finite number; give {lower} to {upper} {unit}")]
    NotANumber {
        /// The smallest accepted.
        lower: f64,
        /// The largest accepted.
        upper: f64,
        /// What it measures.
        unit: &'static str,
    },
    /// The same value twice.
    #[error("repeats an earlier one")]
    Repeated,
}

/// A number as a person reads it: exponent notation when very large or very small.
fn shown(x: f64) -> String {
    if x != 0.0 && !(1e-3..1e6).contains(&x.abs()) {
        format!("{x:e}")
    } else {
        format!("{x}")
    }
}

/// A value the command line refuses; clap prints it after the argument's name.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum ValueError {
    /// One entry of a list is not a number or angle.
    #[error("value {position} (`{entry}`): {why}")]
    Entry {
        /// From 1.
        position: usize,
        /// As written.
        entry: String,
        /// Why.
        why: EntryError,
    },
    /// A list of the wrong length.
    #[error("{given} value(s) given: {expected}")]
    Count {
        /// How many were given.
        given: usize,
        /// What is expected.
        expected: &'static str,
    },
    /// A single value that is refused.
    #[error("{0}")]
    Single(EntryError),
    /// A value out of order or otherwise wrong as a whole.
    #[error("{0}")]
    Whole(String),
}

/// Joint values, base to hand (rad), each within ±[`MAX_ANGLE`].
#[derive(Clone, Debug, PartialEq)]
pub struct Angles(pub Vec<f64>);

/// A hand position (m), `x,y` (z = 0) or `x,y,z`, each within ±[`MAX_DISTANCE`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Point(pub [f64; 3]);

/// The diagonal of the joint-rate weight `W`, each in [`WEIGHTS`].
#[derive(Clone, Debug, PartialEq)]
pub struct Weights(pub Vec<f64>);

/// Trajectory durations (s), each in [`DURATIONS`], none repeated, at most [`MAX_RUNS`].
#[derive(Clone, Debug, PartialEq)]
pub struct Durations(pub Vec<f64>);

/// A range of lock values `LO,HI` (rad), `LO < HI`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LockRange {
    /// The lower end.
    pub lower: f64,
    /// The upper end.
    pub upper: f64,
}

/// Comma-separated entries, each read by `read`.
fn list<T>(text: &str, read: impl Fn(&str) -> Result<T, EntryError>) -> Result<Vec<T>, ValueError> {
    text.split(',')
        .enumerate()
        .map(|(k, entry)| {
            let entry = entry.trim();
            read(entry).map_err(|why| ValueError::Entry {
                position: k + 1,
                entry: entry.to_owned(),
                why,
            })
        })
        .collect()
}

/// One joint value in the angle syntax (`-2.1`, `3pi/4`, `-120deg`), within ±4π.
fn angle(entry: &str) -> Result<f64, EntryError> {
    let radians = Angle::parse(entry)
        .map_err(EntryError::NotAnAngle)?
        .radians();
    if radians.is_finite() && radians.abs() <= MAX_ANGLE {
        Ok(radians)
    } else {
        Err(EntryError::BeyondTwoTurns(radians))
    }
}

/// A plain finite number within `[lower, upper]`, `unit` naming what it measures.
fn bounded(entry: &str, (lower, upper): (f64, f64), unit: &'static str) -> Result<f64, EntryError> {
    match entry.parse::<f64>() {
        Ok(value) if value.is_finite() && (lower..=upper).contains(&value) => Ok(value),
        Ok(value) if value.is_finite() => Err(EntryError::Outside {
            value,
            lower,
            upper,
            unit,
        }),
        _ => Err(EntryError::NotANumber { lower, upper, unit }),
    }
}

/// `--q`, `--start`: joint values in the angle syntax.
pub fn angles(text: &str) -> Result<Angles, ValueError> {
    list(text, angle).map(Angles)
}

/// `--lock`, `--value`: one joint value in the angle syntax.
pub fn one_angle(text: &str) -> Result<f64, ValueError> {
    match angles(text)?.0.as_slice() {
        [value] => Ok(*value),
        values => Err(ValueError::Count {
            given: values.len(),
            expected: "give one angle",
        }),
    }
}

/// `--lock-range`: `LO,HI` in the angle syntax, the lower end below the upper.
pub fn lock_range(text: &str) -> Result<LockRange, ValueError> {
    match angles(text)?.0.as_slice() {
        &[lower, upper] if lower < upper => Ok(LockRange { lower, upper }),
        [_, _] => Err(ValueError::Whole(
            "the lower end must be below the upper (use --lock for one value)".into(),
        )),
        values => Err(ValueError::Count {
            given: values.len(),
            expected: "give two angles, LO,HI",
        }),
    }
}

/// `--target`, `--to`: `x,y` or `x,y,z` in metres.
pub fn point(text: &str) -> Result<Point, ValueError> {
    let bound = (-MAX_DISTANCE, MAX_DISTANCE);
    match list(text, |entry| bounded(entry, bound, "m"))?.as_slice() {
        &[x, y] => Ok(Point([x, y, 0.0])),
        &[x, y, z] => Ok(Point([x, y, z])),
        values => Err(ValueError::Count {
            given: values.len(),
            expected: "give x,y or x,y,z in metres",
        }),
    }
}

/// `--weights`: positive numbers in [`WEIGHTS`].
pub fn weights(text: &str) -> Result<Weights, ValueError> {
    list(text, |entry| bounded(entry, WEIGHTS, "(a positive weight)")).map(Weights)
}

/// `--duration`: seconds in [`DURATIONS`].
pub fn duration(text: &str) -> Result<f64, ValueError> {
    bounded(text.trim(), DURATIONS, "s").map_err(ValueError::Single)
}

/// `--durations`: seconds in [`DURATIONS`], none repeated, at most [`MAX_RUNS`].
pub fn durations(text: &str) -> Result<Durations, ValueError> {
    let values = list(text, |entry| bounded(entry, DURATIONS, "s"))?;
    if values.len() > MAX_RUNS {
        return Err(ValueError::Count {
            given: values.len(),
            expected: "give at most 16 durations",
        });
    }
    for (k, t) in values.iter().enumerate() {
        if values[..k].contains(t) {
            return Err(ValueError::Entry {
                position: k + 1,
                entry: t.to_string(),
                why: EntryError::Repeated,
            });
        }
    }
    Ok(Durations(values))
}

/// `--steps`: a whole number from 1 to [`MAX_STEPS`].
pub fn steps(text: &str) -> Result<usize, ValueError> {
    match text.trim().parse::<usize>() {
        Ok(n) if (1..=MAX_STEPS).contains(&n) => Ok(n),
        _ => Err(ValueError::Whole(format!(
            "give a whole number of steps from 1 to {MAX_STEPS}"
        ))),
    }
}

/// `--offset-deg`: degrees within ±[`MAX_OFFSET_DEG`].
pub fn offset_deg(text: &str) -> Result<f64, ValueError> {
    let bound = (-MAX_OFFSET_DEG, MAX_OFFSET_DEG);
    bounded(text.trim(), bound, "degrees").map_err(ValueError::Single)
}

/// `--motor-inertia`, `--motor-friction`: from 0 to [`MAX_MOTOR`].
pub fn motor(text: &str) -> Result<f64, ValueError> {
    bounded(text.trim(), (0.0, MAX_MOTOR), "(SI units)").map_err(ValueError::Single)
}

/// `--robot-name`: one word of at most [`MAX_NAME`] characters, without spaces or control
/// characters, as a table file records it.
pub fn robot_name(text: &str) -> Result<String, ValueError> {
    let plain = |c: char| !c.is_whitespace() && !c.is_control();
    if !text.is_empty() && text.chars().count() <= MAX_NAME && text.chars().all(plain) {
        Ok(text.to_owned())
    } else {
        Err(ValueError::Whole(format!(
            "give one word of 1 to {MAX_NAME} characters, without spaces, as the table file records it"
        )))
    }
}

/// The longest link name `--base` and `--tip` accept (characters).
pub const MAX_LINK_NAME: usize = 256;

/// How the chain of a description is chosen and read, shared by every command that
/// takes a description: each given flag overrides what a TOML pointer says.
#[derive(Clone, Debug, Default, PartialEq, clap::Args)]
pub struct DescriptionArgs {
    /// The URDF link the chain starts at (overrides a pointer's `base`; default: the
    /// tree's root). `swingarm inspect FILE.urdf` lists the links.
    #[arg(long, value_name = "LINK", value_parser = link_name)]
    pub base: Option<String>,
    /// The URDF link the chain ends at (overrides a pointer's `tip`; default: the single
    /// leaf below the base).
    #[arg(long, value_name = "LINK", value_parser = link_name)]
    pub tip: Option<String>,
    /// Read a URDF's angles within TOL rad of a multiple of π/2 as exact, and its joint
    /// axes within TOL of a coordinate axis as that axis (overrides a pointer's `snap`);
    /// 0 < TOL <= 0.01, e.g. 1e-4 for numbers written to four decimals.
    #[arg(long, value_name = "TOL", allow_hyphen_values = true, value_parser = snap)]
    pub snap: Option<Snap>,
}

impl DescriptionArgs {
    /// The compiler's choice these flags make.
    pub fn choice(&self) -> Choice {
        Choice {
            base: self.base.clone(),
            tip: self.tip.clone(),
            snap: self.snap,
        }
    }
}

/// `--base`, `--tip`: a link name, non-empty, at most [`MAX_LINK_NAME`] characters.
pub fn link_name(text: &str) -> Result<String, ValueError> {
    if !text.is_empty() && text.chars().count() <= MAX_LINK_NAME && !text.contains(char::is_control)
    {
        Ok(text.to_owned())
    } else {
        Err(ValueError::Whole(format!(
            "give a URDF link's name: 1 to {MAX_LINK_NAME} characters, no control characters"
        )))
    }
}

/// `--snap`: a tolerance (rad) above 0 and at most the compiler's `MAX_SNAP`.
pub fn snap(text: &str) -> Result<Snap, ValueError> {
    let value: f64 = text.trim().parse().map_err(|_| {
        ValueError::Single(EntryError::NotANumber {
            lower: 0.0,
            upper: MAX_SNAP,
            unit: "rad",
        })
    })?;
    Snap::new(value).map_err(ValueError::Whole)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn description_flags_are_bounded() {
        assert_eq!(snap("1e-4").map(Snap::tolerance), Ok(1e-4));
        for bad in ["0", "-1e-4", "0.5", "nan", "x"] {
            assert!(snap(bad).is_err(), "{bad}");
        }
        assert!(link_name("").is_err() && link_name("a\nb").is_err());
        assert_eq!(link_name("tool0"), Ok("tool0".to_owned()));
    }

    #[test]
    fn values_are_bounded_and_named() {
        assert_eq!(
            angles("3pi/4, -pi/2,0"),
            Ok(Angles(vec![
                3.0 * std::f64::consts::FRAC_PI_4,
                -std::f64::consts::FRAC_PI_2,
                0.0
            ]))
        );
        for bad in ["0,zero", "0,", "0,inf", "0,1e300", "0,nan", "0,13"] {
            let error = angles(bad).map_err(|e| e.to_string());
            assert!(
                error.as_ref().is_err_and(|m| m.starts_with("value 2 (`")),
                "{bad}: {error:?}"
            );
        }
        assert!(point("1e300,0").is_err() && point("1,2,3,4").is_err());
        assert_eq!(point("-2.5,0"), Ok(Point([-2.5, 0.0, 0.0])));
        assert!(weights("9,1e300,1").is_err() && weights("9,0,1").is_err());
        for bad in ["5e-324", "0", "-8", "1e5", "NaN", "inf"] {
            assert!(duration(bad).is_err(), "{bad}");
        }
        assert!(durations("4,4").is_err() && durations("1e5").is_err());
        let error = duration("5e-324").map_err(|e| e.to_string());
        assert_eq!(error, Err("5e-324 is outside 0.1 to 600 s".to_owned()));
        assert!(durations(&vec!["1"; 17].join(",")).is_err());
        assert!(steps("0").is_err() && steps("100001").is_err() && steps("200") == Ok(200));
        assert!(lock_range("-0.6,-2.5").is_err() && lock_range("-2.5").is_err());
        assert!(robot_name("two words").is_err() && robot_name("a\u{7}").is_err());
        assert!(offset_deg("1e300").is_err() && motor("-1").is_err());
    }
}
