//! `swingarm trace`: a straight hand line traced with a failed joint locked or swinging
//! freely (Secs. 3.1, 3.2, 6.1.3), with the numeric reference; table, JSON, drawing.

use std::fmt::Write as _;
use std::path::PathBuf;

use serde::Serialize;
use swingarm::failure::{FailedJoint, FailureKinematics, Mode, Weight};
use swingarm::nalgebra::Vector3;
use swingarm::trajectory::{Sample, Segment, Tracer, Trapezoid};
use swingarm::{Arm, Config, Joint, Kinematics, Reference};
use swingarm_codegen::model::Model;

use swingarm_bridge::{WithDof, reference, with_dof};

use crate::args::DescriptionArgs;
use crate::args::{self, Angles, Durations, Point};
use crate::draw::{self, Drawing, Panel, origins, pick};
use crate::error::{ArgumentError, CliError, joint_of, per_joint};
use crate::files::{Inputs, Outputs};
use crate::plan::numbers;
use crate::simulate::{self, DynamicsFiles, Run, TraceDynamics};
use crate::{json_or_text, load};

/// How the failed joint moves while tracing.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, clap::ValueEnum)]
#[serde(rename_all = "lowercase")]
pub enum TraceMode {
    /// Brake released: gravity keeps its swing angle at zero (Eq. 25).
    Free,
    /// Held by its brake at its start value (Eq. 21).
    Locked,
}

/// `swingarm trace`'s arguments.
#[derive(Clone, Debug, clap::Args)]
pub struct TraceArgs {
    /// The robot description (D-H TOML, TOML pointer, URDF or MJCF `.xml`).
    pub file: PathBuf,
    /// How the description's chain is chosen and read.
    #[command(flatten)]
    pub chain: DescriptionArgs,
    /// The failed joint, numbered from 1.
    #[arg(long, allow_hyphen_values = true, value_name = "I")]
    pub failed: usize,
    /// How the failed joint moves: locked at its start value, or free-swinging.
    #[arg(long, value_enum)]
    pub mode: TraceMode,
    /// The start configuration q1,q2,… (within ±4π); free-swinging, it is settled first.
    #[arg(long, allow_hyphen_values = true, value_name = "Q1,Q2,…", value_parser = args::angles)]
    pub start: Angles,
    /// The line's end x,y or x,y,z in metres (each within ±1000 m); it starts at the
    /// start's hand.
    #[arg(long, allow_hyphen_values = true, value_name = "X,Y[,Z]", value_parser = args::point)]
    pub to: Point,
    /// Duration in seconds, 0.1 to 600 (trapezoidal profile, 20 % speed-up and
    /// slow-down).
    #[arg(long, default_value = "8", allow_hyphen_values = true, value_name = "T", value_parser = args::duration)]
    pub duration: f64,
    /// Number of equal time steps, 1 to 100000.
    #[arg(long, default_value = "200", allow_hyphen_values = true, value_name = "N", value_parser = args::steps)]
    pub steps: usize,
    /// Print JSON instead of a table.
    #[arg(long)]
    pub json: bool,
    /// Also draw about five configurations and the hand's path to this SVG file
    /// (with --dynamics, Figs. 6 and 7 beside it as OUT_error.svg and OUT_hand.svg).
    #[arg(long, value_name = "OUT.svg")]
    pub svg: Option<PathBuf>,
    /// Free-swinging only: also the settling figures along the path (Eqs. 13–14) and
    /// Eq. 9 simulated with the failed joint passive (Figs. 6 and 7).
    #[arg(long)]
    pub dynamics: bool,
    /// With --dynamics, also simulate these trajectory durations: at most 16, each 0.1 to
    /// 600 s.
    #[arg(long, requires = "dynamics", allow_hyphen_values = true, value_name = "T1,T2,…", value_parser = args::durations)]
    pub durations: Option<Durations>,
    /// With --dynamics, write one CSV per simulation into this directory.
    #[arg(long, requires = "dynamics", value_name = "DIR")]
    pub csv: Option<PathBuf>,
}

/// Runs `trace`, writing `--svg` (and with `--dynamics` its plots and `--csv`): the text
/// or JSON to print.
pub fn run(args: &TraceArgs) -> Result<String, CliError> {
    let mut inputs = Inputs::new();
    let model = load(&args.file, &args.chain, &mut inputs)?;
    let mut outputs = Outputs::new(&inputs);
    let svg = match &args.svg {
        Some(path) => Some(outputs.file("--svg", path)?),
        None => None,
    };
    let durations = args.durations.as_ref().map(|d| d.0.as_slice());
    let dynamics = match args.dynamics {
        true => Some(DynamicsFiles::plan(
            &mut outputs,
            args.svg.as_deref(),
            args.csv.as_deref(),
            &simulate::simulated(args.duration, durations),
        )?),
        false => None,
    };
    let outcome = trace(&model, args)?;
    if let Some(svg) = &svg {
        draw::write(&outcome.drawing, svg)?;
    }
    if let Some(files) = &dynamics {
        files.write(&model.name, args.failed, &outcome.runs)?;
    }
    json_or_text(args.json, &outcome.report, render_text)
}

