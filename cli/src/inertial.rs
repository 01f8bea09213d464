//! The analyses over run-time inertial parameters: `swingarm ranges FILE --param
//! NAME=START..END:STEP` (every joint's `K_i` at each value, text or JSON, and the plot of
//! `K_i` against the parameter) and `swingarm design FILE --joint I` (the smallest change
//! of a parameter that makes `K_i` non-empty or gives it a width).

use std::fmt::Write as _;
use std::path::PathBuf;

use serde::Serialize;
use swingarm::inertial::design::{Design, DesignOptions, Goal, design};
use swingarm::inertial::sweep::{InertialError, SweepPoint, sweep, values, width};
use swingarm::inertial::{Inertial, Inertials};
use swingarm::ranges::{JointRange, RangeOptions};
use swingarm::{Arm, Joint};
use swingarm_bridge::{WithDof, reference, with_dof};
use swingarm_codegen::model::Model;

use crate::args::DescriptionArgs;
use crate::error::{ArgumentError, CliError};
use crate::files::{Inputs, Outputs};
use crate::plots::{self, Aspect, Plot, Series};
use crate::{json_or_text, load};

/// A sweep as written on the command line: `NAME=START..END:STEP`.
#[derive(Clone, Debug, PartialEq)]
pub struct SweepArg {
    /// The parameter's name, read against the arm later.
    pub name: String,
    /// The values.
    pub values: Vec<f64>,
}

/// Reads `NAME=START..END:STEP` (clap's value parser for `--param`).
pub fn sweep_arg(text: &str) -> Result<SweepArg, String> {
    let (name, range) = text
        .split_once('=')
        .ok_or("write NAME=START..END:STEP, as payload_mass=0..5:0.5")?;
    let (span, step) = range
        .split_once(':')
        .ok_or("after `=`, write START..END:STEP, as 0..5:0.5")?;
    let (start, end) = span
        .split_once("..")
        .ok_or("write the range as START..END, as 0..5")?;
    let number = |what: &str, s: &str| {
        s.trim()
            .parse::<f64>()
            .map_err(|_| format!("the {what} `{s}` is not a number"))
    };
    let values = values(
        number("start", start)?,
        number("end", end)?,
        number("step", step)?,
    )
    .map_err(|error| error.to_string())?;
    Ok(SweepArg {
        name: name.trim().to_owned(),
        values,
    })
}

/// The parameter `name` of an `N`-joint arm, or the located argument error.
pub fn parameter<const N: usize>(
    argument: &'static str,
    name: &str,
) -> Result<Inertial<N>, CliError> {
    Inertial::<N>::parse(name).map_err(|error| {
        ArgumentError::Refused {
            argument,
            message: format!("`{name}` {error}"),
        }
        .into()
    })
}

/// One joint's `K_i` in a report: its segments, full or not.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct RangeEntry {
    /// The joint, from 1.
    pub joint: usize,
    /// Whether every value within the limits stays achievable.
    pub full_range: bool,
    /// The segments `[lower, upper]` (rad), ascending.
    pub postfailure: Vec<[f64; 2]>,
    /// Their total length (rad).
    pub width: f64,
}

impl RangeEntry {
    fn of<const N: usize>(range: &JointRange<N>) -> Self {
        RangeEntry {
            joint: range.joint.number(),
            full_range: range.full_range,
            postfailure: range.segments.iter().map(|s| [s.lower, s.upper]).collect(),
            width: width(range),
        }
    }

    /// `full`, `none` or the segments to four decimals.
    fn text(&self) -> String {
        if self.full_range {
            return "full".into();
        }
        if self.postfailure.is_empty() {
            return "none".into();
        }
        self.postfailure
            .iter()
            .map(|[l, u]| format!("[{l:.4}, {u:.4}]"))
            .collect::<Vec<_>>()
            .join(" ∪ ")
    }
}

