//! `swingarm scenario NAME`: a bundled end-to-end scenario — the controller of
//! `swingarm::control` at 1 kHz on the generated code of a bundled robot, a joint failing
//! on the way to the target — run and printed as a timeline; JSON; an SVG timeline plot
//! and arm snapshots.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use serde::Serialize;
use swingarm::control::scenario::ScenarioError;
use swingarm::control::scenario::{
    GraspScenario, K1207I_GRASP, K1207I_JOINT2, PLANAR_FIG5, PLANAR_LINE, Scenario, Timeline,
    lock_ranges,
};
use swingarm::control::{ControlError, Event, FailureKind, LockRange};
use swingarm::failure::FailureKinematics;
use swingarm::{Carry, Reference};
use swingarm_generated::{K1207i, K1207iParameterised, Planar3R};

use crate::draw::{self, Drawing, Panel};
use crate::error::{ArgumentError, CliError};
use crate::files::{FileError, Inputs, Output, Outputs};
use crate::json_or_text;
use crate::plots::{self, Aspect, Plot, Series};

/// The bundled scenarios' names.
pub const NAMES: [&str; 4] = [
    PLANAR_FIG5.name,
    PLANAR_LINE.name,
    K1207I_JOINT2.name,
    K1207I_GRASP.scenario.name,
];

/// Time between recorded samples (s).
const RECORD: f64 = 0.02;

/// A run as its JSON shows it.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ScenarioReport {
    /// The scenario's name.
    pub scenario: String,
    /// What it shows.
    pub summary: String,
    /// The arm.
    pub robot: String,
    /// The failed joint, from 1.
    pub failed: usize,
    /// How it failed: `locked` or `free-swinging`.
    pub failure: String,
    /// When (s).
    pub failure_time: f64,
    /// What the controller did and when.
    pub events: Vec<EventReport>,
    /// The recorded samples.
    pub samples: Vec<SampleReport>,
    /// The final configuration (rad).
    pub final_q: Vec<f64>,
    /// The final hand position (m).
    pub final_hand: [f64; 3],
    /// Its distance from the target (m).
    pub hand_error: f64,
    /// The slowest controller step (µs, wall-clock).
    pub worst_step_us: f64,
    /// The mean controller step (µs, wall-clock).
    pub mean_step_us: f64,
    /// What the controller evaluated the arm with, before the arm's name: `the generated`
    /// code, or `the numeric reference of the` arm (not in the JSON).
    #[serde(skip)]
    pub code: &'static str,
    /// The payload grasped on the way, for a scenario with a grasp.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub grasp: Option<GraspReport>,
}

/// A grasp on the way, and the failed joint's `K_i` with the empty hand and loaded.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct GraspReport {
    /// When (s).
    pub t: f64,
    /// The payload's mass (kg).
    pub mass: f64,
    /// Its centre of mass in the hand's frame (m).
    pub com: [f64; 3],
    /// The failed joint's `K_i` (the segment the controller chooses in) with the empty
    /// hand, `[lower, upper]` (rad); `None` when empty.
    pub empty_range: Option<[f64; 2]>,
    /// The same for the arm holding the payload: what the lock value is chosen in.
    pub loaded_range: Option<[f64; 2]>,
}

/// One timed event.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct EventReport {
    /// When (s).
    pub t: f64,
    /// `failure`, `detected`, `brake-applied`, `lock-chosen`, `brake-released`,
    /// `arrived`, `fault`.
    pub event: String,
    /// What a person reads.
    pub text: String,
}

/// One recorded sample.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct SampleReport {
    /// Time (s).
    pub t: f64,
    /// Configuration (rad).
    pub q: Vec<f64>,
    /// The failed joint's swing angle (rad).
    pub swing_angle: f64,
    /// Whether its brake holds it.
    pub braked: bool,
    /// The controller's phase.
    pub phase: String,
}

/// What a run produced: the report and the two drawings.
#[derive(Clone, Debug, PartialEq)]
pub struct ScenarioOutcome {
    /// The report.
    pub report: ScenarioReport,
    /// Joint angles, swing angle and brake against time.
    pub plot: Plot,
    /// The arm at the start and end of each phase.
    pub drawing: Drawing,
    /// The x–y projections of the frame origins (base to hand) at every recorded
    /// sample, as [`draw::origins`] gives them: what the report's playback draws.
    pub frames: Vec<Vec<[f64; 2]>>,
}

