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

use core::f64::consts::{PI, TAU};

use nalgebra::SMatrix;

use crate::chain::JointLimits;
use crate::joint::Joint;
use crate::swing::Swing;
use crate::traits::{Config, SwingAngles};

/// How thoroughly to search.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RangeOptions {
    /// Random configurations sampled in the healthy joints' box.
    pub samples: usize,
    /// Optimisation starts at each end of the arc.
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

/// A small deterministic generator (SplitMix64).
struct Sampler(u64);

impl Sampler {
    fn unit(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^= z >> 31;
        (z >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// The search box of one healthy joint: its limits, or one turn for a free joint
/// (periodic, never clamped).
#[derive(Clone, Copy)]
struct Bound {
    lower: f64,
    upper: f64,
    periodic: bool,
    /// Whether the joint has no limits at all (else a periodic joint is wrapped back into
    /// its limits, which span at least a turn).
    free: bool,
}

/// The problem of one joint: `φ` over the healthy joints' box, measured from `cut`.
struct Search<'a, A, const N: usize> {
    arm: &'a A,
    joint: Joint<N>,
    bounds: [Bound; N],
}

/// `x` wrapped into `[0, 2π)`.
fn turn(x: f64) -> f64 {
    x.rem_euclid(TAU)
}

impl<A: SwingAngles<N>, const N: usize> Search<'_, A, N> {
    /// `φ` at the healthy configuration `q` (its entry `i` ignored), if defined.
    fn phi(&self, q: &Config<N>) -> Option<f64> {
        let mut q = *q;
        q[self.joint.index()] = 0.0;
        match self.arm.swing_angle(self.joint, &q) {
            Swing::Regular { angle, .. } => Some(angle),
            Swing::Inverted => Some(PI),
            Swing::AxisAligned | Swing::Invalid => None,
        }
    }

    /// `sign · ψ`, its gradient and Hessian over the healthy joints, where
    /// `ψ = (φ − cut) mod 2π`; `None` where the swing angle is undefined.
    fn objective(
        &self,
        q: &Config<N>,
        cut: f64,
        sign: f64,
    ) -> Option<(f64, Config<N>, SMatrix<f64, N, N>)> {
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
        Some((sign * turn(angle - cut), gradient, hessian))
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

    /// Maximises `sign · ψ` from `start` by projected Newton steps where the free
    /// Hessian block is negative definite, else projected gradient steps, each with
    /// backtracking; returns the best configuration and `ψ` there.
    fn climb(&self, start: &Config<N>, cut: f64, sign: f64) -> Option<(Config<N>, f64)> {
        let i = self.joint.index();
        let mut q = *start;
        let (mut value, mut gradient, mut hessian) = self.objective(&q, cut, sign)?;
        for _ in 0..400 {
            // Joints at a bound with the gradient pushing outwards are held there.
            let held = |k: usize| {
                let b = self.bounds[k];
                k == i
                    || (!b.periodic
                        && ((q[k] >= b.upper && gradient[k] > 0.0)
                            || (q[k] <= b.lower && gradient[k] < 0.0)))
            };
            let mut g = gradient;
            let mut h = -hessian;
            for k in 0..N {
                if held(k) {
                    g[k] = 0.0;
                    h.row_mut(k).fill(0.0);
                    h.column_mut(k).fill(0.0);
                    h[(k, k)] = 1.0;
                }
            }
            if g.norm() < 1e-13 {
                break;
            }
            let newton = h.cholesky().map(|c| c.solve(&g));
            let mut improved = false;
            for direction in newton.into_iter().chain(core::iter::once(g)) {
                let mut step = 1.0;
                for _ in 0..40 {
                    let mut trial = q + direction * step;
                    self.project(&mut trial);
                    if let Some((v, gr, he)) = self.objective(&trial, cut, sign) {
                        let gain = v - value;
                        if gain >= 1e-4 * g.dot(&(trial - q))
                            && gain >= 0.0
                            && (trial - q).norm() > 0.0
                        {
                            improved = gain > 0.0 || (trial - q).norm() > 1e-15;
                            (q, value, gradient, hessian) = (trial, v, gr, he);
                            break;
                        }
                    }
                    step *= 0.5;
                }
                if improved {
                    break;
                }
            }
            if !improved {
                break;
            }
        }
        Some((q, sign * value))
    }

    /// A healthy configuration with `φ ≡ target (mod 2π)`, by damped Newton from `start`
    /// on the swing angle at `q_i = target` (zero there exactly when `φ ≡ target`).
    fn solve_for(&self, start: &Config<N>, target: f64) -> Option<Config<N>> {
        let i = self.joint.index();
        let mut q = *start;
        q[i] = target;
        for _ in 0..100 {
            let Swing::Regular {
                angle: miss,
                derivatives,
            } = self.arm.swing_gradient(self.joint, &q)
            else {
                return None;
            };
            if miss.abs() < 1e-12 {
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
}

/// `K_i` of `joint`.
pub fn joint_range<A: SwingAngles<N>, const N: usize>(
    arm: &A,
    joint: Joint<N>,
    options: &RangeOptions,
) -> JointRange<N> {
    let limits = arm.chain().limits();
    let bounds: [Bound; N] = core::array::from_fn(|k| bound(limits[k]));
    let search = Search { arm, joint, bounds };
    let own = limits[joint.index()];
    let empty = JointRange {
        joint,
        limits: own,
        full_range: false,
        segments: Vec::new(),
    };
    // Sample the box.
    let mut sampler = Sampler(options.seed ^ (joint.index() as u64).wrapping_mul(0x1000_0001));
    let mut samples: Vec<(f64, Config<N>)> = Vec::with_capacity(options.samples);
    for _ in 0..options.samples {
        let q = Config::<N>::from_fn(|k, _| {
            bounds[k].lower + (bounds[k].upper - bounds[k].lower) * sampler.unit()
        });
        if let Some(phi) = search.phi(&q) {
            samples.push((turn(phi), q));
        }
    }
    if samples.is_empty() {
        return empty;
    }
    samples.sort_by(|a, b| a.0.total_cmp(&b.0));
    let arcs = arcs(&search, &samples, options.starts.max(1));
    // A configuration attaining `value`: `near` itself when it does, else Newton from
    // `near` and then from the samples closest in angle.
    let witness = |value: f64, near: &Config<N>| {
        let mut q = *near;
        q[joint.index()] = value;
        let settled = search
            .phi(&q)
            .map(|phi| ((phi - value + PI).rem_euclid(TAU) - PI).abs() < 1e-9);
        if settled == Some(true) {
            return Some(q);
        }
        let mut nearest: Vec<&(f64, Config<N>)> = samples.iter().collect();
        let distance = |phi: f64| ((phi - value + PI).rem_euclid(TAU) - PI).abs();
        nearest.sort_by(|a, b| distance(a.0).total_cmp(&distance(b.0)));
        core::iter::once(near)
            .chain(nearest.iter().take(16).map(|(_, q)| q))
            .find_map(|start| search.solve_for(start, value))
    };
    let Some(arcs) = arcs else {
        // The whole circle.
        let segments = match own {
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
                    lower_witness: witness(lower, near),
                    upper_witness: witness(upper, near),
                }]
            }
        };
        return JointRange {
            joint,
            limits: own,
            full_range: true,
            segments,
        };
    };
    let (lo, hi, free) = match own {
        JointLimits::Free => (-PI, PI, true),
        JointLimits::Range { lower, upper } => (lower, upper, false),
    };
    // Every copy of every arc that meets the limits (a free joint: each arc once, its
    // lower end in [−π, π)).
    let mut pieces: Vec<RangeSegment<N>> = Vec::new();
    for arc in &arcs {
        let width = arc.upper - arc.lower;
        if free {
            let lower = (arc.lower + PI).rem_euclid(TAU) - PI;
            pieces.push(RangeSegment {
                lower,
                upper: lower + width,
                lower_witness: witness(lower, &arc.lower_q),
                upper_witness: witness(lower + width, &arc.upper_q),
            });
            continue;
        }
        let first = ((lo - arc.lower) / TAU).floor() as i64 - 1;
        for m in first..first + 3 + ((hi - lo) / TAU).ceil() as i64 {
            let shift = TAU * m as f64;
            let (a, b) = ((arc.lower + shift).max(lo), (arc.upper + shift).min(hi));
            if a <= b {
                pieces.push(RangeSegment {
                    lower: a,
                    upper: b,
                    lower_witness: witness(a, &arc.lower_q),
                    upper_witness: witness(b, &arc.upper_q),
                });
            }
        }
    }
    pieces.sort_by(|a, b| a.lower.total_cmp(&b.lower));
    // Overlapping copies merge.
    let mut segments: Vec<RangeSegment<N>> = Vec::new();
    for piece in pieces {
        match segments.last_mut() {
            Some(last) if piece.lower <= last.upper => {
                if piece.upper > last.upper {
                    last.upper = piece.upper;
                    last.upper_witness = piece.upper_witness;
                }
            }
            _ => segments.push(piece),
        }
    }
    let full_range =
        !free && segments.len() == 1 && segments[0].lower == lo && segments[0].upper == hi;
    JointRange {
        joint,
        limits: own,
        full_range,
        segments,
    }
}

/// An arc of the circle that `φ` covers, with the configurations attaining its ends.
struct Arc<const N: usize> {
    lower: f64,
    upper: f64,
    lower_q: Config<N>,
    upper_q: Config<N>,
}

/// The arcs `φ` covers, or `None` for the whole circle. Gaps between sampled angles
/// (the largest, and any above 0.05 rad, at most eight) are refined: the arc below a gap
/// is climbed up to its end and the arc above it down to its start, from the `starts`
/// samples nearest the gap; a gap that closes is no gap. `φ` may cover several arcs
/// where the swing angle is undefined on a surface that splits the box (on the K-1207i,
/// `cos q1 = 0` flips gravity in frame 1 and shifts joint 2's `φ` by π).
fn arcs<A: SwingAngles<N>, const N: usize>(
    search: &Search<'_, A, N>,
    samples: &[(f64, Config<N>)],
    starts: usize,
) -> Option<Vec<Arc<N>>> {
    let count = samples.len();
    // (size, index of the sample below the gap); the wrap-around gap is below sample 0.
    let mut gaps: Vec<(f64, usize)> = (0..count)
        .map(|k| {
            let next = (k + 1) % count;
            let size = if next == 0 {
                TAU - samples[k].0 + samples[0].0
            } else {
                samples[next].0 - samples[k].0
            };
            (size, k)
        })
        .collect();
    gaps.sort_by(|a, b| b.0.total_cmp(&a.0));
    let keep = gaps
        .iter()
        .take(8)
        .enumerate()
        .filter(|(n, g)| *n == 0 || g.0 > 0.05)
        .map(|(_, g)| *g)
        .collect::<Vec<_>>();
    // Refine each kept gap: (cut, upper end below, its config, lower end above, its config).
    let mut open: Vec<(f64, Config<N>, f64, Config<N>)> = Vec::new();
    for (size, below) in keep {
        let cut = turn(samples[below].0 + 0.5 * size);
        let mut by_psi: Vec<(f64, &Config<N>)> = samples
            .iter()
            .map(|(phi, q)| (turn(phi - cut), q))
            .collect();
        by_psi.sort_by(|a, b| a.0.total_cmp(&b.0));
        let climb = |sign: f64, picks: &mut dyn Iterator<Item = &(f64, &Config<N>)>| {
            picks.filter_map(|(_, q)| search.climb(q, cut, sign)).fold(
                None::<(Config<N>, f64)>,
                |best, (q, psi)| match best {
                    Some((_, b)) if sign * b >= sign * psi => best,
                    _ => Some((q, psi)),
                },
            )
        };
        let take = starts.min(by_psi.len());
        let (Some((upper_q, psi_max)), Some((lower_q, psi_min))) = (
            climb(1.0, &mut by_psi.iter().rev().take(take)),
            climb(-1.0, &mut by_psi.iter().take(take)),
        ) else {
            continue;
        };
        if TAU - psi_max + psi_min > 1e-7 {
            open.push((cut + psi_max - TAU, upper_q, cut + psi_min, lower_q));
        }
    }
    if open.is_empty() {
        return None;
    }
    // Arcs run from the top of one open gap to the bottom of the next, going round.
    open.sort_by(|a, b| turn(a.2).total_cmp(&turn(b.2)));
    let arcs = (0..open.len())
        .map(|k| {
            let (start, next) = (&open[k], &open[(k + 1) % open.len()]);
            let lower = start.2;
            let mut upper = next.0;
            while upper < lower {
                upper += TAU;
            }
            while upper - lower >= TAU {
                upper -= TAU;
            }
            Arc {
                lower,
                upper,
                lower_q: start.3,
                upper_q: next.1,
            }
        })
        .collect();
    Some(arcs)
}

/// A configuration near `near` (within the healthy joints' limits) where joint `joint`
/// sits at `value` with zero swing angle, by damped Newton on the healthy joints; the
/// global approach of Sec. 5.2 starts local methods from such configurations.
pub fn configuration_for<A: SwingAngles<N>, const N: usize>(
    arm: &A,
    joint: Joint<N>,
    value: f64,
    near: &Config<N>,
) -> Option<Config<N>> {
    let limits = arm.chain().limits();
    let bounds: [Bound; N] = core::array::from_fn(|k| bound(limits[k]));
    Search { arm, joint, bounds }.solve_for(near, value)
}

/// The search box of a joint with `limits`.
fn bound(limits: JointLimits) -> Bound {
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

/// `K_i` of every joint, base to hand.
pub fn joint_ranges<A: SwingAngles<N>, const N: usize>(
    arm: &A,
    options: &RangeOptions,
) -> Vec<JointRange<N>> {
    Joint::<N>::all()
        .map(|joint| joint_range(arm, joint, options))
        .collect()
}
