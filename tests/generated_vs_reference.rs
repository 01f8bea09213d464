//! The generated code of both bundled robots equals the numeric reference within 1e-10
//! (relative, with an absolute floor near zero) at 1000 pseudo-random configurations
//! within limits: every joint, every entry point, value, gradient and Hessian, and the
//! hand pose and Jacobian.

#![allow(clippy::panic, reason = "a test fails by panicking")]

mod common;

use common::{Sampler, close, reference};
use swingarm::{Arm, Config, Joint, Kinematics, Reference, Swing, SwingAngles};
use swingarm_generated::{K1207i, Planar3R};

const TOLERANCE: f64 = 1e-10;

fn same_swing<const N: usize, D>(
    what: &str,
    generated: &Swing<D>,
    reference: &Swing<D>,
    entries: impl Fn(&D) -> Vec<f64>,
) {
    match (generated, reference) {
        (
            Swing::Regular {
                angle: a,
                derivatives: da,
            },
            Swing::Regular {
                angle: b,
                derivatives: db,
            },
        ) => {
            assert!(
                close(*a, *b, TOLERANCE),
                "{what}: angle {a} vs reference {b}"
            );
            for (k, (x, y)) in entries(da).iter().zip(entries(db)).enumerate() {
                assert!(
                    close(*x, y, TOLERANCE),
                    "{what}: entry {k} is {x}, reference {y}"
                );
            }
        }
        (Swing::AxisAligned, Swing::AxisAligned) | (Swing::Inverted, Swing::Inverted) => {}
        _ => panic!(
            "{what}: generated {} vs reference {} differ in kind",
            kind(generated),
            kind(reference)
        ),
    }
}

fn kind<D>(swing: &Swing<D>) -> &'static str {
    match swing {
        Swing::Regular { .. } => "regular",
        Swing::AxisAligned => "axis-aligned",
        Swing::Inverted => "inverted",
    }
}

fn cross_check<const N: usize, A>(arm: &A, reference: &Reference<N>, seed: u64)
where
    A: Arm<N> + Kinematics<N> + SwingAngles<N>,
{
    assert_eq!(
        arm.chain(),
        reference.chain(),
        "the generated CHAIN is the description's"
    );
    let mut sampler = Sampler::new(seed);
    let limits = reference.chain().limits();
    for _ in 0..1000 {
        let q: Config<N> = sampler.config(&limits);
        let (values, gradients, hessians) = (
            arm.swing_angles(&q),
            arm.swing_gradients(&q),
            arm.swing_hessians(&q),
        );
        let expected = reference.swing_hessians(&q);
        for joint in Joint::<N>::all() {
            let i = joint.index();
            let what = |entry: &str| format!("{} {joint} {entry} at q = {q:?}", arm.name());
            let want = &expected[i];
            let want_gradient = want.map(|d| d.gradient);
            let want_value = want.map(|_| ());
            same_swing::<N, _>(&what("all values"), &values[i], &want_value, |_| Vec::new());
            same_swing::<N, _>(
                &what("one value"),
                &arm.swing_angle(joint, &q),
                &want_value,
                |_| Vec::new(),
            );
            same_swing::<N, _>(&what("all gradients"), &gradients[i], &want_gradient, |g| {
                g.iter().copied().collect()
            });
            same_swing::<N, _>(
                &what("one gradient"),
                &arm.swing_gradient(joint, &q),
                &want_gradient,
                |g| g.iter().copied().collect(),
            );
            let flat = |d: &swingarm::Derivatives<N>| {
                d.gradient.iter().chain(d.hessian.iter()).copied().collect()
            };
            same_swing::<N, _>(&what("all Hessians"), &hessians[i], want, flat);
            same_swing::<N, _>(
                &what("one Hessian"),
                &arm.swing_hessian(joint, &q),
                want,
                flat,
            );
        }
        let (pose, want) = (arm.hand_pose(&q), reference.hand_pose(&q));
        for (x, y) in pose
            .position
            .iter()
            .chain(pose.rotation.iter())
            .zip(want.position.iter().chain(want.rotation.iter()))
        {
            assert!(
                close(*x, *y, TOLERANCE),
                "{} hand pose at {q:?}: {x} vs {y}",
                arm.name()
            );
        }
        for (x, y) in arm.jacobian(&q).iter().zip(reference.jacobian(&q).iter()) {
            assert!(
                close(*x, *y, TOLERANCE),
                "{} Jacobian at {q:?}: {x} vs {y}",
                arm.name()
            );
        }
    }
}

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
