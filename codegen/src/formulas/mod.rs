//! The swing angles and their gradients of an arm written out as formulas, in text or
//! LaTeX, the way the paper prints them (Eqs. 44–49).
//!
//! Each joint's `θ̂_i = Atan2[u_i1, u_i2]` (Eq. 6) and `∂θ̂_i/∂q_j = (∂u_i1/∂q_j·u_i2 −
//! ∂u_i2/∂q_j·u_i1) / (u_i1² + u_i2²)` (Eq. 8) are brought to the canonical trig form of
//! [`crate::trig`], which writes products of cosines and sines as trig functions of sums of
//! joint angles (`cos(q2 + q3)`) and decides which entries are identically −1, 0 or
//! another constant. A common positive factor of `u_i1` and `u_i2` is divided out, which
//! changes neither Eq. 6 nor Eq. 8 (both are homogeneous in `u`), and so is one between
//! each numerator and denominator: the planar arm's joint 1 prints exactly Eq. 47 and
//! Eq. 49.
//!
//! Expanded numerators grow quickly with the number of joints (the K-1207i's run to
//! hundreds or thousands of terms), so a joint whose expansion would have more than
//! [`MAX_PRINTED_TERMS`] terms is printed in a structured form instead: Eq. 8 in terms of
//! named `u1`, `u2`, these written out when they are small, and otherwise in turn by
//! Eqs. 4–5 in terms of the components of `g` and `s*_{i−1}`.
//!
//! An arm with run-time parameters (a payload, link masses and centres of mass) prints,
//! by [`parameterised`], each quantity as its fixed bodies' part plus one part per
//! symbol (`m_p·c_p,x·(…)`, [`symbolic`]), and the facts of the defaults that other values
//! break as run-time states; [`formulas`] and [`render`] print the fixed form.

mod latex;
mod mathml;
mod number;
mod print;
mod printed;
mod render;
mod symbols;
mod text;

use crate::derive::{Canonical, DeriveError, canonical};
use crate::model::Model;
use crate::trig::{JointFacts, TrigPoly};

pub use printed::parameterised;
pub use render::{formulas, render};
pub use symbols::{JointSymbols, Linear, RuntimeState, Symbol, Symbolic, symbolic};

/// The most terms an expanded numerator or denominator may have; a joint with a larger
/// one is printed in a structured form.
pub const MAX_PRINTED_TERMS: usize = 40;

/// The most terms a named quantity of the structured form (`u1`, `g_x`, `s*_y`) may
/// have to be written out; larger ones are described by their size.
pub const MAX_DEFINED_TERMS: usize = 64;

/// The width (characters) a long written-out polynomial is broken at.
const WIDTH: usize = 88;

/// How formulas are written.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Style {
    /// Plain text with Unicode symbols: `θ̂_1 = Atan2[-(5cos(q1) + …), …]`.
    Text,
    /// LaTeX for display math: `\hat{\theta}_1 = \operatorname{Atan2}[…]`.
    Latex,
}

/// How a joint's formulas are shaped.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Form {
    /// `u_i1 ≡ u_i2 ≡ 0`: Eq. 7 holds everywhere and `θ̂_i ≡ 0`.
    Zero,
    /// Every gradient entry is a constant or an expanded `numerator / denominator`.
    Expanded,
    /// `u1`, `u2` are written out; gradient entries are Eq. 8 in terms of them.
    Named,
    /// `u1`, `u2` are too large to write out: they are given by Eqs. 4–5 in terms of the
    /// components of `g` and `s*_{i−1}`, and gradient entries by Eq. 8.
    Decomposed,
}

/// One entry `∂θ̂_i/∂q_j` of a gradient.
#[derive(Clone, Debug, PartialEq)]
pub enum Entry {
    /// Identically this constant (−1, 0 or another value).
    Constant(f64),
    /// `numerator / denominator`, expanded, with their common factor divided out.
    Ratio {
        /// `∂u1/∂q_j·u2 − ∂u2/∂q_j·u1`, divided by the common factor.
        numerator: TrigPoly,
        /// `u1² + u2²`, divided by the common factor.
        denominator: TrigPoly,
    },
    /// Eq. 8 in terms of the named `u1`, `u2`; a product whose derivative factor is
    /// identically zero is left out.
    Quotient {
        /// `∂u1/∂q_j ≡ 0`.
        u1_constant: bool,
        /// `∂u2/∂q_j ≡ 0`.
        u2_constant: bool,
    },
}

/// The formulas of one joint.
#[derive(Clone, Debug, PartialEq)]
pub struct JointFormulas {
    /// The joint, zero-based (printed from 1).
    pub joint: usize,
    /// Its structural facts.
    pub facts: JointFacts,
    /// How the formulas are shaped.
    pub form: Form,
    /// `u_i1 / factor` (Eq. 4), `None` when too large to expand (see
    /// [`crate::trig::MAX_EXPANDED_TERMS`]).
    pub u1: Option<TrigPoly>,
    /// `u_i2 / factor` (Eq. 5), `None` when too large to expand.
    pub u2: Option<TrigPoly>,
    /// The positive factor divided out of `u_i1` and `u_i2` (1 when none was found).
    pub factor: f64,
    /// `g_x`, `g_y`: the upward gravity vector in frame `i − 1`, x and y components
    /// (`None` when too large to expand).
    pub gravity: [Option<TrigPoly>; 2],
    /// `s*_x`, `s*_y`: `s*_{i−1}` (Eq. 3), x and y components (`None` when too large to
    /// expand).
    pub s_star: [Option<TrigPoly>; 2],
    /// `∂θ̂_i/∂q_j` for every joint `j`; empty for [`Form::Zero`].
    pub gradient: Vec<Entry>,
}

