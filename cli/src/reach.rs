//! `swingarm reach`: after joint I fails, can the hand still reach a target — locked
//! (at which lock values, or whatever the value), free-swinging, by switching the brake —
//! with a switching plan to it (Fig. 5's planner), or the nearest point it can reach.

use std::fmt::Write as _;
use std::path::PathBuf;

use serde::Serialize;
use swingarm::workspace::spatial::{ReachOptions, Reachability, reach};
use swingarm::{Config, Joint};
use swingarm_bridge::{WithDof, batch_reference, with_dof};
use swingarm_codegen::model::{Limits, Model};

use crate::args::{self, Angles, DescriptionArgs, LockRange, Point};
use crate::error::{CliError, joint_of, per_joint};
use crate::eval::numbers;
use crate::files::Inputs;
use crate::plan::{PlanArgs, PlanReport, plan, plan_where_failed};
use crate::{json_or_text, load};

/// `swingarm reach`'s arguments.
#[derive(Clone, Debug, clap::Args)]
pub struct ReachArgs {
    /// The robot description (D-H TOML, TOML pointer, URDF or MJCF `.xml`).
    pub file: PathBuf,
    /// How the description's chain is chosen and read.
    #[command(flatten)]
    pub chain: DescriptionArgs,
    /// The failed joint, numbered from 1.
    #[arg(long, allow_hyphen_values = true, value_name = "I")]
    pub failed: usize,
    /// The hand target x,y or x,y,z in frame 0, metres (z defaults to 0; each within
    /// ±1000 m).
    #[arg(long, allow_hyphen_values = true, value_name = "X,Y[,Z]", value_parser = args::point)]
    pub target: Point,
    /// The configuration when the joint failed, where the switching plan starts
    /// (angle syntax, within ±4π; default: every joint at 0, or mid-range when 0 is within
    /// 0.3 rad of a limit, the
    /// failed one at the middle of the segment of K_i nearest 0).
    #[arg(long, allow_hyphen_values = true, value_name = "Q1,Q2,…", value_parser = args::angles)]
    pub start: Option<Angles>,
    /// Print JSON instead of a report.
    #[arg(long)]
    pub json: bool,
}

/// What `reach` found; serialised, the `--json` output.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ReachReport {
    /// The arm's name.
    pub robot: String,
    /// The failed joint, from 1.
    pub failed: usize,
    /// The target (m).
    pub target: [f64; 3],
    /// Whether any mode reaches it.
    pub reachable: bool,
    /// The modes that reach it: `locking` (locked wherever it failed), `locked` (at some
    /// lock values), `free-swinging`, `switching`.
    pub modes: Vec<&'static str>,
    /// Locked where it failed.
    pub locked: LockedReport,
    /// A free-swinging configuration reaching it (θ̂_i = 0), or null.
    pub free_swinging: Option<Vec<f64>>,
    /// Switching the brake.
    pub switching: SwitchingReport,
    /// When unreachable, the nearest point switching reaches; else null.
    pub nearest: Option<NearestReport>,
}

/// Locked at a value.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct LockedReport {
    /// The lock values scanned, `[lower, upper]` (rad).
    pub lock_range: [f64; 2],
    /// The step between them (rad).
    pub lock_step: f64,
    /// Whether every scanned value reaches the target.
    pub every_lock_value: bool,
    /// The runs of scanned values that reach it, each with a configuration.
    pub runs: Vec<RunReport>,
    /// Locked where it failed: the start's value.
    pub where_failed: WhereFailedReport,
}

/// Locked at the value where the joint failed (the start's), without switching.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct WhereFailedReport {
    /// The value (rad).
    pub value: f64,
    /// Whether it lies within a run of scanned lock values that reach the target.
    pub reaches: bool,
    /// When it does, one locked step from the start to the target (as `swingarm plan
    /// --json` prints a plan), or null.
    pub plan: Option<PlanReport>,
    /// Why there is no such plan although the value reaches the target, or null.
    pub plan_error: Option<String>,
}

/// A run of lock values that reach the target.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct RunReport {
    /// Its lowest value (rad).
    pub lower: f64,
    /// Its highest value (rad).
    pub upper: f64,
    /// A configuration reaching the target locked near the run's middle (rad).
    pub witness: Vec<f64>,
}

