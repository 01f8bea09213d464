//! Numbers as the formulas print them: small rationals exactly, other values to six
//! significant digits, and the common factor of a set of coefficients.

/// Relative tolerance within which a coefficient counts as a rational `p/q`.
const RATIONAL_TOLERANCE: f64 = 1e-9;

/// Largest denominator of a coefficient printed as a fraction.
const PRINTED_DENOMINATOR: i64 = 100;

/// Largest numerator of a coefficient printed as a fraction.
const PRINTED_NUMERATOR: i64 = 10_000;

/// Largest denominator of a coefficient ratio when looking for a common factor.
const RATIO_DENOMINATOR: i64 = 1000;

/// Largest integer a common-factor computation works with (well inside `f64`'s exact
/// integers).
const LARGEST_INTEGER: f64 = 1e12;

/// A coefficient as printed.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum Number {
    /// An integer.
    Integer(i64),
    /// `num/den` in lowest terms, `den > 1`.
    Fraction(i64, i64),
    /// Any other value.
    Decimal(f64),
}

impl Number {
    /// `x` as printed: an integer or a fraction with a denominator of at most 100 when it
    /// is one within a relative 1e-9 (and the fraction's numerator is at most 10⁴), else a
    /// decimal.
    pub(crate) fn of(x: f64) -> Number {
        match rational(x, PRINTED_DENOMINATOR) {
            Some((p, 1)) => Number::Integer(p),
            Some((p, q)) if p.abs() <= PRINTED_NUMERATOR => Number::Fraction(p, q),
            _ => Number::Decimal(x),
        }
    }

    /// Whether the number is ±1 (a coefficient that is not written).
    pub(crate) fn is_unit(self) -> bool {
        matches!(self, Number::Integer(1 | -1))
    }

    /// The magnitude.
    pub(crate) fn abs(self) -> Number {
        match self {
            Number::Integer(p) => Number::Integer(p.abs()),
            Number::Fraction(p, q) => Number::Fraction(p.abs(), q),
            Number::Decimal(x) => Number::Decimal(x.abs()),
        }
    }

    /// Plain text: `5`, `9.8`, `-5/6`, `0.0573412`, `1.5e-7`. A fraction whose
    /// denominator has no prime factors but 2 and 5 is an exact, short decimal and is
    /// written as one (`9.8`, not `49/5`).
    pub(crate) fn text(self) -> String {
        match self {
            Number::Integer(p) => p.to_string(),
            Number::Fraction(p, q) => terminating(p, q).unwrap_or_else(|| format!("{p}/{q}")),
            Number::Decimal(x) => decimal(x),
        }
    }

    /// LaTeX: `5`, `9.8`, `-\frac{5}{6}`, `0.0573412`, `1.5 \times 10^{-7}`.
    pub(crate) fn latex(self) -> String {
        match self {
            Number::Integer(p) => p.to_string(),
            Number::Fraction(p, q) if terminating(p, q).is_some() => self.text(),
            Number::Fraction(p, q) if p < 0 => format!("-\\frac{{{}}}{{{q}}}", -p),
            Number::Fraction(p, q) => format!("\\frac{{{p}}}{{{q}}}"),
            Number::Decimal(x) => match decimal(x).split_once('e') {
                Some((mantissa, exponent)) => format!("{mantissa} \\times 10^{{{exponent}}}"),
                None => decimal(x),
            },
        }
    }
}

/// `p/q` written exactly as a decimal, when `q`'s only prime factors are 2 and 5.
fn terminating(p: i64, q: i64) -> Option<String> {
    if q <= 1 {
        return None;
    }
    let (mut rest, mut twos, mut fives) = (q, 0_u32, 0_u32);
    while rest % 2 == 0 {
        rest /= 2;
        twos += 1;
    }
    while rest % 5 == 0 {
        rest /= 5;
        fives += 1;
    }
    if rest != 1 {
        return None;
    }
    let digits = twos.max(fives);
    // q = 2^twos 5^fives divides 10^digits.
    let scale = 10_i64.checked_pow(digits)?;
    let scaled = p.checked_mul(scale / q)?;
    let (whole, fraction) = (scaled.abs() / scale, scaled.abs() % scale);
    let width = usize::try_from(digits).ok()?;
    let sign = if p < 0 { "-" } else { "" };
    Some(trim(&format!("{sign}{whole}.{fraction:0width$}")))
}

/// `x` to six significant digits, trailing zeros removed; scientific notation outside
/// `[1e-3, 1e6)`.
fn decimal(x: f64) -> String {
    let a = x.abs();
    if !(1e-3..1e6).contains(&a) {
        let text = format!("{x:.5e}");
        return match text.split_once('e') {
            Some((mantissa, exponent)) => format!("{}e{exponent}", trim(mantissa)),
            None => text,
        };
    }
    // 1e-3 <= a < 1e6, so the exponent is in -3..=5 and the digit count in 0..=8.
    let exponent = a.log10().floor() as i32;
    let after = usize::try_from(5 - exponent).unwrap_or(0);
    trim(&format!("{x:.after$}"))
}

/// Trailing zeros (and a trailing point) of a decimal removed.
fn trim(text: &str) -> String {
    if text.contains('.') {
        text.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        text.to_string()
    }
}

