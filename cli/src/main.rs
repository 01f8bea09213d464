//! `swingarm`: the command line of the swingarm kinematics compiler.

use std::path::{Path, PathBuf};
use std::process::ExitCode;

use clap::{Parser, Subcommand};
use swingarm_cli::draw::{self, Drawing};
use swingarm_cli::eval;
use swingarm_cli::plan::{self, PlanRequest};
use swingarm_cli::trace::{self, TraceMode, TraceRequest};
use swingarm_codegen::model::Model;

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
        /// Also draw about five configurations and the hand's path to this SVG file.
        #[arg(long, value_name = "OUT.svg")]
        svg: Option<PathBuf>,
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
            if json {
                to_json(&report)
            } else {
                Ok(eval::render_text(&report))
            }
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
            if json {
                to_json(&outcome.report)
            } else {
                Ok(plan::render_text(&outcome.report))
            }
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
        } => {
            let model = load(&file)?;
            let request = TraceRequest {
                failed,
                mode,
                start,
                to,
                duration,
                steps,
            };
            let outcome = trace::trace(&model, &request)?;
            draw_to(&outcome.drawing, svg.as_deref())?;
            if json {
                to_json(&outcome.report)
            } else {
                Ok(trace::render_text(&outcome.report))
            }
        }
    }
}

/// Loads and validates a description, printing its warnings.
fn load(file: &Path) -> Result<Model, String> {
    let described = swingarm_codegen::load(file).map_err(|errors| errors.to_string())?;
    for warning in &described.warnings {
        eprintln!("{warning}");
    }
    Ok(described.model)
}

/// Pretty JSON with a final newline.
fn to_json(value: &impl serde::Serialize) -> Result<String, String> {
    serde_json::to_string_pretty(value)
        .map(|text| text + "\n")
        .map_err(|why| format!("error: {why}"))
}

/// Writes the drawing when `--svg` asked for it and says where on stderr.
fn draw_to(drawing: &Drawing, svg: Option<&Path>) -> Result<(), String> {
    if let Some(path) = svg {
        draw::write(drawing, path)?;
        eprintln!("wrote {}", path.display());
    }
    Ok(())
}
