//! The compiler's cost on general spatial chains grows polynomially in the joint count,
//! asserted on the sizes of its stages (never on time), and its structural facts on them
//! are the ones the exhaustive canonical form decides.

#![allow(clippy::expect_used, reason = "test harness")]

use swingarm_bench::chain;
use swingarm_codegen::Model;
use swingarm_codegen::describe::urdf::{UrdfOptions, parse};
use swingarm_codegen::trig::{
    self, MAX_EXPANDED_TERMS, TRAIN_TOLERANCE, joint_facts, swing_polynomials,
};

fn model(joints: usize) -> Model {
    let text = chain::urdf(joints);
    parse(
        &text,
        &format!("chain{joints}.urdf"),
        &UrdfOptions::default(),
    )
    .expect("the generated chain is a valid URDF")
    .model
}

#[test]
fn facts_on_trains_are_those_of_the_expansion() {
    for joints in 2..=6 {
        let model = model(joints);
        let decided = trig::facts(&model);
        let expanded = swing_polynomials(&model);
        for (joint, (facts, terms)) in decided.iter().zip(&expanded).enumerate() {
            let mut expected = joint_facts(joint, joints, terms);
            // The conditioning is a sampled number, evaluated once on trains and once on
            // the expansion: equal to rounding; every decided fact exactly.
            let (a, b) = (facts.conditioning, expected.conditioning);
            assert!(
                (a - b).abs() <= 1e-12 * a.abs().max(b.abs()).max(1e-300),
                "{joints} joints, joint {}: conditioning {a:e} against {b:e}",
                joint + 1
            );
            expected.conditioning = facts.conditioning;
            assert_eq!(facts, &expected, "{joints} joints, joint {}", joint + 1);
            // Sec. 3.2: a revolute joint's own entry is −1, proven on every general chain.
            assert!(
                facts.self_slope_is_minus_one,
                "{joints} joints, joint {}",
                joint + 1
            );
            assert!(!facts.swing_identically_zero);
        }
    }
}

/// The sizes of one derivation's stages.
struct Sizes {
    /// Coefficients stored in the trains of every joint's `u_i1`, `u_i2`.
    train_entries: usize,
    /// Nodes of the expression arena.
    arena_nodes: usize,
    /// Operations of the flat all-joint Hessian entry point, as emitted.
    hessian_operations: usize,
}

fn sizes(joints: usize) -> Sizes {
    let model = model(joints);
    let train_entries = (trig::swing_trains(&model).iter())
        .map(|t| t.u1.entries() + t.u2.entries())
        .sum();
    let derivation = swingarm_codegen::derive(&model).expect("the general chain derives");
    for (joint, (facts, terms)) in (derivation.facts().iter())
        .zip(&derivation.canonical.physical)
        .enumerate()
    {
        // Proven on the trains at every size: the facts the expansion cannot afford.
        assert!(
            facts.self_slope_is_minus_one,
            "{joints} joints, joint {}",
            joint + 1
        );
        assert_eq!(facts.gradient_constant[joint], Some(-1.0));
        for p in [&terms.u1, &terms.u2].into_iter().flatten() {
            assert!(p.len() <= MAX_EXPANDED_TERMS);
        }
    }
    let hessian = (derivation.statistics().into_iter())
        .find(|s| s.name == "hessians_into")
        .expect("a flat Hessian entry point");
    Sizes {
        train_entries,
        arena_nodes: derivation.arena.len(),
        hessian_operations: hessian.operations.emitted,
    }
}

#[test]
fn stages_grow_polynomially_to_twelve_joints() {
    let (six, twelve) = (sizes(6), sizes(12));
    // Each train has one matrix of at most 3 · 4 · 4 coefficients per joint: 2n trains of
    // n joints, quadratic in n (the expansion of joint 1's u alone has about 3ⁿ/2 terms).
    assert!(
        twelve.train_entries <= 2 * 12 * 12 * 48,
        "{}",
        twelve.train_entries
    );
    // Doubling the joints multiplies the arena and the all-joint Hessian (n³ entries) by
    // at most 2³; exponential growth of the old expansion was 3⁶ = 729 times.
    assert!(
        twelve.arena_nodes <= 8 * six.arena_nodes,
        "arena: {} nodes at 6 joints, {} at 12",
        six.arena_nodes,
        twelve.arena_nodes
    );
    assert!(
        twelve.hessian_operations <= 8 * six.hessian_operations,
        "Hessian: {} operations at 6 joints, {} at 12",
        six.hessian_operations,
        twelve.hessian_operations
    );
    // Joint 1 of a general 12-joint chain is beyond what the canonical form expands.
    let model = model(12);
    let expansions = trig::swing_expansions(&model);
    assert!(expansions[0].u1.is_none() && expansions[0].u2.is_none());
}

/// The zero test separates by orders of magnitude on a 12-joint chain: an exact identity
/// (Sec. 3.2's `∂u_i1/∂q_i + u_i2 ≡ 0`) leaves rounding of about `1e-16` of the scale, a
/// quantity that does not vanish keeps a share near 1, and the tolerance lies between.
#[test]
fn zero_tests_have_margins_on_both_sides() {
    let model = model(12);
    for (i, t) in trig::swing_trains(&model).iter().enumerate() {
        let identity = t.u1.diff(i).add(&t.u2);
        let residual = identity.norm() / identity.magnitude_norm();
        assert!(
            residual < 1e-4 * TRAIN_TOLERANCE,
            "joint {}: {residual:e}",
            i + 1
        );
        let share = t.u1.norm() / t.u1.magnitude_norm();
        assert!(share > 1e6 * TRAIN_TOLERANCE, "joint {}: {share:e}", i + 1);
    }
}

/// Formulas of a general 12-joint chain name what they do not expand, and still print the
/// facts proven on trains (`∂θ̂_1/∂q1 = -1`).
#[test]
fn formulas_of_a_long_chain_say_what_is_not_expanded() {
    use swingarm_codegen::formulas::{Style, formulas};
    let text = formulas(&model(12), Some(0), Style::Text).expect("the chain's formulas");
    let note = format!("more than {MAX_EXPANDED_TERMS} terms, not expanded");
    assert!(text.contains(&format!("(Eq. 4; {note})")), "{text}");
    assert!(text.contains(&format!("s*_x: {note}\n")), "{text}");
    assert!(text.contains("∂θ̂_1/∂q1 = -1\n"), "{text}");
}
