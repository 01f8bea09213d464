//! `swingarm`: the command line of the swingarm kinematics compiler.

use std::path::{Path, PathBuf};
use std::process::ExitCode;

use clap::{Parser, Subcommand};
use swingarm_cli::draw::{self, Drawing};
use swingarm_cli::eval;
use swingarm_cli::plan::{self, PlanRequest};
use swingarm_cli::ranges;
use swingarm_cli::settle;
use swingarm_cli::table::{self, LookupRequest};
use swingarm_cli::trace::{self, TraceMode, TraceRequest};
use swingarm_cli::{load, to_json};

/// Kinematics for robot arms that keep working after a joint fails.
#[derive(Parser)]
#[command(name = "swingarm", version, about)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Evaluate every joint's swing angle, gradient and Hessian, and the hand pose.
    Eval {
        /// The robot description (TOML).
        file: PathBuf,
        /// Joint values q1,q2,… in radians; exact forms such as 3pi/4 or 90deg work too.
        #[arg(long, allow_hyphen_values = true, value_name = "Q1,Q2,…")]
        q: String,
        /// Print JSON instead of a table.
        #[arg(long)]
        json: bool,
    },
    /// Print each joint's swing angle and gradient in closed form, as the paper writes them.
    Formulas {
        /// The robot description (TOML).
        file: PathBuf,
        /// Only this joint (numbered from 1).
        #[arg(long)]
        joint: Option<usize>,
        /// LaTeX instead of text.
        #[arg(long)]
        latex: bool,
    },
    /// Compile a description to Rust implementing the runtime's traits.
    Compile {
        /// The robot description (TOML).
        file: PathBuf,
        /// Where to write the source file (standard output if absent).
        #[arg(short, long, value_name = "OUT.rs")]
        output: Option<PathBuf>,
        /// Print the line count and each entry point's operation counts to stderr.
        #[arg(long)]
        stats: bool,
    },
    /// After a joint fails locked, reach a hand target by switching its brake (Fig. 5):
    /// zero its swing angle, release, move it free-swinging to a lock value, lock, approach.
    Plan {
        /// The robot description (TOML).
        file: PathBuf,
        /// The failed joint, numbered from 1.
        #[arg(long, allow_hyphen_values = true, value_name = "I")]
        failed: usize,
        /// The configuration when it failed, q1,q2,…; angle syntax as for eval.
        #[arg(long, allow_hyphen_values = true, value_name = "Q1,Q2,…")]
        start: String,
        /// The hand target x,y or x,y,z in metres (z defaults to 0).
        #[arg(long, allow_hyphen_values = true, value_name = "X,Y[,Z]")]
        target: String,
        /// The diagonal of the joint-rate weight W (default all 1; Fig. 5 uses 9,4,1).
        #[arg(long, allow_hyphen_values = true, value_name = "W1,W2,…")]
        weights: Option<String>,
        /// Lock the failed joint at exactly this value.
        #[arg(
            long,
            allow_hyphen_values = true,
            value_name = "L",
            conflicts_with = "lock_range"
        )]
        lock: Option<String>,
        /// Choose the lock value in LO,HI (default: the joint's limits, or -pi,pi when free).
        #[arg(long, allow_hyphen_values = true, value_name = "LO,HI")]
        lock_range: Option<String>,
        /// Print JSON instead of a report.
        #[arg(long)]
        json: bool,
        /// Also draw three configurations of each step to this SVG file.
        #[arg(long, value_name = "OUT.svg")]
        svg: Option<PathBuf>,
    },
    /// Trace a straight hand line with a failed joint locked or free-swinging (Sec. 6.1.3).
    Trace {
        /// The robot description (TOML).
        file: PathBuf,
        /// The failed joint, numbered from 1.
        #[arg(long, allow_hyphen_values = true, value_name = "I")]
        failed: usize,
        /// How the failed joint moves: locked at its start value, or free-swinging.
        #[arg(long, value_enum)]
        mode: TraceMode,
        /// The start configuration q1,q2,…; free-swinging, it is settled first.
        #[arg(long, allow_hyphen_values = true, value_name = "Q1,Q2,…")]
        start: String,
        /// The line's end x,y or x,y,z in metres; it starts at the start's hand.
        #[arg(long, allow_hyphen_values = true, value_name = "X,Y[,Z]")]
        to: String,
        /// Duration in seconds (trapezoidal profile, 20 % speed-up and slow-down).
        #[arg(
            long,
            default_value_t = 8.0,
            allow_hyphen_values = true,
            value_name = "T"
        )]
        duration: f64,
        /// Number of equal time steps.
        #[arg(
            long,
            default_value_t = 200,
            allow_hyphen_values = true,
            value_name = "N"
        )]
        steps: usize,
        /// Print JSON instead of a table.
        #[arg(long)]
        json: bool,
        /// Also draw about five configurations and the hand's path to this SVG file
        /// (with --dynamics, Figs. 6 and 7 beside it as OUT_error.svg and OUT_hand.svg).
        #[arg(long, value_name = "OUT.svg")]
        svg: Option<PathBuf>,
        /// Free-swinging only: also the settling figures along the path (Eqs. 13–14) and
        /// Eq. 9 simulated with the failed joint passive (Figs. 6 and 7).
        #[arg(long)]
        dynamics: bool,
        /// With --dynamics, also simulate these trajectory durations in seconds.
        #[arg(long, requires = "dynamics", value_name = "T1,T2,…")]
        durations: Option<String>,
        /// With --dynamics, write one CSV per simulation into this directory.
        #[arg(long, requires = "dynamics", value_name = "DIR")]
        csv: Option<PathBuf>,
    },
    /// The settling figures of a free-swinging joint at a configuration (Eqs. 13–15).
    Settle(settle::SettleArgs),
    /// Let a joint go from an offset, the others held (Sec. 2.3, Fig. 3): Eq. 9 and Eq. 12.
    Release(settle::ReleaseArgs),
    /// Every joint's post-failure range K_i (Sec. 5.1), as the paper's Table 5, with the
    /// configurations that attain each segment end.
    Ranges {
        /// The robot description (TOML).
        file: PathBuf,
        /// Print JSON instead of a table.
        #[arg(long)]
        json: bool,
    },
    /// Tabulate a configuration for every 1° bin of every K_i (Sec. 5.2) and write the
    /// table to a file; prints the coverage.
    Table {
        /// The robot description (TOML).
        file: PathBuf,
        /// Where to write the table.
        #[arg(short, long, value_name = "OUT")]
        output: PathBuf,
        /// The robot name the table records (default: the description's name).
        #[arg(long, value_name = "NAME")]
        robot_name: Option<String>,
    },
    /// The guaranteed post-failure workspaces of a planar arm (Fig. 4): free-swinging,
    /// locking and switching, per joint and for any joint.
    Workspace {
        /// The robot description (TOML) of a planar arm.
        file: PathBuf,
        /// Print JSON instead of a table.
        #[arg(long)]
        json: bool,
        /// Also draw the regions as SVG (like Fig. 4).
        #[arg(long, value_name = "OUT.svg")]
        svg: Option<PathBuf>,
    },
    /// Write the paper's results for each description (the bundled robots by default):
    /// formulas, ranges, tables, workspaces, and a Markdown summary.
    Report {
        /// Robot descriptions (TOML); none means the bundled robots.
        files: Vec<PathBuf>,
        /// The folder to write (created if needed).
        #[arg(short, long, value_name = "DIR", default_value = "report")]
        output: PathBuf,
    },
    /// Run a bundled scenario: a controller at 1 kHz on generated code, a joint failing on
    /// the way, braking and switching to finish the task; prints its timeline.
    Scenario {
        /// planar-fig5, planar-line or k1207i-joint2.
        name: String,
        /// Print JSON instead of a timeline.
        #[arg(long)]
        json: bool,
        /// Also plot the timeline to this SVG file, and the arm beside it (OUT_arm.svg).
        #[arg(long, value_name = "OUT.svg")]
        svg: Option<PathBuf>,
    },
    /// Print the tabulated configuration placing a failed joint nearest a value.
    Lookup {
        /// The table file written by `swingarm table`.
        table: PathBuf,
        /// The robot description (TOML) the table was built from.
        #[arg(long, value_name = "FILE")]
        description: PathBuf,
        /// The failed joint, numbered from 1.
        #[arg(long, allow_hyphen_values = true, value_name = "I")]
        joint: usize,
        /// The joint value wanted; angle syntax as for eval (-2.1, -120deg, -2pi/3).
        #[arg(long, allow_hyphen_values = true, value_name = "X")]
        value: String,
        /// Print JSON instead of a report.
        #[arg(long)]
        json: bool,
    },
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    match run(cli.command) {
        Ok(text) => {
            print!("{text}");
            ExitCode::SUCCESS
        }
        Err(message) => {
            eprintln!("{message}");
            ExitCode::FAILURE
        }
    }
}

