//! [`Train`]: a trig polynomial held as a product of one small matrix per joint (a tensor
//! train), the form in which identities of a general chain are decided in polynomial time.
//!
//! The canonical form of [`TrigPoly`](super::TrigPoly) lists every frequency, and a general
//! spatial chain (no twist a quarter turn) has `u_i1`, `u_i2` with up to `3ⁿ/2`
//! frequencies: its cost is exponential in the joint count. The same quantities are
//! products of the chain's matrices, one per joint, each entry in `span{1, cos q_j,
//! sin q_j}`:
//!
//! ```text
//! f(q) = C_1(q_1) · C_2(q_2) ⋯ C_n(q_n),   C_j(q) = Σ_m C_j[m] φ_m(q),
//! φ_0 = 1, φ_{2f−1} = cos(f·q), φ_{2f} = sin(f·q),
//! ```
//!
//! with `C_1` a row and `C_n` a column. The products `∏_j φ_{m_j}(q_j)` are linearly
//! independent functions, so `f ≡ 0` exactly when the coefficient tensor
//! `T[m_1, …, m_n] = C_1[m_1] ⋯ C_n[m_n]` is zero, that is when its Frobenius norm is.
//! That norm is computed without expanding `T`: a sweep of QR factorisations from the
//! base to the hand carries only the triangular factor of the part already contracted
//! (the left-orthogonalisation of tensor trains), each step backward stable. Sums stack
//! the matrices block-diagonally, products take Kronecker products with product-to-sum
//! on each joint's frequencies, derivatives change one joint's matrix: every operation the
//! facts need costs a polynomial in the joint count and the matrices' sizes (at most 4
//! for the chain's quantities, 64 for the products of Eq. 8's constant test).
//!
//! # The tolerance
//!
//! `f` is taken to vanish when `‖T‖ ≤` [`TRAIN_TOLERANCE`] `· ‖|T|‖`, where `|T|` is the
//! tensor of the train with every matrix entry replaced by its magnitude: the sum of the
//! magnitudes of everything that was added to make each coefficient, the scale of the
//! rounding error of computing `T` in floating point. An exact identity leaves only that
//! rounding (relative size around `1e-15`); a quantity of an arm that is not identically
//! zero keeps a relative size of the order of its physical ratios (`1e-6` and up).

/// `f ≡ 0` when `‖T‖` is at most this fraction of `‖|T|‖` (see the [module
/// documentation](self)).
pub const TRAIN_TOLERANCE: f64 = 1e-10;

/// One joint's matrix: `data[(m · left + a) · right + b]` is entry `(a, b)` of the
/// coefficient of `φ_m`, for `m < 2 · freq + 1`.
#[derive(Clone, Debug, PartialEq)]
struct Core {
    freq: usize,
    left: usize,
    right: usize,
    data: Vec<f64>,
}

impl Core {
    fn zero(freq: usize, left: usize, right: usize) -> Core {
        Core {
            freq,
            left,
            right,
            data: vec![0.0; (2 * freq + 1) * left * right],
        }
    }

    fn modes(&self) -> usize {
        2 * self.freq + 1
    }

    fn at(&self, m: usize, a: usize, b: usize) -> f64 {
        self.data[(m * self.left + a) * self.right + b]
    }

    fn at_mut(&mut self, m: usize, a: usize, b: usize) -> &mut f64 {
        &mut self.data[(m * self.left + a) * self.right + b]
    }

    /// The identity on a bond of size `r`, constant in the joint.
    fn identity(r: usize) -> Core {
        let mut core = Core::zero(0, r, r);
        for a in 0..r {
            *core.at_mut(0, a, a) = 1.0;
        }
        core
    }

    /// The matrix at the joint angle `q`.
    fn matrix(&self, q: f64) -> Vec<f64> {
        let mut out = vec![0.0; self.left * self.right];
        for m in 0..self.modes() {
            let phi = basis(m, q);
            if phi == 0.0 {
                continue;
            }
            let block = &self.data[m * self.left * self.right..(m + 1) * self.left * self.right];
            out.iter_mut().zip(block).for_each(|(o, x)| *o += phi * x);
        }
        out
    }