/// Switching the brake (Sec. 4, Fig. 5).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct SwitchingReport {
    /// The segments of K_i (rad).
    pub k_segments: Vec<[f64; 2]>,
    /// A configuration reaching the target with the joint locked in K_i, or null.
    pub witness: Option<Vec<f64>>,
    /// More such configurations, the farthest from the limits first: the plan's other
    /// starts.
    pub interior: Vec<Vec<f64>>,
    /// The plan from the start, as `swingarm plan --json` prints it, or null.
    pub plan: Option<PlanReport>,
    /// The configuration the plan starts from (rad), or null.
    pub plan_start: Option<Vec<f64>>,
    /// Why there is no plan although switching reaches the target, or null.
    pub plan_error: Option<String>,
}

/// The nearest point reached.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct NearestReport {
    /// The point (m).
    pub point: [f64; 3],
    /// Its distance from the target (m).
    pub distance: f64,
    /// A configuration reaching it, the joint locked in K_i (rad).
    pub witness: Vec<f64>,
}

/// Runs `reach`: the text or JSON to print.
pub fn run(args: &ReachArgs) -> Result<String, CliError> {
    let mut inputs = Inputs::new();
    let model = load(&args.file, &args.chain, &mut inputs)?;
    let report = compute(&model, args)?;
    json_or_text(args.json, &report, render_text)
}

/// Every joint at 0, or at the middle of its limits when 0 is not well inside them
/// (a planner starting on a limit would leave it).
fn home(model: &Model) -> Vec<f64> {
    model
        .links
        .iter()
        .map(|link| match link.limits {
            Limits::Range { lower, upper } => {
                let (lower, upper) = (lower.radians(), upper.radians());
                let inside = lower + HOME_MARGIN < 0.0 && 0.0 < upper - HOME_MARGIN;
                if inside { 0.0 } else { 0.5 * (lower + upper) }
            }
            Limits::Free => 0.0,
        })
        .collect()
}

/// How far inside its limits a joint's 0 must be to start there (rad).
const HOME_MARGIN: f64 = 0.3;

/// What `args` asks about `model`.
pub fn compute(model: &Model, args: &ReachArgs) -> Result<ReachReport, CliError> {
    let failed = joint_of(model, "--failed", args.failed)?;
    let given = match &args.start {
        Some(start) => Some(per_joint(model, "--start", "joint value(s)", &start.0)?.to_vec()),
        None => None,
    };
    let job = ReachJob {
        model,
        failed,
        target: args.target.0,
    };
    let mut report =
        with_dof(model.dof(), job).unwrap_or_else(|| Err(CliError::too_many(model)))?;
    let start = given.unwrap_or_else(|| start_in_k(model, &report));
    report.locked.where_failed = where_failed(model, args, &report, &start);
    if let Some(lock) = plan_range(&report) {
        // The given start; by default home with the failed joint in K_i, then the
        // switching witnesses well inside the limits, then the first one (the planner
        // takes the arm away from a witness and back).
        let starts: Vec<Vec<f64>> = match &args.start {
            Some(_) => vec![start],
            None => std::iter::once(start)
                .chain(report.switching.interior.iter().cloned())
                .chain(report.switching.witness.clone())
                .collect(),
        };
        let mut first_error = None;
        for start in &starts {
            match plan(model, &plan_request(args, failed, start, Some(lock))) {
                Ok(outcome) => {
                    report.switching.plan = Some(outcome.report);
                    report.switching.plan_start = Some(start.clone());
                    first_error = None;
                    break;
                }
                Err(error) => {
                    first_error.get_or_insert(error.to_string());
                }
            }
        }
        report.switching.plan_error = first_error.map(|error| match starts.len() {
            1 => error,
            n => format!(
                "no plan within the limits from any of {n} starts (home, then switching witnesses); from home: {error}"
            ),
        });
    }
    Ok(report)
}

/// What `plan` is asked for a plan from `start`, the lock value chosen in `lock`.
fn plan_request(
    args: &ReachArgs,
    failed: usize,
    start: &[f64],
    lock: Option<LockRange>,
) -> PlanArgs {
    PlanArgs {
        file: args.file.clone(),
        chain: args.chain.clone(),
        failed,
        start: Angles(start.to_vec()),
        target: args.target,
        weights: None,
        lock: None,
        lock_range: lock,
        json: true,
        svg: None,
    }
}

