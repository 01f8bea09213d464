//! Run-time inertial parameters (issue 19, §5), for every bundled arm: the parameterised
//! generated code equals the numeric reference of the arm with the same parameter values
//! (the payload merged into the hand, the links' masses and centres of mass set) at 1000
//! configurations × 20 parameter sets, every entry point and order; the partials by the
//! parameters equal Richardson-extrapolated central differences; the generated gravity
//! regressor equals the runtime's, and `Y(q) · π` the gravity torque of the recursive
//! Newton–Euler dynamics and of the generated terms (`−u_i1`, Eq. 4); and the fixed-value
//! entry points are those of the parameters' defaults.

#![allow(clippy::panic, reason = "a test fails by panicking")]

mod common;

use common::cross::agree;
use common::{Sampler, close, reference};
use swingarm::dynamics::{DynamicsError, gravity_regressor, gravity_torques, moments};
use swingarm::inertial::{Inertial, Inertials};
use swingarm::{
    Arm, Carry, Chain, Config, Joint, Kinematics, ParameterError, Payload, Reference, SwingAngles,
    SwingState,
};
use swingarm_generated::{
    K1207i, K1207iParameterised, K1207iParams, Panda, PandaParameterised, PandaParams, Planar3R,
    Planar3RParameterised, Planar3RParams, UR5, UR5Parameterised, UR5Params, XArm7,
    XArm7Parameterised, XArm7Params,
};

/// `values_with_into` with the parameters as scalars.
type Values<const N: usize, const P: usize> =
    fn(&[f64; P], &[f64; N], &mut [f64; N]) -> [SwingState; N];

/// `parameter_gradients_into` with the parameters as scalars, the partials into a vector.
type Partials<const N: usize, const P: usize> =
    fn(&[f64; P], &[f64; N], &mut [f64; N], &mut Vec<f64>) -> [SwingState; N];

