//! `swingarm workspace` (Fig. 4) and `swingarm report` as a user runs them.

#![allow(clippy::panic, reason = "a test fails by panicking")]

mod common;

use common::swingarm;

use std::path::PathBuf;

use serde_json::Value;

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("swingarm-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    dir
}

#[test]
fn planar_workspaces_are_fig_4() {
    let svg = scratch("fig4").with_extension("svg");
    let svg_arg = svg.display().to_string();
    let output = swingarm(&[
        "workspace",
        "robots/planar3r.toml",
        "--json",
        "--svg",
        &svg_arg,
    ]);
    assert!(
        output.status.success(),
        "{}",
        String::from_utf8_lossy(&output.stderr)
    );
    let json: Value =
        serde_json::from_slice(&output.stdout).unwrap_or_else(|why| panic!("not JSON: {why}"));
    let keys: Vec<&str> = json
        .as_object()
        .map(|o| o.keys().map(String::as_str).collect())
        .unwrap_or_default();
    assert_eq!(keys, ["robot", "free_swinging", "locking", "switching"]);
    // Fig. 4's caption: 7.7, 0.0 and 19.8 m² for any joint.
    for (kind, printed) in [
        ("free_swinging", "7.7"),
        ("locking", "0.0"),
        ("switching", "19.8"),
    ] {
        let any = json[kind]["any"].as_f64().unwrap_or(f64::NAN);
        assert_eq!(format!("{any:.1}"), printed, "{kind}: {any}");
        assert_eq!(json[kind]["per_joint"].as_array().map(Vec::len), Some(3));
    }
    let picture = std::fs::read_to_string(&svg).unwrap_or_default();
    assert!(
        picture.starts_with("<svg") && picture.matches("<rect").count() > 100,
        "the figure has its regions"
    );
    let _ = std::fs::remove_file(&svg);
}

#[test]
fn a_spatial_arm_answers_on_the_voxel_lattice() {
    let output = swingarm(&[
        "workspace",
        "robots/k1207i.toml",
        "--voxel",
        "0.4",
        "--json",
    ]);
    let message = String::from_utf8_lossy(&output.stderr);
    assert!(output.status.success(), "{message}");
    let json: Value =
        serde_json::from_slice(&output.stdout).unwrap_or_else(|why| panic!("not JSON: {why}"));
    assert_eq!(json["unit"], "m³");
    assert_eq!(
        json["locking"]["per_joint"].as_array().map(Vec::len),
        Some(7)
    );
}

#[test]
fn report_writes_the_papers_results() {
    let dir = scratch("report");
    let dir_arg = dir.display().to_string();
    let output = swingarm(&["report", "-o", &dir_arg]);
    assert!(
        output.status.success(),
        "{}",
        String::from_utf8_lossy(&output.stderr)
    );
    assert!(String::from_utf8_lossy(&output.stdout).contains("summary.md"));
    // The README's main command prints no warning about the bundled robots.
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert!(
        !stderr.to_lowercase().contains("warning"),
        "the bundled robots warn:\n{stderr}"
    );
    let summary = std::fs::read_to_string(dir.join("summary.md")).unwrap_or_default();
    for expected in [
        "## Planar3R",
        "## K1207i",
        "Post-failure joint ranges (Sec. 5.1)",
        "[-2.2801, -1.2477]",
        "19.8 m²",
        "Atan2[",
        "Dynamics of a free-swinging joint (Sec. 6.1.3, Figs. 3, 6, 7)",
        "![release](planar3r/release.svg)",
        "![joint error](planar3r/line_error.svg)",
        "![hand paths](planar3r/line_hand.svg)",
        "## A controller that survives a joint failure",
        "### `planar-fig5`",
        "### `k1207i-joint2`",
        "brake applied at q2 =",
        // Issue 19: the payload as symbols in the formulas, the grasp on generated code.
        "m_p = payload_mass (default 0 kg)",
        "### `k1207i-grasp`",
        "controller: 1 kHz on the generated parameterised K1207i code",
        "K_2 empty hand [-2.2801, -1.2477], loaded [",
        "runs on `K1207iParameterised`",
    ] {
        assert!(
            summary.contains(expected),
            "summary lacks {expected:?}:\n{summary}"
        );
    }
    for file in [
        "planar3r/formulas.txt",
        "planar3r/ranges.json",
        "planar3r/planar3r.table",
        "planar3r/workspace.svg",
        "k1207i/formulas.tex",
        "k1207i/k1207i.table",
        "planar3r/release.svg",
        "planar3r/line_error.svg",
        "planar3r/line_hand.svg",
        "scenarios/planar-fig5.svg",
        "scenarios/planar-line_arm.svg",
        "scenarios/k1207i-joint2.json",
        "scenarios/k1207i-grasp.json",
    ] {
        assert!(dir.join(file).is_file(), "{file} missing");
    }
    let formulas = std::fs::read_to_string(dir.join("k1207i/formulas.txt")).unwrap_or_default();
    assert!(
        formulas.contains("θ̂_7 ≡ 0 (Eq. 7) while m_p·c_p,x = m_p·c_p,y = 0"),
        "{formulas}"
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn report_names_a_missing_file() {
    let output = swingarm(&[
        "report",
        "robots/nowhere.toml",
        "-o",
        &scratch("missing").display().to_string(),
    ]);
    assert!(!output.status.success());
    let message = String::from_utf8_lossy(&output.stderr);
    assert!(
        message.contains("robots/nowhere.toml") && !message.contains("panicked"),
        "{message}"
    );
}
