//! Every way a TOML description can be wrong, with the message and the line:column it gets.

use swingarm_codegen::parse_toml;

/// A valid two-link description; each case edits a line or two of it.
const VALID: &str = r#"name = "Arm"
convention = "dh-paul"
gravity_up = [0.0, 9.8, 0.0]

[[link]]
a = 1.0
d = 0.0
alpha = 0.0
mass = 10.0
com = [-0.5, 0.0, 0.0]
inertia = { ixx = 0.0, iyy = 0.8333333333333334, izz = 0.8333333333333334 }
limits = "free"
friction = 15.0

[[link]]
a = 1.0
d = 0.0
alpha = "pi/2"
mass = 5
com = [-0.5, 0.0, 0.0]
limits = ["-pi", "pi"]
"#;

/// `VALID` with each `(from, to)` replaced; `from` must occur exactly once.
fn edit(edits: &[(&str, &str)]) -> String {
    let mut text = VALID.to_owned();
    for (from, to) in edits {
        assert_eq!(
            text.matches(from).count(),
            1,
            "{from:?} must occur once in VALID"
        );
        text = text.replace(from, to);
    }
    text
}

/// `text` must be rejected with exactly `expected` (one diagnostic per line).
fn check(text: &str, expected: &str) {
    let result = parse_toml(text, "arm.toml").map(|d| format!("accepted: {:?}", d.model));
    assert_eq!(
        result.map_err(|e| e.to_string()),
        Err(expected.to_owned()),
        "input:\n{text}"
    );
}

/// A one-link description for the cases `VALID` cannot express.
fn one_link(link_header: &str) -> String {
    format!(
        "name = \"Arm\"\nconvention = \"dh-paul\"\ngravity_up = [0.0, 9.8, 0.0]\n\n{link_header}\n\
         a = 1.0\nd = 0.0\nalpha = 0.0\nmass = 1.0\ncom = [-0.5, 0.0, 0.0]\nlimits = \"free\"\n"
    )
}

#[test]
fn valid_base_is_accepted() {
    let described = parse_toml(VALID, "arm.toml");
    assert_eq!(
        described.map(|d| (d.model.dof(), d.warnings.len())),
        Ok((2, 0))
    );
}

#[test]
fn unknown_field_says_which_are_allowed() {
    check(
        &edit(&[("mass = 10.0\n", "mass = 10.0\nmasss = 1\n")]),
        "arm.toml:10:1: error: link 1: unknown field `masss`; did you mean `mass`? allowed fields \
         are `a`, `d`, `alpha`, `offset`, `mass`, `com`, `inertia`, `limits`, `friction`",
    );
    check(
        &edit(&[("name = \"Arm\"\n", "name = \"Arm\"\ngravity = 9.8\n")]),
        "arm.toml:2:1: error: unknown field `gravity` at the top level; did you mean \
         `gravity_up`? allowed fields are `name`, `summary`, `convention`, `gravity_up`, `link`, \
         `payload`, `parameters`, `warnings`",
    );
    check(
        &edit(&[("ixx = 0.0, iyy", "ixx = 0.0, foo = 1.0, iyy")]),
        "arm.toml:11:24: error: link 1: unknown field `foo` in `inertia`; allowed fields are \
         `ixx`, `iyy`, `izz`, `ixy`, `ixz`, `iyz`",
    );
}

#[test]
fn missing_required_field_points_at_its_table() {
    check(
        &edit(&[("name = \"Arm\"\n", "")]),
        "arm.toml:1:1: error: missing required field `name` (a Rust identifier naming the \
         generated type, e.g. \"Planar3R\")",
    );
    check(
        &edit(&[("mass = 5\n", "")]),
        "arm.toml:15:1: error: link 2: missing required field `mass` (kg, a number >= 0)",
    );
    check(
        &edit(&[("inertia = { ixx = 0.0, ", "inertia = { ")]),
        "arm.toml:11:11: error: link 1: missing required field `ixx` of `inertia` (kg·m², about \
         the centre of mass, in frame i)",
    );
    check(
        "",
        "arm.toml:1:1: error: missing required field `name` (a Rust identifier naming the \
         generated type, e.g. \"Planar3R\")\n\
         arm.toml:1:1: error: missing required field `convention` (the only convention for now \
         is \"dh-paul\")\n\
         arm.toml:1:1: error: missing required field `gravity_up` (the upward-pointing gravity \
         vector in the base frame in m/s², e.g. [0.0, 9.8, 0.0])\n\
         arm.toml:1:1: error: missing required field `link` (add at least one [[link]] table, \
         base to hand)",
    );
}

