//! Code the swingarm compiler emits for the bundled robots, checked in so that a
//! controller can embed it with only the runtime as a dependency: no proc macro, no
//! codegen, `no_std`, no allocation.
//!
//! Each module is written by `cargo swingarm compile robots/NAME.toml -o
//! generated/src/NAME.rs`; a test fails when a file differs from what the compiler emits
//! now, and prints that command.
#![no_std]

#[rustfmt::skip]
mod k1207i;
#[rustfmt::skip]
mod panda;
#[rustfmt::skip]
mod planar3r;
#[rustfmt::skip]
mod ur5;
#[rustfmt::skip]
mod xarm7;

pub use k1207i::{K1207i, K1207iParameterised, K1207iParams};
pub use panda::{Panda, PandaParameterised, PandaParams};
pub use planar3r::{Planar3R, Planar3RParameterised, Planar3RParams};
pub use ur5::{UR5, UR5Parameterised, UR5Params};
pub use xarm7::{XArm7, XArm7Parameterised, XArm7Params};
