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

/// Sets the `len` entries of `values` from `start` to 0 (entries past the end are not
/// touched): how the flat entry points of generated code clear the rows of a joint whose
/// derivatives are undefined, and runs of structural zeros.
#[inline]
pub fn clear(values: &mut [f64], start: usize, len: usize) {
    values
        .iter_mut()
        .skip(start)
        .take(len)
        .for_each(|v| *v = 0.0);
}
