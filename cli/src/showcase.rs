//! The report's dynamics and controller sections for the bundled planar arm: the release
//! response of Fig. 3, the Sec. 6.1.3 line of Figs. 1, 6 and 7, and every bundled
//! scenario's timeline with its plots and its playback, in the summary and on the page.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use swingarm_codegen::model::Model;

use crate::args::Angles;
use crate::files::{FileError, Folder, Outputs};
use crate::plots::Series;
use crate::report::{Level, Page};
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
pub const DYNAMICS_FILES: [&str; 4] = [
    "release.svg",
    "line_arm.svg",
    "line_error.svg",
    "line_hand.svg",
];

/// Puts the figures of the planar arm's dynamics (Figs. 1, 3, 6, 7) of the description
/// `file` into `folder` (the report's folder `name` for the arm), adds them to `page`
/// and returns their Markdown section.
pub(crate) fn dynamics_section(
    file: PathBuf,
    model: &Model,
    folder: &mut Folder,
    name: &str,
    page: &mut Page,
) -> Result<String, CliError> {
    let settle = SettleArgs {
        file: file.clone(),
        chain: crate::args::DescriptionArgs::default(),
        joint: 1,
        q: Angles(SEC_6_1_3_START.to_vec()),
        motor_inertia: 0.0,
        motor_friction: 0.0,
        json: false,
    };
    let line = TraceArgs {
        file,
        chain: crate::args::DescriptionArgs::default(),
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
    let mut hand = hand_plot(&model.name, 1, &outcome.runs);
    if let Some(start) = outcome.drawing.panels.first().and_then(|p| p.arms.first()) {
        hand.series.push(Series {
            label: "the arm at the start".into(),
            points: start.iter().map(|p| (p[0], p[1])).collect(),
            reference: true,
        });
        hand.caption
            .push_str("; the arm at the start, dashed, as in the paper");
    }
    let figures = [
        ("release.svg", Shown::Plot(release_plot(&release)), FIG_3),
        (
            "line_arm.svg",
            Shown::Drawing(outcome.drawing.clone()),
            FIG_1,
        ),
        (
            "line_error.svg",
            Shown::Plot(error_plot(&model.name, 1, &outcome.runs)),
            FIG_6,
        ),
        ("line_hand.svg", Shown::Plot(hand), FIG_7),
    ];
    let mut body = dynamics_html(&outcome.report);
    for (file, shown, caption) in figures {
        let svg = put_figure(folder, file, &shown)?;
        body.push_str(&crate::report::figure(&svg, caption));
    }
    page.push(
        Level::Part,
        &format!("{name}-dynamics"),
        "Dynamics of a free-swinging joint (Sec. 6.1.3, Figs. 1, 3, 6, 7)",
        body,
    );
    Ok(dynamics_markdown(&outcome.report, name))
}

/// The captions of the dynamics' figures on the page.
const FIG_3: &str = "Fig. 3: joint 1 released 25° from its equilibrium at Sec. 6.1.3's hanging start, the other joints held: the nonlinear response (Eq. 9) and the linearised one (Eq. 12, dashed).";
const FIG_1: &str = "Fig. 1: the arm along the Sec. 6.1.3 line from (−0.75, −2) to (−0.75, 0) with joint 1 free-swinging, as the kinematics of Sec. 3.2 trace it (Eq. 32), at one scale on both axes.";
const FIG_6: &str = "Fig. 6: joint 1's error against the kinematic prediction when the line is simulated with Eq. 9 for several durations: the slower, the smaller.";
const FIG_7: &str = "Fig. 7: the planned hand path (dashed) and the simulated ones, at one scale on both axes, with the maximum endpoint error of each (both components) and the arm at the start.";

/// The dynamics' figures of Eqs. 13–15 along the line, and the simulated errors, as HTML.
fn dynamics_html(report: &crate::trace::TraceReport) -> String {
    let mut out = crate::report::paragraph(
        "Joint 1 released 25° from its equilibrium at Sec. 6.1.3's hanging start (Fig. 3), and the line from (−0.75, −2) to (−0.75, 0) traced with joint 1 free-swinging (Fig. 1), simulated with Eq. 9 for several durations (Figs. 6 and 7).",
    );
    if let Some(dynamics) = &report.dynamics {
        let [z0, z1] = dynamics.zeta_range;
        let [w0, w1] = dynamics.omega_n_range;
        out.push_str(&crate::report::paragraph(&format!(
            "Along the line ζ rises from {z0:.3} to {z1:.3} and ω_n from {w0:.2} to {w1:.2} rad/s (Eqs. 13–14; the paper: ζ ∈ [0.046, 0.145], ω_n ∈ [2.40, 3.08])."
        )));
        let rows: Vec<Vec<String>> = dynamics
            .simulations
            .iter()
            .flatten()
            .map(|run| {
                vec![
                    run.duration.to_string(),
                    format!("{:.4}", run.max_joint_error),
                    format!("{:.4}", run.max_hand_error),
                ]
            })
            .collect();
        out.push_str(&crate::report::table(
            &[
                "duration (s)",
                "max joint 1 error (rad)",
                "max hand error (m)",
            ],
            &rows,
        ));
    }
    out
}

/// A figure of the report, a plot or a drawing.
enum Shown {
    Plot(plots::Plot),
    Drawing(draw::Drawing),
}

impl Shown {
    /// Its SVG, with its caption or without (on the page, which captions it).
    fn svg(&self, captioned: bool) -> Result<String, draw::DrawError> {
        let caption = |text: &str| {
            if captioned {
                text.to_owned()
            } else {
                String::new()
            }
        };
        match self {
            Shown::Plot(plot) => plots::svg(&plots::Plot {
                caption: caption(&plot.caption),
                ..plot.clone()
            }),
            Shown::Drawing(drawing) => draw::svg(&draw::Drawing {
                caption: caption(&drawing.caption),
                ..drawing.clone()
            }),
        }
    }
}

/// Puts `shown` into `folder` as `file`, captioned, and returns its SVG for the page.
fn put_figure(folder: &mut Folder, file: &str, shown: &Shown) -> Result<String, CliError> {
    let path = folder.path(file);
    folder.put(file, draw::drawn(shown.svg(true), "-o", &path)?)?;
    draw::drawn(shown.svg(false), "-o", &path)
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
        "\n![release]({name}/release.svg)\n\n![the arm along the line]({name}/line_arm.svg)\n\n![joint error]({name}/line_error.svg)\n\n![hand paths]({name}/line_hand.svg)\n"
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
/// (the report's `scenarios/`), adds the scenarios' chapter to `page` (a part per
/// scenario, with its playback) and returns the Markdown section.
pub(crate) fn scenarios_section(
    folder: &mut Folder,
    page: &mut Page,
    progress: &indicatif::ProgressBar,
) -> Result<String, CliError> {
    let mut section = format!("\n## A controller that survives a joint failure\n\n{SCENARIOS}\n");
    page.push(
        Level::Chapter,
        "scenarios",
        "A controller that survives a joint failure",
        crate::report::paragraph(&SCENARIOS.replace('\n', " ")),
    );
    for name in scenario::NAMES {
        progress.set_message(format!("scenario {name}"));
        let outcome = scenario::run(name)?;
        let text = scenario::render_text(&outcome.report);
        folder.put(&format!("{name}.txt"), text.as_str())?;
        folder.put(&format!("{name}.json"), to_json(&outcome.report)?)?;
        let plot = format!("{name}.svg");
        let timeline = put_figure(folder, &plot, &Shown::Plot(outcome.plot.clone()))?;
        let arm = format!("{name}_arm.svg");
        let snapshots = put_figure(folder, &arm, &Shown::Drawing(outcome.drawing.clone()))?;
        let playback = crate::report::playback(name, &outcome, &folder.path(&plot))?;
        page.push(
            Level::Part,
            &format!("scenario-{name}"),
            &format!("Scenario {name}"),
            scenario_html(name, &outcome, &timeline, &snapshots, &playback),
        );
        let _ = write!(
            section,
            "\n### `{name}`\n\n```text\n{text}```\n\n![{name} timeline](scenarios/{name}.svg)\n\n![{name} arm](scenarios/{name}_arm.svg)\n"
        );
        progress.inc(1);
    }
    Ok(section)
}

/// What the scenarios show, in the summary and on the page.
const SCENARIOS: &str =
    "Each scenario runs the controller of `swingarm::control` at 1 kHz on the generated code
of a bundled arm, simulated with Eq. 9: a joint fails on the way to the target, and the
controller detects it, brakes, balances the swing angle (Eq. 29), releases, moves the
joint to a lock value inside `K_i` (Eq. 32), brakes again and finishes on a straight
line (Eq. 21). In `k1207i-grasp` the hand grasps a payload on the way: the controller
runs on `K1207iParameterised`, the generated code with the payload as a run-time
parameter, paused between two ticks to carry it (no allocation), and chooses the lock
value in the loaded arm's `K_i`, shown beside the empty hand's. `swingarm scenario NAME`
runs one.";

/// One scenario's part of the page: its events, the playback, the timeline and the
/// snapshots.
fn scenario_html(
    name: &str,
    outcome: &scenario::ScenarioOutcome,
    timeline: &str,
    snapshots: &str,
    playback: &str,
) -> String {
    let report = &outcome.report;
    let mut body = crate::report::paragraph(&report.summary);
    let rows: Vec<Vec<String>> = report
        .events
        .iter()
        .map(|e| vec![format!("{:.3}", e.t), crate::report::escape(&e.text)])
        .collect();
    body.push_str(&crate::report::table(&["t (s)", "event"], &rows));
    body.push_str(&crate::report::paragraph(&format!(
        "The controller ran on {} {} code. Final hand error {:.2e} m; controller step {:.1} µs at worst, {:.1} µs on average (wall-clock, this run). The files: scenarios/{name}.txt, scenarios/{name}.json.",
        report.code, report.robot, report.hand_error, report.worst_step_us, report.mean_step_us
    )));
    body.push_str(playback);
    body.push_str(&crate::report::figure(
        timeline,
        &format!(
            "Fig. 5 as a timeline: {name}'s joint angles, the failed joint's swing angle θ̂{0} (Eq. 6) and its brake against time, through detection, balancing (Eq. 29), free swinging to the lock value (Eq. 32) and the locked line (Eq. 21).",
            report.failed
        ),
    ));
    body.push_str(&crate::report::figure(
        snapshots,
        &format!(
            "Fig. 5 as snapshots: {name}'s arm before the failure, balancing its swing angle locked (Eq. 29), free-swinging to the lock value (Eq. 32) and locked on a straight line to the target (Eq. 21); the failed joint ringed red, later configurations stronger."
        ),
    ));
    body
}