/// `K_i` at one value of the parameter.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct SweepRow {
    /// The parameter's value.
    pub value: f64,
    /// Every joint's `K_i`.
    pub joints: Vec<RangeEntry>,
}

/// A sweep; serialised, the `--json` output.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct SweepReport {
    /// The arm.
    pub robot: String,
    /// The parameter's name.
    pub parameter: String,
    /// Its unit.
    pub unit: String,
    /// One row per value.
    pub values: Vec<SweepRow>,
}

/// Every joint's `K_i` of `model` at each value of `sweep`.
pub fn sweep_report(model: &Model, argument: &SweepArg) -> Result<SweepReport, CliError> {
    with_dof(model.dof(), SweepJob { model, argument })
        .unwrap_or_else(|| Err(CliError::too_many(model)))
}

struct SweepJob<'a> {
    model: &'a Model,
    argument: &'a SweepArg,
}

impl WithDof for SweepJob<'_> {
    type Output = Result<SweepReport, CliError>;

    fn run<const N: usize>(self) -> Self::Output {
        let arm = reference::<N>(self.model).ok_or_else(|| CliError::too_many(self.model))?;
        let parameter = parameter::<N>("--param", &self.argument.name)?;
        let inertials = Inertials::empty(*arm.chain());
        let points = sweep(
            &inertials,
            parameter,
            &self.argument.values,
            &RangeOptions::default(),
        )
        .map_err(|source| inertial_error(self.model, source))?;
        Ok(SweepReport {
            robot: self.model.name.clone(),
            parameter: parameter.to_string(),
            unit: parameter.unit().into(),
            values: points.iter().map(row).collect(),
        })
    }
}

fn row<const N: usize>(point: &SweepPoint<N>) -> SweepRow {
    SweepRow {
        value: point.value,
        joints: point.ranges.iter().map(RangeEntry::of).collect(),
    }
}

/// The error of an inertial analysis of `model`.
fn inertial_error(model: &Model, source: InertialError) -> CliError {
    CliError::Inertial {
        robot: model.name.clone(),
        source,
    }
}

/// The sweep as a table: one row per value, one column per joint.
pub fn sweep_text(report: &SweepReport) -> String {
    let mut out = format!(
        "{}: post-failure joint ranges K_i (Sec. 5.1, Table 5) against {} ({}), radians\n\n",
        report.robot, report.parameter, report.unit
    );
    for row in &report.values {
        let _ = writeln!(out, "{} = {}:", report.parameter, row.value);
        for joint in &row.joints {
            let _ = writeln!(out, "  K_{}: {}", joint.joint, joint.text());
        }
    }
    out
}

/// `K_i` against the parameter: the ends of every joint's `K_i` that changes over the
/// sweep (a range full or empty at every value is left out, and named in the caption).
pub fn sweep_plot(report: &SweepReport) -> Plot {
    let joints = report.values.first().map_or(0, |r| r.joints.len());
    let mut series = Vec::new();
    let mut constant = Vec::new();
    for k in 0..joints {
        let entries: Vec<(f64, &RangeEntry)> = report
            .values
            .iter()
            .filter_map(|r| r.joints.get(k).map(|e| (r.value, e)))
            .collect();
        let first = entries
            .first()
            .map(|(_, e)| (e.full_range, e.postfailure.clone()));
        if entries
            .iter()
            .all(|(_, e)| Some((e.full_range, e.postfailure.clone())) == first)
        {
            constant.push(format!(
                "K_{} {}",
                k + 1,
                entries.first().map_or_else(String::new, |(_, e)| e.text())
            ));
            continue;
        }
        let end = |upper: bool| {
            entries
                .iter()
                .map(|(x, e)| {
                    let y = if upper {
                        e.postfailure.iter().map(|s| s[1]).fold(f64::NAN, f64::max)
                    } else {
                        e.postfailure.iter().map(|s| s[0]).fold(f64::NAN, f64::min)
                    };
                    (*x, y)
                })
                .collect()
        };
        for upper in [true, false] {
            series.push(Series {
                label: format!(
                    "K_{} {} end (rad)",
                    k + 1,
                    if upper { "upper" } else { "lower" }
                ),
                points: end(upper),
                reference: false,
            });
        }
    }
    Plot {
        title: format!("{}: K_i against {}", report.robot, report.parameter),
        x_label: format!("{} ({})", report.parameter, report.unit),
        y_label: "q_i (rad)".into(),
        series,
        caption: format!(
            "The ends of the post-failure ranges K_i (Sec. 5.1, Table 5; from the swing angles of Eq. 6) of {} as {} changes; unchanged over the sweep: {}",
            report.robot,
            report.parameter,
            if constant.is_empty() {
                "none".to_owned()
            } else {
                constant.join(", ")
            }
        ),
        aspect: Aspect::Free,
    }
}

