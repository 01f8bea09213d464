//! The kernel: the reference's recursions for one joint over `L` configurations at once,
//! structure of arrays (every quantity a `[f64; L]`, so each operation is a loop the
//! compiler turns into vector instructions), with the partials of the two projected
//! vectors carried structurally.
//!
//! Joint `i`'s swing angle is `θ̂_i = arg G − arg S + π` (Eq. 6 with `u_i1 = G × S`,
//! `u_i2 = −G · S`), where `G` is the gravity direction and `S` is `s*_{i−1}`, both in
//! frame `i − 1`. `G` depends on the joints before `i` only, `S` on `i` and after: the
//! gradient is the two vectors' arguments differentiated apart and the Hessian is
//! block-diagonal (the mixed block is zero and never computed). A rotation about `z` by
//! `q_k` differentiates into a quarter turn in the `x`–`y` plane, so the partials of
//! either vector are the recursion's own steps applied to partials, with the new joint's
//! entries read off the rotated vector: no dual number, no product rule.
//!
//! `u_i1`, `u_i2` and the scale are computed operation for operation as the reference
//! computes them in `f64`, from the sines and cosines generated code takes
//! (`math::sin_cos_all`, within an ulp or two of libm's), so the swing angle agrees with
//! the reference's to rounding and the derivatives with its dual numbers.

use nalgebra::SMatrix;

use crate::chain::Chain;
use crate::swing::{Derivatives, Gradient, Swing};

/// `L` values of one scalar, one per configuration.
pub(super) type Lane<const L: usize> = [f64; L];

/// A vector of three lanes in some D-H frame.
type V3<const L: usize> = [Lane<L>; 3];

/// Which partials one evaluation carries.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Order {
    Gradient,
    Hessian,
}

/// The numbers of a chain the recursions read, normalised as the reference normalises
/// them (unit gravity, masses divided by a power of two near their total, lengths by one
/// near the largest) and combined per link once.
#[derive(Clone, Debug, PartialEq)]
pub(super) struct Prepared<const N: usize> {
    /// Unit gravity in frame 0.
    gravity: [f64; 3],
    /// `fixed_k`'s rotation, row-major.
    rotation: [[[f64; 3]; 3]; N],
    /// `p_{k−1→k} M_k`: the link's translation seen from frame `k`, times its composite
    /// mass fraction.
    carried: [[f64; 3]; N],
    /// `m_k c_k`: the link's mass fraction times its centre of mass.
    own: [[f64; 3]; N],
}

impl<const N: usize> Prepared<N> {
    /// The prepared numbers of `chain`, from the reference's normalisation.
    pub(super) fn new(chain: &Chain<N>) -> Self {
        let scales = crate::reference::Normalised::of(chain);
        let gravity = mul_transposed_f64(&chain.base.rotation, scales.gravity);
        let rotation = core::array::from_fn(|k| chain.links[k].fixed.rotation);
        let carried = core::array::from_fn(|k| {
            let fixed = &chain.links[k].fixed;
            let translation = fixed.translation.map(|x| x / scales.length);
            mul_transposed_f64(&fixed.rotation, translation).map(|p| p * scales.composite[k])
        });
        let own = core::array::from_fn(|k| {
            let link = &chain.links[k];
            link.com.map(|c| scales.masses[k] * (c / scales.length))
        });
        Prepared {
            gravity,
            rotation,
            carried,
            own,
        }
    }
}

/// `mᵀ · v` in `f64`, as the reference's `mul_transposed` computes it.
fn mul_transposed_f64(m: &[[f64; 3]; 3], v: [f64; 3]) -> [f64; 3] {
    core::array::from_fn(|c| v[0] * m[0][c] + v[1] * m[1][c] + v[2] * m[2][c])
}

/// `m · v`, lane-wise.
#[inline(always)]
fn mul<const L: usize>(m: &[[f64; 3]; 3], v: &V3<L>) -> V3<L> {
    core::array::from_fn(|r| {
        core::array::from_fn(|l| v[0][l] * m[r][0] + v[1][l] * m[r][1] + v[2][l] * m[r][2])
    })
}

