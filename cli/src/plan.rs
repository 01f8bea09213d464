//! `swingarm plan`: after a joint fails locked, reach a hand target by switching its
//! brake (Sec. 4, Sec. 6.1.2, Fig. 5), with the numeric reference; report, JSON, drawing.

use std::fmt::Write as _;

use serde::Serialize;
use swingarm::failure::{Mode, Weight};
use swingarm::nalgebra::{SVector, Vector3};
use swingarm::plan::{BrakeEvent, LockChoice, Plan, PlanOptions, plan_switching};
use swingarm::{Arm, Config, Joint, Reference};
use swingarm_codegen::model::{Limits, Model};

use crate::draw::{Drawing, Panel, origins, pick};
use crate::eval;
pub(crate) use crate::eval::numbers;
use swingarm_bridge::{MAX_DOF, WithDof, reference, with_dof};

/// What the user asked `plan` for, as written on the command line.
#[derive(Clone, Debug, PartialEq)]
pub struct PlanRequest {
    /// `--failed`: the failed joint, from 1.
    pub failed: usize,
    /// `--start`: joint values, angle syntax.
    pub start: String,
    /// `--target`: `x,y` or `x,y,z` (m).
    pub target: String,
    /// `--weights`: the diagonal of `W`, default all 1.
    pub weights: Option<String>,
    /// `--lock`: one lock value, angle syntax.
    pub lock: Option<String>,
    /// `--lock-range`: `LO,HI`, angle syntax.
    pub lock_range: Option<String>,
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

/// Plans for `model` what `request` asks, with the planner's default options.
pub fn plan(model: &Model, request: &PlanRequest) -> Result<PlanOutcome, String> {
    let failed = check_failed(model, request.failed)?;
    let start = parse_start(model, &request.start)?;
    let target = parse_point("--target", &request.target)?;
    let weights = parse_weights(model, request.weights.as_deref())?;
    let lock = parse_lock(model, failed, request)?;
    let job = PlanJob {
        model,
        failed,
        start: &start,
        target,
        weights: &weights,
        lock,
    };
    with_dof(model.dof(), job).unwrap_or_else(|| Err(too_many(model)))
}

/// The error for an arm the command line does not instantiate.
pub(crate) fn too_many(model: &Model) -> String {
    format!(
        "error: {} has {} joints; the command line handles arms of 1 to {MAX_DOF} joints",
        model.name,
        model.dof()
    )
}

/// `--failed`: a joint of `model`, from 1.
pub(crate) fn check_failed(model: &Model, failed: usize) -> Result<usize, String> {
    let dof = model.dof();
    if (1..=dof).contains(&failed) {
        Ok(failed)
    } else {
        Err(format!(
            "error: --failed {failed} is not a joint of {}: give a joint from 1 to {dof}",
            model.name
        ))
    }
}

/// `--start`: one value per joint in the angle syntax of `eval --q`.
pub(crate) fn parse_start(model: &Model, text: &str) -> Result<Vec<f64>, String> {
    let q = angles("--start", text)?;
    if q.len() == model.dof() {
        Ok(q)
    } else {
        Err(format!(
            "error: --start gives {} joint value(s) but {} has {} joints; give one value per joint",
            q.len(),
            model.name,
            model.dof()
        ))
    }
}

/// Comma-separated angles (`eval::parse_angles`), errors naming `argument`.
fn angles(argument: &str, text: &str) -> Result<Vec<f64>, String> {
    eval::parse_angles(argument, text).map_err(|why| format!("error: {why}"))
}

/// A point `x,y` or `x,y,z` in metres (z defaults to 0).
pub(crate) fn parse_point(argument: &str, text: &str) -> Result<[f64; 3], String> {
    let numbers: Option<Vec<f64>> = text
        .split(',')
        .map(|entry| entry.trim().parse::<f64>().ok().filter(|v| v.is_finite()))
        .collect();
    match numbers.as_deref() {
        Some(&[x, y]) => Ok([x, y, 0.0]),
        Some(&[x, y, z]) => Ok([x, y, z]),
        _ => Err(format!(
            "error: {argument} `{text}` is not a point: give x,y or x,y,z in metres"
        )),
    }
}

/// `--weights`: the diagonal of `W`, one positive number per joint; all 1 when absent.
pub(crate) fn parse_weights(model: &Model, text: Option<&str>) -> Result<Vec<f64>, String> {
    let Some(text) = text else {
        return Ok(vec![1.0; model.dof()]);
    };
    let weights = text
        .split(',')
        .enumerate()
        .map(|(k, entry)| {
            let entry = entry.trim();
            match entry.parse::<f64>() {
                Ok(w) if w.is_finite() && w > 0.0 => Ok(w),
                _ => Err(format!(
                    "error: --weights value {} (`{entry}`) must be a positive number",
                    k + 1
                )),
            }
        })
        .collect::<Result<Vec<_>, _>>()?;
    if weights.len() == model.dof() {
        Ok(weights)
    } else {
        Err(format!(
            "error: --weights gives {} value(s) but {} has {} joints; give the diagonal of W, one per joint",
            weights.len(),
            model.name,
            model.dof()
        ))
    }
}

/// `--lock` or `--lock-range`; by default the failed joint's limits, or [−π, π] when free.
fn parse_lock(model: &Model, failed: usize, request: &PlanRequest) -> Result<LockChoice, String> {
    if let Some(text) = &request.lock {
        return match *angles("--lock", text)?.as_slice() {
            [value] => Ok(LockChoice::Value(value)),
            _ => Err(format!("error: --lock `{text}` must be one angle")),
        };
    }
    if let Some(text) = &request.lock_range {
        return match *angles("--lock-range", text)?.as_slice() {
            [lower, upper] if lower < upper => Ok(LockChoice::Within { lower, upper }),
            [_, _] => Err(format!(
                "error: --lock-range `{text}`: the lower end must be below the upper (use --lock for one value)"
            )),
            _ => Err(format!(
                "error: --lock-range `{text}` must be two angles, LO,HI"
            )),
        };
    }
    Ok(match model.links.get(failed - 1).map(|link| link.limits) {
        Some(Limits::Range { lower, upper }) => LockChoice::Within {
            lower: lower.radians(),
            upper: upper.radians(),
        },
        _ => LockChoice::Within {
            lower: -std::f64::consts::PI,
            upper: std::f64::consts::PI,
        },
    })
}

/// The planning, once the joint count is a const generic.
struct PlanJob<'a> {
    model: &'a Model,
    failed: usize,
    start: &'a [f64],
    target: [f64; 3],
    weights: &'a [f64],
    lock: LockChoice,
}

impl WithDof for PlanJob<'_> {
    type Output = Result<PlanOutcome, String>;

    fn run<const N: usize>(self) -> Result<PlanOutcome, String> {
        let arm = reference::<N>(self.model).ok_or_else(|| too_many(self.model))?;
        let joint = Joint::<N>::new(self.failed).ok_or_else(|| too_many(self.model))?;
        let start = Config::<N>::from_row_slice(self.start);
        let weight = Weight::<N>::from_diagonal(&SVector::<f64, N>::from_row_slice(self.weights));
        let plan = plan_switching(
            &arm,
            joint,
            &start,
            Vector3::from(self.target),
            &weight,
            self.lock,
            &PlanOptions::default(),
        )
        .map_err(|why| format!("error: {why}"))?;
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
