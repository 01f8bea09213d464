//! The formulas printer: the paper's Eqs. 44–49 for the planar arm of Sec. 6.1, the
//! structural facts of both bundled robots, degenerate arms, and insta snapshots of the
//! text and LaTeX formulas of every bundled robot.
//!
//! Sign convention: the factor divided out of `u_i1`, `u_i2` (and out of each numerator
//! and denominator) is always positive, so every sign is the paper's. Like the paper, an
//! Atan2 argument whose terms are all negative is written `-(…)` (Eq. 47) and a numerator
//! term by term (Eqs. 44, 49). The strings below are the paper's equations in the
//! printer's spelling (`15cos(q2)` for `15 cos(q_2)`), in the paper's term order.

#![allow(clippy::panic, reason = "a test fails by panicking")]

use std::path::Path;

use swingarm_codegen::formulas::{Entry, Form, JointFormulas, Style};
use swingarm_codegen::trig::{JointFacts, facts, swing_polynomials};
use swingarm_codegen::{Errors, Model, load, parse_toml};

/// The formulas of a model whose numbers derive (every one here does).
fn formulas(model: &Model, joint: Option<usize>, style: Style) -> String {
    swingarm_codegen::formulas::formulas(model, joint, style)
        .unwrap_or_else(|e| panic!("{}: {e}", model.name))
}

/// Every joint's formulas of a model whose numbers derive.
fn joint_formulas(model: &Model) -> Vec<JointFormulas> {
    swingarm_codegen::formulas::joint_formulas(model)
        .unwrap_or_else(|e| panic!("{}: {e}", model.name))
}

/// The bundled description `file`.
fn robot(file: &str) -> Result<Model, Errors> {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../robots")
        .join(file);
    Ok(load(&path)?.model)
}

/// Eq. 44's (and Eq. 49's) second and third entries: `∂θ̂_1/∂q2` and `∂θ̂_1/∂q3`.
const EQ44_Q2: &str =
    "(-10 - 15cos(q2) - 6cos(q3) - 5cos(q2 + q3)) / (35 + 30cos(q2) + 6cos(q3) + 10cos(q2 + q3))";
const EQ44_Q3: &str =
    "(-1 - 3cos(q3) - 5cos(q2 + q3)) / (35 + 30cos(q2) + 6cos(q3) + 10cos(q2 + q3))";

#[test]
fn eq47_swing_angle_of_joint_one() -> Result<(), Errors> {
    let planar = joint_formulas(&robot("planar3r.toml")?);
    assert_eq!(planar[0].form, Form::Expanded);
    assert_eq!(
        planar[0].swing(Style::Text),
        "Atan2[-(5cos(q1) + 3cos(q1 + q2) + cos(q1 + q2 + q3)), \
         -(5sin(q1) + 3sin(q1 + q2) + sin(q1 + q2 + q3))]"
    );
    // u_11 = −49(5cos(q1) + …): 9.8 m/s² times the 5 kg·m of each half link.
    assert!((planar[0].factor - 49.0).abs() < 1e-12);
    Ok(())
}

#[test]
fn eq44_reduced_gradient_of_joint_one() -> Result<(), Errors> {
    let planar = joint_formulas(&robot("planar3r.toml")?);
    assert_eq!(planar[0].reduced_entries(Style::Text), [EQ44_Q2, EQ44_Q3]);
    // The product to sum makes q1 cancel out of the denominator.
    for (_, entry) in planar[0].reduced_gradient() {
        let Entry::Ratio { denominator, .. } = entry else {
            unreachable!("Eq. 44's entries are ratios, found {entry:?}")
        };
        assert!(!denominator.depends_on(0), "{denominator:?}");
    }
    assert_eq!(
        planar[0].entry(1, Style::Latex),
        "\\frac{-10 - 15 \\cos(q_2) - 6 \\cos(q_3) - 5 \\cos(q_2 + q_3)}\
         {35 + 30 \\cos(q_2) + 6 \\cos(q_3) + 10 \\cos(q_2 + q_3)}"
    );
    Ok(())
}

