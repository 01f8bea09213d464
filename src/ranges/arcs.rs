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
