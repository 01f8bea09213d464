//! Angles as a description writes them: exact rational multiples of π, or radians.
//!
//! An angle written `"pi/2"`, `"-3pi/4"` or `"90deg"` stays an exact fraction of π, so a
//! later stage can see that `cos(π/2)` is exactly zero and drop whole terms. A plain
//! number is kept as written, in radians.

use std::f64::consts::PI;
use std::fmt;

/// How far (rad) a plain number may sit from a multiple of π/2 before it no longer earns
/// the "write it exactly" warning.
pub const NEAR_QUARTER_TURN: f64 = 1e-4;

/// What [`Angle::parse`] accepts, quoted in its error messages.
const ACCEPTED: &str = "write a number of radians (\"1.5708\"), a multiple of pi \
     (\"pi\", \"-pi/2\", \"3pi/4\", \"3*pi/4\", \"2pi\") or degrees (\"90deg\", \"-22.5deg\")";

/// An angle, exact when the description wrote it exactly.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Angle {
    /// `num/den · π`, exact; the fraction is reduced and `den > 0` (zero is `0/1`).
    PiRational {
        /// Numerator (carries the sign).
        num: i64,
        /// Denominator, positive.
        den: i64,
    },
    /// Radians as written.
    Radians(f64),
}

impl Angle {
    /// The exact angle zero.
    pub const ZERO: Angle = Angle::PiRational { num: 0, den: 1 };

    /// The exact angle `num/den · π`, reduced; `None` when `den` is zero or the reduced
    /// fraction does not fit in `i64`.
    pub fn pi_rational(num: i64, den: i64) -> Option<Angle> {
        if den == 0 {
            return None;
        }
        let g = gcd(num.unsigned_abs(), den.unsigned_abs()).max(1);
        let (num, den) = (
            i128::from(num) / i128::from(g),
            i128::from(den) / i128::from(g),
        );
        let (num, den) = if den < 0 { (-num, -den) } else { (num, den) };
        Some(Angle::PiRational {
            num: i64::try_from(num).ok()?,
            den: i64::try_from(den).ok()?,
        })
    }

    /// A plain number of radians; zero (of either sign) becomes the exact [`Angle::ZERO`].
    pub fn from_radians(radians: f64) -> Angle {
        if radians == 0.0 {
            Angle::ZERO
        } else {
            Angle::Radians(radians)
        }
    }

    /// The value in radians.
    pub fn radians(self) -> f64 {
        match self {
            Angle::PiRational { num, den } => PI * num as f64 / den as f64,
            Angle::Radians(x) => x,
        }
    }

    /// `(cos, sin)` of the angle: exactly `(±1, 0)` or `(0, ±1)` for a multiple of π/2
    /// written exactly, libm-accurate otherwise (an exact fraction is first reduced
    /// modulo 2π, so `"101pi/3"` is as accurate as `"5pi/3"`).
    pub fn cos_sin(self) -> (f64, f64) {
        if let Some(k) = self.quarter_turns() {
            return match k.rem_euclid(4) {
                0 => (1.0, 0.0),
                1 => (0.0, 1.0),
                2 => (-1.0, 0.0),
                _ => (0.0, -1.0),
            };
        }
        let x = match self {
            // A zero denominator cannot come from `parse` or `pi_rational`; `radians`
            // gives NaN for it rather than a division by zero here.
            Angle::PiRational { den: 0, .. } => self.radians(),
            Angle::PiRational { num, den } => {
                let two_den = 2 * i128::from(den);
                let num = i128::from(num).rem_euclid(two_den);
                PI * num as f64 / den as f64
            }
            Angle::Radians(x) => x,
        };
        (x.cos(), x.sin())
    }

    /// `Some(k)` when the angle is exactly `k · π/2` (an exact fraction, or zero radians).
    pub fn quarter_turns(self) -> Option<i64> {
        match self {
            Angle::PiRational { num, den: 1 } => num.checked_mul(2),
            Angle::PiRational { num, den: 2 } => Some(num),
            Angle::PiRational { .. } => None,
            Angle::Radians(x) => (x == 0.0).then_some(0),
        }
    }

    /// Whether the value is known exactly: an exact fraction of π, or zero radians.
    pub fn is_exact(self) -> bool {
        match self {
            Angle::PiRational { .. } => true,
            Angle::Radians(x) => x == 0.0,
        }
    }

    /// For a plain number within [`NEAR_QUARTER_TURN`] of a non-zero multiple of π/2, that
    /// multiple written exactly (what the user probably meant); `None` otherwise.
    pub fn near_quarter_turn(self) -> Option<Angle> {
        let Angle::Radians(x) = self else {
            return None;
        };
        let k = (x / (PI / 2.0)).round();
        if !k.is_finite()
            || k == 0.0
            || k.abs() > 1e15
            || (x - k * PI / 2.0).abs() > NEAR_QUARTER_TURN
        {
            return None;
        }
        // |k| <= 1e15, so the cast is exact.
        Angle::pi_rational(k as i64, 2)
    }

