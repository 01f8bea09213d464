//! The swingarm compiler: robot descriptions to a validated [`Model`], and onwards to
//! closed-form swing-angle kinematics.
//!
//! A pipeline of named stages, one module each:
//!
//! 1. [`describe`] — [`load`] or [`parse_toml`] (or the `robot!` tokens) to the validated
//!    [`Model`], or every error found, each at `FILE:LINE:COLUMN` or at its token;
//! 2. [`kinematics`] — the paper's recursions (Eqs. 3–5, frames, Jacobian) over a
//!    [`ring::Ring`], run on the canonical [`trig`] polynomials (where small), which
//!    print [`formulas`], and on the hash-consed [`expr`] arena; the structural facts are
//!    decided on the chain's [`trig::Train`]s, in time polynomial in the joint count;
//! 3. [`derive`](mod@derive) — every expression the entry points need (per joint
//!    `u_i1`, `u_i2`, `s*`, gravity and their partials, pruned by the facts; frames and
//!    Jacobian), built once, normalised, and the table of entry points
//!    ([`derive::EntryPoint`]: name, [`derive::Order`], code, outputs, operation counts);
//! 4. printers of that table: [`emit`] — Rust tokens implementing the runtime's traits,
//!    for [`expand`] (the `robot!` macro) and for `swingarm compile` alike — [`c`], a C99
//!    header and source file (`swingarm compile --lang c`), and [`formulas`].
//!
//! ```text
//! source_file(model)  =  derive(model)?  →  emit::source_file(&derivation)?
//! ```
//!
//! ```
//! let text = r#"
//! name = "Pendulum"
//! convention = "dh-paul"
//! gravity_up = [0.0, 9.8, 0.0]
//!
//! [[link]]
//! a = 1.0
//! d = 0.0
//! alpha = "pi/2"
//! mass = 2
//! com = [-0.5, 0.0, 0.0]
//! limits = "free"
//! "#;
//! let described = swingarm_codegen::parse_toml(text, "pendulum.toml")?;
//! assert_eq!(described.model.dof(), 1);
//! assert_eq!(described.model.links[0].fixed().rotation[2], [0.0, 1.0, 0.0]); // cos α = 0 exactly
//! # Ok::<(), swingarm_codegen::Errors>(())
//! ```

pub mod angle;
pub mod c;
pub mod derive;
pub mod describe;
pub mod diagnostic;
pub mod doc;
pub mod emit;
pub mod expand;
pub mod expr;
pub mod formulas;
pub mod fresh;
pub mod kinematics;
pub mod model;
pub mod ring;
pub mod trig;

use std::path::Path;

pub use angle::Angle;
pub use derive::{DeriveError, derive};
pub use describe::{Declaration, Described, parse_toml};
pub use diagnostic::{Diagnostic, Errors, Severity};
pub use emit::EmitError;
pub use expand::robot_macro;
pub use model::{Convention, DhRow, Geometry, Limits, Link, Model, Precision, Transform};

/// Reads and validates the description at `path` (messages name it as given): a TOML
/// D-H table, a TOML file pointing to a URDF (`urdf = "arm.urdf"`), or a `.urdf` file.
///
/// A file that cannot be read, or is larger than [`describe::MAX_DESCRIPTION_BYTES`], is
/// one error naming the path and the problem; an oversized file is refused unread.
pub fn load(path: &Path) -> Result<Described, Errors> {
    describe::load(path, &path.display().to_string()).described
}

/// Why a validated model could not be compiled.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum CompileError {
    /// Its numbers cannot be carried through the derivation.
    #[error("{arm}: {error}")]
    Derive {
        /// The arm.
        arm: String,
        /// What went wrong.
        error: DeriveError,
    },
    /// The emitted code could not be made a source file.
    #[error(transparent)]
    Emit(#[from] EmitError),
}

/// The formatted source file of `model` (see [`emit::source_file`]), derived once.
pub fn source_file(model: &Model, source: &str, command: &str) -> Result<String, CompileError> {
    let derivation = derive(model).map_err(|error| CompileError::Derive {
        arm: model.name.clone(),
        error,
    })?;
    Ok(emit::source_file(&derivation, source, command)?)
}

/// The C header and source file of `model` (see [`c::files`]), derived once.
pub fn c_files(model: &Model, source: &str, command: &str) -> Result<c::CFiles, CompileError> {
    let derivation = derive(model).map_err(|error| CompileError::Derive {
        arm: model.name.clone(),
        error,
    })?;
    Ok(c::files(&derivation, source, command))
}
