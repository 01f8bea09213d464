//! Property tests (proptest) on random arms: random D-H parameters (exact ±π/2 and 0
//! twists among plain ones), masses, centres of mass and gravity, 2 to 8 joints, at random
//! configurations. The compiler's evaluation of its derived expressions (the arena's
//! values, finished by the runtime's `Swing::from_second_partials` exactly as generated
//! code finishes them) equals the numeric reference; its gradients equal central finite
//! differences of its swing angles; its Hessians are symmetric and equal finite
//! differences of its gradients; and entry `i` of `∇θ̂_i` is −1 wherever it is defined
//! (Sec. 3.2). Shrunk failures are kept in `proptest-regressions/random_arms.txt`.

#![allow(clippy::panic, reason = "a test fails by panicking")]

mod common;

use std::f64::consts::PI;

use proptest::prelude::*;
use proptest::test_runner::FileFailurePersistence;
use swingarm::{
    Config, Derivatives, FirstPartials, Joint, Kinematics, KnownEntries, SecondPartials, Swing,
    SwingAngles, Terms,
};
use swingarm_bridge::{WithDof, reference, with_dof};
use swingarm_codegen::derive::{Derivation, derive};
use swingarm_codegen::model::Model;

use common::close;
use common::random_arm::{ArmSpec, LinkSpec, Twist};

/// Held between the evaluator and the reference (relative, floor 1 near zero); for the
/// derivatives times the square of Eq. 8's conditioning, as in `tests/common/cross.rs`.
const AGREEMENT: f64 = 1e-9;
/// Central-difference step and the agreement expected of it.
const STEP: f64 = 1e-5;
const DIFFERENCE: f64 = 1e-5;
/// Configurations closer than this (distance of `θ̂` from π) to a degenerate case are
/// skipped for the finite differences, whose error grows there.
const MARGIN: f64 = 1e-3;
/// The same for Eq. 7: `|(u1, u2)| / (‖s*‖ ‖g‖)`, the sine of the angle between the
/// axis and `s*` or `g`. (The evaluator's terms are normalised, so the ratio is the sine
/// itself; it once divided unit-gravity terms by `‖g‖` as well, which for the usual
/// `‖g‖ = 9.8` skipped below about 1e-2.)
const AXIS_MARGIN: f64 = 1e-2;

fn twist() -> impl Strategy<Value = Twist> {
    prop_oneof![
        Just(Twist::Zero),
        Just(Twist::HalfTurnUp),
        Just(Twist::HalfTurnDown),
        (-3.0..3.0f64).prop_map(Twist::Radians),
    ]
}

fn length() -> impl Strategy<Value = f64> {
    prop_oneof![Just(0.0), -1.0..1.0f64]
}

fn link() -> impl Strategy<Value = LinkSpec> {
    let mass = prop_oneof![1 => Just(0.0), 4 => 0.1..10.0f64];
    let com = prop::array::uniform3(-0.5..0.5f64);
    (length(), length(), twist(), mass, com).prop_map(|(a, d, alpha, mass, com)| LinkSpec {
        a,
        d,
        alpha,
        mass,
        com,
    })
}

fn arm() -> impl Strategy<Value = ArmSpec> {
    let gravity = prop_oneof![
        Just([0.0, 9.8, 0.0]),
        Just([0.0, 0.0, 9.8]),
        Just([9.8, 0.0, 0.0]),
        prop::array::uniform3(-10.0..10.0f64)
            .prop_filter("non-zero", |g| g.iter().any(|&x| x.abs() > 0.1)),
    ];
    (prop::collection::vec(link(), 2..=8), gravity)
        .prop_map(|(links, gravity_up)| ArmSpec { links, gravity_up })
}

/// An arm with four configurations for it.
fn arm_and_configs() -> impl Strategy<Value = (ArmSpec, Vec<Vec<f64>>)> {
    arm().prop_flat_map(|spec| {
        let n = spec.links.len();
        let configs = prop::collection::vec(prop::collection::vec(-PI..PI, n), 4);
        (Just(spec), configs)
    })
}

/// The compiler's evaluation of its derived expressions at `q`.
struct Evaluator<'a> {
    d: &'a Derivation,
}

