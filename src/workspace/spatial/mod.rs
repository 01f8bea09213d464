//! Post-failure workspaces of spatial arms (issue 22, Fig. 4 carried to three
//! dimensions): which hand positions each failure leaves, as voxel rasters of frame 0.
//!
//! The definitions are those of [the planar workspaces](super): for a failed joint `i`
//! with lock values `ℓ` in its limits (one turn of them, when they span more),
//!
//! - **locked at `ℓ`**: `reach(i, ℓ) = { hand(q) : q_i = ℓ, every other joint within
//!   its limits }`;
//! - **locking** (guaranteed): `W_lock,i = ∩_ℓ reach(i, ℓ)`, whatever value it sticks at;
//! - **free-swinging**: `W_free,i = { hand(q) : θ̂_i(q) = 0, every joint within its
//!   limits }`;
//! - **switching**: `W_switch,i = W_lock,i ∪ W_free,i ∪ ⋃_{ℓ ∈ K_i} reach(i, ℓ)`, with
//!   `K_i` from [`joint_ranges`](crate::ranges::joint_ranges);
//! - **any joint**: the intersection over `i` of each.
//!
//! A voxel belongs to a region when the region holds its centre, as a cell does in the
//! plane. Centres lie on the lattice `h·ℤ³` about the base, so halving `h` keeps every
//! centre; a *section* keeps only the layer `z = 0` (an area, for planar arms and
//! slices).
//!
//! # Which way each approximation errs
//!
//! - A voxel is set only when a **witness** was found: a configuration within every limit
//!   (the failed joint as its mode demands) whose hand is within 10⁻⁹ m of the centre
//!   (`solve.rs`). So no region ever holds a centre the arm cannot reach: each raster is
//!   an **under-estimate** of its region's centres. Centres are missed where the search
//!   fails (near the region's boundary, or a part of the region no start and no
//!   neighbour leads to: `flood.rs` fills each connected part it starts in). A search
//!   that stalls (its distance shrinks by less than 5 % in six steps) is given up, which
//!   also drops the rare voxel a slow search would still have reached: fewer voxels,
//!   never more.
//! - The **union over `K_i`** (switching) is one search with `q_i` free in each segment
//!   of `K_i`: a witness has its lock value in `K_i`, so switching can get there.
//! - The **intersection over every `ℓ`** (locking) is taken over `K` lock values a step
//!   `δℓ` apart, ends included, and then made safe for the values between them: rotating
//!   joint `i` by `t` moves the hand at most `R_i |t|`, with `R_i = Σ_{k ≥ i} |t_k|` the
//!   longest the links beyond the joint can reach. A centre `c` whose whole ball
//!   `B(c, R_i δℓ/2)` is reached at the nearest sampled `ℓ_k` stays reached at every `ℓ`
//!   within `δℓ/2` of it (the ball's boundary moves less than its radius, so the
//!   degree of the map at `c` cannot change). The raster holds that ball when it holds
//!   every lattice centre within `R_i δℓ/2 + √3·h` (`√2·h` in a section), assuming the
//!   region holds each cube of the lattice whose eight corners it holds — no holes and
//!   no features thinner than a voxel. So the intersection is **eroded** by that radius
//!   ([`JointWorkspace::margin`]): an under-estimate, by about the margin at its
//!   boundary. By default `K` makes `R_i δℓ ≤ 2h` ([`LOCK_SPACING`]), so the margin
//!   shrinks with `h`: about `(1 + √3)·h ≈ 2.7·h`, a shell that is a large part of a
//!   region a metre across at 10–20 cm voxels. (A spacing of one voxel would make it
//!   `2.2·h`, at twice the lock values and about 1.4 times the searches.) The locking volumes therefore converge slowly from below (first order, the
//!   margin times the boundary's area), while the sampled intersection before the erosion
//!   ([`JointWorkspace::sampled`]) hardly changes with `h`.
//! - The same argument spares most searches of the intersection: a voxel whose
//!   clearance (the distance to the nearest centre not reached at `ℓ_k`) exceeds
//!   `ρ + √3·h` is reached at every `ℓ` with `R_i |ℓ − ℓ_k| ≤ ρ`, so it is searched again
//!   only at the first sampled value beyond (`units.rs`, `Plan::carried`); only a shell
//!   of about `R_i δℓ + √3·h` inside the region's boundary is searched at every value.
//!   The searches of the intersection then grow as `h⁻³` rather than `h⁻⁴`. It errs the
//!   same way as the erosion, under the same assumption.
//! - A **volume** is the voxels set times `h³`: with a raster exact at the centres, it
//!   would err either way by about half a voxel layer of the boundary. The convergence
//!   table ([`convergence`]) shows it at `h`, `h/2`, `h/4`; its error estimate is the
//!   last change, `|V(h/4) − V(h/2)|` (first order in `h`), or the remainder of a
//!   geometric series with the observed ratio of the last two changes when they shrink
//!   slower ([`Convergence::estimate`]).

