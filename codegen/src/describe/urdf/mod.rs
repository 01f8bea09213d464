//! The URDF front end: a robot's `.urdf` file to a [`Model`] of the serial chain from a
//! base link to a tip link.
//!
//! Three stages, one module each: [`xml`] reads the links and joints with their
//! offsets (their attributes through `attr`, each number checked against its range); [`tree`] checks that they form a tree (no unknown link, no second parent, no
//! cycle) and picks the chain; [`fold`] composes each joint's origin and axis into the
//! model's frames and folds every link rigidly attached to a moving link into it.
//!
//! # How a URDF chain becomes the model's frames
//!
//! URDF joint `k` turns its child link about a unit `axis` after a fixed `origin`
//! (`xyz`, then `rpy` = RotZ(yaw)·RotY(pitch)·RotX(roll)): `link_k = link_{k−1} ·
//! origin_k · Rot(axis_k, q_k)`. swingarm's frames turn about z, so frame `k − 1` is joint
//! `k`'s frame turned by the rotation `A_k` that takes z onto its axis (the identity for
//! `0 0 1`; exact 0 and ±1 entries for any coordinate axis), and frame `n` is the tip
//! link's. Then `frame_k = frame_{k−1} · RotZ(q_k) · fixed_k` with the constant
//! `fixed_k = A_kᵀ · P_{k+1} · A_{k+1}` (`P` the origins between two moving joints,
//! composed), and the base is `P_1 · A_1`. Every number stays as exact as the file wrote
//! it: the double nearest a multiple of π/2 (`1.5707963267948966`) is that multiple.
//!
//! # What is read, and what is rejected
//!
//! - `revolute` joints (with `<limit lower upper>`) and `continuous` joints (free) on the
//!   chain are the arm's joints; `<dynamics damping>` is their viscous friction.
//! - `fixed` joints are folded: the child's mass, centre of mass and inertia are
//!   combined into the moving link it is attached to (parallel-axis theorem); so are
//!   links hanging off the chain or beyond the tip, with any joint there held at its zero
//!   position (a warning names each such moving joint).
//! - A moving link (the child of a chain joint) must have an `<inertial>`; links attached
//!   by fixed joints without one are massless frames (tool flanges, TCPs).
//! - A `prismatic`, `floating` or `planar` joint, or a `<mimic>` joint, on the chain is
//!   an error naming it; so are malformed XML, a zero or non-unit axis, a link that is
//!   not declared, a link with two parents, and a cycle.

mod attr;
mod fold;
mod inspect;
mod tree;
pub(crate) mod xml;

pub use self::inspect::{Inspection, JointView, LinkView, inspect};

use crate::describe::snap::{Snap, Snapped};
use crate::diagnostic::{Diagnostic, Errors, Severity};
use crate::model::Model;

/// What a description adds to a URDF: the arm's name, the chain's ends, gravity.
#[derive(Clone, Debug, PartialEq)]
pub struct UrdfOptions {
    /// The arm's name (a Rust identifier); default: the `<robot name>` in UpperCamelCase.
    pub name: Option<String>,
    /// Free text describing the arm.
    pub summary: Option<String>,
    /// The base link; default: the root of the tree.
    pub base: Option<String>,
    /// The tip link; default: the single leaf below the base.
    pub tip: Option<String>,
    /// The upward gravity vector in the base link's frame (m/s²).
    pub gravity_up: [f64; 3],
    /// Read angles and axes within this tolerance of quarter turns and coordinate axes as
    /// exact ([`snap`](crate::describe::snap)); `None`: as written.
    pub snap: Option<Snap>,
    /// Joints off the chain that the description carries at their zero position on
    /// purpose (a gripper's fingers): held without a warning.
    pub held: Vec<String>,
}

impl Default for UrdfOptions {
    /// The tree's root and single leaf, under standard gravity along the base's z
    /// (URDF's convention: z up).
    fn default() -> Self {
        UrdfOptions {
            name: None,
            summary: None,
            base: None,
            tip: None,
            gravity_up: [0.0, 0.0, 9.81],
            snap: None,
            held: Vec::new(),
        }
    }
}

