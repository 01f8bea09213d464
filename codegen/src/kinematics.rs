//! The paper's recursions over any [`Ring`]: gravity pulled forward into each frame,
//! `s*` pushed back from the hand (Eq. 3), `u_i1` and `u_i2` (Eqs. 4–5), the frames, the
//! hand pose and the geometric Jacobian.
//!
//! Constants come from the [`Model`] with exact cosines and sines, so a quarter-turn twist
//! multiplies by an exact 0 or ±1 and whole terms vanish as the ring builds them.

use crate::model::{Model, mat_vec, transpose};
use crate::ring::Ring;

/// Three expressions: a vector in some frame.
pub type Vec3<E> = [E; 3];

/// A 3×3 matrix of expressions, row-major.
pub type Mat3<E> = [[E; 3]; 3];

/// What Eq. 6 needs for one joint `i`, all in frame `i − 1`.
#[derive(Clone, Debug)]
pub struct SwingTerms<E> {
    /// `s*_{i−1}`: first moment of links `i..n` about the origin of frame `i − 1` (Eq. 3).
    pub s_star: Vec3<E>,
    /// The upward gravity vector `g` expressed in frame `i − 1`.
    pub gravity: Vec3<E>,
    /// `u_i1 = ẑ · (g × s*)` (Eq. 4).
    pub u1: E,
    /// `u_i2 = (s* × ẑ) · (ẑ × g)` (Eq. 5).
    pub u2: E,
}

/// `m · v` for a constant matrix.
fn mul_const<R: Ring>(ring: &mut R, m: &[[f64; 3]; 3], v: &Vec3<R::Expr>) -> Vec3<R::Expr> {
    core::array::from_fn(|r| dot_const(ring, &m[r], v))
}

/// `mᵀ · v` for a constant matrix.
fn mul_const_transposed<R: Ring>(
    ring: &mut R,
    m: &[[f64; 3]; 3],
    v: &Vec3<R::Expr>,
) -> Vec3<R::Expr> {
    core::array::from_fn(|c| dot_const(ring, &[m[0][c], m[1][c], m[2][c]], v))
}

/// `w · v` for a constant `w`.
fn dot_const<R: Ring>(ring: &mut R, w: &[f64; 3], v: &Vec3<R::Expr>) -> R::Expr {
    let mut sum = ring.num(0.0);
    for k in 0..3 {
        let term = ring.scale(w[k], &v[k]);
        sum = ring.add(&sum, &term);
    }
    sum
}

/// `RotZ(q_k) · v`, or its transpose.
fn rot_z<R: Ring>(ring: &mut R, k: usize, v: &Vec3<R::Expr>, transposed: bool) -> Vec3<R::Expr> {
    let (c, s) = (ring.cos(k), ring.sin(k));
    let s = if transposed { ring.neg(&s) } else { s };
    let (cx, sy) = (ring.mul(&c, &v[0]), ring.mul(&s, &v[1]));
    let (sx, cy) = (ring.mul(&s, &v[0]), ring.mul(&c, &v[1]));
    [ring.sub(&cx, &sy), ring.add(&sx, &cy), v[2].clone()]
}

/// Constant vector as expressions.
fn constant<R: Ring>(ring: &mut R, v: &[f64; 3]) -> Vec3<R::Expr> {
    core::array::from_fn(|k| ring.num(v[k]))
}

/// `p_{k→k+1}`, the origin of frame `k + 1` from that of frame `k` turned through
/// `q_{k+1}`, in frame `k + 1`: `Rᵀ t` of link `k`'s fixed part (zero-based `k`).
pub fn link_offset(model: &Model, k: usize) -> [f64; 3] {
    let fixed = model.links[k].fixed();
    let (rotation, translation) = (fixed.rotation, fixed.translation);
    core::array::from_fn(|c| (0..3).map(|r| rotation[r][c] * translation[r]).sum())
}

