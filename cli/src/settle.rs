//! `swingarm settle` and `swingarm release`: how a free-swinging joint settles at one
//! configuration (Sec. 2.2, Eqs. 12–15) and the release experiment of Sec. 2.3 (Fig. 3),
//! on the numeric reference; text, JSON, CSV and a plot.

use std::fmt::Write as _;
use std::path::PathBuf;

use serde::Serialize;
use swingarm::dynamics::{
    DynamicsError, Motor, Release, ReleaseOptions, Settling, oscillation_period, release, settling,
};
use swingarm::{Config, Joint};
use swingarm_codegen::model::Model;

use swingarm_bridge::{WithDof, reference, with_dof};

use crate::args::DescriptionArgs;
use crate::args::{self, Angles};
use crate::error::{ArgumentError, CliError, joint_of, per_joint};
use crate::files::{Inputs, Outputs};
use crate::plots::{self, Aspect, Plot, Series};
use crate::{json_or_text, load, note};

/// The settling figures; serialised, they are `settle --json`.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct SettleReport {
    /// The arm's name (not in the JSON).
    #[serde(skip)]
    pub robot: String,
    /// The joint, from 1.
    pub joint: usize,
    /// The damping ratio `ζ` (Eq. 13).
    pub zeta: f64,
    /// The natural frequency `ω_n` (rad/s, Eq. 14).
    pub omega_n: f64,
    /// The time constant `τ_c` (s, Eq. 15); `None` (JSON `null`) without friction.
    pub tau_c: Option<f64>,
    /// `M_ii` with the motor's inertia (kg·m²).
    pub m_ii: f64,
    /// The gravity stiffness `‖s*_{i−1} × ẑ_{i−1}‖ ‖ẑ_{i−1} × g‖` (N·m/rad).
    pub stiffness: f64,
    /// `V_ii` with the motor's friction (N·m·s/rad; not in the JSON).
    #[serde(skip)]
    pub friction: f64,
    /// `2π / (ω_n √(1 − ζ²))` when `ζ < 1` (s; not in the JSON).
    #[serde(skip)]
    pub damped_period: Option<f64>,
}

impl SettleReport {
    /// The report of the runtime's figures for joint `joint` (from 1) of `robot`.
    pub fn new(robot: &str, joint: usize, figures: &Settling) -> SettleReport {
        SettleReport {
            robot: robot.to_owned(),
            joint,
            zeta: figures.damping_ratio,
            omega_n: figures.natural_frequency,
            tau_c: Some(figures.time_constant).filter(|t| t.is_finite()),
            m_ii: figures.inertia,
            stiffness: figures.stiffness,
            friction: figures.friction,
            damped_period: figures.damped_period(),
        }
    }
}

/// Eqs. 13–15 for `model` as `args` asks.
pub fn settle(model: &Model, args: &SettleArgs) -> Result<SettleReport, CliError> {
    let (q, motor) = check(model, args)?;
    let job = SettleJob {
        model,
        joint: args.joint,
        q,
        motor,
    };
    with_dof(model.dof(), job).unwrap_or_else(|| Err(CliError::too_many(model)))
}

/// `--joint` and `--q` checked against `model`, and the motor.
fn check<'a>(model: &Model, args: &'a SettleArgs) -> Result<(&'a [f64], Motor), ArgumentError> {
    joint_of(model, "--joint", args.joint)?;
    let q = per_joint(model, "--q", "joint value(s)", &args.q.0)?;
    let motor = Motor {
        inertia: args.motor_inertia,
        friction: args.motor_friction,
    };
    Ok((q, motor))
}

/// The runtime's error for joint `joint` at `--q`.
fn failed(joint: usize) -> impl Fn(DynamicsError) -> CliError {
    move |source| CliError::Dynamics {
        context: format!("joint {joint} at --q has no settling figures"),
        source,
    }
}

/// `settle`, once the joint count is a const generic.
struct SettleJob<'a> {
    model: &'a Model,
    joint: usize,
    q: &'a [f64],
    motor: Motor,
}

impl WithDof for SettleJob<'_> {
    type Output = Result<SettleReport, CliError>;

    fn run<const N: usize>(self) -> Result<SettleReport, CliError> {
        let too_many = || CliError::too_many(self.model);
        let arm = reference::<N>(self.model).ok_or_else(too_many)?;
        let joint = Joint::<N>::new(self.joint).ok_or_else(too_many)?;
        let q = Config::<N>::from_row_slice(self.q);
        let figures = settling(&arm, joint, &q, self.motor).map_err(failed(self.joint))?;
        Ok(SettleReport::new(&self.model.name, self.joint, &figures))
    }
}

