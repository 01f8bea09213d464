//! Cross-checks of compiled arms against the numeric reference: every joint, every
//! entry point, value, gradient and Hessian, and the hand pose and Jacobian, at 1000
//! pseudo-random configurations within limits, to 1e-10 (relative, with an absolute floor
//! near zero). Derivatives are held to 1e-10 times the conditioning of Eq. 8's quotient,
//! `c = max(1, ‖s*‖ ‖g‖ / |(u1, u2)|)` for the gradient and `c²` for the Hessian: near
//! Eq. 7 the rounding of either side is amplified so (a gradient entry the compiler proved
//! constant is exact, while the reference's is rounding divided by `|(u1, u2)|²`).

use swingarm::{Arm, Config, Joint, Kinematics, Reference, Swing, SwingAngles};

use super::{Sampler, close};

const TOLERANCE: f64 = 1e-10;

fn same_swing<const N: usize, D>(
    what: &str,
    generated: &Swing<D>,
    reference: &Swing<D>,
    tolerance: f64,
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
                    close(*x, y, tolerance),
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

/// Holds `arm` to `reference` at 1000 configurations drawn from `seed`.
pub fn cross_check<const N: usize, A>(arm: &A, reference: &Reference<N>, seed: u64)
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
            let (terms, want_terms) =
                (arm.swing_terms(joint, &q), reference.swing_terms(joint, &q));
            for (x, y) in [
                (terms.u1, want_terms.u1),
                (terms.u2, want_terms.u2),
                (terms.scale, want_terms.scale),
            ] {
                assert!(
                    close(x, y, TOLERANCE),
                    "{}: terms {terms:?} vs reference {want_terms:?}",
                    what("terms")
                );
            }
            let c = (want_terms.scale / want_terms.u1.hypot(want_terms.u2)).max(1.0);
            let (first, second) = (TOLERANCE * c, TOLERANCE * c * c);
            let want_gradient = want.map(|d| d.gradient);
            let want_value = want.map(|_| ());
            same_swing::<N, _>(&what("all values"), &values[i], &want_value, 0.0, |_| {
                Vec::new()
            });
            same_swing::<N, _>(
                &what("one value"),
                &arm.swing_angle(joint, &q),
                &want_value,
                0.0,
                |_| Vec::new(),
            );
            same_swing::<N, _>(
                &what("all gradients"),
                &gradients[i],
                &want_gradient,
                first,
                |g| g.iter().copied().collect(),
            );
            same_swing::<N, _>(
                &what("one gradient"),
                &arm.swing_gradient(joint, &q),
                &want_gradient,
                first,
                |g| g.iter().copied().collect(),
            );
            let flat = |d: &swingarm::Derivatives<N>| {
                d.gradient.iter().chain(d.hessian.iter()).copied().collect()
            };
            same_swing::<N, _>(&what("all Hessians"), &hessians[i], want, second, flat);
            same_swing::<N, _>(
                &what("one Hessian"),
                &arm.swing_hessian(joint, &q),
                want,
                second,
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
