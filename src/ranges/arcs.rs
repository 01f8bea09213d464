//! The arcs of the circle that the settle angle `φ` covers, from the gaps between sampled
//! angles refined by ascent, and their copies on a joint's limits.

use core::f64::consts::{PI, TAU};

use super::RangeSegment;
use super::search::{Search, turn};
use crate::traits::{Config, SwingAngles};

/// An arc of the circle that `φ` covers, with the configurations attaining its ends.
pub(super) struct Arc<const N: usize> {
    pub(super) lower: f64,
    pub(super) upper: f64,
    pub(super) lower_q: Config<N>,
    pub(super) upper_q: Config<N>,
}

/// The most gaps refined.
const GAPS: usize = 8;

/// A gap other than the largest is refined only above this size (rad).
const GAP: f64 = 0.05;

/// A refined gap narrower than this closes (rad).
const CLOSED: f64 = 1e-7;

/// A gap of `φ` refined: `ψ = (φ − cut) mod 2π` at most `upper` below the cut (attained
/// at `upper_q`) and at least `lower` above it (attained at `lower_q`).
struct Gap<const N: usize> {
    upper: f64,
    upper_q: Config<N>,
    lower: f64,
    lower_q: Config<N>,
}

/// The gaps between consecutive sampled angles (sorted), largest first:
/// `(size, index of the sample below)`; the wrap-around gap is below sample 0.
fn gaps<const N: usize>(samples: &[(f64, Config<N>)]) -> Vec<(f64, usize)> {
    let count = samples.len();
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
    gaps.truncate(GAPS);
    gaps
}

/// The gap above sample `below` refined: the arc below it climbed up to its end and the
/// arc above it down to its start, from the `starts` samples nearest the gap. Where no
/// climb has an answer the sampled ends stand, so a gap is never lost for want of a
/// derivative: it closes only when the refined ends meet.
fn refine<A: SwingAngles<N>, const N: usize>(
    search: &Search<'_, A, N>,
    samples: &[(f64, Config<N>)],
    (size, below): (f64, usize),
    starts: usize,
) -> Option<Gap<N>> {
    let cut = turn(samples[below].0 + 0.5 * size);
    let mut by_psi: Vec<(f64, &Config<N>)> = samples
        .iter()
        .map(|(phi, q)| (turn(phi - cut), q))
        .collect();
    by_psi.sort_by(|a, b| a.0.total_cmp(&b.0));
    let best = |sign: f64, picks: &mut dyn Iterator<Item = &(f64, &Config<N>)>| {
        picks
            .map(|&(psi, q)| search.climb(q, cut, sign).unwrap_or((*q, psi)))
            .reduce(|best, next| {
                if sign * best.1 >= sign * next.1 {
                    best
                } else {
                    next
                }
            })
    };
    let take = starts.min(by_psi.len());
    let (upper_q, upper) = best(1.0, &mut by_psi.iter().rev().take(take))?;
    let (lower_q, lower) = best(-1.0, &mut by_psi.iter().take(take))?;
    (TAU - upper + lower > CLOSED).then_some(Gap {
        upper: cut + upper - TAU,
        upper_q,
        lower: cut + lower,
        lower_q,
    })
}

/// The arcs `φ` covers, or `None` for the whole circle, from the sampled angles
/// (sorted, each with its configuration). Gaps between sampled angles (the largest, and
/// any above 0.05 rad, at most eight) are refined; a gap that closes is no gap. `φ` may
/// cover several arcs where the swing angle is undefined on a surface that splits the box
/// (on the K-1207i, `cos q1 = 0` flips gravity in frame 1 and shifts joint 2's `φ` by π).
pub(super) fn arcs<A: SwingAngles<N>, const N: usize>(
    search: &Search<'_, A, N>,
    samples: &[(f64, Config<N>)],
    starts: usize,
) -> Option<Vec<Arc<N>>> {
    let mut open: Vec<Gap<N>> = gaps(samples)
        .into_iter()
        .enumerate()
        .filter(|(n, gap)| *n == 0 || gap.0 > GAP)
        .filter_map(|(_, gap)| refine(search, samples, gap, starts))
        .collect();
    if open.is_empty() {
        return None;
    }
    // Arcs run from the top of one open gap to the bottom of the next, going round.
    open.sort_by(|a, b| turn(a.lower).total_cmp(&turn(b.lower)));
    let arcs = (0..open.len())
        .map(|k| {
            let (start, next) = (&open[k], &open[(k + 1) % open.len()]);
            let lower = start.lower;
            let mut upper = next.upper;
            while upper < lower {
                upper += TAU;
            }
            while upper - lower >= TAU {
                upper -= TAU;
            }
            Arc {
                lower,
                upper,
                lower_q: start.lower_q,
                upper_q: next.upper_q,
            }
        })
        .collect();
    Some(arcs)
}

