//! `swingarm table` and `swingarm lookup`: the tabulated post-failure configurations of
//! Sec. 5.2 (`swingarm::table`), built from the ranges on the batch reference and
//! written to a file, and looked up for one joint and value; coverage, text, JSON.

use std::fmt::Write as _;
use std::path::PathBuf;

use serde::Serialize;
use swingarm::ranges::{RangeOptions, joint_ranges};
use swingarm::table::{JointTable, Table, TableError};
use swingarm::{Arm, Joint, Reference, SwingAngles};
use swingarm_codegen::model::Model;

use swingarm_bridge::{WithDof, batch_reference, reference, with_dof};

use crate::args;
use crate::args::DescriptionArgs;
use crate::error::{CliError, joint_of};
use crate::files::{Inputs, Outputs};
use crate::plan::numbers;
use crate::{json_or_text, load, note};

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

/// `swingarm table`'s arguments.
#[derive(Clone, Debug, clap::Args)]
pub struct TableArgs {
    /// The robot description (D-H TOML, TOML pointer, URDF or MJCF `.xml`).
    pub file: PathBuf,
    /// How the description's chain is chosen and read.
    #[command(flatten)]
    pub chain: DescriptionArgs,
    /// Where to write the table.
    #[arg(short, long, value_name = "OUT")]
    pub output: PathBuf,
    /// The robot name the table records (default: the description's name): one word of
    /// at most 64 characters.
    #[arg(long, value_name = "NAME", value_parser = args::robot_name)]
    pub robot_name: Option<String>,
}

/// Runs `table`, writing `-o`: the coverage to print.
pub fn run_table(args: &TableArgs) -> Result<String, CliError> {
    let mut inputs = Inputs::new();
    let model = load(&args.file, &args.chain, &mut inputs)?;
    let output = Outputs::new(&inputs).file("-o", &args.output)?;
    let robot = args
        .robot_name
        .clone()
        .unwrap_or_else(|| model.name.clone());
    let (text, coverage) = build(&model, robot)?;
    output.write(text.as_bytes())?;
    note(format_args!("wrote {}", output.path().display()));
    Ok(render_coverage(&coverage))
}

/// The table of `model` (its ranges with the default options, then `Table::build`)
/// recording `robot`, as text, and its coverage.
pub fn build(model: &Model, robot: String) -> Result<(String, Coverage), CliError> {
    with_dof(model.dof(), BuildJob { model, robot })
        .unwrap_or_else(|| Err(CliError::too_many(model)))
}

/// The building, once the joint count is a const generic.
struct BuildJob<'a> {
    model: &'a Model,
    robot: String,
}

impl WithDof for BuildJob<'_> {
    type Output = Result<(String, Coverage), CliError>;

    fn run<const N: usize>(self) -> Self::Output {
        let arm = batch_reference::<N>(self.model).ok_or_else(|| CliError::too_many(self.model))?;
        let robot = || self.model.name.clone();
        let ranges =
            joint_ranges(&arm, &RangeOptions::default()).map_err(|source| CliError::Ranges {
                robot: robot(),
                source,
            })?;
        let table =
            Table::build(&arm, &self.robot, &ranges).map_err(|source| CliError::TableBuild {
                robot: robot(),
                source,
            })?;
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

/// `swingarm lookup`'s arguments.
#[derive(Clone, Debug, clap::Args)]
pub struct LookupArgs {
    /// The table file written by `swingarm table` (a regular file of at most 1 MiB).
    pub table: PathBuf,
    /// The robot description (D-H TOML, TOML pointer, URDF or MJCF `.xml`) the table was built from.
    #[arg(long, value_name = "FILE")]
    pub description: PathBuf,
    /// How the description's chain is chosen and read.
    #[command(flatten)]
    pub chain: DescriptionArgs,
    /// The failed joint, numbered from 1.
    #[arg(long, allow_hyphen_values = true, value_name = "I")]
    pub joint: usize,
    /// The joint value wanted; angle syntax as for eval (-2.1, -120deg, -2pi/3), within
    /// ±4π.
    #[arg(long, allow_hyphen_values = true, value_name = "X", value_parser = args::one_angle)]
    pub value: f64,
    /// Print JSON instead of a report.
    #[arg(long)]
    pub json: bool,
}

/// Runs `lookup`: the text or JSON to print.
pub fn run_lookup(args: &LookupArgs) -> Result<String, CliError> {
    let mut inputs = Inputs::new();
    let model = load(&args.description, &args.chain, &mut inputs)?;
    joint_of(&model, "--joint", args.joint)?;
    let text = inputs.read(&args.table)?;
    let report = lookup(&model, args, &text)?;
    json_or_text(args.json, &report, render_lookup)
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

/// Looks up in the table `text` (the file `args.table`) the configuration for
/// `args.joint` nearest `args.value`, refusing a table built for another description
/// than `model`.
pub fn lookup(model: &Model, args: &LookupArgs, text: &str) -> Result<LookupReport, CliError> {
    let dof = model.dof();
    if let Some((robot, joints)) = header(text).filter(|(_, joints)| *joints != dof) {
        return Err(CliError::TableForOtherArm {
            table: args.table.clone(),
            robot,
            joints,
            arm: model.name.clone(),
            dof,
            advice: rebuild(args),
        });
    }
    let job = LookupJob { model, args, text };
    with_dof(dof, job).unwrap_or_else(|| Err(CliError::too_many(model)))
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
fn rebuild(args: &LookupArgs) -> String {
    format!(
        "rebuild it with `swingarm table {} -o {}`",
        args.description.display(),
        args.table.display()
    )
}

/// The lookup, once the joint count is a const generic.
struct LookupJob<'a> {
    model: &'a Model,
    args: &'a LookupArgs,
    text: &'a str,
}

impl WithDof for LookupJob<'_> {
    type Output = Result<LookupReport, CliError>;

    fn run<const N: usize>(self) -> Self::Output {
        let too_many = || CliError::too_many(self.model);
        let arm: Reference<N> = reference::<N>(self.model).ok_or_else(too_many)?;
        let joint = Joint::<N>::new(self.args.joint).ok_or_else(too_many)?;
        let table_error = |source: TableError, advice: String| CliError::Table {
            table: self.args.table.clone(),
            source,
            advice,
        };
        let table = Table::<N>::read(self.text, &arm).map_err(|why| match why {
            TableError::OtherDescription { .. } => {
                let advice = format!(
                    " with `swingarm table {} -o {}`",
                    self.args.description.display(),
                    self.args.table.display()
                );
                table_error(why, advice)
            }
            other => table_error(other, String::new()),
        })?;
        let q = table
            .lookup(&arm, joint, self.args.value)
            .map_err(|why| match why {
                TableError::OtherDescription { .. } => {
                    let advice = format!(
                        " with `swingarm table {} -o {}`",
                        self.args.description.display(),
                        self.args.table.display()
                    );
                    table_error(why, advice)
                }
                _ => CliError::NotTabulated {
                    value: self.args.value,
                    source: why,
                    tabulated: tabulated(table.joints.iter().find(|t| t.joint == joint)),
                },
            })?;
        let within_limits = arm
            .chain()
            .limits()
            .iter()
            .zip(q.iter())
            .all(|(limits, &x)| limits.contains(x));
        Ok(LookupReport {
            joint: joint.number(),
            value: self.args.value,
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
