//! What the chosen chain carries is what is validated and warned about: links off the
//! chain are not checked, inertia rounding is clamped and said, repeated warnings are one,
//! snapping reads rounded quarter turns as exact, and a description can hold joints or
//! silence its warnings.

use swingarm_codegen::describe::snap::Snap;
use swingarm_codegen::describe::urdf::{UrdfOptions, parse};
use swingarm_codegen::describe::{Described, described};
use swingarm_codegen::{Errors, Geometry};

/// A link with `inertia` (the six attributes) and one kilogram.
fn link(name: &str, inertia: &str) -> String {
    format!(
        r#"<link name="{name}"><inertial><origin xyz="0 0 0.1"/><mass value="1"/><inertia {inertia}/></inertial></link>"#
    )
}

const GOOD: &str = r#"ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01""#;

/// A revolute joint about y with its origin turned by `rpy`.
fn joint(name: &str, parent: &str, child: &str, rpy: &str) -> String {
    format!(
        r#"<joint name="{name}" type="revolute"><origin xyz="0 0 0.3" rpy="{rpy}"/><parent link="{parent}"/><child link="{child}"/><axis xyz="0 1 0"/><limit lower="-1" upper="1"/></joint>"#
    )
}

fn fixed(name: &str, parent: &str, child: &str) -> String {
    format!(
        r#"<joint name="{name}" type="fixed"><parent link="{parent}"/><child link="{child}"/></joint>"#
    )
}

/// A base with an antenna whose inertia is nonsense, a torso, and a two-joint arm whose
/// origins are turned by rpy roll 1.5708.
fn robot() -> String {
    let body = [
        r#"<link name="base"/>"#.to_owned(),
        // Eigenvalue −3.5e-8 of a 6e-8 tensor: refused if anything carried it.
        link(
            "antenna",
            r#"ixx="0.00000002371" ixy="0.00000006119" ixz="0.00000001179" iyy="0.00000002833" iyz="0.00000000774" izz="0.00000003849""#,
        ),
        fixed("antenna_joint", "base", "antenna"),
        r#"<link name="torso"/>"#.to_owned(),
        fixed("torso_joint", "base", "torso"),
        link("upper", GOOD),
        link("lower", GOOD),
        joint("shoulder", "torso", "upper", "1.5708 0 0"),
        joint("elbow", "upper", "lower", "1.5708 0 0"),
    ];
    format!("<robot name=\"mobile\">\n{}\n</robot>\n", body.join("\n"))
}

fn options(base: &str, tip: &str, snap: Option<f64>) -> UrdfOptions {
    UrdfOptions {
        base: Some(base.to_owned()),
        tip: Some(tip.to_owned()),
        snap: snap.and_then(|t| Snap::new(t).ok()),
        ..UrdfOptions::default()
    }
}

#[test]
fn links_off_the_chain_are_not_validated() -> Result<(), Errors> {
    // From the root, the antenna hangs off the chain's fixed base: still not carried.
    let from_torso = parse(&robot(), "mobile.urdf", &options("torso", "lower", None))?;
    assert_eq!(from_torso.model.dof(), 2);
    let from_base = parse(&robot(), "mobile.urdf", &options("base", "lower", None))?;
    assert_eq!(from_base.model.dof(), 2);
    // Carried by the chain (a tip beyond it), the antenna is refused.
    let carried = robot().replace(
        r#"<joint name="antenna_joint" type="fixed"><parent link="base"/>"#,
        r#"<joint name="antenna_joint" type="fixed"><parent link="lower"/>"#,
    );
    let refused = parse(&carried, "mobile.urdf", &options("torso", "lower", None));
    let message = refused.err().map(|e| e.to_string()).unwrap_or_default();
    assert!(
        message.contains("link \"antenna\": `inertia` is not positive semi-definite"),
        "{message}"
    );
    Ok(())
}

