//! `swingarm settle` and `swingarm release`: how a free-swinging joint settles at one
//! configuration (Sec. 2.2, Eqs. 12–15) and the release experiment of Sec. 2.3 (Fig. 3),
//! on the numeric reference; text, JSON, CSV and a plot.

use std::fmt::Write as _;
use std::path::PathBuf;

use serde::Serialize;
use swingarm::dynamics::{
    Motor, Release, ReleaseOptions, Settling, oscillation_period, release, settling,
};
use swingarm::{Config, Joint};
use swingarm_codegen::model::Model;

use crate::eval;
use crate::plan::too_many;
use crate::plots::{self, Plot, Series};
use swingarm_bridge::{WithDof, reference, with_dof};

/// The longest release `release` simulates (s).
pub const MAX_RELEASE: f64 = 600.0;

/// The joint, configuration and motor a `settle` or `release` asks about, as written.
#[derive(Clone, Debug, PartialEq)]
pub struct SettleRequest {
    /// `--joint`: the free-swinging joint, from 1.
    pub joint: usize,
    /// `--q`: joint values, angle syntax.
    pub q: String,
    /// `--motor-inertia`: added to `M_ii` (kg·m²).
    pub motor_inertia: f64,
    /// `--motor-friction`: added to `V_ii` (N·m·s/rad).
    pub motor_friction: f64,
}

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

/// Eqs. 13–15 for `model` as `request` asks.
pub fn settle(model: &Model, request: &SettleRequest) -> Result<SettleReport, String> {
    let (q, motor) = check(model, request)?;
    let job = SettleJob {
        model,
        joint: request.joint,
        q: &q,
        motor,
    };
    with_dof(model.dof(), job).unwrap_or_else(|| Err(too_many(model)))
}

/// `--joint`, `--q` and the motor checked against `model`.
fn check(model: &Model, request: &SettleRequest) -> Result<(Vec<f64>, Motor), String> {
    let dof = model.dof();
    if !(1..=dof).contains(&request.joint) {
        return Err(format!(
            "error: --joint {} is not a joint of {}: give a joint from 1 to {dof}",
            request.joint, model.name
        ));
    }
    let q = eval::parse_angles("--q", &request.q).map_err(|why| format!("error: {why}"))?;
    if q.len() != dof {
        return Err(format!(
            "error: --q gives {} joint value(s) but {} has {dof} joints; give one value per joint",
            q.len(),
            model.name
        ));
    }
    let part = |argument: &str, value: f64| {
        if value.is_finite() && value >= 0.0 {
            Ok(value)
        } else {
            Err(format!(
                "error: {argument} {value} must be a finite number, zero or more"
            ))
        }
    };
    let motor = Motor {
        inertia: part("--motor-inertia", request.motor_inertia)?,
        friction: part("--motor-friction", request.motor_friction)?,
    };
    Ok((q, motor))
}

/// The runtime's error for joint `joint` at `--q`, as a message.
fn failed(joint: usize, why: impl std::fmt::Display) -> String {
    format!("error: joint {joint} at --q has no settling figures: {why}")
}

/// `settle`, once the joint count is a const generic.
struct SettleJob<'a> {
    model: &'a Model,
    joint: usize,
    q: &'a [f64],
    motor: Motor,
}

