//! The precision of the numbers a description writes, from which a joint is called
//! "degenerate to within the description's precision" (see [`Precision`]).
//!
//! A decimal written with `d` digits after the point (`3.14159`: 5; `1.5708e0`: 4;
//! `15.708e-1`: 4) carries up to half a unit in its last digit of rounding, `0.5·10^−d`.
//! An angle is a *rounded quarter turn* when it is within that rounding of a multiple of
//! π/2 without being the double nearest it (which is read as the multiple, exactly): the
//! file wrote a quarter turn to `d` decimals. Numbers written to fewer than two decimals
//! (`3`, `1.6`) are taken as meant: their rounding (0.5, 0.05) is more than any arm's
//! meant offsets differ from a quarter turn by.

use crate::model::Precision;

/// The largest rounding counted: two decimals (`1.57`).
pub const COARSEST: f64 = 5e-3;

/// Half a unit in the last written digit of the decimal `word`, or `None` when it is not a
/// plain decimal (`0.5·10^(e − d)` for `d` digits after the point and exponent `e`).
pub fn rounding(word: &str) -> Option<f64> {
    let word = word.trim();
    let (mantissa, exponent) = match word.find(['e', 'E']) {
        Some(at) => (&word[..at], word[at + 1..].parse::<i32>().ok()?),
        None => (word, 0),
    };
    let digits = mantissa.trim_start_matches(['+', '-']);
    let (whole, fraction) = digits.split_once('.').unwrap_or((digits, ""));
    let all_digits = |s: &str| s.bytes().all(|b| b.is_ascii_digit());
    if whole.len() + fraction.len() == 0 || !all_digits(whole) || !all_digits(fraction) {
        return None;
    }
    let places = i32::try_from(fraction.len()).ok()?;
    Some(0.5 * 10f64.powi(exponent.saturating_sub(places)))
}

/// The rounding of the angle `x` written as `word` (rad), when it is a rounded quarter
/// turn (see the module); `None` otherwise.
pub fn rounded_quarter_turn(word: &str, x: f64) -> Option<f64> {
    let rounding = rounding(word).filter(|r| *r <= COARSEST)?;
    let k = (x / core::f64::consts::FRAC_PI_2).round();
    let off = (x - k * core::f64::consts::FRAC_PI_2).abs();
    // The double nearest kπ/2 is read as exact; allow the double's own rounding of x.
    let exact = off <= 4.0 * f64::EPSILON * x.abs().max(1.0);
    (k.abs() <= 64.0 && !exact && off <= rounding * (1.0 + 1e-9)).then_some(rounding)
}

/// The rounding of a rotation entry `x` written as `word` (a quaternion component, a
/// direction cosine), when it is within its rounding of one of the values a quarter-turn
/// rotation has (`0`, `±½`, `±√½`, `±1`) without being it; `None` otherwise.
pub fn rounded_entry(word: &str, x: f64) -> Option<f64> {
    let rounding = rounding(word).filter(|r| *r <= COARSEST)?;
    let special = [0.0, 0.5, core::f64::consts::FRAC_1_SQRT_2, 1.0];
    let off = (special.iter())
        .map(|s| (x.abs() - s).abs())
        .fold(f64::INFINITY, f64::min);
    let exact = off <= 4.0 * f64::EPSILON;
    (!exact && off <= rounding * (1.0 + 1e-9)).then_some(rounding)
}

/// Adds what `rounded` found to `precision`.
pub fn count(precision: &mut Precision, rounded: Option<f64>) {
    if let Some(rounding) = rounded {
        precision.add(rounding);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    #[allow(
        clippy::approx_constant,
        reason = "the rounded quarter turns vendors write are the point"
    )]
    fn roundings_are_half_a_unit_in_the_last_digit() {
        let cases = [
            ("3.14159", Some(5e-6)),
            ("1.5708", Some(5e-5)),
            ("-1.5708", Some(5e-5)),
            ("15.708e-1", Some(5e-5)),
            ("3", Some(0.5)),
            ("1e-3", Some(5e-4)),
            ("pi", None),
            ("", None),
        ];
        for (word, expected) in cases {
            let found = rounding(word);
            let close = match (found, expected) {
                (Some(a), Some(b)) => (a - b).abs() <= 1e-12 * b,
                (a, b) => a == b,
            };
            assert!(close, "{word}: {found:?}");
        }
    }

    #[test]
    #[allow(
        clippy::approx_constant,
        reason = "the rounded quarter turns vendors write are the point"
    )]
    fn rounded_quarter_turns_are_found_and_exact_ones_are_not() {
        assert_eq!(rounded_quarter_turn("3.14159", 3.14159), Some(5e-6));
        assert_eq!(
            rounded_quarter_turn("1.57079632679", 1.57079632679),
            Some(5e-12)
        );
        assert_eq!(
            rounded_quarter_turn("1.5707963267948966", 1.5707963267948966),
            None
        );
        assert_eq!(
            rounded_quarter_turn("1.5709", 1.5709),
            None,
            "1.0e-4 off: meant"
        );
        assert_eq!(
            rounded_quarter_turn("3.1", 3.1),
            None,
            "one decimal is taken as meant"
        );
        assert_eq!(rounded_quarter_turn("0", 0.0), None);
        assert_eq!(rounded_entry("0.707107", 0.707107), Some(5e-7));
        assert_eq!(rounded_entry("0.7071", 0.7071), Some(5e-5));
        assert_eq!(rounded_entry("0.70", 0.70), None, "7.1e-3 off: meant");
        assert_eq!(rounded_entry("1", 1.0), None);
    }
}
