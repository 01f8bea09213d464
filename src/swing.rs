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
    /// The configuration is not finite (a joint angle is NaN or infinite): there is no
    /// swing angle to speak of. Generated code and the reference answer this for every
    /// joint of such a configuration.
    Invalid,
}

/// Which case of the paper a swing angle is, without its value or derivatives: what the
/// flat entry points of generated code (`hessians_into` and its kin) return beside the
/// arrays they fill.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum SwingState {
    /// Eq. 6 holds and the derivatives are defined.
    Regular,
    /// Eq. 7: `θ̂_i = 0`, the gradient is not defined.
    AxisAligned,
    /// `θ̂_i = π`, the gradient is not defined.
    Inverted,
    /// The configuration is not finite; the flat entry points write 0 for the angle and
    /// every derivative.
    Invalid,
}

impl SwingState {
    /// Classifies `Atan2(u1, u2)` given `(‖s*_{i−1}‖ ‖g‖)²`, returning the case and the
    /// angle (0 by Eq. 7, π when inverted): [`SwingState::of`] and [`SwingState::angle`].
    /// The terms are those of a finite configuration: the flat entry points answer any
    /// other `Invalid` before they classify (and [`Swing::classify`] checks its terms), so
    /// the regular path pays for no check here.
    #[inline]
    pub fn classify(u1: f64, u2: f64, scale_squared: f64) -> (Self, f64) {
        let state = SwingState::of(u1, u2, scale_squared);
        let angle = match state {
            SwingState::Regular => crate::math::atan2(u1, u2),
            _ => state.angle(0.0),
        };
        (state, angle)
    }

    /// The case of `Atan2(u1, u2)` given `(‖s*_{i−1}‖ ‖g‖)²`, without the angle: squares
    /// are compared for Eq. 7, so no square root is taken (`|(u1, u2)| ≤ ε s ⇔ u1² + u2² ≤
    /// ε² s²`), and `π − |θ̂| ≤ δ` is decided without the arctangent, as `u2 < 0` and
    /// `|u1| ≤ tan δ · (−u2)` (`tan δ` is `δ` to double precision for `δ = 1e-12`). The
    /// flat entry points classify every joint so and then take the arctangents of the
    /// regular ones together ([`crate::math::atan2_all`]).
    #[inline]
    pub fn of(u1: f64, u2: f64, scale_squared: f64) -> Self {
        if u1 * u1 + u2 * u2 <= AXIS_TOLERANCE * AXIS_TOLERANCE * scale_squared {
            SwingState::AxisAligned
        } else if u2 < 0.0 && u1.abs() <= INVERTED_TOLERANCE * -u2 {
            SwingState::Inverted
        } else {
            SwingState::Regular
        }
    }

    /// The swing angle of this case: `atan2` (`Atan2(u1, u2)`) where regular, 0 by Eq. 7
    /// (and for `Invalid`, as the flat entry points write it), π when inverted.
    #[inline]
    pub fn angle(self, atan2: f64) -> f64 {
        match self {
            SwingState::Regular => atan2,
            SwingState::Inverted => core::f64::consts::PI,
            SwingState::AxisAligned | SwingState::Invalid => 0.0,
        }
    }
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
    /// The swing angle: Eq. 6, or 0 by Eq. 7, or π; NaN for [`Swing::Invalid`], which
    /// has none (match on the variant, or use [`Swing::defined_angle`], to tell).
    pub fn angle(&self) -> f64 {
        match self {
            Swing::Regular { angle, .. } => *angle,
            Swing::AxisAligned => 0.0,
            Swing::Inverted => core::f64::consts::PI,
            Swing::Invalid => f64::NAN,
        }
    }

    /// The swing angle, `None` for a configuration that is not finite.
    pub fn defined_angle(&self) -> Option<f64> {
        match self {
            Swing::Invalid => None,
            other => Some(other.angle()),
        }
    }

    /// The derivatives, where defined.
    pub fn derivatives(&self) -> Option<&D> {
        match self {
            Swing::Regular { derivatives, .. } => Some(derivatives),
            Swing::AxisAligned | Swing::Inverted | Swing::Invalid => None,
        }
    }

