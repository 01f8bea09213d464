//! Why a command failed, as a type: every library error wrapped with its context, and the
//! exit status each kind earns. `main` prints it, once, as `error: …`.

use std::path::PathBuf;

use swingarm::control::scenario::ScenarioError;
use swingarm::dynamics::DynamicsError;
use swingarm::failure::FailureError;
use swingarm::plan::PlanError;
use swingarm::ranges::RangeError;
use swingarm::table::TableError;
use swingarm::trajectory::TraceError;
use swingarm::workspace::WorkspaceError;
use swingarm_bridge::MAX_DOF;
use swingarm_codegen::{DeriveError, EmitError, Errors};

use crate::files::FileError;

/// A command's failure.
#[derive(Debug, thiserror::Error)]
pub enum CliError {
    /// A description that does not load: each diagnostic `FILE:LINE:COLUMN: error: …`.
    #[error("{0}")]
    Description(#[from] Errors),
    /// An arm the compiler cannot derive closed forms for.
    #[error("{robot}: {source}")]
    Derive {
        /// The arm's name.
        robot: String,
        /// Why.
        #[source]
        source: DeriveError,
    },
    /// Generated code that could not be formatted.
    #[error(transparent)]
    Emit(#[from] EmitError),
    /// An argument that does not fit the arm or the other arguments.
    #[error(transparent)]
    Argument(#[from] ArgumentError),
    /// A file that may not or cannot be read or written.
    #[error(transparent)]
    File(#[from] FileError),
    /// An arm with more joints than the command line instantiates.
    #[error("{robot} has {dof} joints; the command line handles arms of 1 to {MAX_DOF} joints")]
    TooManyJoints {
        /// The arm's name.
        robot: String,
        /// Its joint count.
        dof: usize,
    },
    /// A table file that is malformed or belongs to another description.
    #[error("{}", table_message(.table, .source, .advice))]
    Table {
        /// The table file, as given.
        table: PathBuf,
        /// What the table reader found.
        #[source]
        source: TableError,
        /// What to do about it (empty, or starting with a separator).
        advice: String,
    },
    /// A table file built for an arm with another joint count.
    #[error(
        "{}: the table was built for {robot} with {joints} joints, not for {arm} ({dof} joints); {advice}",
        table.display()
    )]
    TableForOtherArm {
        /// The table file, as given.
        table: PathBuf,
        /// The robot it names.
        robot: String,
        /// Its joint count.
        joints: usize,
        /// The description's arm.
        arm: String,
        /// Its joint count.
        dof: usize,
        /// The command that rebuilds the table.
        advice: String,
    },
    /// A value the table has no configuration for.
    #[error("--value {value}: {source}; {tabulated}")]
    NotTabulated {
        /// The value (rad).
        value: f64,
        /// The lookup's error.
        #[source]
        source: TableError,
        /// Which bins the table fills.
        tabulated: String,
    },
    /// The range finder refused the arm or its options.
    #[error("{robot}: {source}")]
    Ranges {
        /// The arm's name.
        robot: String,
        /// Why.
        #[source]
        source: RangeError,
    },
    /// A table could not be built for the arm.
    #[error("{robot}: {source}")]
    TableBuild {
        /// The arm's name.
        robot: String,
        /// Why.
        #[source]
        source: TableError,
    },
    /// A tracer could not be set up for the arm and the arguments.
    #[error("{robot}: {source}")]
    Tracer {
        /// The arm's name.
        robot: String,
        /// Why.
        #[source]
        source: TraceError,
    },
    /// The switching planner could not carry the plan out.
    #[error(transparent)]
    Plan(#[from] PlanError),
    /// The tracer could not follow the line.
    #[error("tracing failed at t = {t:.3} s: {source}")]
    Trace {
        /// When (s).
        t: f64,
        /// Why.
        #[source]
        source: FailureError,
    },
    /// The dynamics could not be computed.
    #[error("{context}: {source}")]
    Dynamics {
        /// What was being computed.
        context: String,
        /// Why it failed.
        #[source]
        source: DynamicsError,
    },
    /// The workspaces could not be computed (a spatial arm, say).
    #[error("{robot}: {source}")]
    Workspace {
        /// The arm's name.
        robot: String,
        /// Why.
        #[source]
        source: WorkspaceError,
    },
    /// An analysis over inertial parameters (a sweep, a design query) refused its input.
    #[error("{robot}: {source}")]
    Inertial {
        /// The arm's name.
        robot: String,
        /// Why.
        #[source]
        source: swingarm::inertial::sweep::InertialError,
    },
    /// The identification refused its poses or could not fit them.
    #[error("{robot}: {source}")]
    Identify {
        /// The arm's name.
        robot: String,
        /// Why.
        #[source]
        source: swingarm::inertial::identify::IdentifyError,
    },
    /// A data file with a problem at a line and column.
    #[error("{}:{line}:{column}: {message}", path.display())]
    Data {
        /// The file, as given.
        path: PathBuf,
        /// The line, from 1.
        line: usize,
        /// The column, from 1.
        column: usize,
        /// What is wrong.
        message: String,
    },
    /// A bundled scenario failed.
    #[error("scenario {name}: {source}")]
    Scenario {
        /// The scenario's name.
        name: &'static str,
        /// What went wrong.
        #[source]
        source: ScenarioError,
    },
    /// A spatial workspace's unit file (a shard, a work folder's unit) that cannot be used.
    #[error(transparent)]
    Shard(#[from] crate::shard::ShardError),
    /// A drawing could not be made.
    #[error("{argument}: cannot draw {}: {message}", path.display())]
    Draw {
        /// The argument naming the file.
        argument: &'static str,
        /// The file, as given.
        path: PathBuf,
        /// What plotters said.
        message: String,
    },
    /// A report could not be serialised.
    #[error("cannot write JSON: {0}")]
    Json(#[from] serde_json::Error),
    /// Two descriptions whose reports would share a folder.
    #[error(transparent)]
    SameFolder(#[from] crate::report::SameFolder),
    /// A bug: what the command line assumed did not hold.
    #[error("internal error, please report it: {0}")]
    Internal(&'static str),
    /// Standard output could not be written (other than a closed pipe, which ends the
    /// run quietly).
    #[error("cannot write to standard output: {0}")]
    Stdout(#[source] std::io::Error),
}

/// `TABLE:LINE: message` for a line at fault, else `TABLE: error`; then the advice.
fn table_message(table: &std::path::Path, source: &TableError, advice: &str) -> String {
    match source {
        TableError::File { line, problem } => {
            format!("{}:{line}: {problem}{advice}", table.display())
        }
        other => format!("{}: {other}{advice}", table.display()),
    }
}

impl CliError {
    /// The exit status: 2 for an argument that does not fit (as clap's own errors), 1 for
    /// everything else.
    pub fn exit_code(&self) -> u8 {
        match self {
            CliError::Argument(_) => 2,
            _ => 1,
        }
    }

    /// The error for an arm the command line does not instantiate.
    pub fn too_many(model: &swingarm_codegen::Model) -> CliError {
        CliError::TooManyJoints {
            robot: model.name.clone(),
            dof: model.dof(),
        }
    }
}

/// An argument the description or the other arguments refuse.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum ArgumentError {
    /// A joint number the arm does not have.
    #[error("{argument} {joint} is not a joint of {robot}: give a joint from 1 to {dof}")]
    NoJoint {
        /// `--failed`, `--joint`.
        argument: &'static str,
        /// The number given.
        joint: usize,
        /// The arm's name.
        robot: String,
        /// Its joint count.
        dof: usize,
    },
    /// A list with another length than the arm's joint count.
    #[error(
        "{argument} gives {given} {noun} but {robot} has {dof} joints; give one value per joint"
    )]
    Count {
        /// `--q`, `--start`, `--weights`.
        argument: &'static str,
        /// What the values are ("joint value(s)", "value(s)").
        noun: &'static str,
        /// How many were given.
        given: usize,
        /// The arm's name.
        robot: String,
        /// Its joint count.
        dof: usize,
    },
    /// An argument that does not fit the others.
    #[error("{argument} {message}")]
    Refused {
        /// The argument.
        argument: &'static str,
        /// What is wrong, after its name.
        message: String,
    },
}

/// `joint` (from 1) checked against `model`, for the error naming `argument`.
pub fn joint_of(
    model: &swingarm_codegen::Model,
    argument: &'static str,
    joint: usize,
) -> Result<usize, ArgumentError> {
    if (1..=model.dof()).contains(&joint) {
        Ok(joint)
    } else {
        Err(ArgumentError::NoJoint {
            argument,
            joint,
            robot: model.name.clone(),
            dof: model.dof(),
        })
    }
}

/// `values` checked to give one per joint of `model`, for the error naming `argument`.
pub fn per_joint<'v>(
    model: &swingarm_codegen::Model,
    argument: &'static str,
    noun: &'static str,
    values: &'v [f64],
) -> Result<&'v [f64], ArgumentError> {
    if values.len() == model.dof() {
        Ok(values)
    } else {
        Err(ArgumentError::Count {
            argument,
            noun,
            given: values.len(),
            robot: model.name.clone(),
            dof: model.dof(),
        })
    }
}
