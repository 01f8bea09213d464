//! The planar arm of Sec. 6.1 through the numeric reference: Eq. 47 and the gradients of
//! Eqs. 44–46 and 49, at many configurations.

#![allow(clippy::panic, reason = "a test fails by panicking")]

mod common;

use common::{Sampler, close, reference};
use swingarm::{Arm, Config, Joint, Swing, SwingAngles};

const PLANAR: &str = "planar3r.toml";

fn joint(number: usize) -> Joint<3> {
    Joint::new(number).expect("the planar arm has three joints")
}

/// Configurations in which every swing angle is regular (the hanging direction is not
/// straight above the distal mass), drawn reproducibly.
fn configurations(count: usize) -> Vec<Config<3>> {
    let arm = reference::<3>(PLANAR);
    let mut sampler = Sampler::new(47);
    let limits = arm.chain().limits();
    (0..count).map(|_| sampler.config(&limits)).collect()
}

#[test]
fn swing_angle_of_joint_one_is_eq_47() {
    let arm = reference::<3>(PLANAR);
    for q in configurations(1000) {
        let (q1, q12, q123) = (q[0], q[0] + q[1], q[0] + q[1] + q[2]);
        let u1 = -(5.0 * q1.cos() + 3.0 * q12.cos() + q123.cos());
        let u2 = -(5.0 * q1.sin() + 3.0 * q12.sin() + q123.sin());
        let eq47 = u1.atan2(u2);
        let swing = arm.swing_angle(joint(1), &q);
        assert!(
            close(swing.angle(), eq47, 1e-12),
            "q = {q:?}: {} vs Eq. 47 {eq47}",
            swing.angle()
        );
    }
}

/// Eq. 49's full gradient of `θ̂_1`; Eq. 44 is its last two entries (`¹∇θ̂_1`).
fn eq49(q: &Config<3>) -> [f64; 3] {
    let (c2, c3, c23) = (q[1].cos(), q[2].cos(), (q[1] + q[2]).cos());
    let den = 35.0 + 30.0 * c2 + 6.0 * c3 + 10.0 * c23;
    [
        -1.0,
        (-10.0 - 15.0 * c2 - 6.0 * c3 - 5.0 * c23) / den,
        (-1.0 - 3.0 * c3 - 5.0 * c23) / den,
    ]
}

#[test]
fn gradients_are_eqs_44_to_46_and_49() {
    let arm = reference::<3>(PLANAR);
    let mut checked = 0;
    for q in configurations(1000) {
        let gradients = arm.swing_gradients(&q);
        let (c3,) = (q[2].cos(),);
        // Eq. 45: ²∇θ̂_2 = [−1, (−1 − 3cos q3)/(10 + 6cos q3)] for (q1, q3).
        let eq45 = [-1.0, -1.0, (-1.0 - 3.0 * c3) / (10.0 + 6.0 * c3)];
        // Eq. 46: ³∇θ̂_3 = [−1, −1] for (q1, q2).
        let eq46 = [-1.0, -1.0, -1.0];
        for (swing, expected, name) in [
            (&gradients[0], eq49(&q), "Eqs. 44/49"),
            (&gradients[1], eq45, "Eq. 45"),
            (&gradients[2], eq46, "Eq. 46"),
        ] {
            let Swing::Regular { derivatives, .. } = swing else {
                continue;
            };
            for k in 0..3 {
                assert!(
                    close(derivatives[k], expected[k], 1e-12),
                    "{name} entry {} at q = {q:?}: {} vs {}",
                    k + 1,
                    derivatives[k],
                    expected[k]
                );
            }
            checked += 1;
        }
    }
    assert!(
        checked > 2900,
        "too few regular swing angles checked: {checked}"
    );
}

#[test]
fn hanging_arm_has_zero_swing_angles() {
    // Links hanging straight down along −y: the natural configuration of Sec. 6.1.3.
    let arm = reference::<3>(PLANAR);
    let q = Config::<3>::new(-std::f64::consts::FRAC_PI_2, 0.0, 0.0);
    for swing in arm.swing_angles(&q) {
        assert!(swing.angle().abs() < 1e-15, "{swing:?}");
    }
}

#[test]
fn upright_arm_is_inverted_and_has_no_gradient() {
    let arm = reference::<3>(PLANAR);
    let q = Config::<3>::new(std::f64::consts::FRAC_PI_2, 0.0, 0.0);
    let swing = arm.swing_hessian(joint(1), &q);
    assert_eq!(swing, Swing::Inverted);
    assert_eq!(swing.angle(), std::f64::consts::PI);
    assert!(swing.gradient().is_none() && swing.hessian().is_none());
}
