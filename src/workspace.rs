//! Guaranteed post-failure workspaces of planar arms (Sec. 6.1.1, Fig. 4): what the hand
//! can reach *whatever* happens to a failed joint, per joint and for any joint.
//!
//! For a failed joint `i`:
//!
//! - **locking**: it is stuck at an unknown value `ℓ`, so the hand is sure to reach only
//!   `W_lock,i = ∩_ℓ reach(i locked at ℓ)`;
//! - **free-swinging**: it swings freely, so `θ̂_i = 0` always:
//!   `W_free,i = { hand(q) : θ̂_i(q) = 0 }`, the healthy joints anywhere;
//! - **switching**: the brake-switching of Sec. 4 can lock it at any `ℓ ∈ K_i`
//!   ([`ranges::joint_ranges`](crate::ranges::joint_ranges)), so
//!   `W_switch,i = ∪_{ℓ ∈ K_i} reach(i locked at ℓ)` (with `W_lock,i`, which it contains
//!   unless `K_i` is empty). For joint 1 of the planar arm this is "the union of all
//!   radius-two circles centered at {cos q1, sin q1}" over `K_1` (Sec. 6.1.1).
//!
//! "Any joint" is the intersection over the joints. Regions are rasters of the plane of
//! frame 0 ([`Grid`]; coordinates are frame 0's x and y, the world's when the base frame
//! is the identity), a square of `cells × cells` covering the whole reach; a cell belongs
//! to a region when its centre does. Locking and switching test each centre in closed
//! form (the annulus of a chain of free links); free-swinging fills the image of the
//! healthy joints' sampled torus under the settled hand position.
//!
//! A planar arm here is one whose joint axes are all parallel, so that the hand moves in
//! a plane: every fixed rotation but the hand's is a rotation about `±z` (D-H `α` of 0 or
//! π). The healthy joints must turn freely (no limits narrower than a turn): with limits
//! the reach with a joint locked is no longer an annulus.

mod free;
mod grid;
mod planar;
pub mod spatial;

use core::f64::consts::PI;
use core::fmt;

pub use grid::Grid;

use crate::admissible::{MAX_WORKSPACE_BYTES, MAX_WORKSPACE_EVALUATIONS};
use crate::chain::ChainError;
use crate::failure::FailureKinematics;
use crate::joint::Joint;
use crate::parameter::ParameterError;
use crate::ranges::{RangeError, RangeOptions, joint_ranges};

/// How finely to rasterise and sample.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WorkspaceOptions {
    /// Cells along each side of the square raster, which spans the reach `ΣL` about the
    /// base and one cell more on each side; 16 to 16384 (and see [`WorkspaceOptions::check`]).
    pub cells: usize,
    /// Samples per turn of each of the two healthy joints that parametrise a
    /// free-swinging workspace; 8 to 4096.
    pub samples: usize,
    /// Samples per turn of every further healthy joint (arms of four joints or more),
    /// swept: the cost grows as `sweep^(N − 3)`; 1 to 4096, within the work bound.
    pub sweep: usize,
    /// The search for `K_i`.
    pub ranges: RangeOptions,
}

impl Default for WorkspaceOptions {
    /// 800 cells a side (7.5 mm for the 3 m reach of the planar arm) and 480 samples a
    /// turn (0.75°): the planar arm's areas come within 0.05 % of their limits.
    fn default() -> Self {
        WorkspaceOptions {
            cells: 800,
            samples: 480,
            sweep: 16,
            ranges: RangeOptions::default(),
        }
    }
}

/// A kind of failure.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Kind {
    /// The joint swings freely: `θ̂_i = 0`.
    FreeSwinging,
    /// The joint is locked at an unknown value.
    Locking,
    /// The joint can be locked at any value of `K_i` by switching.
    Switching,
}

impl Kind {
    /// Every kind, in the order of Fig. 4's caption.
    pub const ALL: [Kind; 3] = [Kind::FreeSwinging, Kind::Locking, Kind::Switching];

    /// Its name in text and JSON: `free-swinging`, `locking`, `switching`.
    pub const fn name(self) -> &'static str {
        match self {
            Kind::FreeSwinging => "free-swinging",
            Kind::Locking => "locking",
            Kind::Switching => "switching",
        }
    }
}

