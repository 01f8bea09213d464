//! The design query: the smallest change of one inertial parameter that makes a joint's
//! `K_i` non-empty or gives it a requested width. Sec. 6.2.3 calls the K-1207i's empty
//! `K_7` "a straightforward design issue" (joint 7's swing angle is identically zero
//! while the hand's centre of mass lies on its axis); this answers it with numbers.
//!
//! From the parameter's present value the change is doubled, in each direction, from
//! `DesignOptions::first` until the goal holds (or the change passes
//! `DesignOptions::max_change`, or the value leaves the admissible range), then the
//! threshold between the last change that failed and the first that held is bisected to
//! `DesignOptions::tolerance`. The answer is the smaller of the two directions, with
//! `K_i` at it and just below it, so a reader (and a test) can check both.

use super::sweep::{InertialError, range_of, width};
use super::{Inertial, Inertials};
use crate::joint::Joint;
use crate::parameter::ParameterError;
use crate::ranges::{JointRange, RangeOptions};

/// The most evaluations of `K_i` a bisection makes per direction.
const MAX_BISECTIONS: usize = 60;

/// What `K_i` must become.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Goal {
    /// Some value reachable: at least one segment, or the full range.
    NonEmpty,
    /// Segments of this total length (rad) at least, above 0 and at most 2π.
    Width(f64),
}

impl Goal {
    /// Whether `range` meets it.
    pub fn met<const N: usize>(self, range: &JointRange<N>) -> bool {
        match self {
            Goal::NonEmpty => range.full_range || !range.segments.is_empty(),
            Goal::Width(wanted) => width(range) >= wanted,
        }
    }
}

/// How the query searches.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DesignOptions {
    /// The range finder's options for every `K_i`.
    pub ranges: RangeOptions,
    /// The first change tried (kg or m), above 0.
    pub first: f64,
    /// The largest change tried (kg or m), at least `first`.
    pub max_change: f64,
    /// The bisection stops when the bracket is this fraction of the answer (1e-9 to 0.5).
    pub tolerance: f64,
    /// The least gravity stiffness (N·m/rad, 0 to 1e6) at which a configuration counts
    /// ([`super::Stiff`]): 0 is the paper's `K_i`, where any stiffness above Eq. 7's
    /// tolerance does.
    pub stiffness: f64,
}

impl Default for DesignOptions {
    fn default() -> Self {
        DesignOptions {
            ranges: RangeOptions::default(),
            first: 1e-4,
            max_change: 100.0,
            tolerance: 1e-3,
            stiffness: 0.0,
        }
    }
}

impl DesignOptions {
    /// `Ok` when every option is within its bounds.
    pub fn check(&self) -> Result<(), ParameterError> {
        self.ranges.check()?;
        ParameterError::within(
            "DesignOptions::first",
            self.first,
            (1e-12, 1e3),
            "from 1e-12 to 1e3",
        )?;
        ParameterError::within(
            "DesignOptions::max_change",
            self.max_change,
            (self.first, 2e6),
            "from DesignOptions::first to 2e6",
        )?;
        ParameterError::within(
            "DesignOptions::tolerance",
            self.tolerance,
            (1e-9, 0.5),
            "from 1e-9 to 0.5",
        )?;
        ParameterError::within(
            "DesignOptions::stiffness",
            self.stiffness,
            (0.0, 1e6),
            "from 0 to 1e6 N·m/rad",
        )?;
        Ok(())
    }
}

/// The answer: the parameter moved from `from` to `to` meets the goal, `below` (the
/// nearest value tried on the same side that does not) does not.
#[derive(Clone, Debug, PartialEq)]
pub struct Design<const N: usize> {
    /// The parameter.
    pub parameter: Inertial<N>,
    /// The joint.
    pub joint: Joint<N>,
    /// Its value now.
    pub from: f64,
    /// The value that meets the goal; `from` when it is met already.
    pub to: f64,
    /// `K_i` at `to`.
    pub at: JointRange<N>,
    /// The value just short of `to` (within the tolerance) that does not meet the goal;
    /// `None` when the goal is met already.
    pub below: Option<f64>,
    /// `K_i` at `below`.
    pub below_range: Option<JointRange<N>>,
    /// How many times `K_i` was evaluated.
    pub evaluations: usize,
}