#[test]
fn repeated_warnings_are_one_with_the_lines_and_snapping_replaces_them() -> Result<(), Errors> {
    let kept = parse(&robot(), "mobile.urdf", &options("torso", "lower", None))?;
    assert_eq!(kept.warnings.len(), 1, "{:?}", kept.warnings);
    let warning = kept.warnings[0].to_string();
    assert!(
        warning.contains("rpy roll = 1.5708 is within 1e-4 of pi/2")
            && warning.contains("(and 1 more like it, at lines 10)"),
        "{warning}"
    );
    assert_eq!(kept.snapped, None);
    let snapped = parse(
        &robot(),
        "mobile.urdf",
        &options("torso", "lower", Some(1e-4)),
    )?;
    assert!(snapped.warnings.is_empty(), "{:?}", snapped.warnings);
    let summary = snapped.snapped.map(|s| (s.angles, s.axes));
    assert_eq!(summary, Some((2, 0)));
    // Exact quarter turns: every rotation entry is 0 or ±1.
    for link in &snapped.model.links {
        let Geometry::Transform(t) = &link.geometry else {
            continue;
        };
        for &x in t.rotation.iter().flatten() {
            assert!([0.0, 1.0, -1.0].contains(&x), "{x}");
        }
    }
    Ok(())
}

#[test]
fn inertia_within_rounding_is_clamped_and_said() -> Result<(), Errors> {
    // izz exceeds ixx + iyy by 5e-5 of the largest moment: rounding, clamped.
    let text = robot().replace(
        &link("lower", GOOD),
        &link(
            "lower",
            r#"ixx="0.5" ixy="0" ixz="0" iyy="0.5" iyz="0" izz="1.00005""#,
        ),
    );
    let read = parse(&text, "mobile.urdf", &options("torso", "lower", Some(1e-4)))?;
    let warnings: Vec<String> = read.warnings.iter().map(ToString::to_string).collect();
    assert_eq!(warnings.len(), 1, "{warnings:?}");
    assert!(
        warnings[0].contains("link \"lower\": `inertia` misses plausibility")
            && warnings[0].contains("clamped a principal moment"),
        "{warnings:?}"
    );
    let izz = read.model.links[1].inertia.map(|i| i[2][2]);
    assert!(izz.is_some_and(|z| z < 1.00005), "{izz:?}");
    Ok(())
}

/// A pointer's text read with the robot above as its URDF.
fn pointer(text: &str) -> Result<Described, Errors> {
    let urdf = robot();
    let mut resolve = |_: &str| Ok((urdf.clone(), "mobile.urdf".to_owned()));
    described(text, "mobile.toml", &mut resolve)
}

#[test]
fn a_pointer_snaps_holds_and_silences() -> Result<(), Errors> {
    let head = "urdf = \"mobile.urdf\"\nbase = \"torso\"\ntip = \"lower\"\n";
    let snapped = pointer(&format!("{head}snap = 1e-4\n"))?;
    assert!(snapped.warnings.is_empty() && snapped.snapped.is_some());
    let quiet = pointer(&format!("{head}warnings = \"allow\"\n"))?;
    assert!(quiet.warnings.is_empty() && quiet.snapped.is_none());
    for (bad, expected) in [
        (
            "snap = 0.5\n",
            "`snap`: a snapping tolerance is a number of radians above 0",
        ),
        (
            "warnings = \"off\"\n",
            "`warnings` = \"off\": write \"warn\"",
        ),
        (
            "held = [\"shoulder\"]\n",
            "`held`: \"shoulder\" is not a moving joint off the chain",
        ),
    ] {
        let message = pointer(&format!("{head}{bad}"))
            .err()
            .map(|e| e.to_string());
        assert!(
            message.as_deref().is_some_and(|m| m.contains(expected)),
            "{bad}: {message:?}"
        );
    }
    Ok(())
}

#[test]
fn a_d_h_table_silences_its_warnings_with_warnings_allow() -> Result<(), Errors> {
    let table = "name = \"Arm\"\nconvention = \"dh-paul\"\ngravity_up = [0.0, 9.8, 0.0]\n\
                 [[link]]\na = 1.0\nd = 0.0\nalpha = 1.5708\nmass = 1.0\ncom = [0.0, 0.0, 0.0]\n\
                 limits = \"free\"\n";
    let warned = swingarm_codegen::parse_toml(table, "arm.toml")?;
    assert_eq!(warned.warnings.len(), 1, "{:?}", warned.warnings);
    let quiet =
        swingarm_codegen::parse_toml(&format!("warnings = \"allow\"\n{table}"), "arm.toml")?;
    assert!(quiet.warnings.is_empty());
    Ok(())
}
