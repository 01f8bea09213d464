//! `K_i` against one inertial parameter: the range finder of Sec. 5.1, as it is, run on
//! the arm with the parameter set to each value of a sweep — the shape of Table 5 as a
//! payload grows or a centre of mass moves.

use core::f64::consts::PI;

use super::{Inertial, Inertials, Stiff};
use crate::chain::JointLimits;
use crate::joint::Joint;
use crate::parameter::ParameterError;
use crate::ranges::{JointRange, RangeError, RangeOptions, joint_range, joint_ranges};
use crate::reference::Reference;

/// The most values one sweep evaluates.
pub const MAX_SWEEP_VALUES: usize = 1001;

/// Why a sweep or a design query did not run.
#[derive(Clone, Copy, Debug, PartialEq, thiserror::Error)]
pub enum InertialError {
    /// The range finder refused the arm or its options.
    #[error(transparent)]
    Range(#[from] RangeError),
    /// A parameter of the analysis, or a value of the inertial parameter, is out of range.
    #[error(transparent)]
    Parameter(#[from] ParameterError),
}

/// `K_i` of every joint at one value of the parameter.
#[derive(Clone, Debug, PartialEq)]
pub struct SweepPoint<const N: usize> {
    /// The parameter's value.
    pub value: f64,
    /// Every joint's `K_i`, base to hand.
    pub ranges: Vec<JointRange<N>>,
}

/// The values `start, start + step, …` up to `end` (inclusive, within half a step's
/// rounding): `start ≤ end` finite, `step` positive, at most [`MAX_SWEEP_VALUES`] values.
pub fn values(start: f64, end: f64, step: f64) -> Result<Vec<f64>, ParameterError> {
    ParameterError::check("sweep start", start, "finite", start.is_finite())?;
    ParameterError::check(
        "sweep end",
        end,
        "finite and not below the start",
        end.is_finite() && end >= start,
    )?;
    ParameterError::check(
        "sweep step",
        step,
        "positive and finite",
        step.is_finite() && step > 0.0,
    )?;
    let count = ((end - start) / step + 1e-9).floor() + 1.0;
    ParameterError::check(
        "sweep values",
        count,
        "at most 1001 values: a larger step or a shorter range",
        count <= MAX_SWEEP_VALUES as f64,
    )?;
    Ok((0..count as usize)
        .map(|k| (start + k as f64 * step).min(end))
        .collect())
}

/// `K_i` of every joint of `arm` with `parameter` set to each of `values` (at most
/// [`MAX_SWEEP_VALUES`]; each admissible for the parameter), with the range finder's
/// `options`. Everything is checked before the first range is searched.
pub fn sweep<const N: usize>(
    arm: &Inertials<N>,
    parameter: Inertial<N>,
    values: &[f64],
    options: &RangeOptions,
) -> Result<Vec<SweepPoint<N>>, InertialError> {
    options.check()?;
    ParameterError::count(
        "sweep values",
        values.len(),
        (1, MAX_SWEEP_VALUES),
        "1 to 1001 values",
    )?;
    let arms = values
        .iter()
        .map(|&value| Ok((value, arm.with(parameter, value)?)))
        .collect::<Result<Vec<_>, InertialError>>()?;
    for (_, changed) in &arms {
        changed.loaded().check().map_err(RangeError::from)?;
    }
    arms.into_iter()
        .map(|(value, changed)| {
            let reference = Reference::new("sweep", changed.loaded());
            Ok(SweepPoint {
                value,
                ranges: joint_ranges(&reference, options)?,
            })
        })
        .collect()
}

/// `K_i` of `joint` alone on `arm`, counting only configurations where its gravity
/// stiffness is at least `least` N·m/rad ([`Stiff`]; 0 counts every one).
pub fn range_of<const N: usize>(
    arm: &Inertials<N>,
    joint: Joint<N>,
    options: &RangeOptions,
    least: f64,
) -> Result<JointRange<N>, InertialError> {
    let reference = Reference::new("design", arm.loaded());
    let stiff = Stiff {
        arm: &reference,
        least,
    };
    Ok(joint_range(&stiff, joint, options)?)
}

/// The total length of `K_i` (rad): its segments' lengths summed; a full range is the
/// joint's travel (one turn for a free joint).
pub fn width<const N: usize>(range: &JointRange<N>) -> f64 {
    if range.full_range {
        return match range.limits {
            JointLimits::Free => 2.0 * PI,
            JointLimits::Range { lower, upper } => upper - lower,
        };
    }
    // `+ 0.0`: an empty sum is −0.
    range
        .segments
        .iter()
        .map(|s| s.upper - s.lower)
        .sum::<f64>()
        + 0.0
}
