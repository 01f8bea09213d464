//! The functions generated code calls, under stable paths (`::swingarm::math::…`), so a
//! controller needs no other dependency and no `std`.
//!
//! Each compiles to the instruction set of the build, in `no_std` too: the sine, cosine
//! and arctangent are polynomials in plain Rust (`trig`), and the square root is the
//! hardware instruction through `f64::sqrt` with `std`, a pure-Rust Newton iteration
//! without it (`root`). None is inline assembly, so an AVX build pays no transitions
//! between legacy-SSE and AVX encodings. Arguments outside the range the fast paths
//! serve (joint angles beyond ±2¹⁹ rad, non-finite values, zeros of `atan2`) are passed
//! to libm.

mod root;
mod trig;

/// `(sin x, cos x)`, within an ulp or two of the exact values (fdlibm's kernels after a
/// Cody–Waite reduction by π/2).
#[inline]
pub fn sin_cos(x: f64) -> (f64, f64) {
    trig::sin_cos(x)
}

/// `(sin q_k, cos q_k)` for every `k`, as two arrays: the values of [`sin_cos`],
/// computed four at a time in vector registers (what generated code calls once per entry
/// point).
#[inline]
pub fn sin_cos_all<const N: usize>(q: &[f64; N]) -> ([f64; N], [f64; N]) {
    trig::sin_cos_all(q)
}

/// `atan2(y, x)` in `[−π, π]`, within an ulp or two of the exact value (fdlibm's
/// polynomial after one reduction and one division).
#[inline]
pub fn atan2(y: f64, x: f64) -> f64 {
    trig::atan2(y, x)
}

/// `atan2(y_k, x_k)` for every `k`: the values of [`atan2`], computed four at a time in
/// vector registers (what a flat entry point calls once for the angles of its joints).
#[inline]
pub fn atan2_all<const N: usize>(y: &[f64; N], x: &[f64; N]) -> [f64; N] {
    trig::atan2_all(y, x)
}

/// `√x`: the hardware instruction with `std`; without it, faithfully rounded (within an
/// ulp, almost always the correctly rounded value; see `root`).
#[inline]
pub fn sqrt(x: f64) -> f64 {
    #[cfg(feature = "std")]
    {
        x.sqrt()
    }
    #[cfg(not(feature = "std"))]
    {
        root::sqrt(x)
    }
}

/// Sets the `len` entries of `values` from `start` to 0 (entries past the end are not
/// touched): how the flat entry points of generated code clear the rows of a joint whose
/// derivatives are undefined, and runs of structural zeros.
#[inline]
pub fn clear(values: &mut [f64], start: usize, len: usize) {
    let end = start.saturating_add(len).min(values.len());
    if let Some(run) = values.get_mut(start..end) {
        run.fill(0.0);
    }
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