/// `Some((p, q))`, `q ≥ 1` at most `max_den` and `p/q` in lowest terms, when
/// `|x − p/q| ≤ 1e-9·|x|`: the first continued-fraction convergent that close.
pub(crate) fn rational(x: f64, max_den: i64) -> Option<(i64, i64)> {
    if !x.is_finite() {
        return None;
    }
    if x == 0.0 {
        return Some((0, 1));
    }
    let target = x.abs();
    let (mut h0, mut h1, mut k0, mut k1) = (0_i64, 1_i64, 1_i64, 0_i64);
    let mut rest = target;
    for _ in 0..64 {
        let a = rest.floor();
        if a > LARGEST_INTEGER {
            return None;
        }
        // 0 <= a <= 1e12, so the cast is exact.
        let a = a as i64;
        let h2 = a.checked_mul(h1)?.checked_add(h0)?;
        let k2 = a.checked_mul(k1)?.checked_add(k0)?;
        if k2 > max_den || h2 as f64 > LARGEST_INTEGER {
            return None;
        }
        if (target - h2 as f64 / k2 as f64).abs() <= RATIONAL_TOLERANCE * target {
            return Some((if x < 0.0 { -h2 } else { h2 }, k2));
        }
        let fraction = rest - a as f64;
        if fraction <= 0.0 {
            return None;
        }
        rest = 1.0 / fraction;
        (h0, h1, k0, k1) = (h1, h2, k1, k2);
    }
    None
}

/// The largest positive `f` such that every coefficient divided by `f` is an integer,
/// these integers having no common divisor — when the coefficients are commensurable
/// (every ratio to the smallest is a rational with a denominator of at most 1000);
/// otherwise 1. Dividing by `f` is what turns the planar arm's `−245cos(q1) − 147cos(q1 +
/// q2) − …` into the paper's `−(5cos(q1) + 3cos(q1 + q2) + …)`.
pub(crate) fn common_factor(coefficients: impl IntoIterator<Item = f64>) -> f64 {
    let magnitudes: Vec<f64> = coefficients
        .into_iter()
        .map(f64::abs)
        .filter(|x| *x > 0.0 && x.is_finite())
        .collect();
    let Some(smallest) = magnitudes.iter().copied().reduce(f64::min) else {
        return 1.0;
    };
    let mut lcm = 1_i64;
    for &x in &magnitudes {
        let Some((_, q)) = rational(x / smallest, RATIO_DENOMINATOR) else {
            return 1.0;
        };
        match lcm.checked_mul(q / gcd(lcm, q)) {
            Some(l) if (l as f64) <= LARGEST_INTEGER => lcm = l,
            _ => return 1.0,
        }
    }
    let mut divisor = 0_i64;
    for &x in &magnitudes {
        let scaled = (x / smallest * lcm as f64).round();
        if scaled > LARGEST_INTEGER {
            return 1.0;
        }
        // 1 <= scaled <= 1e12: exact.
        divisor = gcd(divisor, scaled as i64);
    }
    let factor = smallest * divisor as f64 / lcm as f64;
    if (factor - 1.0).abs() <= RATIONAL_TOLERANCE || !factor.is_normal() {
        1.0
    } else {
        factor
    }
}

/// Greatest common divisor of non-negative integers (`gcd(0, b) = b`).
fn gcd(mut a: i64, mut b: i64) -> i64 {
    while b != 0 {
        (a, b) = (b, a % b);
    }
    a.abs()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rationals() {
        assert_eq!(rational(0.75, 100), Some((3, 4)));
        assert_eq!(rational(-5.0 / 6.0, 100), Some((-5, 6)));
        assert_eq!(rational(245.00000000000003, 100), Some((245, 1)));
        assert_eq!(rational(std::f64::consts::PI, 100), None);
        assert_eq!(rational(0.3239, 100), None);
    }

    #[test]
    fn numbers() {
        assert_eq!(Number::of(9.999999999999998).text(), "10");
        assert_eq!(Number::of(-0.75).text(), "-0.75");
        assert_eq!(Number::of(9.8).text(), "9.8");
        assert_eq!(Number::of(0.6125).latex(), "0.6125");
        assert_eq!(Number::of(-5.0 / 6.0).text(), "-5/6");
        assert_eq!(Number::of(-5.0 / 6.0).latex(), "-\\frac{5}{6}");
        assert_eq!(Number::of(0.31741).text(), "0.31741");
        assert_eq!(Number::of(3.1742199999).text(), "3.17422");
        assert_eq!(Number::of(1.5e-7).text(), "1.5e-7");
        assert_eq!(Number::of(1.5e-7).latex(), "1.5 \\times 10^{-7}");
        assert_eq!(Number::of(123456789.0).text(), "123456789");
        assert_eq!(Number::of(1234567.5).text(), "1.23457e6");
    }

    #[test]
    fn common_factors() {
        let planar = [-245.00000000000003, -147.0, -49.0];
        assert!((common_factor(planar) - 49.0).abs() < 1e-12);
        assert_eq!(common_factor([10.0, 15.0, 6.0, 35.0]), 1.0);
        assert!((common_factor([0.5, 0.75]) - 0.25).abs() < 1e-15);
        assert_eq!(common_factor([1.0, std::f64::consts::PI]), 1.0);
        assert_eq!(common_factor([]), 1.0);
    }
}
