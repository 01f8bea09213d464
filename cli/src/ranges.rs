//! `swingarm ranges`: every joint's post-failure range `K_i` (Sec. 5.1) on the batch
//! reference, as the paper's Table 5 prints them, with the witness configurations that
//! attain each segment end (like Eqs. 53–54); text or JSON.

use std::fmt::Write as _;
use std::path::PathBuf;

use serde::Serialize;
use swingarm::JointLimits;
use swingarm::ranges::{JointRange, RangeOptions, joint_ranges};
use swingarm_codegen::model::Model;

use swingarm_bridge::{WithDof, batch_reference, with_dof};

use crate::args::DescriptionArgs;
use crate::files::Inputs;
use crate::plan::numbers;
use crate::{CliError, json_or_text, load};

/// Every joint's `K_i`; serialised, it is the `--json` output.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct RangesReport {
    /// The arm's name.
    pub robot: String,
    /// One entry per joint, base to hand.
    pub joints: Vec<RangeReport>,
}

/// One joint's `K_i`. Fields marked "not in the JSON" serve the text report only.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct RangeReport {
    /// The joint's number, from 1.
    pub joint: usize,
    /// Its limits before the failure `[lower, upper]` (rad), `None` when free.
    pub limits: Option<[f64; 2]>,
    /// Whether every value within the limits stays achievable.
    pub full_range: bool,
    /// The segments `[lower, upper]` of `K_i`, ascending (rad); empty when none.
    pub postfailure: Vec<[f64; 2]>,
    /// The witness configurations in segment order, lower end then upper, skipping ends
    /// without one (rad).
    pub witnesses: Vec<Vec<f64>>,
    /// Why the joint is degenerate (`θ̂_i ≡ 0` by Eq. 7 everywhere, decided exactly at
    /// compile time, e.g. "its axis is parallel to gravity", or to within the
    /// description's precision, with its conditioning); `None` otherwise.
    pub degenerate: Option<String>,
    /// Which segment end each witness attains, in the same order (not in the JSON).
    #[serde(skip)]
    pub witness_ends: Vec<WitnessEnd>,
}

/// The segment end a witness attains.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WitnessEnd {
    /// The segment, from 1.
    pub segment: usize,
    /// Whether it is the segment's upper end (else its lower end).
    pub upper: bool,
    /// The end's value (rad).
    pub value: f64,
}

/// `swingarm ranges`' arguments.
#[derive(Clone, Debug, clap::Args)]
pub struct RangesArgs {
    /// The robot description (D-H TOML, TOML pointer, URDF or MJCF `.xml`).
    pub file: PathBuf,
    /// How the description's chain is chosen and read.
    #[command(flatten)]
    pub chain: DescriptionArgs,
    /// Print JSON instead of a table.
    #[arg(long)]
    pub json: bool,
    /// Sweep an inertial parameter, NAME=START..END:STEP (payload_mass=0..5:0.5,
    /// link7_com.x=0..0.1:0.01): every joint's K_i at each value.
    #[arg(long, value_name = "NAME=START..END:STEP", value_parser = crate::inertial::sweep_arg)]
    pub param: Option<crate::inertial::SweepArg>,
    /// With --param, also plot K_i against the parameter to this SVG file.
    #[arg(long, value_name = "OUT.svg", requires = "param")]
    pub svg: Option<PathBuf>,
}

/// Runs `ranges`: the text or JSON to print.
pub fn run(args: &RangesArgs) -> Result<String, CliError> {
    if let Some(sweep) = &args.param {
        return crate::inertial::run_sweep(
            &args.file,
            &args.chain,
            sweep,
            args.svg.as_deref(),
            args.json,
        );
    }
    let model = load(&args.file, &args.chain, &mut Inputs::new())?;
    json_or_text(args.json, &ranges(&model)?, render_text)
}

/// `K_i` of every joint of `model`, with the range finder's default options.
pub fn ranges(model: &Model) -> Result<RangesReport, CliError> {
    with_dof(model.dof(), RangesJob { model }).unwrap_or_else(|| Err(CliError::too_many(model)))
}

/// The search, once the joint count is a const generic.
struct RangesJob<'a> {
    model: &'a Model,
}

impl WithDof for RangesJob<'_> {
    type Output = Result<RangesReport, CliError>;

    fn run<const N: usize>(self) -> Result<RangesReport, CliError> {
        let arm = batch_reference::<N>(self.model).ok_or_else(|| CliError::too_many(self.model))?;
        let facts = swingarm_codegen::trig::facts(self.model);
        let joints = joint_ranges(&arm, &RangeOptions::default())
            .map_err(|source| CliError::Ranges {
                robot: self.model.name.clone(),
                source,
            })?
            .iter()
            .zip(&facts)
            .map(|(range, facts)| classified(joint_report(range), facts))
            .collect();
        Ok(RangesReport {
            robot: self.model.name.clone(),
            joints,
        })
    }
}