#[test]
fn wrong_types_are_all_reported() {
    check(
        &edit(&[("mass = 10.0", "mass = \"heavy\"")]),
        "arm.toml:9:8: error: link 1: `mass` must be a number (kg, >= 0), found the string \"heavy\"",
    );
    check(
        &edit(&[
            ("mass = 10.0", "mass = true"),
            ("mass = 5", "mass = [5]"),
            ("\"Arm\"", "7"),
        ]),
        "arm.toml:1:8: error: `name` must be a string, found the integer 7\n\
         arm.toml:9:8: error: link 1: `mass` must be a number (kg, >= 0), found `true`\n\
         arm.toml:19:8: error: link 2: `mass` must be a number (kg, >= 0), found an array",
    );
    check(
        &edit(&[("[\"-pi\", \"pi\"]", "[\"-pi\", true]")]),
        "arm.toml:21:18: error: link 2: element 2 of `limits` must be an angle: a number of \
         radians or a string such as \"pi/2\", \"-3pi/4\" or \"90deg\", found `true`",
    );
    check(
        &one_link("[link]"),
        "arm.toml:5:1: error: `link` must be an array of tables, found a table; write each link \
         as a [[link]] table (double brackets), base to hand",
    );
}

#[test]
fn non_finite_numbers_are_rejected_everywhere() {
    check(
        &edit(&[
            ("mass = 10.0", "mass = nan"),
            (
                "a = 1.0\nd = 0.0\nalpha = \"pi/2\"",
                "a = inf\nd = -inf\nalpha = \"pi/2\"",
            ),
            ("[0.0, 9.8, 0.0]", "[0.0, nan, 0.0]"),
            ("ixx = 0.0", "ixx = +inf"),
            ("alpha = 0.0", "alpha = -nan"),
            ("[\"-pi\", \"pi\"]", "[-inf, \"pi\"]"),
        ]),
        "arm.toml:3:20: error: the y component of `gravity_up` must be a finite number, found nan\n\
         arm.toml:8:9: error: link 1: `alpha` must be a finite angle, found nan\n\
         arm.toml:9:8: error: link 1: `mass` must be a finite number, found nan\n\
         arm.toml:11:19: error: link 1: `ixx` of `inertia` must be a finite number, found inf\n\
         arm.toml:16:5: error: link 2: `a` must be a finite number, found inf\n\
         arm.toml:17:5: error: link 2: `d` must be a finite number, found -inf\n\
         arm.toml:21:11: error: link 2: the lower limit in `limits` must be a finite angle, found -inf",
    );
}

#[test]
fn negative_mass_and_friction() {
    check(
        &edit(&[("mass = 10.0", "mass = -1")]),
        "arm.toml:9:8: error: link 1: `mass` must be >= 0 (kg), found -1.0",
    );
    check(
        &edit(&[("friction = 15.0", "friction = -15.0")]),
        "arm.toml:13:12: error: link 1: `friction` must be >= 0 (viscous friction V_ii, N·m·s/rad), \
         found -15.0",
    );
}

#[test]
fn gravity_must_be_a_non_zero_three_vector() {
    check(
        &edit(&[("[0.0, 9.8, 0.0]", "[0, 0.0, -0.0]")]),
        "arm.toml:3:14: error: `gravity_up` is the zero vector; give the upward-pointing gravity \
         vector in the base frame in m/s², e.g. [0.0, 9.8, 0.0]",
    );
    check(
        &edit(&[("[0.0, 9.8, 0.0]", "[9.8]")]),
        "arm.toml:3:14: error: `gravity_up` must have 3 components [x, y, z], found 1 (the \
         upward-pointing gravity vector in the base frame in m/s², e.g. [0.0, 9.8, 0.0])",
    );
    check(
        &edit(&[(
            "com = [-0.5, 0.0, 0.0]\ninertia",
            "com = [-0.5, 0.0]\ninertia",
        )]),
        "arm.toml:10:7: error: link 1: `com` must have 3 components [x, y, z], found 2 (the \
         centre of mass in frame i in m, e.g. [-0.5, 0.0, 0.0])",
    );
}