mod flood;
mod hand;
mod reach;
mod solve;
mod units;
mod voxels;

use core::f64::consts::{PI, TAU};

pub(crate) use reach::witness_near;
pub use reach::{Hold, INTERIOR, LockRun, ReachOptions, Reachability, reach, witness};
pub use solve::WITNESS_TOLERANCE;
pub use units::{AssembleError, LOCK_BLOCK, LOCK_SPACING, Piece, Plan, REVISION, Unit, UnitResult};
pub use voxels::{Cell, Voxels};

use super::{Kind, WorkspaceError};
use crate::chain::JointLimits;
use crate::failure::FailureKinematics;
use crate::parameter::ParameterError;
use crate::ranges::RangeOptions;

/// The most voxels of a raster (2²⁴: a 256-voxel cube).
pub const MAX_VOXELS: usize = 1 << 24;

/// The most lock values a locking intersection samples.
pub const MAX_LOCKS: usize = 2048;

/// How finely to rasterise and search.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SpatialOptions {
    /// The side `h` of a voxel (m), from 1e-4 to 10 m; with the reach it fixes the
    /// raster, at most [`MAX_VOXELS`] voxels.
    pub voxel: f64,
    /// Lock values sampled for the locking intersection, 2 to [`MAX_LOCKS`]; `None`: as
    /// many as keep the hand within [`LOCK_SPACING`] voxels between two (so within one
    /// voxel of the nearest), `⌈span · R_i / (2h)⌉ + 1` (at least 3, at most [`MAX_LOCKS`]).
    pub locks: Option<usize>,
    /// Lock values, evenly spread over the limits, at which `reach(i, ℓ)` is reported
    /// whole: 0 to 64.
    pub reported: usize,
    /// Random starts of each fill: 1 to 65 536.
    pub starts: usize,
    /// Only the plane `z = 0` of frame 0 (areas, m²) rather than the space (volumes, m³).
    pub section: bool,
    /// The search for `K_i`.
    pub ranges: RangeOptions,
    /// Seed of the starts (the computation is deterministic).
    pub seed: u64,
}

impl Default for SpatialOptions {
    /// 10 cm voxels, the lock values as fine as the voxels, five lock values reported,
    /// 64 starts a fill, the space.
    fn default() -> Self {
        SpatialOptions {
            voxel: 0.1,
            locks: None,
            reported: 5,
            starts: 64,
            section: false,
            ranges: RangeOptions::default(),
            seed: 0x22_5ba7,
        }
    }
}

impl SpatialOptions {
    /// `Ok` when every option is within its bounds and the raster for an arm reaching
    /// `reach` metres has at most [`MAX_VOXELS`] voxels.
    pub fn check(&self, reach: f64) -> Result<(), WorkspaceError> {
        let voxel = ParameterError::within(
            "SpatialOptions::voxel",
            self.voxel,
            (1e-4, 10.0),
            "from 1e-4 to 10 m",
        )?;
        if let Some(locks) = self.locks {
            let name = "SpatialOptions::locks";
            ParameterError::count(name, locks, (2, MAX_LOCKS), "from 2 to 2048")?;
        }
        let name = "SpatialOptions::reported";
        ParameterError::count(name, self.reported, (0, 64), "from 0 to 64")?;
        let name = "SpatialOptions::starts";
        ParameterError::count(name, self.starts, (1, 65_536), "from 1 to 65536")?;
        self.ranges.check()?;
        let half = half_width(reach, voxel);
        let width = (2 * half + 1) as u64;
        let voxels = if self.section {
            width * width
        } else {
            width * width * width
        };
        if voxels > MAX_VOXELS as u64 {
            return Err(WorkspaceError::Budget {
                quantity: "voxels",
                needed: voxels,
                bound: MAX_VOXELS as u64,
                advice: "the resolution (a larger voxel)",
            });
        }
        Ok(())
    }
}

/// Lattice steps from the base to the raster's edge: the reach and one voxel more.
fn half_width(reach: f64, voxel: f64) -> usize {
    (reach / voxel).ceil().min(1e9) as usize + 1
}

/// The volume (or area) of `reach(i, ℓ)` at one lock value.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LockMeasure {
    /// The lock value `ℓ` (rad).
    pub at: f64,
    /// The region's measure (m³, or m² for a section).
    pub measure: f64,
}

