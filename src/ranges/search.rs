//! The search of one joint's `K_i`: the settle angle `φ` over the healthy joints' limit
//! box, projected Newton/gradient ascent of it measured from a cut, and damped Newton
//! onto a given settle angle (the witnesses).

use core::f64::consts::{PI, TAU};

use nalgebra::SMatrix;

use crate::chain::JointLimits;
use crate::joint::Joint;
use crate::swing::Swing;
use crate::traits::{Config, SwingAngles};

/// Iterations of one climb; each tries at most two directions with [`BACKTRACKS`] halvings.
const CLIMB_ITERATIONS: usize = 400;

/// The shifts (relative to the free Hessian block's largest entry) tried to make it
/// definite for a Newton step, smallest first.
const SHIFTS: [f64; 5] = [0.0, 1e-12, 1e-9, 1e-6, 1e-3];

/// Halvings of a step before a direction is given up.
const BACKTRACKS: usize = 40;

/// Damped Newton iterations toward one settle angle.
const SOLVE_ITERATIONS: usize = 100;

/// `|θ̂_i|` at which a configuration counts as settled (rad).
pub(super) const SETTLED: f64 = 1e-12;

/// The search box of one healthy joint: its limits, or one turn for a free joint
/// (periodic, never clamped).
#[derive(Clone, Copy)]
pub(super) struct Bound {
    pub(super) lower: f64,
    pub(super) upper: f64,
    periodic: bool,
    /// Whether the joint has no limits at all (else a periodic joint is wrapped back into
    /// its limits, which span at least a turn).
    free: bool,
}

impl Bound {
    /// The search box of a joint with `limits` (checked: finite and ordered).
    pub(super) fn of(limits: JointLimits) -> Bound {
        match limits {
            JointLimits::Free => Bound {
                lower: -PI,
                upper: PI,
                periodic: true,
                free: true,
            },
            JointLimits::Range { lower, upper } => Bound {
                lower,
                upper,
                periodic: upper - lower >= TAU,
                free: false,
            },
        }
    }
}

/// `x` wrapped into `[0, 2π)`.
pub(super) fn turn(x: f64) -> f64 {
    x.rem_euclid(TAU)
}

/// The distance of `phi` from `value` round the circle, in `[0, π]`.
pub(super) fn apart(phi: f64, value: f64) -> f64 {
    ((phi - value + PI).rem_euclid(TAU) - PI).abs()
}

/// The settle angle a swing angle gives, where it is usable: regular with a finite
/// value, or `π`.
fn usable(swing: &Swing<()>) -> Option<f64> {
    match swing {
        Swing::Regular { angle, .. } if angle.is_finite() => Some(*angle),
        Swing::Inverted => Some(PI),
        _ => None,
    }
}

/// `sign · ψ` with its gradient and Hessian over the healthy joints.
type Objective<const N: usize> = (f64, Config<N>, SMatrix<f64, N, N>);

/// The problem of one joint: `φ` over the healthy joints' box.
pub(super) struct Search<'a, A, const N: usize> {
    pub(super) arm: &'a A,
    pub(super) joint: Joint<N>,
    pub(super) bounds: [Bound; N],
}

impl<'a, A: SwingAngles<N>, const N: usize> Search<'a, A, N> {
    /// The search of `joint` of `arm` over its chain's limits.
    pub(super) fn new(arm: &'a A, joint: Joint<N>) -> Self {
        let limits = arm.chain().limits();
        Search {
            arm,
            joint,
            bounds: limits.map(Bound::of),
        }
    }

    /// `φ` at the healthy configuration `q` (its entry `i` ignored), where the swing
    /// angle is usable: regular with a finite value, or `π`. Anything else (Eq. 7, or no
    /// finite answer) is `None`.
    pub(super) fn phi(&self, q: &Config<N>) -> Option<f64> {
        let mut q = *q;
        q[self.joint.index()] = 0.0;
        usable(&self.arm.swing_angle(self.joint, &q))
    }

