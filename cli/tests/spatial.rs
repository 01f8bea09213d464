//! `swingarm workspace` on the voxel lattice as a user runs it: a spatial arm's volumes,
//! the planar arm's section with its convergence table (Fig. 4's areas), the PLY point
//! clouds, the slices as SVG, shards merged to the single run's result, a run resumed
//! from its work folder, and arguments refused.

#![allow(clippy::panic, reason = "a test helper fails the test by panicking")]

mod common;
mod svg;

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
        // The last change, or the rest of the geometric series of the last two changes
        // when they shrink slower than by half (null when they do not shrink).
        let last = fine - number(&rows[1][kind]["any"]);
        let previous = number(&rows[1][kind]["any"]) - number(&rows[0][kind]["any"]);
        let ratio = last.abs() / previous.abs();
        let slower = previous != 0.0 && last.signum() == previous.signum() && ratio > 0.5;
        let error = &v["convergence"]["error"][kind]["any"];
        if slower && ratio >= 1.0 {
            assert!(error.is_null(), "{kind}: not converged, yet {error}");
        } else {
            let expected = if slower {
                last.abs() * ratio / (1.0 - ratio)
            } else {
                last.abs()
            };
            assert!((number(error) - expected).abs() < 1e-12, "{kind}: {error}");
        }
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

/// Shard `k_of_n` (as `2/4`) of the UR5's workspaces on 30 cm voxels, written to `file`.
fn ur5_shard(k_of_n: &str, file: &str) -> std::process::Output {
    swingarm(&[
        "workspace",
        "robots/ur5.toml",
        "--voxel",
        "0.3",
        "--shard",
        k_of_n,
        "-o",
        file,
    ])
}

/// Issue 22 §5: the UR5's computation in 4 shards, merged, prints the single run's JSON
/// byte for byte and writes the same PLY files.
#[test]
fn four_shards_merge_to_the_single_run_bit_for_bit() {
    let dir = scratch("shards");
    let path = |name: &str| dir.join(name).display().to_string();
    let single = swingarm(&[
        "workspace",
        "robots/ur5.toml",
        "--voxel",
        "0.3",
        "--json",
        "--ply",
        &path("single"),
    ]);
    assert!(single.status.success(), "{}", stderr(&single));
    let mut shards = Vec::new();
    for k in 1..=4 {
        let file = path(&format!("shard-{k}.json"));
        let out = ur5_shard(&format!("{k}/4"), &file);
        assert!(out.status.success(), "{}", stderr(&out));
        assert!(common::stdout(&out).contains(&format!("shard {k}/4")));
        shards.push(file);
    }
    let mut args = vec!["workspace", "merge", "robots/ur5.toml"];
    // In another order than computed: the merge does not depend on it.
    args.extend(shards.iter().rev().map(String::as_str));
    let ply = path("merged");
    args.extend(["--json", "--ply", &ply]);
    let merged = swingarm(&args);
    assert!(merged.status.success(), "{}", stderr(&merged));
    assert_eq!(common::stdout(&merged), common::stdout(&single));
    let names: Vec<String> = std::fs::read_dir(dir.join("single"))
        .map(|d| {
            d.flatten()
                .map(|e| e.file_name().to_string_lossy().into_owned())
                .collect()
        })
        .unwrap_or_default();
    assert_eq!(names.len(), 3 * 7);
    for name in &names {
        let read = |sub: &str| std::fs::read(dir.join(sub).join(name)).unwrap_or_default();
        assert!(
            !read("single").is_empty() && read("single") == read("merged"),
            "{name}"
        );
    }
    // Three shards of four are not the computation; nor is a shard of another voxel.
    let out = swingarm(&[
        "workspace",
        "merge",
        "robots/ur5.toml",
        &shards[0],
        &shards[1],
        &shards[2],
    ]);
    assert!(
        !out.status.success() && stderr(&out).contains("missing"),
        "{}",
        stderr(&out)
    );
    let out = swingarm(&[
        "workspace",
        "merge",
        "robots/ur5.toml",
        &shards[0],
        &shards[0],
    ]);
    assert!(!out.status.success() && stderr(&out).contains("twice"));
    let out = swingarm(&["workspace", "merge", "robots/k1207i.toml", &shards[0]]);
    assert!(
        !out.status.success() && stderr(&out).contains("fingerprint"),
        "{}",
        stderr(&out)
    );
    for bad in ["0/4", "5/4", "x", "1/0"] {
        let out = swingarm(&[
            "workspace",
            "robots/ur5.toml",
            "--shard",
            bad,
            "-o",
            "x.json",
        ]);
        assert!(
            !out.status.success() && stderr(&out).contains("--shard"),
            "{bad}"
        );
    }
}