/// The offsets of Eq. 3 for the model's own masses: link `k`'s first moment about the
/// origin of frame `k + 1` plus the composite mass of links `k..n` times `p_{k→k+1}`.
pub fn mass_offsets(model: &Model) -> Vec<[f64; 3]> {
    let n = model.dof();
    let mut composite = vec![0.0; n];
    let mut total = 0.0;
    for k in (0..n).rev() {
        total += model.links[k].mass;
        composite[k] = total;
    }
    (0..n)
        .map(|k| {
            let link = &model.links[k];
            let p = link_offset(model, k);
            core::array::from_fn(|r| link.mass * link.com[r] + composite[k] * p[r])
        })
        .collect()
}

/// The offsets of Eq. 3 one body gives: mass `mass` fixed to link `l` (zero-based) with
/// first moment `moment` about the origin of frame `l + 1` adds `mass · p_{k→k+1}` at
/// every link `k ≤ l` that carries it and `moment` at link `l`; the sum over an arm's
/// bodies is [`mass_offsets`]. The run-time parameters' components are made of these.
pub fn body_offsets(model: &Model, l: usize, mass: f64, moment: [f64; 3]) -> Vec<[f64; 3]> {
    (0..model.dof())
        .map(|k| {
            let own = if k == l { moment } else { [0.0; 3] };
            let carried = if k <= l { mass } else { 0.0 };
            let lever = link_offset(model, k);
            core::array::from_fn(|r| carried * lever[r] + own[r])
        })
        .collect()
}

/// Eqs. 3–5 for every joint, base to hand.
pub fn swing_terms<R: Ring>(model: &Model, ring: &mut R) -> Vec<SwingTerms<R::Expr>> {
    let offsets = mass_offsets(model);
    swing_terms_with(model, ring, &mut |ring, k| constant(ring, &offsets[k]))
}

/// Eqs. 3–5 for every joint with the offsets of Eq. 3 given as expressions: `offset(ring,
/// k)` is link `k`'s (zero-based) term of `s*` in frame `k + 1`, asked for from the hand
/// back to the base (the run-time parameters' symbols enter here).
pub fn swing_terms_with<R: Ring>(
    model: &Model,
    ring: &mut R,
    offset: &mut dyn FnMut(&mut R, usize) -> Vec3<R::Expr>,
) -> Vec<SwingTerms<R::Expr>> {
    let n = model.dof();
    // s*_{k} for k = n−1 down to 0 (zero-based link k is the paper's link k + 1).
    let mut s_star = vec![constant(ring, &[0.0; 3]); n];
    let mut s = constant(ring, &[0.0; 3]);
    for k in (0..n).rev() {
        let rotation = model.links[k].fixed().rotation;
        let offset = offset(ring, k);
        let v: Vec3<R::Expr> = core::array::from_fn(|r| ring.add(&s[r], &offset[r]));
        let turned = mul_const(ring, &rotation, &v);
        s = rot_z(ring, k, &turned, false);
        s_star[k] = s.clone();
    }
    // Gravity in frame 0; the base is the identity for a D-H table.
    let g0 = if model.base == crate::model::Transform::IDENTITY {
        model.gravity_up
    } else {
        mat_vec(&transpose(&model.base.rotation), &model.gravity_up)
    };
    let mut g = constant(ring, &g0);
    let mut terms = Vec::with_capacity(n);
    for k in 0..n {
        if k > 0 {
            let rotation = model.links[k - 1].fixed().rotation;
            let turned = rot_z(ring, k - 1, &g, true);
            g = mul_const_transposed(ring, &rotation, &turned);
        }
        let s = &s_star[k];
        let (gx_sy, gy_sx) = (ring.mul(&g[0], &s[1]), ring.mul(&g[1], &s[0]));
        let (sx_gx, sy_gy) = (ring.mul(&s[0], &g[0]), ring.mul(&s[1], &g[1]));
        let u1 = ring.sub(&gx_sy, &gy_sx);
        let dot = ring.add(&sx_gx, &sy_gy);
        let u2 = ring.neg(&dot);
        terms.push(SwingTerms {
            s_star: s.clone(),
            gravity: g.clone(),
            u1,
            u2,
        });
    }
    terms
}