    /// Whether the configuration was not finite.
    pub fn is_invalid(&self) -> bool {
        matches!(self, Swing::Invalid)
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
            Swing::Invalid => Swing::Invalid,
        }
    }

    /// Classifies `Atan2(u1, u2)` as the paper does, given `‖s*_{i−1}‖ ‖g‖` to measure
    /// `|(u1, u2)|` against; `derivatives` is only called for a regular angle. Terms that
    /// are not finite (or a scale that is not) are [`Swing::Invalid`].
    pub fn classify(u1: f64, u2: f64, scale: f64, derivatives: impl FnOnce(f64) -> D) -> Swing<D> {
        if !(u1.is_finite() && u2.is_finite() && scale.is_finite()) {
            return Swing::Invalid;
        }
        match SwingState::classify(u1, u2, scale * scale) {
            (SwingState::Regular, angle) => Swing::Regular {
                angle,
                derivatives: derivatives(angle),
            },
            (SwingState::AxisAligned, _) => Swing::AxisAligned,
            (SwingState::Inverted, _) => Swing::Inverted,
            (SwingState::Invalid, _) => Swing::Invalid,
        }
    }

    /// Which case of the paper this swing angle is.
    pub fn state(&self) -> SwingState {
        match self {
            Swing::Regular { .. } => SwingState::Regular,
            Swing::AxisAligned => SwingState::AxisAligned,
            Swing::Inverted => SwingState::Inverted,
            Swing::Invalid => SwingState::Invalid,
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
    let inverse = 1.0 / (t.u1 * t.u1 + t.u2 * t.u2);
    let (p, m) = (t.u2 * inverse, t.u1 * inverse);
    let mut gradient = Gradient::<N>::zeros();
    let partials = known.iter().zip(d.u1.iter().zip(&d.u2));
    for (entry, (known, (&du1, &du2))) in gradient.iter_mut().zip(partials) {
        *entry = known.unwrap_or_else(|| p * du1 - m * du2);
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
            let inverse = 1.0 / (u1 * u1 + u2 * u2);
            let (p, m) = (u2 * inverse, u1 * inverse);
            // ½ ∂ln r²/∂q_k, shared by every row.
            let mut e = [0.0; N];
            for (e, (&du1, &du2)) in e.iter_mut().zip(first.u1.iter().zip(&first.u2)) {
                *e = m * du1 + p * du2;
            }
            let mut hessian = SMatrix::<f64, N, N>::zeros();
            for j in Joint::<N>::all() {
                for k in Joint::<N>::all().skip(j.index()) {
                    if j.of(known).is_some() || k.of(known).is_some() {
                        continue;
                    }
                    // The derivative of Eq. 8 in its symmetric form: the antisymmetric
                    // products ∂u1/∂q_j ∂u2/∂q_k − ∂u2/∂q_j ∂u1/∂q_k cancel against the
                    // antisymmetric part of ∂θ̂/∂q_j ∂ln r²/∂q_k.
                    let entry = p * k.of(j.of(&second.u1)) - m * k.of(j.of(&second.u2))
                        - (j.entry(&gradient) * k.of(&e) + k.entry(&gradient) * j.of(&e));
                    *j.pair_mut(k, &mut hessian) = entry;
                    *k.pair_mut(j, &mut hessian) = entry;
                }
            }
            Derivatives { gradient, hessian }
        })
    }
}

impl Swing<()> {
    /// Every joint's swing angle from what a flat entry point (`values_into`) wrote.
    pub fn all_from_flat<const N: usize>(states: &[SwingState; N], theta: &[f64; N]) -> [Self; N] {
        Joint::<N>::each(|j| from_state(*j.of(states), *j.of(theta), ()))
    }
}

/// A swing angle of `state` with its angle and derivatives (used when regular).
fn from_state<D>(state: SwingState, angle: f64, derivatives: D) -> Swing<D> {
    match state {
        SwingState::Regular => Swing::Regular { angle, derivatives },
        SwingState::AxisAligned => Swing::AxisAligned,
        SwingState::Inverted => Swing::Inverted,
        SwingState::Invalid => Swing::Invalid,
    }
}

/// Entry `at` of a flat array, 0 past its end.
fn flat(values: &[f64], at: usize) -> f64 {
    values.get(at).copied().unwrap_or(0.0)
}

impl<const N: usize> Swing<Gradient<N>> {
    /// Every joint's swing angle and gradient from what `gradients_into` wrote
    /// (`gradient[N i + j]`; entries past the slice's end read as 0).
    pub fn all_from_flat(states: &[SwingState; N], theta: &[f64; N], gradient: &[f64]) -> [Self; N] {
        Joint::<N>::each(|i| {
            let row = Gradient::from_fn(|j, _| flat(gradient, N * i.index() + j));
            from_state(*i.of(states), *i.of(theta), row)
        })
    }
}

impl<const N: usize> Swing<Derivatives<N>> {
    /// Every joint's swing angle, gradient and Hessian from what `hessians_into` wrote
    /// (`gradient[N i + j]`, `hessian[N² i + N j + k]`; entries past a slice's end read
    /// as 0).
    pub fn all_from_flat(
        states: &[SwingState; N],
        theta: &[f64; N],
        gradient: &[f64],
        hessian: &[f64],
    ) -> [Self; N] {
        Joint::<N>::each(|i| {
            let derivatives = Derivatives {
                gradient: Gradient::from_fn(|j, _| flat(gradient, N * i.index() + j)),
                hessian: SMatrix::from_fn(|j, k| flat(hessian, N * N * i.index() + N * j + k)),
            };
            from_state(*i.of(states), *i.of(theta), derivatives)
        })
    }
}

impl Swing<()> {
    /// One joint's swing angle from what its flat entry point (`value_joint_i_into`)
    /// wrote.
    pub fn from_flat(state: SwingState, theta: [f64; 1]) -> Self {
        let [angle] = theta;
        from_state(state, angle, ())
    }
}

impl<const N: usize> Swing<Gradient<N>> {
    /// One joint's swing angle and gradient from what `gradient_joint_i_into` wrote.
    pub fn from_flat(state: SwingState, theta: [f64; 1], gradient: &[f64; N]) -> Self {
        let [angle] = theta;
        from_state(state, angle, Gradient::from_fn(|j, _| flat(gradient, j)))
    }
}

impl<const N: usize> Swing<Derivatives<N>> {
    /// One joint's swing angle, gradient and Hessian from what `hessian_joint_i_into`
    /// wrote (`hessian[N j + k]`; entries past the slice's end read as 0).
    pub fn from_flat(
        state: SwingState,
        theta: [f64; 1],
        gradient: &[f64; N],
        hessian: &[f64],
    ) -> Self {
        let [angle] = theta;
        let derivatives = Derivatives {
            gradient: Gradient::from_fn(|j, _| flat(gradient, j)),
            hessian: SMatrix::from_fn(|j, k| flat(hessian, N * j + k)),
        };
        from_state(state, angle, derivatives)
    }
}
