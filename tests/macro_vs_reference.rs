//! Arms compiled by the `robot!` macro — inline and from a file — equal the numeric
//! reference, like the checked-in `generated/` code (same emitter, same checks); so do
//! arms at the ends of the admissible ranges (masses of 1e-6 and 1e6 kg mixed, lengths of
//! 1e-9 and 1e3 m, gravity of 1e-6 and 1e3 m/s²), whose formulas print finite numbers.

#![allow(clippy::panic, reason = "a test fails by panicking")]

mod common;

use common::cross::cross_check;
use common::reference;
use swingarm::{Arm, Reference};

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

swingarm::robot! {
    /// Masses of 1e6 and 1e-6 kg mixed, lengths of 1e3 and 1e-9 m, weak gravity.
    pub struct ExtremeWeak {
        convention: "dh-paul",
        gravity_up: [0.0, 1e-6, 0.0],
        links: [
            { a: 1e3, d: 0.0, alpha: "pi/2", mass: 1e6, com: [-500.0, 0.0, 1e-9], limits: free },
            { a: 1e-9, d: 1e-9, alpha: 0.3, mass: 1e-6, com: [-5e-10, 1e-9, 0.0], limits: free },
            { a: 2.0, d: 1e3, alpha: "-pi/2", mass: 1e6, com: [-1.0, 1e-9, -500.0], limits: free },
            { a: 1e-9, d: 0.0, alpha: 0.0, mass: 1e-6, com: [1e-9, 0.0, 0.0], limits: free },
        ],
    }
}

swingarm::robot! {
    /// The same ends of the ranges the other way round, under strong oblique gravity.
    pub struct ExtremeStrong {
        convention: "dh-paul",
        gravity_up: [7e2, 0.0, 7e2],
        links: [
            { a: 1e-9, d: 1e3, alpha: 1.2, mass: 1e-6, com: [1e-9, 1e-9, 1e-9], limits: free },
            { a: 1e3, d: 1e-9, alpha: "pi/2", mass: 1e6, com: [-1e3, 0.0, 1e-9], limits: free },
            { a: 1e-9, d: 1e-9, alpha: 0.0, mass: 1e6, com: [-1e-9, 1e-9, 0.0], limits: free },
        ],
    }
}

/// No NaN, infinity or unprintable number in an arm's formulas.
fn printed_finite(formulas: &str) {
    for word in formulas.split(|c: char| c.is_whitespace() || "()[],/".contains(c)) {
        assert!(
            !word.contains("NaN") && !word.contains("inf"),
            "{word} in\n{formulas}"
        );
    }
}

#[test]
fn arms_at_the_ends_of_the_admissible_ranges_match_the_reference() {
    cross_check(
        &ExtremeWeak,
        &Reference::new("ExtremeWeak", ExtremeWeak::CHAIN),
        106,
    );
    cross_check(
        &ExtremeStrong,
        &Reference::new("ExtremeStrong", ExtremeStrong::CHAIN),
        103,
    );
    printed_finite(ExtremeWeak::formulas());
    printed_finite(ExtremeStrong::formulas());
    assert_eq!(ExtremeWeak.name(), "ExtremeWeak");
}