/// `ranges --param`: the sweep, written to `svg` too when given.
pub fn run_sweep(
    file: &std::path::Path,
    chain: &DescriptionArgs,
    argument: &SweepArg,
    svg: Option<&std::path::Path>,
    json: bool,
) -> Result<String, CliError> {
    let mut inputs = Inputs::new();
    let model = load(file, chain, &mut inputs)?;
    let output = match svg {
        Some(path) => Some(Outputs::new(&inputs).file("--svg", path)?),
        None => None,
    };
    let report = sweep_report(&model, argument)?;
    if let Some(output) = &output {
        plots::write(&sweep_plot(&report), output)?;
    }
    json_or_text(json, &report, sweep_text)
}

/// `swingarm design`'s arguments.
#[derive(Clone, Debug, clap::Args)]
pub struct DesignArgs {
    /// The robot description (D-H TOML, TOML pointer or URDF).
    pub file: PathBuf,
    /// How the description's chain is chosen and read.
    #[command(flatten)]
    pub chain: DescriptionArgs,
    /// The joint whose K_i is to be made non-empty (from 1).
    #[arg(long)]
    pub joint: usize,
    /// The parameter to change: payload_mass, payload_com.x, link<i>_mass, link<i>_com.x …
    /// (default: the hand link's centre of mass off its axis, link<N>_com.x).
    #[arg(long)]
    pub param: Option<String>,
    /// The total length K_i must reach (rad); without it, any non-empty K_i.
    #[arg(long)]
    pub width: Option<f64>,
    /// Count only configurations where gravity holds the joint with at least this
    /// stiffness (N·m/rad, Eq. 11's |(u_i1, u_i2)|); 0, the paper's K_i, counts any.
    #[arg(long, default_value_t = 0.0)]
    pub stiffness: f64,
    /// Print JSON instead of text.
    #[arg(long)]
    pub json: bool,
}

/// The design query's answer; serialised, the `--json` output.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct DesignReport {
    /// The arm.
    pub robot: String,
    /// The joint, from 1.
    pub joint: usize,
    /// The parameter.
    pub parameter: String,
    /// Its unit.
    pub unit: String,
    /// The goal: `non-empty` or `width >= W rad`.
    pub goal: String,
    /// The least stiffness counted (N·m/rad).
    pub stiffness: f64,
    /// `K_i` as the description has it.
    pub now: RangeEntry,
    /// The parameter's value now.
    pub from: f64,
    /// The answer: the value that meets the goal, `None` when no change up to the search's
    /// bound does.
    pub to: Option<f64>,
    /// `to − from`.
    pub change: Option<f64>,
    /// `K_i` at `to`.
    pub at: Option<RangeEntry>,
    /// The nearest value short of `to` that was tried, and does not meet the goal.
    pub below: Option<f64>,
    /// `K_i` there.
    pub below_range: Option<RangeEntry>,
    /// How many `K_i` were computed.
    pub evaluations: usize,
}

/// Runs `design`.
pub fn run_design(args: &DesignArgs) -> Result<String, CliError> {
    let model = load(&args.file, &args.chain, &mut Inputs::new())?;
    json_or_text(args.json, &design_query(&model, args)?, design_text)
}