/// The figures as a person reads them.
pub fn render_text(report: &SettleReport) -> String {
    let mut out = format!(
        "{}: joint {} free-swinging (Eqs. 12–15)\n\n",
        report.robot, report.joint
    );
    let tau = report.tau_c.map_or_else(
        || "infinite (no friction)".to_owned(),
        |t| format!("{t:.6} s"),
    );
    let rows = [
        ("damping ratio ζ", format!("{:.6}", report.zeta)),
        (
            "natural frequency ω_n",
            format!("{:.6} rad/s", report.omega_n),
        ),
        ("time constant τ_c", tau),
        ("inertia M_ii", format!("{:.6} kg·m²", report.m_ii)),
        ("friction V_ii", format!("{:.6} N·m·s/rad", report.friction)),
        (
            "gravity stiffness",
            format!("{:.6} N·m/rad", report.stiffness),
        ),
    ];
    for (name, value) in rows {
        let _ = writeln!(out, "{name:<23} {value}");
    }
    if let Some(period) = report.damped_period {
        let _ = writeln!(out, "{:<23} {period:.6} s", "damped period");
    }
    out
}

/// The release experiment; serialised, it is `release --json`.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ReleaseReport {
    /// The linear model's figures, as `settle --json` gives them.
    pub settling: SettleReport,
    /// The equilibrium `θ̂_i|_{q_i=0}` the joint settles to (rad, Eq. 10).
    pub equilibrium: f64,
    /// The release offset `ε_0` (rad).
    pub offset: f64,
    /// The simulated time (s).
    pub duration: f64,
    /// `2π / (ω_n √(1 − ζ²))` (s); `null` unless underdamped.
    pub predicted_period: Option<f64>,
    /// The period of the linear model (Eq. 12) from its zero crossings (s); `null` with
    /// fewer than three.
    pub linear_period: Option<f64>,
    /// The period of the nonlinear response (Eqs. 9, 11) from its zero crossings (s).
    pub nonlinear_period: Option<f64>,
    /// Sample times (s; not in the JSON).
    #[serde(skip)]
    pub time: Vec<f64>,
    /// `ε` of the nonlinear response (rad; not in the JSON).
    #[serde(skip)]
    pub nonlinear: Vec<f64>,
    /// `ε` of the linear model (rad; not in the JSON).
    #[serde(skip)]
    pub linear: Vec<f64>,
}

/// The release experiment for `model` as `args` asks.
pub fn release_joint(model: &Model, args: &ReleaseArgs) -> Result<ReleaseReport, CliError> {
    let (q, motor) = check(model, &args.settle)?;
    let options = ReleaseOptions {
        duration: args.duration,
        motor,
        ..ReleaseOptions::default()
    };
    let job = ReleaseJob {
        model,
        joint: args.settle.joint,
        q,
        offset: args.offset_deg.to_radians(),
        options,
    };
    with_dof(model.dof(), job).unwrap_or_else(|| Err(CliError::too_many(model)))
}

/// `release`, once the joint count is a const generic.
struct ReleaseJob<'a> {
    model: &'a Model,
    joint: usize,
    q: &'a [f64],
    offset: f64,
    options: ReleaseOptions,
}

impl WithDof for ReleaseJob<'_> {
    type Output = Result<ReleaseReport, CliError>;

    fn run<const N: usize>(self) -> Result<ReleaseReport, CliError> {
        let too_many = || CliError::too_many(self.model);
        let arm = reference::<N>(self.model).ok_or_else(too_many)?;
        let joint = Joint::<N>::new(self.joint).ok_or_else(too_many)?;
        let q = Config::<N>::from_row_slice(self.q);
        let run: Release =
            release(&arm, joint, &q, self.offset, &self.options).map_err(failed(self.joint))?;
        let period = |e: &[f64]| oscillation_period(&run.time, e, 0.0);
        Ok(ReleaseReport {
            settling: SettleReport::new(&self.model.name, self.joint, &run.settling),
            equilibrium: run.equilibrium,
            offset: self.offset,
            duration: self.options.duration,
            predicted_period: run.settling.damped_period(),
            linear_period: period(&run.linear),
            nonlinear_period: period(&run.nonlinear),
            time: run.time,
            nonlinear: run.nonlinear,
            linear: run.linear,
        })
    }
}

/// The release as a person reads it: the figures, then the three periods.
pub fn render_release(report: &ReleaseReport) -> String {
    let mut out = render_text(&report.settling);
    let _ = writeln!(
        out,
        "\nreleased {:.3}° from its equilibrium q{} = {:.6} rad, the other joints held, for {} s",
        report.offset.to_degrees(),
        report.settling.joint,
        report.equilibrium,
        report.duration
    );
    let period =
        |p: Option<f64>| p.map_or_else(|| "none (no oscillation)".into(), |p| format!("{p:.6} s"));
    let rows = [
        ("period, Eqs. 13–14", report.predicted_period),
        ("period, linear (Eq. 12)", report.linear_period),
        ("period, nonlinear (Eq. 9)", report.nonlinear_period),
    ];
    for (name, value) in rows {
        let _ = writeln!(out, "{name:<27} {}", period(value));
    }
    out
}