/// One frame in the base frame: rotation (row-major; column `c` is axis `c`) and origin.
#[derive(Clone, Debug)]
pub struct FrameExpr<E> {
    /// Rotation matrix.
    pub rotation: Mat3<E>,
    /// Origin.
    pub origin: Vec3<E>,
}

/// Frames `0..=n` in the base frame (frame 0 is [`Model::base`]).
pub fn frames<R: Ring>(model: &Model, ring: &mut R) -> Vec<FrameExpr<R::Expr>> {
    let mut current = FrameExpr {
        rotation: model.base.rotation.map(|row| row.map(|x| ring.num(x))),
        origin: constant(ring, &model.base.translation),
    };
    let mut all = vec![current.clone()];
    for (k, link) in model.links.iter().enumerate() {
        let fixed = link.fixed();
        let (rotation, translation) = (fixed.rotation, fixed.translation);
        // R · RotZ(q_k): each row of R times RotZ(q_k).
        let turned: Mat3<R::Expr> = core::array::from_fn(|r| {
            let row = [
                current.rotation[r][0].clone(),
                current.rotation[r][1].clone(),
                current.rotation[r][2].clone(),
            ];
            // row · RotZ(q) = RotZ(q)ᵀ · rowᵀ.
            rot_z(ring, k, &row, true)
        });
        let step = mul_rows_const(ring, &turned, &translation);
        let origin: Vec3<R::Expr> =
            core::array::from_fn(|r| ring.add(&current.origin[r], &step[r]));
        let rot: Mat3<R::Expr> = core::array::from_fn(|r| {
            core::array::from_fn(|c| {
                dot_const(
                    ring,
                    &[rotation[0][c], rotation[1][c], rotation[2][c]],
                    &turned[r],
                )
            })
        });
        current = FrameExpr {
            rotation: rot,
            origin,
        };
        all.push(current.clone());
    }
    all
}

/// `m · v` for an expression matrix and a constant vector.
fn mul_rows_const<R: Ring>(ring: &mut R, m: &Mat3<R::Expr>, v: &[f64; 3]) -> Vec3<R::Expr> {
    core::array::from_fn(|r| dot_const(ring, v, &m[r]))
}

/// The geometric Jacobian from the frames: column `k` is `[ẑ_k × (p_n − o_k); ẑ_k]`,
/// returned as six rows of `n` entries.
pub fn jacobian<R: Ring>(ring: &mut R, frames: &[FrameExpr<R::Expr>]) -> Vec<Vec<R::Expr>> {
    let n = frames.len().saturating_sub(1);
    let mut rows: Vec<Vec<R::Expr>> = (0..6).map(|_| Vec::with_capacity(n)).collect();
    let Some(hand) = frames.last() else {
        return rows;
    };
    for frame in &frames[..n] {
        let z: Vec3<R::Expr> = core::array::from_fn(|r| frame.rotation[r][2].clone());
        let d: Vec3<R::Expr> =
            core::array::from_fn(|r| ring.sub(&hand.origin[r], &frame.origin[r]));
        let linear = cross(ring, &z, &d);
        for r in 0..3 {
            rows[r].push(linear[r].clone());
            rows[r + 3].push(z[r].clone());
        }
    }
    rows
}

/// `a × b`.
fn cross<R: Ring>(ring: &mut R, a: &Vec3<R::Expr>, b: &Vec3<R::Expr>) -> Vec3<R::Expr> {
    core::array::from_fn(|r| {
        let (i, j) = ((r + 1) % 3, (r + 2) % 3);
        let (p, q) = (ring.mul(&a[i], &b[j]), ring.mul(&a[j], &b[i]));
        ring.sub(&p, &q)
    })
}
