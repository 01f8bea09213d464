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

/// Whether every entry of `q` is finite: the check every generated swing-angle entry
/// point makes first, answering `Invalid` otherwise. No entry is skipped (no early exit),
/// so it compiles to straight-line code.
#[inline]
#[allow(clippy::eq_op, reason = "x − x is NaN exactly when x is not finite")]
pub fn finite<const N: usize>(q: &[f64; N]) -> bool {
    // `x − x` is 0 for a finite `x` and NaN for an infinity or NaN, which the sum keeps.
    q.iter().map(|x| x - x).reduce(|sum, d| sum + d).is_none_or(|sum| sum == 0.0)
}
