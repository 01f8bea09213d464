//! Structural facts of each joint's swing angle, decided exactly in canonical form.

use super::{TrigPoly, swing_polynomials};
use crate::kinematics::SwingTerms;
use crate::model::Model;

/// What is true of joint `i`'s `u_i1`, `u_i2` at every configuration.
#[derive(Clone, Debug, PartialEq)]
pub struct JointFacts {
    /// The joint, zero-based (joint `i` of the paper is `joint + 1`).
    pub joint: usize,
    /// `u_i1 ≡ u_i2 ≡ 0`: Eq. 7 holds everywhere and `θ̂_i ≡ 0` (joint 7 of the K-1207i).
    pub swing_identically_zero: bool,
    /// The x and y components of `s*_{i−1}` vanish identically: `s*_{i−1}` is zero or
    /// parallel to `z_{i−1}` everywhere.
    pub s_star_along_axis: bool,
    /// The x and y components of `g` in frame `i − 1` vanish identically: gravity is
    /// parallel to `z_{i−1}` everywhere.
    pub gravity_along_axis: bool,
    /// `∂u_i1/∂q_i ≡ −u_i2` and `∂u_i2/∂q_i ≡ u_i1`, with `u` not identically zero: entry
    /// `i` of `∇θ̂_i` is identically −1, so row and column `i` of `H(θ̂_i)` vanish.
    pub self_slope_is_minus_one: bool,
    /// `u1_depends_on[j]`: whether `u_i1` changes with `q_{j+1}`.
    pub u1_depends_on: Vec<bool>,
    /// `u2_depends_on[j]`: whether `u_i2` changes with `q_{j+1}`.
    pub u2_depends_on: Vec<bool>,
    /// `gradient_constant[j]`: `Some(c)` when `∂θ̂_i/∂q_{j+1} ≡ c` wherever it is defined
    /// (−1 for the joint itself, 0 where `u` does not depend on `q_{j+1}`, and any other
    /// identity Eq. 8 hides: `∂θ̂_2/∂q1 ≡ 0` on the K-1207i although `u_2` depends on
    /// `q1`); all `None` when the swing angle is identically zero (Eq. 7 everywhere: no
    /// gradient to speak of).
    pub gradient_constant: Vec<Option<f64>>,
}

impl JointFacts {
    /// Whether `u_i1` or `u_i2` changes with `q_{joint+1}`; when neither does, entry
    /// `joint` of `∇θ̂_i` is identically 0 (and so is that row and column of the Hessian).
    pub fn depends_on(&self, joint: usize) -> bool {
        self.u1_depends_on.get(joint).copied().unwrap_or(false)
            || self.u2_depends_on.get(joint).copied().unwrap_or(false)
    }
}

/// The facts of every joint of `model`, base to hand.
pub fn facts(model: &Model) -> Vec<JointFacts> {
    let n = model.dof();
    swing_polynomials(model)
        .iter()
        .enumerate()
        .map(|(joint, terms)| joint_facts(joint, n, terms))
        .collect()
}

/// The facts of joint `joint` (zero-based) of an arm of `n` joints, from its swing terms
/// in canonical form.
pub fn joint_facts(joint: usize, n: usize, terms: &SwingTerms<TrigPoly>) -> JointFacts {
    let (u1, u2) = (&terms.u1, &terms.u2);
    let swing_identically_zero = u1.is_zero() && u2.is_zero();
    let self_slope_is_minus_one = !swing_identically_zero
        && (&u1.diff(joint) + u2).is_zero()
        && (&u2.diff(joint) - u1).is_zero();
    let gradient_constant = if swing_identically_zero {
        vec![None; n]
    } else {
        (0..n)
            .map(|j| {
                if j == joint && self_slope_is_minus_one {
                    Some(-1.0)
                } else {
                    gradient_constant(u1, u2, j)
                }
            })
            .collect()
    };
    let along_axis = |v: &[TrigPoly; 3]| v[0].is_zero() && v[1].is_zero();
    JointFacts {
        joint,
        swing_identically_zero,
        s_star_along_axis: along_axis(&terms.s_star),
        gravity_along_axis: along_axis(&terms.gravity),
        self_slope_is_minus_one,
        u1_depends_on: (0..n).map(|j| u1.depends_on(j)).collect(),
        u2_depends_on: (0..n).map(|j| u2.depends_on(j)).collect(),
        gradient_constant,
    }
}

/// `Some(c)` when `∂θ̂/∂q_{joint+1} ≡ c` for `θ̂ = Atan2[u1, u2]` (not both zero).
///
/// Eq. 8 is constant exactly when `∂u1/∂q_j·u2 − ∂u2/∂q_j·u1 ≡ c·(u1² + u2²)`, decided in
/// canonical form. Expanding those products is the costly part (hundreds of terms each
/// for the K-1207i), so the quotient is first evaluated at a few fixed configurations and
/// only a constant candidate is expanded and confirmed; the numbers never decide.
fn gradient_constant(u1: &TrigPoly, u2: &TrigPoly, joint: usize) -> Option<f64> {
    let (d1, d2) = (u1.diff(joint), u2.diff(joint));
    if d1.is_zero() && d2.is_zero() {
        return Some(0.0);
    }
    let quotient = |q: &[f64]| {
        let (a, b) = (u1.eval(q), u2.eval(q));
        let den = a * a + b * b;
        (den > 0.0).then(|| (d1.eval(q) * b - d2.eval(q) * a) / den)
    };
    let values: Vec<f64> = PROBES.iter().filter_map(|p| quotient(p)).collect();
    let first = *values.first()?;
    if values
        .iter()
        .any(|v| (v - first).abs() > 1e-8 * (1.0 + first.abs()))
    {
        return None;
    }
    let numerator = &(&d1 * u2) - &(&d2 * u1);
    if numerator.is_zero() {
        return Some(0.0);
    }
    numerator.constant_ratio(&(&u1.square() + &u2.square()))
}

/// Fixed configurations with no special relation between the angles (a low-discrepancy
/// sequence), for [`gradient_constant`]'s screening. Joints beyond the twelfth count as 0
/// there; the screening only proposes, the canonical form decides.
const PROBES: [[f64; 12]; 3] = [
    [
        0.4117, -2.0521, 1.3962, -0.7254, 2.6631, -1.6103, 0.9189, -2.8877, 1.8452, -0.2316,
        2.2307, -1.1702,
    ],
    [
        -1.3779, 0.8464, -2.4413, 1.9328, -0.1987, 2.9013, -2.1170, 0.5301, -0.9646, 2.4702,
        -1.7758, 1.1025,
    ],
    [
        2.1234, -0.5563, 0.2247, -2.6688, 1.4406, -1.0031, 2.7779, -1.9372, -0.4120, 1.6621,
        -2.9414, 0.6787,
    ],
];
