//! `swingarm identify FILE --data poses.csv -o OUT.toml`: the links' masses and centres of
//! mass fitted by least squares to static poses (`swingarm::inertial::identify`), the
//! combinations the poses cannot tell apart named, and the corrected description written
//! to `OUT` (never over an input): the input's text with each link's `mass` and `com`
//! replaced, everything else as it was.
//!
//! The data is CSV: a header `q1,…,qN,tau1,…,tauN`, then one pose per line (radians,
//! N·m); blank lines and lines starting with `#` are skipped. A problem is named by its
//! line and column.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use serde::Serialize;
use swingarm::inertial::Inertials;
use swingarm::inertial::identify::{Identified, IdentifyOptions, StaticPose, identify};
use swingarm::{Arm, Config};
use swingarm_bridge::{WithDof, reference, with_dof};
use swingarm_codegen::model::Model;
use toml::de::{DeTable, DeValue};

use crate::args::DescriptionArgs;
use crate::error::CliError;
use crate::files::{Inputs, Outputs};
use crate::{json_or_text, load};

/// `swingarm identify`'s arguments.
#[derive(Clone, Debug, clap::Args)]
pub struct IdentifyArgs {
    /// The robot description: a D-H TOML file, whose masses and centres of mass are the
    /// prior and are corrected.
    pub file: PathBuf,
    /// How the description's chain is chosen and read.
    #[command(flatten)]
    pub chain: DescriptionArgs,
    /// The static poses: CSV with the header q1,…,qN,tau1,…,tauN (rad, N·m).
    #[arg(long, value_name = "POSES.csv")]
    pub data: PathBuf,
    /// Where to write the corrected description (never one of the inputs).
    #[arg(short = 'o', long, value_name = "OUT.toml")]
    pub output: PathBuf,
    /// Print JSON instead of text.
    #[arg(long)]
    pub json: bool,
}

/// One link before and after.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct LinkReport {
    /// The link, from 1.
    pub link: usize,
    /// Its mass in the description (kg).
    pub mass_before: f64,
    /// Fitted (kg).
    pub mass: f64,
    /// Its centre of mass in the description (m, frame i).
    pub com_before: [f64; 3],
    /// Fitted (m).
    pub com: [f64; 3],
}

/// The fit; serialised, the `--json` output.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct IdentifyReport {
    /// The arm.
    pub robot: String,
    /// How many poses were read.
    pub poses: usize,
    /// The regressor's rank, of `parameters`.
    pub rank: usize,
    /// `4 N`: each link's mass and first moment.
    pub parameters: usize,
    /// The combinations no static torque measures (they keep the description's values).
    pub unidentifiable: Vec<String>,
    /// The root mean square torque residual with the description's numbers (N·m).
    pub prior_rms: f64,
    /// After the fit (N·m).
    pub residual_rms: f64,
    /// The torque noise the residual implies (N·m).
    pub noise: f64,
    /// Every link.
    pub links: Vec<LinkReport>,
    /// Where the corrected description was written.
    pub written: String,
}

/// Runs `identify`.
pub fn run(args: &IdentifyArgs) -> Result<String, CliError> {
    let mut inputs = Inputs::new();
    let model = load(&args.file, &args.chain, &mut inputs)?;
    let description = inputs.read(&args.file)?;
    let data = inputs.read(&args.data)?;
    let output = Outputs::new(&inputs).file("-o", &args.output)?;
    let spans = link_spans(&args.file, &description, model.dof())?;
    let job = IdentifyJob {
        model: &model,
        data: &data,
        path: &args.data,
    };
    let (report, links) =
        with_dof(model.dof(), job).unwrap_or_else(|| Err(CliError::too_many(&model)))?;
    let corrected = corrected_text(&description, &spans, &links);
    output.write(corrected.as_bytes())?;
    crate::note(format!("wrote {}", args.output.display()));
    let report = IdentifyReport {
        written: args.output.display().to_string(),
        ..report
    };
    json_or_text(args.json, &report, render_text)
}

/// The byte spans of each link's `mass` and `com` values in a D-H TOML description.
#[derive(Clone, Debug, PartialEq)]
struct LinkSpans {
    mass: std::ops::Range<usize>,
    com: std::ops::Range<usize>,
}

