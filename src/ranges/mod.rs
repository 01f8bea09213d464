//! Post-failure joint ranges (Sec. 5.1): `K_i`, the values joint `i` can hold with
//! `θ̂_i = 0` while every healthy joint stays within its limits, as segments with a
//! witness configuration at each end (like Eqs. 53–54).
//!
//! Since `∂θ̂_i/∂q_i = −1` (Sec. 3.2), a free-swinging joint `i` settles at
//! `φ(ⁱq) = θ̂_i|_{q_i=0}` (modulo 2π), a function of the healthy joints alone. So `K_i`
//! is the image of the healthy joints' limit box under `φ` — an arc of the circle,
//! connected because the box is — intersected with joint `i`'s own limits (which may
//! span more than 2π, giving several segments). The arc is found by sampling the box
//! and locating the largest gap of the sampled angles, then refined by projected
//! Newton/gradient ascent (and descent) of `φ` measured from the gap, started from the
//! best samples: its ends are where the conditions of Eqs. 34–42 hold, and the
//! second-order test (a non-indefinite reduced Hessian at an interior end) is what the
//! ascent converges to. Joints whose swing angle is undefined everywhere (Eq. 7, joint 7
//! of the K-1207i) have an empty `K_i`.

mod arcs;
mod search;

use core::f64::consts::PI;

use crate::admissible::{MAX_RANGE_SAMPLES, MAX_RANGE_STARTS, MAX_TRAVEL};
use crate::chain::{ChainError, JointLimits};
use crate::joint::Joint;
use crate::parameter::ParameterError;
use crate::sample::Sampler;
use crate::traits::{Config, SwingAngles};
use arcs::{Arc, arcs, copies, merge, normalised, on_circle};
use search::{Search, turn};

/// How thoroughly to search.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RangeOptions {
    /// Random configurations sampled in the healthy joints' box: 16 to 2²⁰
    /// ([`MAX_RANGE_SAMPLES`]).
    pub samples: usize,
    /// Optimisation starts at each end of the arc: 1 to 256 ([`MAX_RANGE_STARTS`]).
    pub starts: usize,
    /// Seed of the sampler (the search is deterministic).
    pub seed: u64,
}

impl Default for RangeOptions {
    fn default() -> Self {
        RangeOptions {
            samples: 4096,
            starts: 8,
            seed: 0x5a17_a2e5,
        }
    }
}

impl RangeOptions {
    /// `Ok` when the sample and start counts are within their bounds.
    pub fn check(&self) -> Result<(), ParameterError> {
        ParameterError::count(
            "RangeOptions::samples",
            self.samples,
            (16, MAX_RANGE_SAMPLES),
            "from 16 to 2^20",
        )?;
        ParameterError::count(
            "RangeOptions::starts",
            self.starts,
            (1, MAX_RANGE_STARTS),
            "from 1 to 256",
        )?;
        Ok(())
    }
}

