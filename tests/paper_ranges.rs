//! Post-failure joint ranges (Sec. 5.1): the planar arm's K_1 (Sec. 6.1.1) and the
//! zero-gradient sets that bound it, Table 5 of the K-1207i (Sec. 6.2), the same ranges
//! at the extremes of the admissible numbers, and no range called full for want of
//! usable numbers.

#![allow(clippy::panic, reason = "a test fails by panicking")]

mod common;

use std::f64::consts::{PI, TAU};

use common::degraded::{Degraded, Spoil};
use common::scaled_planar;
use swingarm::ranges::{JointRange, RangeError, RangeOptions, joint_ranges};
use swingarm::{Arm, Config, Joint, JointLimits, Reference, Swing, SwingAngles};
use swingarm_generated::{K1207i, Planar3R};

/// `K_1` of the planar arm (Sec. 6.1.1, the misprint corrected).
const K1: (f64, f64) = (-2.498091544796509, -0.6435011087932844);

/// Every joint's range as `(full, [(lower, upper)…])`.
fn ends<const N: usize>(ranges: &[JointRange<N>]) -> Vec<(bool, Vec<(f64, f64)>)> {
    let segments = |r: &JointRange<N>| r.segments.iter().map(|s| (s.lower, s.upper)).collect();
    ranges.iter().map(|r| (r.full_range, segments(r))).collect()
}

/// The ranges of `arm`, which must be admissible.
fn ranges_of<const N: usize, A: SwingAngles<N>>(arm: &A) -> Vec<JointRange<N>> {
    joint_ranges(arm, &RangeOptions::default()).unwrap_or_else(|e| panic!("{}: {e}", arm.name()))
}

/// Every witness puts the failed joint at its endpoint with zero swing angle and every
/// joint within its limits.
fn check_witnesses<const N: usize, A: SwingAngles<N>>(arm: &A, range: &JointRange<N>) {
    let limits = arm.chain().limits();
    for segment in &range.segments {
        for (end, witness) in [
            (segment.lower, &segment.lower_witness),
            (segment.upper, &segment.upper_witness),
        ] {
            if range.full_range && matches!(range.limits, JointLimits::Free) {
                continue; // a full turn has no ends
            }
            let Some(q) = witness else {
                panic!("{}: no witness for the end {end}", range.joint)
            };
            assert_eq!(q[range.joint.index()], end);
            let swing = arm.swing_angle(range.joint, q).angle();
            assert!(
                swing.abs() < 1e-8,
                "{}: θ̂ = {swing} at the witness of {end}",
                range.joint
            );
            for (k, limit) in limits.iter().enumerate() {
                assert!(
                    limit.contains(q[k]),
                    "{}: witness leaves joint {}'s limits",
                    range.joint,
                    k + 1
                );
            }
        }
    }
}

#[test]
fn planar_k1_is_bounded_by_atan_three_quarters() {
    // Sec. 6.1.1 prints K_1 = [atan(3/4) − π, −atan(−3/4)]; the upper end is a misprint:
    // physics (the arm hangs below joint one) and Fig. 4's 19.8 m² give −atan(3/4).
    let ranges = joint_ranges(&Planar3R, &RangeOptions::default()).expect("admissible");
    let k1 = &ranges[0];
    assert_eq!(k1.segments.len(), 1);
    let (lower, upper) = (k1.segments[0].lower, k1.segments[0].upper);
    assert!(
        (lower - ((0.75f64).atan() - PI)).abs() < 1e-6,
        "lower end {lower}, expected −2.498092"
    );
    assert!(
        (upper + (0.75f64).atan()).abs() < 1e-6,
        "upper end {upper}, expected −0.643501"
    );
    assert!(!k1.full_range);
    check_witnesses(&Planar3R, k1);
    // Eqs. 45–46 never vanish: K_2 and K_3 are the whole turn.
    for range in &ranges[1..] {
        assert!(
            range.full_range,
            "{} should keep its full range",
            range.joint
        );
    }
}

