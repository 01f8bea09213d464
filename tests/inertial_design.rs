//! The design query and the sweep (issue 19, §3) on the K-1207i: Table 5's `K_2` at no
//! payload, and Sec. 6.2.3's empty `K_7` made non-empty by moving link 7's centre of mass
//! off the joint's axis, the answer checked by `K_7` just short of it and at it.

#![allow(
    clippy::panic,
    clippy::unwrap_used,
    reason = "a test fails by panicking"
)]

use swingarm::inertial::design::{DesignOptions, Goal, design};
use swingarm::inertial::sweep::{range_of, sweep, values};
use swingarm::inertial::{Axis, Inertial, Inertials};
use swingarm::ranges::RangeOptions;
use swingarm::{Arm, Joint};

fn k1207i() -> Inertials<7> {
    Inertials::empty(*swingarm_generated::K1207i.chain())
}

fn options() -> RangeOptions {
    RangeOptions {
        samples: 1024,
        starts: 4,
        ..RangeOptions::default()
    }
}

#[test]
fn k2_grows_with_the_payload_from_table_5() {
    let points = sweep(
        &k1207i(),
        Inertial::PayloadMass,
        &values(0.0, 4.0, 2.0).unwrap(),
        &RangeOptions::default(),
    )
    .unwrap();
    let k2: Vec<(f64, f64)> = points
        .iter()
        .map(|p| (p.ranges[1].segments[0].lower, p.ranges[1].segments[0].upper))
        .collect();
    // Table 5: K_2 = [−2.2801, −1.2477] with the empty hand.
    assert!(
        (k2[0].0 - -2.2801).abs() < 1e-3 && (k2[0].1 - -1.2477).abs() < 1e-3,
        "{k2:?}"
    );
    for pair in k2.windows(2) {
        assert!(pair[1].0 < pair[0].0 && pair[1].1 > pair[0].1, "{k2:?}");
    }
    // K_7 stays empty: a payload at the flange's origin is on joint 7's axis.
    assert!(
        points
            .iter()
            .all(|p| p.ranges[6].segments.is_empty() && !p.ranges[6].full_range)
    );
}

#[test]
fn joint_7s_design_issue_is_answered_by_link_7s_centre_off_the_axis() {
    // Counting only configurations where gravity holds joint 7 with 0.1 N·m/rad: the
    // stiffness is m_7 d ‖ẑ_6 × g‖ (Eq. 11) for a centre d off the axis, at most
    // m_7 d · 9.8 when the axis is horizontal, so K_7 opens at d = 0.1 / (0.325 · 9.8).
    let arm = k1207i();
    let seven = Joint::<7>::new(7).unwrap();
    let parameter = Inertial::LinkCom(seven, Axis::X);
    let options = DesignOptions {
        ranges: options(),
        stiffness: 0.1,
        tolerance: 1e-3,
        ..DesignOptions::default()
    };
    let answer = design(&arm, seven, parameter, Goal::NonEmpty, &options)
        .unwrap()
        .unwrap();
    let expected = 0.1 / (0.325 * 9.8);
    assert!(
        (answer.change().abs() - expected).abs() < 0.01 * expected,
        "{} against {expected}",
        answer.change()
    );
    // K_7 at the answer and just short of it, recomputed.
    let at = range_of(
        &arm.with(parameter, answer.to).unwrap(),
        seven,
        &options.ranges,
        0.1,
    )
    .unwrap();
    assert!(at.full_range || !at.segments.is_empty(), "{at:?}");
    let short = answer.from + 0.99 * (answer.to - answer.from);
    let below = range_of(
        &arm.with(parameter, short).unwrap(),
        seven,
        &options.ranges,
        0.1,
    )
    .unwrap();
    assert!(!below.full_range && below.segments.is_empty(), "{below:?}");
    let below_answer = answer.below_range.unwrap();
    assert!(!below_answer.full_range && below_answer.segments.is_empty());
}

#[test]
fn the_design_query_refuses_what_it_cannot_search() {
    let arm = k1207i();
    let seven = Joint::<7>::new(7).unwrap();
    let bad = DesignOptions {
        stiffness: f64::NAN,
        ..DesignOptions::default()
    };
    assert!(design(&arm, seven, Inertial::PayloadMass, Goal::NonEmpty, &bad).is_err());
    let wide = Goal::Width(7.0);
    assert!(
        design(
            &arm,
            seven,
            Inertial::PayloadMass,
            wide,
            &DesignOptions::default()
        )
        .is_err()
    );
    assert!(values(0.0, 1e9, 1e-3).is_err());
    assert!(values(1.0, 0.0, 0.1).is_err());
    assert!(values(0.0, 1.0, 0.0).is_err());
    assert!(arm.with(Inertial::PayloadMass, -1.0).is_err());
}