impl Evaluator<'_> {
    /// Joint `i`'s swing angle with gradient and Hessian, as generated code computes it:
    /// the arena's values of `u`, `s*` and their partials, finished by the runtime.
    fn swing<const N: usize>(&self, i: usize, q: &Config<N>) -> Swing<Derivatives<N>> {
        let v = self.d.arena.evaluate(q.as_slice());
        let joint = &self.d.joints[i];
        if joint.facts.swing_identically_zero {
            return Swing::AxisAligned;
        }
        let at = |id: swingarm_codegen::expr::Id| v[id.index()];
        let norm: f64 = joint.s_star.iter().map(|&s| at(s) * at(s)).sum();
        let terms = Terms {
            u1: at(joint.u1),
            u2: at(joint.u2),
            scale: norm.sqrt(),
        };
        let first = FirstPartials {
            u1: std::array::from_fn(|j| at(joint.first[j][0])),
            u2: std::array::from_fn(|j| at(joint.first[j][1])),
        };
        let second = SecondPartials {
            u1: std::array::from_fn(|j| std::array::from_fn(|k| at(joint.second[j][k][0]))),
            u2: std::array::from_fn(|j| std::array::from_fn(|k| at(joint.second[j][k][1]))),
        };
        let known: KnownEntries<N> = std::array::from_fn(|j| joint.facts.gradient_constant[j]);
        Swing::from_second_partials(terms, &first, &second, &known)
    }

    /// The hand position and rotation, and the Jacobian, row-major.
    fn kinematics(&self, q: &[f64]) -> Vec<f64> {
        let v = self.d.arena.evaluate(q);
        let d = self.d;
        let ids = d.position.iter().chain(d.rotation.iter().flatten());
        ids.chain(d.jacobian.iter().flatten())
            .map(|id| v[id.index()])
            .collect()
    }
}

/// The checks on one arm, with the joint count as a const generic.
struct Check<'a> {
    model: &'a Model,
    configs: &'a [Vec<f64>],
}

impl WithDof for Check<'_> {
    type Output = Result<(), TestCaseError>;

    fn run<const N: usize>(self) -> Self::Output {
        let Some(reference) = reference::<N>(self.model) else {
            return Err(TestCaseError::fail("the model has N joints"));
        };
        let d = derive(self.model).map_err(|e| TestCaseError::fail(e.to_string()))?;
        let evaluator = Evaluator { d: &d };
        for q in self.configs {
            let q = Config::<N>::from_column_slice(q);
            let pose = reference.hand_pose(&q);
            let jacobian = reference.jacobian(&q);
            let want: Vec<f64> = (pose.position.iter())
                .chain(pose.rotation.transpose().iter())
                .copied()
                .chain(jacobian.transpose().iter().copied())
                .collect();
            for (k, (x, y)) in evaluator
                .kinematics(q.as_slice())
                .iter()
                .zip(&want)
                .enumerate()
            {
                prop_assert!(
                    close(*x, *y, AGREEMENT),
                    "pose/Jacobian entry {k}: {x} vs reference {y} at {q:?}"
                );
            }
            for joint in Joint::<N>::all() {
                let ours = evaluator.swing(joint.index(), &q);
                let terms = reference.swing_terms(joint, &q);
                let c = (terms.scale / terms.u1.hypot(terms.u2)).max(1.0);
                let tolerance = AGREEMENT * c * c;
                agrees(
                    &ours,
                    &reference.swing_hessian(joint, &q),
                    tolerance,
                    joint,
                    &q,
                )?;
                if let Swing::Regular { derivatives, .. } = &ours {
                    prop_assert_eq!(
                        derivatives.gradient[joint.index()],
                        -1.0,
                        "Sec. 3.2 at {}",
                        joint
                    );
                    differences(&evaluator, joint, &q, derivatives)?;
                }
            }
        }
        Ok(())
    }
}

/// The evaluator's swing angle against the reference's: the same kind, the same numbers.
fn agrees<const N: usize>(
    ours: &Swing<Derivatives<N>>,
    reference: &Swing<Derivatives<N>>,
    tolerance: f64,
    joint: Joint<N>,
    q: &Config<N>,
) -> Result<(), TestCaseError> {
    match (ours, reference) {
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
            prop_assert!(
                close(*a, *b, AGREEMENT),
                "{joint}: angle {a} vs reference {b} at {q:?}"
            );
            let entries = |d: &Derivatives<N>| -> Vec<f64> {
                d.gradient.iter().chain(d.hessian.iter()).copied().collect()
            };
            for (k, (x, y)) in entries(da).iter().zip(entries(db)).enumerate() {
                prop_assert!(
                    close(*x, y, tolerance),
                    "{joint}: derivative entry {k} {x} vs reference {y} at {q:?}"
                );
            }
        }
        (Swing::AxisAligned, Swing::AxisAligned) | (Swing::Inverted, Swing::Inverted) => {}
        _ => prop_assert!(
            false,
            "{joint}: {ours:?} vs reference {reference:?} at {q:?}"
        ),
    }
    Ok(())
}

