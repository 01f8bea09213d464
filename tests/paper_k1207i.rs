//! The K-1207i of Sec. 6.2 through the numeric reference: joint four (Sec. 6.2.1),
//! joint seven (Sec. 6.2.3) and the joint-two witnesses of Eqs. 53–54.

#![allow(clippy::panic, reason = "a test fails by panicking")]

mod common;

use std::f64::consts::{FRAC_PI_2, PI};

use common::{Sampler, reference};
use swingarm::{Arm, Config, Joint, Swing, SwingAngles};

const K1207I: &str = "k1207i.toml";

fn joint(number: usize) -> Joint<7> {
    Joint::new(number).expect("the K-1207i has seven joints")
}

/// Wraps an angle into `(−π, π]`.
fn wrap(angle: f64) -> f64 {
    let wrapped = angle.rem_euclid(2.0 * PI);
    if wrapped > PI {
        wrapped - 2.0 * PI
    } else {
        wrapped
    }
}

#[test]
fn joint_four_settles_at_minus_2_58_where_its_slope_in_q1_is_minus_one() {
    // Sec. 6.2.1, Eq. 50 with q1 = 3π/4: θ̂_4 = 0 at q4 = −2.58 (printed to two decimals),
    // and there ∂θ̂_4/∂q1 = −1 because the axes of joints 1 and 4 are parallel.
    let arm = reference::<7>(K1207I);
    let at =
        |q4: f64| Config::<7>::from([3.0 * PI / 4.0, -FRAC_PI_2, -FRAC_PI_2, q4, PI, 0.0, 0.0]);
    // ∂θ̂_4/∂q4 = −1 (Sec. 3.2), so θ̂_4 = θ̂_4|_{q4=0} − q4 and the root is one step away.
    let q4 = wrap(arm.swing_angle(joint(4), &at(0.0)).angle());
    assert!(
        (q4 - -2.58).abs() <= 0.005,
        "θ̂_4 = 0 at q4 = {q4}, the paper prints −2.58"
    );
    let swing = arm.swing_gradient(joint(4), &at(q4));
    assert!(
        swing.angle().abs() < 1e-12,
        "θ̂_4 = {} at the root",
        swing.angle()
    );
    let gradient = swing.gradient().expect("θ̂_4 is regular there");
    assert!(
        (gradient[0] + 1.0).abs() < 1e-12,
        "∂θ̂_4/∂q1 = {}, Sec. 6.2.1 says −1",
        gradient[0]
    );
    assert!(
        (gradient[3] + 1.0).abs() < 1e-12,
        "∂θ̂_4/∂q4 = {}",
        gradient[3]
    );
}

#[test]
fn joint_seven_swing_angle_is_identically_zero() {
    // Sec. 6.2.3: s*_6 is always parallel to ẑ_6, so Eq. 7 holds at every configuration.
    let arm = reference::<7>(K1207I);
    let mut sampler = Sampler::new(7);
    let limits = arm.chain().limits();
    for _ in 0..1000 {
        let q = sampler.config(&limits);
        let swing = arm.swing_hessian(joint(7), &q);
        assert_eq!(swing, Swing::AxisAligned, "q = {q:?}");
        assert_eq!(swing.angle(), 0.0);
    }
}

#[test]
fn eqs_53_and_54_zero_joint_two_within_their_printed_decimals() {
    // Sec. 6.2.3: q_upper (Eq. 53) and q_lower (Eq. 54) give θ̂_2 = 0. Printed to two
    // decimals, each entry may be off by 0.005, so |θ̂_2| may reach 0.005·‖∇θ̂_2‖₁ (plus a
    // tenth for curvature over that step) but no more.
    let arm = reference::<7>(K1207I);
    let upper = Config::<7>::from([0.0, -1.25, -6.27, -2.15, 3.29, -0.70, 0.0]);
    let lower = Config::<7>::from([0.0, -2.28, -3.13, -2.54, 3.29, -0.70, 0.0]);
    for (name, q) in [("Eq. 53", upper), ("Eq. 54", lower)] {
        let swing = arm.swing_gradient(joint(2), &q);
        let gradient = swing.gradient().expect("θ̂_2 is regular at the witnesses");
        let allowance = 0.005 * gradient.abs().sum() * 1.1;
        assert!(
            swing.angle().abs() <= allowance,
            "{name}: θ̂_2 = {} exceeds {allowance}",
            swing.angle()
        );
    }
}
