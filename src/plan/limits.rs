//! Limit-aware rates for steps 1 and 2: the paper's Eq. 29 (locked) or Eq. 32
//! (free-swinging) stays the primary task, a joint-limit-avoidance motion moves in its
//! null space, and a joint that would still come too near a limit is saturated there
//! while the other joints take up the task (the saturation-in-the-null-space scheme,
//! SNS).
//!
//! Either equation prescribes one number, the change of `ⁱ∇θ̂_iᵀ ⁱq` per sample, to
//! the `n − 1` healthy joints, so every healthy motion with `ⁱ∇θ̂_iᵀ ⁱq̇ = 0` is
//! self-motion the task leaves free (five dimensions on the K-1207i; neither equation
//! holds the hand). The paper chooses the least-`W` rates and knows no limits; here:
//!
//! Each joint's limits are first drawn in by [`MARGIN`] rad (at most a tenth of its
//! range); "limit" below means these.
//!
//! - **Avoidance** (gradient projection): inside a band of [`BAND`] rad (at most a
//!   quarter of the joint's range) next to a limit, a joint is pushed back by up to one
//!   step (`push` rad, at the limit), linearly in how far it is into the band: the
//!   negative gradient of `Σ_k ½ push β_k ((β_k − d_k)/β_k)²` over the band widths `β_k`
//!   and distances `d_k` to the nearer limit, taken in `W`'s metric and projected onto
//!   the null space of the task, so it does not change the task's rate. It is exactly
//!   zero when every joint is farther than its band from both limits, or has none (the
//!   planar arm of Fig. 5, whose joints are free, moves exactly as Eq. 29 and Eq. 32
//!   move it).
//! - **Saturation**: when the rates would still carry a healthy joint past a limit, the
//!   one that crosses it by most is stopped on it, its rate fixed, and the task is solved
//!   again by the others (the least `q̇ᵀ W q̇` with the fixed rates in it, so a weight
//!   coupling the joints, Eq. 27's, is honoured); repeated until nothing crosses. When no
//!   joint that can change the task is left, Eq. 29 or 32 has no solution
//!   ([`FailureError::ZeroReducedGradient`]). A joint that starts nearer a limit than
//!   the margin is never moved nearer; every configuration of a step is within the
//!   chain's limits when its start is.
//!
//! Eq. 29's and Eq. 32's rates have one form, `W⁻¹ g / (gᵀ W⁻¹ g)` times the rate, with
//! `ⁱW` or `ⁱŴ` (Eq. 27) for `W`, so one function ([`rates_for_swing_rate`]) computes
//! either.

use nalgebra::SVector;

use crate::chain::JointLimits;
use crate::failure::{FailureError, Weight, rates_for_swing_rate};
use crate::joint::Joint;
use crate::swing::Gradient;
use crate::traits::Config;

/// The widest band next to a limit in which a joint is pushed away from it (rad).
pub(super) const BAND: f64 = 0.25;

/// How far inside a limit a joint is saturated (rad; at most a tenth of the range): a
/// joint the task drives toward a limit faster than the avoidance pushes it back stops
/// this far short of it.
pub(super) const MARGIN: f64 = 0.05;

/// The healthy joints' limits and the bands next to them.
pub(super) struct Limits<const N: usize> {
    /// `(lower, upper, band)` of each joint with limits, the limits drawn in by the
    /// margin; `None` for a free one.
    ranges: [Option<(f64, f64, f64)>; N],
}

impl<const N: usize> Limits<N> {
    /// The limits of `limits` drawn in by [`MARGIN`] (or a tenth of the range), each
    /// band [`BAND`] wide (or a quarter of what is left).
    pub(super) fn new(limits: &[JointLimits; N]) -> Self {
        Limits {
            ranges: limits.map(|limit| match limit {
                JointLimits::Free => None,
                JointLimits::Range { lower, upper } => {
                    let margin = MARGIN.min(0.1 * (upper - lower));
                    let (lower, upper) = (lower + margin, upper - margin);
                    Some((lower, upper, BAND.min(0.25 * (upper - lower))))
                }
            }),
        }
    }