/// `mᵀ · v`, lane-wise.
#[inline(always)]
fn mul_transposed<const L: usize>(m: &[[f64; 3]; 3], v: &V3<L>) -> V3<L> {
    core::array::from_fn(|c| {
        core::array::from_fn(|l| v[0][l] * m[0][c] + v[1][l] * m[1][c] + v[2][l] * m[2][c])
    })
}

/// `RotZ(q) · v` from the lanes' `(sin q, cos q)`.
#[inline(always)]
fn rot_z<const L: usize>((s, c): (&Lane<L>, &Lane<L>), v: &V3<L>) -> V3<L> {
    [
        core::array::from_fn(|l| c[l] * v[0][l] - s[l] * v[1][l]),
        core::array::from_fn(|l| s[l] * v[0][l] + c[l] * v[1][l]),
        v[2],
    ]
}

/// `RotZ(q)ᵀ · v` from the lanes' `(sin q, cos q)`.
#[inline(always)]
fn rot_z_transposed<const L: usize>((s, c): (&Lane<L>, &Lane<L>), v: &V3<L>) -> V3<L> {
    [
        core::array::from_fn(|l| c[l] * v[0][l] + s[l] * v[1][l]),
        core::array::from_fn(|l| c[l] * v[1][l] - s[l] * v[0][l]),
        v[2],
    ]
}

/// `∂/∂q (RotZ(q) · w)` from `v = RotZ(q) · w`: a quarter turn of `v` in the plane.
#[inline(always)]
fn quarter<const L: usize>(v: &V3<L>) -> V3<L> {
    [v[1].map(|x| -x), v[0], [0.0; L]]
}

/// `∂/∂q (RotZ(q)ᵀ · w)` from `v = RotZ(q)ᵀ · w`: a quarter turn back.
#[inline(always)]
fn quarter_back<const L: usize>(v: &V3<L>) -> V3<L> {
    [v[1], v[0].map(|x| -x), [0.0; L]]
}

/// `∂²/∂q² (RotZ(q)^{±1} · w)` from `v`: minus its part in the plane.
#[inline(always)]
fn half_turn<const L: usize>(v: &V3<L>) -> V3<L> {
    [v[0].map(|x| -x), v[1].map(|x| -x), [0.0; L]]
}

/// One vector of the recursion with its partials: `d[j]` is `∂v/∂q_j` and `dd[j][k]`
/// (`j ≤ k`) is `∂²v/∂q_j∂q_k`, for the joints it has met so far.
struct Partials<const N: usize, const L: usize> {
    d: [V3<L>; N],
    dd: [[V3<L>; N]; N],
}

impl<const N: usize, const L: usize> Partials<N, L> {
    /// Storage for the partials of one joint's two projected vectors, `G`'s over the
    /// joints before it and `S`'s over it and the joints after (the index sets are
    /// disjoint, so one holds both).
    fn new() -> Self {
        Partials {
            d: [[[0.0; L]; 3]; N],
            dd: [[[[0.0; L]; 3]; N]; N],
        }
    }
}

/// The lanes' sines and cosines of every joint.
pub(super) struct Trig<const N: usize, const L: usize> {
    sin: [Lane<L>; N],
    cos: [Lane<L>; N],
}

impl<const N: usize, const L: usize> Trig<N, L> {
    /// `sin q_k`, `cos q_k` of every lane, a joint's lanes at a time in vector registers
    /// (`math::sin_cos_all`, what generated code calls).
    pub(super) fn of(q: &[Lane<L>; N]) -> Self {
        let mut sin = [[0.0; L]; N];
        let mut cos = [[0.0; L]; N];
        for k in 0..N {
            (sin[k], cos[k]) = crate::math::sin_cos_all(&q[k]);
        }
        Trig { sin, cos }
    }

    fn at(&self, k: usize) -> (&Lane<L>, &Lane<L>) {
        (&self.sin[k], &self.cos[k])
    }
}