impl WithDof for SettleJob<'_> {
    type Output = Result<SettleReport, String>;

    fn run<const N: usize>(self) -> Result<SettleReport, String> {
        let arm = reference::<N>(self.model).ok_or_else(|| too_many(self.model))?;
        let joint = Joint::<N>::new(self.joint).ok_or_else(|| too_many(self.model))?;
        let q = Config::<N>::from_row_slice(self.q);
        let figures = settling(&arm, joint, &q, self.motor).map_err(|e| failed(self.joint, e))?;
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

/// What `release` asks for beyond the joint and configuration.
#[derive(Clone, Debug, PartialEq)]
pub struct ReleaseRequest {
    /// The joint, configuration (the other joints are held there) and motor.
    pub settle: SettleRequest,
    /// `--offset-deg`: where the joint is let go, from its equilibrium (degrees).
    pub offset_deg: f64,
    /// `--duration`: how long to simulate (s).
    pub duration: f64,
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

/// The release experiment for `model` as `request` asks.
pub fn release_joint(model: &Model, request: &ReleaseRequest) -> Result<ReleaseReport, String> {
    let (q, motor) = check(model, &request.settle)?;
    if !request.offset_deg.is_finite() {
        return Err(format!(
            "error: --offset-deg {} must be a finite angle in degrees",
            request.offset_deg
        ));
    }
    if !(request.duration > 0.0 && request.duration <= MAX_RELEASE) {
        return Err(format!(
            "error: --duration {} must be positive and at most {MAX_RELEASE} s",
            request.duration
        ));
    }
    let options = ReleaseOptions {
        duration: request.duration,
        motor,
        ..ReleaseOptions::default()
    };
    let job = ReleaseJob {
        model,
        joint: request.settle.joint,
        q: &q,
        offset: request.offset_deg.to_radians(),
        options,
    };
    with_dof(model.dof(), job).unwrap_or_else(|| Err(too_many(model)))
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
    type Output = Result<ReleaseReport, String>;

    fn run<const N: usize>(self) -> Result<ReleaseReport, String> {
        let arm = reference::<N>(self.model).ok_or_else(|| too_many(self.model))?;
        let joint = Joint::<N>::new(self.joint).ok_or_else(|| too_many(self.model))?;
        let q = Config::<N>::from_row_slice(self.q);
        let run: Release = release(&arm, joint, &q, self.offset, &self.options)
            .map_err(|e| failed(self.joint, e))?;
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
    /// The robot description (TOML).
    pub file: PathBuf,
    /// The free-swinging joint, numbered from 1.
    #[arg(long, allow_hyphen_values = true, value_name = "I")]
    pub joint: usize,
    /// The configuration q1,q2,…; angle syntax as for eval.
    #[arg(long, allow_hyphen_values = true, value_name = "Q1,Q2,…")]
    pub q: String,
    /// Inertia of a still-engaged motor, added to M_ii (kg·m²).
    #[arg(
        long,
        default_value_t = 0.0,
        allow_hyphen_values = true,
        value_name = "J"
    )]
    pub motor_inertia: f64,
    /// Viscous friction of a still-engaged motor, added to V_ii (N·m·s/rad).
    #[arg(
        long,
        default_value_t = 0.0,
        allow_hyphen_values = true,
        value_name = "F"
    )]
    pub motor_friction: f64,
    /// Print JSON instead of a list.
    #[arg(long)]
    pub json: bool,
}

impl SettleArgs {
    /// The request these arguments make.
    fn request(&self) -> SettleRequest {
        SettleRequest {
            joint: self.joint,
            q: self.q.clone(),
            motor_inertia: self.motor_inertia,
            motor_friction: self.motor_friction,
        }
    }
}

/// `swingarm release`'s arguments.
#[derive(Clone, Debug, PartialEq, clap::Args)]
pub struct ReleaseArgs {
    /// The joint, the configuration the other joints are held at, the motor, `--json`.
    #[command(flatten)]
    pub settle: SettleArgs,
    /// Where the joint is let go, from its equilibrium (degrees; Sec. 2.3 used 25).
    #[arg(
        long,
        default_value_t = 25.0,
        allow_hyphen_values = true,
        value_name = "DEG"
    )]
    pub offset_deg: f64,
    /// How long to simulate (s).
    #[arg(
        long,
        default_value_t = 10.0,
        allow_hyphen_values = true,
        value_name = "T"
    )]
    pub duration: f64,
    /// Also plot ε against time, nonlinear and linear (Fig. 3), to this SVG file.
    #[arg(long, value_name = "OUT.svg")]
    pub svg: Option<PathBuf>,
    /// Also write the series `t,nonlinear,linear` to this CSV file.
    #[arg(long, value_name = "OUT.csv")]
    pub csv: Option<PathBuf>,
}

/// Pretty JSON with a final newline.
fn json(value: &impl Serialize) -> Result<String, String> {
    serde_json::to_string_pretty(value)
        .map(|text| text + "\n")
        .map_err(|why| format!("error: {why}"))
}

/// Runs `settle` on `model`: the text or JSON to print.
pub fn run_settle(model: &Model, args: &SettleArgs) -> Result<String, String> {
    let report = settle(model, &args.request())?;
    if args.json {
        json(&report)
    } else {
        Ok(render_text(&report))
    }
}

/// Runs `release` on `model`, writing `--svg` and `--csv`: the text or JSON to print,
/// and the paths written.
pub fn run_release(model: &Model, args: &ReleaseArgs) -> Result<(String, Vec<PathBuf>), String> {
    let request = ReleaseRequest {
        settle: args.settle.request(),
        offset_deg: args.offset_deg,
        duration: args.duration,
    };
    let report = release_joint(model, &request)?;
    let mut written = Vec::new();
    if let Some(path) = &args.svg {
        plots::write(&release_plot(&report), path, "--svg")?;
        written.push(path.clone());
    }
    if let Some(path) = &args.csv {
        std::fs::write(path, release_csv(&report))
            .map_err(|why| format!("error: --csv: cannot write {}: {why}", path.display()))?;
        written.push(path.clone());
    }
    let text = if args.settle.json {
        json(&report)?
    } else {
        render_release(&report)
    };
    Ok((text, written))
}
