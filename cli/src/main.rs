//! `swingarm`: the command line of the swingarm kinematics compiler.

use std::path::PathBuf;
use std::process::ExitCode;

use clap::{Parser, Subcommand};
use swingarm_cli::eval;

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
            let described = swingarm_codegen::load(&file).map_err(|errors| errors.to_string())?;
            for warning in &described.warnings {
                eprintln!("{warning}");
            }
            swingarm_cli::formulas::render(&described.model, joint, latex)
        }
        Command::Eval { file, q, json } => {
            let described = swingarm_codegen::load(&file).map_err(|errors| errors.to_string())?;
            for warning in &described.warnings {
                eprintln!("{warning}");
            }
            let q = eval::parse_q(&q).map_err(|why| format!("error: {why}"))?;
            let report =
                eval::evaluate(&described.model, &q).map_err(|why| format!("error: {why}"))?;
            if json {
                serde_json::to_string_pretty(&report)
                    .map(|text| text + "\n")
                    .map_err(|why| format!("error: {why}"))
            } else {
                Ok(eval::render_text(&report))
            }
        }
    }
}
