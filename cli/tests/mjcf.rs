//! Issue 17 §7: MJCF read into the same model as URDF. Each bundled arm's URDF is written
//! out as MJCF here (bodies nested as the URDF's links, `euler` in radians with the
//! fixed-axis sequence `XYZ`, which is URDF's `rpy`, the numbers copied as written), and
//! the two must load to the same chain to 1e-12 and evaluate identically; the vendored
//! Menagerie arm loads; hostile MJCF gets errors naming the place, never a panic.

#![allow(clippy::panic, reason = "a test fails by panicking")]

mod common;

use std::fmt::Write as _;
use std::path::Path;

use roxmltree::Node;
use swingarm::sample::Sampler;
use swingarm::{Arm as _, Config, Joint, Kinematics as _, SwingAngles};
use swingarm_bridge::{WithDof, reference, with_dof};
use swingarm_codegen::Model;
use swingarm_codegen::describe::snap::Snap;
use swingarm_codegen::describe::urdf::UrdfOptions;
use swingarm_codegen::describe::{Choice, mjcf};

fn root() -> &'static Path {
    Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/.."))
}

fn child_of<'a, 'i>(n: Node<'a, 'i>, tag: &str) -> Option<Node<'a, 'i>> {
    n.children().find(|c| c.has_tag_name(tag))
}

fn attr(n: Option<Node<'_, '_>>, key: &str, default: &str) -> String {
    n.and_then(|n| n.attribute(key))
        .unwrap_or(default)
        .to_owned()
}

/// The URDF `text` as MJCF: every link a body in its parent's, every joint the body's
/// joint (none for a fixed one).
fn to_mjcf(text: &str) -> String {
    let xml = roxmltree::Document::parse(text).unwrap_or_else(|e| panic!("{e}"));
    let robot = xml.root_element();
    let elements = |tag: &'static str| robot.children().filter(move |n| n.has_tag_name(tag));
    let link_of = |n: Node<'_, '_>, tag: &str| {
        child_of(n, tag)
            .and_then(|c| c.attribute("link"))
            .unwrap_or_default()
            .to_owned()
    };
    let children: Vec<String> = elements("joint").map(|j| link_of(j, "child")).collect();
    let root = elements("link")
        .filter_map(|l| l.attribute("name"))
        .find(|name| !children.iter().any(|c| c == name))
        .unwrap_or_else(|| panic!("no root"));
    let mut out = String::new();
    let _ = writeln!(
        out,
        "<mujoco model=\"{}\">\n  <compiler angle=\"radian\" eulerseq=\"XYZ\"/>\n  <worldbody>",
        robot.attribute("name").unwrap_or_default()
    );
    bodies(&mut out, robot, root, 2);
    out.push_str("  </worldbody>\n</mujoco>\n");
    out
}