/// Where a problem is: in the URDF file, or about an option the caller gave.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Place {
    /// A byte offset of the URDF text.
    Offset(usize),
    /// A line and column of the URDF text (1-based; XML syntax errors).
    LineColumn(usize, usize),
    /// The `base` option.
    Base,
    /// The `tip` option.
    Tip,
    /// The URDF as a whole.
    Whole,
}

/// One error or warning of the URDF front end.
#[derive(Clone, Debug, PartialEq)]
pub struct Problem {
    /// Where it is.
    pub place: Place,
    /// Error or warning.
    pub severity: Severity,
    /// What is wrong and what would be right, naming the link or joint.
    pub message: String,
    /// The kind of a warning that may repeat: warnings of one kind are printed as one,
    /// with their count and lines.
    pub group: Option<Group>,
}

/// A kind of warning that a file may earn many times.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum Group {
    /// An angle within 1e-4 of a quarter turn, kept as written.
    NearQuarterTurn,
    /// A moving joint off the chain, carried at its zero position.
    Held,
    /// An inertia tensor clamped within rounding.
    Clamped,
}

/// Whom a problem found while the file is read concerns: it is reported only when the
/// chosen chain carries that link or joint (validation follows the chain).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Owner {
    /// Link `l` of the document.
    Link(usize),
    /// Joint `j` of the document.
    Joint(usize),
}

impl Problem {
    pub(crate) fn error(place: Place, message: String) -> Problem {
        Problem {
            place,
            severity: Severity::Error,
            message,
            group: None,
        }
    }

    /// As a diagnostic of `file` (whose text is `text`); problems about `base`, `tip` or
    /// the whole URDF name the file without a position.
    pub fn diagnostic(&self, file: &str, text: &str) -> Diagnostic {
        match self.place {
            Place::Offset(offset) => {
                Diagnostic::at_offset(file, text, offset, self.severity, &self.message)
            }
            Place::LineColumn(line, column) => Diagnostic {
                file: file.to_owned(),
                line,
                column,
                message: self.message.clone(),
                severity: self.severity,
            },
            Place::Base | Place::Tip | Place::Whole => Diagnostic {
                severity: self.severity,
                ..Diagnostic::whole_file(file, &self.message)
            },
        }
    }
}

/// A link's or joint's name as a message quotes it (cut when very long).
pub(crate) fn quoted(name: &str) -> String {
    format!("{:?}", crate::describe::tree::shortened(name))
}

/// `names` quoted and joined: `"a", "b"`; after the first ten, how many more there are.
pub(super) fn listed<'a>(names: impl IntoIterator<Item = &'a String>) -> String {
    const SHOWN: usize = 10;
    let mut names = names.into_iter();
    let first: Vec<String> = names.by_ref().take(SHOWN).map(|n| quoted(n)).collect();
    let more = names.count();
    let mut list = first.join(", ");
    if more > 0 {
        list.push_str(&format!(" and {more} more"));
    }
    list
}

/// Problems in the order found, each with whom it concerns, and how numbers are read.
#[derive(Debug, Default)]
pub(crate) struct UrdfProblems {
    list: Vec<(Problem, Option<Owner>)>,
    /// Whom the problems pushed now concern (set while an element's contents are read).
    owner: Option<Owner>,
    /// Whether errors wait for the chain too (a link's `<inertial>`, which only matters
    /// when the chain carries the link), or only warnings.
    owned_errors: bool,
    /// The snapping tolerance, if asked for.
    pub(crate) snap: Option<Snap>,
    /// What snapping changed.
    pub(crate) snapped: Option<Snapped>,
}

impl UrdfProblems {
    pub(crate) fn new(snap: Option<Snap>) -> UrdfProblems {
        UrdfProblems {
            snap,
            snapped: snap.map(Snapped::under),
            ..UrdfProblems::default()
        }
    }

