//! Derivation: from a [`Model`], every expression the entry points need, built once, and
//! the [table](EntryPoint) of those entry points that every printer consumes.
//!
//! ```text
//! derive(model) = normalise → canonical form and facts → arena (u, s*, g, ‖s*‖²,
//!                 partials of u, G and S; frames, Jacobian) → one EntryPoint per function,
//!                 its code scheduled (CSE, placement, names) and its operations counted
//! ```
//!
//! Structural facts decided at compile time on the canonical trig-polynomial form
//! ([`crate::trig::facts`]) prune the work: a joint whose swing angle is identically zero
//! gets no terms at all, and where an entry of `∇θ̂_i` is identically constant (−1 for
//! joint `i` itself, Sec. 3.2; 0 where `u` ignores a joint) its partials, and its row and
//! column of the Hessian, are never built. The swing terms are derived for unit gravity
//! and normalised masses ([`normalise`]); `terms_joint_i` scales them back.
//!
//! A printer ([`crate::emit`] for Rust) reads a [`Derivation`]: the model, the facts, the
//! canonical form (for formulas) and the entry points; it adds no node and counts
//! nothing.

mod canonical;
mod flat;
mod forms;
mod names;
pub mod normalise;
pub mod parametric;
pub mod regressor;
mod single;
mod table;

pub use crate::trig::JointFacts;
pub use canonical::{Canonical, canonical, physical};
pub use forms::{Side, SwingForms};
pub use normalise::Scales;
pub use parametric::Parametric;
pub use regressor::Regressor;
pub use table::{
    Angle, Array, Body, EntryPoint, EntryStats, Kind, Operations, Order, Step, TermsOut,
};

use crate::expr::{Arena, Id};
use crate::kinematics;
use crate::model::Model;

/// Why an arm cannot be derived: numbers `f64` cannot carry through the derivation.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum DeriveError {
    /// A number of the description is infinite or NaN.
    #[error("{what} is {value}; the compiler derives only from finite numbers")]
    NotFinite {
        /// Which number (`link 3's mass`), joints numbered from 1.
        what: String,
        /// Its value.
        value: f64,
    },
    /// Gravity is the zero vector, so no swing angle is defined.
    #[error("gravity_up is zero; the swing angles need a direction of gravity")]
    NoGravity,
    /// A product or sum of the description's numbers is too large for `f64`.
    #[error(
        "{what} overflow f64 arithmetic; the description's numbers are beyond the \
         admissible ranges"
    )]
    Overflow {
        /// What overflowed.
        what: String,
    },
}

/// Everything derived for one arm.
pub struct Derivation {
    /// The canonical form, the facts, the model and its normalisation.
    pub canonical: Canonical,
    /// The arena holding every expression.
    pub arena: Arena,
    /// One entry per joint, base to hand.
    pub joints: Vec<SwingForms>,
    /// Hand position in the base frame.
    pub position: [Id; 3],
    /// Hand rotation, row-major.
    pub rotation: [[Id; 3]; 3],
    /// Geometric Jacobian, six rows of `n`.
    pub jacobian: Vec<Vec<Id>>,
    /// The entry points, in the order a printer writes them: per joint `terms_joint_i`,
    /// `value_joint_i_into`, `gradient_joint_i_into`, `hessian_joint_i_into`; then the
    /// all-joint ones
    /// (value, gradient, Hessian); then `hand_pose_of` and `jacobian_of`.
    pub entry_points: Vec<EntryPoint>,
    /// The derivation with the run-time parameters as symbols, when the description
    /// has any; the rest of the derivation is for their defaults.
    pub parametric: Option<Parametric>,
}

/// Derives every closed form of `model` and its entry points, deciding its structural
/// facts first; an error where its numbers cannot be carried through `f64`. The
/// fixed-value entry points are those of the parameters' defaults
/// ([`Model::at_defaults`]); with parameters, [`Derivation::parametric`] holds them as
/// symbols.
pub fn derive(model: &Model) -> Result<Derivation, DeriveError> {
    let parametric = parametric::parametric(model)?;
    let model = &model.at_defaults();
    let canonical = canonical(model)?;
    let n = model.dof();
    let mut arena = Arena::new();
    let terms = kinematics::swing_terms(&canonical.normalised, &mut arena);
    let joints: Vec<SwingForms> = (terms.iter().zip(&canonical.facts).enumerate())
        .map(|(i, (t, facts))| SwingForms::new(&mut arena, t, facts.clone(), i, n))
        .collect();
    let frames = kinematics::frames(model, &mut arena);
    let jacobian = kinematics::jacobian(&mut arena, &frames);
    if arena.overflowed() {
        return Err(DeriveError::Overflow {
            what: "the closed forms".to_string(),
        });
    }
    let zero = arena.number(0.0);
    let (position, rotation) = match frames.last() {
        Some(hand) => (hand.origin, hand.rotation),
        None => ([zero; 3], [[zero; 3]; 3]),
    };
    let names = names::names(&joints, &frames, &jacobian);
    let scale = canonical.scales.terms();
    let mut entry_points = Vec::new();
    for (i, joint) in joints.iter().enumerate() {
        entry_points.push(single::terms(&arena, &names, joint, i, scale));
        for order in Order::ALL {
            entry_points.push(flat::joint(&arena, &names, &joints, i, order));
        }
    }
    for order in Order::ALL {
        entry_points.push(flat::flat(&arena, &names, &joints, order));
    }
    entry_points.push(single::hand_pose(&arena, &names, &position, &rotation));
    entry_points.push(single::jacobian(&arena, &names, &jacobian));
    Ok(Derivation {
        canonical,
        arena,
        joints,
        position,
        rotation,
        jacobian,
        entry_points,
        parametric,
    })
}

impl Derivation {
    /// The model derived.
    pub fn model(&self) -> &Model {
        &self.canonical.model
    }

    /// The structural facts of every joint.
    pub fn facts(&self) -> &[JointFacts] {
        &self.canonical.facts
    }

    /// The entry point of `kind`, if the derivation has one.
    pub fn entry_point(&self, kind: Kind) -> Option<&EntryPoint> {
        self.entry_points.iter().find(|e| e.kind == kind)
    }

    /// The operation counts of the swing-angle entry points, as `swingarm compile
    /// --stats` prints them: the single-joint ones of every joint whose swing angle is not
    /// identically zero,
    /// by order, then the flat ones.
    pub fn statistics(&self) -> Vec<EntryStats> {
        let mut single: Vec<&EntryPoint> = (self.entry_points.iter())
            .filter(|e| match e.kind {
                Kind::Swing { joint, .. } => !self.joints[joint].is_zero(),
                _ => false,
            })
            .collect();
        single.sort_by_key(|e| (e.kind.order(), e.kind));
        let flat = (self.entry_points.iter()).filter(|e| matches!(e.kind, Kind::Flat { .. }));
        (single.into_iter().chain(flat))
            .map(|e| EntryStats {
                name: e.kind.name(),
                operations: e.operations,
            })
            .collect()
    }
}