/// The bodies below URDF link `link`, nested, indented `depth` levels.
fn bodies(out: &mut String, robot: Node<'_, '_>, link: &str, depth: usize) {
    let elements = |tag: &'static str| robot.children().filter(move |n| n.has_tag_name(tag));
    let link_of = |n: Node<'_, '_>, tag: &str| attr(child_of(n, tag), "link", "");
    let indent = "  ".repeat(depth);
    for joint in elements("joint").filter(|j| link_of(*j, "parent") == link) {
        let child = link_of(joint, "child");
        let origin = child_of(joint, "origin");
        let _ = writeln!(
            out,
            "{indent}<body name=\"{child}\" pos=\"{}\" euler=\"{}\">",
            attr(origin, "xyz", "0 0 0"),
            attr(origin, "rpy", "0 0 0")
        );
        let inner = format!("{indent}  ");
        let kind = joint.attribute("type").unwrap_or_default();
        let name = joint.attribute("name").unwrap_or_default();
        let axis = attr(child_of(joint, "axis"), "xyz", "1 0 0");
        let damping = attr(child_of(joint, "dynamics"), "damping", "0");
        let limit = child_of(joint, "limit");
        let range = format!(
            "{} {}",
            attr(limit, "lower", "0"),
            attr(limit, "upper", "0")
        );
        let hinge = format!("{inner}<joint name=\"{name}\" type=\"hinge\" axis=\"{axis}\"");
        match kind {
            "revolute" => _ = writeln!(out, "{hinge} range=\"{range}\" damping=\"{damping}\"/>"),
            "continuous" => _ = writeln!(out, "{hinge} limited=\"false\" damping=\"{damping}\"/>"),
            "prismatic" => {
                _ = writeln!(
                    out,
                    "{inner}<joint name=\"{name}\" type=\"slide\" axis=\"{axis}\" range=\"{range}\"/>"
                )
            }
            _ => {}
        }
        let link_node = elements("link").find(|l| l.attribute("name") == Some(child.as_str()));
        if let Some(inertial) = link_node.and_then(|l| child_of(l, "inertial")) {
            let origin = child_of(inertial, "origin");
            let tensor = child_of(inertial, "inertia");
            let i = |k: &str| attr(tensor, k, "0");
            let _ = writeln!(
                out,
                "{inner}<inertial pos=\"{}\" euler=\"{}\" mass=\"{}\" fullinertia=\"{} {} {} {} {} {}\"/>",
                attr(origin, "xyz", "0 0 0"),
                attr(origin, "rpy", "0 0 0"),
                attr(child_of(inertial, "mass"), "value", "0"),
                i("ixx"),
                i("iyy"),
                i("izz"),
                i("ixy"),
                i("ixz"),
                i("iyz")
            );
        }
        bodies(out, robot, &child, depth + 1);
        let _ = writeln!(out, "{indent}</body>");
    }
}

fn close(what: &str, a: &[f64], b: &[f64]) {
    assert_eq!(a.len(), b.len(), "{what}");
    for (x, y) in a.iter().zip(b) {
        assert!((x - y).abs() <= 1e-12, "{what}: {a:?} vs {b:?}");
    }
}

fn flat(m: &[[f64; 3]; 3]) -> Vec<f64> {
    m.iter().flatten().copied().collect()
}

/// The two models are the same chain to 1e-12.
fn same_chain(urdf: &Model, mjcf: &Model) {
    assert_eq!(urdf.dof(), mjcf.dof());
    assert_eq!(urdf.name, mjcf.name);
    assert_eq!(
        urdf.precision, mjcf.precision,
        "the same rounded quarter turns"
    );
    close(
        "base rotation",
        &flat(&urdf.base.rotation),
        &flat(&mjcf.base.rotation),
    );
    close(
        "base origin",
        &urdf.base.translation,
        &mjcf.base.translation,
    );
    for (k, (a, b)) in urdf.links.iter().zip(&mjcf.links).enumerate() {
        let what = format!("{} joint {}", urdf.name, k + 1);
        assert_eq!(a.name, b.name, "{what}");
        let (fa, fb) = (a.fixed(), b.fixed());
        close(&what, &flat(&fa.rotation), &flat(&fb.rotation));
        close(&what, &fa.translation, &fb.translation);
        close(&what, &[a.mass, a.friction], &[b.mass, b.friction]);
        close(&what, &a.com, &b.com);
        let zero = [[0.0; 3]; 3];
        close(
            &what,
            &flat(&a.inertia.unwrap_or(zero)),
            &flat(&b.inertia.unwrap_or(zero)),
        );
        assert_eq!(a.limits, b.limits, "{what}");
    }
}

struct Evaluate<'a>(&'a Model, &'a Model);

impl WithDof for Evaluate<'_> {
    type Output = ();
    fn run<const N: usize>(self) {
        let (Some(a), Some(b)) = (reference::<N>(self.0), reference::<N>(self.1)) else {
            panic!("{N} joints");
        };
        let mut sampler = Sampler::new(17);
        for _ in 0..200 {
            let limits = core::array::from_fn(|k| a.chain().links[k].limits);
            let q: Config<N> = sampler.config(&limits);
            for joint in Joint::<N>::all() {
                let (x, y) = (a.swing_gradient(joint, &q), b.swing_gradient(joint, &q));
                assert_eq!(x.state(), y.state());
                close("θ̂", &[x.angle()], &[y.angle()]);
                if let (Some(gx), Some(gy)) = (x.gradient(), y.gradient()) {
                    close("∇θ̂", gx.as_slice(), gy.as_slice());
                }
            }
            close(
                "hand",
                a.hand_pose(&q).position.as_slice(),
                b.hand_pose(&q).position.as_slice(),
            );
        }
    }
}