/// `swingarm scenario`'s arguments.
#[derive(Clone, Debug, clap::Args)]
pub struct ScenarioArgs {
    /// The bundled scenario.
    #[arg(value_parser = clap::builder::PossibleValuesParser::new(NAMES))]
    pub name: String,
    /// Print JSON instead of a timeline.
    #[arg(long)]
    pub json: bool,
    /// Also plot the timeline to this SVG file, and the arm beside it (OUT_arm.svg).
    #[arg(long, value_name = "OUT.svg")]
    pub svg: Option<PathBuf>,
}

/// Runs `scenario`, writing `--svg` and the arm beside it: the text or JSON to print.
pub fn run_command(args: &ScenarioArgs) -> Result<String, CliError> {
    let inputs = Inputs::new();
    let files = match &args.svg {
        Some(svg) => Some(ScenarioFiles::plan(&mut Outputs::new(&inputs), svg)?),
        None => None,
    };
    let outcome = run(&args.name)?;
    if let Some(files) = &files {
        files.write(&outcome)?;
    }
    json_or_text(args.json, &outcome.report, render_text)
}

/// Runs the bundled scenario `name`.
pub fn run(name: &str) -> Result<ScenarioOutcome, CliError> {
    match name {
        n if n == PLANAR_FIG5.name => run_on(&Planar3R, &PLANAR_FIG5),
        n if n == PLANAR_LINE.name => run_on(&Planar3R, &PLANAR_LINE),
        n if n == K1207I_JOINT2.name => run_on(&K1207i, &K1207I_JOINT2),
        n if n == K1207I_GRASP.scenario.name => {
            run_grasp(K1207iParameterised::default(), &K1207I_GRASP)
        }
        other => Err(ArgumentError::Refused {
            argument: "NAME",
            message: format!(
                "`{other}` is no scenario; the bundled ones are {}",
                NAMES.join(", ")
            ),
        }
        .into()),
    }
}

/// Runs `scenario` on the generated `arm`, its lock ranges from the range finder on the
/// numeric reference of the same chain.
fn run_on<A: FailureKinematics<N>, const N: usize>(
    arm: &A,
    scenario: &Scenario<N>,
) -> Result<ScenarioOutcome, CliError> {
    let reference = Reference::new(arm.name(), *arm.chain());
    let ranges = lock_ranges(&reference);
    let timeline = scenario
        .run(arm, ranges, RECORD)
        .map_err(|source| CliError::Scenario {
            name: scenario.name,
            source,
        })?;
    let report = report(arm.name(), scenario, &timeline);
    Ok(ScenarioOutcome {
        plot: timeline_plot(&report),
        drawing: snapshots(&reference, scenario, &timeline),
        frames: timeline
            .records
            .iter()
            .map(|r| draw::origins(&reference, &r.q))
            .collect(),
        report,
    })
}

/// Runs the grasp `scenario` on generated code holding its parameters (`arm`, which
/// starts with an empty hand and carries the payload at run time, [`swingarm::Carry`]),
/// its lock ranges from the range finder on the same generated arm, empty and loaded.
fn run_grasp<A: Carry<N> + FailureKinematics<N> + Clone, const N: usize>(
    mut arm: A,
    scenario: &GraspScenario<N>,
) -> Result<ScenarioOutcome, CliError> {
    let failed = |source| CliError::Scenario {
        name: scenario.scenario.name,
        source,
    };
    let empty = lock_ranges(&arm);
    let mut holding = arm.clone();
    holding.carry(scenario.payload).map_err(|why| {
        failed(ScenarioError::Control {
            t: scenario.grasp_time,
            error: ControlError::Payload(why),
        })
    })?;
    let loaded = lock_ranges(&holding);
    let timeline = scenario
        .run(&mut arm, empty, loaded, RECORD)
        .map_err(failed)?;
    let joint = scenario.scenario.failed.saturating_sub(1);
    let pair = |ranges: &[Option<LockRange>; N]| {
        ranges
            .get(joint)
            .copied()
            .flatten()
            .map(|r| [r.lower, r.upper])
    };
    let grasp = GraspReport {
        t: scenario.grasp_time,
        mass: scenario.payload.mass,
        com: scenario.payload.com,
        empty_range: pair(&empty),
        loaded_range: pair(&loaded),
    };
    let mut report = report(arm.name(), &scenario.scenario, &timeline);
    report
        .events
        .insert(0, grasp_event(&grasp, scenario.scenario.failed));
    report.grasp = Some(grasp);
    report.code = "the generated parameterised";
    // The drawings need the frames only, which no payload moves.
    let reference = Reference::new(arm.name(), *arm.chain());
    Ok(ScenarioOutcome {
        plot: timeline_plot(&report),
        drawing: snapshots(&reference, &scenario.scenario, &timeline),
        frames: timeline
            .records
            .iter()
            .map(|r| draw::origins(&reference, &r.q))
            .collect(),
        report,
    })
}