/// Fig. 3: `ε` against time, nonlinear and linear, in degrees.
pub fn release_plot(report: &ReleaseReport) -> Plot {
    let series = |label: &str, values: &[f64], reference| Series {
        label: label.to_owned(),
        points: report
            .time
            .iter()
            .zip(values)
            .map(|(&t, &e)| (t, e.to_degrees()))
            .collect(),
        reference,
    };
    let joint = report.settling.joint;
    Plot {
        title: format!("{}: joint {joint} released", report.settling.robot),
        x_label: "t (s)".into(),
        y_label: format!("ε{joint} (deg)"),
        series: vec![
            series("nonlinear (Eq. 9)", &report.nonlinear, false),
            series("linear (Eq. 12)", &report.linear, true),
        ],
        caption: format!(
            "Fig. 3: joint {joint} let go {:.1}° from its equilibrium, the other joints held; ζ = {:.3}, ω_n = {:.3} rad/s",
            report.offset.to_degrees(),
            report.settling.zeta,
            report.settling.omega_n
        ),
        aspect: Aspect::Free,
    }
}

/// The release's series as CSV: `t,nonlinear,linear` (s, rad, rad).
pub fn release_csv(report: &ReleaseReport) -> String {
    let mut out = String::from("t,nonlinear,linear\n");
    for ((t, n), l) in report
        .time
        .iter()
        .zip(&report.nonlinear)
        .zip(&report.linear)
    {
        let _ = writeln!(out, "{t},{n},{l}");
    }
    out
}

/// `swingarm settle`'s arguments.
#[derive(Clone, Debug, PartialEq, clap::Args)]
pub struct SettleArgs {
    /// The robot description (D-H TOML, TOML pointer, URDF or MJCF `.xml`).
    pub file: PathBuf,
    /// How the description's chain is chosen and read.
    #[command(flatten)]
    pub chain: DescriptionArgs,
    /// The free-swinging joint, numbered from 1.
    #[arg(long, allow_hyphen_values = true, value_name = "I")]
    pub joint: usize,
    /// The configuration q1,q2,…; angle syntax as for eval (within ±4π).
    #[arg(long, allow_hyphen_values = true, value_name = "Q1,Q2,…", value_parser = args::angles)]
    pub q: Angles,
    /// Inertia of a still-engaged motor, added to M_ii (kg·m², 0 to 1e6).
    #[arg(long, default_value = "0", allow_hyphen_values = true, value_name = "J", value_parser = args::motor)]
    pub motor_inertia: f64,
    /// Viscous friction of a still-engaged motor, added to V_ii (N·m·s/rad, 0 to 1e6).
    #[arg(long, default_value = "0", allow_hyphen_values = true, value_name = "F", value_parser = args::motor)]
    pub motor_friction: f64,
    /// Print JSON instead of a list.
    #[arg(long)]
    pub json: bool,
}

/// `swingarm release`'s arguments.
#[derive(Clone, Debug, PartialEq, clap::Args)]
pub struct ReleaseArgs {
    /// The joint, the configuration the other joints are held at, the motor, `--json`.
    #[command(flatten)]
    pub settle: SettleArgs,
    /// Where the joint is let go, from its equilibrium (degrees, within ±180; Sec. 2.3
    /// used 25).
    #[arg(long, default_value = "25", allow_hyphen_values = true, value_name = "DEG", value_parser = args::offset_deg)]
    pub offset_deg: f64,
    /// How long to simulate (s, 0.1 to 600).
    #[arg(long, default_value = "10", allow_hyphen_values = true, value_name = "T", value_parser = args::duration)]
    pub duration: f64,
    /// Also plot ε against time, nonlinear and linear (Fig. 3), to this SVG file.
    #[arg(long, value_name = "OUT.svg")]
    pub svg: Option<PathBuf>,
    /// Also write the series `t,nonlinear,linear` to this CSV file.
    #[arg(long, value_name = "OUT.csv")]
    pub csv: Option<PathBuf>,
}

/// Runs `settle`: the text or JSON to print.
pub fn run_settle(args: &SettleArgs) -> Result<String, CliError> {
    let model = load(&args.file, &args.chain, &mut Inputs::new())?;
    let report = settle(&model, args)?;
    json_or_text(args.json, &report, render_text)
}

/// Runs `release`, writing `--svg` and `--csv`: the text or JSON to print.
pub fn run_release(args: &ReleaseArgs) -> Result<String, CliError> {
    let mut inputs = Inputs::new();
    let model = load(&args.settle.file, &args.settle.chain, &mut inputs)?;
    let mut outputs = Outputs::new(&inputs);
    let svg = match &args.svg {
        Some(path) => Some(outputs.file("--svg", path)?),
        None => None,
    };
    let csv = match &args.csv {
        Some(path) => Some(outputs.file("--csv", path)?),
        None => None,
    };
    let report = release_joint(&model, args)?;
    if let Some(svg) = &svg {
        plots::write(&release_plot(&report), svg)?;
    }
    if let Some(csv) = &csv {
        csv.write(release_csv(&report).as_bytes())?;
        note(format_args!("wrote {}", csv.path().display()));
    }
    json_or_text(args.settle.json, &report, render_release)
}