/// The design query of `args` (its joint, parameter, width and stiffness; not its file)
/// on `model`, already read.
pub fn design_query(model: &Model, args: &DesignArgs) -> Result<DesignReport, CliError> {
    with_dof(model.dof(), DesignJob { model, args })
        .unwrap_or_else(|| Err(CliError::too_many(model)))
}

struct DesignJob<'a> {
    model: &'a Model,
    args: &'a DesignArgs,
}

impl WithDof for DesignJob<'_> {
    type Output = Result<DesignReport, CliError>;

    fn run<const N: usize>(self) -> Self::Output {
        let (model, args) = (self.model, self.args);
        let arm = reference::<N>(model).ok_or_else(|| CliError::too_many(model))?;
        let joint = Joint::<N>::new(args.joint).ok_or_else(|| ArgumentError::NoJoint {
            argument: "--joint",
            joint: args.joint,
            robot: model.name.clone(),
            dof: N,
        })?;
        let name = args
            .param
            .clone()
            .unwrap_or_else(|| format!("link{N}_com.x"));
        let parameter = parameter::<N>("--param", &name)?;
        let goal = args.width.map_or(Goal::NonEmpty, Goal::Width);
        let options = DesignOptions {
            stiffness: args.stiffness,
            ..DesignOptions::default()
        };
        let inertials = Inertials::empty(*arm.chain());
        let now = swingarm::inertial::sweep::range_of(
            &inertials,
            joint,
            &options.ranges,
            options.stiffness,
        )
        .map_err(|source| inertial_error(model, source))?;
        let answer = design(&inertials, joint, parameter, goal, &options)
            .map_err(|source| inertial_error(model, source))?;
        Ok(design_report(
            model,
            joint,
            parameter,
            goal,
            &options,
            &now,
            answer.as_ref(),
        ))
    }
}

fn design_report<const N: usize>(
    model: &Model,
    joint: Joint<N>,
    parameter: Inertial<N>,
    goal: Goal,
    options: &DesignOptions,
    now: &JointRange<N>,
    answer: Option<&Design<N>>,
) -> DesignReport {
    DesignReport {
        robot: model.name.clone(),
        joint: joint.number(),
        parameter: parameter.to_string(),
        unit: parameter.unit().into(),
        goal: match goal {
            Goal::NonEmpty => "non-empty".into(),
            Goal::Width(w) => format!("width >= {w} rad"),
        },
        stiffness: options.stiffness,
        now: RangeEntry::of(now),
        from: answer.map_or(f64::NAN, |a| a.from),
        to: answer.map(|a| a.to),
        change: answer.map(Design::change),
        at: answer.map(|a| RangeEntry::of(&a.at)),
        below: answer.and_then(|a| a.below),
        below_range: answer.and_then(|a| a.below_range.as_ref().map(RangeEntry::of)),
        evaluations: answer.map_or(0, |a| a.evaluations),
    }
}

/// `x` to six decimals, or in scientific notation when that would hide it.
fn number(x: f64) -> String {
    if x != 0.0 && x.abs() < 1e-3 {
        format!("{x:.4e}")
    } else {
        format!("{x:.6}")
    }
}

