//! Structural facts of each joint's swing angle, decided exactly: on the chain's
//! [`Train`]s (what the compiler uses, polynomial in the joint count) or on the canonical
//! form (the exhaustive expansion, which the tests hold the trains to).

use super::TrigPoly;
use super::chain::swing_trains;
use super::train::Train;
use crate::kinematics::SwingTerms;
use crate::model::{Model, Precision};

/// What deciding the facts needs of a form of trig polynomials: exact zero tests, exact
/// derivatives, sums, products, values (for screening) and constant ratios.
pub trait Exact: Clone {
    /// Whether it is identically zero.
    fn vanishes(&self) -> bool;
    /// `∂/∂q_{joint+1}`.
    fn derivative(&self, joint: usize) -> Self;
    /// `self + other`.
    fn plus(&self, other: &Self) -> Self;
    /// `self − other`.
    fn minus(&self, other: &Self) -> Self;
    /// `self · other`.
    fn times(&self, other: &Self) -> Self;
    /// The value at `q`.
    fn value(&self, q: &[f64]) -> f64;
    /// An upper bound of the magnitude of its coefficients, for the screening's floor.
    fn size(&self) -> f64;
    /// `Some(c)` when `self ≡ c · other`.
    fn ratio(&self, other: &Self) -> Option<f64>;
    /// Whether the products of Eq. 8's confirmation are affordable in this form.
    fn may_expand(u1: &Self, u2: &Self) -> bool;
}

impl Exact for TrigPoly {
    fn vanishes(&self) -> bool {
        self.is_zero()
    }
    fn derivative(&self, joint: usize) -> Self {
        self.diff(joint)
    }
    fn plus(&self, other: &Self) -> Self {
        self + other
    }
    fn minus(&self, other: &Self) -> Self {
        self - other
    }
    fn times(&self, other: &Self) -> Self {
        self * other
    }
    fn value(&self, q: &[f64]) -> f64 {
        self.eval(q)
    }
    fn size(&self) -> f64 {
        self.max_abs()
    }
    fn ratio(&self, other: &Self) -> Option<f64> {
        self.constant_ratio(other)
    }
    fn may_expand(u1: &Self, u2: &Self) -> bool {
        let longest = u1.len().max(u2.len());
        longest.saturating_mul(longest) <= MAX_CONFIRMATION_PAIRS
    }
}

impl Exact for Train {
    fn vanishes(&self) -> bool {
        self.is_zero()
    }
    fn derivative(&self, joint: usize) -> Self {
        self.diff(joint)
    }
    fn plus(&self, other: &Self) -> Self {
        self.add(other)
    }
    fn minus(&self, other: &Self) -> Self {
        self.sub(other)
    }
    fn times(&self, other: &Self) -> Self {
        self.mul(other)
    }
    fn value(&self, q: &[f64]) -> f64 {
        self.eval(q)
    }
    fn size(&self) -> f64 {
        self.magnitude_norm()
    }
    fn ratio(&self, other: &Self) -> Option<f64> {
        self.constant_ratio(other)
    }
    fn may_expand(_: &Self, _: &Self) -> bool {
        true
    }
}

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
    /// `s*_{i−1} ≡ 0`: the links beyond joint `i` balance about its origin (or are
    /// massless).
    pub s_star_zero: bool,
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
    /// The joint's conditioning `max_q |u_i| / (|s*_{i−1}| |g|)`, the product of the
    /// sines of the angles `s*_{i−1}` and `g` make with its axis, at [`CONDITIONING_PROBES`]
    /// configurations (0 when `u` vanishes identically, or `s*` at every one).
    pub conditioning: f64,
    /// `Some(bound)` when the swing angle is not identically zero but the conditioning is
    /// at most the description's precision bound ([`Precision::bound`]): the joint is
    /// degenerate to within the description's precision, and treated as degenerate.
    pub within_precision: Option<f64>,
}

