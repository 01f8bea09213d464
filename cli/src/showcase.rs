//! The report's dynamics and controller sections for the bundled planar arm: the release
//! response of Fig. 3, the simulated Sec. 6.1.3 line of Figs. 6 and 7, and every bundled
//! scenario's timeline with its plots.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use swingarm_codegen::model::Model;

use crate::args::Angles;
use crate::files::{FileError, Folder, Outputs};
use crate::settle::{ReleaseArgs, SettleArgs, release_joint, release_plot};
use crate::simulate::{error_plot, hand_plot};
use crate::trace::{TraceArgs, TraceMode, trace};
use crate::{CliError, draw, plots, scenario, to_json};

/// Sec. 6.1.3's start: the planar arm hanging with its hand at (−0.75, −2) and θ̂_1 = 0.
pub const SEC_6_1_3_START: [f64; 3] = [
    -1.445344724925507,
    -0.000371306315941414,
    -1.6802048967686498,
];

/// The files the dynamics section adds to the planar arm's folder.
pub const DYNAMICS_FILES: [&str; 3] = ["release.svg", "line_error.svg", "line_hand.svg"];

/// Puts the figures of the planar arm's dynamics (Figs. 3, 6, 7) of the description
/// `file` into `folder` (the report's folder `name` for the arm) and returns their
/// Markdown section.
pub fn dynamics_section(
    file: PathBuf,
    model: &Model,
    folder: &mut Folder,
    name: &str,
) -> Result<String, CliError> {
    let settle = SettleArgs {
        file: file.clone(),
        joint: 1,
        q: Angles(SEC_6_1_3_START.to_vec()),
        motor_inertia: 0.0,
        motor_friction: 0.0,
        json: false,
    };
    let line = TraceArgs {
        file,
        failed: 1,
        mode: TraceMode::Free,
        start: Angles(SEC_6_1_3_START.to_vec()),
        to: crate::args::Point([-0.75, 0.0, 0.0]),
        duration: 8.0,
        steps: 200,
        json: false,
        svg: None,
        dynamics: true,
        durations: Some(crate::args::Durations(vec![4.0, 8.0, 16.0, 32.0])),
        csv: None,
    };
    let outcome = trace(model, &line)?;
    let release = release_joint(
        model,
        &ReleaseArgs {
            settle,
            offset_deg: 25.0,
            duration: 10.0,
            svg: None,
            csv: None,
        },
    )?;
    let figures = [
        ("release.svg", release_plot(&release)),
        ("line_error.svg", error_plot(&model.name, 1, &outcome.runs)),
        ("line_hand.svg", hand_plot(&model.name, 1, &outcome.runs)),
    ];
    for (file, plot) in figures {
        let svg = draw::drawn(plots::svg(&plot), "-o", &folder.path(file))?;
        folder.put(file, svg)?;
    }
    Ok(dynamics_markdown(&outcome.report, name))
}

/// The dynamics section of the summary, the figures in the arm's folder `name`.
fn dynamics_markdown(report: &crate::trace::TraceReport, name: &str) -> String {
    let mut out = String::from(
        "\n### Dynamics of a free-swinging joint (Sec. 6.1.3, Figs. 3, 6, 7)\n\nJoint 1 released 25° from its equilibrium at Sec. 6.1.3's hanging start (Fig. 3), and\nthe line from (−0.75, −2) to (−0.75, 0) traced with joint 1 free-swinging, simulated\nwith Eq. 9 for several durations: the slower, the closer to the kinematic prediction.\n\n",
    );
    if let Some(dynamics) = &report.dynamics {
        let [z0, z1] = dynamics.zeta_range;
        let [w0, w1] = dynamics.omega_n_range;
        let _ = writeln!(
            out,
            "Along the line ζ rises from {z0:.3} to {z1:.3} and ω_n from {w0:.2} to {w1:.2} rad/s (Eqs. 13–14).\n\n| duration (s) | max joint 1 error (rad) | max hand error (m) |\n|---|---|---|"
        );
        for run in dynamics.simulations.iter().flatten() {
            let _ = writeln!(
                out,
                "| {} | {:.4} | {:.4} |",
                run.duration, run.max_joint_error, run.max_hand_error
            );
        }
    }
    let _ = write!(
        out,
        "\n![release]({name}/release.svg)\n\n![joint error]({name}/line_error.svg)\n\n![hand paths]({name}/line_hand.svg)\n"
    );
    out
}

/// Plans the scenarios' files in the folder `dir`: per scenario its timeline (text,
/// JSON), its plot and its arm snapshots.
pub fn plan_scenarios(outputs: &mut Outputs<'_>, dir: &Path) -> Result<Folder, FileError> {
    let names: Vec<String> = scenario::NAMES
        .iter()
        .flat_map(|name| {
            [".txt", ".json", ".svg", "_arm.svg"].map(|suffix| format!("{name}{suffix}"))
        })
        .collect();
    Folder::plan(outputs, "-o", dir, &names)
}

/// Runs every bundled scenario, puts its timeline (text, JSON) and plots into `folder`
/// (the report's `scenarios/`), and returns the Markdown section.
pub fn scenarios_section(folder: &mut Folder) -> Result<String, CliError> {
    let mut section = String::from(
        "\n## A controller that survives a joint failure\n\nEach scenario runs the controller of `swingarm::control` at 1 kHz on the generated code\nof a bundled arm, simulated with Eq. 9: a joint fails on the way to the target, and the\ncontroller detects it, brakes, balances the swing angle (Eq. 29), releases, moves the\njoint to a lock value inside `K_i` (Eq. 32), brakes again and finishes on a straight\nline (Eq. 21). `swingarm scenario NAME` runs one.\n",
    );
    for name in scenario::NAMES {
        let outcome = scenario::run(name)?;
        let text = scenario::render_text(&outcome.report);
        folder.put(&format!("{name}.txt"), text.as_str())?;
        folder.put(&format!("{name}.json"), to_json(&outcome.report)?)?;
        let plot = format!("{name}.svg");
        folder.put(
            &plot,
            draw::drawn(plots::svg(&outcome.plot), "-o", &folder.path(&plot))?,
        )?;
        let arm = format!("{name}_arm.svg");
        folder.put(
            &arm,
            draw::drawn(draw::svg(&outcome.drawing), "-o", &folder.path(&arm))?,
        )?;
        let _ = write!(
            section,
            "\n### `{name}`\n\n```text\n{text}```\n\n![{name} timeline](scenarios/{name}.svg)\n\n![{name} arm](scenarios/{name}_arm.svg)\n"
        );
    }
    Ok(section)
}