/// One bundled arm's parameterised form, through the same functions for every arm: its
/// parameters as the scalars of `NAMES`, the flat arrays as vectors.
struct Bundled<A, F, const N: usize, const P: usize> {
    file: &'static str,
    names: [&'static str; P],
    defaults: [f64; P],
    /// The fixed-value arm.
    fixed: F,
    arm: fn([f64; P]) -> Result<A, ParameterError>,
    values: Values<N, P>,
    partials: Partials<N, P>,
    regressor: fn(&[f64; N], &mut Vec<f64>) -> Result<(), DynamicsError>,
}

macro_rules! bundled {
    ($fixed:ident, $params:ident, $value:ident, $n:literal, $p:literal, $file:literal) => {
        Bundled::<$value, $fixed, $n, $p> {
            file: $file,
            names: $params::NAMES,
            defaults: $params::DEFAULT.to_array(),
            fixed: $fixed,
            arm: |values| $value::new($params::from_array(values)),
            values: |values, q, theta| {
                $fixed::values_with_into(&$params::from_array(*values), q, theta)
            },
            partials: |values, q, theta, out| {
                let mut gradient = [0.0; $n * $p];
                let params = $params::from_array(*values);
                let states = $fixed::parameter_gradients_into(&params, q, theta, &mut gradient);
                *out = gradient.to_vec();
                states
            },
            regressor: |q, out| {
                let mut regressor = [0.0; $n * 4 * $n];
                let answer = $fixed::gravity_regressor_into(q, &mut regressor);
                *out = regressor.to_vec();
                answer
            },
        }
    };
}

/// Every bundled arm, each checked by `check`.
macro_rules! every_arm {
    ($check:ident) => {
        $check(&bundled!(
            Planar3R,
            Planar3RParams,
            Planar3RParameterised,
            3,
            8,
            "planar3r.toml"
        ));
        $check(&bundled!(
            K1207i,
            K1207iParams,
            K1207iParameterised,
            7,
            4,
            "k1207i.toml"
        ));
        $check(&bundled!(
            Panda,
            PandaParams,
            PandaParameterised,
            7,
            8,
            "panda.toml"
        ));
        $check(&bundled!(
            UR5,
            UR5Params,
            UR5Parameterised,
            6,
            8,
            "ur5.toml"
        ));
        $check(&bundled!(
            XArm7,
            XArm7Params,
            XArm7Parameterised,
            7,
            8,
            "xarm7.toml"
        ));
    };
}

/// Parameter set `k` of 20: the defaults (the empty hand), a payload on the hand's z axis
/// (on joint `N`'s axis for the K-1207i: θ̂_7 then degenerate at run time, Eq. 7), a
/// payload of a microgram, and random ones: payloads up to 5 kg within 0.2 m of the
/// hand's origin, link masses up to twice their file's, centres of mass within 0.1 m of
/// the file's.
fn parameter_set<const P: usize>(
    k: usize,
    names: &[&str; P],
    defaults: &[f64; P],
    sampler: &mut Sampler,
) -> [f64; P] {
    core::array::from_fn(|p| {
        let (name, default) = (names[p], defaults[p]);
        match (k, name) {
            (0, _) => default,
            (1, "payload_mass") => 2.0,
            (1, "payload_com.z") => 0.1,
            (2, "payload_mass") => 1e-6,
            (1 | 2, _) => default,
            (_, "payload_mass") => sampler.between(0.0, 5.0),
            (_, "payload_com.z") => sampler.between(-0.1, 0.3),
            (_, name) if name.starts_with("payload_com") => sampler.between(-0.2, 0.2),
            (_, name) if name.ends_with("_mass") => default * sampler.between(0.0, 2.0),
            _ => default + sampler.between(-0.1, 0.1),
        }
    })
}

/// The reference arm with `values`: the description's chain with each parameter set
/// through the runtime's [`Inertials`], the payload merged into the hand.
fn expected<const N: usize, const P: usize>(
    file: &str,
    names: &[&str; P],
    values: &[f64; P],
) -> Reference<N> {
    let base = reference::<N>(file);
    let mut inertials = Inertials::empty(*base.chain());
    for (name, &value) in names.iter().zip(values) {
        let parameter = Inertial::<N>::parse(name).unwrap_or_else(|e| panic!("{name}: {e}"));
        inertials = (inertials.with(parameter, value)).unwrap_or_else(|e| panic!("{e}"));
    }
    Reference::new(base.name(), inertials.loaded())
}

fn matches_the_reference<A, F, const N: usize, const P: usize>(arm: &Bundled<A, F, N, P>)
where
    A: Arm<N> + Kinematics<N> + SwingAngles<N>,
{
    let mut sampler = Sampler::new(19);
    for k in 0..20 {
        let values = parameter_set(k, &arm.names, &arm.defaults, &mut sampler);
        let ours = (arm.arm)(values).unwrap_or_else(|e| panic!("{}: {e}", arm.file));
        let theirs = expected::<N, P>(arm.file, &arm.names, &values);
        assert_eq!(
            ours.chain(),
            theirs.chain(),
            "{} set {k}: the chain carries the parameters",
            arm.file
        );
        agree(&ours, &theirs, 1207 + k as u64, 1e-10);
    }
}

#[test]
fn parameterised_arms_match_the_reference_with_the_same_parameters() {
    every_arm!(matches_the_reference);
}

#[test]
fn the_k1207i_carries_a_payload_as_the_reference_does() {
    let mut sampler = Sampler::new(19);
    let mut expected = reference::<7>("k1207i.toml");
    let mut arm = K1207iParameterised::default();
    assert_eq!(
        arm.chain(),
        &K1207i::CHAIN,
        "the defaults are the fixed arm"
    );
    for k in 0..20 {
        let held = Payload::point(
            sampler.between(0.0, 5.0),
            [sampler.between(-0.2, 0.2), 0.0, sampler.between(-0.1, 0.3)],
        );
        arm.carry(held).unwrap_or_else(|e| panic!("{e}"));
        expected.carry(held).unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(arm.payload(), &held);
        assert_eq!(
            arm.chain(),
            expected.chain(),
            "set {k}: the chain carries it"
        );
    }
    agree(&arm, &expected, 1207, 1e-10);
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

fn partials_equal_differences<A, F, const N: usize, const P: usize>(arm: &Bundled<A, F, N, P>)
where
    A: Arm<N>,
{
    const STEP: f64 = 1e-4;
    let mut sampler = Sampler::new(7);
    let limits = reference::<N>(arm.file).chain().limits();
    let angles = |values: &[f64; P], q: &[f64; N]| {
        let mut theta = [0.0; N];
        let states = (arm.values)(values, q, &mut theta);
        (states, theta)
    };
    let mut checked = 0;
    for round in 0..200 {
        let mut values = parameter_set(3 + round % 17, &arm.names, &arm.defaults, &mut sampler);
        for (value, name) in values.iter_mut().zip(&arm.names) {
            if name.ends_with("_mass") {
                *value = value.max(0.5);
            }
        }
        let q: [f64; N] = sampler.config(&limits).into();
        let (mut theta, mut gradient) = ([0.0; N], Vec::new());
        let states = (arm.partials)(&values, &q, &mut theta, &mut gradient);
        let (_, expected) = angles(&values, &q);
        for (a, b) in theta.iter().zip(&expected) {
            assert!(
                close(*a, *b, 1e-14),
                "{}: the angles of values_with_into: {a} {b}",
                arm.file
            );
        }
        for p in 0..P {
            let moved = |h: f64| {
                let mut v = values;
                v[p] += h;
                angles(&v, &q)
            };
            let (up, down, half_up, half_down) = (
                moved(STEP),
                moved(-STEP),
                moved(STEP / 2.0),
                moved(-STEP / 2.0),
            );
            for i in 0..N {
                let regular = [&up, &down, &half_up, &half_down].iter().all(|(s, t)| {
                    s[i] == SwingState::Regular && (std::f64::consts::PI - t[i].abs()) > 1e-3
                });
                if states[i] != SwingState::Regular || !regular {
                    continue;
                }
                let coarse = (up.1[i] - down.1[i]) / (2.0 * STEP);
                let fine = (half_up.1[i] - half_down.1[i]) / STEP;
                let slope = (4.0 * fine - coarse) / 3.0;
                let g = gradient[P * i + p];
                assert!(
                    close(slope, g, 1e-6),
                    "{}: ∂θ̂_{}/∂{} is {g}, central difference {slope} at {q:?}, {values:?}",
                    arm.file,
                    i + 1,
                    arm.names[p]
                );
                checked += 1;
            }
        }
    }
    assert!(
        checked > 200 * N * P / 2,
        "{}: {checked} partials checked",
        arm.file
    );
}

#[test]
fn parameter_partials_equal_central_differences() {
    every_arm!(partials_equal_differences);
}

/// `Y(q) · π` for `chain`'s links (a payload is merged into the hand).
fn torques<const N: usize>(y: &[f64], chain: &Chain<N>) -> [f64; N] {
    core::array::from_fn(|i| {
        (chain.links.iter().enumerate())
            .map(|(l, link)| {
                let pi = moments(link.mass, link.com);
                (0..4)
                    .map(|k| y[4 * N * i + 4 * l + k] * pi[k])
                    .sum::<f64>()
            })
            .sum()
    })
}

fn regressor_gives_the_gravity_torque<A, F, const N: usize, const P: usize>(
    arm: &Bundled<A, F, N, P>,
) where
    A: Arm<N> + SwingAngles<N>,
{
    let mut sampler = Sampler::new(4);
    let limits = reference::<N>(arm.file).chain().limits();
    let mut y = Vec::new();
    assert!((arm.regressor)(&[f64::NAN; N], &mut y).is_err());
    assert!(
        y.iter().all(|&x| x == 0.0),
        "{}: zeros when not finite",
        arm.file
    );
    for round in 0..100 {
        let values = parameter_set(3 + round % 17, &arm.names, &arm.defaults, &mut sampler);
        let loaded = (arm.arm)(values).unwrap_or_else(|e| panic!("{}: {e}", arm.file));
        let chain = loaded.chain();
        let q: Config<N> = sampler.config(&limits);
        (arm.regressor)(&q.into(), &mut y).unwrap_or_else(|e| panic!("{}: {e}", arm.file));
        let runtime = gravity_regressor(chain, &q).unwrap_or_else(|e| panic!("{e}"));
        for (l, link) in runtime.links.iter().enumerate() {
            for (i, row) in link.iter().enumerate() {
                for (k, &want) in row.iter().enumerate() {
                    let got = y[4 * N * i + 4 * l + k];
                    assert!(
                        close(got, want, 1e-12),
                        "{}: Y[{i}][{}] is {got}, the runtime's {want} at {q:?}",
                        arm.file,
                        4 * l + k
                    );
                }
            }
        }
        let rnea = gravity_torques(chain, &q).unwrap_or_else(|e| panic!("{e}"));
        for (i, tau) in torques(&y, chain).into_iter().enumerate() {
            let joint = Joint::<N>::new(i + 1).unwrap_or_else(|| panic!("joint {}", i + 1));
            let generated = -loaded.swing_terms(joint, &q).u1;
            for (what, want) in [("the dynamics'", rnea[i]), ("−u_i1's", generated)] {
                assert!(
                    close(tau, want, 1e-10),
                    "{}: Y·π at joint {} is {tau}, {what} {want} at {q:?}, {values:?}",
                    arm.file,
                    i + 1
                );
            }
        }
    }
}

#[test]
fn the_regressor_gives_the_gravity_torque() {
    every_arm!(regressor_gives_the_gravity_torque);
}

fn defaults_are_the_fixed_arm<A, F, const N: usize, const P: usize>(arm: &Bundled<A, F, N, P>)
where
    A: Arm<N> + SwingAngles<N>,
    F: Arm<N> + SwingAngles<N>,
{
    let mut sampler = Sampler::new(1);
    let ours = (arm.arm)(arm.defaults).unwrap_or_else(|e| panic!("{}: {e}", arm.file));
    assert_eq!(ours.chain(), arm.fixed.chain(), "{}", arm.file);
    let limits = arm.fixed.chain().limits();
    for _ in 0..100 {
        let q: Config<N> = sampler.config(&limits);
        let (fixed, parameterised) = (arm.fixed.swing_hessians(&q), ours.swing_hessians(&q));
        for (a, b) in fixed.iter().zip(&parameterised) {
            match (a, b) {
                (
                    swingarm::Swing::Regular { angle: x, .. },
                    swingarm::Swing::Regular { angle: y, .. },
                ) => assert!(close(*x, *y, 1e-12), "{}: {x} vs {y} at {q:?}", arm.file),
                (a, b) => assert_eq!(
                    std::mem::discriminant(a),
                    std::mem::discriminant(b),
                    "{} at {q:?}",
                    arm.file
                ),
            }
        }
    }
}

#[test]
fn the_default_parameters_give_the_fixed_value_entry_points() {
    every_arm!(defaults_are_the_fixed_arm);
}