/// Every copy of `arc` (shifted by whole turns) that meets `[lo, hi]`, cut to it, with
/// witnesses; a free joint (`free`) takes the arc once, its lower end in `[−π, π)`. The
/// limits are within two turns either way, so there are at most seven copies.
pub(super) fn copies<A: SwingAngles<N>, const N: usize>(
    search: &Search<'_, A, N>,
    samples: &[(f64, Config<N>)],
    arc: &Arc<N>,
    (lo, hi, free): (f64, f64, bool),
) -> Vec<RangeSegment<N>> {
    let segment = |lower: f64, upper: f64| RangeSegment {
        lower,
        upper,
        lower_witness: search.witness(lower, &arc.lower_q, samples),
        upper_witness: search.witness(upper, &arc.upper_q, samples),
    };
    if free {
        let lower = (arc.lower + PI).rem_euclid(TAU) - PI;
        return vec![segment(lower, lower + arc.upper - arc.lower)];
    }
    let first = ((lo - arc.lower) / TAU).floor() as i64 - 1;
    let count = 3 + ((hi - lo) / TAU).ceil() as i64;
    (first..first + count)
        .filter_map(|m| {
            let shift = TAU * m as f64;
            let (a, b) = ((arc.lower + shift).max(lo), (arc.upper + shift).min(hi));
            (a <= b).then(|| segment(a, b))
        })
        .collect()
}

/// Segments sorted by their lower ends, overlapping ones merged.
pub(super) fn merge<const N: usize>(mut pieces: Vec<RangeSegment<N>>) -> Vec<RangeSegment<N>> {
    pieces.sort_by(|a, b| a.lower.total_cmp(&b.lower));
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
    segments
}

/// How close (rad) two ends of arcs found separately must be to be one point. An end is
/// where a climb from the samples converges; where `φ` folds over itself, climbs from the
/// two sides of a cut stop at different local ends a few 1e-6 rad apart (the Jaco 2's
/// joint 4), so a gap narrower than 1e-5 rad is below what the search resolves: no gap.
pub(super) const ABUT: f64 = 1e-5;

/// `K_i` of a continuous joint as a set on the circle, from the copies of its arcs (each
/// starting in `[−π, π)`): abutting and overlapping arcs merged, across ±π too. `None`
/// when they cover the whole circle (the joint's range is full). The segments are written
/// within `[−π, π]`, ascending; an arc through ±π is written as its two parts, `[a, π]`
/// and `[−π, b]`, which meet there.
pub(super) fn on_circle<const N: usize>(
    mut pieces: Vec<RangeSegment<N>>,
) -> Option<Vec<RangeSegment<N>>> {
    pieces.sort_by(|a, b| a.lower.total_cmp(&b.lower));
    let mut merged: Vec<RangeSegment<N>> = Vec::new();
    for piece in pieces {
        match merged.last_mut() {
            Some(last) if piece.lower <= last.upper + ABUT => {
                if piece.upper > last.upper {
                    last.upper = piece.upper;
                    last.upper_witness = piece.upper_witness;
                }
            }
            _ => merged.push(piece),
        }
    }
    // The last arc may run past π onto the first.
    if merged.len() > 1
        && let (Some(first), Some(last)) = (merged.first(), merged.last())
        && last.upper + ABUT >= first.lower + TAU
    {
        let first = merged.remove(0);
        if let Some(last) = merged.last_mut()
            && first.upper + TAU > last.upper
        {
            last.upper = first.upper + TAU;
            last.upper_witness = first.upper_witness;
        }
    }
    let covered: f64 = merged.iter().map(|s| s.upper - s.lower).sum();
    if merged.len() == 1 && covered + ABUT >= TAU {
        return None;
    }
    let mut segments = Vec::new();
    for segment in merged {
        if segment.upper > PI {
            segments.push(RangeSegment {
                lower: segment.lower,
                upper: PI,
                lower_witness: segment.lower_witness,
                upper_witness: None,
            });
            segments.push(RangeSegment {
                lower: -PI,
                upper: segment.upper - TAU,
                lower_witness: None,
                upper_witness: segment.upper_witness,
            });
        } else {
            segments.push(segment);
        }
    }
    segments.sort_by(|a, b| a.lower.total_cmp(&b.lower));
    Some(segments)
}