/// `[lower, upper]` to four decimals, or `none`.
fn range_text(range: Option<[f64; 2]>) -> String {
    range.map_or_else(
        || "none".to_owned(),
        |[lower, upper]| format!("[{lower:.4}, {upper:.4}]"),
    )
}

/// The grasp as an event of the timeline.
fn grasp_event(grasp: &GraspReport, joint: usize) -> EventReport {
    let [x, y, z] = grasp.com;
    EventReport {
        t: grasp.t,
        event: "grasp".into(),
        text: format!(
            "the hand grasps {} kg (centre ({x}, {y}, {z}) m in the hand's frame); K_{joint} of the loaded arm {} (empty hand {})",
            grasp.mass,
            range_text(grasp.loaded_range),
            range_text(grasp.empty_range)
        ),
    }
}

/// The report of a run.
fn report<const N: usize>(
    robot: &str,
    scenario: &Scenario<N>,
    timeline: &Timeline<N>,
) -> ScenarioReport {
    let joint = scenario.failed;
    let failure = match scenario.failure {
        FailureKind::Locked => "locked",
        FailureKind::FreeSwinging => "free-swinging",
    };
    let mut events = vec![EventReport {
        t: timeline.failure_time,
        event: "failure".into(),
        text: format!("joint {joint} loses its torque ({failure})"),
    }];
    events.extend(
        timeline
            .events
            .iter()
            .map(|record| event_report(record.t, record.event)),
    );
    ScenarioReport {
        scenario: scenario.name.into(),
        summary: scenario.summary.into(),
        robot: robot.into(),
        failed: joint,
        failure: failure.into(),
        failure_time: timeline.failure_time,
        events,
        samples: timeline
            .records
            .iter()
            .map(|r| SampleReport {
                t: r.t,
                q: r.q.iter().copied().collect(),
                swing_angle: r.swing_angle,
                braked: r.braked,
                phase: r.phase.into(),
            })
            .collect(),
        final_q: timeline.final_q.iter().copied().collect(),
        final_hand: timeline.final_hand.into(),
        hand_error: timeline.hand_error,
        worst_step_us: timeline.worst_step * 1e6,
        mean_step_us: timeline.mean_step * 1e6,
        code: "the generated",
        grasp: None,
    }
}

/// An event as the timeline names and prints it.
fn event_report<const N: usize>(t: f64, event: Event<N>) -> EventReport {
    let (name, text) = match event {
        Event::FailureDetected { joint, error } => (
            "detected",
            format!(
                "failure of joint {} detected (torque residual {error:.1} N·m); brake applied, locked",
                joint.number()
            ),
        ),
        Event::LockChosen { joint, value } => (
            "lock-chosen",
            format!(
                "lock value chosen in K_{0}: q{0} = {value:.4}",
                joint.number()
            ),
        ),
        Event::Released { joint, swing_angle } => (
            "brake-released",
            format!(
                "swing angle {swing_angle:.1e} rad: brake of joint {} released, free-swinging",
                joint.number()
            ),
        ),
        Event::Locked { joint, at } => (
            "brake-applied",
            format!(
                "brake applied at q{} = {at:.4}, locked; straight line to the target",
                joint.number()
            ),
        ),
        Event::Arrived { hand_error } => (
            "arrived",
            format!("line ended, holding (hand error {hand_error:.2e} m)"),
        ),
        Event::Fault(error) => ("fault", format!("fault: {error}")),
    };
    EventReport {
        t,
        event: name.into(),
        text,
    }
}

/// The timeline as a person reads it.
pub fn render_text(report: &ScenarioReport) -> String {
    let mut out = format!("{}: {}\n", report.scenario, report.summary);
    let _ = writeln!(
        out,
        "controller: 1 kHz on {} {} code; worst step {:.1} µs, mean {:.1} µs\n",
        report.code, report.robot, report.worst_step_us, report.mean_step_us
    );
    if let Some(grasp) = &report.grasp {
        let i = report.failed;
        let _ = writeln!(
            out,
            "payload: {} kg at {:.1} s; K_{i} empty hand {}, loaded {} (the lock value is chosen in the loaded one)\n",
            grasp.mass,
            grasp.t,
            range_text(grasp.empty_range),
            range_text(grasp.loaded_range)
        );
    }
    out.push_str("    t (s)  event\n");
    for event in &report.events {
        let _ = writeln!(out, "{:>9.3}  {}", event.t, event.text);
    }
    let list = |v: &[f64]| {
        v.iter()
            .map(|x| format!("{x:>10.6}"))
            .collect::<Vec<_>>()
            .join(", ")
    };
    let _ = write!(
        out,
        "\nfinal q:    [{}]\nfinal hand: [{}]\nhand error: {:.3e} m\n",
        list(&report.final_q),
        list(&report.final_hand),
        report.hand_error
    );
    out
}

