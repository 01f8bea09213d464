//! `swingarm plan`: after a joint fails locked, reach a hand target by switching its
//! brake (Sec. 4, Sec. 6.1.2, Fig. 5), with the numeric reference; report, JSON, drawing.

use std::fmt::Write as _;
use std::path::PathBuf;

use serde::Serialize;
use swingarm::failure::{Mode, Weight};
use swingarm::nalgebra::{SVector, Vector3};
use swingarm::plan::{BrakeEvent, LockChoice, Plan, PlanOptions, plan_locked, plan_switching};
use swingarm::{Arm, Config, Joint, Reference};
use swingarm_codegen::model::{Limits, Model};

use swingarm_bridge::{WithDof, reference, with_dof};

use crate::args::DescriptionArgs;
use crate::args::{self, Angles, LockRange, Point, Weights};
use crate::draw::{self, Drawing, Panel, origins, pick};
use crate::error::{CliError, joint_of, per_joint};
pub(crate) use crate::eval::numbers;
use crate::files::{Inputs, Outputs};
use crate::{json_or_text, load};

/// `swingarm plan`'s arguments.
#[derive(Clone, Debug, clap::Args)]
pub struct PlanArgs {
    /// The robot description (D-H TOML, TOML pointer, URDF or MJCF `.xml`).
    pub file: PathBuf,
    /// How the description's chain is chosen and read.
    #[command(flatten)]
    pub chain: DescriptionArgs,
    /// The failed joint, numbered from 1.
    #[arg(long, allow_hyphen_values = true, value_name = "I")]
    pub failed: usize,
    /// The configuration when it failed, q1,q2,…; angle syntax as for eval (within ±4π).
    #[arg(long, allow_hyphen_values = true, value_name = "Q1,Q2,…", value_parser = args::angles)]
    pub start: Angles,
    /// The hand target x,y or x,y,z in metres (z defaults to 0; each within ±1000 m).
    #[arg(long, allow_hyphen_values = true, value_name = "X,Y[,Z]", value_parser = args::point)]
    pub target: Point,
    /// The diagonal of the joint-rate weight W, each from 1e-6 to 1e6 (default all 1;
    /// Fig. 5 uses 9,4,1).
    #[arg(long, allow_hyphen_values = true, value_name = "W1,W2,…", value_parser = args::weights)]
    pub weights: Option<Weights>,
    /// Lock the failed joint at exactly this value (angle syntax, within ±4π).
    #[arg(
        long,
        allow_hyphen_values = true,
        value_name = "L",
        conflicts_with = "lock_range",
        value_parser = args::one_angle
    )]
    pub lock: Option<f64>,
    /// Choose the lock value in LO,HI, LO below HI, each within ±4π (default: the joint's
    /// limits, or -pi,pi when free).
    #[arg(long, allow_hyphen_values = true, value_name = "LO,HI", value_parser = args::lock_range)]
    pub lock_range: Option<LockRange>,
    /// Print JSON instead of a report.
    #[arg(long)]
    pub json: bool,
    /// Also draw three configurations of each step to this SVG file.
    #[arg(long, value_name = "OUT.svg")]
    pub svg: Option<PathBuf>,
}

/// Runs `plan`, writing `--svg`: the text or JSON to print.
pub fn run(args: &PlanArgs) -> Result<String, CliError> {
    let mut inputs = Inputs::new();
    let model = load(&args.file, &args.chain, &mut inputs)?;
    let svg = match &args.svg {
        Some(path) => Some(Outputs::new(&inputs).file("--svg", path)?),
        None => None,
    };
    let outcome = plan(&model, args)?;
    if let Some(svg) = &svg {
        draw::write(&outcome.drawing, svg)?;
    }
    json_or_text(args.json, &outcome.report, render_text)
}

/// The plan; serialised, it is the `--json` output. Fields marked "not in the JSON"
/// serve the text report only.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct PlanReport {
    /// The arm's name (not in the JSON).
    #[serde(skip)]
    pub robot: String,
    /// The failed joint, from 1.
    pub failed: usize,
    /// The value the failed joint ends locked at (rad).
    pub lock_value: f64,
    /// The steps, in order.
    pub steps: Vec<StepReport>,
    /// The final configuration (rad).
    pub final_q: Vec<f64>,
    /// The final hand position (m).
    pub final_hand: [f64; 3],
    /// Distance from the final hand to the target (m).
    pub hand_error: f64,
    /// The target (m; not in the JSON).
    #[serde(skip)]
    pub target: [f64; 3],
}

