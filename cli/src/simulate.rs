//! `swingarm trace --dynamics`: the settling figures (Eqs. 13–15) along a traced path, and
//! Eq. 9 simulated with the failed joint passive while the healthy joints track the trace
//! (Sec. 6.1.3, Figs. 6 and 7); JSON additions, CSV files and the two plots.

use std::fmt::Write as _;
use std::path::Path;

use serde::Serialize;
use swingarm::dynamics::{
    JointSpline, Motor, SimulationOptions, Tracking, oscillation_period, settling, track,
};
use swingarm::trajectory::Sample;
use swingarm::{Joint, Reference};

use crate::files::{FileError, Output, Outputs};
use crate::plots::{self, Aspect, Plot, Series};
use crate::{CliError, note};

/// What the trace's dynamics add to its JSON (flattened into it).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct TraceDynamics {
    /// The smallest and largest `ζ` along the path (Eq. 13).
    pub zeta_range: [f64; 2],
    /// The smallest and largest `ω_n` along the path (rad/s, Eq. 14).
    pub omega_n_range: [f64; 2],
    /// The largest `|q_i − q_i^kinematic|` simulated for the trace's duration (rad; Fig. 6).
    pub max_joint_error: f64,
    /// The largest hand error simulated for the trace's duration (m; Fig. 7).
    pub max_hand_error: f64,
    /// One entry per `--durations` value, when given, in the order given.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub simulations: Option<Vec<SimulationReport>>,
}

/// One simulation's maxima.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct SimulationReport {
    /// The trajectory's duration (s).
    pub duration: f64,
    /// The largest `|q_i − q_i^kinematic|` (rad).
    pub max_joint_error: f64,
    /// The largest hand error (m).
    pub max_hand_error: f64,
    /// The failed joint's oscillation period after the stop (s); `null` without three
    /// zero crossings.
    pub period: Option<f64>,
}

/// One simulation's time series, for the CSV files and the plots.
#[derive(Clone, Debug, PartialEq)]
pub struct Run {
    /// Its maxima.
    pub report: SimulationReport,
    /// Sample times (s).
    pub time: Vec<f64>,
    /// The simulated configurations (rad).
    pub q: Vec<Vec<f64>>,
    /// The failed joint's error against the kinematic prediction (rad).
    pub failed_error: Vec<f64>,
    /// The simulated hand (m).
    pub hand: Vec<[f64; 3]>,
    /// The kinematic trajectory's hand (m).
    pub planned: Vec<[f64; 3]>,
}

/// The step, settling time and sampling of every simulation: a 4 ms RK4 step is far
/// inside the stability limit of the 10 rad/s feedback and the ~3 rad/s swing (its error
/// ∝ (ω dt)⁴ per cycle), 8 s after the stop show the settling, samples every 20 ms.
fn options() -> SimulationOptions {
    SimulationOptions {
        step: 4e-3,
        settle: 8.0,
        record_interval: 0.02,
        ..SimulationOptions::default()
    }
}

/// The durations simulated: the trace's own and each of `durations`, sorted, once each.
pub fn simulated(duration: f64, durations: Option<&[f64]>) -> Vec<f64> {
    let mut wanted: Vec<f64> = durations.unwrap_or_default().to_vec();
    if !wanted.contains(&duration) {
        wanted.push(duration);
    }
    wanted.sort_by(f64::total_cmp);
    wanted
}

