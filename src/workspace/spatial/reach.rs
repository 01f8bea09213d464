//! One target, one failed joint: can the hand still get there, in which mode, at which
//! lock values — and if not, the nearest point it can get to.

use core::f64::consts::PI;

use nalgebra::Vector3;

use super::solve::{Failed, Solver};
use super::{WorkspaceError, levers, lock_range};
use crate::admissible::MAX_HAND_DISTANCE;
use crate::chain::JointLimits;
use crate::failure::FailureKinematics;
use crate::joint::Joint;
use crate::parameter::ParameterError;
use crate::ranges::{RangeOptions, joint_ranges};
use crate::sample::Sampler;
use crate::traits::Config;

/// How a failed joint is held while the hand reaches a point.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Hold {
    /// Locked at this value (rad).
    Locked(f64),
    /// Locked at some value of `[lower, upper]` (rad), chosen by the search.
    Within(f64, f64),
    /// Swinging freely: `θ̂_i = 0`.
    FreeSwinging,
}

impl Hold {
    fn failed(self) -> Failed {
        match self {
            Hold::Locked(at) => Failed::Locked(at),
            Hold::Within(lower, upper) => Failed::Within(lower, upper),
            Hold::FreeSwinging => Failed::Settled,
        }
    }
}

/// A configuration within every limit, `joint` held as `hold`, whose hand is within
/// [`WITNESS_TOLERANCE`](super::WITNESS_TOLERANCE) of `target` (frame 0, m), searched from
/// `starts` random configurations (`seed`); `None` when none of them leads to one.
pub fn witness<A: FailureKinematics<N>, const N: usize>(
    arm: &A,
    joint: Joint<N>,
    hold: Hold,
    target: [f64; 3],
    starts: usize,
    seed: u64,
) -> Option<Config<N>> {
    let lever = levers(arm)[joint.index()].max(1e-3);
    let solver = Solver::new(arm, joint, hold.failed(), lever);
    let limits = arm.chain().limits();
    let mut sampler = Sampler::new(seed);
    let target = Vector3::from(target);
    (0..starts).find_map(|_| solver.solve(&sampler.config(&limits), &target))
}

/// As [`witness`], searched from `from` first (its failed joint placed as `hold` puts it).
pub(crate) fn witness_near<A: FailureKinematics<N>, const N: usize>(
    arm: &A,
    joint: Joint<N>,
    hold: Hold,
    target: [f64; 3],
    from: &Config<N>,
    starts: usize,
) -> Option<Config<N>> {
    let lever = levers(arm)[joint.index()].max(1e-3);
    let solver = Solver::new(arm, joint, hold.failed(), lever);
    solver
        .solve(from, &Vector3::from(target))
        .or_else(|| witness(arm, joint, hold, target, starts, 0x22_5ba7))
}

/// How thoroughly [`reach`] searches.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ReachOptions {
    /// Random starts of each search: 1 to 4096.
    pub starts: usize,
    /// Lock values scanned over the joint's lock range: 2 to 3601.
    pub locks: usize,
    /// The search for `K_i`.
    pub ranges: RangeOptions,
    /// Seed of the starts.
    pub seed: u64,
}

impl Default for ReachOptions {
    /// 64 starts, a lock value every degree of a turn.
    fn default() -> Self {
        ReachOptions {
            starts: 64,
            locks: 361,
            ranges: RangeOptions::default(),
            seed: 0x22_5ba7,
        }
    }
}

/// A run of scanned lock values at each of which the hand reaches the target.
#[derive(Clone, Debug, PartialEq)]
pub struct LockRun<const N: usize> {
    /// Its lowest value (rad).
    pub lower: f64,
    /// Its highest value (rad).
    pub upper: f64,
    /// A witness at the value nearest its middle.
    pub witness: Config<N>,
}