impl fmt::Display for Kind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// One guaranteed workspace.
#[derive(Clone, Debug, PartialEq)]
pub struct Region {
    /// Its area (m²), `grid.area()`.
    pub area: f64,
    /// Its raster.
    pub grid: Grid,
}

impl Region {
    fn new(grid: Grid) -> Region {
        Region {
            area: grid.area(),
            grid,
        }
    }
}

/// The guaranteed workspaces of one kind of failure.
#[derive(Clone, Debug, PartialEq)]
pub struct Workspace {
    /// When joint `k + 1` fails (entry `k`), base to hand.
    pub joints: Vec<Region>,
    /// When any one joint fails: the intersection of `joints`.
    pub any: Region,
}

impl Workspace {
    fn new(joints: Vec<Grid>, empty: &Grid) -> Workspace {
        let mut any = empty.clone();
        if let Some((first, rest)) = joints.split_first() {
            any = first.clone();
            for grid in rest {
                any.intersect(grid);
            }
        }
        Workspace {
            joints: joints.into_iter().map(Region::new).collect(),
            any: Region::new(any),
        }
    }
}

/// The guaranteed post-failure workspaces of a planar arm, on one raster of the plane of
/// frame 0.
#[derive(Clone, Debug, PartialEq)]
pub struct Workspaces {
    /// The joint swings freely.
    pub free_swinging: Workspace,
    /// The joint is locked at an unknown value.
    pub locking: Workspace,
    /// The joint can be locked anywhere in `K_i`.
    pub switching: Workspace,
}

impl Workspaces {
    /// The workspaces of one kind.
    pub fn get(&self, kind: Kind) -> &Workspace {
        match kind {
            Kind::FreeSwinging => &self.free_swinging,
            Kind::Locking => &self.locking,
            Kind::Switching => &self.switching,
        }
    }
}