/// The dynamics of a free-swinging trace: `samples` traced in `duration` seconds, then
/// simulated for `duration` and each of `durations` (the same path, its times rescaled:
/// the trapezoid's progress depends on `t / T` only). The runs come back sorted by
/// duration.
pub fn dynamics<const N: usize>(
    arm: &Reference<N>,
    joint: Joint<N>,
    samples: &[Sample<N>],
    duration: f64,
    durations: Option<&[f64]>,
) -> Result<(TraceDynamics, Vec<Run>), CliError> {
    let mut zeta = [f64::INFINITY, f64::NEG_INFINITY];
    let mut omega = zeta;
    for sample in samples {
        let figures =
            settling(arm, joint, &sample.q, Motor::NONE).map_err(|source| CliError::Dynamics {
                context: format!("--dynamics: no settling figures at t = {:.3} s", sample.t),
                source,
            })?;
        zeta = [
            zeta[0].min(figures.damping_ratio),
            zeta[1].max(figures.damping_ratio),
        ];
        omega = [
            omega[0].min(figures.natural_frequency),
            omega[1].max(figures.natural_frequency),
        ];
    }
    let wanted = simulated(duration, durations);
    let runs = std::thread::scope(|scope| {
        let handles: Vec<_> = wanted
            .iter()
            .map(|&t| scope.spawn(move || simulate(arm, joint, samples, duration, t)))
            .collect();
        handles
            .into_iter()
            .map(|handle| {
                handle
                    .join()
                    .unwrap_or_else(|panic| std::panic::resume_unwind(panic))
            })
            .collect::<Result<Vec<Run>, CliError>>()
    })?;
    let report_of = |t: f64| runs.iter().find(|run| run.report.duration == t);
    let own =
        report_of(duration).ok_or(CliError::Internal("the trace's own simulation is missing"))?;
    let (max_joint_error, max_hand_error) = (own.report.max_joint_error, own.report.max_hand_error);
    let simulations = durations.map(|list| {
        list.iter()
            .filter_map(|&t| report_of(t).map(|run| run.report.clone()))
            .collect()
    });
    let report = TraceDynamics {
        zeta_range: zeta,
        omega_n_range: omega,
        max_joint_error,
        max_hand_error,
        simulations,
    };
    Ok((report, runs))
}

/// One simulation of the trace, its times scaled from `traced` to `duration` seconds.
fn simulate<const N: usize>(
    arm: &Reference<N>,
    joint: Joint<N>,
    samples: &[Sample<N>],
    traced: f64,
    duration: f64,
) -> Result<Run, CliError> {
    let scale = duration / traced;
    let scaled: Vec<Sample<N>> = samples
        .iter()
        .map(|s| Sample {
            t: s.t * scale,
            ..*s
        })
        .collect();
    let fail = |source| CliError::Dynamics {
        context: format!("--dynamics: simulating {duration} s failed"),
        source,
    };
    let spline = JointSpline::from_samples(&scaled).map_err(fail)?;
    let run: Tracking<N> = track(arm, joint, &spline, &options()).map_err(fail)?;
    Ok(Run {
        report: SimulationReport {
            duration,
            max_joint_error: run.max_failed_error,
            max_hand_error: run.max_hand_error,
            period: oscillation_period(&run.time, &run.failed_error, run.duration),
        },
        q: run.q.iter().map(|q| q.iter().copied().collect()).collect(),
        hand: run.hand.iter().map(|&h| h.into()).collect(),
        planned: run.planned_hand.iter().map(|&h| h.into()).collect(),
        time: run.time,
        failed_error: run.failed_error,
    })
}

/// A run as CSV: `t,q1,…,qn,failed_error,hand_x,hand_y,hand_z,planned_x,planned_y,planned_z`.
pub fn csv(run: &Run) -> String {
    let dof = run.q.first().map_or(0, Vec::len);
    let mut out = String::from("t");
    for k in 1..=dof {
        let _ = write!(out, ",q{k}");
    }
    out.push_str(",failed_error,hand_x,hand_y,hand_z,planned_x,planned_y,planned_z\n");
    for (k, t) in run.time.iter().enumerate() {
        let _ = write!(out, "{t}");
        let hands = run.hand[k].iter().chain(&run.planned[k]);
        let row = run.q[k].iter().chain([&run.failed_error[k]]).chain(hands);
        for value in row {
            let _ = write!(out, ",{value}");
        }
        out.push('\n');
    }
    out
}

/// The file name of a run's CSV: `trace_T{duration}s.csv`.
pub fn csv_name(duration: f64) -> String {
    format!("trace_T{duration}s.csv")
}

/// Fig. 6: the failed joint's error against time, one line per duration.
pub fn error_plot(robot: &str, joint: usize, runs: &[Run]) -> Plot {
    Plot {
        title: format!("{robot}: joint {joint} free-swinging, simulated"),
        x_label: "t (s)".into(),
        y_label: format!("q{joint} − q{joint} kinematic (rad)"),
        series: runs
            .iter()
            .map(|run| Series {
                label: format!("{} s trajectory", run.report.duration),
                points: run
                    .time
                    .iter()
                    .copied()
                    .zip(run.failed_error.iter().copied())
                    .collect(),
                reference: false,
            })
            .collect(),
        caption: format!(
            "Fig. 6: joint {joint}'s error against the kinematic prediction (Eq. 9 with τ{joint} = 0, the healthy joints tracking the trace), until 8 s after the stop"
        ),
        aspect: Aspect::Free,
    }
}

