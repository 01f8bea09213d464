//! The geometry of a planar arm in its plane, and the analytic reach with one joint
//! locked: the annulus of a chain of freely turning links.
//!
//! A chain of links of lengths `L_k` whose joints all turn freely reaches the radii
//! `[max(0, 2·max L − ΣL), ΣL]` about its base. Locking joint 1 at `ℓ` fixes link 1, so
//! the annulus of links `2..N` is centred at the end of link 1; locking joint `i ≥ 2`
//! merges links `i − 1` and `i` into one of length `|t_{i−1} + F_{i−1}·RotZ(ℓ)·t_i|`.
//! Over a range of `ℓ` the extremes of either are where a cosine is extreme, so
//! membership of the intersection (locking) or the union (switching) over the range is
//! a closed-form test of a point.

use core::f64::consts::{PI, TAU};

use super::WorkspaceError;
use crate::chain::{Chain, JointLimits};

/// How far an entry of a fixed rotation may be from a rotation about `±z`.
const PLANAR_TOLERANCE: f64 = 1e-9;

/// The reach with one joint locked, as a function of the lock value `ℓ`.
#[derive(Clone, Copy, Debug)]
pub(super) enum Locked {
    /// Joint 1 locked: the end of link 1 is `length·(cos(ℓ + angle), sin(ℓ + angle))`,
    /// and links `2..N` reach the radii `[inner, outer]` about it.
    Base {
        length: f64,
        angle: f64,
        inner: f64,
        outer: f64,
    },
    /// Joint `i ≥ 2` locked: links `i − 1` and `i` (lengths `first`, `second`) merge
    /// into one of length `√(first² + second² + 2·first·second·cos(sign·ℓ + angle))`;
    /// the other links have the longest length `longest` and the total `rest`.
    Elbow {
        first: f64,
        second: f64,
        sign: f64,
        angle: f64,
        longest: f64,
        rest: f64,
    },
}

/// The range of `cos θ` for `θ ∈ [low, high]`.
fn cos_range(low: f64, high: f64) -> (f64, f64) {
    if high - low >= TAU {
        return (-1.0, 1.0);
    }
    let ends = (low.cos().min(high.cos()), low.cos().max(high.cos()));
    let hits = |at: f64| TAU * ((low - at) / TAU).ceil() + at <= high;
    (
        if hits(PI) { -1.0 } else { ends.0 },
        if hits(0.0) { 1.0 } else { ends.1 },
    )
}

/// A closed-form membership test of a point, prepared for one range of `ℓ`.
#[derive(Clone, Copy, Debug)]
pub(super) enum Test {
    /// `inner ≤ |p| ≤ outer`.
    Radial { inner: f64, outer: f64 },
    /// The end of link 1 runs over `length·(cos θ, sin θ)`, `θ ∈ [low, high]`, and the
    /// other links reach the radii `[inner, outer]` about it: for every `θ` (`all`) or
    /// for some.
    Around {
        length: f64,
        low: f64,
        high: f64,
        inner: f64,
        outer: f64,
        all: bool,
    },
}

impl Test {
    /// Whether `p` passes.
    pub(super) fn holds(&self, p: [f64; 2]) -> bool {
        let r2 = p[0] * p[0] + p[1] * p[1];
        match *self {
            Test::Radial { inner, outer } => inner * inner <= r2 && r2 <= outer * outer,
            Test::Around {
                length,
                low,
                high,
                inner,
                outer,
                all,
            } => {
                // The range of the distance from p to the end of link 1.
                let (c_min, c_max) = if high - low >= TAU {
                    (-1.0, 1.0)
                } else {
                    let at = p[1].atan2(p[0]);
                    cos_range(low - at, high - at)
                };
                let r = r2.sqrt();
                let distance = |c: f64| {
                    (r2 + length * length - 2.0 * length * r * c)
                        .max(0.0)
                        .sqrt()
                };
                let (near, far) = (distance(c_max), distance(c_min));
                if all {
                    near >= inner && far <= outer
                } else {
                    far >= inner && near <= outer
                }
            }
        }
    }
}

/// The inner radius of a chain of free links with one link of length `m` and others
/// of the longest length `longest` and the total `rest`: `max(0, 2·max L − ΣL)`.
fn inner(m: f64, longest: f64, rest: f64) -> f64 {
    ((m - longest).abs() + longest - rest).max(0.0)
}

impl Locked {
    /// The range of the merged length for `ℓ ∈ [low, high]`.
    fn merged(
        first: f64,
        second: f64,
        sign: f64,
        angle: f64,
        (low, high): (f64, f64),
    ) -> (f64, f64) {
        let (c_min, c_max) = if sign > 0.0 {
            cos_range(low + angle, high + angle)
        } else {
            cos_range(angle - high, angle - low)
        };
        let length = |c: f64| {
            (first * first + second * second + 2.0 * first * second * c)
                .max(0.0)
                .sqrt()
        };
        (length(c_min), length(c_max))
    }

    /// The test that the hand reaches a point for every `ℓ ∈ arc` (`all`), or for some.
    pub(super) fn test(&self, arc: (f64, f64), all: bool) -> Test {
        match *self {
            Locked::Base {
                length,
                angle,
                inner,
                outer,
            } => Test::Around {
                length,
                low: arc.0 + angle,
                high: arc.1 + angle,
                inner,
                outer,
                all,
            },
            Locked::Elbow {
                first,
                second,
                sign,
                angle,
                longest,
                rest,
            } => {
                let (short, long) = Self::merged(first, second, sign, angle, arc);
                if all {
                    Test::Radial {
                        inner: inner(short, longest, rest).max(inner(long, longest, rest)),
                        outer: short + rest,
                    }
                } else {
                    Test::Radial {
                        inner: inner(longest.clamp(short, long), longest, rest),
                        outer: long + rest,
                    }
                }
            }
        }
    }
}

