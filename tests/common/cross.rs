//! Cross-checks of compiled arms against the numeric reference: every joint, every
//! entry point, value, gradient and Hessian, and the hand pose and Jacobian, at 1000
//! pseudo-random configurations within limits, to 1e-10 (relative, with an absolute floor
//! near zero); and at configurations that are not finite (NaN or an infinity in each
//! joint), `Swing::Invalid` from every swing-angle entry point of both.

use swingarm::{Arm, Config, Joint, Kinematics, Reference, Swing, SwingAngles};

use super::{Sampler, close};

const TOLERANCE: f64 = 1e-10;

fn same_swing<const N: usize, D>(
    (tolerance, conditioning): (f64, f64),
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
                close(*a, *b, tolerance),
                "{what}: angle {a} vs reference {b}"
            );
            // Derivatives are compared norm-wise, relative to their largest entry and to
            // the conditioning of Eq. 8's quotient, (|s*|·|g|)² / (u1² + u2²): near a
            // degenerate configuration it amplifies the rounding of u and its partials.
            let (ours, theirs) = (entries(da), entries(db));
            let scale = theirs.iter().fold(conditioning, |m, y| m.max(y.abs()));
            for (k, (x, y)) in ours.iter().zip(&theirs).enumerate() {
                assert!(
                    (x - y).abs() <= tolerance * scale,
                    "{what}: entry {k} is {x}, reference {y} (largest entry {scale})"
                );
            }
        }
        (Swing::AxisAligned, Swing::AxisAligned)
        | (Swing::Inverted, Swing::Inverted)
        | (Swing::Invalid, Swing::Invalid) => {}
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
        Swing::Invalid => "invalid",
    }
}

/// `q` with joint `k` (zero-based) set to each value that is not finite.
fn not_finite<const N: usize>(q: Config<N>) -> impl Iterator<Item = Config<N>> {
    (0..N).flat_map(move |k| {
        [f64::NAN, f64::INFINITY, f64::NEG_INFINITY].map(|x| {
            let mut bad = q;
            bad[k] = x;
            bad
        })
    })
}

/// Every swing-angle entry point of `arm` answers `Invalid` for every joint of a
/// configuration that is not finite, as the reference `reference` does.
pub fn invalid_everywhere<const N: usize, A>(arm: &A, q: Config<N>)
where
    A: Arm<N> + SwingAngles<N>,
{
    for bad in not_finite(q) {
        let what = |entry: &str| format!("{} {entry} at q = {bad:?}", arm.name());
        let all = [arm.swing_angles(&bad).map(|s| s.state())]
            .into_iter()
            .chain([arm.swing_gradients(&bad).map(|s| s.state())])
            .chain([arm.swing_hessians(&bad).map(|s| s.state())]);
        for states in all {
            assert!(
                states.iter().all(|s| *s == swingarm::SwingState::Invalid),
                "{}: {states:?}",
                what("all joints")
            );
        }
        for joint in Joint::<N>::all() {
            for swing in [
                arm.swing_angle(joint, &bad).state(),
                arm.swing_gradient(joint, &bad).state(),
                arm.swing_hessian(joint, &bad).state(),
            ] {
                assert_eq!(
                    swing,
                    swingarm::SwingState::Invalid,
                    "{}",
                    what("one joint")
                );
            }
        }
    }
}

/// Holds `arm` to `reference` at 1000 configurations drawn from `seed`, to 1e-10.
pub fn cross_check<const N: usize, A>(arm: &A, reference: &Reference<N>, seed: u64)
where
    A: Arm<N> + Kinematics<N> + SwingAngles<N>,
{
    assert_eq!(
        arm.chain(),
        reference.chain(),
        "the generated CHAIN is the description's"
    );
    agree(arm, reference, seed, TOLERANCE);
}

/// Holds `arm` to `reference` (any other arm with the same joints) at 1000
/// configurations within `reference`'s limits drawn from `seed`, to `tolerance`: swing
/// terms, values, gradients and Hessians of every joint from every entry point, the hand
/// pose and the Jacobian.
pub fn agree<const N: usize, A, B>(arm: &A, reference: &B, seed: u64, tolerance: f64)
where
    A: Arm<N> + Kinematics<N> + SwingAngles<N>,
    B: Arm<N> + Kinematics<N> + SwingAngles<N>,
{
    let mut sampler = Sampler::new(seed);
    let limits = reference.chain().limits();
    for round in 0..1000 {
        let q: Config<N> = sampler.config(&limits);
        if round == 0 {
            invalid_everywhere(arm, q);
            invalid_everywhere(reference, q);
        }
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
                    close(x, y, tolerance),
                    "{}: terms {terms:?} vs reference {want_terms:?}",
                    what("terms")
                );
            }
            let u2 = want_terms.u1 * want_terms.u1 + want_terms.u2 * want_terms.u2;
            let conditioning = (want_terms.scale * want_terms.scale / u2).clamp(1.0, 1e12);
            let want_gradient = want.map(|d| d.gradient);
            let want_value = want.map(|_| ());
            same_swing::<N, _>(
                (tolerance, conditioning),
                &what("all values"),
                &values[i],
                &want_value,
                |_| Vec::new(),
            );
            same_swing::<N, _>(
                (tolerance, conditioning),
                &what("one value"),
                &arm.swing_angle(joint, &q),
                &want_value,
                |_| Vec::new(),
            );
            same_swing::<N, _>(
                (tolerance, conditioning),
                &what("all gradients"),
                &gradients[i],
                &want_gradient,
                |g| g.iter().copied().collect(),
            );
            same_swing::<N, _>(
                (tolerance, conditioning),
                &what("one gradient"),
                &arm.swing_gradient(joint, &q),
                &want_gradient,
                |g| g.iter().copied().collect(),
            );
            let flat = |d: &swingarm::Derivatives<N>| {
                d.gradient.iter().chain(d.hessian.iter()).copied().collect()
            };
            same_swing::<N, _>(
                (tolerance, conditioning),
                &what("all Hessians"),
                &hessians[i],
                want,
                flat,
            );
            same_swing::<N, _>(
                (tolerance, conditioning),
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
                close(*x, *y, tolerance),
                "{} hand pose at {q:?}: {x} vs {y}",
                arm.name()
            );
        }
        for (x, y) in arm.jacobian(&q).iter().zip(reference.jacobian(&q).iter()) {
            assert!(
                close(*x, *y, tolerance),
                "{} Jacobian at {q:?}: {x} vs {y}",
                arm.name()
            );
        }
    }
}
