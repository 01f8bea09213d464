//! Run-time inertial parameters in descriptions: the `payload` table and `parameters`,
//! read from TOML, a TOML pointing to a URDF and `robot!`'s tokens, validated like
//! every number, each error at its place.

use swingarm_codegen::model::{Body, LinkParameters, Payload, Scalar};
use swingarm_codegen::parse_toml;

const ARM: &str = r#"
name = "Pendulum"
convention = "dh-paul"
gravity_up = [0.0, 9.8, 0.0]

[[link]]
a = 1.0
d = 0.0
alpha = 0.0
mass = 2.0
com = [-0.5, 0.0, 0.0]
limits = "free"

[[link]]
a = 1.0
d = 0.0
alpha = 0.0
mass = 1.0
com = [-0.5, 0.0, 0.0]
limits = "free"
"#;

fn with(extra: &str) -> String {
    format!("{ARM}{extra}")
}

/// The first error's text, `LINE:COLUMN: message`.
fn error(text: &str) -> String {
    let errors = parse_toml(text, "arm.toml").expect_err("an error");
    errors
        .to_string()
        .lines()
        .next()
        .unwrap_or_default()
        .to_string()
}

#[test]
fn a_payload_and_link_parameters_are_read_with_their_defaults() {
    let text = with(
        "parameters = [\"link2_com\", \"link1_mass\"]\n[payload]\nmass = 0.5\ncom = [0.1, 0.0, 0.0]\n",
    );
    // Top-level keys after a table belong to it in TOML: put `parameters` first.
    let text = text.replacen(
        "name = \"Pendulum\"",
        "name = \"Pendulum\"\nparameters = [\"link2_com\", \"link1_mass\"]",
        1,
    );
    let text = text.replace(
        "parameters = [\"link2_com\", \"link1_mass\"]\n[payload]",
        "[payload]",
    );
    let model = parse_toml(&text, "arm.toml").expect("valid").model;
    let parameters = &model.parameters;
    assert_eq!(
        parameters.payload,
        Some(Payload {
            mass: 0.5,
            com: [0.1, 0.0, 0.0],
            inertia: None
        })
    );
    assert_eq!(
        parameters.links,
        vec![
            LinkParameters {
                link: 0,
                mass: true,
                com: false
            },
            LinkParameters {
                link: 1,
                mass: false,
                com: true
            }
        ]
    );
    let names: Vec<String> = parameters.scalars().iter().map(|s| s.name()).collect();
    assert_eq!(
        names,
        [
            "payload_mass",
            "payload_com.x",
            "payload_com.y",
            "payload_com.z",
            "link1_mass",
            "link2_com.x",
            "link2_com.y",
            "link2_com.z"
        ]
    );
    let com_x = Scalar {
        body: Body::Link(1),
        axis: Some(0),
    };
    assert_eq!(model.default_of(com_x), -0.5);
    // The defaults merged: the hand carries the payload's 0.5 kg at x = 0.1.
    let fixed = model.at_defaults();
    assert!(fixed.parameters.is_empty());
    assert_eq!(fixed.links[1].mass, 1.5);
    assert!((fixed.links[1].com[0] - (-0.5 + 0.05) / 1.5).abs() < 1e-15);
}

#[test]
fn bad_parameters_are_errors_at_their_place() {
    let cases = [
        (
            "[payload]\nmass = -1.0\ncom = [0.0, 0.0, 0.0]\n",
            "arm.toml:22:8: error: payload: `mass` must be >= 0 (kg), found -1.0",
        ),
        (
            "[payload]\nmass = 1.0\n",
            "arm.toml:21:1: error: payload: missing required field `com`",
        ),
        (
            "[payload]\nmass = 1.0\ncom = [0.0, 2e3, 0.0]\n",
            "arm.toml:23:13: error: payload: the y component of `com` = 2000.0 m is outside",
        ),
        (
            "[payload]\nmas = 1.0\n",
            "arm.toml:22:1: error: payload: unknown field `mas` in `payload`; did you mean `mass`?",
        ),
        (
            "[payload]\nmass = 1.0\ncom = [0.0, 0.0, 0.0]\ninertia = { ixx = 1.0, iyy = 0.1, izz = 0.1 }\n",
            "arm.toml:24:11: error: payload: ",
        ),
    ];
    for (extra, expected) in cases {
        let got = error(&with(extra));
        assert!(got.starts_with(expected), "{extra}: {got}");
    }
    let named = |list: &str| {
        let text = ARM.replacen(
            "name = \"Pendulum\"",
            &format!("name = \"Pendulum\"\nparameters = {list}"),
            1,
        );
        error(&text)
    };
    let cases = [
        (
            "[\"link3_mass\"]",
            "arm.toml:3:15: error: `parameters`: \"link3_mass\" names link 3, but the arm's links are 1 to 2",
        ),
        (
            "[\"link1_inertia\"]",
            "arm.toml:3:15: error: `parameters`: \"link1_inertia\" is not a parameter",
        ),
        (
            "[\"link1_mass\", \"link1_mass\"]",
            "arm.toml:3:29: error: `parameters`: \"link1_mass\" is listed twice",
        ),
        (
            "[\"payload_mass\"]",
            "arm.toml:3:15: error: `parameters`: \"payload_mass\" need not be listed",
        ),
        (
            "\"link1_mass\"",
            "arm.toml:3:14: error: `parameters` must be an array of names",
        ),
    ];
    for (list, expected) in cases {
        let got = named(list);
        assert!(got.starts_with(expected), "{list}: {got}");
    }
}

