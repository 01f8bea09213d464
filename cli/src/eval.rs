//! `swingarm eval`: every joint's swing angle, gradient and Hessian, and the hand pose, at
//! one configuration, from the numeric reference.

use std::fmt::Write as _;
use std::path::PathBuf;

use serde::Serialize;
use swingarm::{Config, Joint, Kinematics, SwingAngles};
use swingarm_bridge::{WithDof, reference, with_dof};
use swingarm_codegen::model::Model;

use crate::args::DescriptionArgs;
use crate::args::{self, Angles};
use crate::error::{CliError, per_joint};
use crate::files::Inputs;
use crate::{json_or_text, load};

/// What `eval` computed; serialised, it is the `--json` output scripts depend on.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct EvalReport {
    /// The arm's name.
    pub robot: String,
    /// Its number of joints.
    pub dof: usize,
    /// The configuration evaluated (rad).
    pub q: Vec<f64>,
    /// One entry per joint, base to hand.
    pub joints: Vec<JointReport>,
    /// The hand pose.
    pub hand: HandReport,
}

/// One joint's swing angle and its derivatives.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct JointReport {
    /// The joint's number, from 1.
    pub joint: usize,
    /// `θ̂_i` (Eq. 6; 0 by Eq. 7; π when inverted).
    pub swing_angle: f64,
    /// Whether Eq. 7 applies (`s*_{i−1}` or `g` parallel to the axis), here or, for a
    /// joint degenerate to within the description's precision, everywhere.
    pub degenerate: bool,
    /// The joint's conditioning `max_q |u_i| / (|s*_{i−1}| |g|)` (0 when `u ≡ 0`), which
    /// decides whether it is degenerate to within the description's precision.
    pub conditioning: f64,
    /// Why the joint is degenerate at every configuration (exactly, or to within the
    /// description's precision), as `ranges` and `formulas` say it; `None` otherwise.
    pub degeneracy: Option<String>,
    /// `∇θ̂_i` (Eq. 8), `None` exactly when undefined.
    pub gradient: Option<Vec<f64>>,
    /// `H(θ̂_i)` row by row, `None` exactly when undefined.
    pub hessian: Option<Vec<Vec<f64>>>,
}

/// The hand's position and orientation in the base frame.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct HandReport {
    /// Origin of the last frame (m).
    pub position: [f64; 3],
    /// Rotation matrix, row by row; column `k` is axis `k` of the last frame.
    pub rotation: [[f64; 3]; 3],
}

/// `swingarm eval`'s arguments.
#[derive(Clone, Debug, clap::Args)]
pub struct EvalArgs {
    /// The robot description (D-H TOML, TOML pointer, URDF or MJCF `.xml`).
    pub file: PathBuf,
    /// How the description's chain is chosen and read.
    #[command(flatten)]
    pub chain: DescriptionArgs,
    /// Joint values q1,q2,… in radians, each within ±4π; exact forms such as 3pi/4 or
    /// 90deg work too.
    #[arg(long, allow_hyphen_values = true, value_name = "Q1,Q2,…", value_parser = args::angles)]
    pub q: Angles,
    /// Print JSON instead of a table.
    #[arg(long)]
    pub json: bool,
}

/// Runs `eval`: the text or JSON to print.
pub fn run(args: &EvalArgs) -> Result<String, CliError> {
    let model = load(&args.file, &args.chain, &mut Inputs::new())?;
    let report = evaluate(&model, &args.q.0)?;
    json_or_text(args.json, &report, render_text)
}

/// Evaluates `model` at `q` with the numeric reference.
pub fn evaluate(model: &Model, q: &[f64]) -> Result<EvalReport, CliError> {
    let q = per_joint(model, "--q", "joint value(s)", q)?;
    with_dof(model.dof(), Evaluate { model, q })
        .flatten()
        .ok_or_else(|| CliError::too_many(model))
}

/// The evaluation, once the joint count is a const generic.
struct Evaluate<'a> {
    model: &'a Model,
    q: &'a [f64],
}

