//! The canonical trig-polynomial form: sums of `c·cos(k·q)` and `s·sin(k·q)` with
//! collected coefficients, the form that decides identities and prints formulas.
//!
//! Every quantity the recursions of [`crate::kinematics`] build is a polynomial in the
//! cosines and sines of the joint angles. Products of cosines and sines are turned into
//! cosines and sines of integer combinations of the angles (product to sum:
//! `cos a · cos b = ½[cos(a − b) + cos(a + b)]`, and so on), so each quantity has exactly
//! one representation
//!
//! ```text
//! Σ_k  c_k · cos(k·q) + s_k · sin(k·q),     k ∈ Zⁿ, first non-zero entry of k positive,
//! ```
//!
//! with the zero frequency holding the constant. Since these functions are linearly
//! independent, two expressions are equal as functions of `q` exactly when their
//! canonical forms are equal: an identity is decided by comparing coefficients. That is
//! how [`facts`] finds a swing angle that is identically zero (Eq. 7 everywhere) and how
//! [`crate::formulas`] finds gradient entries that are identically −1, 0 or constant and
//! prints the paper's `cos(q2 + q3)`.
//!
//! # The one tolerance
//!
//! Coefficients are `f64`s built from the description's numbers, so a cancellation that is
//! exact in real arithmetic (`cos q·cos q + sin q·sin q − 1`) can leave a residue such as
//! `1e-17`. After every operation a coefficient whose magnitude is at most
//! [`RELATIVE_TOLERANCE`] times the operation's scale is set to zero, and a frequency
//! with both coefficients zero is removed. The scale is the larger of the biggest
//! coefficient magnitude of the result and of the inputs (their product, for a product),
//! so a sum that cancels completely leaves nothing behind rather than a polynomial made
//! of residues. Angles written exactly (`"pi/2"`) already give exact zeros (see
//! [`crate::angle::Angle::cos_sin`]); the tolerance only mops up rounding of floating
//! coefficients. It is the only tolerance of this module, and it is far below any
//! physical coefficient ratio of a real arm (the K-1207i's smallest ratios are around
//! `1e-6`).
//!
//! Frequencies are stored with trailing zero entries left off (the constant's frequency is
//! empty), so polynomials of arms of any size combine without padding; entry `j` of a
//! shorter frequency is 0.

mod chain;
mod facts;
mod ops;
mod ring;
mod train;

use std::collections::BTreeMap;

pub use chain::{swing_trains, swing_trains_with};
pub use facts::{CONDITIONING_PROBES, Exact, JointFacts, classify, facts, joint_facts};
pub use ring::{
    BoundedRing, MAX_EXPANDED_PAIRS, MAX_EXPANDED_TERMS, TrigRing, swing_expansions,
    swing_polynomials,
};
pub use train::{TRAIN_TOLERANCE, Train, TrigMatrix};

/// Coefficients at most this fraction of an operation's scale are rounding residues and
/// are dropped (see the [module documentation](self)).
pub const RELATIVE_TOLERANCE: f64 = 1e-12;

/// A real trig polynomial in the joint angles, in canonical form (see the
/// [module documentation](self)).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct TrigPoly {
    /// Frequency `k` (trailing zeros left off, first non-zero entry positive) →
    /// `(c, s)`, the coefficients of `cos(k·q)` and `sin(k·q)`; never `(0, 0)`, and `s`
    /// is 0 for the empty (constant) frequency.
    terms: BTreeMap<Vec<i32>, (f64, f64)>,
}

/// One frequency of a [`TrigPoly`]: `cos · cos(k·q) + sin · sin(k·q)`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Term<'a> {
    /// The frequency `k`, trailing zeros left off (empty for the constant); its first
    /// non-zero entry is positive.
    pub frequency: &'a [i32],
    /// Coefficient of `cos(k·q)` (the constant itself for the empty frequency).
    pub cos: f64,
    /// Coefficient of `sin(k·q)` (0 for the empty frequency).
    pub sin: f64,
}

impl Term<'_> {
    /// Entry `joint` (zero-based) of the frequency, 0 beyond its stored length.
    pub fn entry(&self, joint: usize) -> i32 {
        self.frequency.get(joint).copied().unwrap_or(0)
    }
}

impl TrigPoly {
    /// The zero polynomial.
    pub fn zero() -> TrigPoly {
        TrigPoly::default()
    }

    /// The constant `value`.
    pub fn constant(value: f64) -> TrigPoly {
        TrigPoly::from_term(&[], value, 0.0)
    }

    /// `cos q_{joint+1}` (joints zero-based).
    pub fn cos(joint: usize) -> TrigPoly {
        TrigPoly::from_term(&unit(joint), 1.0, 0.0)
    }

    /// `sin q_{joint+1}` (joints zero-based).
    pub fn sin(joint: usize) -> TrigPoly {
        TrigPoly::from_term(&unit(joint), 0.0, 1.0)
    }

    /// `cos · cos(k·q) + sin · sin(k·q)` for any integer frequency `k`, brought to
    /// canonical form (`k` negated if its first non-zero entry is negative).
    pub fn from_term(frequency: &[i32], cos: f64, sin: f64) -> TrigPoly {
        let mut terms = BTreeMap::new();
        accumulate(&mut terms, frequency.to_vec(), cos, sin);
        TrigPoly::finish(terms, 0.0)
    }

