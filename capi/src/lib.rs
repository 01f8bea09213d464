//! swingarm's C interface: the failure-tolerant controller of a bundled arm (its
//! kinematics compiled in, nothing loaded), a simulated arm to run it against, the hand's
//! position and the failure-mode rates of Eqs. 21–32, for controllers written in C or
//! C++. The header is `include/swingarm.h`; build the crate as a static or dynamic
//! library (`cargo build -p swingarm-capi --release`) and link it.
//!
//! Every function returns a status code (`SWINGARM_OK` and the error codes of
//! [`error`]), writes an error's message into the caller's buffer where it takes one,
//! and never lets a panic cross the boundary. Only construction allocates.

pub mod arms;
pub mod error;
pub mod ffi;
pub mod types;
