//! `swingarm eval`: every joint's swing angle, gradient and Hessian, and the hand pose, at
//! one configuration, from the numeric reference.

use std::fmt::Write as _;

use serde::Serialize;
use swingarm::{Config, Joint, Kinematics, SwingAngles};
use swingarm_codegen::angle::Angle;
use swingarm_codegen::model::Model;

use swingarm_bridge::{MAX_DOF, WithDof, reference, with_dof};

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
    /// Whether Eq. 7 applies (`s*_{i−1}` or `g` parallel to the axis).
    pub degenerate: bool,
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

/// Why `eval` could not run.
#[derive(Clone, Debug, PartialEq)]
pub enum EvalError {
    /// `--q` gave a different number of values than the arm has joints.
    WrongCount {
        /// The arm's name.
        robot: String,
        /// Its number of joints.
        dof: usize,
        /// The number of values given.
        given: usize,
    },
    /// The arm has more joints than the command line instantiates.
    TooManyJoints(usize),
}

impl std::fmt::Display for EvalError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            EvalError::WrongCount { robot, dof, given } => {
                write!(
                    f,
                    "--q gives {given} joint value(s) but {robot} has {dof} joints; give one value per joint, q1 to q{dof}"
                )
            }
            EvalError::TooManyJoints(dof) => {
                write!(
                    f,
                    "the arm has {dof} joints; the command line evaluates arms of 1 to {MAX_DOF} joints"
                )
            }
        }
    }
}

impl std::error::Error for EvalError {}

/// Parses `--q`: comma-separated joint values in radians, each a number or an exact angle
/// (`3pi/4`, `-pi/2`, `90deg`).
pub fn parse_q(text: &str) -> Result<Vec<f64>, String> {
    parse_angles("--q", text)
}

/// Parses comma-separated angles given to `argument` (`eval`'s `--q` syntax); messages
/// name the argument and the 1-based position of the bad value.
pub fn parse_angles(argument: &str, text: &str) -> Result<Vec<f64>, String> {
    text.split(',')
        .enumerate()
        .map(|(k, entry)| {
            let entry = entry.trim();
            let angle = Angle::parse(entry)
                .map_err(|why| format!("{argument} value {} (`{entry}`): {why}", k + 1))?;
            let radians = angle.radians();
            if radians.is_finite() {
                Ok(radians)
            } else {
                Err(format!(
                    "{argument} value {} (`{entry}`) is not a finite angle",
                    k + 1
                ))
            }
        })
        .collect()
}

/// Evaluates `model` at `q` with the numeric reference.
pub fn evaluate(model: &Model, q: &[f64]) -> Result<EvalReport, EvalError> {
    if q.len() != model.dof() {
        return Err(EvalError::WrongCount {
            robot: model.name.clone(),
            dof: model.dof(),
            given: q.len(),
        });
    }
    with_dof(model.dof(), Evaluate { model, q })
        .flatten()
        .ok_or(EvalError::TooManyJoints(model.dof()))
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
        let joints = arm
            .swing_hessians(&q)
            .iter()
            .zip(Joint::<N>::all())
            .map(|(swing, joint)| JointReport {
                joint: joint.number(),
                swing_angle: swing.angle(),
                degenerate: swing.is_axis_aligned(),
                gradient: swing.gradient().map(|g| g.iter().copied().collect()),
                hessian: swing.hessian().map(|h| {
                    h.row_iter()
                        .map(|row| row.iter().copied().collect())
                        .collect()
                }),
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
