//! The swing angle of one joint (Eq. 6) and its derivatives, with the paper's degenerate
//! cases as values rather than NaN.

use nalgebra::{SMatrix, SVector};

use crate::joint::Joint;

/// Relative size of `|(u_i1, u_i2)|` against `‖s*_{i−1}‖ ‖g‖` below which `s*_{i−1}` or `g`
/// counts as parallel to `ẑ_{i−1}` (Eq. 7). `|(u_i1, u_i2)| = ‖s* × ẑ‖ ‖ẑ × g‖`, so this
/// compares the sine of the smaller of the two angles with the axis.
pub const AXIS_TOLERANCE: f64 = 1e-12;

/// Distance from `±π` within which the swing angle counts as `π`, where the paper leaves
/// its gradient undefined (the distal links balance straight above the joint).
pub const INVERTED_TOLERANCE: f64 = 1e-12;

/// The swing angle `θ̂_i` of one joint, with derivatives `D` where they are defined:
/// `()` for the value alone, [`Gradient`] for Eq. 8, [`Derivatives`] for the gradient
/// and the Hessian.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Swing<D> {
    /// Eq. 6: `θ̂_i = Atan2(u_i1, u_i2)` in `(−π, π)`, with its derivatives.
    Regular {
        /// The swing angle (rad).
        angle: f64,
        /// Its derivatives with respect to `q`.
        derivatives: D,
    },
    /// Eq. 7: `s*_{i−1}` or `g` is parallel to `ẑ_{i−1}`, so every value of `q_i` gives the
    /// same potential energy and `θ̂_i = 0`; the gradient is not defined by Eq. 8 here.
    AxisAligned,
    /// `θ̂_i = π`: the links beyond the joint balance straight above its axis; the
    /// gradient is undefined.
    Inverted,
}

/// The gradient `∇θ̂_i` (Eq. 8): entry `j` is `∂θ̂_i/∂q_j`.
pub type Gradient<const N: usize> = SVector<f64, N>;

/// The gradient and the Hessian of a swing angle.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Derivatives<const N: usize> {
    /// `∇θ̂_i` (Eq. 8).
    pub gradient: Gradient<N>,
    /// `H(θ̂_i)`, symmetric: entry `(j, k)` is `∂²θ̂_i/∂q_j∂q_k`.
    pub hessian: SMatrix<f64, N, N>,
}

impl<D> Swing<D> {
    /// The swing angle: Eq. 6, or 0 by Eq. 7, or π.
    pub fn angle(&self) -> f64 {
        match self {
            Swing::Regular { angle, .. } => *angle,
            Swing::AxisAligned => 0.0,
            Swing::Inverted => core::f64::consts::PI,
        }
    }

    /// The derivatives, where defined.
    pub fn derivatives(&self) -> Option<&D> {
        match self {
            Swing::Regular { derivatives, .. } => Some(derivatives),
            Swing::AxisAligned | Swing::Inverted => None,
        }
    }

    /// Whether Eq. 7 applies: `s*_{i−1}` or `g` is parallel to the joint axis.
    pub fn is_axis_aligned(&self) -> bool {
        matches!(self, Swing::AxisAligned)
    }

    /// The same swing angle with its derivatives mapped by `f`.
    pub fn map<E>(self, f: impl FnOnce(D) -> E) -> Swing<E> {
        match self {
            Swing::Regular { angle, derivatives } => Swing::Regular {
                angle,
                derivatives: f(derivatives),
            },
            Swing::AxisAligned => Swing::AxisAligned,
            Swing::Inverted => Swing::Inverted,
        }
    }

    /// Classifies `Atan2(u1, u2)` as the paper does, given `‖s*_{i−1}‖ ‖g‖` to measure
    /// `|(u1, u2)|` against; `derivatives` is only called for a regular angle.
    pub fn classify(u1: f64, u2: f64, scale: f64, derivatives: impl FnOnce(f64) -> D) -> Swing<D> {
        if libm::hypot(u1, u2) <= AXIS_TOLERANCE * scale {
            return Swing::AxisAligned;
        }
        let angle = libm::atan2(u1, u2);
        if core::f64::consts::PI - angle.abs() <= INVERTED_TOLERANCE {
            return Swing::Inverted;
        }
        Swing::Regular {
            angle,
            derivatives: derivatives(angle),
        }
    }
}

impl<const N: usize> Swing<Gradient<N>> {
    /// The gradient, where defined.
    pub fn gradient(&self) -> Option<&Gradient<N>> {
        self.derivatives()
    }
}

impl<const N: usize> Swing<Derivatives<N>> {
    /// The gradient, where defined.
    pub fn gradient(&self) -> Option<&Gradient<N>> {
        self.derivatives().map(|d| &d.gradient)
    }

    /// The Hessian, where defined.
    pub fn hessian(&self) -> Option<&SMatrix<f64, N, N>> {
        self.derivatives().map(|d| &d.hessian)
    }
}