    /// The avoidance force at `q`: per joint, `push` times how far it is into the band
    /// next to its lower limit (positive) or upper limit (negative), from 0 at the band's
    /// edge to 1 on the limit; zero outside the bands.
    pub(super) fn avoidance(&self, q: &Config<N>, push: f64) -> Gradient<N> {
        let depth = |distance: f64, band: f64| ((band - distance) / band).clamp(0.0, 1.0);
        Gradient::<N>::from_fn(|k, _| match self.ranges[k] {
            Some((lower, upper, band)) if band > 0.0 => {
                push * (depth(q[k] - lower, band) - depth(upper - q[k], band))
            }
            _ => 0.0,
        })
    }

    /// The limit joint `k` reaches when it moves from `from` by `rate`, if it crosses
    /// one; a joint already outside its limits is not moved farther out.
    fn crossed(&self, k: usize, from: f64, rate: f64) -> Option<f64> {
        let (lower, upper, _) = self.ranges[k]?;
        let to = from + rate;
        if to > upper && rate > 0.0 {
            Some(upper.max(from))
        } else if to < lower && rate < 0.0 {
            Some(lower.min(from))
        } else {
            None
        }
    }
}

/// One sample of step 1 or 2: the configuration after the healthy joints of `q` change
/// `ⁱ∇θ̂_iᵀ ⁱq` by `change` with the least `q̇ᵀ W q̇` (`weight` and `gradient` the
/// reduced `ⁱW` or `ⁱŴ` and `ⁱ∇θ̂_i`), the avoidance of at most `push` rad in the task's
/// null space, and joints that would cross a limit saturated on it (see the module).
pub(super) fn limited_step<const N: usize>(
    q: &Config<N>,
    weight: &Weight<N>,
    gradient: &Gradient<N>,
    change: f64,
    failed: Joint<N>,
    limits: &Limits<N>,
    push: f64,
) -> Result<Config<N>, FailureError> {
    let mut saturated = [false; N];
    saturated[failed.index()] = true;
    let mut stopped: [Option<f64>; N] = [None; N];
    let mut fixed = Config::<N>::zeros();
    let avoidance = limits.avoidance(q, push);
    loop {
        let rates = fixed + free_rates(weight, gradient, change, &saturated, &fixed, &avoidance)?;
        let crossing = (0..N)
            .filter(|&k| !saturated[k])
            .filter_map(|k| Some((k, limits.crossed(k, q[k], rates[k])?)))
            .max_by(|a, b| {
                (q[a.0] + rates[a.0] - a.1)
                    .abs()
                    .total_cmp(&(q[b.0] + rates[b.0] - b.1).abs())
            });
        let Some((k, limit)) = crossing else {
            let mut next = q + rates;
            for (k, limit) in stopped.iter().enumerate() {
                if let Some(limit) = *limit {
                    next[k] = limit; // on the limit exactly, never a rounding past it
                }
            }
            return Ok(next);
        };
        saturated[k] = true;
        fixed[k] = limit - q[k];
        stopped[k] = Some(limit);
    }
}

/// The rates of the joints not `saturated`: the least `q̇ᵀ W q̇` over them, with the
/// saturated joints' rates `fixed` in it, changing `gᵀ q` by `change` in all, plus
/// `W⁻¹ avoidance` projected onto the task's null space. With nothing saturated but the
/// failed joint and no avoidance, exactly Eq. 29's (or Eq. 32's) rates.
fn free_rates<const N: usize>(
    weight: &Weight<N>,
    gradient: &Gradient<N>,
    change: f64,
    saturated: &[bool; N],
    fixed: &Config<N>,
    avoidance: &Gradient<N>,
) -> Result<Config<N>, FailureError> {
    let keep = |v: &SVector<f64, N>| {
        SVector::<f64, N>::from_fn(|k, _| if saturated[k] { 0.0 } else { v[k] })
    };
    let mut w = *weight;
    for (k, _) in saturated.iter().enumerate().filter(|(_, s)| **s) {
        w.row_mut(k).fill(0.0);
        w.column_mut(k).fill(0.0);
        w[(k, k)] = 1.0;
    }
    let g = keep(gradient);
    let task = change - gradient.dot(fixed);
    let primary = rates_for_swing_rate(&w, &g, task)?;
    // The saturated joints' share of q̇ᵀ W q̇ (the cross terms W_FS r_S) and the avoidance
    // force, both acting on the free joints through W_FF⁻¹.
    let force = keep(&(avoidance - weight * fixed));
    if force.iter().all(|&f| f == 0.0) {
        return Ok(primary);
    }
    let Some(cholesky) = w.cholesky() else {
        return Err(FailureError::IndefiniteWeight);
    };
    let motion = cholesky.solve(&force);
    let unit = rates_for_swing_rate(&w, &g, 1.0)?;
    Ok(primary + motion - unit * g.dot(&motion))
}