/// The answer as a person reads it.
pub fn design_text(report: &DesignReport) -> String {
    let i = report.joint;
    let unit = &report.unit;
    let mut out = format!(
        "{}, joint {i}: K_{i} = {} now (Sec. 5.1); goal: {}",
        report.robot,
        report.now.text(),
        report.goal
    );
    if report.stiffness > 0.0 {
        let _ = write!(
            out,
            ", counting gravity stiffness >= {} N·m/rad",
            report.stiffness
        );
    }
    out.push('\n');
    match (report.to, report.change, &report.at) {
        (Some(to), Some(0.0), Some(at)) => {
            let _ = writeln!(
                out,
                "met already at {} = {to} {unit}: K_{i} = {}",
                report.parameter,
                at.text()
            );
        }
        (Some(to), Some(change), Some(at)) => {
            let _ = writeln!(
                out,
                "smallest change of {}: {} → {} {unit} ({}{} {unit})\n  at {} {unit}: K_{i} = {} (width {:.4} rad)",
                report.parameter,
                report.from,
                number(to),
                if change > 0.0 { "+" } else { "" },
                number(change),
                number(to),
                at.text(),
                at.width
            );
            if let (Some(below), Some(range)) = (report.below, &report.below_range) {
                let _ = writeln!(
                    out,
                    "  at {} {unit}, just short of it: K_{i} = {} (width {:.4} rad)",
                    number(below),
                    range.text(),
                    range.width
                );
            }
            if report.stiffness == 0.0 && change.abs() < 1e-6 {
                let _ = writeln!(
                    out,
                    "  (any change opens it: only Eq. 7's tolerance tells it from zero; ask for a gravity stiffness, --stiffness S, for an answer that holds the joint)"
                );
            }
        }
        _ => {
            let _ = writeln!(
                out,
                "no change of {} up to ±{} {unit} meets the goal",
                report.parameter,
                DesignOptions::default().max_change
            );
        }
    }
    let _ = writeln!(out, "({} ranges computed)", report.evaluations);
    out
}

/// The sweep the report makes for the K-1207i: the payload's mass from 0 to 5 kg.
pub const REPORT_SWEEP: &str = "payload_mass=0..5:0.5";

/// The files the sweep adds to the K-1207i's folder of the report.
pub const REPORT_FILES: [&str; 3] = [
    "payload_sweep.txt",
    "payload_sweep.json",
    "payload_sweep.svg",
];

/// The report's section on `K_i` against the payload's mass for `model` (the bundled
/// K-1207i): its files put in `folder`, a part added to `page`, the Markdown returned.
pub(crate) fn report_section(
    model: &Model,
    folder: &mut crate::files::Folder,
    name: &str,
    page: &mut crate::report::Page,
) -> Result<String, CliError> {
    let argument = sweep_arg(REPORT_SWEEP).map_err(|_| CliError::Internal("the report's sweep"))?;
    let report = sweep_report(model, &argument)?;
    let text = sweep_text(&report);
    folder.put("payload_sweep.txt", text.as_str())?;
    folder.put("payload_sweep.json", crate::to_json(&report)?)?;
    let plot = sweep_plot(&report);
    let path = folder.path("payload_sweep.svg");
    folder.put(
        "payload_sweep.svg",
        crate::draw::drawn(plots::svg(&plot), "-o", &path)?,
    )?;
    let bare = Plot {
        caption: String::new(),
        ..plot.clone()
    };
    let svg = crate::draw::drawn(plots::svg(&bare), "-o", &path)?;
    let mut body = crate::report::paragraph(&format!(
        "The post-failure ranges K_i (Sec. 5.1, Table 5) as the hand holds a payload of 0 to 5 kg at the origin of frame {}: the arm's numbers change at run time (issue 19), and so does what a failed joint can be locked at. Computed by the range finder on the numeric reference of the chain carrying each payload (the reference reads any description at run time); the scenario `k1207i-grasp` runs the controller on the generated code with the same payload as a run-time parameter. `swingarm ranges FILE --param {REPORT_SWEEP}` computes it.",
        model.dof()
    ));
    body.push_str(&crate::report::figure(&svg, &plot.caption));
    page.push(
        crate::report::Level::Part,
        &format!("{name}-payload"),
        "K_i against the payload (Table 5 under load)",
        body,
    );
    Ok(format!(
        "\n### K_i against the payload's mass\n\nThe range finder on the numeric reference of the chain carrying each payload (`swingarm ranges FILE --param {REPORT_SWEEP}`); the scenario `k1207i-grasp` runs the controller on the generated code with the payload as a run-time parameter.\n\n```text\n{text}```\n\n![K_i against the payload]({name}/payload_sweep.svg)\n"
    ))
}
