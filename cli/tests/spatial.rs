//! `swingarm workspace` on the voxel lattice as a user runs it: a spatial arm's volumes,
//! the planar arm's section with its convergence table (Fig. 4's areas), the PLY point
//! clouds, and arguments refused.

#![allow(clippy::panic, reason = "a test helper fails the test by panicking")]

mod common;

use std::path::PathBuf;

use common::{json, keys, number, stderr, swingarm};
use serde_json::Value;

fn scratch(name: &str) -> PathBuf {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join(name);
    let _ = std::fs::remove_dir_all(&dir);
    dir
}

fn numbers(v: &Value) -> Vec<f64> {
    v.as_array()
        .map(|a| a.iter().map(number).collect())
        .unwrap_or_default()
}

#[test]
fn a_spatial_arm_has_volumes_per_mode_and_joint() {
    let v = json(&swingarm(&[
        "workspace",
        "robots/ur5.toml",
        "--voxel",
        "0.25",
        "--json",
    ]));
    assert_eq!(
        keys(&v),
        [
            "robot",
            "voxel",
            "section",
            "unit",
            "free_swinging",
            "locking",
            "switching",
            "joints",
            "convergence"
        ]
    );
    assert_eq!(
        (v["unit"].as_str(), v["section"].as_bool()),
        (Some("m³"), Some(false))
    );
    assert!(v["convergence"].is_null());
    let locking = numbers(&v["locking"]["per_joint"]);
    let switching = numbers(&v["switching"]["per_joint"]);
    assert_eq!(locking.len(), 6);
    for (l, s) in locking.iter().zip(&switching) {
        assert!(l <= s, "locking {l} within switching {s}");
    }
    for kind in ["free_swinging", "locking", "switching"] {
        let any = number(&v[kind]["any"]);
        assert!(
            numbers(&v[kind]["per_joint"]).iter().all(|&x| any <= x),
            "{kind}"
        );
    }
    let joint = &v["joints"][0];
    assert_eq!(
        keys(joint),
        [
            "joint",
            "lock_range",
            "locks",
            "margin",
            "sampled_voxels",
            "per_lock",
            "k_segments"
        ]
    );
    assert_eq!(joint["per_lock"].as_array().map(Vec::len), Some(5));
}

/// Fig. 4 on the planar arm's section z = 0 at 20, 10 and 5 cm: the finest row's
/// any-joint areas within 2 % of 7.678, 0.0 and 19.835 m², the error estimate the last
/// change; and one PLY file per mode and joint whose points are the voxels counted.
#[test]
fn the_planar_section_converges_to_fig_4_and_writes_ply() {
    let dir = scratch("ply");
    let dir_arg = dir.display().to_string();
    let out = swingarm(&[
        "workspace",
        "robots/planar3r.toml",
        "--voxel",
        "0.2",
        "--convergence",
        "--ply",
        &dir_arg,
        "--json",
    ]);
    let v = json(&out);
    assert_eq!(
        (v["unit"].as_str(), v["section"].as_bool()),
        (Some("m²"), Some(true))
    );
    let rows = v["convergence"]["rows"]
        .as_array()
        .cloned()
        .unwrap_or_default();
    assert_eq!(
        rows.iter().map(|r| number(&r["voxel"])).collect::<Vec<_>>(),
        [0.2, 0.1, 0.05]
    );
    for (kind, fig4) in [
        ("free_swinging", 7.678),
        ("locking", 0.0),
        ("switching", 19.835),
    ] {
        let fine = number(&rows[2][kind]["any"]);
        assert!(
            (fine - fig4).abs() <= 0.02 * 19.835,
            "{kind}: {fine} vs Fig. 4 {fig4}"
        );
        let change = (fine - number(&rows[1][kind]["any"])).abs();
        assert!((number(&v["convergence"]["error"][kind]["any"]) - change).abs() < 1e-12);
    }
    assert!(stderr(&out).contains("PLY"));
    let names: Vec<String> = ["free-swinging", "locking", "switching"]
        .iter()
        .flat_map(|k| ["joint1", "joint2", "joint3", "any"].map(|j| format!("{k}-{j}.ply")))
        .collect();
    for name in &names {
        let text = std::fs::read_to_string(dir.join(name)).unwrap_or_default();
        assert!(text.starts_with("ply\nformat ascii 1.0\n"), "{name}");
        let vertices: usize = text
            .lines()
            .find_map(|l| l.strip_prefix("element vertex "))
            .and_then(|n| n.parse().ok())
            .unwrap_or(usize::MAX);
        let body = text.split("end_header\n").nth(1).unwrap_or_default();
        assert_eq!(body.lines().count(), vertices, "{name}");
    }
    let text = std::fs::read_to_string(dir.join("switching-any.ply")).unwrap_or_default();
    let points = text
        .split("end_header\n")
        .nth(1)
        .unwrap_or_default()
        .lines()
        .count();
    let area = number(&v["switching"]["any"]);
    assert!(
        (points as f64 * 0.04 - area).abs() < 1e-9,
        "{points} points, {area} m²"
    );
}

#[test]
fn bad_voxel_arguments_are_refused() {
    for bad in ["0", "nan", "3", "-0.1", "x"] {
        let out = swingarm(&["workspace", "robots/ur5.toml", "--voxel", bad]);
        assert!(
            !out.status.success() && stderr(&out).contains("--voxel"),
            "{bad}: {}",
            stderr(&out)
        );
    }
    let out = swingarm(&[
        "workspace",
        "robots/planar3r.toml",
        "--voxel",
        "0.2",
        "--svg",
        "x.svg",
    ]);
    assert!(!out.status.success() && stderr(&out).contains("--svg"));
    let out = swingarm(&["workspace", "robots/ur5.toml", "--ply", "robots/ur5.toml"]);
    assert!(
        !out.status.success() && stderr(&out).contains("--ply"),
        "{}",
        stderr(&out)
    );
}