/// Locked where it failed, at `start`'s value of the failed joint: whether that value
/// lies in a run of lock values reaching the target (a joint that turns without end
/// taken within one turn of the scan), and then one locked step to it from `start`.
fn where_failed(
    model: &Model,
    args: &ReachArgs,
    report: &ReachReport,
    start: &[f64],
) -> WhereFailedReport {
    let value = start.get(report.failed - 1).copied().unwrap_or(0.0);
    let [lower, upper] = report.locked.lock_range;
    let scanned = if upper - lower >= std::f64::consts::TAU - 1e-9 {
        lower + (value - lower).rem_euclid(std::f64::consts::TAU)
    } else {
        value
    };
    let reaches = report
        .locked
        .runs
        .iter()
        .any(|r| r.lower <= scanned && scanned <= r.upper);
    let mut found = WhereFailedReport {
        value,
        reaches,
        plan: None,
        plan_error: None,
    };
    if reaches {
        match plan_where_failed(model, &plan_request(args, report.failed, start, None)) {
            Ok(outcome) => found.plan = Some(outcome.report),
            Err(error) => found.plan_error = Some(error.to_string()),
        }
    }
    found
}

/// The default start: every joint at home ([`home`]), the failed one at the
/// middle of the segment of K_i nearest 0. A joint that fails outside K_i cannot have its
/// swing angle zeroed, so its brake cannot be released and there is no switching.
fn start_in_k(model: &Model, report: &ReachReport) -> Vec<f64> {
    let mut start = home(model);
    let middles = report
        .switching
        .k_segments
        .iter()
        .map(|s| 0.5 * (s[0] + s[1]));
    if let (Some(q), Some(middle)) = (
        start.get_mut(report.failed - 1),
        middles.min_by(|a, b| a.abs().total_cmp(&b.abs())),
    ) {
        *q = middle;
    }
    start
}

/// Where the planner chooses the lock value: the run of lock values reaching the target
/// that holds the switching witness's value, within its segment of K_i.
fn plan_range(report: &ReachReport) -> Option<LockRange> {
    let value = *report.switching.witness.as_ref()?.get(report.failed - 1)?;
    let [low, high] = *report
        .switching
        .k_segments
        .iter()
        .find(|s| s[0] <= value && value <= s[1])?;
    let run = report.locked.runs.iter().find(|r| {
        r.lower <= value + report.locked.lock_step && value - report.locked.lock_step <= r.upper
    });
    let (lower, upper) = match run {
        Some(r) => (r.lower.max(low), r.upper.min(high)),
        None => (low, high),
    };
    (lower < upper).then_some(LockRange { lower, upper })
}

/// The search, once the joint count is a const generic.
struct ReachJob<'a> {
    model: &'a Model,
    failed: usize,
    target: [f64; 3],
}

impl WithDof for ReachJob<'_> {
    type Output = Result<ReachReport, CliError>;

    fn run<const N: usize>(self) -> Self::Output {
        let too_many = || CliError::too_many(self.model);
        let arm = batch_reference::<N>(self.model).ok_or_else(too_many)?;
        let joint = Joint::<N>::new(self.failed).ok_or_else(too_many)?;
        let options = ReachOptions {
            starts: 32,
            locks: 181,
            ..ReachOptions::default()
        };
        let found =
            reach(&arm, joint, self.target, &options).map_err(|source| CliError::Workspace {
                robot: self.model.name.clone(),
                source,
            })?;
        Ok(report(&self.model.name, &found))
    }
}

fn listed<const N: usize>(q: &Config<N>) -> Vec<f64> {
    q.iter().copied().collect()
}