/// The workspaces left when one joint fails.
#[derive(Clone, Debug, PartialEq)]
pub struct JointWorkspace {
    /// The joint, numbered from 1.
    pub joint: usize,
    /// The lock values the intersection runs over (rad): the limits, one turn of them
    /// when they span more.
    pub lock_range: (f64, f64),
    /// Lock values sampled for the intersection.
    pub locks: usize,
    /// The erosion radius of the intersection (m): `R_i δℓ/2 + √3·h` (`√2·h` in a section).
    pub margin: f64,
    /// `R_i`: how far the hand can be from the joint's axis (m).
    pub lever: f64,
    /// Locked where it failed, whatever the value: the guaranteed region.
    pub locking: Voxels,
    /// Voxels reached at every sampled lock value, before the erosion.
    pub sampled: usize,
    /// `reach(i, ℓ)` at the reported lock values.
    pub per_lock: Vec<LockMeasure>,
    /// Swinging freely.
    pub free_swinging: Voxels,
    /// Switching with the brake.
    pub switching: Voxels,
    /// The segments of `K_i` (rad).
    pub segments: Vec<(f64, f64)>,
    /// Witness searches run for this joint.
    pub searches: u64,
}

impl JointWorkspace {
    /// The region of one kind.
    pub fn get(&self, kind: Kind) -> &Voxels {
        match kind {
            Kind::FreeSwinging => &self.free_swinging,
            Kind::Locking => &self.locking,
            Kind::Switching => &self.switching,
        }
    }
}

/// The post-failure workspaces of a spatial arm, every joint and any joint.
#[derive(Clone, Debug, PartialEq)]
pub struct SpatialWorkspaces {
    /// The voxel side (m).
    pub voxel: f64,
    /// Whether these are sections of the plane `z = 0` (areas) rather than volumes.
    pub section: bool,
    /// When joint `k + 1` fails (entry `k`), base to hand.
    pub joints: Vec<JointWorkspace>,
    /// When any one joint fails: the intersection over the joints, in the order of
    /// [`Kind::ALL`] (free-swinging, locking, switching).
    pub any: [Voxels; 3],
}

impl SpatialWorkspaces {
    /// The any-joint region of one kind.
    pub fn any(&self, kind: Kind) -> &Voxels {
        &self.any[kind as usize]
    }
}

/// `R_i` of every joint: `Σ_{k ≥ i} |t_k|`, a bound on the distance from the hand to
/// the origin of frame `i − 1` (through which joint `i`'s axis passes).
fn levers<A: FailureKinematics<N>, const N: usize>(arm: &A) -> [f64; N] {
    let mut out = [0.0; N];
    let mut total = 0.0;
    for (lever, link) in out.iter_mut().zip(&arm.chain().links).rev() {
        let t = link.fixed.translation;
        total += (t[0] * t[0] + t[1] * t[1] + t[2] * t[2]).sqrt();
        *lever = total;
    }
    out
}

/// The lock values a joint's failure can leave it at: its limits, one turn of them
/// when they span more (a turn more locks the same way).
fn lock_range(limits: JointLimits) -> (f64, f64) {
    match limits {
        JointLimits::Range { lower, upper } if upper - lower < TAU => (lower, upper),
        JointLimits::Range { lower, .. } => (lower, lower + TAU),
        JointLimits::Free => (-PI, PI),
    }
}

/// The post-failure workspaces of a spatial arm (or, with `options.section`, their
/// sections by the plane `z = 0`): locking, per lock value, free-swinging and switching
/// for each joint, and for any joint. The [`Plan`]'s units are computed on all cores.
///
/// ```
/// use swingarm::workspace::Kind;
/// use swingarm::workspace::spatial::{SpatialOptions, spatial_workspaces};
/// use swingarm_generated::Planar3R;
///
/// let options = SpatialOptions { voxel: 0.25, section: true, ..SpatialOptions::default() };
/// let found = spatial_workspaces(&Planar3R, &options)?;
/// // Locked anywhere, joint 1 leaves about the unit disk (less its eroded rim).
/// assert!(found.joints[0].locking.measure() < std::f64::consts::PI);
/// assert_eq!(found.any(Kind::Locking).measure(), 0.0); // Fig. 4: 0.0 m²
/// # Ok::<(), swingarm::workspace::WorkspaceError>(())
/// ```
pub fn spatial_workspaces<A, const N: usize>(
    arm: &A,
    options: &SpatialOptions,
) -> Result<SpatialWorkspaces, WorkspaceError>
where
    A: FailureKinematics<N> + Sync,
{
    let plan = Plan::new(arm, options)?;
    let all: Vec<usize> = (0..plan.units().len()).collect();
    let results = plan.run(&all, &|_| {});
    Ok(plan.assemble(results)?)
}

