//! The URDF front end: each mistake is one error naming the element and what is wrong, at
//! its line and column; a good chain becomes the model the D-H conventions expect.

use swingarm_codegen::describe::urdf::{UrdfOptions, parse};
use swingarm_codegen::{Errors, Limits};

/// A link with an inertial.
fn link(name: &str) -> String {
    format!(
        r#"<link name="{name}"><inertial><origin xyz="0 0 0.1"/><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>"#
    )
}

/// A joint of `kind` from `parent` to `child` with `extra` elements inside.
fn joint(name: &str, kind: &str, parent: &str, child: &str, extra: &str) -> String {
    format!(
        r#"<joint name="{name}" type="{kind}"><origin xyz="0 0 0.3" rpy="0 0 0"/><parent link="{parent}"/><child link="{child}"/><axis xyz="0 1 0"/><limit lower="-1" upper="1"/>{extra}</joint>"#
    )
}

fn robot(body: &[String]) -> String {
    format!("<robot name=\"two_link\">\n{}\n</robot>\n", body.join("\n"))
}

/// A good two-joint arm.
fn good() -> Vec<String> {
    vec![
        r#"<link name="base"/>"#.to_owned(),
        link("upper"),
        link("lower"),
        joint("shoulder", "revolute", "base", "upper", ""),
        joint("elbow", "continuous", "upper", "lower", ""),
    ]
}

/// The single error `body` gives, as printed.
fn error(body: &[String], options: &UrdfOptions) -> String {
    match parse(&robot(body), "arm.urdf", options) {
        Ok(_) => "accepted".to_owned(),
        Err(errors) => errors.to_string(),
    }
}

/// `body` is rejected with one message containing `expected` at `at` (`arm.urdf:LINE:COL`).
fn check(body: &[String], expected: &str, at: &str) {
    let text = error(body, &UrdfOptions::default());
    assert!(text.contains(expected), "expected {expected:?} in:\n{text}");
    assert!(text.starts_with(at), "expected it at {at}:\n{text}");
    assert_eq!(text.lines().count(), 1, "one error only:\n{text}");
}

#[test]
fn a_good_chain_is_read() -> Result<(), Errors> {
    let model = parse(&robot(&good()), "arm.urdf", &UrdfOptions::default())?.model;
    assert_eq!(model.name, "TwoLink");
    assert_eq!(model.dof(), 2);
    assert_eq!(model.links[0].name.as_deref(), Some("shoulder"));
    assert!(matches!(model.links[0].limits, Limits::Range { .. }));
    assert_eq!(model.links[1].limits, Limits::Free);
    // The y axis is reached by an exact rotation: frame 0's z is the base's y.
    assert_eq!(
        model.base.rotation,
        [[1.0, 0.0, 0.0], [0.0, 0.0, 1.0], [0.0, -1.0, 0.0]]
    );
    assert_eq!(model.base.translation, [0.0, 0.0, 0.3]);
    Ok(())
}

