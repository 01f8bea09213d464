//! swingarm: kinematics for robot arms that keep working after a joint fails.
//!
//! A failed joint can be locked by its brake or released to swing freely; moved slowly,
//! gravity steers a free joint to where its *swing angle* is zero (English & Maciejewski,
//! "Failure Tolerance through Active Braking: A Kinematic Approach", Eq. 6). This crate is
//! the runtime: the traits that the compiler's generated code implements ([`Arm`],
//! [`Kinematics`], [`SwingAngles`]), the data they share ([`Chain`], [`Joint`], [`Swing`]),
//! with the `std` feature, the numeric [`Reference`] that evaluates any chain at run time,
//! and with the `analysis` feature (which implies `std`) the off-line analyses: post-failure
//! ranges, tables, the switching planner, workspaces and the simulations. Both are on by
//! default; with `default-features = false` the crate is `no_std` and allocates nothing.
//! Every analysis checks its chain against the [`admissible`] ranges and its parameters
//! against documented bounds, so it does bounded work for any input.
//!
//! Joints are numbered from 1 wherever a user sees them, as in the paper.

#![cfg_attr(not(feature = "std"), no_std)]

/// Declares the modules a real-time control loop calls, each held to the lints that keep
/// panics out of it: no `unwrap`, `expect` or `panic!`, and no indexing that could go out
/// of bounds. Per-joint entries are read through a [`Joint`] (`Joint::of`,
/// `Joint::entry`, `Joint::pair`), whose index is below `N` by construction; other
/// loops iterate.
macro_rules! control_rate {
    ($($vis:vis mod $name:ident;)*) => {$(
        #[deny(clippy::unwrap_used, clippy::expect_used, clippy::indexing_slicing, clippy::panic)]
        $vis mod $name;
    )*};
}

control_rate! {
    pub mod admissible;
    mod chain;
    pub mod control;
    pub mod dynamics;
    pub mod failure;
    mod joint;
    pub mod math;
    mod parameter;
    mod payload;
    pub mod sample;
    mod swing;
    mod traits;
    pub mod trajectory;
}
#[cfg(feature = "std")]
pub mod batch;
pub mod inertial;
#[cfg(feature = "analysis")]
pub mod plan;
#[cfg(feature = "analysis")]
pub mod ranges;
#[cfg(feature = "std")]
mod reference;
#[cfg(feature = "analysis")]
pub mod table;
#[cfg(feature = "analysis")]
pub mod workspace;

/// The linear algebra crate the runtime's types come from, for generated code.
pub use nalgebra;

pub use chain::{Chain, ChainError, Frame, JointLimits, Link};
pub use joint::Joint;
pub use parameter::ParameterError;
pub use payload::{Carry, Payload};
#[cfg(feature = "std")]
pub use reference::Reference;
pub use swing::{
    AXIS_TOLERANCE, Derivatives, FirstPartials, Gradient, INVERTED_TOLERANCE, KnownEntries,
    SecondPartials, Swing, SwingState, Terms,
};
#[cfg(feature = "macros")]
pub use swingarm_macros::robot;
pub use traits::{Arm, Config, Jacobian, Kinematics, Pose, SwingAngles};

/// The README's examples, compiled and run as doc tests.
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
struct ReadmeDoctests;
