//! The generated code of every bundled robot equals the numeric reference within 1e-10
//! (relative, with an absolute floor near zero) at 1000 pseudo-random configurations
//! within limits: every joint, every entry point, value, gradient and Hessian, and the
//! hand pose and Jacobian.

#![allow(clippy::panic, reason = "a test fails by panicking")]

mod common;

use common::cross::cross_check;
use common::reference;
use swingarm_generated::{K1207i, Panda, Planar3R, UR5, XArm7};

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

#[test]
fn generated_panda_matches_the_reference() {
    cross_check(&Panda, &reference::<7>("panda.toml"), 7);
}

#[test]
fn generated_ur5_matches_the_reference() {
    cross_check(&UR5, &reference::<6>("ur5.toml"), 5);
}

#[test]
fn generated_xarm7_matches_the_reference() {
    cross_check(&XArm7, &reference::<7>("xarm7.toml"), 77);
}

#[test]
fn degenerate_joints_of_the_real_arms_are_known_at_compile_time() {
    // A first joint about the vertical turns about gravity: θ̂_1 ≡ 0 (Eq. 7, g ∥ z_0).
    assert!(!Panda::SWING_DEFINED[0] && !UR5::SWING_DEFINED[0] && !XArm7::SWING_DEFINED[0]);
    // The UR5's last two wrist joints carry links whose centre of mass lies on their axes
    // (s*_4 ∥ z_4, s*_5 = 0).
    assert_eq!(UR5::SWING_DEFINED, [false, true, true, true, false, false]);
    assert_eq!(Panda::SWING_DEFINED[1..], [true; 6]);
    assert_eq!(XArm7::SWING_DEFINED[1..], [true; 6]);
}
