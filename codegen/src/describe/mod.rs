//! Robot descriptions: reading a file into a validated [`Model`], or saying what is wrong.
//!
//! A description is read in three stages. A front end ([`parse_toml`] here; the
//! `robot!` tokens in [`tokens`]) checks its syntax and lowers it to the located value
//! [`tree`], each value with its location `L`. The one [`read`]er maps that tree onto a
//! [`raw::RawArm<L>`], checking keys and value types. Then [`validate::validate`], shared
//! by all front ends, checks what the values mean and builds the [`Model`]. Each stage
//! reports every problem it finds; the next runs only when it found none. The URDF front
//! end ([`urdf`]) and a TOML pointing to a URDF ([`load`], [`described`]) apply the same
//! rules: the admissible ranges of [`bounds`], the type-name rule, [`MAX_JOINTS`].
//!
//! # The TOML format
//!
//! ```toml
//! name = "Planar3R"                 # an ASCII Rust identifier, not a keyword or a
//!                                   # primitive type; it names the generated type
//! summary = "Three-link planar arm of Sec. 6.1"   # optional free text
//! convention = "dh-paul"            # the only convention for now; required
//! gravity_up = [0.0, 9.8, 0.0]      # UPWARD-pointing gravity vector in the base frame (m/s^2),
//!                                   # the paper's g (Eqs. 4-5); 1e-6 <= |g| <= 1e3
//!
//! [[link]]                          # one table per link, base to hand; at least one
//! a = 1.0                           # m, |a| <= 1e3
//! d = 0.0                           # m, |d| <= 1e3
//! alpha = 0.0                       # twist: number (rad) or exact "pi/2", "-pi/2", "3pi/4", "90deg"
//! offset = 0.0                      # optional, default 0: theta_i = q_i + offset (same angle syntax)
//! mass = 10.0                       # kg: 0, or 1e-6 <= mass <= 1e6
//! com = [-0.5, 0.0, 0.0]            # centre of mass in frame i (m), each |x| <= 1e3
//! inertia = { ixx = 0.0, iyy = 0.8333333333333334, izz = 0.8333333333333334 }
//!                                   # optional, kg m^2, about the centre of mass, in frame i;
//!                                   # ixy, ixz, iyz default 0; each |I| <= 1e6
//! limits = "free"                   # or [lower, upper] with the angle syntax,
//!                                   # e.g. [-3.141, 3.141] or ["-pi", "pi"],
//!                                   # both within [-4pi, 4pi]
//! friction = 15.0                   # optional viscous friction V_ii (N m s/rad),
//!                                   # default 0, 0 <= friction <= 1e6
//!
//! [payload]                         # optional: a body held in the hand, whose mass and
//! mass = 2.0                        # centre of mass (in frame n) are run-time parameters,
//! com = [0.0, 0.0, 0.1]             # these their defaults; `inertia` as a link's, optional
//! ```
//!
//! A top-level `parameters = ["link3_mass", "link3_com"]` (before the tables) makes links'
//! masses and centres of mass run-time parameters too, the file's values their defaults.
//!
//! The kinematics follow Paul's Denavit–Hartenberg convention (see
//! [`Convention::DhPaul`](crate::model::Convention::DhPaul)): joint `i` turns about the z
//! axis of frame `i − 1`, and link `i` is fixed in frame `i`, whose origin is at the far
//! end of the link.
//!
//! Details:
//!
//! - An integer is accepted wherever a number is (`mass = 10`). `nan` and `inf` are not,
//!   nor a literal a 64-bit float cannot hold (`1e400`, `1e-400`). Every number must lie
//!   in its admissible range ([`bounds`]).
//! - Angles (`alpha`, `offset`, the limits) are a number of radians, or a string: a
//!   multiple of π (`"pi"`, `"-pi/2"`, `"3pi/4"`, `"3*pi/4"`, `"2pi"`), degrees
//!   (`"90deg"`, `"-22.5deg"`), or a decimal (`"1.5708"`). Multiples of π and degrees are
//!   exact, so `cos("pi/2")` is exactly 0 and the derived code drops the term. A number
//!   within 1e-4 of a non-zero multiple of π/2 is kept as written, with a warning.
//! - `ixy`, `ixz`, `iyz` are the off-diagonal entries of the tensor (as in URDF, where
//!   `ixy = −∫ x y dm`). The tensor must be positive semi-definite and its principal
//!   moments must satisfy the triangle inequality (`ixx + iyy >= izz` and so on), with a
//!   relative slack of 1e-9: a thin rod sits exactly on the boundary. A tensor that misses
//!   by at most 1e-4 of its largest principal moment (the rounding a file carries) is
//!   clamped onto the boundary, with a warning saying what was clamped.
//! - `warnings = "allow"` (top level; default `"warn"`) silences the description's
//!   warnings, in `robot!` and on the command line alike.
//! - `limits = [lower, upper]` needs `lower <= upper`, both within two turns either way;
//!   the span may exceed 2π.
//! - Any key not listed above is an error, at every level.
//!
//! Errors and warnings print as `FILE:LINE:COLUMN: error: MESSAGE`, pointing at the
//! offending value or key (a missing field points at its table: line 1 for the top level,
//! the `[[link]]` header for a link).

pub mod bounds;
pub mod declaration;
mod ident;
mod inertia;
mod load;
pub mod mjcf;
pub mod precision;
pub mod raw;
pub mod read;
pub mod snap;
pub mod tokens;
mod toml;
pub mod tree;
pub mod urdf;
pub mod validate;

pub use self::declaration::{Declaration, declaration_of};
pub use self::load::{
    Choice, Loaded, Resolve, Unread, described, described_chosen, load, load_chosen, read_file,
};
pub use self::toml::Span;
pub use self::validate::{MAX_JOINTS, Problem, Validated, validate};

use crate::diagnostic::{Diagnostic, Errors};
use crate::model::Model;

/// A description that passed every check.
#[derive(Clone, Debug, PartialEq)]
pub struct Described {
    /// The validated arm.
    pub model: Model,
    /// Warnings (severity [`Warning`](crate::diagnostic::Severity::Warning)), in file order.
    pub warnings: Vec<Diagnostic>,
    /// What snapping changed, when it was asked for: reported once, as a summary.
    pub snapped: Option<snap::Snapped>,
}

/// The largest description accepted, in bytes: 1 MiB, hundreds of times a twelve-joint
/// description with comments. Larger input is refused before it is parsed.
pub const MAX_DESCRIPTION_BYTES: u64 = 1 << 20;

/// The error for a description of `bytes` bytes, if that is above
/// [`MAX_DESCRIPTION_BYTES`]; `file` is the name messages print.
pub fn oversized(file: &str, bytes: u64) -> Option<Errors> {
    (bytes > MAX_DESCRIPTION_BYTES).then(|| too_large(file, &format!("{bytes} bytes, more")))
}

pub(crate) fn too_large(file: &str, size: &str) -> Errors {
    Errors::from(Diagnostic::whole_file(
        file,
        format!(
            "the description is {size} than the {MAX_DESCRIPTION_BYTES} bytes (1 MiB) \
             swingarm reads"
        ),
    ))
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
    let located = problems
        .into_iter()
        .map(|p| (p.at.start, p.severity, p.message));
    let mut diagnostics = Diagnostic::at_offsets(file, text, located);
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
        snapped: None,
    })
}

/// The error for a rejection that came with no message (a bug; never expected).
fn internal(file: &str) -> Errors {
    Errors::from(Diagnostic::whole_file(
        file,
        "the description was rejected without a message (a bug in swingarm-codegen)",
    ))
}
