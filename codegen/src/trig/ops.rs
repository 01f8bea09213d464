//! Arithmetic on [`TrigPoly`]: sums, products by product to sum, exact derivatives.

use std::collections::BTreeMap;
use std::ops::{Add, Mul, Neg, Sub};

use super::{TrigPoly, accumulate};

/// The most cells [`TrigPoly::product_dense`] accumulates in (16 bytes each); wider
/// products use the sorted map.
const DENSE_CELLS: i64 = 1 << 20;

/// A box of frequencies `|k_j| ≤ reach_j` laid out as a dense array.
pub(super) struct Layout {
    /// `reach_j` per joint.
    reach: Vec<i64>,
    /// The index step of one unit of `k_j`.
    strides: Vec<i64>,
    /// The index of the zero frequency.
    center: i64,
    /// The number of cells.
    cells: i64,
}

impl Layout {
    /// The frequency stored at `index`.
    fn frequency(&self, index: usize) -> Vec<i32> {
        let mut rest = i64::try_from(index).unwrap_or(0);
        self.reach
            .iter()
            .map(|&r| {
                let width = 2 * r + 1;
                let e = rest % width - r;
                rest /= width;
                i32::try_from(e).unwrap_or(0)
            })
            .collect()
    }
}

/// The coefficients of `cos(a + b)`, `sin(a + b)`, `cos(a − b)`, `sin(a − b)` in
/// `(c₁ cos a + s₁ sin a)(c₂ cos b + s₂ sin b)`.
fn halves(c1: f64, s1: f64, c2: f64, s2: f64) -> (f64, f64, f64, f64) {
    (
        0.5 * (c1 * c2 - s1 * s2),
        0.5 * (s1 * c2 + c1 * s2),
        0.5 * (c1 * c2 + s1 * s2),
        0.5 * (s1 * c2 - c1 * s2),
    )
}

impl TrigPoly {
    /// `self + sign · other`, with the scale of the larger input.
    fn combine(&self, other: &TrigPoly, sign: f64) -> TrigPoly {
        let mut terms = self.terms.clone();
        for (k, &(c, s)) in &other.terms {
            let entry = terms.entry(k.clone()).or_insert((0.0, 0.0));
            entry.0 += sign * c;
            entry.1 += sign * s;
        }
        TrigPoly::finish(terms, self.max_abs().max(other.max_abs()))
    }

    /// `factor · self` (zero when `factor` is 0).
    pub fn scale(&self, factor: f64) -> TrigPoly {
        if factor == 0.0 {
            return TrigPoly::zero();
        }
        let terms = self
            .terms
            .iter()
            .map(|(k, &(c, s))| (k.clone(), (factor * c, factor * s)))
            .collect();
        TrigPoly::finish(terms, 0.0)
    }

    /// `self · other` (also `&a * &b`), products of cosines and sines turned into sums:
    ///
    /// ```text
    /// (c₁ cos a + s₁ sin a)(c₂ cos b + s₂ sin b)
    ///   = ½(c₁c₂ − s₁s₂) cos(a + b) + ½(c₁c₂ + s₁s₂) cos(a − b)
    ///   + ½(s₁c₂ + c₁s₂) sin(a + b) + ½(s₁c₂ − c₁s₂) sin(a − b).
    /// ```
    pub fn product(&self, other: &TrigPoly) -> TrigPoly {
        if let Some(c) = self.is_constant() {
            return other.scale(c);
        }
        if let Some(c) = other.is_constant() {
            return self.scale(c);
        }
        match self.dense_layout(other) {
            Some(layout) => self.product_dense(other, &layout),
            None => self.product_sparse(other),
        }
    }

    /// The product accumulated in a sorted map, for operands whose frequencies span too
    /// large a box for [`TrigPoly::product_dense`].
    pub(super) fn product_sparse(&self, other: &TrigPoly) -> TrigPoly {
        let mut terms = BTreeMap::new();
        for (a, &(c1, s1)) in &self.terms {
            for (b, &(c2, s2)) in &other.terms {
                let len = a.len().max(b.len());
                let entry = |k: &Vec<i32>, j: usize| k.get(j).copied().unwrap_or(0);
                let plus = (0..len)
                    .map(|j| entry(a, j).saturating_add(entry(b, j)))
                    .collect();
                let minus = (0..len)
                    .map(|j| entry(a, j).saturating_sub(entry(b, j)))
                    .collect();
                let (cos_plus, sin_plus, cos_minus, sin_minus) = halves(c1, s1, c2, s2);
                accumulate(&mut terms, plus, cos_plus, sin_plus);
                accumulate(&mut terms, minus, cos_minus, sin_minus);
            }
        }
        TrigPoly::finish(terms, self.max_abs() * other.max_abs())
    }