/// One step of the plan.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct StepReport {
    /// The failed joint's mode during the step.
    pub mode: ModeName,
    /// What the brake does at the end of the step, if anything.
    pub brake_after: Option<BrakeName>,
    /// The configurations passed through, first to last (rad).
    pub path: Vec<Vec<f64>>,
    /// The locked value during a locked step (not in the JSON).
    #[serde(skip)]
    pub locked_at: Option<f64>,
    /// The swing angle at release, or the value locked at (not in the JSON).
    #[serde(skip)]
    pub brake_value: Option<f64>,
}

/// A failure mode as the JSON names it.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum ModeName {
    /// Held by the brake.
    Locked,
    /// Swinging freely.
    Free,
}

/// A brake event as the JSON names it.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum BrakeName {
    /// The brake is released.
    Release,
    /// The brake is applied.
    Apply,
}

/// A plan and its drawing.
#[derive(Clone, Debug, PartialEq)]
pub struct PlanOutcome {
    /// The report.
    pub report: PlanReport,
    /// Three configurations of each step, one panel per step.
    pub drawing: Drawing,
}

/// Plans for `model` what `args` asks, with the planner's default options.
pub fn plan(model: &Model, args: &PlanArgs) -> Result<PlanOutcome, CliError> {
    plan_as(model, args, Switch::Brake)
}

/// Plans for `model` one locked step from `args`' start to its target, the failed joint
/// held where it failed (`swingarm::plan::plan_locked`; the lock arguments unused).
pub fn plan_where_failed(model: &Model, args: &PlanArgs) -> Result<PlanOutcome, CliError> {
    plan_as(model, args, Switch::Never)
}

/// Whether a plan may switch the brake.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Switch {
    /// Release it and lock again elsewhere (Fig. 5's three steps).
    Brake,
    /// Keep the joint locked where it failed (one step).
    Never,
}

/// [`plan`] or [`plan_where_failed`].
fn plan_as(model: &Model, args: &PlanArgs, switch: Switch) -> Result<PlanOutcome, CliError> {
    let failed = joint_of(model, "--failed", args.failed)?;
    let start = per_joint(model, "--start", "joint value(s)", &args.start.0)?;
    let ones = vec![1.0; model.dof()];
    let weights = match &args.weights {
        Some(weights) => per_joint(model, "--weights", "value(s)", &weights.0)?,
        None => &ones,
    };
    let job = PlanJob {
        model,
        failed,
        start,
        target: args.target.0,
        weights,
        lock: lock_choice(model, failed, args),
        switch,
    };
    with_dof(model.dof(), job).unwrap_or_else(|| Err(CliError::too_many(model)))
}

/// `--lock` or `--lock-range`; by default the failed joint's limits, or [−π, π] when free.
fn lock_choice(model: &Model, failed: usize, args: &PlanArgs) -> LockChoice {
    if let Some(value) = args.lock {
        return LockChoice::Value(value);
    }
    if let Some(LockRange { lower, upper }) = args.lock_range {
        return LockChoice::Within { lower, upper };
    }
    match model.links.get(failed - 1).map(|link| link.limits) {
        Some(Limits::Range { lower, upper }) => LockChoice::Within {
            lower: lower.radians(),
            upper: upper.radians(),
        },
        _ => LockChoice::Within {
            lower: -std::f64::consts::PI,
            upper: std::f64::consts::PI,
        },
    }
}

/// The planning, once the joint count is a const generic.
struct PlanJob<'a> {
    model: &'a Model,
    failed: usize,
    start: &'a [f64],
    target: [f64; 3],
    weights: &'a [f64],
    lock: LockChoice,
    switch: Switch,
}

impl WithDof for PlanJob<'_> {
    type Output = Result<PlanOutcome, CliError>;

    fn run<const N: usize>(self) -> Result<PlanOutcome, CliError> {
        let too_many = || CliError::too_many(self.model);
        let arm = reference::<N>(self.model).ok_or_else(too_many)?;
        let joint = Joint::<N>::new(self.failed).ok_or_else(too_many)?;
        let start = Config::<N>::from_row_slice(self.start);
        let weight = Weight::<N>::from_diagonal(&SVector::<f64, N>::from_row_slice(self.weights));
        let (target, options) = (Vector3::from(self.target), PlanOptions::default());
        let plan = match self.switch {
            Switch::Brake => {
                plan_switching(&arm, joint, &start, target, &weight, self.lock, &options)?
            }
            Switch::Never => plan_locked(&arm, joint, &start, target, &weight, &options)?,
        };
        let drawing = drawing(&arm, &plan, self.target);
        Ok(PlanOutcome {
            report: report(self.model, &plan, self.target),
            drawing,
        })
    }
}