impl JointFacts {
    /// Why the joint is degenerate — `θ̂_i ≡ 0` because Eq. 7 holds everywhere — in words;
    /// `None` when its swing angle is not identically zero.
    pub fn degeneracy(&self) -> Option<String> {
        if let Some(bound) = self.within_precision {
            return Some(format!(
                "to within the description's precision (conditioning {:.1e}, at most the \
                 bound {bound:.1e} its rounded quarter turns allow)",
                self.conditioning
            ));
        }
        if !self.swing_identically_zero {
            return None;
        }
        Some(
            match (self.s_star_along_axis, self.gravity_along_axis) {
                (true, true) => {
                    "its axis is parallel to gravity and the centre of mass it carries lies on it"
                }
                (false, true) => "its axis is parallel to gravity",
                (true, false) => "the centre of mass it carries lies on its axis",
                (false, false) => "u_i1 and u_i2 vanish everywhere",
            }
            .to_owned(),
        )
    }

    /// Whether the joint is degenerate — `θ̂_i ≡ 0` by Eq. 7 — exactly or to within the
    /// description's precision: the one classification every command and printer uses.
    pub fn is_degenerate(&self) -> bool {
        self.swing_identically_zero || self.within_precision.is_some()
    }

    /// Whether `u_i1` or `u_i2` changes with `q_{joint+1}`; when neither does, entry
    /// `joint` of `∇θ̂_i` is identically 0 (and so is that row and column of the Hessian).
    pub fn depends_on(&self, joint: usize) -> bool {
        self.u1_depends_on.get(joint).copied().unwrap_or(false)
            || self.u2_depends_on.get(joint).copied().unwrap_or(false)
    }
}

/// The facts of every joint of `model`, base to hand, decided on its trains and
/// [`classify`]d by the description's precision.
pub fn facts(model: &Model) -> Vec<JointFacts> {
    let n = model.dof();
    let mut facts: Vec<JointFacts> = swing_trains(model)
        .iter()
        .enumerate()
        .map(|(joint, terms)| joint_facts(joint, n, terms))
        .collect();
    classify(&mut facts, model.precision);
    facts
}

/// The one decision of which joints are degenerate to within the description's
/// precision: those whose swing angle is not identically zero and whose conditioning is
/// at most `precision.bound()` (never, when the description rounded nothing). Such a
/// joint is treated as the exactly degenerate ones are: no gradient, no constant entries.
pub fn classify(facts: &mut [JointFacts], precision: Precision) {
    let bound = precision.bound();
    for f in facts {
        if !f.swing_identically_zero && bound > 0.0 && f.conditioning <= bound {
            f.within_precision = Some(bound);
            f.self_slope_is_minus_one = false;
            f.gradient_constant = vec![None; f.gradient_constant.len()];
        }
    }
}

/// How many configurations a joint's conditioning is the largest of.
pub const CONDITIONING_PROBES: usize = 16;

/// `max_q |u| / (|s*| |g|)` over [`CONDITIONING_PROBES`] configurations; `|u|² =
/// (g_x² + g_y²)(s*_x² + s*_y²)`, so it is the product of the two sines.
fn conditioning<P: Exact>(terms: &SwingTerms<P>) -> f64 {
    let norm = |v: &[f64]| v.iter().map(|x| x * x).sum::<f64>().sqrt();
    (0..CONDITIONING_PROBES)
        .filter_map(|p| {
            let q = probe(p, PROBE_JOINTS);
            let u = norm(&[terms.u1.value(&q), terms.u2.value(&q)]);
            let s: Vec<f64> = terms.s_star.iter().map(|x| x.value(&q)).collect();
            let g: Vec<f64> = terms.gravity.iter().map(|x| x.value(&q)).collect();
            let den = norm(&s) * norm(&g);
            (den > 0.0 && den.is_finite()).then(|| (u / den).min(1.0))
        })
        .fold(0.0, f64::max)
}