    /// The box `|k_j| ≤ reach_j` that holds every frequency of `self · other`, when it has
    /// at most [`DENSE_CELLS`] cells.
    pub(super) fn dense_layout(&self, other: &TrigPoly) -> Option<Layout> {
        let len = self.width().max(other.width());
        let reach: Vec<i64> = (0..len)
            .map(|j| i64::from(self.reach(j)) + i64::from(other.reach(j)))
            .collect();
        let mut strides = Vec::with_capacity(len);
        let mut cells: i64 = 1;
        for &r in &reach {
            strides.push(cells);
            cells = cells.checked_mul(2 * r + 1).filter(|&c| c <= DENSE_CELLS)?;
        }
        let center = reach.iter().zip(&strides).map(|(r, s)| r * s).sum();
        Some(Layout {
            reach,
            strides,
            center,
            cells,
        })
    }

    /// The product accumulated in a dense array over the box of `layout`: the cell of a
    /// frequency is linear in it, so each pair of terms costs two additions. Contributions
    /// reach each cell in the same order as in [`TrigPoly::product_sparse`]'s loops
    /// (deterministic), and `k` and `−k` are folded together afterwards.
    pub(super) fn product_dense(&self, other: &TrigPoly, layout: &Layout) -> TrigPoly {
        let offset = |k: &[i32]| -> i64 {
            k.iter()
                .zip(&layout.strides)
                .map(|(&e, s)| i64::from(e) * s)
                .sum()
        };
        let b_terms: Vec<(i64, f64, f64)> = other
            .terms
            .iter()
            .map(|(k, &(c, s))| (offset(k), c, s))
            .collect();
        // Every index lies in 0..cells by construction of the box.
        let mut cells = vec![(0.0_f64, 0.0_f64); usize::try_from(layout.cells).unwrap_or(0)];
        let mut add = |index: i64, c: f64, s: f64| {
            if let Some(cell) = usize::try_from(index).ok().and_then(|i| cells.get_mut(i)) {
                cell.0 += c;
                cell.1 += s;
            }
        };
        for (a, &(c1, s1)) in &self.terms {
            let base = layout.center + offset(a);
            for &(b, c2, s2) in &b_terms {
                let (cos_plus, sin_plus, cos_minus, sin_minus) = halves(c1, s1, c2, s2);
                add(base + b, cos_plus, sin_plus);
                add(base - b, cos_minus, sin_minus);
            }
        }
        let mut terms = BTreeMap::new();
        for (index, &(c, s)) in cells.iter().enumerate() {
            if c != 0.0 || s != 0.0 {
                accumulate(&mut terms, layout.frequency(index), c, s);
            }
        }
        TrigPoly::finish(terms, self.max_abs() * other.max_abs())
    }

    /// The length of the longest stored frequency.
    fn width(&self) -> usize {
        self.terms.keys().map(Vec::len).max().unwrap_or(0)
    }

    /// The largest `|k_joint|` over the frequencies.
    fn reach(&self, joint: usize) -> i32 {
        self.terms
            .keys()
            .map(|k| k.get(joint).map_or(0, |e| e.saturating_abs()))
            .max()
            .unwrap_or(0)
    }

    /// `∂self/∂q_{joint+1}` (joints zero-based), exactly:
    /// `∂/∂q_j [c cos(k·q) + s sin(k·q)] = k_j s cos(k·q) − k_j c sin(k·q)`.
    pub fn diff(&self, joint: usize) -> TrigPoly {
        let terms = self
            .terms
            .iter()
            .filter_map(|(k, &(c, s))| {
                let kj = f64::from(k.get(joint).copied().unwrap_or(0));
                (kj != 0.0).then(|| (k.clone(), (kj * s, -kj * c)))
            })
            .collect();
        TrigPoly::finish(terms, 0.0)
    }

    /// `self²`.
    pub fn square(&self) -> TrigPoly {
        self.product(self)
    }
}

impl Add for &TrigPoly {
    type Output = TrigPoly;

    fn add(self, other: &TrigPoly) -> TrigPoly {
        self.combine(other, 1.0)
    }
}

impl Sub for &TrigPoly {
    type Output = TrigPoly;

    fn sub(self, other: &TrigPoly) -> TrigPoly {
        self.combine(other, -1.0)
    }
}

impl Mul for &TrigPoly {
    type Output = TrigPoly;

    fn mul(self, other: &TrigPoly) -> TrigPoly {
        self.product(other)
    }
}

impl Neg for &TrigPoly {
    type Output = TrigPoly;

    fn neg(self) -> TrigPoly {
        self.scale(-1.0)
    }
}