/// The UR5's workspaces on 30 cm voxels as JSON, keeping its units in the folder `work`.
fn ur5_with_work(work: &std::path::Path) -> std::process::Output {
    let work = work.display().to_string();
    swingarm(&[
        "workspace",
        "robots/ur5.toml",
        "--voxel",
        "0.3",
        "--json",
        "--work",
        &work,
    ])
}

/// A work folder `name` filled by a whole run: the folder, the run and its unit files.
fn filled_work_folder(name: &str) -> (PathBuf, std::process::Output, Vec<PathBuf>) {
    let dir = scratch(name);
    let whole = ur5_with_work(&dir);
    assert!(whole.status.success(), "{}", stderr(&whole));
    let units = files_in(&dir);
    assert!(units.len() > 20, "{} units", units.len());
    (dir, whole, units)
}

/// The files in `dir`, sorted.
fn files_in(dir: &std::path::Path) -> Vec<PathBuf> {
    let mut files: Vec<PathBuf> = std::fs::read_dir(dir)
        .map(|d| d.flatten().map(|e| e.path()).collect())
        .unwrap_or_default();
    files.sort();
    files
}

/// An interrupted run resumes from the units its work folder holds (here: those left
/// after deleting some), and ends with the uninterrupted run's result; a file in the way
/// that is not one of its units is refused and left as it is.
#[test]
fn a_run_resumes_from_its_work_folder() {
    let (dir, whole, units) = filled_work_folder("work");
    let run = || ur5_with_work(&dir);
    for gone in units.iter().step_by(3) {
        let _ = std::fs::remove_file(gone);
    }
    let resumed = run();
    assert!(resumed.status.success(), "{}", stderr(&resumed));
    let kept = units.len() - units.iter().step_by(3).count();
    assert!(
        stderr(&resumed).contains(&format!("resuming: {kept} of {}", units.len())),
        "{}",
        stderr(&resumed)
    );
    assert_eq!(common::stdout(&resumed), common::stdout(&whole));
    // A user's file where a unit would go.
    let _ = std::fs::write(&units[0], "my notes\n");
    let refused = run();
    assert!(
        !refused.status.success() && stderr(&refused).contains("not a file of swingarm"),
        "{}",
        stderr(&refused)
    );
    assert_eq!(
        std::fs::read_to_string(&units[0]).unwrap_or_default(),
        "my notes\n"
    );
}

