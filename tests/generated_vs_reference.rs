//! The generated code of both bundled robots equals the numeric reference within 1e-10
//! (relative, with an absolute floor near zero) at 1000 pseudo-random configurations
//! within limits: every joint, every entry point, value, gradient and Hessian, and the
//! hand pose and Jacobian.

#![allow(clippy::panic, reason = "a test fails by panicking")]

mod common;

use common::cross::cross_check;
use common::reference;
use swingarm_generated::{K1207i, Planar3R};

#[test]
fn generated_planar_arm_matches_the_reference() {
    cross_check(&Planar3R, &reference::<3>("planar3r.toml"), 3);
}

#[test]
fn generated_k1207i_matches_the_reference() {
    cross_check(&K1207i, &reference::<7>("k1207i.toml"), 1207);
}

#[test]
fn generated_k1207i_knows_joint_seven_has_no_swing_angle() {
    // Sec. 6.2.3: s*_6 is parallel to ẑ_6 everywhere, decided at compile time.
    assert_eq!(
        K1207i::SWING_DEFINED,
        [true, true, true, true, true, true, false]
    );
    assert_eq!(Planar3R::SWING_DEFINED, [true; 3]);
}