fn run(command: Command) -> Result<String, String> {
    match command {
        Command::Compile {
            file,
            output,
            stats,
        } => swingarm_cli::compile::compile(&file, output.as_deref(), stats),
        Command::Formulas { file, joint, latex } => {
            swingarm_cli::formulas::render(&load(&file)?, joint, latex)
        }
        Command::Eval { file, q, json } => {
            let model = load(&file)?;
            let q = eval::parse_q(&q).map_err(|why| format!("error: {why}"))?;
            let report = eval::evaluate(&model, &q).map_err(|why| format!("error: {why}"))?;
            json_or_text(json, &report, eval::render_text)
        }
        Command::Plan {
            file,
            failed,
            start,
            target,
            weights,
            lock,
            lock_range,
            json,
            svg,
        } => {
            let model = load(&file)?;
            let request = PlanRequest {
                failed,
                start,
                target,
                weights,
                lock,
                lock_range,
            };
            let outcome = plan::plan(&model, &request)?;
            draw_to(&outcome.drawing, svg.as_deref())?;
            json_or_text(json, &outcome.report, plan::render_text)
        }
        Command::Trace {
            file,
            failed,
            mode,
            start,
            to,
            duration,
            steps,
            json,
            svg,
            dynamics,
            durations,
            csv,
        } => {
            let model = load(&file)?;
            let request = TraceRequest {
                failed,
                mode,
                start,
                to,
                duration,
                steps,
                dynamics,
                durations,
            };
            let outcome = trace::trace(&model, &request)?;
            draw_to(&outcome.drawing, svg.as_deref())?;
            wrote(&trace::write_dynamics(
                &outcome,
                svg.as_deref(),
                csv.as_deref(),
            )?);
            json_or_text(json, &outcome.report, trace::render_text)
        }
        Command::Settle(args) => settle::run_settle(&load(&args.file)?, &args),
        Command::Release(args) => {
            let (text, written) = settle::run_release(&load(&args.settle.file)?, &args)?;
            wrote(&written);
            Ok(text)
        }
        Command::Workspace { file, json, svg } => {
            let report = swingarm_cli::workspace::compute(&load(&file)?, svg.is_some())?;
            if let (Some(path), Some(picture)) = (&svg, &report.svg) {
                std::fs::write(path, picture)
                    .map_err(|why| format!("error: cannot write {}: {why}", path.display()))?;
                eprintln!("wrote {}", path.display());
            }
            json_or_text(json, &report, swingarm_cli::workspace::render_text)
        }
        Command::Scenario { name, json, svg } => {
            let outcome = swingarm_cli::scenario::run(&name)?;
            if let Some(path) = &svg {
                wrote(&swingarm_cli::scenario::write(&outcome, path)?);
            }
            json_or_text(json, &outcome.report, swingarm_cli::scenario::render_text)
        }
        Command::Report { files, output } => swingarm_cli::report::report(&files, &output),
        Command::Ranges { file, json } => {
            let report = ranges::ranges(&load(&file)?)?;
            json_or_text(json, &report, ranges::render_text)
        }
        Command::Table {
            file,
            output,
            robot_name,
        } => {
            let coverage = table::table(&load(&file)?, &output, robot_name.as_deref())?;
            eprintln!("wrote {}", output.display());
            Ok(table::render_coverage(&coverage))
        }
        Command::Lookup {
            table,
            description,
            joint,
            value,
            json,
        } => {
            let model = load(&description)?;
            let request = LookupRequest {
                table,
                description,
                joint,
                value,
            };
            let report = table::lookup(&model, &request)?;
            json_or_text(json, &report, table::render_lookup)
        }
    }
}

/// `report` as JSON when `json` is set, else as `text` renders it.
fn json_or_text<T: serde::Serialize>(
    json: bool,
    report: &T,
    text: impl FnOnce(&T) -> String,
) -> Result<String, String> {
    if json {
        to_json(report)
    } else {
        Ok(text(report))
    }
}

/// Writes the drawing when `--svg` asked for it and says where on stderr.
fn draw_to(drawing: &Drawing, svg: Option<&Path>) -> Result<(), String> {
    if let Some(path) = svg {
        draw::write(drawing, path)?;
        eprintln!("wrote {}", path.display());
    }
    Ok(())
}

/// Says on stderr which files were written.
fn wrote(paths: &[PathBuf]) {
    for path in paths {
        eprintln!("wrote {}", path.display());
    }
}