/// The radii `[max(0, 2·max L − ΣL), ΣL]` that freely turning links of `lengths` reach.
fn annulus(lengths: impl Iterator<Item = f64> + Clone) -> (f64, f64) {
    let longest = lengths.clone().fold(0.0, f64::max);
    let total: f64 = lengths.sum();
    ((2.0 * longest - total).max(0.0), total)
}

/// A planar arm's links seen in its plane.
#[derive(Clone, Debug)]
pub(super) struct Plane {
    /// `t_k`: the in-plane part of link `k`'s translation (zero-based).
    translations: Vec<[f64; 2]>,
    /// The in-plane block of link `k`'s fixed rotation, row-major.
    turns: Vec<[[f64; 2]; 2]>,
}

impl Plane {
    /// The plane of `chain`, or why it has none: a joint axis not parallel to joint 1's,
    /// a joint with limits, or links that do not move the hand.
    pub(super) fn of<const N: usize>(chain: &Chain<N>) -> Result<Plane, WorkspaceError> {
        // The last link's rotation turns only the hand, never a joint axis.
        for (k, link) in chain.links.iter().enumerate().take(N.saturating_sub(1)) {
            let r = link.fixed.rotation;
            let off_axis = [r[0][2], r[1][2], r[2][0], r[2][1], r[2][2].abs() - 1.0];
            if off_axis
                .iter()
                .any(|e| e.is_nan() || e.abs() > PLANAR_TOLERANCE)
            {
                return Err(WorkspaceError::NotPlanar { joint: k + 2 });
            }
        }
        for (k, limits) in chain.limits().iter().enumerate() {
            // Narrower than a turn (or not a number).
            if let JointLimits::Range { lower, upper } = *limits
                && ((upper - lower).is_nan() || upper - lower < TAU)
            {
                return Err(WorkspaceError::Limited {
                    joint: k + 1,
                    lower,
                    upper,
                });
            }
        }
        let plane = Plane {
            translations: chain
                .links
                .iter()
                .map(|l| [l.fixed.translation[0], l.fixed.translation[1]])
                .collect(),
            turns: chain
                .links
                .iter()
                .map(|l| {
                    let r = l.fixed.rotation;
                    [[r[0][0], r[0][1]], [r[1][0], r[1][1]]]
                })
                .collect(),
        };
        let reach = plane.reach();
        if !(reach > 0.0 && reach.is_finite()) {
            return Err(WorkspaceError::NoReach);
        }
        Ok(plane)
    }

    fn length(&self, k: usize) -> f64 {
        self.translations[k][0].hypot(self.translations[k][1])
    }

    /// The radius of the whole reach about the base, `ΣL` (m).
    pub(super) fn reach(&self) -> f64 {
        (0..self.translations.len()).map(|k| self.length(k)).sum()
    }

    /// The reach with the joint at zero-based `index` locked.
    pub(super) fn locked(&self, index: usize) -> Locked {
        let n = self.translations.len();
        if index == 0 {
            let (inner, outer) = annulus((1..n).map(|k| self.length(k)));
            let t = self.translations[0];
            return Locked::Base {
                length: self.length(0),
                angle: t[1].atan2(t[0]),
                inner,
                outer,
            };
        }
        // Link `index − 1` then, turned by its fixed rotation F, link `index`:
        // F·RotZ(ℓ) = RotZ(sign·ℓ)·F, with sign = det F.
        let (before, t) = (self.translations[index - 1], self.translations[index]);
        let f = self.turns[index - 1];
        let turned = [
            f[0][0] * t[0] + f[0][1] * t[1],
            f[1][0] * t[0] + f[1][1] * t[1],
        ];
        let sign = (f[0][0] * f[1][1] - f[0][1] * f[1][0]).signum();
        let others = (0..n).filter(|&k| k + 1 != index && k != index);
        Locked::Elbow {
            first: self.length(index - 1),
            second: self.length(index),
            sign,
            angle: turned[1].atan2(turned[0]) - before[1].atan2(before[0]),
            longest: others.clone().map(|k| self.length(k)).fold(0.0, f64::max),
            rest: others.map(|k| self.length(k)).sum(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cos_range_finds_interior_extremes() {
        let check = |low: f64, high: f64, expected: (f64, f64)| {
            let (a, b) = cos_range(low, high);
            assert!(
                (a - expected.0).abs() < 1e-12 && (b - expected.1).abs() < 1e-12,
                "[{low}, {high}]: ({a}, {b}) vs {expected:?}"
            );
        };
        check(-PI, PI, (-1.0, 1.0));
        check(0.1, 0.2, (0.2f64.cos(), 0.1f64.cos()));
        check(-0.5, 0.25, (0.5f64.cos(), 1.0));
        check(3.0, 3.5, (-1.0, 3.5f64.cos()));
        check(TAU - 0.1, TAU + 0.1, (0.1f64.cos(), 1.0));
        check(-3.0 * PI - 0.1, -3.0 * PI + 0.2, (-1.0, -(0.2f64.cos())));
    }
}
