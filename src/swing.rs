//! The swing angle of one joint (Eq. 6) and its derivatives, with the paper's degenerate
//! cases as values rather than NaN.

use nalgebra::{SMatrix, SVector};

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
