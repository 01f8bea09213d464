//! Robot descriptions: reading a file into a validated [`Model`], or saying what is wrong.
//!
//! A description is read in two stages. A front end ([`parse_toml`] here; the
//! `robot!` tokens in `tokens`) checks syntax, keys and value types and fills in a
//! [`raw::RawArm<L>`] located by its own location type `L`. Then [`validate::validate`],
//! shared by all front ends, checks what the values mean and builds the [`Model`].
//! Each stage reports every problem it finds; the second runs only when the first
//! found none.
//!
//! # The TOML format
//!
//! ```toml
//! name = "Planar3R"                 # a Rust identifier; it names the generated type
//! summary = "Three-link planar arm of Sec. 6.1"   # optional free text
//! convention = "dh-paul"            # the only convention for now; required
//! gravity_up = [0.0, 9.8, 0.0]      # UPWARD-pointing gravity vector in the base frame (m/s^2),
//!                                   # the paper's g (Eqs. 4-5); non-zero, finite
//!
//! [[link]]                          # one table per link, base to hand; at least one
//! a = 1.0                           # m
//! d = 0.0                           # m
//! alpha = 0.0                       # twist: number (rad) or exact "pi/2", "-pi/2", "3pi/4", "90deg"
//! offset = 0.0                      # optional, default 0: theta_i = q_i + offset (same angle syntax)
//! mass = 10.0                       # kg, finite, >= 0
//! com = [-0.5, 0.0, 0.0]            # centre of mass in frame i (m)
//! inertia = { ixx = 0.0, iyy = 0.8333333333333334, izz = 0.8333333333333334 }
//!                                   # optional, kg m^2, about the centre of mass, in frame i;
//!                                   # ixy, ixz, iyz default 0
//! limits = "free"                   # or [lower, upper] with the angle syntax,
//!                                   # e.g. [-3.141, 3.141] or ["-pi", "pi"]
//! friction = 15.0                   # optional viscous friction V_ii (N m s/rad), default 0, >= 0
//! ```
//!
//! The kinematics follow Paul's Denavit–Hartenberg convention (see
//! [`Convention::DhPaul`](crate::model::Convention::DhPaul)): joint `i` turns about the z
//! axis of frame `i − 1`, and link `i` is fixed in frame `i`, whose origin is at the far
//! end of the link.
//!
//! Details:
//!
//! - An integer is accepted wherever a number is (`mass = 10`). `nan` and `inf` are not.
//! - Angles (`alpha`, `offset`, the limits) are a number of radians, or a string: a
//!   multiple of π (`"pi"`, `"-pi/2"`, `"3pi/4"`, `"3*pi/4"`, `"2pi"`), degrees
//!   (`"90deg"`, `"-22.5deg"`), or a decimal (`"1.5708"`). Multiples of π and degrees are
//!   exact, so `cos("pi/2")` is exactly 0 and the derived code drops the term. A number
//!   within 1e-4 of a non-zero multiple of π/2 is kept as written, with a warning.
//! - `ixy`, `ixz`, `iyz` are the off-diagonal entries of the tensor (as in URDF, where
//!   `ixy = −∫ x y dm`). The tensor must be positive semi-definite and its principal
//!   moments must satisfy the triangle inequality (`ixx + iyy >= izz` and so on), with a
//!   relative slack of 1e-9: a thin rod sits exactly on the boundary.
//! - `limits = [lower, upper]` needs `lower <= upper`; the span may exceed 2π.
//! - Any key not listed above is an error, at every level.
//!
//! Errors and warnings print as `FILE:LINE:COLUMN: error: MESSAGE`, pointing at the
//! offending value or key (a missing field points at its table: line 1 for the top level,
//! the `[[link]]` header for a link).

pub mod declaration;
mod inertia;
mod load;
pub mod raw;
pub mod tokens;
mod toml;
pub mod urdf;
pub mod validate;

pub use self::declaration::{Declaration, declaration_of};
pub use self::load::{Loaded, load};
pub use self::toml::Span;
pub use self::validate::{MAX_JOINTS, Problem, Validated, validate};

use std::io::Read;
use std::path::Path;

use crate::diagnostic::{Diagnostic, Errors};
use crate::model::Model;