    /// `R · C[m]` for every mode `m`, stacked: the rows of `r` (the sweep's triangular
    /// factor so far, rows of `left` entries) times each mode's matrix, `modes · r.len()`
    /// rows of `right` entries. If the part contracted so far is `Q R` with `Q`
    /// orthonormal, the part one joint further is `(Q ⊗ I)` times this, so both have the
    /// same triangular factor.
    fn contract_left(&self, r: &[Vec<f64>]) -> Vec<Vec<f64>> {
        let mut rows = Vec::with_capacity(self.modes() * r.len());
        for m in 0..self.modes() {
            for row in r {
                let mut out = vec![0.0; self.right];
                for (a, &x) in row.iter().enumerate() {
                    if x == 0.0 {
                        continue;
                    }
                    for (b, o) in out.iter_mut().enumerate() {
                        *o += x * self.at(m, a, b);
                    }
                }
                rows.push(out);
            }
        }
        rows
    }
}

/// `φ_m(q)`.
fn basis(m: usize, q: f64) -> f64 {
    if m == 0 {
        return 1.0;
    }
    let f = m.div_ceil(2) as f64;
    if m % 2 == 1 {
        (f * q).cos()
    } else {
        (f * q).sin()
    }
}

/// `φ_{m1} · φ_{m2}` as at most two `(m, coefficient)` pairs (product to sum; a zero
/// coefficient is no term).
fn product_modes(m1: usize, m2: usize) -> [(usize, f64); 2] {
    if m1 == 0 {
        return [(m2, 1.0), (0, 0.0)];
    }
    if m2 == 0 {
        return [(m1, 1.0), (0, 0.0)];
    }
    let (f1, cos1) = (m1.div_ceil(2), m1 % 2 == 1);
    let (f2, cos2) = (m2.div_ceil(2), m2 % 2 == 1);
    // cos(0) is the constant mode; sin(0) ≡ 0.
    let cos = |f: usize| if f == 0 { 0 } else { 2 * f - 1 };
    let (plus, minus) = (f1 + f2, f1.abs_diff(f2));
    // sin((f1 − f2)q) = sign · sin(|f1 − f2| q), and 0 when f1 = f2.
    let sign = match f1.cmp(&f2) {
        std::cmp::Ordering::Greater => 1.0,
        std::cmp::Ordering::Less => -1.0,
        std::cmp::Ordering::Equal => 0.0,
    };
    match (cos1, cos2) {
        // cos a cos b = ½[cos(a + b) + cos(a − b)]
        (true, true) => [(cos(plus), 0.5), (cos(minus), 0.5)],
        // sin a sin b = ½[cos(a − b) − cos(a + b)]
        (false, false) => [(cos(plus), -0.5), (cos(minus), 0.5)],
        // sin a cos b = ½[sin(a + b) + sin(a − b)]
        (false, true) => [(2 * plus, 0.5), (2 * minus, 0.5 * sign)],
        // cos a sin b = ½[sin(a + b) − sin(a − b)]
        (true, false) => [(2 * plus, 0.5), (2 * minus, -0.5 * sign)],
    }
}

/// A trig polynomial in the angles of an arm of `n ≥ 1` joints as a tensor train (see the
/// [module documentation](self)): one [`Core`] per joint, the first a row, the last a
/// column.
#[derive(Clone, Debug, PartialEq)]
pub struct Train {
    cores: Vec<Core>,
}

/// One joint's matrix with entries in `span{1, cos q, sin q}`: the coefficients of `1`,
/// `cos q` and `sin q`, each `rows × cols`, row-major.
#[derive(Clone, Debug)]
pub struct TrigMatrix {
    /// Rows.
    pub rows: usize,
    /// Columns.
    pub cols: usize,
    /// The coefficients of `1`, `cos q`, `sin q`.
    pub parts: [Vec<f64>; 3],
}

impl Train {
    /// `left · M_1(q_1) ⋯ M_n(q_n) · right`, where a `None` matrix is the identity of the
    /// bond it sits on; every size must match.
    pub fn chain(left: &[f64], matrices: &[Option<TrigMatrix>], right: &[f64]) -> Train {
        let mut cores: Vec<Core> = Vec::with_capacity(matrices.len());
        let mut bond = left.len();
        for m in matrices {
            let core = match m {
                None => Core::identity(bond),
                Some(m) => {
                    debug_assert_eq!(m.rows, bond, "matrix sizes chain");
                    let mut core = Core::zero(1, m.rows, m.cols);
                    for (mode, part) in m.parts.iter().enumerate() {
                        core.data[mode * m.rows * m.cols..(mode + 1) * m.rows * m.cols]
                            .copy_from_slice(part);
                    }
                    core
                }
            };
            bond = core.right;
            cores.push(core);
        }
        debug_assert_eq!(bond, right.len(), "matrix sizes chain");
        let first = fold_left(&cores[0], left);
        cores[0] = first;
        let last = cores.len() - 1;
        cores[last] = fold_right(&cores[last], right);
        Train { cores }
    }