#[test]
fn every_bundled_urdf_written_as_mjcf_loads_to_the_same_chain() {
    let arms = [
        ("ur5.urdf", Some("tool0"), Some(1e-4)),
        ("ur5.urdf", Some("tool0"), None),
        ("panda.urdf", Some("panda_hand_tcp"), None),
        ("xarm7.urdf", Some("link_eef"), Some(1e-4)),
        ("k1207i.urdf", Some("hand"), None),
    ];
    for (file, tip, snap) in arms {
        let text = std::fs::read_to_string(root().join("robots").join(file))
            .unwrap_or_else(|e| panic!("{file}: {e}"));
        let options = UrdfOptions {
            tip: tip.map(str::to_owned),
            snap: snap.map(|t| Snap::new(t).unwrap_or_else(|e| panic!("{e}"))),
            ..UrdfOptions::default()
        };
        let urdf = swingarm_codegen::describe::urdf::parse(&text, file, &options)
            .unwrap_or_else(|e| panic!("{file}: {e}"));
        let written = to_mjcf(&text);
        let mjcf = mjcf::parse(&written, "written.xml", &options)
            .unwrap_or_else(|e| panic!("{file} as MJCF: {e}\n{written}"));
        same_chain(&urdf.model, &mjcf.model);
        assert_eq!(
            urdf.snapped.map(|s| s.angles),
            mjcf.snapped.map(|s| s.angles)
        );
        with_dof(urdf.model.dof(), Evaluate(&urdf.model, &mjcf.model));
    }
}

#[test]
fn the_command_line_reads_mjcf_with_base_and_tip() {
    let dir = std::env::temp_dir().join(format!("swingarm-mjcf-{}", std::process::id()));
    let _ = std::fs::create_dir_all(&dir);
    let text = std::fs::read_to_string(root().join("robots/ur5.urdf")).unwrap_or_default();
    let file = dir.join("ur5.xml");
    let _ = std::fs::write(&file, to_mjcf(&text));
    let shown = file.display().to_string();
    let args = [
        "eval",
        &shown,
        "--tip",
        "tool0",
        "--snap",
        "1e-4",
        "--q",
        "0.1,0.2,0.3,0.4,0.5,0.6",
        "--json",
    ];
    let from_mjcf = common::json(&common::swingarm(&args));
    let args = [
        "eval",
        "robots/ur5.toml",
        "--q",
        "0.1,0.2,0.3,0.4,0.5,0.6",
        "--json",
    ];
    let from_toml = common::json(&common::swingarm(&args));
    for k in 0..6 {
        let (a, b) = (&from_mjcf["joints"][k], &from_toml["joints"][k]);
        let diff = (common::number(&a["swing_angle"]) - common::number(&b["swing_angle"])).abs();
        assert!(diff <= 1e-12, "joint {}: {a} vs {b}", k + 1);
    }
    let formulas = common::swingarm(&[
        "formulas",
        &shown,
        "--base",
        "world",
        "--tip",
        "wrist_3_link",
    ]);
    assert!(formulas.status.success(), "{}", common::stderr(&formulas));
    let _ = std::fs::remove_dir_all(&dir);
}

/// Loads `text` as an MJCF file and returns the error text (it must be an error).
fn refused(text: &str) -> String {
    match mjcf::parse(text, "hostile.xml", &UrdfOptions::default()) {
        Ok(_) => panic!("accepted:\n{text}"),
        Err(errors) => errors.to_string(),
    }
}

