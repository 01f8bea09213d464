//! Real arms as their vendors ship them: URDFs read from the registry package that
//! carries them (`example-robot-data`, installed at a pinned version by `.ci/run` into
//! `target/corpus/`; `SWINGARM_CORPUS` names another folder), never vendored here. For
//! each arm: it loads with the chain and snapping the table below chooses (as `--base`,
//! `--tip` and `--snap` would); the compiler's straight-line code — what `compile` emits,
//! run by `swingarm_bridge::interpret` — equals the numeric reference at 1,000
//! configurations; its formulas print without noise coefficients; its ranges have no
//! noise segments and name the joints the compiler proves degenerate. The README's
//! corpus table is this test's output (`cargo test -p swingarm-cli --test corpus --
//! --nocapture`).
//!
//! Without the package the test says what it skipped, in one line; with `SWINGARM_CI`
//! set it fails instead.

#![allow(clippy::panic, reason = "a test fails by panicking")]

use std::path::{Path, PathBuf};

use swingarm::sample::Sampler;
use swingarm::{Arm as _, Config, Joint, Reference, Swing, SwingAngles};
use swingarm_bridge::{WithDof, interpret, reference, with_dof};
use swingarm_cli::formulas::render;
use swingarm_cli::ranges::{RangesReport, ranges};
use swingarm_codegen::Model;
use swingarm_codegen::describe::Choice;
use swingarm_codegen::describe::snap::Snap;

/// The installed package's version, as `.ci/run` pins it.
const PACKAGE: &str = "example-robot-data 6.0.0";

/// One arm of the corpus: its file in the package's `robots/` folder and its chain.
struct Arm {
    name: &'static str,
    file: &'static str,
    base: Option<&'static str>,
    tip: Option<&'static str>,
    /// The snapping tolerance the file's rounding needs (rad).
    snap: Option<f64>,
    dof: usize,
}

const fn arm(
    name: &'static str,
    file: &'static str,
    base: Option<&'static str>,
    tip: Option<&'static str>,
    snap: Option<f64>,
    dof: usize,
) -> Arm {
    Arm {
        name,
        file,
        base,
        tip,
        snap,
        dof,
    }
}

/// Eleven arms: two UR sizes the bundled UR5 does not cover, a Kinova Jaco 2, Unitree's
/// Z1, the double pendulum with continuous joints, the arms of three mobile or dual-arm
/// robots (TIAGo, PR2, Baxter) and a humanoid's (TALOS), the SO-100 and the Panda as the
/// package ships it.
const ARMS: &[Arm] = &[
    arm(
        "UR3",
        "ur_description/urdf/ur3_robot.urdf",
        None,
        Some("tool0"),
        Some(1e-4),
        6,
    ),
    arm(
        "UR10",
        "ur_description/urdf/ur10_robot.urdf",
        None,
        Some("tool0"),
        Some(1e-4),
        6,
    ),
    arm(
        "Kinova Jaco 2 (j2s6s200)",
        "kinova_description/robots/kinova.urdf",
        None,
        Some("j2s6s200_end_effector"),
        Some(1e-4),
        6,
    ),
    arm(
        "Unitree Z1",
        "z1_description/urdf/z1.urdf",
        None,
        None,
        Some(1e-4),
        7,
    ),
    arm(
        "Double pendulum (continuous)",
        "double_pendulum_description/urdf/double_pendulum_continuous.urdf",
        None,
        None,
        Some(1e-4),
        2,
    ),
    arm(
        "TIAGo arm",
        "tiago_description/robots/tiago.urdf",
        Some("torso_lift_link"),
        Some("arm_tool_link"),
        Some(1e-4),
        7,
    ),
    arm(
        "PR2 right arm",
        "pr2_description/urdf/pr2.urdf",
        Some("torso_lift_link"),
        Some("r_wrist_roll_link"),
        Some(1e-4),
        7,
    ),
    arm(
        "Baxter right arm",
        "baxter_description/urdf/baxter.urdf",
        Some("torso"),
        Some("right_wrist"),
        Some(1e-4),
        7,
    ),
    arm(
        "TALOS left arm",
        "talos_data/robots/talos_left_arm.urdf",
        None,
        Some("gripper_left_motor_double_link"),
        Some(1e-4),
        7,
    ),
    arm(
        "SO-100",
        "so_arm_description/urdf/so100.urdf",
        None,
        None,
        Some(1e-4),
        6,
    ),
    arm(
        "Panda (package)",
        "panda_description/urdf/panda.urdf",
        None,
        Some("panda_hand_tcp"),
        Some(1e-4),
        7,
    ),
];

