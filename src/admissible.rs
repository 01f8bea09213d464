//! The admissible ranges of an arm's numbers and of the analyses' work, in one place.
//!
//! A description is validated against the arm's ranges where it is read (at
//! `FILE:LINE:COLUMN`); [`Chain::check`](crate::Chain::check) holds a [`Chain`](crate::Chain)
//! to the same ranges, and every analysis entry point calls it, since a program can build a
//! chain by hand. Within them the arithmetic of the swing angles, the dynamics and the
//! analyses stays finite: the swing angle does not depend on a common scale of the masses
//! or of gravity, and what remains is bounded here.
//!
//! The work bounds below make every off-line analysis finish in bounded time and memory
//! for any input; a request beyond one is an error naming the quantity, made before any
//! work or allocation.

use core::f64::consts::PI;

pub use crate::chain::{Place, Quantity};

/// The most joints a chain has.
pub const MAX_JOINTS: usize = 12;

/// The largest magnitude of a length (m): D-H `a` and `d`, a fixed frame's translation,
/// a centre of mass.
pub const MAX_LENGTH: f64 = 1e3;

/// The smallest mass of a link that has one (kg); a link may also have no mass at all.
pub const MIN_MASS: f64 = 1e-6;

/// The largest mass of a link (kg).
pub const MAX_MASS: f64 = 1e6;

/// The largest magnitude of an entry of an inertia tensor (kg·m²).
pub const MAX_INERTIA: f64 = 1e6;

/// The smallest magnitude of gravity (m/s²): zero-like and subnormal gravity is refused.
pub const MIN_GRAVITY: f64 = 1e-6;

/// The largest magnitude of gravity (m/s²).
pub const MAX_GRAVITY: f64 = 1e3;

/// The largest viscous friction of a joint (N·m·s/rad).
pub const MAX_FRICTION: f64 = 1e6;

/// The largest magnitude of a joint limit (rad): two turns either way.
pub const MAX_TRAVEL: f64 = 4.0 * PI;

/// How far `RᵀR` of a fixed rotation may be from the identity, entry by entry.
pub const ROTATION_TOLERANCE: f64 = 1e-9;

/// The largest distance of a hand target or a path point from the base (m): beyond the
/// reach of any admissible arm (13 translations of at most `√3 · MAX_LENGTH`).
pub const MAX_HAND_DISTANCE: f64 = 1e5;

/// The shortest duration of a motion (s).
pub const MIN_DURATION: f64 = 1e-6;

/// The longest duration of a motion or a simulation (s).
pub const MAX_DURATION: f64 = 1e6;

/// The most samples of one traced path or one planned straight line.
pub const MAX_PATH_SAMPLES: usize = 100_000;

/// The most iterations of one iterative method ([`Tolerances::max_iterations`]).
///
/// [`Tolerances::max_iterations`]: crate::failure::Tolerances::max_iterations
pub const MAX_ITERATIONS: usize = 1_000;

/// The most integration steps of one simulation (RK4 steps over its whole length).
pub const MAX_SIMULATION_STEPS: usize = 1 << 24;

/// The most random configurations the range finder samples per joint.
pub const MAX_RANGE_SAMPLES: usize = 1 << 20;

/// The most optimisation starts of the range finder at each end of an arc.
pub const MAX_RANGE_STARTS: usize = 256;

/// The most lock values the switching planner tries.
pub const MAX_LOCK_CANDIDATES: usize = 1_000;

/// The most swing-angle evaluations of one free-swinging workspace:
/// `samples² · sweep^(N − 3)` per joint.
pub const MAX_WORKSPACE_EVALUATIONS: u64 = 1 << 27;

/// The most bytes of the rasters and sample tables of one workspace computation.
pub const MAX_WORKSPACE_BYTES: u64 = 1 << 30;