/// Joint angles, the failed joint's swing angle and its brake (1 engaged, 0 released)
/// against time.
pub fn timeline_plot(report: &ScenarioReport) -> Plot {
    let samples = &report.samples;
    let dof = samples.first().map_or(0, |s| s.q.len());
    let series = |label: String, value: &dyn Fn(&SampleReport) -> f64, reference: bool| Series {
        label,
        points: samples.iter().map(|s| (s.t, value(s))).collect(),
        reference,
    };
    let joints = (0..dof).map(|k| {
        series(
            format!("q{} (rad)", k + 1),
            &|s| s.q.get(k).copied().unwrap_or(f64::NAN),
            false,
        )
    });
    let i = report.failed;
    let swing = series(format!("swing angle θ̂{i} (rad)"), &|s| s.swing_angle, false);
    let brake = series(
        format!("brake {i}: 1 on, 0 off"),
        &|s| f64::from(u8::from(s.braked)),
        true,
    );
    let moments: Vec<String> = report
        .events
        .iter()
        .map(|e| format!("{:.2} s {}", e.t, e.event))
        .collect();
    Plot {
        title: format!("{}: joint {i} fails, the controller recovers", report.robot),
        x_label: "t (s)".into(),
        y_label: "angle (rad)".into(),
        series: joints.chain([swing, brake]).collect(),
        caption: format!(
            "{}. Events: {}; final hand error {:.1e} m",
            report.summary,
            moments.join(", "),
            report.hand_error
        ),
        aspect: Aspect::Free,
    }
}

/// One panel per phase after the failure (and one before), three configurations each.
fn snapshots<const N: usize>(
    arm: &Reference<N>,
    scenario: &Scenario<N>,
    timeline: &Timeline<N>,
) -> Drawing {
    let phases = ["tracking", "balancing", "swinging", "approaching"];
    let panels = phases
        .iter()
        .filter_map(|&phase| {
            let records: Vec<_> = timeline
                .records
                .iter()
                .filter(|r| r.phase == phase)
                .collect();
            (!records.is_empty()).then(|| Panel {
                title: phase.into(),
                free_swinging: phase == "swinging",
                arms: draw::pick(records.len(), 3)
                    .into_iter()
                    .filter_map(|k| records.get(k).map(|r| draw::origins(arm, &r.q)))
                    .collect(),
                failed: scenario.failed - 1,
                hand_path: records
                    .iter()
                    .filter_map(|r| draw::origins(arm, &r.q).last().copied())
                    .collect(),
                target: Some([scenario.target[0], scenario.target[1]]),
            })
        })
        .collect();
    Drawing {
        caption: format!(
            "{}: the arm before the failure, balancing its swing angle locked (Eq. 29), free-swinging to the lock value (Eq. 32), and locked on a straight line to the target (Eq. 21)",
            scenario.name
        ),
        panels,
    }
}

/// The files a scenario writes: the timeline plot and the arm beside it.
#[derive(Clone, Debug)]
pub struct ScenarioFiles {
    plot: Output,
    arm: Output,
}

impl ScenarioFiles {
    /// Plans the timeline plot `svg` and the snapshots beside it (`STEM_arm.svg`).
    pub fn plan(outputs: &mut Outputs<'_>, svg: &Path) -> Result<ScenarioFiles, FileError> {
        let stem = svg
            .file_stem()
            .map_or_else(|| "scenario".into(), |s| s.to_string_lossy());
        let arm = svg.with_file_name(format!("{stem}_arm.svg"));
        Ok(ScenarioFiles {
            plot: outputs.file("--svg", svg)?,
            arm: outputs.file("--svg", &arm)?,
        })
    }

    /// Writes the plot and the snapshots of `outcome`.
    pub fn write(&self, outcome: &ScenarioOutcome) -> Result<(), CliError> {
        plots::write(&outcome.plot, &self.plot)?;
        draw::write(&outcome.drawing, &self.arm)
    }
}