#[test]
fn no_links() {
    let header = "name = \"Arm\"\nconvention = \"dh-paul\"\ngravity_up = [0.0, 9.8, 0.0]\n";
    check(
        header,
        "arm.toml:1:1: error: missing required field `link` (add at least one [[link]] table, \
         base to hand)",
    );
    check(
        &format!("{header}link = []\n"),
        "arm.toml:4:8: error: `link` is empty; add at least one [[link]] table, base to hand",
    );
}

#[test]
fn limits() {
    check(
        &edit(&[("[\"-pi\", \"pi\"]", "[\"pi\", \"-pi/2\"]")]),
        "arm.toml:21:10: error: link 2: the lower limit pi is above the upper limit -pi/2 in \
         `limits`; write [lower, upper]",
    );
    check(
        &edit(&[("limits = \"free\"", "limits = \"fre\"")]),
        "arm.toml:12:10: error: link 1: `limits` = \"fre\" is not understood; write \"free\" or \
         [lower, upper], e.g. [\"-pi\", \"pi\"] or [-3.141, 3.141]",
    );
    check(
        &edit(&[("[\"-pi\", \"pi\"]", "[\"-pi\", \"pi\", 3]")]),
        "arm.toml:21:10: error: link 2: `limits` must be [lower, upper], found 3 values; write \
         \"free\" or [lower, upper], e.g. [\"-pi\", \"pi\"] or [-3.141, 3.141]",
    );
}

#[test]
fn malformed_angles() {
    let accepted = "write a number of radians (\"1.5708\"), a multiple of pi (\"pi\", \"-pi/2\", \
                    \"3pi/4\", \"3*pi/4\", \"2pi\") or degrees (\"90deg\", \"-22.5deg\")";
    check(
        &edit(&[("alpha = 0.0", "alpha = \"3pie/4\"")]),
        &format!("arm.toml:8:9: error: link 1: `alpha` = \"3pie/4\" is not an angle; {accepted}"),
    );
    check(
        &edit(&[("alpha = \"pi/2\"", "alpha = \"pi/0\"")]),
        &format!("arm.toml:18:9: error: link 2: `alpha` = \"pi/0\" divides by zero; {accepted}"),
    );
    check(
        &edit(&[("alpha = 0.0", "alpha = 0.0\noffset = \"deg\"")]),
        &format!("arm.toml:9:10: error: link 1: `offset` = \"deg\" is not an angle; {accepted}"),
    );
}

#[test]
fn unknown_convention() {
    check(
        &edit(&[("\"dh-paul\"", "\"dh-craig\"")]),
        "arm.toml:2:14: error: `convention` = \"dh-craig\" is unknown; the only convention for now \
         is \"dh-paul\"",
    );
}

#[test]
fn name_must_be_a_rust_identifier() {
    check(
        &edit(&[("\"Arm\"", "\"3R arm\"")]),
        "arm.toml:1:8: error: `name` = \"3R arm\" is not a Rust identifier; write ASCII letters, \
         digits and `_`, not starting with a digit, e.g. \"Planar3R\"",
    );
    check(
        &edit(&[("\"Arm\"", "\"struct\"")]),
        "arm.toml:1:8: error: `name` = \"struct\" is a Rust keyword; choose another, e.g. \
         \"Planar3R\"",
    );
}

