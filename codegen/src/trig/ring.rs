//! [`TrigRing`]: the kinematic recursions evaluated in canonical trig-polynomial form.

use super::TrigPoly;
use crate::kinematics::{SwingTerms, swing_terms};
use crate::model::Model;
use crate::ring::Ring;

/// The [`Ring`] of [`TrigPoly`]s in the angles of an arm of `n` joints, so that
/// `kinematics::swing_terms(model, &mut TrigRing::new(n))` gives `u_i1`, `u_i2` in
/// canonical form.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct TrigRing {
    n: usize,
}

impl TrigRing {
    /// The ring for an arm of `n` joints.
    pub fn new(n: usize) -> TrigRing {
        TrigRing { n }
    }

    /// The number of joints.
    pub fn dof(&self) -> usize {
        self.n
    }
}

impl Ring for TrigRing {
    type Expr = TrigPoly;

    fn num(&mut self, value: f64) -> TrigPoly {
        TrigPoly::constant(value)
    }

    fn cos(&mut self, joint: usize) -> TrigPoly {
        debug_assert!(
            joint < self.n,
            "joint {joint} of an arm of {} joints",
            self.n
        );
        TrigPoly::cos(joint)
    }

    fn sin(&mut self, joint: usize) -> TrigPoly {
        debug_assert!(
            joint < self.n,
            "joint {joint} of an arm of {} joints",
            self.n
        );
        TrigPoly::sin(joint)
    }

    fn add(&mut self, a: &TrigPoly, b: &TrigPoly) -> TrigPoly {
        a + b
    }

    fn mul(&mut self, a: &TrigPoly, b: &TrigPoly) -> TrigPoly {
        a * b
    }

    fn neg(&mut self, a: &TrigPoly) -> TrigPoly {
        -a
    }

    fn sub(&mut self, a: &TrigPoly, b: &TrigPoly) -> TrigPoly {
        a - b
    }

    fn diff(&mut self, a: &TrigPoly, joint: usize) -> TrigPoly {
        a.diff(joint)
    }

    fn scale(&mut self, c: f64, a: &TrigPoly) -> TrigPoly {
        a.scale(c)
    }
}

/// `s*_{i−1}`, `g` in frame `i − 1`, `u_i1` and `u_i2` (Eqs. 3–5) of every joint of
/// `model`, in canonical form.
pub fn swing_polynomials(model: &Model) -> Vec<SwingTerms<TrigPoly>> {
    swing_terms(model, &mut TrigRing::new(model.dof()))
}

/// The most terms a quantity of [`swing_expansions`] may have; a larger one is not
/// expanded (bundled arms stay far below: the K-1207i's largest has 378).
pub const MAX_EXPANDED_TERMS: usize = 4096;

/// The most pairs of terms a product of [`swing_expansions`] may multiply.
pub const MAX_EXPANDED_PAIRS: usize = 1 << 16;

/// The [`Ring`] of canonical forms that stay small: an expression is `None` once it, or
/// anything it is made of, would exceed [`MAX_EXPANDED_TERMS`] terms or need a product of
/// more than [`MAX_EXPANDED_PAIRS`] pairs. The expansion of a general chain grows by
/// about three times per joint; this keeps its cost bounded, for the formulas to print
/// what is small. Facts are decided on trains, never on this.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct BoundedRing;

/// `p` when it is small enough.
fn bounded(p: TrigPoly) -> Option<TrigPoly> {
    (p.len() <= MAX_EXPANDED_TERMS).then_some(p)
}

impl Ring for BoundedRing {
    type Expr = Option<TrigPoly>;

    fn num(&mut self, value: f64) -> Option<TrigPoly> {
        Some(TrigPoly::constant(value))
    }

    fn cos(&mut self, joint: usize) -> Option<TrigPoly> {
        Some(TrigPoly::cos(joint))
    }

    fn sin(&mut self, joint: usize) -> Option<TrigPoly> {
        Some(TrigPoly::sin(joint))
    }

    fn add(&mut self, a: &Option<TrigPoly>, b: &Option<TrigPoly>) -> Option<TrigPoly> {
        bounded(a.as_ref()? + b.as_ref()?)
    }

    fn mul(&mut self, a: &Option<TrigPoly>, b: &Option<TrigPoly>) -> Option<TrigPoly> {
        let (a, b) = (a.as_ref()?, b.as_ref()?);
        // A zero factor gives zero, whatever the other is.
        if a.is_zero() || b.is_zero() {
            return Some(TrigPoly::zero());
        }
        if a.len().max(1).saturating_mul(b.len().max(1)) > MAX_EXPANDED_PAIRS {
            return None;
        }
        bounded(a * b)
    }

    fn neg(&mut self, a: &Option<TrigPoly>) -> Option<TrigPoly> {
        a.as_ref().map(|a| -a)
    }

    fn sub(&mut self, a: &Option<TrigPoly>, b: &Option<TrigPoly>) -> Option<TrigPoly> {
        bounded(a.as_ref()? - b.as_ref()?)
    }

    fn diff(&mut self, a: &Option<TrigPoly>, joint: usize) -> Option<TrigPoly> {
        a.as_ref().map(|a| a.diff(joint))
    }

    fn scale(&mut self, c: f64, a: &Option<TrigPoly>) -> Option<TrigPoly> {
        if c == 0.0 {
            return Some(TrigPoly::zero());
        }
        a.as_ref().map(|a| a.scale(c))
    }
}

/// `s*_{i−1}`, `g` in frame `i − 1`, `u_i1`, `u_i2` of every joint of `model` in
/// canonical form where they are small (see [`BoundedRing`]).
pub fn swing_expansions(model: &Model) -> Vec<SwingTerms<Option<TrigPoly>>> {
    swing_terms(model, &mut BoundedRing)
}
