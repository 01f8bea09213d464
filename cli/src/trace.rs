//! `swingarm trace`: a straight hand line traced with a failed joint locked or swinging
//! freely (Secs. 3.1, 3.2, 6.1.3), with the numeric reference; table, JSON, drawing.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use serde::Serialize;
use swingarm::failure::{FailedJoint, FailureKinematics, Mode, Weight};
use swingarm::nalgebra::Vector3;
use swingarm::trajectory::{Sample, Segment, Tracer, Trapezoid};
use swingarm::{Arm, Config, Joint, Kinematics, Reference};
use swingarm_codegen::model::Model;

use crate::bridge::{WithDof, reference, with_dof};
use crate::draw::{Drawing, Panel, origins, pick};
use crate::plan::{check_failed, numbers, parse_point, parse_start, too_many};
use crate::simulate::{self, Run, TraceDynamics};

/// The most time steps a trace takes.
pub const MAX_STEPS: usize = 100_000;

/// How the failed joint moves while tracing.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, clap::ValueEnum)]
#[serde(rename_all = "lowercase")]
pub enum TraceMode {
    /// Brake released: gravity keeps its swing angle at zero (Eq. 25).
    Free,
    /// Held by its brake at its start value (Eq. 21).
    Locked,
}

/// What the user asked `trace` for, as written on the command line.
#[derive(Clone, Debug, PartialEq)]
pub struct TraceRequest {
    /// `--failed`: the failed joint, from 1.
    pub failed: usize,
    /// `--mode`.
    pub mode: TraceMode,
    /// `--start`: joint values, angle syntax.
    pub start: String,
    /// `--to`: the line's end, `x,y` or `x,y,z` (m).
    pub to: String,
    /// `--duration` (s).
    pub duration: f64,
    /// `--steps`: equal time steps.
    pub steps: usize,
    /// `--dynamics`: also the settling figures along the path and Eq. 9 simulated.
    pub dynamics: bool,
    /// `--durations`: more trajectory durations to simulate, `T1,T2,…` (s).
    pub durations: Option<String>,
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

/// Traces for `model` what `request` asks, with `W = I`.
pub fn trace(model: &Model, request: &TraceRequest) -> Result<TraceOutcome, String> {
    let failed = check_failed(model, request.failed)?;
    let start = parse_start(model, &request.start)?;
    let to = parse_point("--to", &request.to)?;
    let profile =
        Trapezoid::new(request.duration).map_err(|why| format!("error: --duration: {why}"))?;
    let durations = check_dynamics(request)?;
    if !(1..=MAX_STEPS).contains(&request.steps) {
        return Err(format!(
            "error: --steps {} must be from 1 to {MAX_STEPS}",
            request.steps
        ));
    }
    let job = TraceJob {
        model,
        failed,
        mode: request.mode,
        start: &start,
        to,
        profile,
        steps: request.steps,
        dynamics: request.dynamics,
        durations: durations.as_deref(),
    };
    with_dof(model.dof(), job).unwrap_or_else(|| Err(too_many(model)))
}

/// `--dynamics` and `--durations` checked: the durations, when given.
fn check_dynamics(request: &TraceRequest) -> Result<Option<Vec<f64>>, String> {
    if !request.dynamics {
        return match request.durations {
            Some(_) => Err("error: --durations needs --dynamics".into()),
            None => Ok(None),
        };
    }
    if request.mode == TraceMode::Locked {
        return Err("error: --dynamics simulates a free-swinging failed joint (Eq. 9 with τ_i = 0); a locked joint does not swing: use --mode free".into());
    }
    request
        .durations
        .as_deref()
        .map(simulate::parse_durations)
        .transpose()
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
    type Output = Result<TraceOutcome, String>;

    fn run<const N: usize>(self) -> Result<TraceOutcome, String> {
        let arm = reference::<N>(self.model).ok_or_else(|| too_many(self.model))?;
        let joint = Joint::<N>::new(self.failed).ok_or_else(|| too_many(self.model))?;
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
        .map_err(|why| format!("error: {why}"))?;
        let mut samples = Vec::with_capacity(self.steps + 1);
        for sample in tracer {
            let sample = sample.map_err(|why| {
                let t = self.profile.duration() * samples.len() as f64 / self.steps as f64;
                format!("error: tracing failed at t = {t:.3} s: {why}")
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

/// With `--dynamics`, writes the plots of Figs. 6 and 7 beside `svg` and one CSV per
/// simulation into `csv`; returns the paths written.
pub fn write_dynamics(
    outcome: &TraceOutcome,
    svg: Option<&Path>,
    csv: Option<&Path>,
) -> Result<Vec<PathBuf>, String> {
    if outcome.report.dynamics.is_none() {
        return match csv {
            Some(_) => Err("error: --csv needs --dynamics".into()),
            None => Ok(Vec::new()),
        };
    }
    let report = &outcome.report;
    simulate::write(&report.robot, report.failed, &outcome.runs, svg, csv)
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