impl WithDof for Evaluate<'_> {
    type Output = Option<EvalReport>;

    fn run<const N: usize>(self) -> Option<EvalReport> {
        let arm = reference::<N>(self.model)?;
        let q = Config::<N>::from_row_slice(self.q);
        let facts = swingarm_codegen::trig::facts(self.model);
        let joints = arm
            .swing_hessians(&q)
            .iter()
            .zip(Joint::<N>::all())
            .zip(&facts)
            .map(|((swing, joint), facts)| {
                let report = JointReport {
                    joint: joint.number(),
                    swing_angle: swing.angle(),
                    degenerate: swing.is_axis_aligned(),
                    conditioning: facts.conditioning,
                    degeneracy: facts.degeneracy(),
                    gradient: swing.gradient().map(|g| g.iter().copied().collect()),
                    hessian: swing.hessian().map(|h| {
                        h.row_iter()
                            .map(|row| row.iter().copied().collect())
                            .collect()
                    }),
                };
                if facts.within_precision.is_none() {
                    return report;
                }
                // What the reference computes here is the rounding's noise: the joint is
                // degenerate as the compiler classifies it, and its code says so too.
                JointReport {
                    swing_angle: 0.0,
                    degenerate: true,
                    gradient: None,
                    hessian: None,
                    ..report
                }
            })
            .collect();
        let pose = arm.hand_pose(&q);
        Some(EvalReport {
            robot: self.model.name.clone(),
            dof: N,
            q: self.q.to_vec(),
            joints,
            hand: HandReport {
                position: pose.position.into(),
                rotation: core::array::from_fn(|r| core::array::from_fn(|c| pose.rotation[(r, c)])),
            },
        })
    }
}

/// The report as a person reads it: a table of swing angles and gradients, then the
/// Hessians, then the hand pose.
pub fn render_text(report: &EvalReport) -> String {
    let mut out = String::new();
    let q = numbers(&report.q);
    let _ = writeln!(
        out,
        "{} ({} joints) at q = [{q}]\n",
        report.robot, report.dof
    );
    let _ = writeln!(out, "joint  swing angle  state         gradient");
    for joint in &report.joints {
        let state = match (&joint.gradient, joint.degenerate) {
            (Some(_), _) => "regular",
            (None, true) if joint.degeneracy.is_some() && joint.conditioning > 0.0 => "degenerate*",
            (None, true) => "axis-aligned",
            (None, false) => "inverted",
        };
        let gradient = joint
            .gradient
            .as_deref()
            .map_or_else(|| "undefined".to_owned(), |g| format!("[{}]", numbers(g)));
        let _ = writeln!(
            out,
            "{:>5}  {:>11.6}  {state:<12}  {gradient}",
            joint.joint, joint.swing_angle
        );
    }
    for joint in &report.joints {
        if joint.conditioning > 0.0
            && let Some(why) = &joint.degeneracy
        {
            let _ = writeln!(out, "  * joint {}: degenerate {why}", joint.joint);
        }
    }
    for joint in &report.joints {
        if let Some(hessian) = &joint.hessian {
            let _ = writeln!(out, "\nHessian of joint {}'s swing angle:", joint.joint);
            for row in hessian {
                let _ = writeln!(out, "  [{}]", numbers(row));
            }
        }
    }
    let _ = writeln!(out, "\nhand position: [{}]", numbers(&report.hand.position));
    let _ = writeln!(out, "hand rotation:");
    for row in &report.hand.rotation {
        let _ = writeln!(out, "  [{}]", numbers(row));
    }
    out
}

/// Numbers to six decimals, comma-separated, with `-0.000000` shown as `0.000000`.
pub(crate) fn numbers(values: &[f64]) -> String {
    values
        .iter()
        .map(|&v| {
            let text = format!("{v:>9.6}");
            if text.trim() == "-0.000000" {
                format!("{:>9.6}", 0.0)
            } else {
                text
            }
        })
        .collect::<Vec<_>>()
        .join(", ")
}
