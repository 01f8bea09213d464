//! Arms compiled by the `robot!` macro — inline and from a file — equal the numeric
//! reference, like the checked-in `generated/` code (same emitter, same checks).

#![allow(clippy::panic, reason = "a test fails by panicking")]

mod common;

use common::cross::cross_check;
use common::reference;

swingarm::robot!(
    /// The K-1207i of Sec. 6.2, compiled from its description file.
    pub struct K1207iFromFile = "robots/k1207i.toml"
);

// The planar arm of Sec. 6.1, written inline (the fixture the macro's tests share).
include!("fixtures/planar3r_inline.rs");

#[test]
fn inline_planar_arm_matches_the_reference() {
    cross_check(&Planar3R, &reference::<3>("planar3r.toml"), 33);
}

#[test]
fn file_form_k1207i_matches_the_reference() {
    cross_check(&K1207iFromFile, &reference::<7>("k1207i.toml"), 12071);
}

#[test]
fn macro_and_generated_code_are_the_same_arm() {
    assert_eq!(K1207iFromFile::CHAIN, swingarm_generated::K1207i::CHAIN);
    assert_eq!(
        K1207iFromFile::KNOWN_GRADIENT,
        swingarm_generated::K1207i::KNOWN_GRADIENT
    );
    assert_eq!(
        Planar3R::SWING_DEFINED,
        swingarm_generated::Planar3R::SWING_DEFINED
    );
}