/// `q` with every continuous joint's value (by `free`) turned into `(−π, π]`.
pub(super) fn normalised<const N: usize>(q: &Config<N>, free: &[bool; N]) -> Config<N> {
    Config::<N>::from_fn(|k, _| {
        let x = q[k];
        if !free[k] {
            return x;
        }
        let wrapped = (x + PI).rem_euclid(TAU) - PI;
        if wrapped == -PI { PI } else { wrapped }
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn piece(lower: f64, upper: f64) -> RangeSegment<2> {
        RangeSegment {
            lower,
            upper,
            lower_witness: None,
            upper_witness: None,
        }
    }

    fn ends(segments: &[RangeSegment<2>]) -> Vec<(f64, f64)> {
        segments.iter().map(|s| (s.lower, s.upper)).collect()
    }

    #[test]
    fn abutting_arcs_that_close_the_circle_are_full() {
        // The Jaco's K_4 as three arcs found separately: together one turn.
        let (a, b) = (-1.377259382701384, 1.5567607913410697);
        let pieces = vec![
            piece(-2.4690, a),
            piece(-1.3772559188241917, b),
            piece(1.5567610363017153, -2.4690 + TAU),
        ];
        assert!(on_circle(pieces).is_none());
    }

    #[test]
    fn an_arc_through_pi_is_written_in_two_parts_and_merges_across() {
        let pieces = vec![piece(2.0, 3.5), piece(-1.0, -0.5), piece(-2.5, -2.2)];
        let segments = on_circle(pieces).unwrap_or_default();
        let expected = vec![(-PI, 3.5 - TAU), (-2.5, -2.2), (-1.0, -0.5), (2.0, PI)];
        assert_eq!(
            ends(&segments).len(),
            expected.len(),
            "{:?}",
            ends(&segments)
        );
        for (found, want) in ends(&segments).iter().zip(&expected) {
            assert!((found.0 - want.0).abs() < 1e-12 && (found.1 - want.1).abs() < 1e-12);
        }
        // The last arc reaches the first across ±π: one arc, written in two parts.
        let pieces = vec![piece(-3.0, -2.0), piece(2.5, -3.0 + TAU)];
        let segments = on_circle(pieces).unwrap_or_default();
        assert_eq!(ends(&segments), vec![(-PI, -2.0), (2.5, PI)]);
    }

    #[test]
    fn witnesses_of_continuous_joints_are_turned_into_one_turn() {
        let q = Config::<2>::new(241.9, 241.9);
        let turned = normalised(&q, &[true, false]);
        assert!(turned[0] > -PI && turned[0] <= PI, "{turned}");
        assert!(((turned[0] - 241.9) / TAU - ((turned[0] - 241.9) / TAU).round()).abs() < 1e-12);
        assert_eq!(turned[1], 241.9);
        assert_eq!(
            normalised(&Config::<2>::new(-PI, 0.0), &[true, true])[0],
            PI
        );
    }
}
