//! Formulas of arms with run-time parameters (issue 19, §1: "Formulas print the parameter
//! names"): the parameters as symbols where they enter `s*` and `u_i1`, `u_i2` (Eqs. 3–5),
//! each part's polynomial equal to the fixed form's at any parameter values, the facts
//! that hold only at some values printed as run-time states (θ̂_7 ≡ 0 of the K-1207i
//! while the payload's centre lies on joint 7's axis, Eq. 7), and insta snapshots of the
//! text and LaTeX.

#![allow(clippy::panic, reason = "a test fails by panicking")]

use std::path::Path;

use swingarm_codegen::derive::canonical;
use swingarm_codegen::formulas::{Linear, Style, Symbol, formulas, parameterised, symbolic};
use swingarm_codegen::model::Body;
use swingarm_codegen::{Errors, Model, load, parse_toml};

/// The bundled description `file`.
fn robot(file: &str) -> Result<Model, Errors> {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../robots")
        .join(file);
    Ok(load(&path)?.model)
}

/// The bundled planar arm's description with its run-time parameters and payload
/// table taken out (`parameters` then `payload`, the last table), and `parameters`
/// and `payload` added in their place.
fn planar_text(parameters: &str, payload: &str) -> String {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../robots/planar3r.toml");
    let text = std::fs::read_to_string(&path).unwrap_or_default();
    let text = text
        .split("\n[payload]")
        .next()
        .unwrap_or_default()
        .to_owned();
    let declared = text
        .lines()
        .find(|line| line.starts_with("parameters = "))
        .map(str::to_owned)
        .unwrap_or_default();
    text.replacen(&format!("{declared}\n"), parameters, 1) + payload
}

/// The planar arm of Sec. 6.1 with no run-time parameters at all.
fn planar_fixed() -> Result<Model, Errors> {
    Ok(parse_toml(&planar_text("", ""), "planar_fixed.toml")?.model)
}

/// The planar arm of Sec. 6.1 with link 3's mass and link 2's centre of mass as
/// parameters and a payload of 1.5 kg at (0.2, 0.1, 0) m in frame 3.
fn planar_with_parameters() -> Result<Model, Errors> {
    let text = planar_text(
        "parameters = [\"link3_mass\", \"link2_com\"]\n",
        "\n[payload]\nmass = 1.5\ncom = [0.2, 0.1, 0.0]\n",
    );
    Ok(parse_toml(&text, "planar_parameters.toml")?.model)
}

/// The printed formulas of a model whose numbers derive.
fn printed(model: &Model, joint: Option<usize>, style: Style) -> String {
    parameterised(model, joint, style).unwrap_or_else(|e| panic!("{}: {e}", model.name))
}

#[test]
fn the_k1207i_prints_its_payload_as_symbols_and_joint_7_as_a_run_time_state() -> Result<(), Errors>
{
    let model = robot("k1207i.toml")?;
    let text = printed(&model, None, Style::Text);
    for expected in [
        "m_p = payload_mass (default 0 kg)",
        "c_p,x = payload_com.x (default 0 m, in frame 7)",
        // Joint 7's s*_6 is the payload's first moment alone, turned through q7 (Eq. 3).
        "s*_x = m_p·c_p,x·cos(q7) - m_p·c_p,y·sin(q7)",
        "s*_y = m_p·c_p,x·sin(q7) + m_p·c_p,y·cos(q7)",
        // Eq. 7 at the defaults, no longer a proven fact.
        "θ̂_7 ≡ 0 (Eq. 7) while m_p·c_p,x = m_p·c_p,y = 0, as at the defaults: s*_6 is then \
         parallel to z_6, the centre of mass of link 7 and the payload on joint 7's axis",
        "∂θ̂_6/∂q7 ≡ 0 while m_p·c_p,x = m_p·c_p,y = 0, as at the defaults",
        "∂θ̂_7/∂q7 = -1",
    ] {
        assert!(text.contains(expected), "lacks {expected:?}:\n{text}");
    }
    assert!(
        !text.contains("θ̂_7 ≡ 0 (Eq. 7: "),
        "joint 7 is not proven zero"
    );
    let latex = printed(&model, Some(6), Style::Latex);
    assert!(
        latex.contains("s^*_x &= m_{p} c_{p,x} \\cos(q_7) - m_{p} c_{p,y} \\sin(q_7)"),
        "{latex}"
    );
    assert!(latex.contains(
        "\\hat{\\theta}_{7} \\equiv 0 \\quad \\text{while } m_{p} c_{p,x} = m_{p} c_{p,y} = 0"
    ));
    Ok(())
}