#[test]
fn geometry_derived_inertia_is_refused_naming_the_place() {
    let from_geoms = "<mujoco>\n<worldbody>\n<body name=\"a\">\n<joint name=\"j\" axis=\"0 1 0\"/>\n<geom size=\"0.1\"/>\n</body>\n</worldbody>\n</mujoco>";
    let message = refused(from_geoms);
    assert!(
        message.contains("hostile.xml:5:1") && message.contains("inertiafromgeom"),
        "{message}"
    );
    let compiler = "<mujoco>\n<compiler inertiafromgeom=\"true\"/>\n<worldbody/>\n</mujoco>";
    let message = refused(compiler);
    assert!(
        message.contains("hostile.xml:2:") && message.contains("explicit"),
        "{message}"
    );
}

#[test]
fn hostile_mjcf_gets_errors_never_a_panic() {
    let body = |inner: &str| {
        format!(
            "<mujoco><worldbody><body name=\"a\">{inner}<inertial pos=\"0.1 0 0\" mass=\"1\" diaginertia=\"1 1 1\"/></body></worldbody></mujoco>"
        )
    };
    let cases = [
        ("", "empty"),
        ("<mujoco", "malformed XML"),
        ("<robot name=\"x\"/>", "the top element is <robot>"),
        ("<mujoco/>", "no <worldbody>"),
        (&body("<joint axis=\"0 0 0\"/>"), "the axis is zero"),
        (&body("<joint axis=\"nan 0 1\"/>"), "finite numbers"),
        (
            &body("<joint type=\"cylindrical\"/>"),
            "not an MJCF joint type",
        ),
        (&body("<joint range=\"2 1\"/>"), "lower limit is above"),
        (&body("<joint range=\"-1e9 1e9\"/>"), "range"),
        (
            &body("<joint class=\"nope\"/>"),
            "no <default class=\"nope\">",
        ),
        (
            &body("<joint limited=\"maybe\" range=\"0 1\"/>"),
            "write \"true\"",
        ),
        (&body("<joint damping=\"-1\"/>"), "damping is >= 0"),
        (&body("<joint ref=\"0.5\"/>"), "reference position"),
        (&body("<joint/><joint/>"), "2 joints in one body"),
        (&body("<freejoint/>"), "\"free\""),
        (
            "<mujoco><worldbody><body name=\"a\" quat=\"0 0 0 0\"><joint/><inertial pos=\"0 0 0\" mass=\"1\" diaginertia=\"1 1 1\"/></body></worldbody></mujoco>",
            "is zero",
        ),
        (
            "<mujoco><worldbody><body name=\"a\" quat=\"1 0 0 0\" euler=\"0 0 0\"><joint/></body></worldbody></mujoco>",
            "an orientation is written once",
        ),
        (
            "<mujoco><worldbody><body name=\"a\"><joint/><inertial pos=\"0 0 0\" mass=\"1\" diaginertia=\"1 1 5\"/></body></worldbody></mujoco>",
            "triangle",
        ),
        (
            "<mujoco><worldbody><body name=\"a\"><joint/><inertial mass=\"1\" diaginertia=\"1 1 1\"/></body></worldbody></mujoco>",
            "needs pos",
        ),
        (
            "<mujoco><include file=\"other.xml\"/><worldbody/></mujoco>",
            "<include> is not read",
        ),
        (
            "<mujoco><compiler angle=\"gradian\"/><worldbody/></mujoco>",
            "\"degree\" or \"radian\"",
        ),
        (
            "<mujoco><compiler eulerseq=\"xyw\"/><worldbody/></mujoco>",
            "eulerseq",
        ),
    ];
    for (text, expected) in cases {
        let message = refused(text);
        assert!(message.contains(expected), "{text}\n→ {message}");
    }
    let deep = format!(
        "<mujoco><worldbody>{}{}</worldbody></mujoco>",
        "<body><joint/><inertial pos=\"0.1 0 0\" mass=\"1\" diaginertia=\"1 1 1\"/>".repeat(400),
        "</body>".repeat(400)
    );
    let message = refused(&deep);
    assert!(message.contains("joints"), "{message:.300}");
}

#[test]
fn a_text_is_told_apart_from_a_urdf() {
    assert!(mjcf::is_mjcf("<mujoco/>"));
    assert!(!mjcf::is_mjcf("<robot name=\"r\"/>"));
    assert!(!mjcf::is_mjcf("<mujoco"));
    let _ = Choice::default();
}