/// Whether, and how, the hand reaches one target after one joint fails.
#[derive(Clone, Debug, PartialEq)]
pub struct Reachability<const N: usize> {
    /// The failed joint.
    pub joint: Joint<N>,
    /// The target (frame 0, m).
    pub target: [f64; 3],
    /// The lock values scanned (rad): the limits, one turn of them when they span more.
    pub lock_range: (f64, f64),
    /// The step between scanned lock values (rad).
    pub lock_step: f64,
    /// The runs of scanned lock values that reach the target, ascending.
    pub locked: Vec<LockRun<N>>,
    /// Whether every scanned lock value reaches it: locked wherever it failed (to the
    /// scan's resolution; [`spatial_workspaces`](super::spatial_workspaces) gives the
    /// guaranteed region).
    pub every_lock: bool,
    /// A free-swinging witness (`θ̂_i = 0`).
    pub free_swinging: Option<Config<N>>,
    /// The segments of `K_i` (rad).
    pub segments: Vec<(f64, f64)>,
    /// A witness with the joint locked in `K_i`: reachable by switching the brake.
    pub switching: Option<Config<N>>,
    /// Up to [`INTERIOR`] more such witnesses, the farthest from every joint's limits
    /// first (a planner moving the arm from one has room to move), no two within 0.1
    /// rad of each other in every joint.
    pub interior: Vec<Config<N>>,
    /// When no mode reaches it, the nearest hand position found that switching reaches,
    /// and its configuration.
    pub nearest: Option<([f64; 3], Config<N>)>,
}

impl<const N: usize> Reachability<N> {
    /// Whether any mode reaches the target.
    pub fn reachable(&self) -> bool {
        self.free_swinging.is_some() || self.switching.is_some() || !self.locked.is_empty()
    }
}

/// Whether the hand reaches `target` (frame 0, m) after `joint` fails: at which lock
/// values, free-swinging, by switching; when not, the nearest point switching reaches.
pub fn reach<A: FailureKinematics<N>, const N: usize>(
    arm: &A,
    joint: Joint<N>,
    target: [f64; 3],
    options: &ReachOptions,
) -> Result<Reachability<N>, WorkspaceError> {
    arm.chain().check()?;
    ParameterError::count(
        "ReachOptions::starts",
        options.starts,
        (1, 4096),
        "from 1 to 4096",
    )?;
    ParameterError::count(
        "ReachOptions::locks",
        options.locks,
        (2, 3601),
        "from 2 to 3601",
    )?;
    options.ranges.check()?;
    for &x in &target {
        let name = "reach target";
        ParameterError::within(
            name,
            x,
            (-MAX_HAND_DISTANCE, MAX_HAND_DISTANCE),
            "within 1e5 m",
        )?;
    }
    let i = joint.index();
    let (lower, upper) = lock_range(arm.chain().links[i].limits);
    let step = (upper - lower) / (options.locks - 1) as f64;
    let seed = options.seed;
    let find = |hold: Hold, k: u64| witness(arm, joint, hold, target, options.starts, seed ^ k);
    // The scan, continued from the last witness where it can be.
    let lever = levers(arm)[i].max(1e-3);
    let target_v = Vector3::from(target);
    let mut hits: Vec<Option<Config<N>>> = Vec::with_capacity(options.locks);
    for k in 0..options.locks {
        let at = (lower + step * k as f64).min(upper); // never rounded past the limit
        let solver = Solver::new(arm, joint, Failed::Locked(at), lever);
        let carried = hits
            .last()
            .copied()
            .flatten()
            .and_then(|q| solver.solve(&q, &target_v));
        hits.push(carried.or_else(|| find(Hold::Locked(at), k as u64)));
    }
    let locked = runs(&hits, (lower, upper), step);
    let every_lock = hits.iter().all(Option::is_some);
    let free_swinging = find(Hold::FreeSwinging, 1 << 32);
    let ranges = joint_ranges(arm, &options.ranges)?;
    let segments: Vec<(f64, f64)> = ranges
        .get(i)
        .map(|r| r.segments.iter().map(|s| (s.lower, s.upper)).collect())
        .unwrap_or_default();
    let switching = segments
        .iter()
        .enumerate()
        .find_map(|(k, &(lo, hi))| find(Hold::Within(lo, hi), (2 << 32) + k as u64))
        .or(free_swinging);
    let mut found = Reachability {
        joint,
        target,
        lock_range: (lower, upper),
        lock_step: step,
        locked,
        every_lock,
        free_swinging,
        segments,
        switching,
        interior: Vec::new(),
        nearest: None,
    };
    found.interior = interior(arm, joint, &found.segments, target, options);
    if !found.reachable() {
        found.nearest = nearest(arm, joint, &found.segments, target, options);
    }
    Ok(found)
}