#[test]
fn inertia_must_be_physical() {
    check(
        &edit(&[("ixx = 0.0, iyy", "ixx = -1.0, iyy")]),
        "arm.toml:11:11: error: link 1: `inertia` is not positive semi-definite: `ixx` = -1.0 < 0; \
         a rigid body's moments of inertia are all >= 0",
    );
    check(
        &edit(&[(
            "ixx = 0.0, iyy = 0.8333333333333334",
            "ixx = 0.1, iyy = 0.5",
        )]),
        "arm.toml:11:11: error: link 1: `inertia` violates the triangle inequality: ixx + iyy = \
         0.6 < izz = 0.8333333333333334; each moment of inertia of a rigid body is at most the \
         sum of the other two (equal for a thin rod or a flat plate)",
    );
    check(
        &edit(&[("ixx = 0.0, iyy", "ixx = 0.0, ixy = 1.0, iyy")]),
        "arm.toml:11:11: error: link 1: `inertia` is not positive semi-definite: its principal \
         moments are -0.6666666666666667, 1.5, 0.8333333333333334 kg·m²; a rigid body's are all >= 0",
    );
}

#[test]
fn toml_syntax_errors_have_a_position() {
    check(
        &edit(&[("alpha = 0.0", "alpha = 0.0 = 1")]),
        "arm.toml:8:13: error: TOML syntax error: unexpected key or value, expected newline, `#`",
    );
    check(
        &edit(&[("mass = 10.0\n", "mass = 10.0\nmass = 11.0\n")]),
        "arm.toml:10:1: error: TOML syntax error: duplicate key",
    );
}

#[test]
fn semantic_errors_of_one_file_are_reported_together() {
    check(
        &edit(&[
            ("\"Arm\"", "\"my arm\""),
            ("[0.0, 9.8, 0.0]", "[0.0, 0.0, 0.0]"),
            ("mass = 10.0", "mass = -10.0"),
            ("alpha = \"pi/2\"", "alpha = \"pi/\""),
        ]),
        "arm.toml:1:8: error: `name` = \"my arm\" is not a Rust identifier; write ASCII letters, \
         digits and `_`, not starting with a digit, e.g. \"Planar3R\"\n\
         arm.toml:3:14: error: `gravity_up` is the zero vector; give the upward-pointing gravity \
         vector in the base frame in m/s², e.g. [0.0, 9.8, 0.0]\n\
         arm.toml:9:8: error: link 1: `mass` must be >= 0 (kg), found -10.0\n\
         arm.toml:18:9: error: link 2: `alpha` = \"pi/\" is not an angle; write a number of \
         radians (\"1.5708\"), a multiple of pi (\"pi\", \"-pi/2\", \"3pi/4\", \"3*pi/4\", \"2pi\") \
         or degrees (\"90deg\", \"-22.5deg\")",
    );
}

#[test]
fn near_quarter_turn_earns_a_warning() {
    let text = edit(&[
        ("alpha = 0.0", "alpha = -1.5708"),
        ("\"-pi\", \"pi\"", "\"-pi\", \"1.5708\""),
    ]);
    let warnings = parse_toml(&text, "arm.toml").map(|d| {
        d.warnings
            .iter()
            .map(ToString::to_string)
            .collect::<Vec<_>>()
            .join("\n")
    });
    assert_eq!(
        warnings.as_deref(),
        Ok(
            "arm.toml:8:9: warning: link 1: `alpha` = -1.5708 is within 1e-4 of -pi/2; write \
            \"-pi/2\" to make it exact\n\
            arm.toml:21:18: warning: link 2: the upper limit in `limits` = 1.5708 is within 1e-4 \
            of pi/2; write \"pi/2\" to make it exact"
        )
    );
}

#[test]
fn integers_are_accepted_wherever_a_number_is() {
    let text = edit(&[
        ("[0.0, 9.8, 0.0]", "[0, 10, 0]"),
        ("a = 1.0\nd = 0.0\nalpha = 0.0", "a = 1\nd = 0\nalpha = 0"),
    ]);
    let link = parse_toml(&text, "arm.toml")
        .map(|d| (d.model.gravity_up, d.model.links[0].fixed().translation[0]));
    assert_eq!(link, Ok(([0.0, 10.0, 0.0], 1.0)));
}