/// Why no range was computed.
#[derive(Clone, Copy, Debug, PartialEq, thiserror::Error)]
pub enum RangeError {
    /// The chain is outside the admissible ranges.
    #[error(transparent)]
    Chain(#[from] ChainError),
    /// An option is out of range.
    #[error(transparent)]
    Parameter(#[from] ParameterError),
}

/// One segment of `K_i`, with configurations that attain its ends (`θ̂_i = 0`, healthy
/// joints within limits).
#[derive(Clone, Debug, PartialEq)]
pub struct RangeSegment<const N: usize> {
    /// Lower end (rad).
    pub lower: f64,
    /// Upper end (rad).
    pub upper: f64,
    /// A configuration with `q_i = lower` and `θ̂_i = 0`, when one was found.
    pub lower_witness: Option<Config<N>>,
    /// A configuration with `q_i = upper` and `θ̂_i = 0`, when one was found.
    pub upper_witness: Option<Config<N>>,
}

/// `K_i` of one joint.
#[derive(Clone, Debug, PartialEq)]
pub struct JointRange<const N: usize> {
    /// The joint.
    pub joint: Joint<N>,
    /// Its limits before the failure.
    pub limits: JointLimits,
    /// Whether every value within the limits stays achievable.
    pub full_range: bool,
    /// The segments of `K_i`, ascending; empty when the joint cannot be controlled by
    /// gravity at all.
    pub segments: Vec<RangeSegment<N>>,
}

/// The sampled settle angles of the box, sorted, each with its configuration; samples
/// where the swing angle is not usable are left out.
fn sample<A: SwingAngles<N>, const N: usize>(
    search: &Search<'_, A, N>,
    options: &RangeOptions,
) -> Vec<(f64, Config<N>)> {
    let seed = options.seed ^ (search.joint.index() as u64).wrapping_mul(0x1000_0001);
    let mut sampler = Sampler::new(seed);
    let drawn: Vec<Config<N>> = (0..options.samples)
        .map(|_| {
            Config::<N>::from_fn(|k, _| {
                let b = search.bounds[k];
                sampler.between(b.lower, b.upper)
            })
        })
        .collect();
    let phis = search.phis(&drawn);
    let mut samples: Vec<(f64, Config<N>)> = (drawn.into_iter().zip(phis))
        .filter_map(|(q, phi)| phi.map(|phi| (turn(phi), q)))
        .collect();
    samples.sort_by(|a, b| a.0.total_cmp(&b.0));
    samples
}

/// `K_i` when `φ` covers the whole circle: the limits (a free joint: one turn, no ends).
fn whole_circle<A: SwingAngles<N>, const N: usize>(
    search: &Search<'_, A, N>,
    samples: &[(f64, Config<N>)],
    own: JointLimits,
) -> Vec<RangeSegment<N>> {
    match own {
        JointLimits::Free => vec![RangeSegment {
            lower: -PI,
            upper: PI,
            lower_witness: None,
            upper_witness: None,
        }],
        JointLimits::Range { lower, upper } => {
            let near = &samples[0].1;
            vec![RangeSegment {
                lower,
                upper,
                lower_witness: search.witness(lower, near, samples),
                upper_witness: search.witness(upper, near, samples),
            }]
        }
    }
}

/// `K_i` from the arcs `φ` covers: every copy that meets the limits, merged.
fn on_limits<A: SwingAngles<N>, const N: usize>(
    search: &Search<'_, A, N>,
    samples: &[(f64, Config<N>)],
    arcs: &[Arc<N>],
    own: JointLimits,
) -> (Vec<RangeSegment<N>>, bool) {
    let (lo, hi, free) = match own {
        JointLimits::Free => (-PI, PI, true),
        JointLimits::Range { lower, upper } => (lower, upper, false),
    };
    let pieces = arcs
        .iter()
        .flat_map(|arc| copies(search, samples, arc, (lo, hi, free)))
        .collect();
    if free {
        return match on_circle(pieces) {
            Some(segments) => (segments, false),
            None => (whole_circle(search, samples, own), true),
        };
    }
    let segments = merge(pieces);
    let full = !free && segments.len() == 1 && segments[0].lower == lo && segments[0].upper == hi;
    (segments, full)
}

/// `K_i` of `joint`, after checking the chain and the options.
///
/// Bounded work: `options.samples` evaluations of `θ̂_i`, then at most eight gaps, each
/// refined by `2 · options.starts` climbs of at most 400 iterations, and at most 112
/// witnesses of at most 17 Newton solves of 100 iterations each (the limits span at most
/// eight turns).
pub fn joint_range<A: SwingAngles<N>, const N: usize>(
    arm: &A,
    joint: Joint<N>,
    options: &RangeOptions,
) -> Result<JointRange<N>, RangeError> {
    arm.chain().check()?;
    options.check()?;
    let search = Search::new(arm, joint);
    let own = *joint.of(&arm.chain().limits());
    let samples = sample(&search, options);
    let (segments, full_range) = if samples.is_empty() {
        (Vec::new(), false)
    } else {
        match arcs(&search, &samples, options.starts) {
            None => (whole_circle(&search, &samples, own), true),
            Some(arcs) => on_limits(&search, &samples, &arcs, own),
        }
    };
    let free: [bool; N] =
        core::array::from_fn(|k| arm.chain().links[k].limits == JointLimits::Free);
    let segments = (segments.into_iter())
        .map(|segment| RangeSegment {
            lower_witness: segment.lower_witness.map(|q| normalised(&q, &free)),
            upper_witness: segment.upper_witness.map(|q| normalised(&q, &free)),
            ..segment
        })
        .collect();
    Ok(JointRange {
        joint,
        limits: own,
        full_range,
        segments,
    })
}

/// A configuration near `near` (within the healthy joints' limits) where joint `joint`
/// sits at `value` with zero swing angle, by damped Newton on the healthy joints (at most
/// 100 iterations); the global approach of Sec. 5.2 starts local methods from such
/// configurations. `Ok(None)` when Newton finds none; an error for a chain outside the
/// admissible ranges, or a `value` or `near` not finite within ±4π rad.
pub fn configuration_for<A: SwingAngles<N>, const N: usize>(
    arm: &A,
    joint: Joint<N>,
    value: f64,
    near: &Config<N>,
) -> Result<Option<Config<N>>, RangeError> {
    arm.chain().check()?;
    let travel = (-MAX_TRAVEL, MAX_TRAVEL);
    let admissible = "finite, within [-4pi, 4pi] rad";
    ParameterError::within("configuration_for value", value, travel, admissible)?;
    for &x in near.iter() {
        ParameterError::within("configuration_for near", x, travel, admissible)?;
    }
    Ok(settle_at(arm, joint, value, near))
}

/// [`configuration_for`] on a chain already checked.
pub(crate) fn settle_at<A: SwingAngles<N>, const N: usize>(
    arm: &A,
    joint: Joint<N>,
    value: f64,
    near: &Config<N>,
) -> Option<Config<N>> {
    if !value.is_finite() || !near.iter().all(|x| x.is_finite()) {
        return None;
    }
    Search::new(arm, joint).solve_for(near, value)
}

/// `K_i` of every joint, base to hand.
pub fn joint_ranges<A: SwingAngles<N>, const N: usize>(
    arm: &A,
    options: &RangeOptions,
) -> Result<Vec<JointRange<N>>, RangeError> {
    Joint::<N>::all()
        .map(|joint| joint_range(arm, joint, options))
        .collect()
}
