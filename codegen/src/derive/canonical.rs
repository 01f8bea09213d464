//! The structural facts of each joint's swing terms, decided on the chain's trains (what
//! [`super::derive`] prunes by), and the canonical trig-polynomial form where it is small
//! (what [`crate::formulas`] prints).

use super::DeriveError;
use super::normalise::{Scales, normalised};
use crate::kinematics::SwingTerms;
use crate::model::Model;
use crate::trig::{JointFacts, TrigPoly, classify, joint_facts, swing_expansions, swing_trains};

/// The facts of every joint and its swing terms in canonical form where small.
#[derive(Clone, Debug)]
pub struct Canonical {
    /// The model as described (its name, summary and gravity are what formulas print).
    pub model: Model,
    /// The model the terms are derived from: unit gravity, masses divided by
    /// [`Scales::mass`].
    pub normalised: Model,
    /// What the normalised terms are multiplied by to give the physical ones.
    pub scales: Scales,
    /// `s*_{i−1}`, `g` in frame `i − 1`, `u_i1`, `u_i2` of each joint in physical units
    /// (`u` times [`Scales::terms`], `g` times `‖g‖`, `s*` times [`Scales::moments`]), as
    /// formulas print them, every coefficient finite; `None` where the canonical form is
    /// too large to expand ([`crate::trig::MAX_EXPANDED_TERMS`]).
    pub physical: Vec<SwingTerms<Option<TrigPoly>>>,
    /// The structural facts of each joint, decided on trains.
    pub facts: Vec<JointFacts>,
}

/// The canonical form of `model`'s swing terms and their facts.
pub fn canonical(model: &Model) -> Result<Canonical, DeriveError> {
    let (normalised, scales) = normalised(model)?;
    let n = model.dof();
    let expansions = swing_expansions(&normalised);
    let physical = (expansions.iter().enumerate())
        .map(|(i, t)| {
            physical(t, &scales, 1.0).ok_or_else(|| DeriveError::Overflow {
                what: format!("the torques of joint {}", i + 1),
            })
        })
        .collect::<Result<Vec<_>, _>>()?;
    let mut facts: Vec<JointFacts> = (swing_trains(&normalised).iter().enumerate())
        .map(|(joint, t)| joint_facts(joint, n, t))
        .collect();
    classify(&mut facts, model.precision);
    Ok(Canonical {
        model: model.clone(),
        normalised,
        scales,
        physical,
        facts,
    })
}

/// `terms` in physical units, divided by `divisor` (1, or the scale of a run-time
/// parameter's symbol: the terms per unit of it), `None` when a coefficient would not be
/// finite (the canonical form drops what it cannot carry, so that is checked before
/// scaling).
pub fn physical(
    terms: &SwingTerms<Option<TrigPoly>>,
    scales: &Scales,
    divisor: f64,
) -> Option<SwingTerms<Option<TrigPoly>>> {
    let scale = |p: &Option<TrigPoly>, factor: f64| match p {
        None => Some(None),
        Some(p) => (p.max_abs() * factor)
            .is_finite()
            .then(|| Some(p.scale(factor))),
    };
    let [sx, sy, sz] = &terms.s_star;
    let [gx, gy, gz] = &terms.gravity;
    let moments = scales.moments() / divisor;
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
        u1: scale(&terms.u1, scales.terms() / divisor)?,
        u2: scale(&terms.u2, scales.terms() / divisor)?,
    })
}