/// The rule for a type name, the same from every front end, at the place the name comes
/// from: keywords (`Self` and `self` among them), primitive type names, and anything
/// that is not an ASCII Rust identifier are refused; the name of the generated type in
/// TOML, the struct's name in `robot!`, `name` in a TOML pointing to a URDF, and the
/// `<robot name>` of a URDF (as the type name it gives).
#[test]
fn type_names_follow_one_rule_for_every_front_end() {
    let keyword = "is a Rust keyword";
    let primitive = "is a Rust primitive type, which the generated code uses";
    let malformed = "is not a Rust identifier";
    let toml_cases = [
        ("f64", primitive),
        ("str", primitive),
        ("bool", primitive),
        ("u8", primitive),
        ("i128", primitive),
        ("usize", primitive),
        ("char", primitive),
        ("f16", primitive),
        ("Self", keyword),
        ("self", keyword),
        ("crate", keyword),
        ("_", malformed),
        ("r#type", malformed),
        ("", malformed),
        ("Ärm", "is not an ASCII identifier"),
    ];
    for (name, why) in toml_cases {
        let text = edit(&[("\"Arm\"", &format!("{name:?}"))]);
        let errors = parse_toml(&text, "arm.toml").err().map(|e| e.to_string());
        let expected = format!("arm.toml:1:8: error: `name` = {name:?} {why}");
        assert!(
            errors.as_ref().is_some_and(|e| e.starts_with(&expected)),
            "{name:?}: {errors:?}"
        );
    }
    for (name, why) in [
        ("f64", primitive),
        ("str", primitive),
        ("r#struct", keyword),
    ] {
        let input = format!(
            "pub struct {name} {{ convention: \"dh-paul\", gravity_up: [0.0, 9.8, 0.0], links: \
             [{{ a: 1.0, d: 0.0, alpha: 0.0, mass: 1.0, com: [0.0, 0.0, 0.0], limits: free }}] }}"
        );
        let tokens = input.parse().unwrap_or_else(|e| panic!("{e}"));
        let expanded = swingarm_codegen::robot_macro(tokens).to_string();
        let unraw = name.trim_start_matches("r#");
        assert!(
            expanded.contains(&format!("`name` = \\\"{unraw}\\\" {why}")),
            "{name}: {expanded}"
        );
    }
    let urdf = "<robot name=\"self\"><link name=\"a\"/><link name=\"b\"><inertial><mass \
                value=\"1\"/></inertial></link><joint name=\"j\" type=\"continuous\"><parent \
                link=\"a\"/><child link=\"b\"/></joint></robot>";
    let options = swingarm_codegen::describe::urdf::UrdfOptions::default();
    let errors = swingarm_codegen::describe::urdf::parse(urdf, "arm.urdf", &options)
        .err()
        .map(|e| e.to_string());
    assert_eq!(
        errors.as_deref(),
        Some(
            "arm.urdf:1:14: error: <robot name=\"self\"> gives the type name \"Self\", which is \
             a Rust keyword; choose another, e.g. \"Planar3R\" (or name the arm in a TOML \
             description that points to this URDF: `name = \"…\"`)"
        )
    );
    let mut resolve = |_: &str| Ok((urdf.to_owned(), "arm.urdf".to_owned()));
    let pointer = "name = \"bool\"\nurdf = \"arm.urdf\"\n";
    let errors = swingarm_codegen::describe::described(pointer, "arm.toml", &mut resolve)
        .err()
        .map(|e| e.to_string());
    assert_eq!(
        errors.as_deref(),
        Some(&*format!(
            "arm.toml:1:8: error: `name` = \"bool\" {primitive}; choose another, e.g. \"Planar3R\""
        ))
    );
}

/// Numbers a 64-bit float cannot hold are refused with what was written, not read as
/// infinity or zero.
#[test]
fn unrepresentable_numbers_name_what_was_written() {
    check(
        &edit(&[("mass = 10.0", "mass = 1e400")]),
        "arm.toml:9:8: error: link 1: `mass` = 1e400 is beyond the largest 64-bit float (about \
         1.8e308)",
    );
    check(
        &edit(&[("mass = 10.0", "mass = 1e-400")]),
        "arm.toml:9:8: error: link 1: `mass` = 1e-400 is below the smallest 64-bit float (about \
         4.9e-324); write 0 for zero",
    );
    check(
        &edit(&[("alpha = 0.0", "alpha = -1e999")]),
        "arm.toml:8:9: error: link 1: `alpha` = -1e999 is beyond the largest 64-bit float (about \
         1.8e308)",
    );
}