/// The most witnesses of [`Reachability::interior`].
pub const INTERIOR: usize = 4;

/// Witnesses with the joint locked in a segment of `K_i`, from `options.starts` random
/// starts in each segment, ranked by their clearance: the least distance of a joint to
/// one of its limits (rad).
fn interior<A: FailureKinematics<N>, const N: usize>(
    arm: &A,
    joint: Joint<N>,
    segments: &[(f64, f64)],
    target: [f64; 3],
    options: &ReachOptions,
) -> Vec<Config<N>> {
    let lever = levers(arm)[joint.index()].max(1e-3);
    let limits = arm.chain().limits();
    let clearance = |q: &Config<N>| {
        limits
            .iter()
            .zip(q.iter())
            .map(|(l, &v)| match *l {
                JointLimits::Range { lower, upper } => (v - lower).min(upper - v),
                JointLimits::Free => f64::INFINITY,
            })
            .fold(f64::INFINITY, f64::min)
    };
    let goal = Vector3::from(target);
    let mut found: Vec<(f64, Config<N>)> = Vec::new();
    for (k, &(lo, hi)) in segments.iter().enumerate() {
        let solver = Solver::new(arm, joint, Failed::Within(lo, hi), lever);
        let mut sampler = Sampler::new(options.seed ^ (4 << 32) ^ k as u64);
        for _ in 0..options.starts {
            if let Some(q) = solver.solve(&sampler.config(&limits), &goal) {
                found.push((clearance(&q), q));
            }
        }
    }
    found.sort_by(|a, b| b.0.total_cmp(&a.0));
    let mut kept: Vec<Config<N>> = Vec::new();
    for (_, q) in found {
        let apart = |p: &Config<N>| (p - q).amax() > 0.1;
        if kept.len() < INTERIOR && kept.iter().all(apart) {
            kept.push(q);
        }
    }
    kept
}

/// The runs of consecutive hits, each with the witness nearest its middle.
fn runs<const N: usize>(
    hits: &[Option<Config<N>>],
    (lower, upper): (f64, f64),
    step: f64,
) -> Vec<LockRun<N>> {
    let mut out = Vec::new();
    let mut k = 0;
    while k < hits.len() {
        if hits[k].is_none() {
            k += 1;
            continue;
        }
        let first = k;
        while k < hits.len() && hits[k].is_some() {
            k += 1;
        }
        let middle = (first + k - 1) / 2;
        if let Some(witness) = hits[middle] {
            out.push(LockRun {
                lower: lower + step * first as f64,
                upper: (lower + step * (k - 1) as f64).min(upper),
                witness,
            });
        }
    }
    out
}

/// The nearest hand position found that switching reaches: the best of local searches
/// minimising the distance to `target` with the joint locked in `K_i`; when `K_i` is
/// empty, locked anywhere in its lock range (where it may have failed).
fn nearest<A: FailureKinematics<N>, const N: usize>(
    arm: &A,
    joint: Joint<N>,
    segments: &[(f64, f64)],
    target: [f64; 3],
    options: &ReachOptions,
) -> Option<([f64; 3], Config<N>)> {
    let i = joint.index();
    let lever = levers(arm)[i].max(1e-3);
    let holds: Vec<Failed> = if segments.is_empty() {
        let (lo, hi) = lock_range(arm.chain().links[i].limits);
        vec![Failed::Within(lo.max(-4.0 * PI), hi.min(4.0 * PI))]
    } else {
        segments
            .iter()
            .map(|&(lo, hi)| Failed::Within(lo, hi))
            .collect()
    };
    let limits = arm.chain().limits();
    let mut sampler = Sampler::new(options.seed ^ (3 << 32));
    let goal = Vector3::from(target);
    let mut best: Option<(f64, Config<N>)> = None;
    for failed in holds {
        let solver = Solver::new(arm, joint, failed, lever);
        for _ in 0..options.starts {
            let Some(q) = solver.closest(&sampler.config(&limits), &goal) else {
                continue;
            };
            let d = (arm.hand_pose(&q).position - goal).norm();
            if best.is_none_or(|(b, _)| d < b) {
                best = Some((d, q));
            }
        }
    }
    best.map(|(_, q)| {
        let p = arm.hand_pose(&q).position;
        ([p.x, p.y, p.z], q)
    })
}