/// `G` and `S` of joint `i` (zero-based) with their first partials, and their second
/// when `order` asks for the Hessian.
fn projected<const N: usize, const L: usize>(
    prepared: &Prepared<N>,
    trig: &Trig<N, L>,
    i: usize,
    order: Order,
    p: &mut Partials<N, L>,
) -> (V3<L>, V3<L>) {
    let second = order == Order::Hessian;
    // Gravity pulled forward: g_{k+1} = fixed_kᵀ RotZ(q_k)ᵀ g_k.
    let mut g: V3<L> = prepared.gravity.map(|x| [x; L]);
    for k in 0..i {
        let sc = trig.at(k);
        let rotation = &prepared.rotation[k];
        g = rot_z_transposed(sc, &g);
        for j in 0..k {
            p.d[j] = rot_z_transposed(sc, &p.d[j]);
        }
        if second {
            for j in 0..k {
                for m in j..k {
                    p.dd[j][m] = mul_transposed(rotation, &rot_z_transposed(sc, &p.dd[j][m]));
                }
                p.dd[j][k] = mul_transposed(rotation, &quarter_back(&p.d[j]));
            }
            p.dd[k][k] = mul_transposed(rotation, &half_turn(&g));
        }
        for j in 0..k {
            p.d[j] = mul_transposed(rotation, &p.d[j]);
        }
        p.d[k] = mul_transposed(rotation, &quarter_back(&g));
        g = mul_transposed(rotation, &g);
    }
    // s* pushed back from the hand (Eq. 3): s_k = RotZ(q_k) fixed_k (s_{k+1} + p M + m c).
    let mut s: V3<L> = [[0.0; L]; 3];
    for k in (i..N).rev() {
        let sc = trig.at(k);
        let rotation = &prepared.rotation[k];
        let (carried, own) = (&prepared.carried[k], &prepared.own[k]);
        let v: V3<L> =
            core::array::from_fn(|r| core::array::from_fn(|l| s[r][l] + carried[r] + own[r]));
        s = rot_z(sc, &mul(rotation, &v));
        for j in k + 1..N {
            p.d[j] = rot_z(sc, &mul(rotation, &p.d[j]));
        }
        if second {
            for j in k + 1..N {
                for m in j..N {
                    p.dd[j][m] = rot_z(sc, &mul(rotation, &p.dd[j][m]));
                }
                p.dd[k][j] = quarter(&p.d[j]);
            }
            p.dd[k][k] = half_turn(&s);
        }
        p.d[k] = quarter(&s);
    }
    (g, s)
}

/// `G` and `S` of joint `i` (zero-based) without partials.
fn vectors<const N: usize, const L: usize>(
    prepared: &Prepared<N>,
    trig: &Trig<N, L>,
    i: usize,
) -> (V3<L>, V3<L>) {
    let mut g: V3<L> = prepared.gravity.map(|x| [x; L]);
    for k in 0..i {
        g = mul_transposed(&prepared.rotation[k], &rot_z_transposed(trig.at(k), &g));
    }
    let mut s: V3<L> = [[0.0; L]; 3];
    for k in (i..N).rev() {
        let (carried, own) = (&prepared.carried[k], &prepared.own[k]);
        let v: V3<L> =
            core::array::from_fn(|r| core::array::from_fn(|l| s[r][l] + carried[r] + own[r]));
        s = rot_z(trig.at(k), &mul(&prepared.rotation[k], &v));
    }
    (g, s)
}

/// The terms of Eq. 6 as the reference computes them: `u_i1`, `u_i2` and `‖s*_{i−1}‖`.
fn terms<const L: usize>(g: &V3<L>, s: &V3<L>, l: usize) -> (f64, f64, f64) {
    let u1 = g[0][l] * s[1][l] - g[1][l] * s[0][l];
    let u2 = -(s[0][l] * g[0][l] + s[1][l] * g[1][l]);
    let scale = (s[0][l] * s[0][l] + s[1][l] * s[1][l] + s[2][l] * s[2][l]).sqrt();
    (u1, u2, scale)
}

