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
mod tree;
mod xml;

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
}

impl Problem {
    fn error(place: Place, message: String) -> Problem {
        Problem {
            place,
            severity: Severity::Error,
            message,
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
pub(super) fn quoted(name: &str) -> String {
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

/// Problems in the order found.
#[derive(Debug, Default)]
pub(crate) struct UrdfProblems(Vec<Problem>);

impl UrdfProblems {
    fn push(&mut self, problem: Problem) {
        self.0.push(problem);
    }

    fn error_at(&mut self, offset: usize, message: String) {
        self.push(Problem::error(Place::Offset(offset), message));
    }

    fn warn_at(&mut self, offset: usize, message: String) {
        self.push(Problem {
            place: Place::Offset(offset),
            severity: Severity::Warning,
            message,
        });
    }

    fn has_errors(&self) -> bool {
        self.0.iter().any(|p| p.severity == Severity::Error)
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
}

/// Every problem as a diagnostic of `file` (whose text is `text`), in one pass over the
/// text; problems about `base`, `tip` or the whole URDF name the file without a position.
pub fn diagnostics(problems: &[Problem], file: &str, text: &str) -> Vec<Diagnostic> {
    let (offsets, others): (Vec<&Problem>, Vec<&Problem>) =
        (problems.iter()).partition(|p| matches!(p.place, Place::Offset(_)));
    let located = offsets.into_iter().map(|p| match p.place {
        Place::Offset(offset) => (offset, p.severity, p.message.clone()),
        _ => (0, p.severity, p.message.clone()),
    });
    let mut diagnostics = Diagnostic::at_offsets(file, text, located);
    diagnostics.extend(others.into_iter().map(|p| p.diagnostic(file, text)));
    diagnostics
}

/// Reads the URDF `text` and builds the model of the chain `options` chooses; on failure
/// every error found (warnings dropped).
pub fn read(text: &str, options: &UrdfOptions) -> Result<UrdfModel, Vec<Problem>> {
    let mut problems = UrdfProblems::default();
    let model = xml::read(text, &mut problems).and_then(|document| {
        let tree = tree::Tree::new(&document, &mut problems)?;
        let chain = tree.chain(
            options.base.as_deref(),
            options.tip.as_deref(),
            &mut problems,
        )?;
        let model = fold::model(&document, &tree, &chain, options, &mut problems)?;
        Some((model, other_joints(&document, &chain)))
    });
    match model {
        Some((model, other_joints)) if !problems.has_errors() => Ok(UrdfModel {
            model,
            warnings: problems.0,
            other_joints,
        }),
        _ => Err(problems
            .0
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
        }),
        Err(problems) => Err(Errors::new(diagnostics(&problems, file, text))
            .unwrap_or_else(|| super::internal(file))),
    }
}