/// The package's `robots/` folder, or `None` (after saying so) when it is not installed.
fn robots() -> Option<PathBuf> {
    let root = std::env::var_os("SWINGARM_CORPUS").map_or_else(
        || Path::new(env!("CARGO_MANIFEST_DIR")).join("../target/corpus"),
        PathBuf::from,
    );
    let robots = root.join("example-robot-data/cmeel.prefix/share/example-robot-data/robots");
    if robots.is_dir() {
        return Some(robots);
    }
    let message = format!(
        "skipped the corpus of real arms: {PACKAGE} is not installed in {} (.ci/run installs it)",
        root.display()
    );
    assert!(std::env::var_os("SWINGARM_CI").is_none(), "{message}");
    println!("{message}");
    None
}

#[test]
fn every_arm_of_the_corpus_passes_its_checks() {
    let Some(robots) = robots() else {
        return;
    };
    let mut table = vec![
        "| arm | file (base → tip) | joints | degenerate joints | K_i (rad) |".to_owned(),
        "|---|---|---|---|---|".to_owned(),
    ];
    for arm in ARMS {
        let model = load(&robots, arm);
        assert_eq!(model.dof(), arm.dof, "{}: joints", arm.name);
        let checked = with_dof(arm.dof, Check { arm, model: &model });
        let Some(row) = checked else {
            panic!("{}: {} joints", arm.name, arm.dof);
        };
        table.push(row);
    }
    println!("{}", table.join("\n"));
}

/// The arm's model, read as the command line reads it with `--base`, `--tip`, `--snap`.
fn load(robots: &Path, arm: &Arm) -> Model {
    let path = robots.join(arm.file);
    let choice = Choice {
        base: arm.base.map(str::to_owned),
        tip: arm.tip.map(str::to_owned),
        snap: arm
            .snap
            .map(|t| Snap::new(t).unwrap_or_else(|why| panic!("{why}"))),
    };
    match swingarm_bridge::load_chosen(&path, &choice) {
        Ok(loaded) => loaded.model,
        Err(errors) => panic!("{}: {errors}", arm.name),
    }
}

struct Check<'a> {
    arm: &'a Arm,
    model: &'a Model,
}

impl WithDof for Check<'_> {
    type Output = String;

    fn run<const N: usize>(self) -> String {
        let Check { arm, model } = self;
        let Some(reference) = reference::<N>(model) else {
            panic!("{}: {N} joints", arm.name);
        };
        code_equals_reference(arm, model, &reference);
        let formulas = render(model, None, false).unwrap_or_else(|e| panic!("{}: {e}", arm.name));
        no_noise_coefficients(arm, &formulas);
        let ranges = ranges(model).unwrap_or_else(|e| panic!("{}: {e}", arm.name));
        let degenerate = ranges_are_clean(arm, model, &ranges);
        row(arm, &ranges, &degenerate)
    }
}

/// The compiler's code for every joint's swing angle and gradient, run as numbers, against
/// the reference at 1,000 configurations within the limits, to 1e-9.
fn code_equals_reference<const N: usize>(arm: &Arm, model: &Model, reference: &Reference<N>) {
    let derivation =
        swingarm_codegen::derive(model).unwrap_or_else(|e| panic!("{}: {e}", arm.name));
    let mut sampler = Sampler::new(0x5eed_c0de);
    for sample in 0..1000 {
        let limits = core::array::from_fn(|k| reference.chain().links[k].limits);
        let q: Config<N> = sampler.config(&limits);
        let values: [f64; N] = q.into();
        for joint in Joint::<N>::all() {
            let i = joint.index();
            let code = interpret::swing_gradient(&derivation, i, &values)
                .unwrap_or_else(|e| panic!("{}: {e}", arm.name));
            let numeric = reference.swing_gradient(joint, &q);
            let what = format!("{} joint {} at sample {sample}", arm.name, i + 1);
            if derivation.facts()[i].within_precision.is_some() {
                // Degenerate to within the file's precision: the code says so, whatever
                // the rounding leaves in the reference's numbers.
                assert!(
                    matches!(code, Swing::AxisAligned),
                    "{what}: {:?}",
                    code.state()
                );
                continue;
            }
            match (&code, &numeric) {
                (
                    Swing::Regular {
                        angle: a,
                        derivatives: da,
                    },
                    Swing::Regular {
                        angle: b,
                        derivatives: db,
                    },
                ) => {
                    let wrapped = (a - b + std::f64::consts::PI).rem_euclid(std::f64::consts::TAU)
                        - std::f64::consts::PI;
                    assert!(wrapped.abs() <= 1e-9, "{what}: θ̂ {a} vs reference {b}");
                    let scale = db.iter().fold(1.0_f64, |m, x| m.max(x.abs()));
                    for (x, y) in da.iter().zip(db.iter()) {
                        assert!((x - y).abs() <= 1e-9 * scale, "{what}: ∇θ̂ {da} vs {db}");
                    }
                }
                (Swing::AxisAligned, Swing::AxisAligned) | (Swing::Inverted, Swing::Inverted) => {}
                _ => panic!(
                    "{what}: the code says {:?}, the reference {:?}",
                    code.state(),
                    numeric.state()
                ),
            }
        }
    }
}