/// The report of `found`, before the plan.
fn report<const N: usize>(robot: &str, found: &Reachability<N>) -> ReachReport {
    let mut modes = Vec::new();
    if found.every_lock {
        modes.push("locking");
    }
    if !found.locked.is_empty() {
        modes.push("locked");
    }
    if found.free_swinging.is_some() {
        modes.push("free-swinging");
    }
    if found.switching.is_some() {
        modes.push("switching");
    }
    ReachReport {
        robot: robot.to_owned(),
        failed: found.joint.number(),
        target: found.target,
        reachable: found.reachable(),
        modes,
        locked: LockedReport {
            lock_range: [found.lock_range.0, found.lock_range.1],
            lock_step: found.lock_step,
            every_lock_value: found.every_lock,
            runs: found
                .locked
                .iter()
                .map(|r| RunReport {
                    lower: r.lower,
                    upper: r.upper,
                    witness: listed(&r.witness),
                })
                .collect(),
            where_failed: WhereFailedReport {
                value: 0.0,
                reaches: false,
                plan: None,
                plan_error: None,
            },
        },
        free_swinging: found.free_swinging.as_ref().map(listed),
        switching: SwitchingReport {
            k_segments: found.segments.iter().map(|&(a, b)| [a, b]).collect(),
            witness: found.switching.as_ref().map(listed),
            interior: found.interior.iter().map(listed).collect(),
            plan: None,
            plan_start: None,
            plan_error: None,
        },
        nearest: found.nearest.as_ref().map(|(point, q)| {
            let d: f64 = point
                .iter()
                .zip(&found.target)
                .map(|(a, b)| (a - b) * (a - b))
                .sum();
            NearestReport {
                point: *point,
                distance: d.sqrt(),
                witness: listed(q),
            }
        }),
    }
}

/// The report as a person reads it.
pub fn render_text(report: &ReachReport) -> String {
    let mut out = String::new();
    let i = report.failed;
    let _ = writeln!(
        out,
        "{}: joint {i} failed; target [{}] m",
        report.robot,
        numbers(&report.target)
    );
    if !report.reachable {
        let _ = writeln!(
            out,
            "unreachable in every mode (locked, free-swinging, switching)"
        );
        if let Some(n) = &report.nearest {
            let _ = writeln!(
                out,
                "nearest reachable point: [{}] m, {:.4} m away, at q = [{}]",
                numbers(&n.point),
                n.distance,
                numbers(&n.witness)
            );
        }
        return out;
    }
    let _ = writeln!(out, "reachable: {}", report.modes.join(", "));
    let locked = &report.locked;
    let runs: Vec<String> = locked
        .runs
        .iter()
        .map(|r| format!("[{:.4}, {:.4}]", r.lower, r.upper))
        .collect();
    let _ = writeln!(
        out,
        "locked:        {} (lock values of [{:.4}, {:.4}] every {:.4} rad{})",
        if runs.is_empty() {
            "at no lock value".to_owned()
        } else {
            format!("q{i} in {}", runs.join(" ∪ "))
        },
        locked.lock_range[0],
        locked.lock_range[1],
        locked.lock_step,
        if locked.every_lock_value {
            ": all of them"
        } else {
            ""
        }
    );
    let here = &locked.where_failed;
    let _ = writeln!(
        out,
        "where failed:  {}",
        match (&here.plan, &here.plan_error) {
            (Some(plan), _) => format!(
                "reachable locked where it failed (q{i} = {:.6}): {} step, no switching; hand error {:.3e} m",
                here.value,
                plan.steps.len(),
                plan.hand_error
            ),
            (None, Some(why)) => format!(
                "q{i} = {:.6} reaches it locked, but no locked plan: {why}",
                here.value
            ),
            (None, None) => format!(
                "not reachable locked at q{i} = {:.6}: switching needed",
                here.value
            ),
        }
    );
    let _ = writeln!(
        out,
        "free-swinging: {}",
        match &report.free_swinging {
            Some(q) => format!("at q = [{}]", numbers(q)),
            None => "no".to_owned(),
        }
    );
    let segments: Vec<String> = report
        .switching
        .k_segments
        .iter()
        .map(|s| format!("[{:.4}, {:.4}]", s[0], s[1]))
        .collect();
    let k = if segments.is_empty() {
        "empty".to_owned()
    } else {
        segments.join(" ∪ ")
    };
    let _ = writeln!(
        out,
        "switching:     {} (K_{i} = {k})",
        match &report.switching.witness {
            Some(q) => format!("at q = [{}]", numbers(q)),
            None => "no".to_owned(),
        }
    );
    if let Some(plan) = &report.switching.plan {
        let _ = writeln!(
            out,
            "plan:          {} steps from q = [{}], locking q{i} at {:.6}; hand error {:.3e} m\n               (`swingarm plan` prints it whole)",
            plan.steps.len(),
            numbers(report.switching.plan_start.as_deref().unwrap_or_default()),
            plan.lock_value,
            plan.hand_error
        );
    }
    if let Some(why) = &report.switching.plan_error {
        let _ = writeln!(out, "plan:          none from the start: {why}");
    }
    out
}