/// The gradient of `arg v` over `joints` for lane `l`, and the pieces its Hessian reuses:
/// `(Q_j / r², P_j, Q_j)` with `P_j = x ∂x + y ∂y`, `Q_j = x ∂y − y ∂x`, `r² = x² + y²`.
fn argument<const N: usize, const L: usize>(
    v: &V3<L>,
    partials: &Partials<N, L>,
    joints: core::ops::Range<usize>,
    l: usize,
    hessian: Option<&mut SMatrix<f64, N, N>>,
    sign: f64,
    gradient: &mut Gradient<N>,
) {
    let (x, y) = (v[0][l], v[1][l]);
    let r2 = x * x + y * y;
    let mut p = [0.0; N];
    let mut q = [0.0; N];
    for j in joints.clone() {
        let d = &partials.d[j];
        p[j] = x * d[0][l] + y * d[1][l];
        q[j] = x * d[1][l] - y * d[0][l];
        gradient[j] = sign * (q[j] / r2);
    }
    if let Some(h) = hessian {
        let inverse = 1.0 / r2;
        let inverse2 = inverse * inverse;
        for j in joints.clone() {
            for k in j..joints.end {
                let dd = &partials.dd[j][k];
                let entry = (x * dd[1][l] - y * dd[0][l]) * inverse
                    - (p[j] * q[k] + q[j] * p[k]) * inverse2;
                h[(j, k)] = sign * entry;
                h[(k, j)] = sign * entry;
            }
        }
    }
}

/// Joint `i`'s (zero-based) swing angle at `L` configurations (`q[k][l]`: joint `k`,
/// configuration `l`), each classified as the reference classifies it.
pub(super) fn angles<const N: usize, const L: usize>(
    prepared: &Prepared<N>,
    i: usize,
    q: &[Lane<L>; N],
) -> [Swing<()>; L] {
    let trig = Trig::of(q);
    let (g, s) = vectors(prepared, &trig, i);
    core::array::from_fn(|l| {
        if !finite(q, l) {
            return Swing::Invalid;
        }
        let (u1, u2, scale) = terms(&g, &s, l);
        Swing::classify(u1, u2, scale, |_| ())
    })
}

/// Joint `i`'s swing angle and gradient at `L` configurations.
pub(super) fn gradients<const N: usize, const L: usize>(
    prepared: &Prepared<N>,
    i: usize,
    q: &[Lane<L>; N],
) -> [Swing<Gradient<N>>; L] {
    let trig = Trig::of(q);
    let mut partials = Partials::new();
    let (g, s) = projected(prepared, &trig, i, Order::Gradient, &mut partials);
    core::array::from_fn(|l| {
        if !finite(q, l) {
            return Swing::Invalid;
        }
        let (u1, u2, scale) = terms(&g, &s, l);
        Swing::classify(u1, u2, scale, |_| {
            let mut gradient = Gradient::<N>::zeros();
            argument(&g, &partials, 0..i, l, None, 1.0, &mut gradient);
            argument(&s, &partials, i..N, l, None, -1.0, &mut gradient);
            gradient
        })
    })
}

/// Joint `i`'s swing angle, gradient and Hessian at `L` configurations.
pub(super) fn hessians<const N: usize, const L: usize>(
    prepared: &Prepared<N>,
    i: usize,
    q: &[Lane<L>; N],
) -> [Swing<Derivatives<N>>; L] {
    let trig = Trig::of(q);
    let mut partials = Partials::new();
    let (g, s) = projected(prepared, &trig, i, Order::Hessian, &mut partials);
    core::array::from_fn(|l| {
        if !finite(q, l) {
            return Swing::Invalid;
        }
        let (u1, u2, scale) = terms(&g, &s, l);
        Swing::classify(u1, u2, scale, |_| {
            let mut gradient = Gradient::<N>::zeros();
            let mut hessian = SMatrix::<f64, N, N>::zeros();
            let p = &partials;
            argument(&g, p, 0..i, l, Some(&mut hessian), 1.0, &mut gradient);
            argument(&s, p, i..N, l, Some(&mut hessian), -1.0, &mut gradient);
            Derivatives { gradient, hessian }
        })
    })
}

/// Whether every joint angle of configuration `l` is finite.
fn finite<const N: usize, const L: usize>(q: &[Lane<L>; N], l: usize) -> bool {
    q.iter().all(|lane| lane[l].is_finite())
}
