//! The paper's recursions written once over any scalar: `f64` for values, and num-dual's
//! dual numbers for exact gradients (first order) and Hessians (second order).
//!
//! Frame quantities are plain `[D; 3]` arrays expressed in a D-H frame, as in the paper:
//! `g` pulled forward from the base (frame `i − 1` sees `g_{i−1} = ⁰R_{i−1}ᵀ g`) and `s*`
//! pushed back from the hand (Eq. 3).

use num_dual::DualNum;

use crate::chain::{Chain, Link};

/// A vector of three scalars in some D-H frame.
pub(crate) type V3<D> = [D; 3];

/// The scalars the recursions run on.
pub(crate) trait Scalar: DualNum<Primitive = f64> + Copy {}
impl<D: DualNum<Primitive = f64> + Copy> Scalar for D {}

/// The two terms of Eq. 6 for one joint, and the scale `‖s*_{i−1}‖ ‖g‖` that says how
/// small they may be before Eq. 7 applies.
#[derive(Clone, Copy)]
pub(crate) struct SwingTerms<D> {
    /// `u_i1 = ẑ_{i−1} · (g × s*_{i−1})` (Eq. 4).
    pub(crate) u1: D,
    /// `u_i2 = (s*_{i−1} × ẑ_{i−1}) · (ẑ_{i−1} × g)` (Eq. 5).
    pub(crate) u2: D,
    /// `‖s*_{i−1}‖ ‖g‖`.
    pub(crate) scale: f64,
}

/// `m · v` for a constant matrix.
fn mul<D: Scalar>(m: &[[f64; 3]; 3], v: V3<D>) -> V3<D> {
    core::array::from_fn(|r| v[0] * m[r][0] + v[1] * m[r][1] + v[2] * m[r][2])
}

/// `mᵀ · v` for a constant matrix.
fn mul_transposed<D: Scalar>(m: &[[f64; 3]; 3], v: V3<D>) -> V3<D> {
    core::array::from_fn(|c| v[0] * m[0][c] + v[1] * m[1][c] + v[2] * m[2][c])
}

/// `RotZ(q) · v`, from `(sin q, cos q)`.
fn rot_z<D: Scalar>((s, c): (D, D), v: V3<D>) -> V3<D> {
    [c * v[0] - s * v[1], s * v[0] + c * v[1], v[2]]
}

/// `RotZ(q)ᵀ · v`, from `(sin q, cos q)`.
fn rot_z_transposed<D: Scalar>((s, c): (D, D), v: V3<D>) -> V3<D> {
    [c * v[0] + s * v[1], c * v[1] - s * v[0], v[2]]
}

/// `‖v‖` of the real parts.
fn norm<D: Scalar>(v: &V3<D>) -> f64 {
    libm::sqrt(v.iter().map(|x| x.re() * x.re()).sum())
}

/// The recursions for one configuration, reusable across joints.
pub(crate) struct Recursion<'a, D, const N: usize> {
    chain: &'a Chain<N>,
    sin_cos: [(D, D); N],
    composite: [f64; N],
    gravity_norm: f64,
}

impl<'a, D: Scalar, const N: usize> Recursion<'a, D, N> {
    /// Prepares the sines and cosines of `q` and the composite masses (Eq. 2).
    pub(crate) fn new(chain: &'a Chain<N>, q: &[D; N]) -> Self {
        let g = chain.gravity_up;
        Recursion {
            chain,
            sin_cos: core::array::from_fn(|k| q[k].sin_cos()),
            composite: chain.composite_masses(),
            gravity_norm: libm::sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]),
        }
    }

    /// `g` expressed in frame 0.
    fn gravity_base(&self) -> V3<D> {
        let g = self.chain.gravity_up.map(D::from);
        mul_transposed(&self.chain.base.rotation, g)
    }

    /// `g_k = ᵏ⁻¹R_kᵀ g_{k−1}`: one step of pulling gravity from frame `k − 1` into frame
    /// `k` (`k` zero-based over links, so link `k` is the paper's link `k + 1`).
    fn gravity_step(&self, k: usize, g: V3<D>) -> V3<D> {
        mul_transposed(
            &self.chain.links[k].fixed.rotation,
            rot_z_transposed(self.sin_cos[k], g),
        )
    }

    /// Eq. 3: `s*_{k−1} = ᵏ⁻¹R_k (s*_k + s_k + M_k p_{k−1→k})` for the paper's link `k`,
    /// here zero-based `k`.
    fn moment_step(&self, k: usize, s_star: V3<D>) -> V3<D> {
        let link: &Link = &self.chain.links[k];
        let fixed = &link.fixed;
        // p_{k−1→k} in frame k: the fixed translation seen from the rotated frame.
        let p = mul_transposed(&fixed.rotation, fixed.translation.map(D::from));
        let v: V3<D> = core::array::from_fn(|r| {
            s_star[r] + p[r] * self.composite[k] + D::from(link.mass * link.com[r])
        });
        rot_z(self.sin_cos[k], mul(&fixed.rotation, v))
    }

    /// Eqs. 4–5 from `s*_{i−1}` and `g` in frame `i − 1`.
    fn terms(&self, s: V3<D>, g: V3<D>) -> SwingTerms<D> {
        SwingTerms {
            u1: g[0] * s[1] - g[1] * s[0],
            u2: -(s[0] * g[0] + s[1] * g[1]),
            scale: norm(&s) * self.gravity_norm,
        }
    }

    /// The terms of joint `index` (zero-based) alone.
    pub(crate) fn joint(&self, index: usize) -> SwingTerms<D> {
        let g = (0..index).fold(self.gravity_base(), |g, k| self.gravity_step(k, g));
        let s = (index..N)
            .rev()
            .fold([D::from(0.0); 3], |s, k| self.moment_step(k, s));
        self.terms(s, g)
    }

    /// The terms of every joint, sharing both recursions.
    pub(crate) fn all(&self) -> [SwingTerms<D>; N] {
        let mut s_star = [[D::from(0.0); 3]; N];
        let mut s = [D::from(0.0); 3];
        for k in (0..N).rev() {
            s = self.moment_step(k, s);
            s_star[k] = s;
        }
        let mut g = self.gravity_base();
        core::array::from_fn(|k| {
            if k > 0 {
                g = self.gravity_step(k - 1, g);
            }
            self.terms(s_star[k], g)
        })
    }
}

/// `Atan2(u1, u2)` carrying exact derivatives: the derivatives of `atan(u1/u2)` or of
/// `−atan(u2/u1)`, whichever divides by the larger term, with the real part set to
/// `angle` (the two differ from Atan2 by a constant).
pub(crate) fn atan2<D: Scalar>(u1: D, u2: D, angle: f64) -> D {
    let branch = if u2.re().abs() >= u1.re().abs() {
        (u1 / u2).atan()
    } else {
        -(u2 / u1).atan()
    };
    branch - branch.re() + angle
}
