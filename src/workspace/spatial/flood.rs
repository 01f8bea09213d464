//! Filling a region voxel by voxel: a voxel is set only when a witness puts the hand on
//! its centre. Starts are random configurations (their hands' nearest voxels); each
//! solved voxel hands its witness to its face neighbours as their start, so a connected
//! region is filled from one start, and a voxel gets up to [`ATTEMPTS`] starts before it
//! is given up.

use std::collections::VecDeque;

use nalgebra::Vector3;

use super::Voxels;
use super::solve::Solver;
use crate::sample::Sampler;
use crate::traits::{Config, Kinematics, SwingAngles};

/// Starts a voxel gets before it is left out.
const ATTEMPTS: u8 = 3;

/// What a fill found, and the witness of each voxel set.
pub(crate) struct Filled<const N: usize> {
    pub(crate) voxels: Voxels,
    /// `(voxel index, witness)`, one per voxel set.
    pub(crate) witnesses: Vec<(usize, Config<N>)>,
    /// Witness searches run.
    pub(crate) searches: u64,
}

fn centre(voxels: &Voxels, index: usize) -> Vector3<f64> {
    Vector3::from(voxels.centre(voxels.cell_of(index)))
}

/// Random starts for `solver`: `count` configurations uniform within the limits, the
/// failed joint placed by its mode, each with its hand's nearest voxel.
pub(crate) fn starts<A: Kinematics<N> + SwingAngles<N>, const N: usize>(
    solver: &Solver<'_, A, N>,
    voxels: &Voxels,
    count: usize,
    seed: u64,
) -> Vec<(usize, Config<N>)> {
    let limits = solver.arm.chain().limits();
    let mut sampler = Sampler::new(seed);
    (0..count)
        .filter_map(|_| {
            let q = solver.place(&sampler.config(&limits))?;
            let p = solver.position(&q);
            let cell = voxels.nearest([p.x, p.y, p.z])?;
            Some((voxels.index(cell), q))
        })
        .collect()
}

/// Fills the region `solver` reaches in an empty raster like `empty`, from `starts`,
/// solving only voxels `allowed` admits.
pub(crate) fn fill<A: Kinematics<N> + SwingAngles<N>, const N: usize>(
    solver: &Solver<'_, A, N>,
    empty: &Voxels,
    starts: Vec<(usize, Config<N>)>,
    allowed: Option<&Voxels>,
) -> Filled<N> {
    let mut voxels = empty.clone();
    let mut tried = vec![0u8; voxels.len()];
    let mut witnesses = Vec::new();
    let mut searches = 0;
    let mut queue: VecDeque<(usize, Config<N>)> = starts.into();
    while let Some((k, seed)) = queue.pop_front() {
        if voxels.holds(k) || tried[k] >= ATTEMPTS || allowed.is_some_and(|a| !a.holds(k)) {
            continue;
        }
        tried[k] += 1;
        searches += 1;
        let Some(q) = solver.solve(&seed, &centre(&voxels, k)) else {
            continue;
        };
        voxels.set(k);
        witnesses.push((k, q));
        for n in voxels.neighbours(k) {
            if !voxels.holds(n) && tried[n] < ATTEMPTS {
                queue.push_back((n, q));
            }
        }
    }
    Filled {
        voxels,
        witnesses,
        searches,
    }
}

/// Random starts a voxel gets at one lock value when neither its own witness nor a
/// neighbour's leads to one.
const RESTARTS: usize = 8;

/// Carries a region to the next lock value: each voxel of `previous` that is not
/// `known` (reached at this lock value by the argument of [`super::units`]) is searched
/// from its own witness first, then the voxels left are filled from their solved
/// neighbours, then from [`RESTARTS`] random configurations (`seed`) each (within
/// `previous` only: the intersection cannot grow). A known voxel keeps its witness.
pub(crate) fn carry<A: Kinematics<N> + SwingAngles<N>, const N: usize>(
    solver: &Solver<'_, A, N>,
    previous: &Filled<N>,
    seed: u64,
    known: &dyn Fn(usize) -> bool,
) -> Filled<N> {
    let mut voxels = previous.voxels.cleared();
    let mut witnesses = Vec::with_capacity(previous.witnesses.len());
    let mut searches = 0;
    let mut missed = Vec::new();
    for &(k, seed) in &previous.witnesses {
        if known(k) {
            voxels.set(k);
            witnesses.push((k, seed));
            continue;
        }
        searches += 1;
        match solver.solve(&seed, &centre(&voxels, k)) {
            Some(q) => {
                voxels.set(k);
                witnesses.push((k, q));
            }
            None => missed.push(k),
        }
    }
    // The missed voxels, started from solved neighbours; only they are still open.
    missed.sort_unstable();
    let mut allowed = previous.voxels.cleared();
    for &k in &missed {
        allowed.set(k);
    }
    let starts: Vec<(usize, Config<N>)> = if missed.is_empty() {
        Vec::new()
    } else {
        witnesses
            .iter()
            .flat_map(|&(k, q)| {
                let open = &allowed;
                voxels
                    .neighbours(k)
                    .filter(move |&n| open.holds(n))
                    .map(move |n| (n, q))
            })
            .collect()
    };
    let refill = fill(solver, &voxels, starts, Some(&allowed));
    searches += refill.searches;
    voxels.unite(&refill.voxels);
    witnesses.extend(refill.witnesses);
    // What is still missed, from random starts; each found one seeds its neighbours.
    let limits = solver.arm.chain().limits();
    let mut sampler = Sampler::new(seed);
    let mut found = Vec::new();
    for &k in missed.iter().filter(|&&k| !voxels.holds(k)) {
        let target = centre(&voxels, k);
        for _ in 0..RESTARTS {
            searches += 1;
            if let Some(q) = solver.solve(&sampler.config(&limits), &target) {
                found.push((k, q));
                break;
            }
        }
    }
    for &(k, _) in &witnesses {
        allowed.clear(k);
    }
    let refill = fill(solver, &voxels, found, Some(&allowed));
    searches += refill.searches;
    voxels.unite(&refill.voxels);
    witnesses.extend(refill.witnesses);
    Filled {
        voxels,
        witnesses,
        searches,
    }
}