/// Every number of every printed swing angle and gradient at least 1e-10 of the largest
/// of its formula. Below that is what a quarter turn written to eleven decimals leaves
/// (`1.57079632679`: 4.9e-12 of the terms it multiplies), noise; products of a real
/// arm's small offsets stay above it (the Jaco's smallest, 7e-10).
fn no_noise_coefficients(arm: &Arm, formulas: &str) {
    for line in formulas
        .lines()
        .filter(|l| l.contains("Atan2[") || l.contains("∂θ̂"))
    {
        let numbers = numbers_in(line);
        let largest = numbers.iter().fold(0.0_f64, |m, x| m.max(*x));
        let smallest = numbers.iter().fold(f64::INFINITY, |m, x| m.min(*x));
        assert!(
            numbers.is_empty() || smallest >= 1e-10 * largest,
            "{}: a noise coefficient ({smallest:e} beside {largest:e}) in\n{line}",
            arm.name
        );
    }
}

/// The magnitudes of the numeric literals in a printed formula (not the digits of `q2`,
/// `θ̂_2`, `s*_1`).
fn numbers_in(line: &str) -> Vec<f64> {
    let chars: Vec<char> = line.chars().collect();
    let mut numbers = Vec::new();
    let mut k = 0;
    while k < chars.len() {
        let named = k > 0 && (chars[k - 1].is_alphabetic() || chars[k - 1] == '_');
        if !chars[k].is_ascii_digit() || named {
            k += 1;
            continue;
        }
        let start = k;
        while k < chars.len()
            && (chars[k].is_ascii_digit()
                || chars[k] == '.'
                || chars[k] == 'e'
                || (chars[k] == '-' && chars[k - 1] == 'e'))
        {
            k += 1;
        }
        let text: String = chars[start..k].iter().collect();
        if let Ok(x) = text.trim_end_matches('e').parse::<f64>()
            && x != 0.0
        {
            numbers.push(x.abs());
        }
    }
    numbers
}

/// No segment of any `K_i` shorter than 1e-6 rad (a range is a set of angles the arm
/// reaches, not a point rounding leaves over), and the joints named degenerate exactly
/// the ones the compiler proves so. Returns the degenerate joints, numbered from 1.
fn ranges_are_clean(arm: &Arm, model: &Model, ranges: &RangesReport) -> Vec<usize> {
    let facts = swingarm_codegen::trig::facts(model);
    let mut degenerate = Vec::new();
    for (joint, facts) in ranges.joints.iter().zip(&facts) {
        for [lower, upper] in &joint.postfailure {
            assert!(
                upper - lower >= 1e-6,
                "{}: K_{} has a noise segment [{lower}, {upper}]",
                arm.name,
                joint.joint
            );
            // A continuous joint's K_i is a set on the circle, written within [−π, π].
            let pi = std::f64::consts::PI;
            assert!(
                joint.limits.is_some() || (-pi <= *lower && *upper <= pi),
                "{}: K_{} of a continuous joint has [{lower}, {upper}]",
                arm.name,
                joint.joint
            );
        }
        assert_eq!(
            joint.degenerate.is_some(),
            facts.is_degenerate(),
            "{}: joint {} is named degenerate by ranges exactly when the compiler classifies it so",
            arm.name,
            joint.joint
        );
        if joint.degenerate.is_some() {
            assert!(
                joint.postfailure.is_empty() || joint.full_range,
                "{}",
                arm.name
            );
            degenerate.push(joint.joint);
        }
    }
    degenerate
}

/// The README's row: arm, joints, degenerate joints, each `K_i`.
fn row(arm: &Arm, ranges: &RangesReport, degenerate: &[usize]) -> String {
    let degenerate = if degenerate.is_empty() {
        "none".to_owned()
    } else {
        (degenerate.iter().map(usize::to_string))
            .collect::<Vec<_>>()
            .join(", ")
    };
    let k: Vec<String> = (ranges.joints.iter())
        .map(|joint| {
            let set = if joint.degenerate.is_some() {
                "degenerate".to_owned()
            } else if joint.full_range {
                "full".to_owned()
            } else if joint.postfailure.is_empty() {
                "none".to_owned()
            } else {
                (joint.postfailure.iter())
                    .map(|[lo, hi]| format!("[{lo:.2}, {hi:.2}]"))
                    .collect::<Vec<_>>()
                    .join(" ∪ ")
            };
            format!("K_{} {set}", joint.joint)
        })
        .collect();
    let file = arm.file.rsplit('/').next().unwrap_or(arm.file);
    let chain = format!(
        "`{file}` ({} → {})",
        arm.base.unwrap_or("root"),
        arm.tip.unwrap_or("leaf")
    );
    format!(
        "| {} | {chain} | {} | {degenerate} | {} |",
        arm.name,
        arm.dof,
        k.join("; ")
    )
}