/// Central differences of the evaluator's angle and gradient against its gradient and
/// Hessian, away from the degenerate cases. Each is Richardson-extrapolated from steps
/// `STEP` and `STEP / 2` (`(4 D(h/2) − D(h)) / 3`, error of order `h⁴`): near Eq. 7 the
/// swing angle's higher derivatives grow as powers of the conditioning, and a plain
/// central difference's `h²` error then exceeds [`DIFFERENCE`] where the derivatives
/// themselves are right.
fn differences<const N: usize>(
    evaluator: &Evaluator<'_>,
    joint: Joint<N>,
    q: &Config<N>,
    derivatives: &Derivatives<N>,
) -> Result<(), TestCaseError> {
    let i = joint.index();
    let near_degenerate = |q: &Config<N>| match evaluator.swing(i, q) {
        Swing::Regular { angle, .. } => PI - angle.abs() < MARGIN,
        Swing::AxisAligned | Swing::Inverted | Swing::Invalid => true,
    };
    let pair = |j: usize, step: f64| {
        let mut e = Config::<N>::zeros();
        e[j] = step;
        (q + e, q - e)
    };
    let steps: Vec<[(Config<N>, Config<N>); 2]> = (0..N)
        .map(|j| [pair(j, STEP), pair(j, STEP / 2.0)])
        .collect();
    let conditioned = evaluator.d.joints[i].facts.swing_identically_zero
        || relative_norm(evaluator, i, q) < AXIS_MARGIN;
    if conditioned
        || near_degenerate(q)
        || steps
            .iter()
            .flatten()
            .any(|(p, m)| near_degenerate(p) || near_degenerate(m))
    {
        return Ok(());
    }
    let h = &derivatives.hessian;
    prop_assert!(
        (h - h.transpose()).abs().max() <= 1e-12 * (1.0 + h.abs().max()),
        "{joint}: Hessian not symmetric at {q:?}"
    );
    let richardson = |coarse: f64, fine: f64| (4.0 * fine - coarse) / 3.0;
    for (j, [(plus, minus), (half_plus, half_minus)]) in steps.iter().enumerate() {
        let swing = |p: &Config<N>| evaluator.swing(i, p);
        let (up, down) = (swing(plus), swing(minus));
        let (half_up, half_down) = (swing(half_plus), swing(half_minus));
        let slope = richardson(
            (up.angle() - down.angle()) / (2.0 * STEP),
            (half_up.angle() - half_down.angle()) / STEP,
        );
        let g = derivatives.gradient[j];
        prop_assert!(
            close(slope, g, DIFFERENCE),
            "{joint}: ∂/∂q{} is {g}, central difference {slope} at {q:?}",
            j + 1
        );
        let (Some(gu), Some(gd), Some(hu), Some(hd)) = (
            up.gradient(),
            down.gradient(),
            half_up.gradient(),
            half_down.gradient(),
        ) else {
            return Err(TestCaseError::fail("regular near a regular configuration"));
        };
        for k in 0..N {
            let curvature = richardson((gu[k] - gd[k]) / (2.0 * STEP), (hu[k] - hd[k]) / STEP);
            prop_assert!(
                close(curvature, h[(k, j)], DIFFERENCE),
                "{joint}: H[{}][{}] is {}, difference of the gradient {curvature} at {q:?}",
                k + 1,
                j + 1,
                h[(k, j)]
            );
        }
    }
    Ok(())
}

/// `|(u1, u2)| / (‖s*‖ ‖g‖)` of joint `i` at `q`: the sine Eq. 7 measures.
fn relative_norm<const N: usize>(evaluator: &Evaluator<'_>, i: usize, q: &Config<N>) -> f64 {
    let v = evaluator.d.arena.evaluate(q.as_slice());
    let joint = &evaluator.d.joints[i];
    let norm: f64 = joint
        .s_star
        .iter()
        .map(|&s| v[s.index()] * v[s.index()])
        .sum();
    let scale = norm.sqrt();
    let r = v[joint.u1.index()].hypot(v[joint.u2.index()]);
    if scale > 0.0 { r / scale } else { 0.0 }
}

proptest! {
    #![proptest_config(ProptestConfig {
        cases: 100,
        failure_persistence: Some(Box::new(FileFailurePersistence::Direct("proptest-regressions/random_arms.txt"))),
        ..ProptestConfig::default()
    })]

    #[test]
    fn the_compilers_evaluation_equals_the_reference((spec, configs) in arm_and_configs()) {
        let model = spec.model("RandomArm");
        let check = Check { model: &model, configs: &configs };
        with_dof(model.dof(), check).unwrap_or_else(|| Err(TestCaseError::fail("2 to 8 joints")))?;
    }
}
