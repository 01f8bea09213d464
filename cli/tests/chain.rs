//! Choosing and reading a description's chain from the command line: `--base`, `--tip`
//! and `--snap` on the commands that take a description, and `inspect`, which prints a
//! URDF's tree to choose from.

mod common;

use common::{json, stderr, stdout, swingarm};

#[test]
fn tip_and_base_choose_the_chain_of_a_urdf() {
    // The UR5's URDF has one leaf below `world`; `--tip` ends the chain at wrist 2
    // instead, five joints, and `--base` starts it at the shoulder.
    let five = json(&swingarm(&[
        "eval",
        "robots/ur5.urdf",
        "--tip",
        "wrist_2_link",
        "--q",
        "0,0,0,0,0",
        "--json",
    ]));
    assert_eq!(five["dof"], 5);
    let four = json(&swingarm(&[
        "eval",
        "robots/ur5.urdf",
        "--base",
        "shoulder_link",
        "--tip",
        "wrist_2_link",
        "--q",
        "0,0,0,0",
        "--json",
    ]));
    assert_eq!(four["dof"], 4);
    // Over a pointer's `tip`, the flag wins.
    let pointer = json(&swingarm(&[
        "eval",
        "robots/ur5.toml",
        "--tip",
        "wrist_3_link",
        "--q",
        "0,0,0,0,0,0",
        "--json",
    ]));
    assert_eq!(pointer["dof"], 6);
}

#[test]
fn a_tip_that_is_not_a_link_is_an_error_naming_it() {
    let output = swingarm(&["formulas", "robots/ur5.urdf", "--tip", "hand"]);
    assert_eq!(output.status.code(), Some(1));
    let text = stderr(&output);
    assert!(
        text.contains("the tip link \"hand\" is not a link of the URDF"),
        "{text}"
    );
}

#[test]
fn a_d_h_table_has_no_links_to_choose() {
    let output = swingarm(&["formulas", "robots/planar3r.toml", "--base", "link1"]);
    assert_eq!(output.status.code(), Some(1));
    assert!(
        stderr(&output).contains("this is a D-H table"),
        "{}",
        stderr(&output)
    );
}

#[test]
fn snapping_is_summarised_once_and_replaces_the_warnings() {
    let args = ["eval", "robots/xarm7.urdf", "--q", "0,0,0,0,0,0,0"];
    let warned = stderr(&swingarm(&args));
    assert_eq!(
        warned.matches("warning:").count(),
        1,
        "grouped into one: {warned}"
    );
    assert!(
        warned.contains("within 1e-4 of") && warned.contains("more like it, at lines"),
        "{warned}"
    );
    let snapped = swingarm(&[&args[..], &["--snap", "1e-4"]].concat());
    assert!(snapped.status.success());
    let text = stderr(&snapped);
    assert!(!text.contains("warning:"), "{text}");
    assert_eq!(text.matches("note: snapped").count(), 1, "{text}");
    assert!(
        text.contains("snapped 6 angles to multiples of π/2"),
        "{text}"
    );
}

#[test]
fn snap_tolerances_are_bounded() {
    for bad in ["0", "0.5", "-1e-4", "tiny"] {
        let output = swingarm(&["formulas", "robots/xarm7.urdf", "--snap", bad]);
        assert_eq!(output.status.code(), Some(2), "{bad}");
        assert!(
            stderr(&output).contains("--snap"),
            "{bad}: {}",
            stderr(&output)
        );
    }
}

#[test]
fn inspect_prints_the_tree_with_types_limits_masses_and_leaves() {
    let output = swingarm(&["inspect", "robots/panda.urdf"]);
    assert!(output.status.success(), "{}", stderr(&output));
    let text = stdout(&output);
    for expected in [
        "Robot \"panda\" (robots/panda.urdf): 13 links, 12 joints, 7 of them revolute or continuous",
        "panda_link0 (0.629769 kg)",
        "└ panda_joint4: revolute about (0, 0, 1), limits [-3.0718, -0.0698]",
        "└ panda_finger_joint1: prismatic about (0, 1, 0), limits [0, 0.04]",
        "└ panda_hand_tcp_joint: fixed",
        "  panda_hand_tcp (7)",
        "  panda_leftfinger (7)",
    ] {
        assert!(text.contains(expected), "{expected:?} in:\n{text}");
    }
    // A joint is printed under its parent link and above its child.
    let joint = text.find("└ panda_joint1").unwrap_or(0);
    let child = text.find("panda_link1 (").unwrap_or(0);
    assert!(joint > 0 && joint < child, "{text}");
}

#[test]
fn inspect_reports_a_broken_urdf_at_its_line() {
    let dir = std::env::temp_dir().join(format!("swingarm-inspect-{}", std::process::id()));
    let _ = std::fs::create_dir_all(&dir);
    let file = dir.join("broken.urdf");
    let written = std::fs::write(
        &file,
        "<robot name=\"r\">\n  <link name=\"a\"/>\n  <joint name=\"j\" type=\"fixed\">\n    \
         <parent link=\"a\"/><child link=\"b\"/>\n  </joint>\n</robot>\n",
    );
    assert!(written.is_ok());
    let output = swingarm(&["inspect", &file.display().to_string()]);
    let _ = std::fs::remove_dir_all(&dir);
    assert_eq!(output.status.code(), Some(1));
    let text = stderr(&output);
    assert!(
        text.contains("broken.urdf:4:") && text.contains("its child link \"b\" is not declared"),
        "{text}"
    );
}
