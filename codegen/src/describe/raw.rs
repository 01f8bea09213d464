//! The unvalidated description, as the reader read it, with a location on every value.
//!
//! The [`read`](super::read)er checks only what the syntax can: which keys exist and
//! what type each value has. It fills in a [`RawArm<L>`], where `L` is the front end's
//! location type (a byte span for TOML, a `proc_macro2::Span` for the macro), leaving a
//! field `None` when the description omits it. [`validate`](super::validate::validate) then does every semantic check,
//! including "missing required field", for all front ends alike.

use super::tree::Syntax;

/// A value together with where the description wrote it.
#[derive(Clone, Debug, PartialEq)]
pub struct Located<T, L> {
    /// The value.
    pub value: T,
    /// Where it was written.
    pub at: L,
}

impl<T, L> Located<T, L> {
    /// `value` written at `at`.
    pub fn new(value: T, at: L) -> Located<T, L> {
        Located { value, at }
    }
}

/// An angle as written: a number of radians, or text for [`Angle::parse`](crate::angle::Angle::parse).
#[derive(Clone, Debug, PartialEq)]
pub enum RawAngle {
    /// A number, in radians.
    Number(f64),
    /// A string such as `"pi/2"` or `"90deg"`.
    Text(String),
}

/// Joint limits as written.
#[derive(Clone, Debug, PartialEq)]
pub enum RawLimits<L> {
    /// A word; only `"free"` is valid.
    Word(String),
    /// A list of angles; only `[lower, upper]` is valid.
    List(Vec<Located<RawAngle, L>>),
}

/// An inertia tensor as written (kg·m², about the centre of mass, in frame `i`).
#[derive(Clone, Debug, PartialEq)]
pub struct RawInertia<L> {
    /// Where the tensor was written.
    pub at: L,
    /// `I_xx`, required.
    pub ixx: Option<Located<f64, L>>,
    /// `I_yy`, required.
    pub iyy: Option<Located<f64, L>>,
    /// `I_zz`, required.
    pub izz: Option<Located<f64, L>>,
    /// `I_xy`, default 0.
    pub ixy: Option<Located<f64, L>>,
    /// `I_xz`, default 0.
    pub ixz: Option<Located<f64, L>>,
    /// `I_yz`, default 0.
    pub iyz: Option<Located<f64, L>>,
}

/// One link as written.
#[derive(Clone, Debug, PartialEq)]
pub struct RawLink<L> {
    /// Where the link was written (for TOML, its `[[link]]` header); missing fields of
    /// the link are reported here.
    pub at: L,
    /// `a` (m), required.
    pub a: Option<Located<f64, L>>,
    /// `d` (m), required.
    pub d: Option<Located<f64, L>>,
    /// `alpha`, required.
    pub alpha: Option<Located<RawAngle, L>>,
    /// `offset`, default 0.
    pub offset: Option<Located<RawAngle, L>>,
    /// `mass` (kg), required.
    pub mass: Option<Located<f64, L>>,
    /// `com` (m), required; valid with exactly three components.
    pub com: Option<Located<Vec<Located<f64, L>>, L>>,
    /// `inertia`, optional.
    pub inertia: Option<RawInertia<L>>,
    /// `limits`, required.
    pub limits: Option<Located<RawLimits<L>, L>>,
    /// `friction`, default 0.
    pub friction: Option<Located<f64, L>>,
}

/// A whole description as written.
#[derive(Clone, Debug, PartialEq)]
pub struct RawArm<L> {
    /// The syntax it was written in, for messages that quote it.
    pub syntax: Syntax,
    /// Where the description starts; missing top-level fields are reported here.
    pub at: L,
    /// `name`, required.
    pub name: Option<Located<String, L>>,
    /// `summary`, optional.
    pub summary: Option<Located<String, L>>,
    /// `convention`, required.
    pub convention: Option<Located<String, L>>,
    /// `gravity_up` (m/s²), required; valid with exactly three components.
    pub gravity_up: Option<Located<Vec<Located<f64, L>>, L>>,
    /// The `link` list, required and non-empty (absent when `urdf` is given).
    pub links: Option<Located<Vec<RawLink<L>>, L>>,
    /// `urdf` and the keys that go with it, when the description points to a URDF.
    pub urdf: Option<RawUrdf<L>>,
    /// `warnings`: `"warn"` (the default) or `"allow"`, which silences the description's
    /// warnings (in `robot!` and on the command line alike).
    pub warnings: Option<Located<String, L>>,
    /// `payload`: a body held in the hand, whose mass and centre of mass are run-time
    /// parameters, optional.
    pub payload: Option<RawPayload<L>>,
    /// `parameters`: the links' masses and centres of mass taken at run time
    /// (`"link7_mass"`, `"link7_com"`), optional.
    pub parameters: Option<Located<Vec<Located<String, L>>, L>>,
}

