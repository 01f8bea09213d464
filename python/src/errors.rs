//! The command line's errors as Python exceptions: one class per kind (defined in
//! `swingarm/_errors.py`, so that a kind can also be a `ValueError` or an `OSError`),
//! each carrying the message the command line prints.

use pyo3::prelude::*;
use pyo3::types::PyType;
use swingarm_cli::CliError;

/// The exception classes, by the name `swingarm._errors` gives them.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    /// A description that does not load.
    Description,
    /// An arm the compiler cannot derive closed forms for.
    Derive,
    /// An argument that does not fit the arm or the other arguments.
    Argument,
    /// A file that may not or cannot be read.
    File,
    /// The range finder refused the arm.
    Ranges,
    /// A table that cannot be built or read.
    Table,
    /// The switching planner could not carry the plan out.
    Plan,
    /// The tracer could not be set up or could not follow the line.
    Trace,
    /// The dynamics could not be computed.
    Dynamics,
    /// The workspaces could not be computed.
    Workspace,
    /// An analysis over inertial parameters (a sweep, a design query, an
    /// identification) refused its input or could not answer.
    Inertial,
    /// A data file (measured poses) with a problem at a line and column.
    Data,
    /// A bundled scenario failed.
    Scenario,
    /// What the package assumed did not hold.
    Internal,
}

impl Kind {
    /// The class's name in `swingarm._errors`.
    fn class(self) -> &'static str {
        match self {
            Kind::Description => "DescriptionError",
            Kind::Derive => "DeriveError",
            Kind::Argument => "ArgumentError",
            Kind::File => "FileError",
            Kind::Ranges => "RangesError",
            Kind::Table => "TableError",
            Kind::Plan => "PlanError",
            Kind::Trace => "TraceError",
            Kind::Dynamics => "DynamicsError",
            Kind::Workspace => "WorkspaceError",
            Kind::Inertial => "InertialError",
            Kind::Data => "DataError",
            Kind::Scenario => "ScenarioError",
            Kind::Internal => "InternalError",
        }
    }

    /// The kind of a command-line error.
    fn of(error: &CliError) -> Kind {
        match error {
            CliError::Description(_) | CliError::TooManyJoints { .. } => Kind::Description,
            CliError::Derive { .. } => Kind::Derive,
            CliError::Argument(_) => Kind::Argument,
            CliError::File(_) => Kind::File,
            CliError::Ranges { .. } => Kind::Ranges,
            CliError::Table { .. }
            | CliError::TableForOtherArm { .. }
            | CliError::NotTabulated { .. }
            | CliError::TableBuild { .. } => Kind::Table,
            CliError::Plan(_) => Kind::Plan,
            CliError::Tracer { .. } | CliError::Trace { .. } => Kind::Trace,
            CliError::Dynamics { .. } => Kind::Dynamics,
            CliError::Workspace { .. } | CliError::Shard(_) => Kind::Workspace,
            CliError::Inertial { .. } | CliError::Identify { .. } => Kind::Inertial,
            CliError::Data { .. } => Kind::Data,
            CliError::Scenario { .. } => Kind::Scenario,
            CliError::Emit(_)
            | CliError::Draw { .. }
            | CliError::Json(_)
            | CliError::SameFolder(_)
            | CliError::Internal(_)
            | CliError::Stdout(_) => Kind::Internal,
        }
    }
}

/// The exception of `kind` with `message`.
pub fn error(kind: Kind, message: impl Into<String>) -> PyErr {
    let message = message.into();
    Python::attach(|py| {
        let class = py
            .import("swingarm._errors")
            .and_then(|module| module.getattr(kind.class()))
            .and_then(|class| Ok(class.cast_into::<PyType>()?));
        match class {
            Ok(class) => PyErr::from_type(class, (message,)),
            Err(missing) => missing,
        }
    })
}

/// An argument refused, with `message`.
pub fn argument(message: impl Into<String>) -> PyErr {
    error(Kind::Argument, message)
}

/// The exception of a command-line error, with its message.
pub fn from_cli(error: CliError) -> PyErr {
    self::error(Kind::of(&error), error.to_string())
}

/// `Result<T, CliError>` as a Python result.
pub trait OrRaise<T> {
    /// The value, or the error as its exception.
    fn or_raise(self) -> PyResult<T>;
}

impl<T, E: Into<CliError>> OrRaise<T> for Result<T, E> {
    fn or_raise(self) -> PyResult<T> {
        self.map_err(|e| from_cli(e.into()))
    }
}