/// The trace; serialised, it is the `--json` output. Fields marked "not in the JSON"
/// serve the text report only.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct TraceReport {
    /// The arm's name (not in the JSON).
    #[serde(skip)]
    pub robot: String,
    /// The failed joint, from 1.
    pub failed: usize,
    /// How it moved.
    pub mode: TraceMode,
    /// Every sample, the first at `t = 0`.
    pub samples: Vec<SampleReport>,
    /// The largest distance of the hand from where the path wanted it (m).
    pub max_path_error: f64,
    /// The largest `|θ̂_i|` of the failed joint (rad).
    pub max_swing_angle: f64,
    /// The duration (s; not in the JSON).
    #[serde(skip)]
    pub duration: f64,
    /// With `--dynamics`: the settling figures and the simulations' maxima.
    #[serde(flatten)]
    pub dynamics: Option<TraceDynamics>,
}

/// One sample.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct SampleReport {
    /// Time (s).
    pub t: f64,
    /// Configuration (rad).
    pub q: Vec<f64>,
    /// Hand position (m).
    pub hand: [f64; 3],
    /// The failed joint's swing angle (rad).
    pub swing_angle: f64,
}

/// A trace and its drawing.
#[derive(Clone, Debug, PartialEq)]
pub struct TraceOutcome {
    /// The report.
    pub report: TraceReport,
    /// One panel: about five configurations and the hand's path.
    pub drawing: Drawing,
    /// With `--dynamics`: every simulation, sorted by duration.
    pub runs: Vec<Run>,
}

/// Traces for `model` what `args` asks, with `W = I` (its files are not written here).
pub fn trace(model: &Model, args: &TraceArgs) -> Result<TraceOutcome, CliError> {
    let failed = joint_of(model, "--failed", args.failed)?;
    let start = per_joint(model, "--start", "joint value(s)", &args.start.0)?;
    let profile = Trapezoid::new(args.duration).map_err(|why| ArgumentError::Refused {
        argument: "--duration",
        message: why.to_string(),
    })?;
    if args.dynamics && args.mode == TraceMode::Locked {
        return Err(ArgumentError::Refused {
            argument: "--dynamics",
            message: "simulates a free-swinging failed joint (Eq. 9 with τ_i = 0); a locked joint does not swing: use --mode free".into(),
        }
        .into());
    }
    let job = TraceJob {
        model,
        failed,
        mode: args.mode,
        start,
        to: args.to.0,
        profile,
        steps: args.steps,
        dynamics: args.dynamics,
        durations: args.durations.as_ref().map(|d| d.0.as_slice()),
    };
    with_dof(model.dof(), job).unwrap_or_else(|| Err(CliError::too_many(model)))
}

/// The tracing, once the joint count is a const generic.
struct TraceJob<'a> {
    model: &'a Model,
    failed: usize,
    mode: TraceMode,
    start: &'a [f64],
    to: [f64; 3],
    profile: Trapezoid,
    steps: usize,
    dynamics: bool,
    durations: Option<&'a [f64]>,
}

impl WithDof for TraceJob<'_> {
    type Output = Result<TraceOutcome, CliError>;

    fn run<const N: usize>(self) -> Result<TraceOutcome, CliError> {
        let too_many = || CliError::too_many(self.model);
        let arm = reference::<N>(self.model).ok_or_else(too_many)?;
        let joint = Joint::<N>::new(self.failed).ok_or_else(too_many)?;
        let mut start = Config::<N>::from_row_slice(self.start);
        let mode = match self.mode {
            TraceMode::Locked => Mode::Locked {
                at: start[joint.index()],
            },
            TraceMode::Free => {
                start = arm.settle(joint, &start);
                Mode::FreeSwinging
            }
        };
        let line = Segment {
            from: arm.hand_pose(&start).position,
            to: Vector3::from(self.to),
        };
        let failed = FailedJoint { joint, mode };
        let tracer = Tracer::new(
            &arm,
            &line,
            self.profile,
            failed,
            Weight::<N>::identity(),
            start,
            self.steps,
        )
        .map_err(|source| CliError::Tracer {
            robot: self.model.name.clone(),
            source,
        })?;
        let mut samples = Vec::with_capacity(self.steps + 1);
        for sample in tracer {
            let sample = sample.map_err(|source| CliError::Trace {
                t: self.profile.duration() * samples.len() as f64 / self.steps as f64,
                source,
            })?;
            samples.push(sample);
        }
        let drawing = drawing(&arm, joint, self.mode, &line, &samples, self.profile);
        let mut report = report(self.model, joint, self.mode, &samples, self.profile);
        let mut runs = Vec::new();
        if self.dynamics {
            let duration = self.profile.duration();
            let (dynamics, all) =
                simulate::dynamics(&arm, joint, &samples, duration, self.durations)?;
            report.dynamics = Some(dynamics);
            runs = all;
        }
        Ok(TraceOutcome {
            report,
            drawing,
            runs,
        })
    }
}