#[test]
fn eq45_reduced_gradient_of_joint_two() -> Result<(), Errors> {
    let planar = joint_formulas(&robot("planar3r.toml")?);
    assert_eq!(
        planar[1].reduced_entries(Style::Text),
        ["-1", "(-1 - 3cos(q3)) / (10 + 6cos(q3))"]
    );
    Ok(())
}

#[test]
fn eq46_reduced_gradient_of_joint_three() -> Result<(), Errors> {
    let planar = joint_formulas(&robot("planar3r.toml")?);
    assert_eq!(planar[2].reduced_entries(Style::Text), ["-1", "-1"]);
    assert_eq!(planar[2].gradient, [const { Entry::Constant(-1.0) }; 3]);
    Ok(())
}

#[test]
fn eq49_gradient_of_joint_one() -> Result<(), Errors> {
    let planar = joint_formulas(&robot("planar3r.toml")?);
    let gradient: Vec<String> = (0..3).map(|j| planar[0].entry(j, Style::Text)).collect();
    assert_eq!(gradient, ["-1", EQ44_Q2, EQ44_Q3]);
    Ok(())
}

/// `∂/∂q_j Atan2[u1, u2]` by central differences of the canonical `u`.
fn finite_difference(model: &Model, joint: usize, j: usize, q: &[f64]) -> f64 {
    let terms = &swing_polynomials(model)[joint];
    let theta = |q: &[f64]| terms.u1.eval(q).atan2(terms.u2.eval(q));
    let h = 1e-6;
    let (mut plus, mut minus) = (q.to_vec(), q.to_vec());
    plus[j] += h;
    minus[j] -= h;
    (theta(&plus) - theta(&minus)) / (2.0 * h)
}

#[test]
fn gradients_agree_with_finite_differences() -> Result<(), Errors> {
    for file in ["planar3r.toml", "k1207i.toml"] {
        let model = robot(file)?;
        let q: Vec<f64> = (0..model.dof()).map(|j| 0.4 - 0.9 * j as f64).collect();
        for joint in joint_formulas(&model) {
            for (j, entry) in joint.gradient.iter().enumerate() {
                let value = match entry {
                    Entry::Constant(c) => *c,
                    Entry::Ratio {
                        numerator,
                        denominator,
                    } => numerator.eval(&q) / denominator.eval(&q),
                    Entry::Quotient { .. } => continue,
                };
                let expected = finite_difference(&model, joint.joint, j, &q);
                assert!(
                    (value - expected).abs() < 1e-6,
                    "{file}: ∂θ̂_{}/∂q{} = {value}, finite differences {expected}",
                    joint.joint + 1,
                    j + 1
                );
            }
        }
    }
    Ok(())
}

/// `[Some(c) or None]` per joint.
fn constants(facts: &JointFacts) -> Vec<Option<f64>> {
    facts.gradient_constant.clone()
}

#[test]
fn planar_arm_facts() -> Result<(), Errors> {
    let facts = facts(&robot("planar3r.toml")?);
    for f in &facts {
        assert!(!f.swing_identically_zero);
        assert!(f.self_slope_is_minus_one, "joint {}", f.joint + 1);
        assert_eq!(f.u1_depends_on, [true; 3]);
        assert_eq!(f.u2_depends_on, [true; 3]);
    }
    // Eqs. 45–46: joints 2 and 3 turn with every inboard joint.
    assert_eq!(constants(&facts[0]), [Some(-1.0), None, None]);
    assert_eq!(constants(&facts[1]), [Some(-1.0), Some(-1.0), None]);
    assert_eq!(constants(&facts[2]), [Some(-1.0); 3]);
    Ok(())
}