    /// The number of coefficients stored (every joint's matrices): the train's size, which
    /// grows linearly with the joint count for the chain's quantities.
    pub fn entries(&self) -> usize {
        self.cores.iter().map(|c| c.data.len()).sum()
    }

    /// The number of joints.
    pub fn dof(&self) -> usize {
        self.cores.len()
    }

    /// The value at the configuration `q` (rad), one angle per joint.
    pub fn eval(&self, q: &[f64]) -> f64 {
        let mut row = vec![1.0];
        for (core, &x) in self.cores.iter().zip(q) {
            let m = core.matrix(x);
            let mut next = vec![0.0; core.right];
            for (a, &r) in row.iter().enumerate() {
                for (b, n) in next.iter_mut().enumerate() {
                    *n += r * m[a * core.right + b];
                }
            }
            row = next;
        }
        row.first().copied().unwrap_or(0.0)
    }

    /// `∂self/∂q_{joint+1}` (joints zero-based), exactly.
    pub fn diff(&self, joint: usize) -> Train {
        let mut out = self.clone();
        let core = &self.cores[joint];
        let mut d = Core::zero(core.freq, core.left, core.right);
        for f in 1..=core.freq {
            let (c, s) = (2 * f - 1, 2 * f);
            let k = f as f64;
            for a in 0..core.left {
                for b in 0..core.right {
                    // ∂[x cos(fq) + y sin(fq)] = f y cos(fq) − f x sin(fq)
                    *d.at_mut(c, a, b) = k * core.at(s, a, b);
                    *d.at_mut(s, a, b) = -k * core.at(c, a, b);
                }
            }
        }
        out.cores[joint] = d;
        out
    }

    /// `factor · self`.
    pub fn scale(&self, factor: f64) -> Train {
        let mut out = self.clone();
        out.cores[0].data.iter_mut().for_each(|x| *x *= factor);
        out
    }

    /// `self + other`: the matrices side by side (first joint), stacked (last) and
    /// block-diagonal (between).
    pub fn add(&self, other: &Train) -> Train {
        let n = self.cores.len();
        let cores = (0..n)
            .map(|k| {
                let (a, b) = (&self.cores[k], &other.cores[k]);
                let freq = a.freq.max(b.freq);
                let (left, right) = match (k == 0, k == n - 1) {
                    (true, true) => (1, 1),
                    (true, false) => (1, a.right + b.right),
                    (false, true) => (a.left + b.left, 1),
                    (false, false) => (a.left + b.left, a.right + b.right),
                };
                let mut core = Core::zero(freq, left, right);
                let (left_b, right_b) = (usize::from(k != 0), usize::from(k != n - 1));
                for m in 0..core.modes() {
                    for (src, da, db) in [(a, 0, 0), (b, left_b * a.left, right_b * a.right)] {
                        if m >= src.modes() {
                            continue;
                        }
                        for i in 0..src.left {
                            for j in 0..src.right {
                                *core.at_mut(m, da + i, db + j) += src.at(m, i, j);
                            }
                        }
                    }
                }
                core
            })
            .collect();
        Train { cores }
    }

    /// `self − other`.
    pub fn sub(&self, other: &Train) -> Train {
        self.add(&other.scale(-1.0))
    }

    /// `self · other`: Kronecker products of the matrices, each joint's frequencies
    /// multiplied by product to sum.
    pub fn mul(&self, other: &Train) -> Train {
        let cores = (self.cores.iter().zip(&other.cores))
            .map(|(a, b)| {
                let mut core = Core::zero(a.freq + b.freq, a.left * b.left, a.right * b.right);
                for m1 in 0..a.modes() {
                    for m2 in 0..b.modes() {
                        for (m, c) in product_modes(m1, m2) {
                            if c == 0.0 {
                                continue;
                            }
                            for a1 in 0..a.left {
                                for b1 in 0..a.right {
                                    let x = c * a.at(m1, a1, b1);
                                    if x == 0.0 {
                                        continue;
                                    }
                                    for a2 in 0..b.left {
                                        for b2 in 0..b.right {
                                            *core.at_mut(m, a1 * b.left + a2, b1 * b.right + b2) +=
                                                x * b.at(m2, a2, b2);
                                        }
                                    }
                                }
                            }
                        }
                    }
                }
                core
            })
            .collect();
        Train { cores }
    }