/// A description that passed every check.
#[derive(Clone, Debug, PartialEq)]
pub struct Described {
    /// The validated arm.
    pub model: Model,
    /// Warnings (severity [`Warning`](crate::diagnostic::Severity::Warning)), in file order.
    pub warnings: Vec<Diagnostic>,
}

/// The largest description accepted, in bytes: 1 MiB, hundreds of times a twelve-joint
/// description with comments. Larger input is refused before it is parsed.
pub const MAX_DESCRIPTION_BYTES: u64 = 1 << 20;

/// The error for a description of `bytes` bytes, if that is above
/// [`MAX_DESCRIPTION_BYTES`]; `file` is the name messages print.
pub fn oversized(file: &str, bytes: u64) -> Option<Errors> {
    (bytes > MAX_DESCRIPTION_BYTES).then(|| too_large(file, &format!("{bytes} bytes, more")))
}

fn too_large(file: &str, size: &str) -> Errors {
    Errors::from(Diagnostic::whole_file(
        file,
        format!(
            "the description is {size} than the {MAX_DESCRIPTION_BYTES} bytes (1 MiB) \
             swingarm reads"
        ),
    ))
}

/// Reads the description file at `path` (messages name it `file`): refused unread when
/// its size is above [`MAX_DESCRIPTION_BYTES`], and never read beyond that, so that a
/// device or a pipe without a size cannot keep the compiler reading. `Err(Ok(errors))`
/// for an oversized file, `Err(Err(error))` when it cannot be read.
pub fn read_file(path: &Path, file: &str) -> Result<String, Result<Errors, std::io::Error>> {
    let size = std::fs::metadata(path).map(|m| m.len()).unwrap_or(0);
    if let Some(errors) = oversized(file, size) {
        return Err(Ok(errors));
    }
    let mut bytes = Vec::new();
    let opened = std::fs::File::open(path).map_err(Err)?;
    opened
        .take(MAX_DESCRIPTION_BYTES + 1)
        .read_to_end(&mut bytes)
        .map_err(Err)?;
    if bytes.len() as u64 > MAX_DESCRIPTION_BYTES {
        return Err(Ok(too_large(file, "more")));
    }
    String::from_utf8(bytes)
        .map_err(|e| Err(std::io::Error::new(std::io::ErrorKind::InvalidData, e)))
}

/// Reads the TOML description `text`; `file` is the name messages print. A description
/// that points to a URDF (`urdf = "…"`) names another file, so it is read by [`load`].
pub fn parse_toml(text: &str, file: &str) -> Result<Described, Errors> {
    if let Some(errors) = oversized(file, text.len() as u64) {
        return Err(errors);
    }
    let raw = self::toml::read(text).map_err(|problems| {
        Errors::new(located(file, text, problems)).unwrap_or_else(|| internal(file))
    })?;
    if let Some(urdf) = &raw.urdf {
        return Err(Errors::from(Diagnostic::at_offset(
            file,
            text,
            urdf.path.at.start,
            crate::diagnostic::Severity::Error,
            "this description points to a URDF; read it from its file (`swingarm_codegen::load`) \
             so that the path resolves",
        )));
    }
    validated(&raw, text, file)
}

/// Problems at byte spans of `text` as diagnostics of `file`, in file order.
fn located(file: &str, text: &str, problems: Vec<Problem<Span>>) -> Vec<Diagnostic> {
    let mut diagnostics: Vec<Diagnostic> = (problems.into_iter())
        .map(|p| Diagnostic::at_offset(file, text, p.at.start, p.severity, p.message))
        .collect();
    diagnostics.sort_by_key(|d| (d.line, d.column));
    diagnostics
}

/// A D-H table validated.
fn validated(raw: &raw::RawArm<Span>, text: &str, file: &str) -> Result<Described, Errors> {
    let validated = validate(raw).map_err(|problems| {
        Errors::new(located(file, text, problems)).unwrap_or_else(|| internal(file))
    })?;
    Ok(Described {
        model: validated.model,
        warnings: located(file, text, validated.warnings),
    })
}

/// The error for a rejection that came with no message (a bug; never expected).
fn internal(file: &str) -> Errors {
    Errors::from(Diagnostic::whole_file(
        file,
        "the description was rejected without a message (a bug in swingarm-codegen)",
    ))
}
