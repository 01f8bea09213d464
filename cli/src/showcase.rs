//! The report's dynamics and controller sections for the bundled planar arm: the release
//! response of Fig. 3, the simulated Sec. 6.1.3 line of Figs. 6 and 7, and every bundled
//! scenario's timeline with its plots.

use std::fmt::Write as _;
use std::path::Path;

use swingarm_codegen::model::Model;

use crate::settle::{ReleaseRequest, SettleRequest, release_joint, release_plot};
use crate::trace::{TraceMode, TraceRequest, trace, write_dynamics};
use crate::{plots, scenario};

/// Sec. 6.1.3's start: the planar arm hanging with its hand at (−0.75, −2) and θ̂_1 = 0.
pub const SEC_6_1_3_START: &str = "-1.445344724925507,-0.000371306315941414,-1.6802048967686498";

/// Writes the figures of the planar arm's dynamics (Figs. 3, 6, 7) into `dir` (the
/// report's folder `folder` for the arm) and returns their Markdown section.
pub fn dynamics_section(model: &Model, dir: &Path, folder: &str) -> Result<String, String> {
    let request = TraceRequest {
        failed: 1,
        mode: TraceMode::Free,
        start: SEC_6_1_3_START.into(),
        to: "-0.75,0".into(),
        duration: 8.0,
        steps: 200,
        dynamics: true,
        durations: Some("4,8,16,32".into()),
    };
    let outcome = trace(model, &request)?;
    write_dynamics(&outcome, Some(&dir.join("line.svg")), None)?;
    let release = release_joint(
        model,
        &ReleaseRequest {
            settle: SettleRequest {
                joint: 1,
                q: SEC_6_1_3_START.into(),
                motor_inertia: 0.0,
                motor_friction: 0.0,
            },
            offset_deg: 25.0,
            duration: 10.0,
        },
    )?;
    plots::write(&release_plot(&release), &dir.join("release.svg"), "report")?;
    let mut out = String::from(
        "\n### Dynamics of a free-swinging joint (Sec. 6.1.3, Figs. 3, 6, 7)\n\nJoint 1 released 25° from its equilibrium at Sec. 6.1.3's hanging start (Fig. 3), and\nthe line from (−0.75, −2) to (−0.75, 0) traced with joint 1 free-swinging, simulated\nwith Eq. 9 for several durations: the slower, the closer to the kinematic prediction.\n\n",
    );
    if let Some(dynamics) = &outcome.report.dynamics {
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
        "\n![release]({folder}/release.svg)\n\n![joint error]({folder}/line_error.svg)\n\n![hand paths]({folder}/line_hand.svg)\n"
    );
    Ok(out)
}

/// Runs every bundled scenario, writes its timeline (text, JSON) and plots into
/// `out/scenarios/`, and returns the Markdown section.
pub fn scenarios_section(out: &Path) -> Result<String, String> {
    let dir = out.join("scenarios");
    std::fs::create_dir_all(&dir)
        .map_err(|why| format!("error: cannot create {}: {why}", dir.display()))?;
    let mut section = String::from(
        "\n## A controller that survives a joint failure\n\nEach scenario runs the controller of `swingarm::control` at 1 kHz on the generated code\nof a bundled arm, simulated with Eq. 9: a joint fails on the way to the target, and the\ncontroller detects it, brakes, balances the swing angle (Eq. 29), releases, moves the\njoint to a lock value inside `K_i` (Eq. 32), brakes again and finishes on a straight\nline (Eq. 21). `swingarm scenario NAME` runs one.\n",
    );
    for name in scenario::NAMES {
        let outcome = scenario::run(name)?;
        let text = scenario::render_text(&outcome.report);
        let write = |file: String, contents: &str| {
            let path = dir.join(file);
            std::fs::write(&path, contents)
                .map_err(|why| format!("error: cannot write {}: {why}", path.display()))
        };
        write(format!("{name}.txt"), &text)?;
        write(format!("{name}.json"), &crate::to_json(&outcome.report)?)?;
        scenario::write(&outcome, &dir.join(format!("{name}.svg")))?;
        let _ = write!(
            section,
            "\n### `{name}`\n\n```text\n{text}```\n\n![{name} timeline](scenarios/{name}.svg)\n\n![{name} arm](scenarios/{name}_arm.svg)\n"
        );
    }
    Ok(section)
}