/// The facts of joint `joint` (zero-based) of an arm of `n` joints, from its swing terms
/// in either form.
pub fn joint_facts<P: Exact>(joint: usize, n: usize, terms: &SwingTerms<P>) -> JointFacts {
    let (u1, u2) = (&terms.u1, &terms.u2);
    let swing_identically_zero = u1.vanishes() && u2.vanishes();
    let self_slope_is_minus_one = !swing_identically_zero
        && u1.derivative(joint).plus(u2).vanishes()
        && u2.derivative(joint).minus(u1).vanishes();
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
    let along_axis = |v: &[P; 3]| v[0].vanishes() && v[1].vanishes();
    JointFacts {
        joint,
        swing_identically_zero,
        s_star_along_axis: along_axis(&terms.s_star),
        s_star_zero: terms.s_star.iter().all(P::vanishes),
        gravity_along_axis: along_axis(&terms.gravity),
        self_slope_is_minus_one,
        u1_depends_on: (0..n).map(|j| !u1.derivative(j).vanishes()).collect(),
        u2_depends_on: (0..n).map(|j| !u2.derivative(j).vanishes()).collect(),
        gradient_constant,
        conditioning: if swing_identically_zero {
            0.0
        } else {
            conditioning(terms)
        },
        within_precision: None,
    }
}

/// The most pairs of terms a confirming expansion may multiply (`|u|²`); beyond it an
/// entry is reported as not constant, which is safe (it is then computed, not assumed).
/// The K-1207i needs at most 378² ≈ 143,000.
const MAX_CONFIRMATION_PAIRS: usize = 1 << 22;

/// `Some(c)` when `∂θ̂/∂q_{joint+1} ≡ c` for `θ̂ = Atan2[u1, u2]` (not both zero).
///
/// Eq. 8 is constant exactly when `∂u1/∂q_j·u2 − ∂u2/∂q_j·u1 ≡ c·(u1² + u2²)`, decided
/// exactly. Forming those products is the costly part, so the quotient is first evaluated
/// at a few configurations and only a constant candidate is multiplied out and
/// confirmed: the numbers only propose, the exact form decides.
fn gradient_constant<P: Exact>(u1: &P, u2: &P, joint: usize) -> Option<f64> {
    let (d1, d2) = (u1.derivative(joint), u2.derivative(joint));
    if d1.vanishes() && d2.vanishes() {
        return Some(0.0);
    }
    let scale = (u1.size() + u2.size()).powi(2);
    let n = PROBE_JOINTS;
    let quotient = |q: &[f64]| {
        let (a, b) = (u1.value(q), u2.value(q));
        let den = a * a + b * b;
        (den > 1e-9 * scale).then(|| (d1.value(q) * b - d2.value(q) * a) / den)
    };
    let values: Vec<f64> = (0..PROBES).filter_map(|p| quotient(&probe(p, n))).collect();
    let first = *values.first()?;
    if values
        .iter()
        .any(|v| (v - first).abs() > 1e-8 * (1.0 + first.abs()))
    {
        return None;
    }
    if !P::may_expand(u1, u2) {
        return None;
    }
    let numerator = d1.times(u2).minus(&d2.times(u1));
    if numerator.vanishes() {
        return Some(0.0);
    }
    numerator.ratio(&u1.times(u1).plus(&u2.times(u2)))
}

/// The screening configurations give every joint of any arm an angle (entry `j` does not
/// depend on the length asked for).
const PROBE_JOINTS: usize = crate::describe::MAX_JOINTS;

/// How many configurations [`gradient_constant`] screens with.
pub(super) const PROBES: usize = 3;

/// Configuration `p` of an arm of `n` joints for the screening: angles in `[−π, π)` with
/// no special relation between them (an additive recurrence with the golden and plastic
/// ratios).
pub(super) fn probe(p: usize, n: usize) -> Vec<f64> {
    const GOLDEN: f64 = 0.618_033_988_749_894_9;
    const PLASTIC: f64 = 0.754_877_666_246_692_7;
    (0..n)
        .map(|j| {
            let x = (j + 1) as f64 * GOLDEN + (p + 1) as f64 * PLASTIC;
            std::f64::consts::TAU * (x - x.floor()) - std::f64::consts::PI
        })
        .collect()
}
