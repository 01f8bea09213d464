//! `swingarm table` and `swingarm lookup`: the tabulated post-failure configurations of
//! Sec. 5.2 (`swingarm::table`), built from the ranges on the numeric reference and
//! written to a file, and looked up for one joint and value; coverage, text, JSON.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use serde::Serialize;
use swingarm::ranges::{RangeOptions, joint_ranges};
use swingarm::table::{JointTable, Table, TableError};
use swingarm::{Arm, Joint, Reference, SwingAngles};
use swingarm_codegen::angle::Angle;
use swingarm_codegen::model::Model;

use crate::bridge::{WithDof, reference, with_dof};
use crate::plan::{numbers, too_many};

/// How much of each `K_i` the table covers, in 1° bins.
#[derive(Clone, Debug, PartialEq)]
pub struct Coverage {
    /// The robot name the table records.
    pub robot: String,
    /// One entry per joint, base to hand.
    pub joints: Vec<JointCoverage>,
}

/// One joint's coverage.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct JointCoverage {
    /// The joint's number, from 1.
    pub joint: usize,
    /// Bins with a tabulated configuration.
    pub filled: usize,
    /// Bins meeting `K_i`.
    pub bins: usize,
}

/// Builds the table of `model` (its ranges with the default options, then
/// `Table::build`) recording `robot_name` (default: the description's name), writes it to
/// `output` and returns its coverage.
pub fn table(model: &Model, output: &Path, robot_name: Option<&str>) -> Result<Coverage, String> {
    let robot = match robot_name {
        None => model.name.clone(),
        Some(name) if !name.is_empty() && !name.contains(char::is_whitespace) => name.to_owned(),
        Some(name) => {
            return Err(format!(
                "error: --robot-name `{name}` must be one word, without spaces, as the table file records it"
            ));
        }
    };
    let (text, coverage) =
        with_dof(model.dof(), BuildJob { model, robot }).unwrap_or_else(|| Err(too_many(model)))?;
    std::fs::write(output, text)
        .map_err(|why| format!("error: cannot write {}: {why}", output.display()))?;
    Ok(coverage)
}

/// The building, once the joint count is a const generic.
struct BuildJob<'a> {
    model: &'a Model,
    robot: String,
}

impl WithDof for BuildJob<'_> {
    type Output = Result<(String, Coverage), String>;

    fn run<const N: usize>(self) -> Self::Output {
        let arm = reference::<N>(self.model).ok_or_else(|| too_many(self.model))?;
        let fail = |why: &dyn std::fmt::Display| format!("error: {}: {why}", self.model.name);
        let ranges = joint_ranges(&arm, &RangeOptions::default()).map_err(|why| fail(&why))?;
        let table = Table::build(&arm, &self.robot, &ranges).map_err(|why| fail(&why))?;
        let joints = table
            .joints
            .iter()
            .map(|t| JointCoverage {
                joint: t.joint.number(),
                filled: t.entries.len(),
                bins: t.bins,
            })
            .collect();
        Ok((
            table.to_text(),
            Coverage {
                robot: self.robot,
                joints,
            },
        ))
    }
}

/// The coverage as a person reads it: bins filled of bins in `K_i`, per joint and total.
pub fn render_coverage(coverage: &Coverage) -> String {
    let mut out = String::new();
    let _ = writeln!(
        out,
        "{}: post-failure configurations (Sec. 5.2), one per 1° bin of each K_i\n",
        coverage.robot
    );
    let _ = writeln!(out, "joint  filled   bins  coverage");
    let row = |out: &mut String, label: &str, filled: usize, bins: usize| {
        let share = if bins == 0 {
            "- (K_i is empty)".to_owned()
        } else {
            format!("{:.1} %", 100.0 * filled as f64 / bins as f64)
        };
        let _ = writeln!(out, "{label:>5}  {filled:>6}  {bins:>5}  {share:>8}");
    };
    for joint in &coverage.joints {
        row(&mut out, &joint.joint.to_string(), joint.filled, joint.bins);
    }
    let (filled, bins) = coverage
        .joints
        .iter()
        .fold((0, 0), |(f, b), j| (f + j.filled, b + j.bins));
    row(&mut out, "total", filled, bins);
    out
}

/// What the user asked `lookup` for, as written on the command line.
#[derive(Clone, Debug, PartialEq)]
pub struct LookupRequest {
    /// `TABLE`: the table file.
    pub table: PathBuf,
    /// `--description`: the description file the table should belong to.
    pub description: PathBuf,
    /// `--joint`: the joint, from 1.
    pub joint: usize,
    /// `--value`: the joint value, angle syntax.
    pub value: String,
}

/// The tabulated configuration; serialised, it is the `--json` output. Fields marked
/// "not in the JSON" serve the text report only.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct LookupReport {
    /// The joint, from 1.
    pub joint: usize,
    /// The value asked for (rad).
    pub value: f64,
    /// The tabulated configuration (rad): `θ̂_joint = 0`, within limits, `q_joint` within
    /// half a degree of the bin nearest `value`.
    pub q: Vec<f64>,
    /// The robot the table names (not in the JSON).
    #[serde(skip)]
    pub robot: String,
    /// `θ̂_joint` at `q` on the description's reference, a check of the file (not in the
    /// JSON).
    #[serde(skip)]
    pub swing_angle: f64,
    /// Whether every joint of `q` is within its limits (not in the JSON).
    #[serde(skip)]
    pub within_limits: bool,
}