#[test]
fn the_bundled_k1207i_declares_the_empty_hand() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../robots/k1207i.toml");
    let model = swingarm_codegen::load(std::path::Path::new(path))
        .expect("valid")
        .model;
    let payload = model.parameters.payload.expect("a payload");
    assert_eq!(payload.mass, 0.0);
    assert_eq!(model.at_defaults().links, model.links);
}

#[test]
fn a_pointer_to_a_urdf_takes_a_payload_and_link_parameters() {
    let urdf = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../robots/k1207i.urdf"
    ))
    .expect("the bundled URDF");
    let pointer =
        |extra: &str| format!("{extra}\nurdf = \"k1207i.urdf\"\ngravity_up = [9.8, 0.0, 0.0]\n");
    let read = |text: &str| {
        swingarm_codegen::describe::described(text, "arm.toml", &mut |_| {
            Ok((urdf.clone(), "k1207i.urdf".to_string()))
        })
    };
    let text =
        pointer("parameters = [\"link7_com\"]\npayload = { mass = 2.0, com = [0.0, 0.05, 0.1] }");
    let model = read(&text).expect("valid").model;
    assert_eq!(model.parameters.payload.map(|p| p.mass), Some(2.0));
    assert_eq!(model.parameters.links.len(), 1);
    assert_eq!(model.parameters.links[0].link, 6);
    let text = pointer("parameters = [\"link8_com\"]");
    let errors = read(&text).expect_err("link 8 does not exist").to_string();
    assert!(
        errors.starts_with("arm.toml:1:15: error: `parameters`: \"link8_com\" names link 8"),
        "{errors}"
    );
}

#[test]
fn robot_tokens_take_a_payload_and_parameters() {
    use swingarm_codegen::describe::tokens::{self, Source};
    let input: proc_macro2::TokenStream = r#"
        struct Held {
            convention: "dh-paul",
            gravity_up: [0.0, 9.8, 0.0],
            links: [{ a: 1.0, d: 0.0, alpha: 0.0, mass: 1.0, com: [-0.5, 0.0, 0.0], limits: free }],
            payload: { mass: 1.5, com: [0.0, 0.0, 0.0] },
            parameters: ["link1_com"],
        }
    "#
    .parse()
    .expect("tokens");
    let declared = tokens::parse(input).expect("declared");
    let Ok(Source::Inline(raw)) = declared.source else {
        panic!("the inline form");
    };
    let model = tokens::validated(&raw).expect("valid").model;
    assert_eq!(model.parameters.payload.map(|p| p.mass), Some(1.5));
    assert_eq!(model.parameters.scalars().len(), 7);
}

/// θ̂_i from an arena's terms.
fn angle(u1: f64, u2: f64) -> f64 {
    u1.atan2(u2)
}

#[test]
fn the_symbolic_terms_are_those_of_the_arm_with_the_values_set() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../robots/k1207i.toml");
    let mut model = swingarm_codegen::load(std::path::Path::new(path))
        .expect("valid")
        .model;
    model.parameters.links.push(LinkParameters {
        link: 6,
        mass: true,
        com: true,
    });
    let derivation = swingarm_codegen::derive(&model).expect("derived");
    let parametric = derivation.parametric.as_ref().expect("parameters");
    // Joint 7's swing angle is no longer identically zero: the payload may lie off its axis.
    assert!(derivation.facts()[6].swing_identically_zero);
    assert!(!parametric.facts[6].swing_identically_zero);
    assert_eq!(parametric.facts[6].gradient_constant[6], Some(-1.0));
    // ∂θ̂_2/∂q1 ≡ 0 is a property of gravity alone and survives.
    assert_eq!(parametric.facts[1].gradient_constant[0], Some(0.0));
    let values = [2.0, 0.03, -0.02, 0.1, 0.4, 0.01, 0.0, -0.03];
    let mut held = model.clone();
    held.parameters.payload = Some(Payload {
        mass: values[0],
        com: [values[1], values[2], values[3]],
        inertia: None,
    });
    held.links[6].mass = values[4];
    held.links[6].com = [values[5], values[6], values[7]];
    let fixed = swingarm_codegen::derive(&held).expect("derived");
    let q = [0.3, -1.1, -2.0, -0.7, 1.3, -0.4, 0.9];
    let ours = parametric.arena.evaluate_with(&q, &values);
    let theirs = fixed.arena.evaluate(&q);
    for (i, (a, b)) in parametric.joints.iter().zip(&fixed.joints).enumerate() {
        let (mine, reference) = (
            angle(ours[a.u1.index()], ours[a.u2.index()]),
            angle(theirs[b.u1.index()], theirs[b.u2.index()]),
        );
        assert!(
            (mine - reference).abs() < 1e-12,
            "joint {}: {mine} {reference}",
            i + 1
        );
    }
}
