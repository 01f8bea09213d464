//! Run-time inertial parameters (issue 19, §5): the parameterised generated code equals
//! the numeric reference carrying the same payload at 1000 configurations × 20 parameter
//! sets, every entry point and order; the partials by the parameters equal
//! Richardson-extrapolated central differences; and the fixed-value entry points are
//! those of the parameters' defaults.

#![allow(clippy::panic, reason = "a test fails by panicking")]

mod common;

use common::cross::agree;
use common::{Sampler, close, reference};
use swingarm::{Arm, Carry, Config, Payload, SwingAngles, SwingState};
use swingarm_generated::{K1207i, K1207iParameterised, K1207iParams};

/// Parameter set `k` of 20: the empty hand, payloads on joint 7's axis (θ̂_7 then
/// degenerate at run time, Eq. 7) and payloads of up to 5 kg off it.
fn payload(k: usize, sampler: &mut Sampler) -> Payload {
    match k {
        0 => Payload::NONE,
        1 => Payload::point(2.0, [0.0, 0.0, 0.1]),
        2 => Payload::point(1e-6, [0.0, 0.0, 0.0]),
        _ => Payload::point(
            sampler.between(0.0, 5.0),
            [
                sampler.between(-0.2, 0.2),
                sampler.between(-0.2, 0.2),
                sampler.between(-0.1, 0.3),
            ],
        ),
    }
}

#[test]
fn parameterised_k1207i_matches_the_reference_carrying_the_same_payload() {
    let mut sampler = Sampler::new(19);
    let mut expected = reference::<7>("k1207i.toml");
    let mut arm = K1207iParameterised::default();
    assert_eq!(
        arm.chain(),
        &K1207i::CHAIN,
        "the defaults are the fixed arm"
    );
    for k in 0..20 {
        let held = payload(k, &mut sampler);
        arm.carry(held).unwrap_or_else(|e| panic!("{e}"));
        expected.carry(held).unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(arm.payload(), &held);
        assert_eq!(
            arm.chain(),
            expected.chain(),
            "set {k}: the chain carries it"
        );
        agree(&arm, &expected, 1207 + k as u64, 1e-10);
    }
}

#[test]
fn a_payload_off_the_axis_gives_joint_seven_a_swing_angle() {
    // Sec. 6.2.3: with the empty hand s*_6 ∥ ẑ_6 and θ̂_7 ≡ 0; a payload off joint 7's
    // axis gives it a swing angle, which is classified at run time.
    let q = Config::<7>::from([0.3, -1.1, -2.0, -0.7, 1.3, -0.4, 0.9]);
    let empty = K1207i::values_with(&K1207iParams::DEFAULT, &q);
    assert!(matches!(empty[6], swingarm::Swing::AxisAligned));
    let held = K1207iParams {
        payload_mass: 2.0,
        payload_com: [0.05, 0.0, 0.1],
    };
    let angles = K1207i::values_with(&held, &q);
    assert!(matches!(angles[6], swingarm::Swing::Regular { .. }));
    let mut arm = K1207iParameterised::default();
    assert!(arm.carry(Payload::point(f64::NAN, [0.0; 3])).is_err());
    assert!(
        K1207iParameterised::new(K1207iParams {
            payload_mass: -1.0,
            ..K1207iParams::DEFAULT
        })
        .is_err()
    );
    assert_eq!(
        arm.payload(),
        &Payload::NONE,
        "a refused payload is not held"
    );
}

#[test]
fn parameter_partials_equal_central_differences() {
    const STEP: f64 = 1e-4;
    let mut sampler = Sampler::new(7);
    let limits = K1207i::CHAIN.limits();
    let angles = |p: &K1207iParams, q: &[f64; 7]| {
        let mut theta = [0.0; 7];
        let states = K1207i::values_with_into(p, q, &mut theta);
        (states, theta)
    };
    let mut checked = 0;
    for round in 0..200 {
        let held = payload(3 + round % 17, &mut sampler);
        let params = K1207iParams {
            payload_mass: held.mass.max(0.5),
            payload_com: held.com,
        };
        let q: [f64; 7] = sampler.config(&limits).into();
        let (mut theta, mut gradient) = ([0.0; 7], [0.0; 28]);
        let states = K1207i::parameter_gradients_into(&params, &q, &mut theta, &mut gradient);
        let (_, values) = angles(&params, &q);
        for (a, b) in theta.iter().zip(&values) {
            assert!(
                close(*a, *b, 1e-14),
                "the angles of values_with_into: {a} {b}"
            );
        }
        let base = params.to_array();
        for p in 0..4 {
            let moved = |h: f64| {
                let mut v = base;
                v[p] += h;
                angles(&K1207iParams::from_array(v), &q)
            };
            let (up, down, half_up, half_down) = (
                moved(STEP),
                moved(-STEP),
                moved(STEP / 2.0),
                moved(-STEP / 2.0),
            );
            for i in 0..7 {
                let regular = [&up, &down, &half_up, &half_down].iter().all(|(s, t)| {
                    s[i] == SwingState::Regular && (std::f64::consts::PI - t[i].abs()) > 1e-3
                });
                if states[i] != SwingState::Regular || !regular {
                    continue;
                }
                let coarse = (up.1[i] - down.1[i]) / (2.0 * STEP);
                let fine = (half_up.1[i] - half_down.1[i]) / STEP;
                let slope = (4.0 * fine - coarse) / 3.0;
                let g = gradient[4 * i + p];
                assert!(
                    close(slope, g, 1e-6),
                    "∂θ̂_{}/∂{} is {g}, central difference {slope} at {q:?}, {params:?}",
                    i + 1,
                    K1207iParams::NAMES[p]
                );
                checked += 1;
            }
        }
    }
    assert!(checked > 4000, "{checked} partials checked");
}

#[test]
fn the_default_parameters_give_the_fixed_value_entry_points() {
    let mut sampler = Sampler::new(1);
    let limits = K1207i::CHAIN.limits();
    let arm = K1207iParameterised::default();
    for _ in 0..100 {
        let q: Config<7> = sampler.config(&limits);
        let (fixed, ours) = (K1207i.swing_hessians(&q), arm.swing_hessians(&q));
        for (a, b) in fixed.iter().zip(&ours) {
            match (a, b) {
                (
                    swingarm::Swing::Regular { angle: x, .. },
                    swingarm::Swing::Regular { angle: y, .. },
                ) => assert!(close(*x, *y, 1e-12)),
                (a, b) => assert_eq!(std::mem::discriminant(a), std::mem::discriminant(b)),
            }
        }
    }
}
