//! The witness search: a configuration that puts the hand exactly on a point with the
//! failed joint locked, within a range of lock values, or settled free-swinging, every
//! joint within its limits. Damped Gauss–Newton on the hand position, projected onto the
//! limits after each step. A solution is checked, never assumed: it is returned only when
//! the hand is within [`WITNESS_TOLERANCE`] of the point.

use core::f64::consts::{PI, TAU};

use nalgebra::{Matrix3, SMatrix, Vector3};

use super::hand::Hand;
use crate::chain::JointLimits;
use crate::joint::Joint;
use crate::swing::Swing;
use crate::traits::{Config, Kinematics, SwingAngles};

/// How close a witness puts the hand to its point (m).
pub const WITNESS_TOLERANCE: f64 = 1e-9;

/// Gauss–Newton steps per search.
const MAX_STEPS: usize = 40;

/// A search gives up when its distance has shrunk by less than the factor
/// [`STALL_RATIO`] over this many steps. Of the searches that fail, most end at a local
/// minimum of the distance off the target, where 40 steps bring no progress; the rule
/// ends them after a few. It drops also the rare search that would still have
/// converged (slowly, or after a plateau), so it only removes voxels: each region stays
/// an under-estimate.
const STALL_STEPS: usize = 6;

/// The least a search must shrink its distance by over [`STALL_STEPS`] steps to go on.
const STALL_RATIO: f64 = 0.95;

/// Steps of a search for the nearest point.
const CLOSEST_STEPS: usize = 200;

/// The largest step of any joint (rad).
const MAX_STEP: f64 = 0.5;

/// What the failed joint does.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum Failed {
    /// Held at this value.
    Locked(f64),
    /// Held at some value of `[lower, upper]`, which the search chooses.
    Within(f64, f64),
    /// Swinging freely: `q_i` is where gravity settles it, `θ̂_i = 0`.
    Settled,
}

/// One search problem: the arm, its failed joint and what it does.
pub(crate) struct Solver<'a, A, const N: usize> {
    pub(crate) arm: &'a A,
    pub(crate) joint: Joint<N>,
    pub(crate) failed: Failed,
    /// The hand's position and Jacobian, one pass over the chain.
    hand: Hand<N>,
    /// Every joint's limits, `(−∞, ∞)` for a free one.
    bounds: [(f64, f64); N],
    /// Damping of the normal equations (m²).
    damping: f64,
}

impl<'a, A: Kinematics<N> + SwingAngles<N>, const N: usize> Solver<'a, A, N> {
    /// A solver for `joint` failed as `failed`; `reach` scales the damping (m).
    pub(crate) fn new(arm: &'a A, joint: Joint<N>, failed: Failed, reach: f64) -> Self {
        let bounds = arm.chain().limits().map(|l| match l {
            JointLimits::Free => (f64::NEG_INFINITY, f64::INFINITY),
            JointLimits::Range { lower, upper } => (lower, upper),
        });
        Solver {
            arm,
            joint,
            failed,
            hand: Hand::new(arm.chain()),
            bounds,
            damping: 1e-10 * reach * reach,
        }
    }

    /// `q` with the failed joint where its mode puts it, or `None` when a free-swinging
    /// joint has no settled value within its limits (Eq. 7, or no turn of the settled
    /// angle inside the limits).
    pub(crate) fn place(&self, q: &Config<N>) -> Option<Config<N>> {
        let i = self.joint.index();
        let mut q = *q;
        for (k, &(lower, upper)) in self.bounds.iter().enumerate() {
            if k != i {
                q[k] = q[k].clamp(lower, upper);
            }
        }
        q[i] = match self.failed {
            Failed::Locked(at) => at,
            Failed::Within(lower, upper) => q[i].clamp(lower, upper),
            Failed::Settled => {
                q[i] = 0.0;
                let Swing::Regular { angle, .. } = self.arm.swing_angle(self.joint, &q) else {
                    return None;
                };
                let (lower, upper) = self.bounds[i];
                // The turn of the settled angle nearest the middle of the limits.
                let middle = if lower.is_finite() {
                    0.5 * (lower + upper)
                } else {
                    0.0
                };
                let turned = angle + TAU * ((middle - angle) / TAU).round();
                let inside = [turned, turned - TAU, turned + TAU]
                    .into_iter()
                    .find(|&v| lower <= v && v <= upper)?;
                inside.clamp(-4.0 * PI, 4.0 * PI)
            }
        };
        Some(q)
    }

    /// The hand's position at `q`.
    pub(crate) fn position(&self, q: &Config<N>) -> Vector3<f64> {
        self.hand.at(q, None)
    }

