//! The flat entry points of generated code (`values_into`, `gradients_into`,
//! `hessians_into`) equal the numeric reference within 1e-10 at 1000 configurations per
//! bundled robot, write every entry of their arrays (they start as NaN here), and agree
//! with the `Swing`-returning entry points on which joints are regular.

#![allow(clippy::panic, reason = "a test fails by panicking")]

mod common;

use common::{Sampler, close, reference};
use swingarm::{Arm, Config, Reference, SwingAngles, SwingState};
use swingarm_generated::{K1207i, Planar3R};

const TOLERANCE: f64 = 1e-10;

/// `values_into`.
type Values<const N: usize> = fn(&[f64; N], &mut [f64; N]) -> [SwingState; N];
/// `gradients_into`.
type Gradients<const N: usize, const NN: usize> =
    fn(&[f64; N], &mut [f64; N], &mut [f64; NN]) -> [SwingState; N];
/// `hessians_into`.
type Hessians<const N: usize, const NN: usize, const NNN: usize> =
    fn(&[f64; N], &mut [f64; N], &mut [f64; NN], &mut [f64; NNN]) -> [SwingState; N];

/// The three flat entry points of one arm.
struct Flat<const N: usize, const NN: usize, const NNN: usize> {
    values: Values<N>,
    gradients: Gradients<N, NN>,
    hessians: Hessians<N, NN, NNN>,
}

fn check<const N: usize, const NN: usize, const NNN: usize>(
    flat: &Flat<N, NN, NNN>,
    reference: &Reference<N>,
    seed: u64,
) {
    let mut sampler = Sampler::new(seed);
    let limits = reference.chain().limits();
    for _ in 0..1000 {
        let q: Config<N> = sampler.config(&limits);
        let plain: [f64; N] = q.into();
        let expected = reference.swing_hessians(&q);
        let (mut theta, mut gradient, mut hessian) =
            ([f64::NAN; N], [f64::NAN; NN], [f64::NAN; NNN]);
        let states = (flat.hessians)(&plain, &mut theta, &mut gradient, &mut hessian);
        let (mut theta1, mut gradient1) = ([f64::NAN; N], [f64::NAN; NN]);
        let states1 = (flat.gradients)(&plain, &mut theta1, &mut gradient1);
        let mut theta0 = [f64::NAN; N];
        let states0 = (flat.values)(&plain, &mut theta0);
        assert_eq!(states, states1, "gradients_into and hessians_into at {q:?}");
        assert_eq!(states, states0, "values_into and hessians_into at {q:?}");
        // Each entry point shares its own subexpressions, so they agree to rounding.
        let agree = |a: &[f64], b: &[f64]| a.iter().zip(b).all(|(x, y)| close(*x, *y, TOLERANCE));
        assert!(agree(&theta, &theta1), "θ̂ of gradients_into at {q:?}");
        assert!(agree(&theta, &theta0), "θ̂ of values_into at {q:?}");
        assert!(agree(&gradient, &gradient1), "gradients_into at {q:?}");
        for (i, want) in expected.iter().enumerate() {
            let joint = i + 1;
            // Near Eq. 7 (|u| ≪ ‖s*‖‖g‖) the reference's dual numbers lose digits as
            // (‖s*‖‖g‖/|u|)²; the tolerance follows.
            let terms = reference.swing_terms(
                swingarm::Joint::<N>::all()
                    .nth(i)
                    .unwrap_or_else(|| unreachable!()),
                &q,
            );
            let condition = (terms.scale / terms.u1.hypot(terms.u2)).powi(2).max(1.0);
            let tolerance = TOLERANCE * condition;
            assert_eq!(states[i], want.state(), "joint {joint}'s state at {q:?}");
            assert!(
                close(theta[i], want.angle(), TOLERANCE),
                "joint {joint}: θ̂ {} vs reference {} at {q:?}",
                theta[i],
                want.angle()
            );
            let row = &gradient[N * i..N * (i + 1)];
            let block = &hessian[N * N * i..N * N * (i + 1)];
            match want.derivatives() {
                Some(d) => {
                    for j in 0..N {
                        assert!(
                            close(row[j], d.gradient[j], tolerance),
                            "joint {joint}: ∂θ̂/∂q_{} = {} vs reference {} at {q:?}",
                            j + 1,
                            row[j],
                            d.gradient[j]
                        );
                        for k in 0..N {
                            assert!(
                                close(block[N * j + k], d.hessian[(j, k)], tolerance),
                                "joint {joint}: ∂²θ̂/∂q_{}∂q_{} = {} vs reference {} at {q:?}",
                                j + 1,
                                k + 1,
                                block[N * j + k],
                                d.hessian[(j, k)]
                            );
                        }
                    }
                }
                None => {
                    assert!(
                        row.iter().chain(block).all(|&x| x == 0.0),
                        "joint {joint} is not regular: its derivatives are written as 0"
                    );
                }
            }
        }
    }
}

#[test]
fn flat_k1207i_entry_points_match_the_reference() {
    let flat = Flat {
        values: K1207i::values_into,
        gradients: K1207i::gradients_into,
        hessians: K1207i::hessians_into,
    };
    check(&flat, &reference::<7>("k1207i.toml"), 7);
}

#[test]
fn flat_planar_entry_points_match_the_reference() {
    let flat = Flat {
        values: Planar3R::values_into,
        gradients: Planar3R::gradients_into,
        hessians: Planar3R::hessians_into,
    };
    check(&flat, &reference::<3>("planar3r.toml"), 3);
}

#[test]
fn flat_entry_points_write_zeros_for_joint_seven_of_the_k1207i() {
    // θ̂_7 ≡ 0 (Sec. 6.2.3): axis-aligned everywhere, its rows written as zeros.
    let (mut theta, mut gradient, mut hessian) = ([f64::NAN; 7], [f64::NAN; 49], [f64::NAN; 343]);
    let states = K1207i::hessians_into(&[0.3; 7], &mut theta, &mut gradient, &mut hessian);
    assert_eq!(states[6], SwingState::AxisAligned);
    assert_eq!(theta[6], 0.0);
    assert!(
        gradient[42..]
            .iter()
            .chain(&hessian[294..])
            .all(|&x| x == 0.0)
    );
}