/// The report of `plan`.
fn report<const N: usize>(model: &Model, plan: &Plan<N>, target: [f64; 3]) -> PlanReport {
    let steps = plan
        .steps
        .iter()
        .map(|step| StepReport {
            mode: match step.mode {
                Mode::Locked { .. } => ModeName::Locked,
                Mode::FreeSwinging => ModeName::Free,
            },
            brake_after: step.brake_after.map(|event| match event {
                BrakeEvent::Release { .. } => BrakeName::Release,
                BrakeEvent::Apply { .. } => BrakeName::Apply,
            }),
            path: step
                .path
                .iter()
                .map(|q| q.iter().copied().collect())
                .collect(),
            locked_at: match step.mode {
                Mode::Locked { at } => Some(at),
                Mode::FreeSwinging => None,
            },
            brake_value: step.brake_after.map(|event| match event {
                BrakeEvent::Release { swing_angle } => swing_angle,
                BrakeEvent::Apply { at } => at,
            }),
        })
        .collect();
    PlanReport {
        robot: model.name.clone(),
        failed: plan.failed.number(),
        lock_value: plan.lock_value,
        steps,
        final_q: plan.final_q.iter().copied().collect(),
        final_hand: plan.final_hand.into(),
        hand_error: plan.hand_error,
        target,
    }
}

/// One panel per step with its first, middle and last configurations; the target as
/// crosshairs.
fn drawing<const N: usize>(arm: &Reference<N>, plan: &Plan<N>, target: [f64; 3]) -> Drawing {
    let name = format!("q{}", plan.failed.number());
    let panels = plan
        .steps
        .iter()
        .enumerate()
        .map(|(k, step)| {
            let (mode, free_swinging) = match step.mode {
                Mode::Locked { at } => (format!("locked at {name} = {at:.3}"), false),
                Mode::FreeSwinging => ("free-swinging".to_owned(), true),
            };
            let then = match step.brake_after {
                Some(BrakeEvent::Release { .. }) => ", then release",
                Some(BrakeEvent::Apply { .. }) => ", then lock",
                None => ", to the target",
            };
            Panel {
                title: format!("step {}: {mode}{then}", k + 1),
                free_swinging,
                arms: pick(step.path.len(), 3)
                    .into_iter()
                    .map(|i| origins(arm, &step.path[i]))
                    .collect(),
                failed: plan.failed.index(),
                hand_path: Vec::new(),
                target: Some([target[0], target[1]]),
            }
        })
        .collect();
    Drawing {
        caption: format!(
            "{}, joint {} failed: x–y projection of the frame origins (m); red ring: the failed joint; crosshairs: the target",
            arm.name(),
            plan.failed.number()
        ),
        panels,
    }
}

/// The plan as a person reads it.
pub fn render_text(report: &PlanReport) -> String {
    let mut out = String::new();
    let i = report.failed;
    let _ = writeln!(
        out,
        "{}: joint {i} failed; plan to reach [{}]",
        report.robot,
        numbers(&report.target)
    );
    let _ = writeln!(out, "lock value: q{i} = {:.6}\n", report.lock_value);
    let _ = writeln!(out, "step  mode                     samples  then");
    for (k, step) in report.steps.iter().enumerate() {
        let mode = match step.locked_at {
            Some(at) => format!("locked at q{i} = {at:.6}"),
            None => "free-swinging".to_owned(),
        };
        let then = match (step.brake_after, step.brake_value) {
            (Some(BrakeName::Release), Some(swing)) => {
                format!("release the brake (swing angle {swing:.1e} rad)")
            }
            (Some(BrakeName::Apply), Some(at)) => format!("apply the brake at q{i} = {at:.6}"),
            _ => "-".to_owned(),
        };
        let _ = writeln!(
            out,
            "{:>4}  {mode:<23}  {:>7}  {then}",
            k + 1,
            step.path.len()
        );
    }
    let _ = writeln!(out, "\nfinal q:    [{}]", numbers(&report.final_q));
    let _ = writeln!(out, "final hand: [{}]", numbers(&report.final_hand));
    let _ = writeln!(out, "hand error: {:.3e} m", report.hand_error);
    out
}