#[cfg(test)]
#[allow(
    clippy::indexing_slicing,
    clippy::panic,
    reason = "a test indexes its fixed inputs and fails by panicking"
)]
mod tests {
    use nalgebra::{Matrix3, Vector3};

    use super::{Limits, MARGIN, limited_step};
    use crate::chain::JointLimits;
    use crate::failure::rates_for_swing_rate;
    use crate::joint::Joint;

    /// Joint 1 failed (its entries of the reduced gradient and weight are the identity's);
    /// joints 2 and 3 healthy, with a weight that couples them.
    fn problem() -> (Matrix3<f64>, Vector3<f64>, Joint<3>) {
        let weight = Matrix3::new(1.0, 0.0, 0.0, 0.0, 4.0, 1.0, 0.0, 1.0, 2.0);
        let gradient = Vector3::new(0.0, 0.8, -0.6);
        let joint = Joint::new(1).unwrap_or_else(|| panic!("joint 1 of 3"));
        (weight, gradient, joint)
    }

    fn limits(lower: f64, upper: f64) -> Limits<3> {
        let range = JointLimits::Range { lower, upper };
        Limits::new(&[JointLimits::Free, range, range])
    }

    #[test]
    fn far_from_every_limit_the_rates_are_eq_29s_exactly() {
        let (weight, gradient, joint) = problem();
        let q = Vector3::new(0.3, 0.1, -0.2);
        let eq_29 =
            q + rates_for_swing_rate(&weight, &gradient, 0.02).unwrap_or_else(|e| panic!("{e}"));
        for limits in [limits(-2.0, 2.0), Limits::new(&[JointLimits::Free; 3])] {
            let next = limited_step(&q, &weight, &gradient, 0.02, joint, &limits, 0.02)
                .unwrap_or_else(|e| panic!("{e}"));
            assert_eq!(next, eq_29, "bit for bit");
        }
    }

    #[test]
    fn near_a_limit_the_avoidance_keeps_the_task_rate() {
        let (weight, gradient, joint) = problem();
        // Joint 2 inside the band below its upper limit 0.5 (less the margin).
        let q = Vector3::new(0.3, 0.35, -0.2);
        let next = limited_step(
            &q,
            &weight,
            &gradient,
            0.002,
            joint,
            &limits(-2.0, 0.5),
            0.02,
        )
        .unwrap_or_else(|e| panic!("{e}"));
        let eq_29 =
            q + rates_for_swing_rate(&weight, &gradient, 0.002).unwrap_or_else(|e| panic!("{e}"));
        assert!(next[1] < eq_29[1], "pushed away from the upper limit");
        assert!(
            (gradient.dot(&(next - q)) - 0.002).abs() < 1e-15,
            "Eq. 29's rate kept"
        );
        assert_eq!(next[0], q[0], "the failed joint stays locked");
    }

    #[test]
    fn a_joint_the_task_drives_past_a_limit_stops_short_of_it() {
        let (weight, gradient, joint) = problem();
        let upper = 0.5;
        let q = Vector3::new(0.3, upper - MARGIN - 0.01, -0.2);
        let limits = limits(-2.0, upper);
        let next = limited_step(&q, &weight, &gradient, 0.2, joint, &limits, 0.02)
            .unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(next[1], upper - MARGIN, "saturated on the drawn-in limit");
        assert!(
            (gradient.dot(&(next - q)) - 0.2).abs() < 1e-12,
            "joint 3 takes up the task"
        );
        // With every healthy joint saturated nothing can change the swing angle.
        let q = Vector3::new(0.3, upper - MARGIN, -2.0 + MARGIN);
        let stuck = limited_step(&q, &weight, &gradient, 0.2, joint, &limits, 0.02);
        assert!(stuck.is_err(), "{stuck:?}");
    }
}
