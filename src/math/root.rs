//! A square root in plain Rust for builds without `std` (where `f64::sqrt` does not
//! exist and libm's is inline legacy-SSE assembly): Newton's iteration on `1/√x` from a
//! bit-level estimate, then one correction by the exact residual. Straight-line
//! multiplications and additions, so it compiles to the instruction set of the build.
#![cfg_attr(feature = "std", allow(dead_code, reason = "`std` builds use f64::sqrt"))]

/// `√x`, faithfully rounded (within one ulp; the correction leaves an error near 2⁻⁷⁰
/// relative before the last rounding, so it is correctly rounded unless `√x` lies that
/// close to a midpoint). `√0 = 0` (sign kept), NaN for a negative number or NaN, `√∞ = ∞`.
pub(super) fn sqrt(x: f64) -> f64 {
    if (f64::MIN_POSITIVE..TWO_1000).contains(&x) {
        return normal(x);
    }
    if (TWO_1000..=f64::MAX).contains(&x) {
        // Scaled down so that the residual's products cannot overflow.
        return normal(x * TWO_MINUS_108) * TWO_54;
    }
    if x == 0.0 || x == f64::INFINITY {
        return x;
    }
    if x > 0.0 {
        // Subnormal: scale into the normal range by an even power of two.
        return normal(x * TWO_108) * TWO_MINUS_54;
    }
    f64::NAN
}

const TWO_1000: f64 = 1.071_508_607_186_267_3e301;
const TWO_MINUS_108: f64 = 3.081_487_911_019_577_4e-33;
const TWO_54: f64 = 18_014_398_509_481_984.0;
const TWO_108: f64 = 324_518_553_658_426_726_783_156_020_576_256.0;
const TWO_MINUS_54: f64 = 5.551_115_123_125_783e-17;

/// `√x` for a positive normal `x`.
fn normal(x: f64) -> f64 {
    // 1/√x to within 3.5 % (the exponent halved and negated, the mantissa approximated).
    let mut r = f64::from_bits(0x5FE6_EB50_C7B5_37A9 - (x.to_bits() >> 1));
    let half = 0.5 * x;
    // Each step squares the relative error: 3.5e-2 → 1.9e-3 → 5.1e-6 → 3.9e-11.
    for _ in 0..3 {
        r *= 1.5 - half * r * r;
    }
    let s = x * r;
    // The residual x − s² exactly: s² as a sum of two doubles (Dekker), x − hi exact
    // because s² is within a relative 1e-10 of x.
    let (square, error) = two_square(s);
    let residual = (x - square) - error;
    s + residual * (0.5 * r)
}

/// `s²` as `(p, e)` with `p = fl(s²)` and `p + e = s²` exactly (Dekker's product).
fn two_square(s: f64) -> (f64, f64) {
    const SPLIT: f64 = 134_217_729.0; // 2²⁷ + 1
    let c = SPLIT * s;
    let hi = c - (c - s);
    let lo = s - hi;
    let p = s * s;
    (p, ((hi * hi - p) + 2.0 * hi * lo) + lo * lo)
}

#[cfg(test)]
#[allow(
    clippy::indexing_slicing,
    clippy::panic,
    reason = "a test indexes its fixed inputs and fails by panicking"
)]
mod tests {
    use super::sqrt;

    #[test]
    fn agrees_with_the_hardware_square_root_within_an_ulp() {
        let mut x = 1.0e-310_f64;
        let mut exact = 0usize;
        let mut total = 0usize;
        while x < 1.0e300 {
            for k in 0..7 {
                let v = x * (1.0 + 0.137 * f64::from(k));
                let (got, want) = (sqrt(v), v.sqrt());
                let ulps = (got.to_bits() as i64 - want.to_bits() as i64).abs();
                assert!(ulps <= 1, "sqrt({v:e}) = {got:e}, want {want:e}");
                exact += usize::from(ulps == 0);
                total += 1;
            }
            x *= 1.37;
        }
        assert!(exact * 1000 >= total * 999, "{exact} of {total} correctly rounded");
    }

    #[test]
    fn special_values() {
        assert_eq!(sqrt(0.0).to_bits(), 0.0_f64.to_bits());
        assert_eq!(sqrt(-0.0).to_bits(), (-0.0_f64).to_bits());
        assert_eq!(sqrt(f64::INFINITY), f64::INFINITY);
        assert!(sqrt(-1.0).is_nan());
        assert!(sqrt(f64::NAN).is_nan());
        assert_eq!(sqrt(4.0), 2.0);
        assert_eq!(sqrt(f64::MAX), f64::MAX.sqrt());
    }
}