#[test]
fn planar_zero_gradient_sets_of_sec_6_1_1() {
    // ¹∇θ̂_1 = 0 at four {q2, q3} sets; two give an indefinite reduced Hessian, the third a
    // negative definite one (the upper bound of K_1), the fourth a positive definite one
    // (the lower bound).
    let a = (21.0f64).sqrt().atan2(2.0);
    let b = (0.75f64).atan();
    let sets = [
        (a - PI, PI, "indefinite"),
        (PI - a, PI, "indefinite"),
        (b - PI, 0.0, "negative"),
        (PI - b, 0.0, "positive"),
    ];
    let one = Joint::<3>::new(1).expect("joint 1");
    for (q2, q3, expected) in sets {
        let q = Config::<3>::new(0.3, q2, q3);
        let Swing::Regular { derivatives, .. } = Planar3R.swing_hessian(one, &q) else {
            panic!("θ̂_1 regular at {q:?}")
        };
        assert!(
            derivatives.gradient[1].abs() < 1e-12 && derivatives.gradient[2].abs() < 1e-12,
            "¹∇θ̂_1 = 0 at {q:?}"
        );
        let h = derivatives.hessian.fixed_view::<2, 2>(1, 1).into_owned();
        let eigen = h.symmetric_eigenvalues();
        let kind = match (eigen.min() > 0.0, eigen.max() < 0.0) {
            (true, _) => "positive",
            (_, true) => "negative",
            _ => "indefinite",
        };
        assert_eq!(
            kind, expected,
            "¹H(θ̂_1) at {{q2, q3}} = {{{q2}, {q3}}} has eigenvalues {eigen:?}"
        );
    }
}

#[test]
fn k1207i_ranges_are_table_5() {
    let ranges = joint_ranges(&K1207i, &RangeOptions::default()).expect("admissible");
    // Table 5, joint 2: [−2.2801, −1.2476] (the paper rounds one end and truncates the other).
    let k2 = &ranges[1];
    assert_eq!(k2.segments.len(), 1, "{k2:?}");
    assert!(
        (k2.segments[0].lower + 2.2801).abs() < 2e-4,
        "K_2 lower end {}",
        k2.segments[0].lower
    );
    assert!(
        (k2.segments[0].upper + 1.2476).abs() < 2e-4,
        "K_2 upper end {}",
        k2.segments[0].upper
    );
    // Table 5's K_2 upper end, converged: an independent 40-digit evaluation of the
    // boundary gives −1.2476675 (to the seven decimals given here); the range finder's
    // ends are Newton-converged, so a second sampling seed finds the same ends to 1e-9.
    assert!(
        (k2.segments[0].upper + 1.2476675).abs() < 1e-7,
        "Table 5 K_2 upper end {:.10}",
        k2.segments[0].upper
    );
    let reseeded = RangeOptions {
        seed: 0x0dd5_eed5,
        ..RangeOptions::default()
    };
    let again = joint_ranges(&K1207i, &reseeded).expect("admissible");
    for (a, b) in [
        (k2.segments[0].lower, again[1].segments[0].lower),
        (k2.segments[0].upper, again[1].segments[0].upper),
    ] {
        assert!(
            (a - b).abs() < 1e-9,
            "Table 5 K_2 ends {a:.12} and {b:.12} with another seed"
        );
    }
    // The witness of the lower end is Eq. 54's configuration, up to q1 (∂θ̂_2/∂q1 ≡ 0) and
    // q7 (which θ̂_2 ignores), to its two printed decimals.
    let eq54 = [-2.28, -3.13, -2.54, 3.29, -0.70];
    let witness = k2.segments[0]
        .lower_witness
        .unwrap_or_else(|| panic!("a witness for K_2's lower end"));
    for (k, expected) in eq54.iter().enumerate() {
        assert!(
            (witness[k + 1] - expected).abs() < 0.02,
            "Eq. 54 entry {}: {} vs {expected}",
            k + 2,
            witness[k + 1]
        );
    }
    // Joints 1 and 3–6 keep their Table 3 limits; joint 7 has none (Sec. 6.2.3).
    for k in [0usize, 2, 3, 4, 5] {
        let range = &ranges[k];
        let JointLimits::Range { lower, upper } = range.limits else {
            panic!("the K-1207i has limits")
        };
        assert!(
            range.full_range,
            "joint {} should keep its limits: {:?}",
            k + 1,
            range.segments
        );
        assert_eq!(
            (range.segments[0].lower, range.segments[0].upper),
            (lower, upper)
        );
    }
    assert!(ranges[6].segments.is_empty(), "K_7 is empty");
    for range in &ranges {
        check_witnesses(&K1207i, range);
    }
}