    /// Parses an angle written as text.
    ///
    /// Accepts a multiple of π (`"pi"`, `"-pi"`, `"pi/2"`, `"-pi/2"`, `"3pi/4"`,
    /// `"3*pi/4"`, `"-3pi/4"`, `"2pi"`; spaces around `*` and `/` are allowed), degrees
    /// (`"90deg"`, `"-45deg"`, `"22.5deg"`, all exact), `"0"`, and a plain decimal number of
    /// radians (`"1.5708"`, kept as written). Anything else is an error saying what is
    /// accepted.
    pub fn parse(text: &str) -> Result<Angle, String> {
        let text = text.trim();
        if text.is_empty() {
            return Err(format!("\"\" is not an angle; {ACCEPTED}"));
        }
        if is_plain_number(text) {
            return match text.parse::<f64>() {
                Ok(x) if x.is_finite() => Ok(Angle::from_radians(x)),
                Ok(_) => Err(format!("\"{text}\" is not a finite angle; {ACCEPTED}")),
                Err(_) => Err(format!("\"{text}\" is not an angle; {ACCEPTED}")),
            };
        }
        if let Some(degrees) = text.strip_suffix("deg") {
            return parse_degrees(degrees.trim_end())
                .ok_or_else(|| format!("\"{text}\" is not an angle; {ACCEPTED}"));
        }
        parse_pi(text)
    }
}

impl fmt::Display for Angle {
    /// Prints `0`, `pi`, `-pi`, `2pi`, `pi/2`, `-pi/2`, `3pi/4`, or the number of radians;
    /// [`Angle::parse`] reads every form back.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            Angle::PiRational { num: 0, .. } => f.write_str("0"),
            Angle::PiRational { num, den } => {
                match num {
                    1 => f.write_str("pi")?,
                    -1 => f.write_str("-pi")?,
                    _ => write!(f, "{num}pi")?,
                }
                if den != 1 {
                    write!(f, "/{den}")?;
                }
                Ok(())
            }
            Angle::Radians(x) => write!(f, "{x:?}"),
        }
    }
}

/// Only digits, signs, a decimal point and an exponent: text for `f64::from_str` (which
/// would also take `"inf"` and `"nan"`, not angles a description should write).
fn is_plain_number(text: &str) -> bool {
    text.bytes().any(|b| b.is_ascii_digit())
        && text
            .bytes()
            .all(|b| b.is_ascii_digit() || matches!(b, b'+' | b'-' | b'.' | b'e' | b'E'))
}

/// `[sign] digits [. digits]` degrees as an exact fraction of π.
fn parse_degrees(text: &str) -> Option<Angle> {
    let (negative, digits) = split_sign(text);
    let (whole, fraction) = digits.split_once('.').unwrap_or((digits, ""));
    let all_digits = |s: &str| s.bytes().all(|b| b.is_ascii_digit());
    if whole.len() + fraction.len() == 0 || !all_digits(whole) || !all_digits(fraction) {
        return None;
    }
    // value = mantissa / 10^scale degrees = mantissa / (180 · 10^scale) · π.
    let mut mantissa: i64 = 0;
    for b in whole.bytes().chain(fraction.bytes()) {
        mantissa = mantissa.checked_mul(10)?.checked_add(i64::from(b - b'0'))?;
    }
    let scale = 10_i64.checked_pow(u32::try_from(fraction.len()).ok()?)?;
    let mantissa = if negative { -mantissa } else { mantissa };
    Angle::pi_rational(mantissa, scale.checked_mul(180)?)
}

/// `[sign] [N [*]] pi [/ D]` as an exact fraction of π.
fn parse_pi(text: &str) -> Result<Angle, String> {
    let malformed = || format!("\"{text}\" is not an angle; {ACCEPTED}");
    let (negative, rest) = split_sign(text);
    let (numerator, denominator) = match rest.split_once('/') {
        Some((n, d)) => (n.trim_end(), Some(d.trim_start())),
        None => (rest, None),
    };
    let coefficient = numerator
        .strip_suffix("pi")
        .ok_or_else(malformed)?
        .trim_end();
    let coefficient = match coefficient.strip_suffix('*') {
        Some("") => return Err(malformed()),
        Some(c) => c.trim_end(),
        None => coefficient,
    };
    let num = if coefficient.is_empty() {
        1
    } else {
        parse_natural(coefficient).ok_or_else(malformed)?
    };
    let den = match denominator {
        None => 1,
        Some(d) => parse_natural(d).ok_or_else(malformed)?,
    };
    if den == 0 {
        return Err(format!("\"{text}\" divides by zero; {ACCEPTED}"));
    }
    let num = if negative { -num } else { num };
    Angle::pi_rational(num, den).ok_or_else(|| format!("\"{text}\" has too many digits"))
}

/// An optional leading `-` or `+`, then the rest with leading spaces removed.
fn split_sign(text: &str) -> (bool, &str) {
    match text.as_bytes().first() {
        Some(b'-') => (true, text[1..].trim_start()),
        Some(b'+') => (false, text[1..].trim_start()),
        _ => (false, text),
    }
}

/// A non-empty run of ASCII digits that fits in `i64`.
fn parse_natural(text: &str) -> Option<i64> {
    if text.is_empty() || !text.bytes().all(|b| b.is_ascii_digit()) {
        return None;
    }
    text.parse().ok()
}

fn gcd(mut a: u64, mut b: u64) -> u64 {
    while b != 0 {
        (a, b) = (b, a % b);
    }
    a
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reduces_and_normalises_sign() {
        assert_eq!(
            Angle::pi_rational(2, -4),
            Some(Angle::PiRational { num: -1, den: 2 })
        );
        assert_eq!(Angle::pi_rational(0, -7), Some(Angle::ZERO));
        assert_eq!(Angle::pi_rational(1, 0), None);
        assert_eq!(
            Angle::pi_rational(i64::MIN, -1),
            None,
            "-i64::MIN does not fit in i64"
        );
    }

    #[test]
    fn display_round_trips() {
        for text in [
            "0", "pi", "-pi", "2pi", "pi/2", "-pi/2", "3pi/4", "-3pi/4", "1.5708",
        ] {
            let angle = Angle::parse(text);
            assert_eq!(angle.map(|a| a.to_string()), Ok(text.to_string()));
        }
    }
}
