//! `swingarm`: the command line of the swingarm kinematics compiler. Parses the
//! arguments, runs the command, prints its result on stdout and, in one place, its error
//! on stderr; exit status 0, 1 (an error) or 2 (arguments that do not fit).

use std::io::{self, Write};
use std::process::ExitCode;

use clap::error::ErrorKind;
use clap::{Parser, Subcommand};
use swingarm_cli::{
    CliError, compile, eval, formulas, identify, inertial, inspect, plan, ranges, reach, report,
    scenario, settle, table, trace, workspace,
};

/// Kinematics for robot arms that keep working after a joint fails: compile a robot
/// description to Rust, evaluate its swing angles, and analyse its failures (ranges,
/// tables, plans, workspaces, dynamics, a controller).
#[derive(Parser)]
#[command(name = "swingarm", version)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Evaluate every joint's swing angle, gradient and Hessian, and the hand pose.
    Eval(eval::EvalArgs),
    /// Print each joint's swing angle and gradient in closed form, as the paper writes them.
    Formulas(formulas::FormulasArgs),
    /// Print a URDF's kinematic tree (links, masses, joints, limits, leaves) to choose a chain.
    Inspect(inspect::InspectArgs),
    /// Compile a description to Rust implementing the runtime's traits.
    Compile(compile::CompileArgs),
    /// After a joint fails locked, reach a hand target by switching its brake (Fig. 5):
    /// zero its swing angle, release, move it free-swinging to a lock value, lock, approach.
    Plan(plan::PlanArgs),
    /// Trace a straight hand line with a failed joint locked or free-swinging (Sec. 6.1.3).
    Trace(trace::TraceArgs),
    /// The settling figures of a free-swinging joint at a configuration (Eqs. 13–15).
    Settle(settle::SettleArgs),
    /// Let a joint go from an offset, the others held (Sec. 2.3, Fig. 3): Eq. 9 and Eq. 12.
    Release(settle::ReleaseArgs),
    /// Every joint's post-failure range K_i (Sec. 5.1), as the paper's Table 5, with the
    /// configurations that attain each segment end.
    Ranges(ranges::RangesArgs),
    /// Tabulate a configuration for every 1° bin of every K_i (Sec. 5.2) and write the
    /// table to a file; prints the coverage.
    Table(table::TableArgs),
    /// Print the tabulated configuration placing a failed joint nearest a value.
    Lookup(table::LookupArgs),
    /// The guaranteed post-failure workspaces of a planar arm (Fig. 4): free-swinging,
    /// locking and switching, per joint and for any joint.
    Workspace(workspace::WorkspaceArgs),
    /// After joint I fails, whether the hand still reaches a target: locked (at which lock
    /// values), free-swinging, switching (with a plan); else the nearest reachable point.
    Reach(reach::ReachArgs),
    /// Write the paper's results for each description (the bundled robots by default):
    /// formulas, ranges, tables, workspaces, and a Markdown summary.
    Report(report::ReportArgs),
    /// The smallest change of an inertial parameter (a payload's or a link's mass or centre
    /// of mass) that makes a joint's K_i non-empty, or gives it a width.
    Design(inertial::DesignArgs),
    /// Fit the links' masses and centres of mass to static poses (q, τ) by least squares
    /// and write the corrected description.
    Identify(identify::IdentifyArgs),
    /// Run a bundled scenario: a controller at 1 kHz on generated code, a joint failing on
    /// the way, braking and switching to finish the task; prints its timeline.
    Scenario(scenario::ScenarioArgs),
}

impl Command {
    /// Runs the command: what to print on stdout.
    fn run(&self) -> Result<String, CliError> {
        match self {
            Command::Eval(args) => eval::run(args),
            Command::Formulas(args) => formulas::run(args),
            Command::Inspect(args) => inspect::run(args),
            Command::Compile(args) => compile::run(args),
            Command::Plan(args) => plan::run(args),
            Command::Trace(args) => trace::run(args),
            Command::Settle(args) => settle::run_settle(args),
            Command::Release(args) => settle::run_release(args),
            Command::Ranges(args) => ranges::run(args),
            Command::Table(args) => table::run_table(args),
            Command::Lookup(args) => table::run_lookup(args),
            Command::Workspace(args) => workspace::run(args),
            Command::Reach(args) => reach::run(args),
            Command::Report(args) => report::run(args),
            Command::Scenario(args) => scenario::run_command(args),
            Command::Design(args) => inertial::run_design(args),
            Command::Identify(args) => identify::run(args),
        }
    }
}

fn main() -> ExitCode {
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        Err(error) => return usage(&error),
    };
    match cli.command.run().and_then(|text| print(&text)) {
        Ok(()) => ExitCode::SUCCESS,
        Err(error) => fail(&error),
    }
}

/// Prints `text` on stdout. A reader that has gone (`swingarm ranges … | head`) ends
/// the run quietly, as Unix tools do; any other failure is an error.
fn print(text: &str) -> Result<(), CliError> {
    let mut stdout = io::stdout().lock();
    match stdout
        .write_all(text.as_bytes())
        .and_then(|()| stdout.flush())
    {
        Err(error) if error.kind() != io::ErrorKind::BrokenPipe => Err(CliError::Stdout(error)),
        _ => Ok(()),
    }
}

/// The one place an error is printed: a description's diagnostics as they are
/// (`FILE:LINE:COLUMN: error: …`), anything else as `error: …`.
fn fail(error: &CliError) -> ExitCode {
    let text = match error {
        CliError::Description(errors) => errors.to_string(),
        other => format!("error: {other}"),
    };
    swingarm_cli::note(text);
    ExitCode::from(error.exit_code())
}

/// Clap's help and version on stdout (exit 0), its usage errors on stderr (exit 2).
fn usage(error: &clap::Error) -> ExitCode {
    let text = error.render().to_string();
    match error.kind() {
        ErrorKind::DisplayHelp | ErrorKind::DisplayVersion => match print(&text) {
            Ok(()) => ExitCode::SUCCESS,
            Err(error) => fail(&error),
        },
        _ => {
            let _ = io::stderr().write_all(text.as_bytes());
            ExitCode::from(2)
        }
    }
}