/// Fig. 7: the planned hand path and the simulated ones, the maximum error of each.
pub fn hand_plot(robot: &str, joint: usize, runs: &[Run]) -> Plot {
    let path = |points: &[[f64; 3]]| points.iter().map(|p| (p[0], p[1])).collect();
    let planned = runs.first().map(|run| Series {
        label: "planned".into(),
        points: path(&run.planned),
        reference: true,
    });
    let simulated = runs.iter().map(|run| Series {
        label: format!(
            "{} s: max error {:.4} m",
            run.report.duration, run.report.max_hand_error
        ),
        points: path(&run.hand),
        reference: false,
    });
    Plot {
        title: format!("{robot}: hand path, joint {joint} free-swinging"),
        x_label: "x (m)".into(),
        y_label: "y (m)".into(),
        series: planned.into_iter().chain(simulated).collect(),
        caption: "Fig. 7: the planned hand path (dashed) and the simulated ones, at one scale on both axes; the errors include both components".into(),
        aspect: Aspect::Equal,
    }
}

/// The files the dynamics write, planned before anything is computed.
#[derive(Clone, Debug)]
pub struct DynamicsFiles {
    /// Figs. 6 and 7 beside the drawing (`STEM_error.svg`, `STEM_hand.svg`).
    plots: Option<[Output; 2]>,
    /// One CSV per simulated duration, in the order of [`simulated`].
    csv: Vec<Output>,
}

impl DynamicsFiles {
    /// Plans `--svg`'s two plots beside `svg` and, for each of `durations` (as
    /// [`simulated`] lists them), a CSV in the folder `csv`.
    pub fn plan(
        outputs: &mut Outputs<'_>,
        svg: Option<&Path>,
        csv: Option<&Path>,
        durations: &[f64],
    ) -> Result<DynamicsFiles, FileError> {
        let plots = match svg {
            Some(svg) => {
                let stem = svg
                    .file_stem()
                    .map_or_else(|| "trace".into(), |s| s.to_string_lossy());
                let beside = |suffix: &str| svg.with_file_name(format!("{stem}{suffix}"));
                Some([
                    outputs.file("--svg", &beside("_error.svg"))?,
                    outputs.file("--svg", &beside("_hand.svg"))?,
                ])
            }
            None => None,
        };
        let mut files = Vec::new();
        if let Some(dir) = csv {
            outputs.folder("--csv", dir)?;
            for &duration in durations {
                files.push(outputs.created("--csv", &dir.join(csv_name(duration)))?);
            }
        }
        Ok(DynamicsFiles { plots, csv: files })
    }

    /// Writes the plots of Figs. 6 and 7 and one CSV per run (`runs` as [`dynamics`]
    /// returns them), saying so on stderr.
    pub fn write(&self, robot: &str, joint: usize, runs: &[Run]) -> Result<(), CliError> {
        if let Some([error, hand]) = &self.plots {
            plots::write(&error_plot(robot, joint, runs), error)?;
            plots::write(&hand_plot(robot, joint, runs), hand)?;
        }
        for (run, output) in runs.iter().zip(&self.csv) {
            output.write(csv(run).as_bytes())?;
            note(format_args!("wrote {}", output.path().display()));
        }
        Ok(())
    }
}

/// The dynamics as a person reads them, after the trace's table.
pub fn render_text(dynamics: &TraceDynamics, duration: f64) -> String {
    let mut out = String::new();
    let [z0, z1] = dynamics.zeta_range;
    let [w0, w1] = dynamics.omega_n_range;
    let _ = writeln!(
        out,
        "\nalong the path: ζ from {z0:.4} to {z1:.4}, ω_n from {w0:.4} to {w1:.4} rad/s (Eqs. 13–14)"
    );
    let _ = writeln!(
        out,
        "simulated (Eq. 9), {duration} s: max joint error {:.3e} rad, max hand error {:.3e} m",
        dynamics.max_joint_error, dynamics.max_hand_error
    );
    for run in dynamics.simulations.iter().flatten() {
        let period = run
            .period
            .map_or_else(|| "none".into(), |p| format!("{p:.3} s"));
        let _ = writeln!(
            out,
            "{:>8} s: max joint error {:.3e} rad, max hand error {:.3e} m, period after the stop {period}",
            run.duration, run.max_joint_error, run.max_hand_error
        );
    }
    out
}