/// The report of the samples.
fn report<const N: usize>(
    model: &Model,
    joint: Joint<N>,
    mode: TraceMode,
    samples: &[Sample<N>],
    profile: Trapezoid,
) -> TraceReport {
    let max = |f: &dyn Fn(&Sample<N>) -> f64| samples.iter().map(f).fold(0.0f64, f64::max);
    TraceReport {
        robot: model.name.clone(),
        failed: joint.number(),
        mode,
        samples: samples
            .iter()
            .map(|s| SampleReport {
                t: s.t,
                q: s.q.iter().copied().collect(),
                hand: s.hand.into(),
                swing_angle: s.swing_angle,
            })
            .collect(),
        max_path_error: max(&|s| (s.hand - s.target).norm()),
        max_swing_angle: max(&|s| s.swing_angle.abs()),
        duration: profile.duration(),
        dynamics: None,
    }
}

/// One panel: five configurations along the way and the hand's path.
fn drawing<const N: usize>(
    arm: &Reference<N>,
    joint: Joint<N>,
    mode: TraceMode,
    line: &Segment,
    samples: &[Sample<N>],
    profile: Trapezoid,
) -> Drawing {
    let how = match mode {
        TraceMode::Free => "free-swinging",
        TraceMode::Locked => "locked",
    };
    let point = |p: &Vector3<f64>| format!("({:.2}, {:.2})", p.x, p.y);
    let panel = Panel {
        title: format!("joint {} {how}", joint.number()),
        free_swinging: mode == TraceMode::Free,
        arms: pick(samples.len(), 5)
            .into_iter()
            .map(|k| origins(arm, &samples[k].q))
            .collect(),
        failed: joint.index(),
        hand_path: samples.iter().map(|s| [s.hand.x, s.hand.y]).collect(),
        target: None,
    };
    Drawing {
        caption: format!(
            "{}, joint {} {how}: the hand from {} to {} in {} s (green). x–y projection of the frame origins (m); red ring: the failed joint",
            arm.name(),
            joint.number(),
            point(&line.from),
            point(&line.to),
            profile.duration()
        ),
        panels: vec![panel],
    }
}

/// The trace as a person reads it: every tenth sample and the last, then the maxima.
pub fn render_text(report: &TraceReport) -> String {
    let mut out = String::new();
    let how = match report.mode {
        TraceMode::Free => "free-swinging",
        TraceMode::Locked => "locked",
    };
    let dof = report.samples.first().map_or(0, |s| s.q.len());
    let _ = writeln!(
        out,
        "{}: joint {} {how}, a straight hand line in {} s ({} samples)\n",
        report.robot,
        report.failed,
        report.duration,
        report.samples.len()
    );
    let mut header = format!("{:>8}", "t");
    for k in 1..=dof {
        let _ = write!(header, "  {:>9}", format!("q{k}"));
    }
    for axis in ["x", "y", "z"] {
        let _ = write!(header, "  {:>9}", format!("hand {axis}"));
    }
    let _ = writeln!(out, "{header}  {:>11}", "swing angle");
    let last = report.samples.len().saturating_sub(1);
    for (k, sample) in report.samples.iter().enumerate() {
        if k % 10 == 0 || k == last {
            let values: Vec<f64> = sample.q.iter().chain(&sample.hand).copied().collect();
            let _ = writeln!(
                out,
                "{:>8.3}  {}  {:>11.3e}",
                sample.t,
                numbers(&values).replace(", ", "  "),
                sample.swing_angle + 0.0
            );
        }
    }
    let _ = writeln!(
        out,
        "\nmax hand-path error: {:.3e} m",
        report.max_path_error
    );
    let _ = writeln!(
        out,
        "max |swing angle|:   {:.3e} rad",
        report.max_swing_angle
    );
    if let Some(dynamics) = &report.dynamics {
        out.push_str(&simulate::render_text(dynamics, report.duration));
    }
    out
}