/// `report` as the compiler classifies its joint: a joint degenerate to within the
/// description's precision has no range to speak of (what the reference finds there is
/// the rounding's noise), so its segments and witnesses are dropped.
fn classified(report: RangeReport, facts: &swingarm_codegen::trig::JointFacts) -> RangeReport {
    if facts.within_precision.is_some() {
        return RangeReport {
            full_range: false,
            postfailure: Vec::new(),
            witnesses: Vec::new(),
            witness_ends: Vec::new(),
            degenerate: facts.degeneracy(),
            ..report
        };
    }
    RangeReport {
        degenerate: facts.degeneracy(),
        ..report
    }
}

/// The report of one joint's range.
fn joint_report<const N: usize>(range: &JointRange<N>) -> RangeReport {
    let mut witnesses = Vec::new();
    let mut witness_ends = Vec::new();
    for (k, segment) in range.segments.iter().enumerate() {
        let ends = [
            (false, segment.lower, &segment.lower_witness),
            (true, segment.upper, &segment.upper_witness),
        ];
        for (upper, value, witness) in ends {
            if let Some(q) = witness {
                witnesses.push(q.iter().copied().collect());
                witness_ends.push(WitnessEnd {
                    segment: k + 1,
                    upper,
                    value,
                });
            }
        }
    }
    RangeReport {
        joint: range.joint.number(),
        limits: match range.limits {
            JointLimits::Free => None,
            JointLimits::Range { lower, upper } => Some([lower, upper]),
        },
        full_range: range.full_range,
        postfailure: range
            .segments
            .iter()
            .map(|segment| [segment.lower, segment.upper])
            .collect(),
        witnesses,
        witness_ends,
        degenerate: None,
    }
}

/// The report as a person reads it: a table like the paper's Table 5, then the witness
/// configuration of each segment end.
pub fn render_text(report: &RangesReport) -> String {
    let mut out = String::new();
    let _ = writeln!(
        out,
        "{}: post-failure joint ranges K_i (Sec. 5.1, Table 5), radians\n",
        report.robot
    );
    let _ = writeln!(out, "joint  upper limit  lower limit  post-failure K_i");
    for joint in &report.joints {
        let (upper, lower) = match joint.limits {
            Some([lower, upper]) => (format!("{upper:.4}"), format!("{lower:.4}")),
            None => ("free".to_owned(), "free".to_owned()),
        };
        let _ = writeln!(
            out,
            "{:>5}  {upper:>11}  {lower:>11}  {}",
            joint.joint,
            range_text(joint)
        );
    }
    let _ = writeln!(
        out,
        "\nwitnesses (q_i at the end, θ̂_i = 0, every joint within its limits):"
    );
    for joint in &report.joints {
        for (end, q) in joint.witness_ends.iter().zip(&joint.witnesses) {
            let side = if end.upper { "upper" } else { "lower" };
            let segment = if joint.postfailure.len() > 1 {
                format!(" of segment {}", end.segment)
            } else {
                String::new()
            };
            let _ = writeln!(
                out,
                "  joint {}, {side} end{segment} {:.4}: q = [{}]",
                joint.joint,
                end.value,
                numbers(q)
            );
        }
        let ends = 2 * joint.postfailure.len();
        if joint.witnesses.len() < ends {
            let missing = ends - joint.witnesses.len();
            let why = if joint.full_range && joint.limits.is_none() {
                "a full turn has no ends".to_owned()
            } else {
                format!("{missing} end(s) without a witness")
            };
            let _ = writeln!(out, "  joint {}: {why}", joint.joint);
        }
    }
    out
}

/// `K_i` in the last column: `full`, `none`, `none, degenerate: WHY …`, or its segments to four
/// decimals.
pub(crate) fn range_text(joint: &RangeReport) -> String {
    if let Some(why) = &joint.degenerate {
        return format!("none, degenerate: {why} (θ̂_{} ≡ 0, Eq. 7)", joint.joint);
    }
    if joint.full_range {
        return "full".to_owned();
    }
    if joint.postfailure.is_empty() {
        return "none".to_owned();
    }
    joint
        .postfailure
        .iter()
        .map(|[lower, upper]| format!("[{lower:.4}, {upper:.4}]"))
        .collect::<Vec<_>>()
        .join(" ∪ ")
}