impl<const N: usize> Design<N> {
    /// `to − from`.
    pub fn change(&self) -> f64 {
        self.to - self.from
    }
}

/// The smallest change of `parameter` that makes `joint`'s `K_i` on `arm` meet `goal`,
/// or `None` when no change up to `options.max_change` (within the admissible range) does.
pub fn design<const N: usize>(
    arm: &Inertials<N>,
    joint: Joint<N>,
    parameter: Inertial<N>,
    goal: Goal,
    options: &DesignOptions,
) -> Result<Option<Design<N>>, InertialError> {
    options.check()?;
    if let Goal::Width(wanted) = goal {
        ParameterError::within(
            "design width",
            wanted,
            (1e-9, 2.0 * core::f64::consts::PI),
            "above 0 and at most 2π rad",
        )?;
    }
    arm.loaded()
        .check()
        .map_err(crate::ranges::RangeError::from)?;
    let from = arm.get(parameter);
    let now = range_of(arm, joint, &options.ranges, options.stiffness)?;
    if goal.met(&now) {
        return Ok(Some(Design {
            parameter,
            joint,
            from,
            to: from,
            at: now,
            below: None,
            below_range: None,
            evaluations: 1,
        }));
    }
    let mut evaluations = 1;
    let mut best: Option<Design<N>> = None;
    for direction in [1.0, -1.0] {
        let found = search(
            arm,
            joint,
            parameter,
            goal,
            options,
            direction,
            &mut evaluations,
        )?;
        if let Some(found) = found
            && best
                .as_ref()
                .is_none_or(|b| found.change().abs() < b.change().abs())
        {
            best = Some(found);
        }
    }
    Ok(best.map(|b| Design { evaluations, ..b }))
}

/// `K_i` with the parameter at `value`, or `None` where the value is not admissible.
fn range_at<const N: usize>(
    arm: &Inertials<N>,
    joint: Joint<N>,
    parameter: Inertial<N>,
    value: f64,
    options: &DesignOptions,
    evaluations: &mut usize,
) -> Result<Option<JointRange<N>>, InertialError> {
    let Ok(changed) = arm.with(parameter, value) else {
        return Ok(None);
    };
    if changed.loaded().check().is_err() {
        return Ok(None);
    }
    *evaluations += 1;
    range_of(&changed, joint, &options.ranges, options.stiffness).map(Some)
}

/// The threshold in one direction: doubling, then bisection.
fn search<const N: usize>(
    arm: &Inertials<N>,
    joint: Joint<N>,
    parameter: Inertial<N>,
    goal: Goal,
    options: &DesignOptions,
    direction: f64,
    evaluations: &mut usize,
) -> Result<Option<Design<N>>, InertialError> {
    let from = arm.get(parameter);
    let at = |change: f64, evaluations: &mut usize| {
        range_at(
            arm,
            joint,
            parameter,
            from + direction * change,
            options,
            evaluations,
        )
    };
    let (mut low, mut low_range) = (0.0, None);
    let mut change = options.first;
    let (mut high, mut high_range) = loop {
        match at(change, evaluations)? {
            None => return Ok(None),
            Some(range) if goal.met(&range) => break (change, range),
            Some(range) => {
                (low, low_range) = (change, Some(range));
            }
        }
        if change >= options.max_change {
            return Ok(None);
        }
        change = (2.0 * change).min(options.max_change);
    };
    for _ in 0..MAX_BISECTIONS {
        if high - low <= options.tolerance * high {
            break;
        }
        let middle = 0.5 * (low + high);
        match at(middle, evaluations)? {
            Some(range) if goal.met(&range) => (high, high_range) = (middle, range),
            Some(range) => (low, low_range) = (middle, Some(range)),
            None => break,
        }
    }
    let below_range = match low_range {
        Some(range) => Some(range),
        None => at(low, evaluations)?,
    };
    Ok(Some(Design {
        parameter,
        joint,
        from,
        to: from + direction * high,
        at: high_range,
        below: Some(from + direction * low),
        below_range,
        evaluations: *evaluations,
    }))
}