    /// The Frobenius norm of the coefficient tensor, by a sweep of QR factorisations.
    pub fn norm(&self) -> f64 {
        let mut r = vec![vec![1.0]];
        for core in &self.cores {
            let stacked = core.contract_left(&r);
            r = triangular_factor(stacked, core.right);
        }
        r.iter().flatten().map(|x| x * x).sum::<f64>().sqrt()
    }

    /// The train with every matrix entry replaced by its magnitude.
    fn magnitude(&self) -> Train {
        let mut out = self.clone();
        out.cores
            .iter_mut()
            .for_each(|c| c.data.iter_mut().for_each(|x| *x = x.abs()));
        out
    }

    /// `‖|T|‖`: the norm of the train with every entry replaced by its magnitude, an upper
    /// bound of [`Train::norm`] and the scale of its rounding.
    pub fn magnitude_norm(&self) -> f64 {
        self.magnitude().norm()
    }

    /// Whether the polynomial is identically zero (up to [`TRAIN_TOLERANCE`]).
    pub fn is_zero(&self) -> bool {
        let norm = self.norm();
        norm == 0.0 || norm <= TRAIN_TOLERANCE * self.magnitude().norm()
    }

    /// The sum of the products of the two trains' coefficients (`⟨self, other⟩`).
    pub fn inner(&self, other: &Train) -> f64 {
        let mut x = vec![1.0];
        let mut width = 1;
        for (a, b) in self.cores.iter().zip(&other.cores) {
            let mut next = vec![0.0; a.right * b.right];
            for m in 0..a.modes().min(b.modes()) {
                for a1 in 0..a.left {
                    for a2 in 0..b.left {
                        let v = x[a1 * width + a2];
                        if v == 0.0 {
                            continue;
                        }
                        for b1 in 0..a.right {
                            let va = v * a.at(m, a1, b1);
                            if va == 0.0 {
                                continue;
                            }
                            for b2 in 0..b.right {
                                next[b1 * b.right + b2] += va * b.at(m, a2, b2);
                            }
                        }
                    }
                }
            }
            x = next;
            width = b.right;
        }
        x.first().copied().unwrap_or(0.0)
    }

    /// `Some(c)` when `self ≡ c · other` (`other` not zero): `c` from least squares (or
    /// the integer next to it), confirmed by [`Train::is_zero`].
    pub fn constant_ratio(&self, other: &Train) -> Option<f64> {
        let den = other.inner(other);
        if den <= 0.0 {
            return None;
        }
        let c = self.inner(other) / den;
        let rounded = c.round();
        let candidates = [rounded, c];
        candidates
            .into_iter()
            .filter(|x| x.is_finite())
            .find(|&x| self.sub(&other.scale(x)).is_zero())
    }
}

/// `left · core` for the first joint.
fn fold_left(core: &Core, left: &[f64]) -> Core {
    let mut out = Core::zero(core.freq, 1, core.right);
    for m in 0..core.modes() {
        for (a, &x) in left.iter().enumerate() {
            for b in 0..core.right {
                *out.at_mut(m, 0, b) += x * core.at(m, a, b);
            }
        }
    }
    out
}

/// `core · right` for the last joint.
fn fold_right(core: &Core, right: &[f64]) -> Core {
    let mut out = Core::zero(core.freq, core.left, 1);
    for m in 0..core.modes() {
        for a in 0..core.left {
            *out.at_mut(m, a, 0) = (0..core.right).map(|b| core.at(m, a, b) * right[b]).sum();
        }
    }
    out
}

/// The triangular factor `R` of the QR factorisation of `rows` (each of `cols` entries),
/// by Householder reflections: `min(rows, cols)` rows of `cols` entries.
fn triangular_factor(mut rows: Vec<Vec<f64>>, cols: usize) -> Vec<Vec<f64>> {
    let height = rows.len();
    let k = height.min(cols);
    for j in 0..k {
        let norm = (j..height)
            .map(|i| rows[i][j] * rows[i][j])
            .sum::<f64>()
            .sqrt();
        if norm == 0.0 {
            continue;
        }
        let alpha = if rows[j][j] > 0.0 { -norm } else { norm };
        let mut v: Vec<f64> = (j..height).map(|i| rows[i][j]).collect();
        v[0] -= alpha;
        let vv: f64 = v.iter().map(|x| x * x).sum();
        if vv == 0.0 {
            continue;
        }
        for c in j..cols {
            let dot: f64 = (j..height).map(|i| v[i - j] * rows[i][c]).sum();
            let f = 2.0 * dot / vv;
            for i in j..height {
                rows[i][c] -= f * v[i - j];
            }
        }
    }
    rows.truncate(k);
    rows
}
