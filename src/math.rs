//! The few functions of libm that generated code calls, under stable paths
//! (`::swingarm::math::…`), so a controller needs no other dependency and no `std`.

/// `(sin x, cos x)`.
#[inline]
pub fn sin_cos(x: f64) -> (f64, f64) {
    libm::sincos(x)
}

/// `√x`.
#[inline]
pub fn sqrt(x: f64) -> f64 {
    libm::sqrt(x)
}