/// Where each link's `mass` and `com` are written, or why this description cannot be
/// corrected in place.
fn link_spans(file: &Path, text: &str, dof: usize) -> Result<Vec<LinkSpans>, CliError> {
    let refuse = |message: String| CliError::Data {
        path: file.to_owned(),
        line: 1,
        column: 1,
        message,
    };
    let document = DeTable::parse(text).map_err(|_| {
        refuse("identify corrects D-H TOML descriptions; this one is not TOML (a URDF?): describe the arm as a D-H table".into())
    })?;
    let table = document.get_ref();
    if table.get("urdf").is_some() {
        return Err(refuse("identify corrects D-H TOML descriptions; this one points to a URDF, whose masses it cannot rewrite".into()));
    }
    let Some(DeValue::Array(links)) = table.get("link").map(|v| v.get_ref()) else {
        return Err(refuse(
            "identify corrects D-H TOML descriptions with [[link]] tables".into(),
        ));
    };
    let mut spans = Vec::new();
    for (k, link) in links.iter().enumerate() {
        let DeValue::Table(link) = link.get_ref() else {
            continue;
        };
        let span = |key: &str| {
            link.get(key).map(|v| v.span()).ok_or_else(|| {
                let at = crate::identify::position(text, 0);
                CliError::Data {
                    path: file.to_owned(),
                    line: at.0,
                    column: at.1,
                    message: format!(
                        "link {} has no `{key}` to correct: write it (`{key} = …`) first",
                        k + 1
                    ),
                }
            })
        };
        spans.push(LinkSpans {
            mass: span("mass")?,
            com: span("com")?,
        });
    }
    if spans.len() != dof {
        return Err(refuse(format!(
            "{} [[link]] tables for {dof} joints",
            spans.len()
        )));
    }
    Ok(spans)
}

/// Line and column (from 1, in characters) of byte `offset` of `text`.
fn position(text: &str, offset: usize) -> (usize, usize) {
    let before = text.get(..offset).unwrap_or(text);
    let line = before.matches('\n').count() + 1;
    let column = before.rsplit('\n').next().map_or(0, |l| l.chars().count()) + 1;
    (line, column)
}

/// `text` with every link's mass and centre of mass replaced by the fitted ones.
fn corrected_text(text: &str, spans: &[LinkSpans], links: &[LinkReport]) -> String {
    let mut edits: Vec<(std::ops::Range<usize>, String)> = spans
        .iter()
        .zip(links)
        .flat_map(|(span, link)| {
            let [x, y, z] = link.com;
            [
                (span.mass.clone(), format!("{}", link.mass)),
                (span.com.clone(), format!("[{x}, {y}, {z}]")),
            ]
        })
        .collect();
    edits.sort_by_key(|(span, _)| std::cmp::Reverse(span.start));
    let mut out = text.to_owned();
    for (span, value) in edits {
        if out.get(span.clone()).is_some() {
            out.replace_range(span, &value);
        }
    }
    out
}

struct IdentifyJob<'a> {
    model: &'a Model,
    data: &'a str,
    path: &'a Path,
}

impl WithDof for IdentifyJob<'_> {
    type Output = Result<(IdentifyReport, Vec<LinkReport>), CliError>;

    fn run<const N: usize>(self) -> Self::Output {
        let arm = reference::<N>(self.model).ok_or_else(|| CliError::too_many(self.model))?;
        let poses = read_poses::<N>(self.path, self.data)?;
        let prior = Inertials::empty(*arm.chain());
        let fit = identify(&prior, &poses, &IdentifyOptions::default()).map_err(|source| {
            CliError::Identify {
                robot: self.model.name.clone(),
                source,
            }
        })?;
        let links = link_reports(&prior, &fit);
        Ok((
            IdentifyReport {
                robot: self.model.name.clone(),
                poses: poses.len(),
                rank: fit.rank,
                parameters: 4 * N,
                unidentifiable: fit.null_space.iter().map(ToString::to_string).collect(),
                prior_rms: fit.prior_rms,
                residual_rms: fit.residual_rms,
                noise: fit.noise,
                links: links.clone(),
                written: String::new(),
            },
            links,
        ))
    }
}

fn link_reports<const N: usize>(prior: &Inertials<N>, fit: &Identified<N>) -> Vec<LinkReport> {
    prior
        .chain
        .links
        .iter()
        .zip(&fit.inertials.chain.links)
        .enumerate()
        .map(|(k, (before, after))| LinkReport {
            link: k + 1,
            mass_before: before.mass,
            mass: after.mass,
            com_before: before.com,
            com: after.com,
        })
        .collect()
}