impl JointFormulas {
    /// The entries of the reduced gradient `ⁱ∇θ̂_i` (entry `i` removed), with their
    /// zero-based joints.
    pub fn reduced_gradient(&self) -> impl Iterator<Item = (usize, &Entry)> {
        self.gradient
            .iter()
            .enumerate()
            .filter(move |(j, _)| *j != self.joint)
    }
}

/// The formulas of every joint of `model`, base to hand; an error where its numbers
/// cannot be carried through `f64` (see [`crate::derive::normalise`]).
pub fn joint_formulas(model: &Model) -> Result<Vec<JointFormulas>, DeriveError> {
    Ok(selected_formulas(&canonical(model)?, None))
}

/// The formulas of joint `joint` (zero-based) only, or of every joint for `None`, in
/// physical units.
fn selected_formulas(canonical: &Canonical, joint: Option<usize>) -> Vec<JointFormulas> {
    (canonical.physical.iter().zip(&canonical.facts))
        .enumerate()
        .filter(|(i, _)| joint.is_none_or(|j| j == *i))
        .map(|(joint, (terms, facts))| {
            let [gx, gy, _] = terms.gravity.clone();
            let [sx, sy, _] = terms.s_star.clone();
            shape(JointFormulas {
                joint,
                facts: facts.clone(),
                form: Form::Zero,
                u1: terms.u1.clone(),
                u2: terms.u2.clone(),
                factor: 1.0,
                gravity: [gx, gy],
                s_star: [sx, sy],
                gradient: Vec::new(),
            })
        })
        .collect()
}

/// Chooses the form of `formulas` (which holds the unscaled `u`) and fills in the
/// gradient.
fn shape(mut formulas: JointFormulas) -> JointFormulas {
    if formulas.facts.is_degenerate() {
        return formulas;
    }
    fn printable(p: &Option<TrigPoly>) -> Option<TrigPoly> {
        p.as_ref().filter(|p| p.len() <= MAX_DEFINED_TERMS).cloned()
    }
    let (Some(u1), Some(u2)) = (printable(&formulas.u1), printable(&formulas.u2)) else {
        formulas.form = Form::Decomposed;
        formulas.gradient = quotients(&formulas);
        return formulas;
    };
    let factor = number::common_factor(u1.coefficients().chain(u2.coefficients()));
    let (u1, u2) = (u1.scale(1.0 / factor), u2.scale(1.0 / factor));
    formulas.factor = factor;
    let expanded = ratios(&formulas.facts, &u1, &u2);
    formulas.u1 = Some(u1);
    formulas.u2 = Some(u2);
    match expanded {
        Some(gradient) => {
            formulas.form = Form::Expanded;
            formulas.gradient = gradient;
        }
        None => {
            formulas.form = Form::Named;
            formulas.gradient = quotients(&formulas);
        }
    }
    formulas
}

/// Every entry expanded, or `None` when a numerator or the denominator would have more
/// than [`MAX_PRINTED_TERMS`] terms.
fn ratios(facts: &JointFacts, u1: &TrigPoly, u2: &TrigPoly) -> Option<Vec<Entry>> {
    let denominator = &u1.square() + &u2.square();
    if denominator.len() > MAX_PRINTED_TERMS {
        return None;
    }
    let mut gradient = Vec::with_capacity(facts.gradient_constant.len());
    for (j, constant) in facts.gradient_constant.iter().enumerate() {
        if let Some(c) = *constant {
            gradient.push(Entry::Constant(c));
            continue;
        }
        let numerator = &(&u1.diff(j) * u2) - &(&u2.diff(j) * u1);
        if numerator.len() > MAX_PRINTED_TERMS {
            return None;
        }
        let factor =
            number::common_factor(numerator.coefficients().chain(denominator.coefficients()));
        gradient.push(Entry::Ratio {
            numerator: numerator.scale(1.0 / factor),
            denominator: denominator.scale(1.0 / factor),
        });
    }
    Some(gradient)
}

/// Every entry as a constant or Eq. 8 in terms of the named `u1`, `u2`.
fn quotients(formulas: &JointFormulas) -> Vec<Entry> {
    let facts = &formulas.facts;
    formulas
        .facts
        .gradient_constant
        .iter()
        .enumerate()
        .map(|(j, constant)| match *constant {
            Some(c) => Entry::Constant(c),
            None => Entry::Quotient {
                u1_constant: !facts.u1_depends_on[j],
                u2_constant: !facts.u2_depends_on[j],
            },
        })
        .collect()
}