#[test]
fn ranges_do_not_depend_on_the_scale_of_masses_gravity_or_lengths() {
    // θ̂ is unchanged by a common scale of the masses, of gravity or of the lengths, so
    // K_i is too, at every extreme of the admissible ranges (swingarm::admissible).
    let nominal = ends(&ranges_of(&Planar3R));
    let ones = [1.0; 3];
    let arms = [
        ("masses 1e-6 kg", scaled_planar([1e-6; 3], 9.8, ones)),
        ("masses 1e6 kg", scaled_planar([1e6; 3], 9.8, ones)),
        ("gravity 1e-6", scaled_planar([10.0; 3], 1e-6, ones)),
        ("gravity 1e3", scaled_planar([10.0; 3], 1e3, ones)),
        ("lengths 1e-9 m", scaled_planar([10.0; 3], 9.8, [1e-9; 3])),
        ("lengths 1e3 m", scaled_planar([10.0; 3], 9.8, [1e3; 3])),
        ("all small", scaled_planar([1e-6; 3], 1e-6, [1e-9; 3])),
        ("all large", scaled_planar([1e6; 3], 1e3, [1e3; 3])),
    ];
    for (name, arm) in &arms {
        let found = ends(&ranges_of(arm));
        for ((full, segments), (nominal_full, nominal_segments)) in found.iter().zip(&nominal) {
            assert_eq!(full, nominal_full, "{name}: {found:?}");
            assert_eq!(segments.len(), nominal_segments.len(), "{name}: {found:?}");
            for (a, b) in segments.iter().zip(nominal_segments) {
                let close = (a.0 - b.0).abs() < 1e-7 && (a.1 - b.1).abs() < 1e-7;
                assert!(close, "{name}: {a:?} vs {b:?}");
            }
        }
    }
}

/// The arc of `φ_1` over a `n × n` grid of the planar arm's `(q2, q3)`: `(lower, upper)`
/// in `[0, 2π)`, the complement of the largest gap between sampled angles.
fn dense_k1(arm: &Reference<3>, n: usize) -> (f64, f64) {
    let one = Joint::<3>::new(1).expect("joint 1");
    let mut phis: Vec<f64> = Vec::with_capacity(n * n);
    for a in 0..n {
        for b in 0..n {
            let at = |k: usize| -PI + TAU * k as f64 / n as f64;
            let q = Config::<3>::new(0.0, at(a), at(b));
            if let Swing::Regular { angle, .. } = arm.swing_angle(one, &q) {
                phis.push(angle.rem_euclid(TAU));
            }
        }
    }
    phis.sort_by(f64::total_cmp);
    let count = phis.len();
    let gap = |k: usize| (phis[(k + 1) % count] - phis[k]).rem_euclid(TAU);
    let widest = (0..count)
        .max_by(|&a, &b| gap(a).total_cmp(&gap(b)))
        .unwrap_or(0);
    (phis[(widest + 1) % count], phis[widest])
}

