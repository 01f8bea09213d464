//! Building a table: the ranges handed in checked, then each joint's bins filled by
//! continuation along its segments and by Newton from the nearest entries.

use std::collections::BTreeMap;

use super::{MAX_SEGMENTS, TableError};
use crate::admissible::MAX_TRAVEL;
use crate::chain::{Chain, JointLimits};
use crate::joint::Joint;
use crate::ranges::{JointRange, RangeSegment, settle_at};
use crate::swing::Swing;
use crate::traits::{Config, SwingAngles};

/// Entries tried as starts for a bin the continuation left empty.
const NEAREST: usize = 32;

/// `Ok` when `ranges` are one per joint of `chain`, base to hand, with at most
/// [`MAX_SEGMENTS`] segments each, ordered, finite and within the joint's limits (a free
/// joint's within ±4π), and finite witnesses.
pub(super) fn check_ranges<const N: usize>(
    chain: &Chain<N>,
    ranges: &[JointRange<N>],
) -> Result<(), TableError> {
    if ranges.len() != N {
        let joint = ranges.len().min(N) + 1;
        let reason = "there is not one range per joint";
        return Err(TableError::Range { joint, reason });
    }
    for (joint, range) in Joint::<N>::all().zip(ranges) {
        let refuse = |reason| TableError::Range {
            joint: joint.number(),
            reason,
        };
        if range.joint != joint {
            return Err(refuse("the ranges are not in joint order"));
        }
        if range.segments.len() > MAX_SEGMENTS {
            return Err(refuse("it has more than 64 segments"));
        }
        let (lo, hi) = match joint.of(&chain.links).limits {
            JointLimits::Free => (-MAX_TRAVEL, MAX_TRAVEL),
            JointLimits::Range { lower, upper } => (lower, upper),
        };
        for segment in &range.segments {
            if !(lo <= segment.lower && segment.lower <= segment.upper && segment.upper <= hi) {
                return Err(refuse("a segment is not ordered within the joint's limits"));
            }
            let witnesses = [segment.lower_witness, segment.upper_witness];
            if !witnesses
                .iter()
                .flatten()
                .all(|q| q.iter().all(|x| x.is_finite()))
            {
                return Err(refuse("a witness is not finite"));
            }
        }
    }
    Ok(())
}

/// Bins (integer degrees) whose half-degree neighbourhood meets `[lower, upper]` (rad,
/// checked within ±4π).
fn bins(lower: f64, upper: f64) -> impl Iterator<Item = i32> {
    let (a, b) = (
        (lower.to_degrees() - 0.5).ceil() as i32,
        (upper.to_degrees() + 0.5).floor() as i32,
    );
    a..=b
}

/// Fills `table` along one segment: continuation up from its lower end and down from its
/// upper end; returns the bins wanted with their values.
fn continuation<A: SwingAngles<N>, const N: usize>(
    arm: &A,
    joint: Joint<N>,
    segment: &RangeSegment<N>,
    table: &mut BTreeMap<i32, Config<N>>,
) -> Vec<(i32, f64)> {
    let seeds = [
        segment.lower_witness,
        segment.upper_witness,
        settled_origin(arm, joint),
    ];
    let Some(seed) = seeds.iter().flatten().next().copied() else {
        return Vec::new();
    };
    let values: Vec<(i32, f64)> = bins(segment.lower, segment.upper)
        .map(|bin| {
            let value = f64::from(bin)
                .to_radians()
                .clamp(segment.lower, segment.upper);
            (bin, value)
        })
        .collect();
    let up = segment.lower_witness.unwrap_or(seed);
    let down = segment.upper_witness.unwrap_or(seed);
    for (order, start) in [
        (values.clone(), up),
        (values.iter().rev().copied().collect::<Vec<_>>(), down),
    ] {
        let mut previous = start;
        for (bin, value) in order {
            if let Some(q) = table.get(&bin) {
                previous = *q;
                continue;
            }
            if let Some(q) = settle_at(arm, joint, value, &previous) {
                table.insert(bin, q);
                previous = q;
            }
        }
    }
    values
}

/// One joint's table: continuation up each segment of `K_i` from its lower end and down
/// from its upper end, then Newton from the nearest entries for any bin still empty.
pub(super) fn tabulate<A: SwingAngles<N>, const N: usize>(
    arm: &A,
    range: &JointRange<N>,
) -> super::JointTable<N> {
    let joint = range.joint;
    let mut table: BTreeMap<i32, Config<N>> = BTreeMap::new();
    let mut wanted: Vec<(i32, f64)> = Vec::new();
    for segment in &range.segments {
        wanted.extend(continuation(arm, joint, segment, &mut table));
    }
    wanted.sort_by_key(|w| w.0);
    wanted.dedup_by_key(|w| w.0);
    for &(bin, value) in &wanted {
        if table.contains_key(&bin) {
            continue;
        }
        let mut near: Vec<(i32, Config<N>)> = table.iter().map(|(b, q)| (*b, *q)).collect();
        near.sort_by_key(|(b, _)| (b - bin).abs());
        if let Some(q) = near
            .iter()
            .take(NEAREST)
            .find_map(|(_, start)| settle_at(arm, joint, value, start))
        {
            table.insert(bin, q);
        }
    }
    super::JointTable {
        joint,
        bins: wanted.len(),
        entries: table.into_iter().collect(),
    }
}

/// The zero configuration with joint `joint` where gravity settles it, if its swing
/// angle is defined there: a seed for a full-turn joint, whose range has no ends.
fn settled_origin<A: SwingAngles<N>, const N: usize>(
    arm: &A,
    joint: Joint<N>,
) -> Option<Config<N>> {
    let mut q = Config::<N>::zeros();
    match arm.swing_angle(joint, &q) {
        Swing::Regular { angle, .. } if angle.is_finite() => {
            *joint.entry_mut(&mut q) = angle;
            Some(q)
        }
        _ => None,
    }
}