    /// The columns of the hand-position Jacobian `j` (at `q`) that the search moves: the
    /// healthy joints, and the failed one when its value is chosen; free-swinging, each
    /// healthy column carries the settled joint along (`∂q_i/∂q_k = ∂θ̂_i/∂q_k`, Sec. 3.2).
    fn moved(&self, q: &Config<N>, mut j: SMatrix<f64, 3, N>) -> Option<SMatrix<f64, 3, N>> {
        let i = self.joint.index();
        match self.failed {
            Failed::Locked(_) => j.column_mut(i).fill(0.0),
            Failed::Within(..) => {}
            Failed::Settled => {
                let Swing::Regular {
                    derivatives: gradient,
                    ..
                } = self.arm.swing_gradient(self.joint, q)
                else {
                    return None;
                };
                let carried: Vector3<f64> = j.column(i).into_owned();
                for k in (0..N).filter(|&k| k != i) {
                    let mut column = j.column_mut(k);
                    column += carried * gradient[k];
                }
                j.column_mut(i).fill(0.0);
            }
        }
        Some(j)
    }

    /// A configuration whose hand is within [`WITNESS_TOLERANCE`] of `target`, searched
    /// from `seed`, every joint within its limits; `None` when the search fails.
    pub(crate) fn solve(&self, seed: &Config<N>, target: &Vector3<f64>) -> Option<Config<N>> {
        match self.descend(seed, target, MAX_STEPS, true)? {
            (q, size) if size <= WITNESS_TOLERANCE => Some(q),
            _ => None,
        }
    }

    /// Where the search from `seed` ends after at most [`CLOSEST_STEPS`] steps: a local
    /// minimum of the distance from the hand to `target`, every joint within its limits.
    pub(crate) fn closest(&self, seed: &Config<N>, target: &Vector3<f64>) -> Option<Config<N>> {
        self.descend(seed, target, CLOSEST_STEPS, false)
            .map(|(q, _)| q)
    }

    /// Damped Gauss–Newton steps from `seed` towards `target`, until the hand is within
    /// [`WITNESS_TOLERANCE`] or `steps` are taken (or, when `give_up`, the error grows
    /// fourfold in a step or shrinks by less than [`STALL_RATIO`] in [`STALL_STEPS`]):
    /// the configuration and its hand's distance, if admissible.
    fn descend(
        &self,
        seed: &Config<N>,
        target: &Vector3<f64>,
        steps: usize,
        give_up: bool,
    ) -> Option<(Config<N>, f64)> {
        let mut q = self.place(seed)?;
        let mut last = f64::INFINITY;
        let mut full = SMatrix::<f64, 3, N>::zeros();
        // The distances of the last `STALL_STEPS` steps, the oldest at `taken % STALL_STEPS`.
        let mut history = [f64::INFINITY; STALL_STEPS];
        for taken in 0..steps {
            let error = target - self.hand.at(&q, Some(&mut full));
            let size = error.norm();
            if size <= WITNESS_TOLERANCE {
                return self.admits(&q).then_some((q, size));
            }
            if !size.is_finite() || (give_up && size >= 4.0 * last) {
                return None; // diverging (or NaN)
            }
            let oldest = &mut history[taken % STALL_STEPS];
            if give_up && size > STALL_RATIO * *oldest {
                return None; // stalled: a local minimum off the target, or too slow to reach it
            }
            *oldest = size;
            last = size;
            let mut j = self.moved(&q, full)?;
            // Levenberg–Marquardt with the damping `‖e‖²` (Yamashita and Fukushima): fast
            // even where the solution is singular, as on the rim of the reach. A joint at
            // a limit that the step would push beyond is held there (an active set).
            let damping = self.damping + size * size;
            let mut step = Config::<N>::zeros();
            for _ in 0..N {
                let normal: Matrix3<f64> = j * j.transpose() + Matrix3::identity() * damping;
                step = j.transpose() * normal.try_inverse()? * error;
                let blocked = (0..N).find(|&k| {
                    let (lower, upper) = self.limits_of(k);
                    j.column(k).amax() > 0.0
                        && ((q[k] <= lower && step[k] < 0.0) || (q[k] >= upper && step[k] > 0.0))
                });
                match blocked {
                    Some(k) => j.column_mut(k).fill(0.0),
                    None => break,
                }
            }
            let largest = step.amax();
            let scale = if largest > MAX_STEP {
                MAX_STEP / largest
            } else {
                1.0
            };
            q = self.place(&(q + step * scale))?;
        }
        let size = (target - self.position(&q)).norm();
        self.admits(&q).then_some((q, size))
    }

    /// The limits the search keeps joint `k` within (the failed joint's lock range when
    /// the search chooses its value).
    fn limits_of(&self, k: usize) -> (f64, f64) {
        match self.failed {
            Failed::Within(lower, upper) if k == self.joint.index() => (lower, upper),
            _ => self.bounds[k],
        }
    }

    /// Whether `q` is finite and within every limit, the failed joint's mode included.
    fn admits(&self, q: &Config<N>) -> bool {
        let i = self.joint.index();
        let within = q
            .iter()
            .zip(&self.bounds)
            .all(|(&v, &(lower, upper))| v.is_finite() && lower <= v && v <= upper);
        within
            && match self.failed {
                Failed::Locked(at) => q[i] == at,
                Failed::Within(lower, upper) => lower <= q[i] && q[i] <= upper,
                Failed::Settled => matches!(
                    self.arm.swing_angle(self.joint, q),
                    Swing::Regular { angle, .. } if angle.abs() <= 1e-9
                ),
            }
    }
}