#[test]
fn ranges_of_mixed_extremes_match_a_dense_sampling() {
    // Masses and lengths at opposite ends of their ranges in one arm: K_1 against the arc
    // a 600 × 600 grid of (q2, q3) covers, whose ends it must contain, to the grid's step.
    let ones = [1.0; 3];
    let arms = [
        (
            "masses 1e6, 1e-6, 1e6",
            scaled_planar([1e6, 1e-6, 1e6], 9.8, ones),
        ),
        (
            "masses 1e-6, 1e6, 1e-6",
            scaled_planar([1e-6, 1e6, 1e-6], 9.8, ones),
        ),
        (
            "lengths 1e3, 1e-9, 1",
            scaled_planar([10.0; 3], 9.8, [1e3, 1e-9, 1.0]),
        ),
        (
            "masses 1e6, 1e-6, 1e6 at 1e-6 gravity",
            scaled_planar([1e6, 1e-6, 1e6], 1e-6, ones),
        ),
    ];
    for (name, arm) in &arms {
        let (lower, upper) = dense_k1(arm, 600);
        let k1 = &ranges_of(arm)[0];
        assert!(
            !k1.full_range && k1.segments.len() == 1,
            "{name}: {:?}",
            ends(std::slice::from_ref(k1))
        );
        let found = (
            k1.segments[0].lower.rem_euclid(TAU),
            k1.segments[0].upper.rem_euclid(TAU),
        );
        let apart = |a: f64, b: f64| ((a - b + PI).rem_euclid(TAU) - PI).abs();
        assert!(
            apart(found.0, lower) < 2e-2 && apart(found.1, upper) < 2e-2,
            "{name}: K_1 = {found:?}, the grid covers [{lower}, {upper}]"
        );
        check_witnesses(arm, k1);
    }
}

#[test]
fn unusable_swing_angles_never_make_a_range_full() {
    // NaN swing angles on part of the box (q2 > 2, which holds one end of K_1), or NaN
    // derivatives everywhere (no refinement can run): K_1 stays an arc within the true
    // one, never the whole turn. K_2 and K_3 are whole turns; without derivatives no
    // refinement closes the widest gap between the sampled angles, so they are the arcs
    // the samples cover, short of full by less than 0.05 rad, and not called full.
    for spoil in [Spoil::ValueAbove2, Spoil::Derivatives] {
        let arm = Degraded {
            arm: Planar3R,
            spoil,
        };
        let ranges = ranges_of(&arm);
        let k1 = &ranges[0];
        assert!(
            !k1.full_range && k1.segments.len() == 1,
            "{spoil:?}: {:?}",
            ends(&ranges)
        );
        let (lower, upper) = (k1.segments[0].lower, k1.segments[0].upper);
        assert!(
            K1.0 - 1e-9 <= lower && upper <= K1.1 + 1e-9 && upper - lower > 1.0,
            "{spoil:?}: K_1 = [{lower}, {upper}] is not within [{}, {}]",
            K1.0,
            K1.1
        );
        for range in &ranges[1..] {
            let covered: f64 = range.segments.iter().map(|s| s.upper - s.lower).sum();
            match spoil {
                Spoil::ValueAbove2 => assert!(range.full_range, "{}", range.joint),
                Spoil::Derivatives => assert!(
                    !range.full_range && covered > TAU - 0.05,
                    "{}: {:?}",
                    range.joint,
                    ends(std::slice::from_ref(range))
                ),
            }
        }
    }
}

#[test]
fn chains_and_options_out_of_range_are_errors() {
    let mut chain = *Planar3R.chain();
    chain.links[0].limits = JointLimits::Range {
        lower: -1e9,
        upper: 1e9,
    };
    let wide = Reference::new("Wide", chain);
    let refused = joint_ranges(&wide, &RangeOptions::default());
    assert!(matches!(refused, Err(RangeError::Chain(_))), "{refused:?}");
    let message = refused.map(|_| ()).unwrap_err().to_string();
    assert!(
        message.contains("joint 1: limits") && message.contains("4pi"),
        "{message}"
    );
    for (options, name) in [
        (
            RangeOptions {
                samples: 0,
                ..RangeOptions::default()
            },
            "RangeOptions::samples",
        ),
        (
            RangeOptions {
                samples: usize::MAX,
                ..RangeOptions::default()
            },
            "RangeOptions::samples",
        ),
        (
            RangeOptions {
                starts: 0,
                ..RangeOptions::default()
            },
            "RangeOptions::starts",
        ),
    ] {
        match joint_ranges(&Planar3R, &options) {
            Err(RangeError::Parameter(p)) => assert_eq!(p.name, name),
            other => panic!("{options:?}: {other:?}"),
        }
    }
}