/// The poses of the CSV `text` of `path`, every problem located.
pub fn read_poses<const N: usize>(path: &Path, text: &str) -> Result<Vec<StaticPose<N>>, CliError> {
    let error = |line: usize, column: usize, message: String| CliError::Data {
        path: path.to_owned(),
        line,
        column,
        message,
    };
    let expected: Vec<String> = (1..=N)
        .map(|i| format!("q{i}"))
        .chain((1..=N).map(|i| format!("tau{i}")))
        .collect();
    let mut lines = text
        .lines()
        .enumerate()
        .map(|(k, line)| (k + 1, line))
        .filter(|(_, line)| !line.trim().is_empty() && !line.trim_start().starts_with('#'));
    let Some((number, header)) = lines.next() else {
        return Err(error(
            1,
            1,
            format!("no header: the first line must be {}", expected.join(",")),
        ));
    };
    let fields = |line: &str| -> Vec<(usize, String)> {
        let mut column = 1;
        line.split(',')
            .map(|field| {
                let start = column + (field.chars().count() - field.trim_start().chars().count());
                column += field.chars().count() + 1;
                (start, field.trim().to_owned())
            })
            .collect()
    };
    let header_fields = fields(header);
    for (k, name) in expected.iter().enumerate() {
        match header_fields.get(k) {
            Some((_, given)) if given == name => {}
            Some((column, given)) => {
                return Err(error(
                    number,
                    *column,
                    format!(
                        "column {} is `{given}`, expected `{name}` (the header is {})",
                        k + 1,
                        expected.join(",")
                    ),
                ));
            }
            None => {
                return Err(error(
                    number,
                    header.chars().count() + 1,
                    format!(
                        "the header ends after {k} columns; expected {} ({})",
                        2 * N,
                        expected.join(",")
                    ),
                ));
            }
        }
    }
    if let Some((column, extra)) = header_fields.get(2 * N) {
        return Err(error(
            number,
            *column,
            format!(
                "an extra column `{extra}`: the header is {}",
                expected.join(",")
            ),
        ));
    }
    let mut poses = Vec::new();
    for (number, line) in lines {
        let values = fields(line);
        if values.len() != 2 * N {
            let column = values
                .get(2 * N)
                .map_or(line.chars().count() + 1, |(c, _)| *c);
            return Err(error(
                number,
                column,
                format!(
                    "{} values, expected {} (q1..q{N}, tau1..tau{N})",
                    values.len(),
                    2 * N
                ),
            ));
        }
        let mut numbers = [0.0; 64];
        for (k, (column, field)) in values.iter().enumerate() {
            let value: f64 = field.parse().map_err(|_| {
                error(
                    number,
                    *column,
                    format!(
                        "`{field}` is not a number ({})",
                        expected.get(k).map_or("", String::as_str)
                    ),
                )
            })?;
            if !value.is_finite() {
                return Err(error(number, *column, format!("`{field}` is not finite")));
            }
            if let Some(slot) = numbers.get_mut(k) {
                *slot = value;
            }
        }
        let q = Config::<N>::from_fn(|i, _| numbers.get(i).copied().unwrap_or(0.0));
        let tau = Config::<N>::from_fn(|i, _| numbers.get(N + i).copied().unwrap_or(0.0));
        poses.push(StaticPose { q, tau });
    }
    if poses.is_empty() {
        return Err(error(number + 1, 1, "no poses after the header".into()));
    }
    Ok(poses)
}

/// The fit as a person reads it.
pub fn render_text(report: &IdentifyReport) -> String {
    let mut out = format!(
        "{}: masses and centres of mass from {} static poses (gravity regressor τ = Y(q)·π)\n",
        report.robot, report.poses
    );
    let _ = writeln!(
        out,
        "rank {} of {} parameters; torque residual {:.4e} N·m rms with the description, {:.4e} after the fit (noise ≈ {:.4e} N·m)\n",
        report.rank, report.parameters, report.prior_rms, report.residual_rms, report.noise
    );
    out.push_str("link   mass (kg) before → after      centre of mass (m) before → after\n");
    for link in &report.links {
        let v = |c: [f64; 3]| format!("[{:.4}, {:.4}, {:.4}]", c[0], c[1], c[2]);
        let _ = writeln!(
            out,
            "{:>4}   {:>8.4} → {:<10.4}        {} → {}",
            link.link,
            link.mass_before,
            link.mass,
            v(link.com_before),
            v(link.com)
        );
    }
    let _ = writeln!(
        out,
        "\nunidentifiable from static torques ({}; kept as described; link<i>_moment.x = link<i>_mass · link<i>_com.x):",
        report.unidentifiable.len()
    );
    for combination in &report.unidentifiable {
        let _ = writeln!(out, "  {combination}");
    }
    let _ = writeln!(out, "\ncorrected description: {}", report.written);
    out
}