#[test]
fn an_arm_without_parameters_prints_as_before() -> Result<(), Errors> {
    let model = planar_fixed()?;
    assert!(model.parameters.payload.is_none() && model.parameters.links.is_empty());
    for style in [Style::Text, Style::Latex] {
        assert_eq!(
            printed(&model, None, style),
            formulas(&model, None, style).unwrap_or_default()
        );
    }
    Ok(())
}

/// The coefficient `symbol` stands for in `model` (its defaults).
fn coefficient(model: &Model, symbol: Symbol) -> f64 {
    let (mass, com) = match symbol.body {
        Body::Payload => model
            .parameters
            .payload
            .map_or((0.0, [0.0; 3]), |p| (p.mass, p.com)),
        Body::Link(k) => (model.links[k].mass, model.links[k].com),
    };
    let m = if symbol.mass { mass } else { 1.0 };
    m * symbol.axis.map_or(1.0, |a| com[a])
}

/// `Σ coefficient · part` at `q`.
fn evaluate(model: &Model, linear: &Linear, q: &[f64]) -> f64 {
    (linear.parts.iter())
        .map(|(symbol, part)| {
            let part = part.as_ref().unwrap_or_else(|| panic!("a part expanded"));
            symbol.map_or(1.0, |s| coefficient(model, s)) * part.eval(q)
        })
        .sum()
}

#[test]
fn each_part_is_the_fixed_form_at_any_parameter_values() -> Result<(), Errors> {
    let described = planar_with_parameters()?;
    let symbolic = symbolic(&described)
        .unwrap_or_else(|e| panic!("{e}"))
        .unwrap_or_else(|| panic!("the arm has parameters"));
    // Other parameter values than the description's: the parts do not depend on them.
    let mut model = described.clone();
    model.links[2].mass = 3.25;
    model.links[1].com = [-0.3, 0.05, 0.1];
    if let Some(payload) = model.parameters.payload.as_mut() {
        payload.mass = 2.0;
        payload.com = [0.4, -0.25, 0.0];
    }
    let fixed = canonical(&model.at_defaults()).unwrap_or_else(|e| panic!("{e}"));
    for (i, joint) in symbolic.joints.iter().enumerate() {
        let physical = &fixed.physical[i];
        for q in [[0.3, -1.1, 2.0], [-2.5, 0.7, 0.1], [1.4, 2.9, -0.6]] {
            let pairs = [
                (&joint.u[0], physical.u1.as_ref(), joint.factor),
                (&joint.u[1], physical.u2.as_ref(), joint.factor),
                (&joint.s_star[0], physical.s_star[0].as_ref(), 1.0),
                (&joint.s_star[1], physical.s_star[1].as_ref(), 1.0),
            ];
            for (linear, expected, factor) in pairs {
                let expected = expected.map_or(f64::NAN, |p| p.eval(&q));
                let value = factor * evaluate(&model, linear, &q);
                assert!(
                    (value - expected).abs() <= 1e-12 * (1.0 + expected.abs()),
                    "joint {}: {value} against {expected} at {q:?}",
                    i + 1
                );
            }
        }
    }
    let text = printed(&described, None, Style::Text);
    for expected in [
        "m_3 = link3_mass (default 10 kg)",
        "c_2,y = link2_com.y (default 0 m, in frame 2)",
        "m_p = payload_mass (default 1.5 kg)",
    ] {
        assert!(text.contains(expected), "lacks {expected:?}:\n{text}");
    }
    Ok(())
}

#[test]
fn snapshots_of_the_parameterised_formulas() -> Result<(), Errors> {
    for (model, name) in [
        (robot("k1207i.toml")?, "k1207i"),
        (planar_with_parameters()?, "planar3r_parameters"),
    ] {
        insta::assert_snapshot!(format!("{name}_text"), printed(&model, None, Style::Text));
        insta::assert_snapshot!(format!("{name}_latex"), printed(&model, None, Style::Latex));
    }
    Ok(())
}
