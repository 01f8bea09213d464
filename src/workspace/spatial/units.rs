//! The computation split into independent units, each deterministic given the arm and
//! the options: per failed joint, blocks of the locking intersection's lock values, the
//! whole region at each reported lock value, the free-swinging region and each segment of
//! `K_i`. Units run on all cores (rayon) in any order and on any machine; their results
//! assemble into the same [`SpatialWorkspaces`] bit for bit, so a run can be split into
//! shards and merged, or resumed from the units it finished.

use rayon::prelude::*;

use super::flood::{Filled, carry, fill, starts};
use super::solve::{Failed, Solver};
use super::{
    JointWorkspace, LockMeasure, MAX_LOCKS, SpatialOptions, SpatialWorkspaces, Voxels, half_width,
    levers, lock_range,
};
use crate::failure::FailureKinematics;
use crate::joint::Joint;
use crate::ranges::joint_ranges;
use crate::workspace::{Kind, WorkspaceError};

/// Lock values of the intersection that one unit runs through: a fill at the first,
/// carried to the next ones.
pub const LOCK_BLOCK: usize = 32;

/// The revision of the algorithm that computes a unit: bumped with every change to the
/// sampling of lock values, the spared searches, the erosion, the fills or the witness
/// search, anything that can change a unit's result for the same arm and options. It is
/// part of [`Plan::fingerprint`], so units of an older build are never mixed with this
/// one's.
///
/// 2: lock values a hand's two voxels apart (were one), searches that stall given up.
pub const REVISION: u32 = 2;

/// How far the hand moves between two sampled lock values by default, in voxels: the
/// erosion's margin is then `R_i δℓ/2 + √3·h ≤ (1 + √3)·h`.
pub const LOCK_SPACING: f64 = 2.0;

/// What one unit computes for its joint.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Piece {
    /// The voxels reached at every sampled lock value `from..to` (0-based indices of the
    /// intersection's samples).
    Locks {
        /// The first sample.
        from: usize,
        /// One past the last.
        to: usize,
    },
    /// The whole region locked at the `k`-th reported lock value (from 0).
    Reported(usize),
    /// The free-swinging region.
    FreeSwinging,
    /// The region locked anywhere in the `k`-th segment of `K_i` (from 0).
    Segment(usize),
}

/// One independent unit of the computation.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Unit {
    /// The failed joint, numbered from 1.
    pub joint: usize,
    /// What is computed.
    pub piece: Piece,
}

/// What one unit found.
#[derive(Clone, Debug, PartialEq)]
pub struct UnitResult {
    /// The unit's index in [`Plan::units`].
    pub unit: usize,
    /// Its region.
    pub voxels: Voxels,
    /// Witness searches it ran.
    pub searches: u64,
}

/// Why results do not assemble into the plan's workspaces.
#[derive(Clone, Copy, Debug, PartialEq, Eq, thiserror::Error)]
pub enum AssembleError {
    /// A unit the plan does not have.
    #[error("unit {unit} is not one of the {units} units of this computation")]
    Unknown {
        /// The unit's index.
        unit: usize,
        /// How many the plan has.
        units: usize,
    },
    /// A unit given twice.
    #[error("unit {0} is given twice")]
    Twice(usize),
    /// Units not given.
    #[error("{missing} of the {units} units are missing (the first: unit {first})")]
    Missing {
        /// How many.
        missing: usize,
        /// Of how many.
        units: usize,
        /// The first one missing.
        first: usize,
    },
    /// A region on other voxels than the plan's.
    #[error("unit {0}'s region is not on this computation's voxels")]
    OtherVoxels(usize),
}

/// One joint's share of the plan.
#[derive(Clone, Debug)]
struct JointPlan<const N: usize> {
    joint: Joint<N>,
    lever: f64,
    lock_range: (f64, f64),
    locks: usize,
    segments: Vec<(f64, f64)>,
}

impl<const N: usize> JointPlan<N> {
    /// The `k`-th of `of` lock values evenly over the lock range, ends included, within
    /// the limits exactly (`lower + span` may round above `upper`).
    fn at(&self, k: usize, of: usize) -> f64 {
        let (lower, upper) = self.lock_range;
        (lower + (upper - lower) * k as f64 / (of - 1).max(1) as f64).min(upper)
    }
}