#[test]
fn k1207i_facts() -> Result<(), Errors> {
    let facts = facts(&robot("k1207i.toml")?);
    // Sec. 6.2.3: s*_6 is always parallel to z_6, so θ̂_7 ≡ 0 (Eq. 7).
    let seventh = &facts[6];
    assert!(seventh.swing_identically_zero && seventh.s_star_along_axis);
    assert!(!seventh.gravity_along_axis && !seventh.self_slope_is_minus_one);
    assert_eq!(seventh.gradient_constant, [None; 7]);
    for f in &facts[..6] {
        let i = f.joint + 1;
        assert!(!f.swing_identically_zero, "joint {i}");
        assert!(f.self_slope_is_minus_one, "joint {i}");
        // Link 7's centre of mass is on the axis of joint 7: nothing depends on q7.
        let on_q1_to_q6 = [true, true, true, true, true, true, false];
        assert_eq!(f.u1_depends_on, on_q1_to_q6, "joint {i}");
        assert_eq!(f.u2_depends_on, on_q1_to_q6, "joint {i}");
        assert_eq!(f.gradient_constant[f.joint], Some(-1.0), "joint {i}");
        assert_eq!(f.gradient_constant[6], Some(0.0), "joint {i}");
    }
    // Joint 2's u depends on q1, yet its swing angle does not: z_0 and z_1 both stay
    // perpendicular to g = (9.8, 0, 0), so turning joint 1 only scales u_21 and u_22.
    assert_eq!(facts[1].gradient_constant[0], Some(0.0));
    let others: usize = facts[..6]
        .iter()
        .map(|f| f.gradient_constant.iter().filter(|c| c.is_none()).count())
        .sum();
    assert_eq!(others, 6 * 7 - 6 - 6 - 1, "every other entry varies");
    Ok(())
}

#[test]
fn k1207i_prints_in_structured_form() -> Result<(), Errors> {
    let model = robot("k1207i.toml")?;
    let text = formulas(&model, Some(6), Style::Text);
    assert!(text.starts_with("K1207i: swing angles (Eq. 6) and their gradients (Eq. 8)\n"));
    assert!(text.contains("Joint 7\n  θ̂_7 ≡ 0 (Eq. 7: s*_6 is parallel to z_6 everywhere)\n"));
    assert!(!text.contains("Joint 6"));
    let joints = joint_formulas(&model);
    assert!(joints[..6].iter().all(|j| j.form == Form::Decomposed));
    assert_eq!(joints[1].entry(0, Style::Text), "0");
    assert_eq!(
        joints[3].entry(0, Style::Text),
        "(∂u1/∂q1·u2 - ∂u2/∂q1·u1) / (u1² + u2²)"
    );
    Ok(())
}

#[test]
fn a_joint_that_does_not_exist_is_named() -> Result<(), Errors> {
    let text = formulas(&robot("planar3r.toml")?, Some(3), Style::Text);
    assert!(
        text.ends_with("\nno joint 4: the joints are numbered 1 to 3\n"),
        "{text}"
    );
    Ok(())
}

/// A one-link arm under `gravity_up`, with its centre of mass at `com`.
fn pendulum(gravity_up: &str, com: &str) -> Result<Model, Errors> {
    let text = format!(
        "name = \"Pendulum\"\nconvention = \"dh-paul\"\ngravity_up = {gravity_up}\n\n\
         [[link]]\na = 1.0\nd = 0.0\nalpha = 0.0\nmass = 2\ncom = {com}\nlimits = \"free\"\n"
    );
    Ok(parse_toml(&text, "pendulum.toml")?.model)
}