/// Why no workspace was computed.
#[derive(Clone, Copy, Debug, PartialEq, thiserror::Error)]
pub enum WorkspaceError {
    /// The chain is outside the admissible ranges.
    #[error(transparent)]
    Chain(#[from] ChainError),
    /// Joint `joint` (numbered from 1) turns about an axis not parallel to joint 1's, so
    /// the hand does not move in a plane.
    #[error(
        "the arm is not planar: joint {joint}'s axis is not parallel to joint 1's (link {}'s fixed frame turns about more than its z axis); workspaces are computed only for planar arms",
        .joint.saturating_sub(1)
    )]
    NotPlanar {
        /// The first joint whose axis is tilted.
        joint: usize,
    },
    /// Joint `joint` (numbered from 1) has limits narrower than a turn.
    #[error(
        "joint {joint} has limits [{lower}, {upper}]; workspaces are computed only for planar arms whose joints all turn freely"
    )]
    Limited {
        /// The joint.
        joint: usize,
        /// Its lower limit (rad).
        lower: f64,
        /// Its upper limit (rad).
        upper: f64,
    },
    /// The links have no length in the plane: the hand does not move.
    #[error("the links have no length in the plane: the hand does not move")]
    NoReach,
    /// An option is out of range.
    #[error(transparent)]
    Parameter(#[from] ParameterError),
    /// The options ask for more work or memory than the bound.
    #[error(
        "the options need {needed} {quantity}, more than the {bound} a workspace computation may take; lower {advice}"
    )]
    Budget {
        /// What is counted: `swing-angle evaluations` or `bytes`.
        quantity: &'static str,
        /// How many the options need.
        needed: u64,
        /// The bound ([`MAX_WORKSPACE_EVALUATIONS`], [`MAX_WORKSPACE_BYTES`]).
        bound: u64,
        /// Which options to lower.
        advice: &'static str,
    },
    /// The range finder refused its options.
    #[error("the range finder: {0}")]
    Ranges(#[from] RangeError),
    /// Results of a spatial computation's units that do not make its workspaces.
    #[error("the spatial workspaces' units: {0}")]
    Units(#[from] spatial::AssembleError),
}

impl WorkspaceOptions {
    /// `Ok` when every option is within its bounds and, for an arm of `joints` joints, the
    /// work (`joints · samples² · sweep^(joints − 3)` swing-angle evaluations) and the
    /// memory (`3 · joints + 4` rasters of `cells²` bits and `samples²` sampled points)
    /// are within [`MAX_WORKSPACE_EVALUATIONS`] and [`MAX_WORKSPACE_BYTES`].
    pub fn check(&self, joints: usize) -> Result<(), WorkspaceError> {
        let cells = "from 16 to 16384";
        ParameterError::count("WorkspaceOptions::cells", self.cells, (16, 16_384), cells)?;
        let samples = "from 8 to 4096";
        ParameterError::count(
            "WorkspaceOptions::samples",
            self.samples,
            (8, 4096),
            samples,
        )?;
        ParameterError::count(
            "WorkspaceOptions::sweep",
            self.sweep,
            (1, 4096),
            "from 1 to 4096",
        )?;
        self.ranges.check()?;
        let wide = |x: usize| x as u64;
        let square = wide(self.samples) * wide(self.samples);
        let swept = u32::try_from(joints.saturating_sub(3))
            .ok()
            .and_then(|power| wide(self.sweep).checked_pow(power));
        let evaluations = swept
            .and_then(|swept| swept.checked_mul(square))
            .and_then(|each| each.checked_mul(wide(joints)))
            .unwrap_or(u64::MAX);
        let within = |quantity, needed: u64, bound: u64, advice| {
            let error = WorkspaceError::Budget {
                quantity,
                needed,
                bound,
                advice,
            };
            if needed <= bound { Ok(()) } else { Err(error) }
        };
        let evaluations_bound = MAX_WORKSPACE_EVALUATIONS;
        within(
            "swing-angle evaluations",
            evaluations,
            evaluations_bound,
            "sweep or samples",
        )?;
        let raster = (wide(self.cells) * wide(self.cells)).div_ceil(64) * 8;
        let points = square * core::mem::size_of::<Option<[f64; 2]>>() as u64;
        let bytes = (3 * wide(joints) + 4) * raster + points;
        within("bytes", bytes, MAX_WORKSPACE_BYTES, "cells or samples")?;
        Ok(())
    }
}

/// The guaranteed post-failure workspaces of a planar arm (Fig. 4): free-swinging,
/// locking and switching, for each joint and for any joint.
///
/// ```
/// use swingarm::workspace::{WorkspaceOptions, workspaces};
/// use swingarm_generated::Planar3R;
///
/// let options = WorkspaceOptions { cells: 300, samples: 180, ..WorkspaceOptions::default() };
/// let found = workspaces(&Planar3R, &options)?;
/// // Locking joint 1 anywhere leaves the unit disk: links 2 and 3 reach 2 m from its end.
/// assert!((found.locking.joints[0].area - std::f64::consts::PI).abs() < 0.05);
/// assert_eq!(found.locking.any.area, 0.0); // Fig. 4: 0.0 m²
/// # Ok::<(), swingarm::workspace::WorkspaceError>(())
/// ```
pub fn workspaces<A, const N: usize>(
    arm: &A,
    options: &WorkspaceOptions,
) -> Result<Workspaces, WorkspaceError>
where
    A: FailureKinematics<N>,
{
    arm.chain().check()?;
    let plane = planar::Plane::of(arm.chain())?;
    options.check(N)?;
    // `cells` cells span [−R − cell, R + cell].
    let reach = plane.reach();
    let cell = 2.0 * reach / (options.cells - 2) as f64;
    let empty = Grid::empty(
        [-reach - cell, -reach - cell],
        cell,
        options.cells,
        options.cells,
    );
    let ranges = joint_ranges(arm, &options.ranges)?;
    let whole_turn = (-PI, PI);
    let mut free = Vec::with_capacity(N);
    let mut locking = Vec::with_capacity(N);
    let mut switching = Vec::with_capacity(N);
    for (joint, range) in Joint::<N>::all().zip(&ranges) {
        let locked = plane.locked(joint.index());
        let stuck = locked.test(whole_turn, true);
        let mut grid = empty.clone();
        grid.fill(|p| stuck.holds(p));
        locking.push(grid);
        let placed: Vec<_> = range
            .segments
            .iter()
            .map(|s| locked.test((s.lower, s.upper), false))
            .collect();
        let mut grid = empty.clone();
        grid.fill(|p| stuck.holds(p) || placed.iter().any(|t| t.holds(p)));
        switching.push(grid);
        let mut grid = empty.clone();
        free::fill(arm, joint, &mut grid, options.samples, options.sweep);
        free.push(grid);
    }
    Ok(Workspaces {
        free_swinging: Workspace::new(free, &empty),
        locking: Workspace::new(locking, &empty),
        switching: Workspace::new(switching, &empty),
    })
}