#[test]
fn fixed_joints_are_folded_into_their_parent() -> Result<(), Errors> {
    let mut body = good();
    body.push(link("tool"));
    body.push(r#"<joint name="flange" type="fixed"><origin xyz="0 0 0.5"/><parent link="lower"/><child link="tool"/></joint>"#.to_owned());
    let model = parse(&robot(&body), "arm.urdf", &UrdfOptions::default())?.model;
    let last = &model.links[1];
    assert_eq!(last.mass, 2.0);
    // Two unit masses at 0.1 and 0.6 along the link's z: the centre is 0.35 along it,
    // which the tip frame (the tool's, 0.5 along) sees at −0.15.
    assert!((last.com[2] + 0.15).abs() < 1e-15, "{:?}", last.com);
    // Parallel axes: 0.01 + 0.01 + 2 · 0.25² about x and y, 0.02 about z.
    let inertia = last.inertia.unwrap_or_default();
    assert!((inertia[0][0] - 0.145).abs() < 1e-15, "{inertia:?}");
    assert!((inertia[2][2] - 0.02).abs() < 1e-15, "{inertia:?}");
    Ok(())
}

#[test]
fn malformed_xml() {
    check(
        &["<link name=\"base\">".to_owned()],
        "malformed XML",
        "arm.urdf:",
    );
}

#[test]
fn missing_inertial() {
    let mut body = good();
    body[1] = r#"<link name="upper"/>"#.to_owned();
    check(
        &body,
        "link \"upper\" (moved by joint \"shoulder\", joint 1) has no <inertial>",
        "arm.urdf:3:1",
    );
}

#[test]
fn zero_axis() {
    let mut body = good();
    body[3] = body[3].replace("0 1 0", "0 0 0");
    check(
        &body,
        "joint \"shoulder\": <axis xyz=\"0 0 0\"> is zero",
        "arm.urdf:5:",
    );
}

#[test]
fn non_unit_axis() {
    let mut body = good();
    body[4] = body[4].replace("0 1 0", "0 2 0");
    check(
        &body,
        "joint \"elbow\": <axis xyz=\"0 2 0\"> has length 2, not 1",
        "arm.urdf:6:",
    );
}

#[test]
fn a_cycle() {
    let mut body = good();
    body[3] = joint("shoulder", "revolute", "lower", "upper", "");
    body.push(r#"<link name="extra"/>"#.to_owned());
    let text = error(&body, &UrdfOptions::default());
    assert!(text.contains("form a cycle"), "{text}");
    assert!(
        text.contains("\"shoulder\"") && text.contains("\"elbow\""),
        "{text}"
    );
}

#[test]
fn an_unknown_link() {
    let mut body = good();
    body[4] = joint("elbow", "revolute", "upper", "forearm", "");
    check(
        &body,
        "joint \"elbow\": its child link \"forearm\" is not declared",
        "arm.urdf:6:",
    );
}

#[test]
fn a_mimic_joint_on_the_chain() {
    let mut body = good();
    body[4] = joint(
        "elbow",
        "revolute",
        "upper",
        "lower",
        r#"<mimic joint="shoulder"/>"#,
    );
    check(
        &body,
        "joint \"elbow\" mimics another joint (<mimic>)",
        "arm.urdf:6:1",
    );
}

#[test]
fn a_prismatic_joint_on_the_chain() {
    let mut body = good();
    body[4] = joint("elbow", "prismatic", "upper", "lower", "");
    check(&body, "joint \"elbow\" is prismatic", "arm.urdf:6:1");
}

#[test]
fn several_leaves_without_a_tip() {
    let mut body = good();
    body.push(link("camera"));
    body.push(joint("pan", "revolute", "upper", "camera", ""));
    check(
        &body,
        "the tree below the base link \"base\" has several leaves (\"lower\", \"camera\"); choose \
         the tip with `tip = \"…\"` in a TOML description that points to this URDF",
        "arm.urdf: error",
    );
    // With a tip, the camera is carried at its zero position, with a warning.
    let options = UrdfOptions {
        tip: Some("lower".to_owned()),
        ..UrdfOptions::default()
    };
    let read = parse(&robot(&body), "arm.urdf", &options);
    let warnings = read.map(|d| {
        d.warnings
            .iter()
            .map(ToString::to_string)
            .collect::<Vec<_>>()
    });
    assert!(
        warnings.as_ref().is_ok_and(
            |w| w.len() == 1 && w[0].contains("joint \"pan\" (revolute) is not on the chain")
        ),
        "{warnings:?}"
    );
}

#[test]
fn an_unknown_base_link() {
    let options = UrdfOptions {
        base: Some("pedestal".to_owned()),
        ..UrdfOptions::default()
    };
    let text = error(&good(), &options);
    assert!(text.contains("the base link \"pedestal\" is not a link of the URDF; its links are \"base\", \"upper\", \"lower\""), "{text}");
}

#[test]
fn near_exact_angles_are_kept_and_warned() -> Result<(), Errors> {
    let mut body = good();
    body[4] = body[4].replace(r#"rpy="0 0 0""#, r#"rpy="1.5708 0 1.5707963267948966""#);
    let described = parse(&robot(&body), "arm.urdf", &UrdfOptions::default())?;
    let warnings: Vec<String> = described.warnings.iter().map(ToString::to_string).collect();
    // The roll is kept as written, with the double to write; the yaw, written to double
    // precision, is read as exactly pi/2 and earns nothing.
    assert_eq!(warnings.len(), 1, "{warnings:?}");
    assert!(
        warnings[0].contains("rpy roll = 1.5708 is within 1e-4 of pi/2; write 1.5707963267948966"),
        "{warnings:?}"
    );
    Ok(())
}

/// `files` written to a fresh folder; the path of the first.
fn written(name: &str, files: &[(&str, &str)]) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("swingarm-urdf-{name}-{}", std::process::id()));
    let _ = std::fs::create_dir_all(&dir);
    for (file, text) in files {
        let _ = std::fs::write(dir.join(file), text);
    }
    dir.join(files[0].0)
}

#[test]
fn a_description_points_to_a_urdf() -> Result<(), Errors> {
    let urdf = robot(&good());
    let pointer = "urdf = \"arm.urdf\"\ngravity_up = [0.0, 9.8, 0.0]\nname = \"Arm\"\nlimits = { elbow = [\"-pi/2\", \"pi/2\"] }\n";
    let path = written("pointer", &[("arm.toml", pointer), ("arm.urdf", &urdf)]);
    let loaded = swingarm_codegen::describe::load(&path, "arm.toml");
    let model = loaded.described?.model;
    assert_eq!(
        (model.name.as_str(), model.gravity_up),
        ("Arm", [0.0, 9.8, 0.0])
    );
    assert!(matches!(model.links[1].limits, Limits::Range { .. }));
    // Both files are sources, so that `robot!` rebuilds when either changes.
    assert_eq!(loaded.sources.len(), 2);
    Ok(())
}

#[test]
fn a_limit_override_names_an_unknown_joint() {
    let urdf = robot(&good());
    let pointer = "urdf = \"arm.urdf\"\nlimits = { wrist = \"free\" }\n";
    let path = written("override", &[("arm.toml", pointer), ("arm.urdf", &urdf)]);
    let text =
        swingarm_codegen::load(&path).map_or_else(|e| e.to_string(), |_| "accepted".to_owned());
    assert!(
        text.contains(":2:12: error: `limits`: \"wrist\" is not a joint of the chain"),
        "{text}"
    );
    assert!(
        text.contains("its joints are \"shoulder\", \"elbow\""),
        "{text}"
    );
}

#[test]
fn a_tip_that_is_not_a_link_is_named_where_it_was_written() {
    let urdf = robot(&good());
    let pointer = "urdf = \"arm.urdf\"\ntip = \"hand\"\n";
    let path = written("tip", &[("arm.toml", pointer), ("arm.urdf", &urdf)]);
    let text =
        swingarm_codegen::load(&path).map_or_else(|e| e.to_string(), |_| "accepted".to_owned());
    assert!(
        text.contains("arm.toml:2:7: error: the tip link \"hand\" is not a link of the URDF"),
        "{text}"
    );
}

/// The URDF's errors, as printed, or `None` when it is accepted.
fn refused(text: &str) -> Option<String> {
    parse(text, "arm.urdf", &UrdfOptions::default())
        .err()
        .map(|e| e.to_string())
}

/// Each message names the real problem: a URDF without links, an empty file, a joint
/// without a `type`, a link that is both base and tip, and several roots or leaves in a
/// URDF read directly (the choice is made in a TOML that points to it).
#[test]
fn misleading_messages_name_the_real_problem() {
    let cases: [(String, &str); 7] = [
        (
            "<robot name=\"empty\"/>".to_owned(),
            "arm.urdf: error: the URDF declares no <link>; an arm is links joined by revolute or \
             continuous joints",
        ),
        (
            "<robot name=\"e\"><joint name=\"j\" type=\"fixed\"><parent link=\"a\"/><child \
             link=\"b\"/></joint></robot>"
                .to_owned(),
            "arm.urdf: error: the URDF declares no <link>",
        ),
        (
            " \n".to_owned(),
            "arm.urdf: error: the URDF is empty; a URDF is a <robot name=\"…\"> element",
        ),
        (
            "<robot name=\"e\"><link name=\"a\"/></robot>".to_owned(),
            "arm.urdf: error: no joint below the link \"a\"; an arm needs at least one revolute \
             or continuous joint between its base and its tip",
        ),
        (
            robot(&good()).replace(" type=\"continuous\"", ""),
            "arm.urdf:6:1: error: joint \"elbow\": no `type`; write type=\"revolute\"",
        ),
        (
            robot(&good()).replace(
                "<link name=\"base\"/>",
                "<link name=\"base\"/><link name=\"x\"/>",
            ),
            "arm.urdf: error: the URDF has several root links (\"base\", \"x\"); choose the base \
             with `base = \"…\"` in a TOML description that points to this URDF",
        ),
        (
            robot(&good()).replace("<link name=\"base\"/>", "<link name=\"\"/>"),
            "arm.urdf:2:13: error: <link> with an empty `name`; every <link> needs one",
        ),
    ];
    for (text, expected) in cases {
        let errors = refused(&text).unwrap_or_else(|| "accepted".to_owned());
        assert!(
            errors.starts_with(expected),
            "expected {expected:?}, got:\n{errors}"
        );
    }
    let options = UrdfOptions {
        base: Some("upper".to_owned()),
        tip: Some("upper".to_owned()),
        ..UrdfOptions::default()
    };
    assert_eq!(
        error(&good(), &options),
        "arm.urdf: error: the tip link \"upper\" is the base link; choose a tip below it, so \
         that the chain between them has joints"
    );
}

#[test]
fn a_limit_override_of_a_fixed_joint_says_it_is_fixed() {
    let mut body = good();
    body.push(r#"<link name="tool"/>"#.to_owned());
    body.push(
        r#"<joint name="flange" type="fixed"><parent link="lower"/><child link="tool"/></joint>"#
            .to_owned(),
    );
    let urdf = robot(&body);
    let mut resolve = |_: &str| Ok((urdf.clone(), "arm.urdf".to_owned()));
    let pointer = "urdf = \"arm.urdf\"\nlimits = { flange = \"free\" }\n";
    let errors = swingarm_codegen::describe::described(pointer, "arm.toml", &mut resolve);
    assert_eq!(
        errors.err().map(|e| e.to_string()).as_deref(),
        Some(
            "arm.toml:2:12: error: `limits`: \"flange\" is a fixed joint in arm.urdf; its joints \
             are \"shoulder\", \"elbow\""
        )
    );
}

/// Folded numbers are held to the admissible ranges too: twenty links of 1e6 kg fixed to
/// the last moving link weigh 2e7 kg together, and origins of 900 m composed through
/// fixed joints place the tip 4.5 km away; each is refused at the moving joint.
#[test]
fn folded_numbers_stay_in_the_admissible_ranges() {
    let mut heavy = good();
    let mut far = good();
    for k in 0..20 {
        let parent = if k == 0 {
            "lower".to_owned()
        } else {
            format!("w{}", k - 1)
        };
        heavy.push(link(&format!("w{k}")).replace("value=\"1\"", "value=\"1e6\""));
        heavy.push(format!(r#"<joint name="f{k}" type="fixed"><parent link="{parent}"/><child link="w{k}"/></joint>"#));
    }
    for k in 0..5 {
        let parent = if k == 0 {
            "lower".to_owned()
        } else {
            format!("t{}", k - 1)
        };
        far.push(format!(r#"<link name="t{k}"/>"#));
        far.push(format!(r#"<joint name="g{k}" type="fixed"><origin xyz="900 0 0"/><parent link="{parent}"/><child link="t{k}"/></joint>"#));
    }
    let heavy = refused(&robot(&heavy)).unwrap_or_default();
    assert!(
        heavy.starts_with(
            "arm.urdf:6:1: error: joint \"elbow\" (joint 2): the mass of the links it moves = \
             20000001.0 kg is outside the admissible range 0, or 1e-6 kg <= m <= 1e6 kg"
        ),
        "{heavy}"
    );
    let far = refused(&robot(&far)).unwrap_or_default();
    assert!(
        far.contains(
            "arm.urdf:6:1: error: joint \"elbow\" (joint 2): the x component of the origin of \
             the next frame = 4500.0 m is outside the admissible range |x| <= 1e3 m"
        ),
        "{far}"
    );
}

/// About a mebibyte of URDF in each hostile shape, the size limit: every one is answered
/// well within a generous bound (the tree checks are linear; 9,500 fixed joints took
/// more than 30 s when they were not), with messages of bounded size (lists of names
/// are cut, long names shortened).
#[test]
fn hostile_urdf_shapes_are_answered_in_bounded_work() {
    let line = |k: usize, parent: String, child: String, kind: &str| {
        format!(
            "<link name=\"{child}\"/><joint name=\"j{k}\" type=\"{kind}\"><parent \
             link=\"{parent}\"/><child link=\"{child}\"/></joint>\n"
        )
    };
    let shape = |count: usize, body: &dyn Fn(usize) -> String| -> String {
        let mut text = String::from("<robot name=\"shape\">\n<link name=\"l0\"/>\n");
        (1..=count).for_each(|k| text.push_str(&body(k)));
        text + "</robot>\n"
    };
    let long = "n".repeat(500_000);
    let shapes: Vec<(&str, String)> = vec![
        (
            "9,500 fixed joints in a chain",
            shape(9_500, &|k| {
                line(k, format!("l{}", k - 1), format!("l{k}"), "fixed")
            }),
        ),
        (
            "a chain of 9,000 continuous joints",
            shape(9_000, &|k| {
                line(k, format!("l{}", k - 1), format!("l{k}"), "continuous")
            }),
        ),
        (
            "9,500 leaves on one root",
            shape(9_500, &|k| {
                line(k, "l0".to_owned(), format!("l{k}"), "fixed")
            }),
        ),
        (
            "a cycle of 9,500 joints",
            shape(9_500, &|k| {
                line(
                    k,
                    format!("l{}", k % 9_500),
                    format!("l{}", k % 9_500 + 1),
                    "fixed",
                )
            })
            .replace("<link name=\"l9500\"/>", ""),
        ),
        (
            "9,000 undeclared parents",
            shape(9_000, &|k| {
                line(k, format!("missing{k}"), format!("l{k}"), "fixed")
            }),
        ),
        (
            "9,000 joints onto one child",
            shape(9_000, &|k| {
                line(k, "l0".to_owned(), "c".to_owned(), "fixed")
            }),
        ),
        (
            "30,000 roots",
            shape(30_000, &|k| format!("<link name=\"r{k}\"/>\n")),
        ),
        (
            "two links with 500 kB names",
            robot(&good()).replace("\"lower\"", &format!("\"{long}\"")),
        ),
        (
            "140,000 nested elements",
            format!(
                "<robot name=\"a\">{}{}</robot>",
                "<a>".repeat(140_000),
                "</a>".repeat(140_000)
            ),
        ),
    ];
    for (name, text) in shapes {
        assert!(text.len() < 1 << 20, "{name}: {} bytes", text.len());
        let start = std::time::Instant::now();
        let answer = refused(&text).unwrap_or_default();
        let elapsed = start.elapsed();
        assert!(elapsed.as_secs() < 10, "{name}: {elapsed:?}");
        assert!(
            answer.len() < 4 * text.len(),
            "{name}: {} bytes of messages",
            answer.len()
        );
    }
}
