//! The paper's recursions written once over any scalar: `f64` for values, and num-dual's
//! dual numbers for exact gradients (first order) and Hessians (second order).
//!
//! Frame quantities are plain `[D; 3]` arrays expressed in a D-H frame, as in the paper:
//! `g` pulled forward from the base (frame `i − 1` sees `g_{i−1} = ⁰R_{i−1}ᵀ g`) and `s*`
//! pushed back from the hand (Eq. 3).
//!
//! The swing angle does not depend on a common scale of the masses, of gravity or of the
//! lengths, so the recursions run on gravity of unit length, on the masses divided by
//! the power of two at or below their total and on the lengths divided by the one at or
//! below the largest: every number is at most a few units, and no magnitude of mass,
//! gravity or length overflows or underflows them. Powers of two divide exactly, so the
//! terms are the physical ones scaled, bit for bit. The physical terms (torques) are those
//! times [`Recursion::physical`].

use num_dual::DualNum;

use crate::chain::{Chain, Link};

/// A vector of three scalars in some D-H frame.
pub(crate) type V3<D> = [D; 3];

/// The scalars the recursions run on.
pub(crate) trait Scalar: DualNum<Primitive = f64> + Copy {}
impl<D: DualNum<Primitive = f64> + Copy> Scalar for D {}

/// The two terms of Eq. 6 for one joint, and the scale `‖s*_{i−1}‖ ‖g‖` that says how
/// small they may be before Eq. 7 applies; all for unit gravity and masses divided by
/// the total.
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
    /// The link masses, normalised.
    masses: [f64; N],
    /// The composite masses (Eq. 2), normalised.
    composite: [f64; N],
    /// The direction of gravity.
    gravity: [f64; 3],
    /// The largest length (translation or centre of mass) of the links.
    length: f64,
    /// `‖g‖` times the total mass times the largest length.
    physical: f64,
}

/// `g / ‖g‖` and `‖g‖`, the components divided by the largest first so that nothing
/// overflows or underflows (`[0, 0, 0]` and 0 for zero gravity).
fn direction(g: [f64; 3]) -> ([f64; 3], f64) {
    let largest = g.iter().fold(0.0_f64, |m, x| m.max(libm::fabs(*x)));
    if largest == 0.0 {
        return ([0.0; 3], 0.0);
    }
    let h = g.map(|x| x / largest);
    let norm = libm::sqrt(h[0] * h[0] + h[1] * h[1] + h[2] * h[2]);
    (h.map(|x| x / norm), largest * norm)
}

/// `2^⌊log₂ x⌋`, exactly, for a positive finite `x`; 1 otherwise.
fn binade(x: f64) -> f64 {
    if x > 0.0 && x.is_finite() {
        libm::scalbn(1.0, libm::frexp(x).1 - 1)
    } else {
        1.0
    }
}

/// The masses divided by the power of two at or below their total, and that power (as a
/// factor, infinite only when the total is); the largest is divided out first, so that no
/// sum overflows.
fn fractions<const N: usize>(chain: &Chain<N>) -> ([f64; N], f64) {
    let first = binade(chain.links.iter().fold(0.0_f64, |m, l| m.max(l.mass)));
    let relative: [f64; N] = core::array::from_fn(|k| chain.links[k].mass / first);
    let second = binade(relative.iter().sum());
    (relative.map(|m| m / second), first * second)
}

/// The power of two at or below the largest length of `chain`'s links (their
/// translations and centres of mass), 1 for an arm of points.
fn length_scale<const N: usize>(chain: &Chain<N>) -> f64 {
    let lengths = chain
        .links
        .iter()
        .flat_map(|l| l.fixed.translation.into_iter().chain(l.com));
    binade(lengths.fold(0.0_f64, |m, x| m.max(libm::fabs(x))))
}

/// The numbers of a chain the recursions run on: unit gravity, mass fractions and their
/// composites (Eq. 2), and the scale of the lengths.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Normalised<const N: usize> {
    /// The direction of gravity.
    pub(crate) gravity: [f64; 3],
    /// The link masses, normalised.
    pub(crate) masses: [f64; N],
    /// The composite masses (Eq. 2), normalised.
    pub(crate) composite: [f64; N],
    /// The largest length (translation or centre of mass) of the links.
    pub(crate) length: f64,
    /// `‖g‖` times the total mass times the largest length.
    pub(crate) physical: f64,
}

impl<const N: usize> Normalised<N> {
    /// The normalised numbers of `chain`.
    pub(crate) fn of(chain: &Chain<N>) -> Self {
        let (gravity, gravity_norm) = direction(chain.gravity_up);
        let (masses, total) = fractions(chain);
        let length = length_scale(chain);
        let mut composite = [0.0; N];
        let mut sum = 0.0;
        for k in (0..N).rev() {
            sum += masses[k];
            composite[k] = sum;
        }
        Normalised {
            gravity,
            masses,
            composite,
            length,
            physical: gravity_norm * total * length,
        }
    }
}

impl<'a, D: Scalar, const N: usize> Recursion<'a, D, N> {
    /// Prepares the sines and cosines of `q`, the mass fractions, their composites
    /// (Eq. 2), the direction of gravity and the scale of the lengths.
    pub(crate) fn new(chain: &'a Chain<N>, q: &[D; N]) -> Self {
        let Normalised {
            gravity,
            masses,
            composite,
            length,
            physical,
        } = Normalised::of(chain);
        Recursion {
            chain,
            sin_cos: core::array::from_fn(|k| q[k].sin_cos()),
            masses,
            composite,
            gravity,
            length,
            physical,
        }
    }

    /// What the terms are multiplied by to give the physical ones: `‖g‖` times the scales
    /// of the masses and of the lengths.
    pub(crate) fn physical(&self) -> f64 {
        self.physical
    }

    /// `g` expressed in frame 0.
    fn gravity_base(&self) -> V3<D> {
        let g = self.gravity.map(D::from);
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
        let translation = fixed.translation.map(|x| D::from(x / self.length));
        let p = mul_transposed(&fixed.rotation, translation);
        let v: V3<D> = core::array::from_fn(|r| {
            s_star[r]
                + p[r] * self.composite[k]
                + D::from(self.masses[k] * (link.com[r] / self.length))
        });
        rot_z(self.sin_cos[k], mul(&fixed.rotation, v))
    }

    /// Eqs. 4–5 from `s*_{i−1}` and `g` in frame `i − 1`.
    fn terms(&self, s: V3<D>, g: V3<D>) -> SwingTerms<D> {
        SwingTerms {
            u1: g[0] * s[1] - g[1] * s[0],
            u2: -(s[0] * g[0] + s[1] * g[1]),
            scale: norm(&s),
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
