//! Post-failure joint ranges (Sec. 5.1): the planar arm's K_1 (Sec. 6.1.1) and the
//! zero-gradient sets that bound it, and Table 5 of the K-1207i (Sec. 6.2).

#![allow(clippy::panic, reason = "a test fails by panicking")]

use std::f64::consts::PI;

use swingarm::ranges::{JointRange, RangeOptions, joint_ranges};
use swingarm::{Config, Joint, JointLimits, Swing, SwingAngles};
use swingarm_generated::{K1207i, Planar3R};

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