/// A payload as written.
#[derive(Clone, Debug, PartialEq)]
pub struct RawPayload<L> {
    /// Where the table was written; its missing fields are reported here.
    pub at: L,
    /// `mass` (kg), required.
    pub mass: Option<Located<f64, L>>,
    /// `com` (m, in frame n), required.
    pub com: Option<Located<Vec<Located<f64, L>>, L>>,
    /// `inertia`, optional.
    pub inertia: Option<RawInertia<L>>,
}

/// A description that points to a URDF: the file, the chain's ends, limit overrides.
#[derive(Clone, Debug, PartialEq)]
pub struct RawUrdf<L> {
    /// `urdf`: the file, relative to the description's folder.
    pub path: Located<String, L>,
    /// `base`: the base link, optional.
    pub base: Option<Located<String, L>>,
    /// `tip`: the tip link, optional.
    pub tip: Option<Located<String, L>>,
    /// `limits`: URDF joint name to limits, overriding the file's.
    pub limits: Vec<LimitOverride<L>>,
    /// `snap`: the snapping tolerance (rad), optional.
    pub snap: Option<Located<f64, L>>,
    /// `held`: joints off the chain carried at their zero position on purpose.
    pub held: Vec<Located<String, L>>,
}

/// One entry of `limits` beside `urdf`: the joint's name and its limits.
pub type LimitOverride<L> = (Located<String, L>, Located<RawLimits<L>, L>);

/// The keys a description may use at its top level, in documentation order.
pub const ARM_KEYS: &[&str] = &[
    "name",
    "summary",
    "convention",
    "gravity_up",
    "link",
    "payload",
    "parameters",
    "warnings",
];

/// The keys a description that points to a URDF may use, in documentation order.
pub const URDF_KEYS: &[&str] = &[
    "name",
    "summary",
    "urdf",
    "base",
    "tip",
    "gravity_up",
    "limits",
    "snap",
    "held",
    "payload",
    "parameters",
    "warnings",
];

/// The keys a link may use, in documentation order.
pub const LINK_KEYS: &[&str] = &[
    "a", "d", "alpha", "offset", "mass", "com", "inertia", "limits", "friction",
];

/// The keys a payload table may use, in documentation order.
pub const PAYLOAD_KEYS: &[&str] = &["mass", "com", "inertia"];

/// The keys an inertia table may use, in documentation order.
pub const INERTIA_KEYS: &[&str] = &["ixx", "iyy", "izz", "ixy", "ixz", "iyz"];

/// The message for a `key` that is not in `allowed`, the same from every front end:
/// a "did you mean" for a near miss, then the allowed keys. `ctx` prefixes it (e.g.
/// "link 2: ") and `place` follows the key (e.g. " in `inertia`").
pub(crate) fn unknown_field(key: &str, allowed: &[&str], ctx: &str, place: &str) -> String {
    let suggestion = allowed
        .iter()
        .find(|candidate| {
            let distance = edit_distance(key, candidate);
            distance <= 3 && 3 * distance <= key.len().max(candidate.len())
        })
        .map(|candidate| format!("did you mean `{candidate}`? "))
        .unwrap_or_default();
    let list = allowed
        .iter()
        .map(|k| format!("`{k}`"))
        .collect::<Vec<_>>()
        .join(", ");
    format!("{ctx}unknown field `{key}`{place}; {suggestion}allowed fields are {list}")
}

/// Levenshtein distance, for "did you mean" (keys are short).
fn edit_distance(a: &str, b: &str) -> usize {
    let b: Vec<char> = b.chars().collect();
    let mut previous: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.chars().enumerate() {
        let mut current = vec![i + 1];
        for (j, &cb) in b.iter().enumerate() {
            let substitute = previous[j] + usize::from(ca != cb);
            current.push(substitute.min(previous[j + 1] + 1).min(current[j] + 1));
        }
        previous = current;
    }
    previous[b.len()]
}
