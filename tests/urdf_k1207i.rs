//! The K-1207i written as a URDF (`robots/k1207i.urdf`, from the D-H table of Sec. 6.2)
//! is the same arm as its D-H description: swing angles, gradients, Hessians, hand poses
//! and Jacobians agree to 1e-12 at 1000 configurations, for the code `robot!` compiles
//! from the URDF against the checked-in D-H code, and for the two numeric references.

#![allow(clippy::panic, reason = "a test fails by panicking")]

mod common;

use common::cross::agree;
use common::reference;
use swingarm_generated::K1207i;

swingarm::robot!(
    /// The K-1207i from `robots/k1207i_urdf.toml`, which points to `robots/k1207i.urdf`.
    struct K1207iUrdf = "robots/k1207i_urdf.toml"
);

/// Sec. 6.2's arm, two descriptions.
const TOLERANCE: f64 = 1e-12;

#[test]
fn compiled_urdf_k1207i_matches_the_dh_description() {
    agree(&K1207iUrdf, &K1207i, 1207, TOLERANCE);
}

#[test]
fn urdf_and_dh_references_agree() {
    let urdf = reference::<7>("k1207i_urdf.toml");
    let dh = reference::<7>("k1207i.toml");
    agree(&urdf, &dh, 2, TOLERANCE);
}

#[test]
fn urdf_k1207i_knows_joint_seven_has_no_swing_angle() {
    // Sec. 6.2.3: s*_6 ∥ ẑ_6, found in the URDF's frames as in the D-H table's.
    assert_eq!(K1207iUrdf::SWING_DEFINED, K1207i::SWING_DEFINED);
    assert_eq!(K1207iUrdf::UNIT_SELF_SLOPE, K1207i::UNIT_SELF_SLOPE);
}
