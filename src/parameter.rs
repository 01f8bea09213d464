//! [`ParameterError`]: an API parameter outside what it admits, named, with the value
//! given and the range it must be in.

use core::fmt;

/// An API parameter outside its admissible range: the options of an analysis, a
/// duration, a step, a tolerance. Counts are given as `f64` too (exact below 2⁵³).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ParameterError {
    /// The parameter, as the API spells it (`PlanOptions::swing_step`).
    pub name: &'static str,
    /// The value given.
    pub value: f64,
    /// What it must be, in words (`a finite number from 1e-9 to 3.14 rad`).
    pub admissible: &'static str,
}

impl ParameterError {
    /// `Ok(value)` when `admits` holds, else the error naming `name`.
    pub(crate) fn check(
        name: &'static str,
        value: f64,
        admissible: &'static str,
        admits: bool,
    ) -> Result<f64, ParameterError> {
        if admits {
            Ok(value)
        } else {
            Err(ParameterError {
                name,
                value,
                admissible,
            })
        }
    }

    /// `Ok(value)` when `lower ≤ value ≤ upper` (so never for NaN).
    pub(crate) fn within(
        name: &'static str,
        value: f64,
        (lower, upper): (f64, f64),
        admissible: &'static str,
    ) -> Result<f64, ParameterError> {
        Self::check(name, value, admissible, lower <= value && value <= upper)
    }

    /// `Ok(count)` when `lower ≤ count ≤ upper`.
    pub(crate) fn count(
        name: &'static str,
        count: usize,
        (lower, upper): (usize, usize),
        admissible: &'static str,
    ) -> Result<usize, ParameterError> {
        let admits = lower <= count && count <= upper;
        Self::check(name, count as f64, admissible, admits).map(|_| count)
    }
}

impl fmt::Display for ParameterError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let value = self.value;
        if libm::trunc(value) == value && value.abs() < 1e15 {
            write!(f, "{} = {value}", self.name)?;
        } else {
            write!(f, "{} = {value:e}", self.name)?;
        }
        write!(f, " is out of range: it must be {}", self.admissible)
    }
}

impl core::error::Error for ParameterError {}