    /// [`Search::phi`] at every configuration of `q`, in one batch call of the arm.
    pub(super) fn phis(&self, q: &[Config<N>]) -> Vec<Option<f64>> {
        let i = self.joint.index();
        let settled: Vec<Config<N>> = (q.iter())
            .map(|q| {
                let mut q = *q;
                q[i] = 0.0;
                q
            })
            .collect();
        let mut swings = vec![Swing::Invalid; settled.len()];
        if self
            .arm
            .swing_angles_batch(self.joint, &settled, &mut swings)
            .is_err()
        {
            return q.iter().map(|q| self.phi(q)).collect();
        }
        swings.iter().map(usable).collect()
    }

    /// `sign · ψ`, its gradient and Hessian over the healthy joints, where
    /// `ψ = (φ − cut) mod 2π`; `None` where the swing angle or a derivative is not usable.
    fn objective(&self, q: &Config<N>, cut: f64, sign: f64) -> Option<Objective<N>> {
        let i = self.joint.index();
        let mut q = *q;
        q[i] = 0.0;
        let Swing::Regular { angle, derivatives } = self.arm.swing_hessian(self.joint, &q) else {
            return None;
        };
        let mut gradient = derivatives.gradient * sign;
        let mut hessian = derivatives.hessian * sign;
        gradient[i] = 0.0;
        hessian.row_mut(i).fill(0.0);
        hessian.column_mut(i).fill(0.0);
        let finite = angle.is_finite()
            && gradient.iter().all(|x| x.is_finite())
            && hessian.iter().all(|x| x.is_finite());
        finite.then(|| (sign * turn(angle - cut), gradient, hessian))
    }

    /// Keeps `q` inside the box: clamped to narrow limits, wrapped by whole turns into
    /// limits of a turn or more, free joints untouched.
    fn project(&self, q: &mut Config<N>) {
        for (k, b) in self.bounds.iter().enumerate() {
            if k == self.joint.index() || b.free {
                continue;
            }
            if b.periodic {
                if !(b.lower..=b.upper).contains(&q[k]) {
                    q[k] = b.lower + (q[k] - b.lower).rem_euclid(TAU);
                }
            } else {
                q[k] = q[k].clamp(b.lower, b.upper);
            }
        }
    }

    /// The ascent direction at `q`: joints at a bound with the gradient pushing outwards
    /// are held there, and the rest of `gradient` and `−hessian` kept.
    fn free_block(
        &self,
        q: &Config<N>,
        gradient: &Config<N>,
        hessian: &SMatrix<f64, N, N>,
    ) -> (Config<N>, SMatrix<f64, N, N>) {
        let held = |k: usize| {
            let b = self.bounds[k];
            k == self.joint.index()
                || (!b.periodic
                    && ((q[k] >= b.upper && gradient[k] > 0.0)
                        || (q[k] <= b.lower && gradient[k] < 0.0)))
        };
        let (mut g, mut h) = (*gradient, -hessian);
        for k in (0..N).filter(|&k| held(k)) {
            g[k] = 0.0;
            h.row_mut(k).fill(0.0);
            h.column_mut(k).fill(0.0);
            h[(k, k)] = 1.0;
        }
        (g, h)
    }

    /// One backtracking step from `q` along `direction`, accepted on sufficient increase
    /// (Armijo, against the free gradient `g`).
    fn step(
        &self,
        q: &Config<N>,
        value: f64,
        g: &Config<N>,
        direction: &Config<N>,
        (cut, sign): (f64, f64),
    ) -> Option<(Config<N>, Objective<N>)> {
        let mut length = 1.0;
        for _ in 0..BACKTRACKS {
            let mut trial = q + direction * length;
            self.project(&mut trial);
            let moved = (trial - q).norm();
            if let Some(objective) = self.objective(&trial, cut, sign) {
                let gain = objective.0 - value;
                if gain >= 1e-4 * g.dot(&(trial - q)) && gain >= 0.0 && moved > 0.0 {
                    return (gain > 0.0 || moved > 1e-15).then_some((trial, objective));
                }
            }
            length *= 0.5;
        }
        None
    }