    pub(crate) fn push(&mut self, problem: Problem) {
        let waits = problem.severity == Severity::Warning || self.owned_errors;
        let owner = if waits { self.owner } else { None };
        self.list.push((problem, owner));
    }

    /// Reads what `read` reads with its problems concerning `owner` (errors too, when
    /// `errors` is set).
    pub(crate) fn owned<T>(
        &mut self,
        owner: Owner,
        errors: bool,
        read: impl FnOnce(&mut Self) -> T,
    ) -> T {
        let outer = (self.owner, self.owned_errors);
        (self.owner, self.owned_errors) = (Some(owner), errors);
        let value = read(self);
        (self.owner, self.owned_errors) = outer;
        value
    }

    /// A unit joint axis as a coordinate axis, when snapping asks for it and it is within
    /// the tolerance (counted for the summary); otherwise as it is.
    pub(crate) fn snap_axis(&mut self, axis: [f64; 3]) -> [f64; 3] {
        match self.snap.and_then(|snap| snap.axis(axis)) {
            Some((snapped, change)) => {
                if let Some(summary) = &mut self.snapped {
                    summary.axis(change);
                }
                snapped
            }
            None => axis,
        }
    }

    pub(crate) fn error_at(&mut self, offset: usize, message: String) {
        self.push(Problem::error(Place::Offset(offset), message));
    }

    pub(crate) fn warn_at(&mut self, offset: usize, group: Group, message: String) {
        self.push(Problem {
            place: Place::Offset(offset),
            severity: Severity::Warning,
            message,
            group: Some(group),
        });
    }

    /// Whether an error was found that stops the reading: one not waiting for the chain.
    pub(crate) fn has_errors(&self) -> bool {
        (self.list.iter()).any(|(p, owner)| p.severity == Severity::Error && owner.is_none())
    }

    /// Keeps the problems of the links and joints the chain carries (`carried`), dropping
    /// the others: nothing off the chain is validated or warned about.
    fn settle(&mut self, carried: impl Fn(Owner) -> bool) {
        self.list.retain(|(_, owner)| owner.is_none_or(&carried));
        for (_, owner) in &mut self.list {
            *owner = None;
        }
    }

    /// The problems that do not wait for the chain.
    fn into_problems(self) -> Vec<Problem> {
        (self.list.into_iter())
            .filter(|(_, owner)| owner.is_none())
            .map(|(p, _)| p)
            .collect()
    }
}

