//! `swingarm identify` as a user runs it (issue 19, §4): poses of a K-1207i with other
//! masses, written as CSV, fitted, and the corrected description written beside them and
//! read back (its swing angles those of the arm that gave the torques); CSV errors named
//! by line and column with exit status 1, never a panic; an output that is an input
//! refused.

#![allow(
    clippy::panic,
    clippy::unwrap_used,
    reason = "a test fails by panicking"
)]

mod common;

use std::fmt::Write as _;
use std::path::PathBuf;

use common::{json, number, stderr, swingarm};
use swingarm::dynamics::gravity_torques;
use swingarm::sample::Sampler;
use swingarm::{Arm, Chain, SwingAngles};

fn robots(file: &str) -> String {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../robots")
        .join(file)
        .display()
        .to_string()
}

fn scratch(name: &str) -> PathBuf {
    let path = std::env::temp_dir().join(format!(
        "swingarm-cli-identify-{}-{name}",
        std::process::id()
    ));
    std::fs::create_dir_all(&path).unwrap();
    path
}

/// The K-1207i with link 3 heavier and link 6's centre moved.
fn truth() -> Chain<7> {
    let mut chain = *swingarm_generated::K1207i.chain();
    chain.links[2].mass *= 1.3;
    chain.links[5].com = [0.01, -0.02, 0.15];
    chain
}

fn csv(chain: &Chain<7>, poses: usize) -> String {
    let mut sampler = Sampler::new(11);
    let mut out = String::from("q1,q2,q3,q4,q5,q6,q7,tau1,tau2,tau3,tau4,tau5,tau6,tau7\n");
    for _ in 0..poses {
        let q = sampler.config(&chain.limits());
        let tau = gravity_torques(chain, &q).unwrap();
        let row: Vec<String> = q
            .iter()
            .chain(tau.iter())
            .map(|x| format!("{x:e}"))
            .collect();
        let _ = writeln!(out, "{}", row.join(","));
    }
    out
}

#[test]
fn a_k1207i_with_other_masses_is_identified_and_its_description_corrected() {
    let dir = scratch("fit");
    let data = dir.join("poses.csv");
    std::fs::write(&data, csv(&truth(), 200)).unwrap();
    let out = dir.join("corrected.toml");
    let output = swingarm(&[
        "identify",
        &robots("k1207i.toml"),
        "--data",
        data.to_str().unwrap(),
        "-o",
        out.to_str().unwrap(),
        "--json",
    ]);
    assert!(output.status.success(), "{}", stderr(&output));
    let report = json(&output);
    assert!(number(&report["residual_rms"]) < 1e-9, "{report}");
    assert!(!report["unidentifiable"].as_array().unwrap().is_empty());
    // The corrected description loads and has the swing angles of the true arm.
    let model = swingarm_bridge::load(&out)
        .unwrap_or_else(|why| panic!("{why}"))
        .model;
    let fitted = swingarm_bridge::reference::<7>(&model).unwrap();
    let true_arm = swingarm::Reference::new("truth", truth());
    let mut sampler = Sampler::new(5);
    for _ in 0..200 {
        let q = sampler.config(&true_arm.chain().limits());
        for (a, b) in fitted
            .swing_angles(&q)
            .iter()
            .zip(true_arm.swing_angles(&q).iter())
        {
            let d = (a.angle() - b.angle() + std::f64::consts::PI)
                .rem_euclid(2.0 * std::f64::consts::PI)
                - std::f64::consts::PI;
            assert!(d.abs() < 1e-6, "{a:?} {b:?}");
        }
    }
    // Everything but the masses and centres of mass is as it was.
    let text = std::fs::read_to_string(&out).unwrap();
    assert!(text.contains("alpha = \"-pi/2\"") && text.contains("limits = [-3.0510, -0.0543]"));
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn csv_problems_are_named_by_line_and_column() {
    let dir = scratch("errors");
    let out = dir.join("out.toml");
    let good = csv(&truth(), 3);
    let cases = [
        ("header", good.replacen("q3", "qq3", 1), ":1:7:"),
        (
            "number",
            good.replacen('\n', "\nabc", 1).replacen("abc", "x", 1),
            ":2:1:",
        ),
        ("count", format!("{good}1,2,3\n"), ":5:"),
        ("empty", String::new(), ":1:1:"),
        (
            "nan",
            format!("{}NaN,0,0,0,0,0,0,0,0,0,0,0,0,0\n", good),
            ":5:1:",
        ),
    ];
    for (name, text, place) in cases {
        let data = dir.join(format!("{name}.csv"));
        std::fs::write(&data, text).unwrap();
        let output = swingarm(&[
            "identify",
            &robots("k1207i.toml"),
            "--data",
            data.to_str().unwrap(),
            "-o",
            out.to_str().unwrap(),
        ]);
        let message = stderr(&output);
        assert_eq!(output.status.code(), Some(1), "{name}: {message}");
        assert!(
            message.contains(place) && !message.contains("panicked"),
            "{name}: {message}"
        );
    }
    // The output may not be an input.
    let data = dir.join("poses.csv");
    std::fs::write(&data, &good).unwrap();
    let output = swingarm(&[
        "identify",
        &robots("k1207i.toml"),
        "--data",
        data.to_str().unwrap(),
        "-o",
        data.to_str().unwrap(),
    ]);
    assert_eq!(output.status.code(), Some(1));
    assert!(
        stderr(&output).contains("never writes over a file it reads"),
        "{}",
        stderr(&output)
    );
    assert!(!out.exists());
    let _ = std::fs::remove_dir_all(&dir);
}