    /// Maximises `sign · ψ` from `start` by projected Newton steps where the free
    /// Hessian block is negative definite (or is after the smallest of [`SHIFTS`]: a joint
    /// the swing angle ignores leaves a zero row, and plain gradient steps would crawl and
    /// stop short of the end by 1e-6 rad), else projected gradient steps, each with
    /// backtracking; returns the best configuration and `ψ` there. An end converges until
    /// the free gradient is below 1e-13, far inside 1e-9 rad.
    pub(super) fn climb(&self, start: &Config<N>, cut: f64, sign: f64) -> Option<(Config<N>, f64)> {
        let mut q = *start;
        let (mut value, mut gradient, mut hessian) = self.objective(&q, cut, sign)?;
        for _ in 0..CLIMB_ITERATIONS {
            let (g, h) = self.free_block(&q, &gradient, &hessian);
            if g.norm() < 1e-13 {
                break;
            }
            // Newton where the free block is negative definite, else with the smallest
            // shift that makes it so (a joint `θ̂_i` ignores leaves a zero row), then plain
            // gradient ascent.
            let size = h.iter().fold(1.0_f64, |m, x| m.max(x.abs()));
            let newton = SHIFTS.iter().find_map(|&shift| {
                let shifted = h + SMatrix::<f64, N, N>::identity() * (shift * size);
                shifted.cholesky().map(|c| c.solve(&g))
            });
            let step = newton
                .into_iter()
                .chain(core::iter::once(g))
                .find_map(|direction| self.step(&q, value, &g, &direction, (cut, sign)));
            let Some((next, objective)) = step else {
                break;
            };
            q = next;
            (value, gradient, hessian) = objective;
        }
        Some((q, sign * value))
    }

    /// A healthy configuration with `φ ≡ target (mod 2π)`, by damped Newton from `start`
    /// on the swing angle at `q_i = target` (zero there exactly when `φ ≡ target`).
    pub(super) fn solve_for(&self, start: &Config<N>, target: f64) -> Option<Config<N>> {
        let i = self.joint.index();
        let mut q = *start;
        q[i] = target;
        for _ in 0..SOLVE_ITERATIONS {
            let Swing::Regular {
                angle: miss,
                derivatives,
            } = self.arm.swing_gradient(self.joint, &q)
            else {
                return None;
            };
            if !miss.is_finite() || !derivatives.iter().all(|x| x.is_finite()) {
                return None;
            }
            if miss.abs() < SETTLED {
                return Some(q);
            }
            let mut g = derivatives;
            g[i] = 0.0;
            let g2 = g.norm_squared();
            if g2 < 1e-24 {
                return None;
            }
            let mut step = g * (miss / g2);
            let length = step.norm();
            if length > 0.3 {
                step *= 0.3 / length;
            }
            q -= step;
            self.project(&mut q);
        }
        None
    }

    /// A configuration attaining `value` (`q_i = value`, `θ̂_i = 0`): `near` itself when
    /// it does, else Newton from `near` and then from the 16 samples closest in angle.
    pub(super) fn witness(
        &self,
        value: f64,
        near: &Config<N>,
        samples: &[(f64, Config<N>)],
    ) -> Option<Config<N>> {
        let mut q = *near;
        q[self.joint.index()] = value;
        if self.phi(&q).is_some_and(|phi| apart(phi, value) < 1e-9) {
            return Some(q);
        }
        let mut nearest: Vec<&(f64, Config<N>)> = samples.iter().collect();
        let by_distance = |a: &&(f64, Config<N>), b: &&(f64, Config<N>)| {
            apart(a.0, value).total_cmp(&apart(b.0, value))
        };
        let closest = 16.min(nearest.len());
        if closest < nearest.len() {
            nearest.select_nth_unstable_by(closest, by_distance);
        }
        nearest.truncate(closest);
        nearest.sort_by(by_distance);
        core::iter::once(near)
            .chain(nearest.iter().map(|(_, q)| q))
            .find_map(|start| self.solve_for(start, value))
    }
}