/// A URDF chain that passed every check, with its warnings.
#[derive(Clone, Debug, PartialEq)]
pub struct UrdfModel {
    /// The model (convention [`Urdf`](crate::model::Convention::Urdf); each link named
    /// after its joint).
    pub model: Model,
    /// Warnings (near-exact angles, joints held off the chain).
    pub warnings: Vec<Problem>,
    /// The URDF's joints that are not the arm's, each with why: "a fixed joint" (folded)
    /// or "off the chain" (held at zero).
    pub other_joints: Vec<(String, &'static str)>,
    /// What snapping changed, when it was asked for.
    pub snapped: Option<Snapped>,
}

/// Every problem as a diagnostic of `file` (whose text is `text`), in one pass over the
/// text; problems about `base`, `tip` or the whole URDF name the file without a position.
/// Warnings of one [`Group`] are printed as one, at the first, with their count and lines.
pub fn diagnostics(problems: &[Problem], file: &str, text: &str) -> Vec<Diagnostic> {
    let (offsets, others): (Vec<&Problem>, Vec<&Problem>) =
        (problems.iter()).partition(|p| matches!(p.place, Place::Offset(_)));
    let located = offsets.iter().map(|p| match p.place {
        Place::Offset(offset) => (offset, p.severity, p.message.clone()),
        _ => (0, p.severity, p.message.clone()),
    });
    let located = Diagnostic::at_offsets(file, text, located);
    let mut diagnostics: Vec<Diagnostic> = Vec::new();
    let mut groups: Vec<(Group, usize, Vec<usize>)> = Vec::new();
    for (problem, diagnostic) in offsets.iter().zip(located) {
        let Some(group) = problem.group else {
            diagnostics.push(diagnostic);
            continue;
        };
        match groups.iter_mut().find(|(g, ..)| *g == group) {
            Some((_, _, lines)) => lines.push(diagnostic.line),
            None => {
                groups.push((group, diagnostics.len(), vec![diagnostic.line]));
                diagnostics.push(diagnostic);
            }
        }
    }
    for (_, first, lines) in groups {
        if let [_, more @ ..] = &lines[..]
            && !more.is_empty()
        {
            let first = &mut diagnostics[first];
            first.message = format!(
                "{} (and {} more like it, at lines {})",
                first.message,
                more.len(),
                lines_listed(more)
            );
        }
    }
    diagnostics.extend(others.into_iter().map(|p| p.diagnostic(file, text)));
    diagnostics
}

/// Line numbers joined, the first twenty and how many more.
fn lines_listed(lines: &[usize]) -> String {
    const SHOWN: usize = 20;
    let shown: Vec<String> = lines.iter().take(SHOWN).map(usize::to_string).collect();
    let mut list = shown.join(", ");
    if lines.len() > SHOWN {
        list.push_str(&format!(" and {} more", lines.len() - SHOWN));
    }
    list
}

/// Reads the URDF `text` and builds the model of the chain `options` chooses; on failure
/// every error found (warnings dropped).
pub fn read(text: &str, options: &UrdfOptions) -> Result<UrdfModel, Vec<Problem>> {
    let mut problems = UrdfProblems::new(options.snap);
    let document = xml::read(text, &mut problems);
    from_document(document, problems, options)
}

/// The chain `options` chooses from `document` (read by the URDF or the MJCF front end,
/// `None` after an error), its problems so far in `problems`: the tree checks, the fold,
/// the validation that follows the chain.
pub(crate) fn from_document(
    document: Option<xml::Document>,
    mut problems: UrdfProblems,
    options: &UrdfOptions,
) -> Result<UrdfModel, Vec<Problem>> {
    let model = document.and_then(|document| {
        let tree = tree::Tree::new(&document, &mut problems)?;
        let chain = tree.chain(
            options.base.as_deref(),
            options.tip.as_deref(),
            &mut problems,
        )?;
        let model = fold::model(&document, &tree, &chain, options, &mut problems)?;
        Some((model, other_joints(&document, &chain)))
    });
    let snapped = problems.snapped;
    let problems = problems.into_problems();
    let has_errors = problems.iter().any(|p| p.severity == Severity::Error);
    match model {
        Some((model, other_joints)) if !has_errors => Ok(UrdfModel {
            model,
            warnings: problems,
            other_joints,
            snapped,
        }),
        _ => Err(problems
            .into_iter()
            .filter(|p| p.severity == Severity::Error)
            .collect()),
    }
}

/// The joints of `document` that are not on `chain` or are fixed on it.
fn other_joints(document: &xml::Document, chain: &tree::Chain) -> Vec<(String, &'static str)> {
    let mut on_chain = vec![false; document.joints.len()];
    for &j in &chain.path {
        on_chain[j] = true;
    }
    (document.joints.iter().zip(on_chain))
        .filter_map(|(joint, on)| match (on, joint.kind) {
            (true, xml::Kind::Fixed) => Some((joint.name.clone(), "a fixed joint")),
            (true, _) => None,
            (false, _) => Some((joint.name.clone(), "off the chain")),
        })
        .collect()
}

/// [`read`] with diagnostics located in `file`.
pub fn parse(text: &str, file: &str, options: &UrdfOptions) -> Result<super::Described, Errors> {
    match read(text, options) {
        Ok(read) => Ok(super::Described {
            model: read.model,
            warnings: diagnostics(&read.warnings, file, text),
            snapped: read.snapped,
        }),
        Err(problems) => Err(Errors::new(diagnostics(&problems, file, text))
            .unwrap_or_else(|| super::internal(file))),
    }
}