/// A work folder an older build filled (units of another revision of the algorithm,
/// named for its fingerprint) is not reused: the run says so, computes every unit again
/// and leaves the old files as they are. A shard of another revision does not merge.
#[test]
fn a_work_folder_of_another_revision_is_not_reused() {
    let (dir, whole, units) = filled_work_folder("work-revision");
    let run = || ur5_with_work(&dir);
    // As a build before revisions were recorded wrote them: no revision, its fingerprint.
    let mut old = Vec::new();
    for (k, path) in units.iter().enumerate() {
        let text = std::fs::read_to_string(path).unwrap_or_default();
        let mut file: Value = serde_json::from_str(&text).unwrap_or_default();
        if let Some(fields) = file.as_object_mut() {
            fields.remove("revision");
            fields.insert("fingerprint".into(), "0123456789abcdef".into());
        }
        let renamed = dir.join(format!("unit-0123456789abcdef-{k}.json"));
        let _ = std::fs::write(&renamed, file.to_string());
        let _ = std::fs::remove_file(path);
        old.push((renamed, file.to_string()));
    }
    let again = run();
    assert!(again.status.success(), "{}", stderr(&again));
    let told = stderr(&again);
    assert!(
        told.contains(&format!(
            "{} unit file(s) of another computation",
            units.len()
        )) && told.contains("revision 0 (a build from before revisions were recorded)")
            && told.contains("not reused")
            && !told.contains("resuming"),
        "{told}"
    );
    assert_eq!(common::stdout(&again), common::stdout(&whole));
    for (path, text) in &old {
        assert_eq!(&std::fs::read_to_string(path).unwrap_or_default(), text);
    }
    // A shard of an older revision is refused by the merge, naming the revision.
    let shard = dir.join("shard.json").display().to_string();
    let out = ur5_shard("1/1", &shard);
    assert!(out.status.success(), "{}", stderr(&out));
    let text = std::fs::read_to_string(&shard).unwrap_or_default();
    let mut file: Value = serde_json::from_str(&text).unwrap_or_default();
    if let Some(fields) = file.as_object_mut() {
        fields.insert("revision".into(), 1.into());
    }
    let _ = std::fs::write(&shard, file.to_string());
    let merged = swingarm(&["workspace", "merge", "robots/ur5.toml", &shard]);
    assert!(
        !merged.status.success() && stderr(&merged).contains("computed by revision 1"),
        "{}",
        stderr(&merged)
    );
}

/// Slices like Fig. 4's panels: one figure per plane, a panel per mode and joint and for
/// any joint, axes in metres named for the plane; a section has only x–y.
#[test]
fn slices_are_drawn_per_plane_mode_and_joint() {
    let dir = scratch("slices");
    let out = swingarm(&[
        "workspace",
        "robots/ur5.toml",
        "--voxel",
        "0.3",
        "--slices",
        &dir.display().to_string(),
        "--through",
        "0,0,0.3",
    ]);
    assert!(out.status.success(), "{}", stderr(&out));
    for (file, across, up) in [
        ("slice-xy.svg", "x (m)", "y (m)"),
        ("slice-xz.svg", "x (m)", "z (m)"),
        ("slice-yz.svg", "y (m)", "z (m)"),
    ] {
        let text = std::fs::read_to_string(dir.join(file)).unwrap_or_default();
        let figure = match svg::read(&text) {
            Ok(figure) => figure,
            Err(why) => panic!("{file}: {why}"),
        };
        assert_eq!(figure.data.len(), 3 * 7, "{file}");
        assert!(
            figure
                .data
                .iter()
                .all(|d| d.x_unit == "m" && d.y_unit == "m")
        );
        let texts: Vec<&str> = figure.labels.iter().map(|l| l.text.as_str()).collect();
        assert!(
            texts.contains(&across) && texts.contains(&up),
            "{file}: {texts:?}"
        );
        assert!(texts.iter().any(|t| t.ends_with("m²")), "{file}");
    }
    let planar = scratch("slices-planar");
    let out = swingarm(&[
        "workspace",
        "robots/planar3r.toml",
        "--voxel",
        "0.2",
        "--slices",
        &planar.display().to_string(),
    ]);
    assert!(out.status.success(), "{}", stderr(&out));
    assert!(planar.join("slice-xy.svg").is_file() && !planar.join("slice-xz.svg").exists());
    let out = swingarm(&[
        "workspace",
        "robots/ur5.toml",
        "--voxel",
        "0.3",
        "--slices",
        &dir.display().to_string(),
        "--through",
        "40,0,0",
    ]);
    assert!(
        !out.status.success() && stderr(&out).contains("--through"),
        "{}",
        stderr(&out)
    );
}
