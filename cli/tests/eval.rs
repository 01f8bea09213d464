//! `swingarm eval` as a user runs it: the JSON shape scripts depend on, the table, and
//! clear errors with a non-zero exit for bad arguments.

#![allow(clippy::panic, reason = "a test helper fails the test by panicking")]

mod common;

use common::{stderr, stdout, swingarm};

use serde_json::Value;

const SEC_6_2_1: &str = "3pi/4,-pi/2,-pi/2,-2.58,pi,0,0";

#[test]
fn json_has_the_documented_shape() {
    let output = swingarm(&["eval", "robots/k1207i.toml", "--q", SEC_6_2_1, "--json"]);
    assert!(output.status.success(), "{}", stderr(&output));
    let json: Value = match serde_json::from_str(&stdout(&output)) {
        Ok(json) => json,
        Err(why) => panic!("not JSON ({why}):\n{}", stdout(&output)),
    };
    let keys: Vec<&str> = json
        .as_object()
        .map(|o| o.keys().map(String::as_str).collect())
        .unwrap_or_default();
    assert_eq!(keys, ["robot", "dof", "q", "joints", "hand"]);
    assert_eq!(json["robot"], "K1207i");
    assert_eq!(json["dof"], 7);
    assert_eq!(json["q"].as_array().map(Vec::len), Some(7));
    assert!(
        (json["q"][0].as_f64().unwrap_or(0.0) - 3.0 * std::f64::consts::FRAC_PI_4).abs() < 1e-15
    );
    let joints = json["joints"].as_array().cloned().unwrap_or_default();
    assert_eq!(joints.len(), 7);
    for (k, joint) in joints.iter().enumerate() {
        let keys: Vec<&str> = joint
            .as_object()
            .map(|o| o.keys().map(String::as_str).collect())
            .unwrap_or_default();
        assert_eq!(
            keys,
            [
                "joint",
                "swing_angle",
                "degenerate",
                "conditioning",
                "degeneracy",
                "gradient",
                "hessian"
            ]
        );
        assert_eq!(joint["joint"], k + 1, "joints are numbered from 1");
        let defined = joint["gradient"].is_array();
        assert_eq!(defined, joint["hessian"].is_array());
        if defined {
            assert_eq!(joint["gradient"].as_array().map(Vec::len), Some(7));
            let rows = joint["hessian"].as_array().cloned().unwrap_or_default();
            assert!(
                rows.len() == 7
                    && rows
                        .iter()
                        .all(|row| row.as_array().map(Vec::len) == Some(7))
            );
            assert_eq!(joint["degenerate"], false);
        }
    }
    // Sec. 6.2.3: joint 7's swing angle is zero by Eq. 7, its gradient undefined here.
    assert_eq!(joints[6]["degenerate"], true);
    assert_eq!(joints[6]["swing_angle"], 0.0);
    assert!(joints[6]["gradient"].is_null() && joints[6]["hessian"].is_null());
    // Sec. 6.2.1: θ̂_4 ≈ 0 at q4 = −2.58 (two printed decimals) and ∂θ̂_4/∂q1 = −1.
    assert!(joints[3]["swing_angle"].as_f64().map(f64::abs) < Some(0.01));
    assert!((joints[3]["gradient"][0].as_f64().unwrap_or(0.0) + 1.0).abs() < 1e-9);
    let hand = &json["hand"];
    assert_eq!(hand["position"].as_array().map(Vec::len), Some(3));
    assert!(hand["rotation"].as_array().is_some_and(
        |rows| rows.len() == 3 && rows.iter().all(|r| r.as_array().map(Vec::len) == Some(3))
    ));
}

#[test]
fn table_names_every_joint_from_one() {
    let output = swingarm(&["eval", "robots/planar3r.toml", "--q", "-pi/2,0,0"]);
    assert!(output.status.success(), "{}", stderr(&output));
    let text = stdout(&output);
    assert!(
        text.starts_with("Planar3R (3 joints) at q = [-1.570796,  0.000000,  0.000000]"),
        "{text}"
    );
    for number in 1..=3 {
        assert!(
            text.contains(&format!("Hessian of joint {number}'s swing angle")),
            "{text}"
        );
    }
    assert!(
        text.contains("hand position: [ 0.000000, -3.000000,  0.000000]"),
        "{text}"
    );
}

#[test]
fn bad_arguments_fail_with_a_clear_message() {
    let cases: &[(&[&str], &str)] = &[
        (
            &["eval", "robots/k1207i.toml", "--q", "0,0,0"],
            "--q gives 3 joint value(s) but K1207i has 7 joints",
        ),
        (
            &["eval", "robots/planar3r.toml", "--q", "0,zero,0"],
            "for '--q <Q1,Q2,…>': value 2 (`zero`)",
        ),
        (
            &["eval", "robots/planar3r.toml", "--q", "0,,0"],
            "value 2 (``)",
        ),
        (
            &["eval", "robots/planar3r.toml", "--q", "0,inf,0"],
            "for '--q <Q1,Q2,…>': value 2",
        ),
        (
            &["eval", "robots/nowhere.toml", "--q", "0"],
            "robots/nowhere.toml",
        ),
        (&["eval", "robots/planar3r.toml"], "--q"),
    ];
    for (args, expected) in cases {
        let output = swingarm(args);
        let message = stderr(&output);
        assert!(!output.status.success(), "{args:?} succeeded");
        assert!(
            message.contains(expected),
            "{args:?}: expected {expected:?} in:\n{message}"
        );
        assert!(
            !message.contains("panicked"),
            "{args:?} panicked:\n{message}"
        );
    }
}

#[test]
fn a_urdf_file_is_a_description() {
    // The K-1207i's URDF, read directly: the root "base" to the single leaf "hand".
    let output = swingarm(&["eval", "robots/k1207i.urdf", "--q", "0,-1,0,-1,0,0,0"]);
    assert!(output.status.success(), "{}", stderr(&output));
    assert!(
        stdout(&output).starts_with("K1207i (7 joints)"),
        "{}",
        stdout(&output)
    );
    // A real arm with several leaves names them and asks for a tip.
    let output = swingarm(&["eval", "robots/panda.urdf", "--q", "0,0,0,0,0,0,0"]);
    assert!(!output.status.success());
    let message = stderr(&output);
    assert!(
        message.contains("several leaves")
            && message.contains("\"panda_hand_tcp\"")
            && !message.contains("panicked"),
        "{message}"
    );
}