/// Looks up in `request.table` the configuration for `request.joint` nearest
/// `request.value`, refusing a table built for another description than `model`.
pub fn lookup(model: &Model, request: &LookupRequest) -> Result<LookupReport, String> {
    let dof = model.dof();
    if !(1..=dof).contains(&request.joint) {
        return Err(format!(
            "error: --joint {} is not a joint of {}: give a joint from 1 to {dof}",
            request.joint, model.name
        ));
    }
    let value = parse_value(&request.value)?;
    let text = std::fs::read_to_string(&request.table)
        .map_err(|why| format!("error: cannot read {}: {why}", request.table.display()))?;
    if let Some((robot, joints)) = header(&text).filter(|(_, joints)| *joints != dof) {
        return Err(format!(
            "error: {}: the table was built for {robot} with {joints} joints, not for {} ({dof} joints); {}",
            request.table.display(),
            model.name,
            rebuild(request)
        ));
    }
    let job = LookupJob {
        model,
        request,
        text: &text,
        value,
    };
    with_dof(dof, job).unwrap_or_else(|| Err(too_many(model)))
}

/// `--value`: one angle in the syntax of `eval --q`.
fn parse_value(text: &str) -> Result<f64, String> {
    let value = Angle::parse(text)
        .map_err(|why| format!("error: --value `{text}`: {why}"))?
        .radians();
    if value.is_finite() {
        Ok(value)
    } else {
        Err(format!("error: --value `{text}` is not a finite angle"))
    }
}

/// The robot name and joint count a table file's header states, if it states them as
/// `swingarm::table` writes them (lines 2 and 4); `Table::read` checks the rest.
fn header(text: &str) -> Option<(String, usize)> {
    let lines: Vec<Vec<&str>> = text
        .lines()
        .take(4)
        .map(|line| line.split_whitespace().collect())
        .collect();
    match lines.as_slice() {
        [_, robot, _, dof] => match (robot.as_slice(), dof.as_slice()) {
            (["robot", name], ["dof", count]) => Some(((*name).to_owned(), count.parse().ok()?)),
            _ => None,
        },
        _ => None,
    }
}

/// The advice for a table that belongs to another description.
fn rebuild(request: &LookupRequest) -> String {
    format!(
        "rebuild it with `swingarm table {} -o {}`",
        request.description.display(),
        request.table.display()
    )
}

/// The lookup, once the joint count is a const generic.
struct LookupJob<'a> {
    model: &'a Model,
    request: &'a LookupRequest,
    text: &'a str,
    value: f64,
}

impl WithDof for LookupJob<'_> {
    type Output = Result<LookupReport, String>;

    fn run<const N: usize>(self) -> Self::Output {
        let arm: Reference<N> = reference::<N>(self.model).ok_or_else(|| too_many(self.model))?;
        let joint = Joint::<N>::new(self.request.joint).ok_or_else(|| too_many(self.model))?;
        let path = self.request.table.display();
        let table = Table::<N>::read(self.text, &arm).map_err(|why| match why {
            TableError::File { line, problem } => format!("error: {path}:{line}: {problem}"),
            TableError::OtherDescription { .. } => format!(
                "error: {path}: {why} with `swingarm table {} -o {path}`",
                self.request.description.display()
            ),
            other => format!("error: {path}: {other}"),
        })?;
        let q = table
            .lookup(&arm, joint, self.value)
            .map_err(|why| match why {
                TableError::OtherDescription { .. } => {
                    format!(
                        "error: {path}: {why} with `swingarm table {} -o {path}`",
                        self.request.description.display()
                    )
                }
                _ => format!(
                    "error: --value {}: {why}; {}",
                    self.request.value,
                    tabulated(table.joints.iter().find(|t| t.joint == joint))
                ),
            })?;
        let within_limits = arm
            .chain()
            .limits()
            .iter()
            .zip(q.iter())
            .all(|(limits, &x)| limits.contains(x));
        Ok(LookupReport {
            joint: joint.number(),
            value: self.value,
            q: q.iter().copied().collect(),
            robot: table.robot.clone(),
            swing_angle: arm.swing_angle(joint, q).angle(),
            within_limits,
        })
    }
}

/// Which bins a joint's table fills, as runs of degrees.
fn tabulated<const N: usize>(table: Option<&JointTable<N>>) -> String {
    let Some(table) = table.filter(|t| !t.entries.is_empty()) else {
        return "the table has no configurations for this joint".to_owned();
    };
    let mut runs: Vec<(i32, i32)> = Vec::new();
    for &(bin, _) in &table.entries {
        match runs.last_mut() {
            Some((_, last)) if *last + 1 == bin => *last = bin,
            _ => runs.push((bin, bin)),
        }
    }
    let runs: Vec<String> = runs
        .iter()
        .map(|(a, b)| {
            format!(
                "{a}° to {b}° ({:.4} to {:.4} rad)",
                f64::from(*a).to_radians(),
                f64::from(*b).to_radians()
            )
        })
        .collect();
    format!(
        "joint {}'s bins are centred at {}",
        table.joint.number(),
        runs.join(", ")
    )
}

/// The lookup as a person reads it.
pub fn render_lookup(report: &LookupReport) -> String {
    let i = report.joint;
    let at = i
        .checked_sub(1)
        .and_then(|k| report.q.get(k))
        .copied()
        .unwrap_or(f64::NAN);
    let mut out = String::new();
    let _ = writeln!(
        out,
        "{}: joint {i} at {:.6} rad ({:.2}°), the tabulated configuration nearest it",
        report.robot,
        report.value,
        report.value.to_degrees()
    );
    let _ = writeln!(out, "q = [{}]", numbers(&report.q));
    let _ = writeln!(
        out,
        "q{i} = {at:.6} rad, {:.3}° from the value asked",
        (at - report.value).to_degrees().abs()
    );
    let limits = if report.within_limits {
        "every joint within its limits"
    } else {
        "some joint OUTSIDE its limits"
    };
    let _ = writeln!(out, "θ̂_{i} = {:.1e} rad, {limits}", report.swing_angle);
    out
}