/// The computation of [`spatial_workspaces`](super::spatial_workspaces), planned: the
/// checked options, `K_i` of every joint, the raster and the list of units.
pub struct Plan<'a, A, const N: usize> {
    arm: &'a A,
    options: SpatialOptions,
    empty: Voxels,
    joints: Vec<JointPlan<N>>,
    units: Vec<Unit>,
}

impl<'a, A, const N: usize> Plan<'a, A, N>
where
    A: FailureKinematics<N> + Sync,
{
    /// Checks the arm and the options, finds every `K_i` and lists the units.
    pub fn new(arm: &'a A, options: &SpatialOptions) -> Result<Self, WorkspaceError> {
        arm.chain().check()?;
        let levers = levers(arm);
        let reach = levers.first().copied().unwrap_or(0.0);
        if reach.is_nan() || reach <= 0.0 {
            return Err(WorkspaceError::NoReach);
        }
        options.check(reach)?;
        let ranges = joint_ranges(arm, &options.ranges)?;
        let empty = Voxels::empty(
            options.voxel,
            half_width(reach, options.voxel),
            options.section,
        );
        let mut joints = Vec::with_capacity(N);
        let mut units = Vec::new();
        for (joint, range) in Joint::<N>::all().zip(&ranges) {
            let lever = levers[joint.index()];
            let (lower, upper) = lock_range(arm.chain().links[joint.index()].limits);
            let span = upper - lower;
            let locks = options.locks.unwrap_or_else(|| {
                let fine = (span * lever / (LOCK_SPACING * options.voxel))
                    .ceil()
                    .min(MAX_LOCKS as f64) as usize
                    + 1;
                fine.clamp(3, MAX_LOCKS)
            });
            let segments: Vec<(f64, f64)> =
                range.segments.iter().map(|s| (s.lower, s.upper)).collect();
            let j = joint.number();
            let unit = |piece| Unit { joint: j, piece };
            for from in (0..locks).step_by(LOCK_BLOCK) {
                let to = (from + LOCK_BLOCK).min(locks);
                units.push(unit(Piece::Locks { from, to }));
            }
            units.extend((0..options.reported).map(|k| unit(Piece::Reported(k))));
            units.push(unit(Piece::FreeSwinging));
            units.extend((0..segments.len()).map(|k| unit(Piece::Segment(k))));
            joints.push(JointPlan {
                joint,
                lever,
                lock_range: (lower, upper),
                locks,
                segments,
            });
        }
        Ok(Plan {
            arm,
            options: *options,
            empty,
            joints,
            units,
        })
    }

    /// The units, joint by joint.
    pub fn units(&self) -> &[Unit] {
        &self.units
    }

    /// The indices of shard `k` of `n` (`k` from 0): every `n`-th unit from the `k`-th, so
    /// each shard has a part of every joint and of its lock values.
    pub fn shard(&self, k: usize, n: usize) -> Vec<usize> {
        (0..self.units.len())
            .filter(|u| n > 0 && u % n == k)
            .collect()
    }

    /// A 64-bit FNV-1a hash of the arm's numbers, the options and what else decides a
    /// unit's result (the algorithm's [`REVISION`], [`LOCK_BLOCK`], [`LOCK_SPACING`]):
    /// units of two plans with the same fingerprint are interchangeable.
    pub fn fingerprint(&self) -> u64 {
        let mut hash = crate::table::description_hash(self.arm.chain());
        let options = format!(
            "{:?} {LOCK_BLOCK} {LOCK_SPACING:?} revision {REVISION}",
            self.options
        );
        for byte in options.bytes() {
            hash ^= u64::from(byte);
            hash = hash.wrapping_mul(0x0000_0100_0000_01b3);
        }
        hash
    }

    /// The empty raster every unit's region is on.
    pub fn voxels(&self) -> &Voxels {
        &self.empty
    }

    /// Runs the units `indices` on all cores, calling `done` as each finishes (from the
    /// thread that ran it); the results in the order of `indices`. An index beyond the
    /// units is skipped.
    pub fn run(&self, indices: &[usize], done: &(dyn Fn(&UnitResult) + Sync)) -> Vec<UnitResult> {
        indices
            .par_iter()
            .filter(|&&k| k < self.units.len())
            .map(|&k| {
                let result = self.run_one(k);
                done(&result);
                result
            })
            .collect()
    }

    /// One unit.
    fn run_one(&self, index: usize) -> UnitResult {
        let unit = self.units[index];
        let plan = &self.joints[unit.joint - 1];
        let i = plan.joint.index();
        let options = &self.options;
        let reach = plan.lever.max(options.voxel);
        let seed = |k: u64| options.seed ^ ((i as u64 + 1) << 40) ^ k.wrapping_mul(0x9e37_79b9);
        let mut searches = 0;
        let mut run = |failed: Failed, tag: u64| -> Filled<N> {
            let solver = Solver::new(self.arm, plan.joint, failed, reach);
            let from = starts(&solver, &self.empty, options.starts, seed(tag));
            let filled = fill(&solver, &self.empty, from, None);
            searches += filled.searches;
            filled
        };
        let voxels = match unit.piece {
            Piece::Locks { from, to } => {
                let first = run(
                    Failed::Locked(plan.at(from, plan.locks)),
                    3000 + from as u64,
                );
                let (voxels, carried) = self.carried(plan, first, from..to, &seed);
                searches += carried;
                voxels
            }
            Piece::Reported(k) => {
                let at = plan.at(k, options.reported);
                run(Failed::Locked(at), 1 + k as u64).voxels
            }
            Piece::FreeSwinging => run(Failed::Settled, 100).voxels,
            Piece::Segment(k) => {
                let (low, high) = plan.segments[k];
                run(Failed::Within(low, high), 200 + k as u64).voxels
            }
        };
        UnitResult {
            unit: index,
            voxels,
            searches,
        }
    }

    /// The voxels reached at every lock value of `locks` (sample indices), from `first`,
    /// the fill at the first: carried to each next value, each voxel searched again only
    /// when the argument below does not already place it (and the searches run).
    ///
    /// A voxel of clearance `d` (m, [`Voxels::clearances`]) in the region at `ℓ_k` has
    /// every lattice centre nearer than `d` reached there, so (no features thinner than a
    /// voxel) the whole ball of radius `ρ < d − √3·h` (`√2` in a section); by the
    /// argument of the module's docs it stays reached while `R_i |ℓ − ℓ_k| ≤ ρ`, so it is
    /// not searched again for the next `⌊ρ / (R_i δℓ)⌋` values. The clearances are taken
    /// at every value, so only the shell within about `R_i δℓ + √3·h` of the boundary is
    /// searched at each; a voxel a search dropped is dropped for good (the intersection
    /// cannot grow), whatever a clearance said before.
    fn carried(
        &self,
        plan: &JointPlan<N>,
        first: Filled<N>,
        locks: core::ops::Range<usize>,
        seed: &dyn Fn(u64) -> u64,
    ) -> (Voxels, u64) {
        let reach = plan.lever.max(self.options.voxel);
        let h = self.options.voxel;
        let diagonal = if self.options.section { 2f64 } else { 3f64 }.sqrt();
        let (lower, upper) = plan.lock_range;
        let move_per_step = plan.lever * (upper - lower) / (plan.locks - 1).max(1) as f64;
        let mut until = vec![0usize; self.empty.len()];
        let mut searches = 0;
        let mut kept = first;
        // One buffer for every value's clearances (20 MB at 2 cm), not one each.
        let mut clearances = Vec::new();
        let mut refresh = |kept: &Filled<N>, k: usize, until: &mut Vec<usize>| {
            kept.voxels.clearances(&mut clearances);
            for (v, &d2) in clearances.iter().enumerate() {
                // Strictly within the clearance, as every centre nearer is set.
                let radius = (d2.sqrt() * (1.0 - 1e-12) - diagonal) * h;
                if radius > 0.0 && move_per_step > 0.0 {
                    let steps = (radius / move_per_step).floor().min(1e9) as usize;
                    until[v] = until[v].max(k + steps);
                }
            }
        };
        refresh(&kept, locks.start, &mut until);
        for k in locks.start + 1..locks.end {
            let at = plan.at(k, plan.locks);
            let solver = Solver::new(self.arm, plan.joint, Failed::Locked(at), reach);
            kept = carry(&solver, &kept, seed(1000 + k as u64), &|v| until[v] >= k);
            searches += kept.searches;
            if k + 1 < locks.end {
                refresh(&kept, k, &mut until);
            }
        }
        (kept.voxels, searches)
    }

    /// The workspaces from the results of every unit, each exactly once, in any order.
    pub fn assemble(&self, results: Vec<UnitResult>) -> Result<SpatialWorkspaces, AssembleError> {
        let units = self.units.len();
        let mut slots: Vec<Option<UnitResult>> = vec![None; units];
        for result in results {
            let k = result.unit;
            let slot = slots
                .get_mut(k)
                .ok_or(AssembleError::Unknown { unit: k, units })?;
            if slot.is_some() {
                return Err(AssembleError::Twice(k));
            }
            if !result.voxels.same_cells(&self.empty) {
                return Err(AssembleError::OtherVoxels(k));
            }
            *slot = Some(result);
        }
        let missing = slots.iter().filter(|s| s.is_none()).count();
        if let Some(first) = slots.iter().position(Option::is_none) {
            return Err(AssembleError::Missing {
                missing,
                units,
                first,
            });
        }
        let results: Vec<UnitResult> = slots.into_iter().flatten().collect();
        let joints = self
            .joints
            .iter()
            .map(|plan| self.joint(plan, &results))
            .collect::<Vec<_>>();
        let any = Kind::ALL.map(|kind| {
            let mut all = joints.first().map_or_else(
                || self.empty.clone(),
                |j: &JointWorkspace| j.get(kind).clone(),
            );
            for j in &joints {
                all.intersect(j.get(kind));
            }
            all
        });
        Ok(SpatialWorkspaces {
            voxel: self.options.voxel,
            section: self.options.section,
            joints,
            any,
        })
    }

    /// One joint's regions from the results of its units (all given, in plan order).
    fn joint(&self, plan: &JointPlan<N>, results: &[UnitResult]) -> JointWorkspace {
        let number = plan.joint.number();
        let mine = || {
            self.units
                .iter()
                .zip(results)
                .filter(move |(u, _)| u.joint == number)
        };
        let mut sampled: Option<Voxels> = None;
        let mut per_lock = Vec::new();
        let mut free_swinging = self.empty.clone();
        let mut within = self.empty.clone();
        let mut searches = 0;
        for (unit, result) in mine() {
            searches += result.searches;
            match unit.piece {
                Piece::Locks { .. } => match &mut sampled {
                    Some(all) => all.intersect(&result.voxels),
                    None => sampled = Some(result.voxels.clone()),
                },
                Piece::Reported(k) => per_lock.push(LockMeasure {
                    at: plan.at(k, self.options.reported),
                    measure: result.voxels.measure(),
                }),
                Piece::FreeSwinging => free_swinging = result.voxels.clone(),
                Piece::Segment(_) => within.unite(&result.voxels),
            }
        }
        let sampled = sampled.unwrap_or_else(|| self.empty.clone());
        let diagonal = if self.options.section { 2f64 } else { 3f64 }.sqrt();
        let (lower, upper) = plan.lock_range;
        let step = (upper - lower) / (plan.locks - 1) as f64;
        let margin = plan.lever * step / 2.0 + diagonal * self.options.voxel;
        let locking = sampled.eroded(margin);
        let mut switching = locking.clone();
        switching.unite(&free_swinging);
        switching.unite(&within);
        JointWorkspace {
            joint: number,
            lock_range: plan.lock_range,
            locks: plan.locks,
            margin,
            lever: plan.lever,
            sampled: sampled.count(),
            locking,
            per_lock,
            free_swinging,
            switching,
            segments: plan.segments.clone(),
            searches,
        }
    }
}