/// The measures of one resolution: per kind (in the order of [`Kind::ALL`]), per joint
/// and for any joint.
#[derive(Clone, Debug, PartialEq)]
pub struct Measures {
    /// The voxel side (m).
    pub voxel: f64,
    /// `[kind][joint]` (m³, or m² for a section).
    pub joints: [Vec<f64>; 3],
    /// `[kind]`, any joint.
    pub any: [f64; 3],
}

impl Measures {
    /// The measures of `found`.
    pub fn of(found: &SpatialWorkspaces) -> Measures {
        Measures {
            voxel: found.voxel,
            joints: Kind::ALL
                .map(|kind| found.joints.iter().map(|j| j.get(kind).measure()).collect()),
            any: Kind::ALL.map(|kind| found.any(kind).measure()),
        }
    }
}

/// The measures at `h`, `h/2`, … (`levels` resolutions, 2 to 4) and, for each
/// quantity, the estimated error of the finest ([`Convergence::estimate`]): the last
/// change `Δ`, or more when the changes shrink slower than by half.
#[derive(Clone, Debug, PartialEq)]
pub struct Convergence {
    /// One row per resolution, coarsest first.
    pub rows: Vec<Measures>,
    /// The error estimate of the finest row, laid out as a row.
    pub error: Measures,
}

impl Convergence {
    /// The table of `rows` (coarsest first, each voxel half the last; at least two),
    /// with the error estimate of the last; `None` with fewer than two rows.
    pub fn from_rows(rows: Vec<Measures>) -> Option<Convergence> {
        let [.., coarse, fine] = rows.as_slice() else {
            return None;
        };
        let before = rows.len().checked_sub(3).and_then(|k| rows.get(k));
        let estimate = |fine: f64, coarse: f64, before: Option<f64>| {
            Convergence::estimate(fine - coarse, before.map(|b| coarse - b))
        };
        let error = Measures {
            voxel: fine.voxel,
            joints: core::array::from_fn(|k| {
                (0..fine.joints[k].len())
                    .map(|j| {
                        let at = |m: &Measures| m.joints[k].get(j).copied().unwrap_or(0.0);
                        estimate(at(fine), at(coarse), before.map(at))
                    })
                    .collect()
            }),
            any: core::array::from_fn(|k| {
                estimate(fine.any[k], coarse.any[k], before.map(|b| b.any[k]))
            }),
        };
        Some(Convergence { rows, error })
    }

    /// The error of the finest measure from its last change `last` and, with three
    /// resolutions, the change before it `previous`. An error `C·h^p` changes by a ratio
    /// `r = 2^{−p}` each halving and has `|last|·r/(1 − r)` left; first order (`r = 1/2`)
    /// leaves `|last|`. The estimate is `|last|`, or that remainder with the observed
    /// ratio when the two changes have one sign and `1/2 < r < 1` (slower than first
    /// order, as the locking volumes are while the erosion's shell dominates); when they
    /// do not shrink (`r ≥ 1`), infinity: the table has not converged.
    pub fn estimate(last: f64, previous: Option<f64>) -> f64 {
        let size = last.abs();
        let Some(previous) = previous.filter(|p| *p != 0.0 && p.signum() == last.signum()) else {
            return size;
        };
        let ratio = size / previous.abs();
        if ratio >= 1.0 {
            f64::INFINITY
        } else {
            size * (ratio / (1.0 - ratio)).max(1.0)
        }
    }
}

/// Whether the planar workspaces ([`workspaces`](super::workspaces)) apply to `chain`:
/// every joint axis parallel to joint 1's, every joint turning freely.
pub fn is_planar<const N: usize>(chain: &crate::chain::Chain<N>) -> bool {
    super::planar::Plane::of(chain).is_ok()
}

/// Runs [`spatial_workspaces`] at `options.voxel`, half of it, … for `levels`
/// resolutions and estimates the error of the finest.
pub fn convergence<A, const N: usize>(
    arm: &A,
    options: &SpatialOptions,
    levels: usize,
) -> Result<Convergence, WorkspaceError>
where
    A: FailureKinematics<N> + Sync,
{
    ParameterError::count("convergence levels", levels, (2, 4), "from 2 to 4")?;
    let mut rows = Vec::with_capacity(levels);
    for level in 0..levels {
        let voxel = options.voxel / f64::from(1u32 << level);
        let found = spatial_workspaces(arm, &SpatialOptions { voxel, ..*options })?;
        rows.push(Measures::of(&found));
    }
    Convergence::from_rows(rows).ok_or(WorkspaceError::Parameter(ParameterError {
        name: "convergence levels",
        value: levels as f64,
        admissible: "from 2 to 4",
    }))
}
