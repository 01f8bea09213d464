//! Properties of the numeric reference on both bundled robots: entry i of ∇θ̂_i is −1
//! (Sec. 3.2), derivatives agree with central finite differences, Hessians are symmetric,
//! all-joint and one-joint entry points agree, and the Jacobian is the derivative of the
//! hand pose.

#![allow(clippy::panic, reason = "a test fails by panicking")]

mod common;

use common::{Sampler, close, reference};
use swingarm::{Arm, Config, Joint, Kinematics, Reference, Swing, SwingAngles};

/// Central difference step: error O(h²) ≈ 1e-10 against rounding O(ε/h) ≈ 1e-11.
const H: f64 = 1e-5;

fn configurations<const N: usize>(arm: &Reference<N>, seed: u64, count: usize) -> Vec<Config<N>> {
    let mut sampler = Sampler::new(seed);
    let limits = arm.chain().limits();
    (0..count).map(|_| sampler.config(&limits)).collect()
}

fn nudged<const N: usize>(q: &Config<N>, k: usize, by: f64) -> Config<N> {
    let mut q = *q;
    q[k] += by;
    q
}

/// Checks every property at `count` configurations and returns how many regular
/// swing angles were checked.
fn check_arm<const N: usize>(arm: &Reference<N>, seed: u64, count: usize) -> usize {
    let mut regular = 0;
    for q in configurations(arm, seed, count) {
        let all = arm.swing_hessians(&q);
        for joint in Joint::<N>::all() {
            let swing = &all[joint.index()];
            assert_eq!(
                *swing,
                arm.swing_hessian(joint, &q),
                "{joint} at {q:?}: all-joint and one-joint differ"
            );
            assert_eq!(swing.angle(), arm.swing_angle(joint, &q).angle());
            let Swing::Regular { angle, derivatives } = swing else {
                continue;
            };
            regular += 1;
            let (g, h) = (&derivatives.gradient, &derivatives.hessian);
            // First- and second-order dual numbers round differently, so agree to 1e-13.
            let first = arm.swing_gradient(joint, &q);
            let first = first
                .gradient()
                .unwrap_or_else(|| panic!("{joint} regular at {q:?}"));
            assert!(
                (first - g).abs().max() < 1e-13,
                "{joint} at {q:?}: gradients differ"
            );
            // Sec. 3.2: element i of ∇θ̂_i is −1.
            assert!(
                (g[joint.index()] + 1.0).abs() < 1e-12,
                "{joint} at {q:?}: ∂θ̂_i/∂q_i = {}",
                g[joint.index()]
            );
            assert!(
                (h - h.transpose()).abs().max() < 1e-9,
                "{joint}: Hessian not symmetric at {q:?}"
            );
            for k in 0..N {
                let (plus, minus) = (
                    arm.swing_gradient(joint, &nudged(&q, k, H)),
                    arm.swing_gradient(joint, &nudged(&q, k, -H)),
                );
                let (Some(gp), Some(gm)) = (plus.gradient(), minus.gradient()) else {
                    continue;
                };
                let mut dtheta = plus.angle() - minus.angle();
                if dtheta.abs() > std::f64::consts::PI {
                    continue; // the step crossed θ̂ = ±π
                }
                dtheta /= 2.0 * H;
                assert!(
                    close(g[k], dtheta, 1e-6),
                    "{joint} ∂/∂q{}: {} vs difference {dtheta} at {q:?} (θ̂ = {angle})",
                    k + 1,
                    g[k]
                );
                for j in 0..N {
                    let difference = (gp[j] - gm[j]) / (2.0 * H);
                    assert!(
                        close(h[(j, k)], difference, 1e-5),
                        "{joint} H[{},{}]: {} vs difference {difference} at {q:?}",
                        j + 1,
                        k + 1,
                        h[(j, k)]
                    );
                }
            }
        }
    }
    regular
}

#[test]
fn planar_arm_derivatives() {
    let arm = reference::<3>("planar3r.toml");
    assert!(check_arm(&arm, 3, 200) >= 590);
}

#[test]
fn k1207i_derivatives() {
    let arm = reference::<7>("k1207i.toml");
    // Joint 7 is axis-aligned everywhere, the other six regular almost everywhere.
    assert!(check_arm(&arm, 1207, 150) >= 890);
}

/// The Jacobian against central differences of the hand position (rows 0–2) and of the
/// hand rotation, `Ṙ Rᵀ = [ω]×` (rows 3–5).
fn check_jacobian<const N: usize>(arm: &Reference<N>, seed: u64) {
    for q in configurations(arm, seed, 100) {
        let jacobian = arm.jacobian(&q);
        for k in 0..N {
            let (plus, minus) = (
                arm.hand_pose(&nudged(&q, k, H)),
                arm.hand_pose(&nudged(&q, k, -H)),
            );
            let velocity = (plus.position - minus.position) / (2.0 * H);
            let spin = (plus.rotation - minus.rotation) / (2.0 * H)
                * arm.hand_pose(&q).rotation.transpose();
            let omega = [spin[(2, 1)], spin[(0, 2)], spin[(1, 0)]];
            for r in 0..3 {
                assert!(
                    close(jacobian[(r, k)], velocity[r], 1e-7),
                    "J[{},{}] at {q:?}",
                    r + 1,
                    k + 1
                );
                assert!(
                    close(jacobian[(r + 3, k)], omega[r], 1e-7),
                    "J[{},{}] at {q:?}",
                    r + 4,
                    k + 1
                );
            }
        }
    }
}

#[test]
fn jacobians_are_derivatives_of_the_hand_pose() {
    check_jacobian(&reference::<3>("planar3r.toml"), 17);
    check_jacobian(&reference::<7>("k1207i.toml"), 18);
}

#[test]
fn planar_hand_reaches_three_metres() {
    let arm = reference::<3>("planar3r.toml");
    let pose = arm.hand_pose(&Config::<3>::zeros());
    assert_eq!(pose.position, nalgebra::Vector3::new(3.0, 0.0, 0.0));
}