#[test]
fn degenerate_arms_print_sensibly() -> Result<(), Errors> {
    // Gravity along the axis of joint 1: Eq. 7 at every configuration.
    let vertical = pendulum("[0.0, 0.0, 9.8]", "[-0.5, 0.0, 0.0]")?;
    let text = formulas(&vertical, None, Style::Text);
    assert!(
        text.contains("θ̂_1 ≡ 0 (Eq. 7: g is parallel to z_0 everywhere)"),
        "{text}"
    );
    assert!(formulas(&vertical, None, Style::Latex).contains("\\equiv 0"));
    // The centre of mass on the axis: s*_0 = 0.
    let balanced = pendulum("[0.0, 9.8, 0.0]", "[-1.0, 0.0, 0.0]")?;
    let text = formulas(&balanced, None, Style::Text);
    assert!(
        text.contains("θ̂_1 ≡ 0 (Eq. 7: s*_0 = 0 everywhere)"),
        "{text}"
    );
    // The mass at the tip, and a single joint: the reduced gradient is empty.
    let tip = pendulum("[0.0, 9.8, 0.0]", "[0.0, 0.0, 0.0]")?;
    let joint = &joint_formulas(&tip)[0];
    assert_eq!(joint.swing(Style::Text), "Atan2[-cos(q1), -sin(q1)]");
    assert_eq!(joint.reduced_entries(Style::Text), Vec::<String>::new());
    let text = formulas(&tip, None, Style::Text);
    assert!(
        text.contains("1 joint q1 (rad)") && text.contains("¹∇θ̂_1 = []"),
        "{text}"
    );
    Ok(())
}

/// Four links with twists: `u` is small enough to write out, Eq. 8 expanded is not.
const SPATIAL: &str = r#"
name = "Spatial4"
convention = "dh-paul"
gravity_up = [9.8, 0.0, 0.0]

[[link]]
a = -0.1
d = 0.0
alpha = "-pi/2"
mass = 19.0
com = [0.0, 0.0, -0.003]
limits = "free"

[[link]]
a = 0.1
d = 0.0
alpha = "pi/2"
mass = 9.3
com = [0.0, 0.0, 0.32]
limits = "free"

[[link]]
a = -0.09
d = 0.55
alpha = "-pi/2"
mass = 11.1
com = [0.0, 0.1, 0.006]
limits = "free"

[[link]]
a = 0.3
d = 0.0
alpha = "pi/3"
mass = 2.0
com = [0.1, 0.1, 0.1]
limits = "free"
"#;

#[test]
fn a_small_spatial_arm_prints_named_u() -> Result<(), Errors> {
    let model = parse_toml(SPATIAL, "spatial4.toml")?.model;
    let joints = joint_formulas(&model);
    assert_eq!(joints[0].form, Form::Named);
    assert_eq!(joints[0].swing(Style::Text), "Atan2[u1, u2]");
    assert_eq!(
        joints[0].swing(Style::Latex),
        "\\operatorname{Atan2}[u_{1,1}, u_{1,2}]"
    );
    let text = formulas(&model, Some(0), Style::Text);
    assert!(text.contains("\n    u1 = u_1,1 = "), "{text}");
    assert!(
        text.contains("\n    ∂θ̂_1/∂q2 = (∂u1/∂q2·u2 - ∂u2/∂q2·u1) / (u1² + u2²)\n"),
        "{text}"
    );
    let latex = formulas(&model, Some(0), Style::Latex);
    assert!(latex.contains("\nu_{1,1} &= "), "{latex}");
    // As on the K-1207i, z_0 and z_1 stay perpendicular to g: θ̂_2 ignores q1.
    assert_eq!(joints[1].entry(0, Style::Text), "0");
    Ok(())
}

#[test]
fn output_is_deterministic() -> Result<(), Errors> {
    let model = robot("k1207i.toml")?;
    assert_eq!(
        formulas(&model, None, Style::Text),
        formulas(&model, None, Style::Text)
    );
    Ok(())
}

#[test]
fn snapshots_of_the_bundled_robots() -> Result<(), Errors> {
    for (file, name) in [("planar3r.toml", "planar3r"), ("k1207i.toml", "k1207i")] {
        let model = robot(file)?;
        insta::assert_snapshot!(format!("{name}_text"), formulas(&model, None, Style::Text));
        insta::assert_snapshot!(
            format!("{name}_latex"),
            formulas(&model, None, Style::Latex)
        );
    }
    Ok(())
}
