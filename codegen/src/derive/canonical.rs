//! The canonical trig-polynomial form of each joint's swing terms, and the structural
//! facts decided on it: what [`super::derive`] prunes by and [`crate::formulas`] prints.

use super::DeriveError;
use super::normalise::{Scales, normalised};
use crate::kinematics::SwingTerms;
use crate::model::Model;
use crate::trig::{JointFacts, TrigPoly, joint_facts, swing_polynomials};

/// The swing terms of every joint in canonical form, for the normalised model.
#[derive(Clone, Debug)]
pub struct Canonical {
    /// The model as described (its name, summary and gravity are what formulas print).
    pub model: Model,
    /// The model the terms are derived from: unit gravity, masses divided by
    /// [`Scales::mass`].
    pub normalised: Model,
    /// What the normalised terms are multiplied by to give the physical ones.
    pub scales: Scales,
    /// `s*_{i−1}`, `g` in frame `i − 1`, `u_i1`, `u_i2` of each joint, normalised.
    pub terms: Vec<SwingTerms<TrigPoly>>,
    /// The same in physical units (`u` times [`Scales::terms`], `g` times `‖g‖`, `s*`
    /// times [`Scales::moments`]), as formulas print them; every coefficient finite.
    pub physical: Vec<SwingTerms<TrigPoly>>,
    /// The structural facts of each joint.
    pub facts: Vec<JointFacts>,
}

/// The canonical form of `model`'s swing terms and their facts.
pub fn canonical(model: &Model) -> Result<Canonical, DeriveError> {
    let (normalised, scales) = normalised(model)?;
    let n = model.dof();
    let terms = swing_polynomials(&normalised);
    let physical = (terms.iter().enumerate())
        .map(|(i, t)| {
            physical(t, &scales).ok_or_else(|| DeriveError::Overflow {
                what: format!("the torques of joint {}", i + 1),
            })
        })
        .collect::<Result<Vec<_>, _>>()?;
    let facts = (terms.iter().enumerate())
        .map(|(joint, t)| joint_facts(joint, n, t))
        .collect();
    Ok(Canonical {
        model: model.clone(),
        normalised,
        scales,
        terms,
        physical,
        facts,
    })
}

/// `terms` in physical units, `None` when a coefficient would not be finite (the
/// canonical form drops what it cannot carry, so that is checked before scaling).
fn physical(terms: &SwingTerms<TrigPoly>, scales: &Scales) -> Option<SwingTerms<TrigPoly>> {
    let scale =
        |p: &TrigPoly, factor: f64| (p.max_abs() * factor).is_finite().then(|| p.scale(factor));
    let [sx, sy, sz] = &terms.s_star;
    let [gx, gy, gz] = &terms.gravity;
    let moments = scales.moments();
    Some(SwingTerms {
        s_star: [
            scale(sx, moments)?,
            scale(sy, moments)?,
            scale(sz, moments)?,
        ],
        gravity: [
            scale(gx, scales.gravity)?,
            scale(gy, scales.gravity)?,
            scale(gz, scales.gravity)?,
        ],
        u1: scale(&terms.u1, scales.terms())?,
        u2: scale(&terms.u2, scales.terms())?,
    })
}