/// What the terms of Eq. 6 and their derivatives are, for [`Swing::from_terms`] and its
/// kin: generated code computes them in closed form and hands them over here, where the
/// paper's classification and the quotient rule (Eq. 8 and its derivative) run.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Terms {
    /// `u_i1` (Eq. 4).
    pub u1: f64,
    /// `u_i2` (Eq. 5).
    pub u2: f64,
    /// `‖s*_{i−1}‖ ‖g‖`, against which `|(u_i1, u_i2)|` is measured for Eq. 7.
    pub scale: f64,
}

impl Swing<()> {
    /// The swing angle from its terms.
    pub fn from_terms(terms: Terms) -> Self {
        Swing::classify(terms.u1, terms.u2, terms.scale, |_| ())
    }
}

/// `∂u/∂q_j` for `u_i1` and `u_i2`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FirstPartials<const N: usize> {
    /// `∂u_i1/∂q_j`.
    pub u1: [f64; N],
    /// `∂u_i2/∂q_j`.
    pub u2: [f64; N],
}

/// `∂²u/∂q_j∂q_k` for `u_i1` and `u_i2`, row-major; only `j ≤ k` is read.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SecondPartials<const N: usize> {
    /// `∂²u_i1/∂q_j∂q_k`.
    pub u1: [[f64; N]; N],
    /// `∂²u_i2/∂q_j∂q_k`.
    pub u2: [[f64; N]; N],
}

/// Gradient entries the compiler proved constant (`known[j] = Some(c)` when
/// `∂θ̂_i/∂q_j ≡ c`: −1 for the joint itself, Sec. 3.2; 0 where `u` does not depend on
/// `q_j`); their partials are not computed, and their Hessian rows and columns are 0.
pub type KnownEntries<const N: usize> = [Option<f64>; N];

/// Eq. 8: `∂θ̂/∂q_j = (∂u1/∂q_j · u2 − ∂u2/∂q_j · u1) / (u1² + u2²)`, or the known value.
fn quotient_gradient<const N: usize>(
    t: &Terms,
    d: &FirstPartials<N>,
    known: &KnownEntries<N>,
) -> Gradient<N> {
    let r2 = t.u1 * t.u1 + t.u2 * t.u2;
    let mut gradient = Gradient::<N>::zeros();
    let partials = known.iter().zip(d.u1.iter().zip(&d.u2));
    for (entry, (known, (&du1, &du2))) in gradient.iter_mut().zip(partials) {
        *entry = known.unwrap_or_else(|| (du1 * t.u2 - du2 * t.u1) / r2);
    }
    gradient
}

impl<const N: usize> Swing<Gradient<N>> {
    /// The swing angle and its gradient (Eq. 8) from the terms and their first partials;
    /// `known` entries are taken as given.
    pub fn from_partials(terms: Terms, first: &FirstPartials<N>, known: &KnownEntries<N>) -> Self {
        Swing::classify(terms.u1, terms.u2, terms.scale, |_| {
            quotient_gradient(&terms, first, known)
        })
    }
}

impl<const N: usize> Swing<Derivatives<N>> {
    /// The swing angle, its gradient and its Hessian from the terms and their first and
    /// second partials, by the quotient rule applied numerically. `known` entries of the
    /// gradient are taken as given, and their rows and columns of the Hessian are 0.
    pub fn from_second_partials(
        terms: Terms,
        first: &FirstPartials<N>,
        second: &SecondPartials<N>,
        known: &KnownEntries<N>,
    ) -> Self {
        Swing::classify(terms.u1, terms.u2, terms.scale, |_| {
            let gradient = quotient_gradient(&terms, first, known);
            let (u1, u2) = (terms.u1, terms.u2);
            let r2 = u1 * u1 + u2 * u2;
            // ∂r²/∂q_k / r², shared by every row.
            let mut dr = [0.0; N];
            for (d, (&du1, &du2)) in dr.iter_mut().zip(first.u1.iter().zip(&first.u2)) {
                *d = 2.0 * (u1 * du1 + u2 * du2) / r2;
            }
            let mut hessian = SMatrix::<f64, N, N>::zeros();
            for j in Joint::<N>::all() {
                for k in Joint::<N>::all().skip(j.index()) {
                    if j.of(known).is_some() || k.of(known).is_some() {
                        continue;
                    }
                    let numerator = k.of(j.of(&second.u1)) * u2 - k.of(j.of(&second.u2)) * u1
                        + j.of(&first.u1) * k.of(&first.u2)
                        - j.of(&first.u2) * k.of(&first.u1);
                    let entry = numerator / r2 - j.entry(&gradient) * k.of(&dr);
                    *j.pair_mut(k, &mut hessian) = entry;
                    *k.pair_mut(j, &mut hessian) = entry;
                }
            }
            Derivatives { gradient, hessian }
        })
    }
}
