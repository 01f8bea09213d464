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