    /// Whether the polynomial is identically zero.
    pub fn is_zero(&self) -> bool {
        self.terms.is_empty()
    }

    /// `Some(c)` when the polynomial is identically the constant `c` (zero included).
    pub fn is_constant(&self) -> Option<f64> {
        match self.terms.len() {
            0 => Some(0.0),
            1 => self.terms.get(&[][..]).map(|&(c, _)| c),
            _ => None,
        }
    }

    /// Whether the polynomial changes with `q_{joint+1}` (joints zero-based).
    pub fn depends_on(&self, joint: usize) -> bool {
        self.terms
            .keys()
            .any(|k| k.get(joint).is_some_and(|&e| e != 0))
    }

    /// The value at the configuration `q` (rad); joints beyond `q.len()` count as 0.
    pub fn eval(&self, q: &[f64]) -> f64 {
        self.terms()
            .map(|t| {
                let phase: f64 = t
                    .frequency
                    .iter()
                    .zip(q)
                    .map(|(&k, &x)| f64::from(k) * x)
                    .sum();
                t.cos * phase.cos() + t.sin * phase.sin()
            })
            .sum()
    }

    /// The frequencies with their coefficients, in ascending lexicographic order of the
    /// frequency (the constant first): deterministic.
    pub fn terms(&self) -> impl Iterator<Item = Term<'_>> {
        self.terms.iter().map(|(k, &(cos, sin))| Term {
            frequency: k,
            cos,
            sin,
        })
    }

    /// The number of non-zero coefficients (a cosine and a sine of one frequency count as
    /// two terms); 0 for the zero polynomial.
    pub fn len(&self) -> usize {
        self.coefficients().count()
    }

    /// Whether the polynomial has no terms (it is identically zero).
    pub fn is_empty(&self) -> bool {
        self.is_zero()
    }

    /// The non-zero coefficients, in the order of [`TrigPoly::terms`], cosine before sine.
    pub fn coefficients(&self) -> impl Iterator<Item = f64> + '_ {
        self.terms
            .values()
            .flat_map(|&(c, s)| [c, s])
            .filter(|&x| x != 0.0)
    }

    /// The largest coefficient magnitude (0 for the zero polynomial).
    pub fn max_abs(&self) -> f64 {
        self.coefficients().fold(0.0, |m, x| m.max(x.abs()))
    }

    /// The joints (zero-based) the polynomial depends on, ascending.
    pub fn joints(&self) -> Vec<usize> {
        let len = self.terms.keys().map(Vec::len).max().unwrap_or(0);
        (0..len).filter(|&j| self.depends_on(j)).collect()
    }

    /// `Some(c)` when `self ≡ c · other` for a constant `c` (`other` not zero).
    pub fn constant_ratio(&self, other: &TrigPoly) -> Option<f64> {
        let (key, &(oc, os)) = other
            .terms
            .iter()
            .max_by(|a, b| pair_abs(*a.1).total_cmp(&pair_abs(*b.1)))?;
        let &(c, s) = self.terms.get(key).unwrap_or(&(0.0, 0.0));
        let ratio = if oc.abs() >= os.abs() { c / oc } else { s / os };
        (self - &other.scale(ratio)).is_zero().then_some(ratio)
    }

    /// Builds a polynomial from accumulated terms, dropping coefficients at most
    /// [`RELATIVE_TOLERANCE`] times `max(scale, largest coefficient)`.
    fn finish(mut terms: BTreeMap<Vec<i32>, (f64, f64)>, scale: f64) -> TrigPoly {
        let largest = terms
            .values()
            .fold(0.0_f64, |m, &(c, s)| m.max(c.abs()).max(s.abs()));
        let cut = RELATIVE_TOLERANCE * scale.max(largest);
        terms.retain(|_, (c, s)| {
            if c.abs() <= cut {
                *c = 0.0;
            }
            if s.abs() <= cut {
                *s = 0.0;
            }
            *c != 0.0 || *s != 0.0
        });
        TrigPoly { terms }
    }
}

/// The larger of a pair's magnitudes.
fn pair_abs((c, s): (f64, f64)) -> f64 {
    c.abs().max(s.abs())
}

/// The frequency of `q_{joint+1}` alone.
fn unit(joint: usize) -> Vec<i32> {
    let mut k = vec![0; joint + 1];
    k[joint] = 1;
    k
}

/// Adds `cos · cos(k·q) + sin · sin(k·q)` to `terms`, bringing `k` to canonical form:
/// trailing zeros dropped, negated (with the sine's sign) when its first non-zero entry is
/// negative, and the sine of the zero frequency (identically 0) discarded.
fn accumulate(terms: &mut BTreeMap<Vec<i32>, (f64, f64)>, mut k: Vec<i32>, cos: f64, sin: f64) {
    while k.last() == Some(&0) {
        k.pop();
    }
    let sin = match k.iter().find(|&&e| e != 0) {
        None => 0.0,
        Some(&first) if first < 0 => {
            k.iter_mut().for_each(|e| *e = -*e);
            -sin
        }
        Some(_) => sin,
    };
    if cos == 0.0 && sin == 0.0 {
        return;
    }
    let entry = terms.entry(k).or_insert((0.0, 0.0));
    entry.0 += cos;
    entry.1 += sin;
}

#[cfg(test)]
mod tests;
