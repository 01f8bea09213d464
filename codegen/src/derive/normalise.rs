//! The scale-free model the swing terms are derived from.
//!
//! `θ̂_i = Atan2(u_i1, u_i2)` does not change when both terms scale, and they are linear
//! in gravity, in the masses and in the lengths (Eqs. 2–5). So the swing terms are
//! derived for gravity of unit length, for the masses divided by a power of two close to
//! their total, and for the lengths (translations and centres of mass) divided by a power
//! of two close to the largest: every number the derivation multiplies is then at most a
//! few units, whatever the magnitudes the description gives, and no product of large or
//! tiny numbers overflows or underflows. Dividing by a power of two is exact, so a
//! normalised number carries no rounding, and changing one mass leaves the others'
//! numbers as they were unless the total crosses a power of two. The physical terms
//! (torques, Eq. 30) are the normalised ones times [`Scales::terms`]; the frames, the hand
//! pose and the Jacobian keep the real lengths.

use super::DeriveError;
use crate::model::{DhRow, Geometry, Limits, Model, Transform};

/// What the normalised swing terms are multiplied by to give the physical ones.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Scales {
    /// `‖g‖` (m/s²): the derivation uses the direction of gravity.
    pub gravity: f64,
    /// The power of two the masses are divided by (kg).
    pub mass: f64,
    /// The power of two the lengths are divided by (m).
    pub length: f64,
}

impl Scales {
    /// The factor from the normalised first moments `s*` to the physical ones (kg m).
    pub fn moments(&self) -> f64 {
        self.mass * self.length
    }

    /// `‖g‖` times the moment scale: the factor from the normalised `u_i1`, `u_i2` and
    /// `‖s*‖ ‖g‖` to the physical ones.
    pub fn terms(&self) -> f64 {
        self.gravity * self.moments()
    }
}

/// `model` with gravity of unit length, its masses divided by [`Scales::mass`] and its
/// lengths by [`Scales::length`], and the scales; an error names the first number of
/// `model` that is not finite, gravity that is zero, or torques too large for `f64`.
pub fn normalised(model: &Model) -> Result<(Model, Scales), DeriveError> {
    check_finite(model)?;
    let (direction, gravity) = unit(model.gravity_up).ok_or(DeriveError::NoGravity)?;
    let mass = mass_scale(model.links.iter().map(|l| l.mass));
    let length = length_scale(model);
    let scales = Scales {
        gravity,
        mass,
        length,
    };
    if !scales.terms().is_finite() {
        return Err(DeriveError::Overflow {
            what: "the torques of gravity (‖g‖ times the total mass times the largest length)"
                .to_string(),
        });
    }
    let mut normalised = model.clone();
    normalised.gravity_up = direction;
    for link in &mut normalised.links {
        link.mass /= mass;
        link.com = link.com.map(|x| x / length);
        link.geometry = match link.geometry {
            Geometry::Dh(row) => Geometry::Dh(DhRow {
                a: row.a / length,
                d: row.d / length,
                ..row
            }),
            Geometry::Transform(t) => Geometry::Transform(Transform {
                translation: t.translation.map(|x| x / length),
                ..t
            }),
        };
    }
    Ok((normalised, scales))
}

/// The power of two `2^e` with `2^e ≤ L < 2^(e+1)` for the largest length `L` of the
/// links (translations, centres of mass; 1 for an arm of points).
fn length_scale(model: &Model) -> f64 {
    let largest = (model.links.iter())
        .flat_map(|l| {
            let t = l.fixed().translation;
            t.into_iter().chain(l.com)
        })
        .fold(0.0_f64, |m, x| m.max(x.abs()));
    if largest > 0.0 && largest.is_finite() {
        power_of_two(exponent(largest))
    } else {
        1.0
    }
}

/// `g / ‖g‖` and `‖g‖`, computed without overflow or underflow (the components are
/// divided by the largest first); `None` for zero.
fn unit(g: [f64; 3]) -> Option<([f64; 3], f64)> {
    let largest = g.iter().fold(0.0_f64, |m, x| m.max(x.abs()));
    if largest == 0.0 {
        return None;
    }
    let h = g.map(|x| x / largest);
    let norm = (h[0] * h[0] + h[1] * h[1] + h[2] * h[2]).sqrt();
    Some((h.map(|x| x / norm), largest * norm))
}

/// The power of two `2^e` with `2^e ≤ Σ masses < 2^(e+1)` (1 for a massless arm),
/// computed without overflow and kept within the normal exponents of `f64`.
fn mass_scale(masses: impl Iterator<Item = f64> + Clone) -> f64 {
    let largest = masses.clone().fold(0.0_f64, f64::max);
    if largest <= 0.0 {
        return 1.0;
    }
    let e = exponent(largest);
    let sum: f64 = masses.map(|m| m / power_of_two(e)).sum();
    power_of_two(e + exponent(sum))
}

/// `⌊log₂ x⌋` for a positive finite `x`, exactly (read from its bits, as the
/// reference's `frexp` does).
fn exponent(x: f64) -> i32 {
    let biased = ((x.to_bits() >> 52) & 0x7ff) as i32;
    if biased == 0 {
        // A subnormal: scaled into the normal range first.
        exponent(x * power_of_two(52)) - 52
    } else {
        biased - 1023
    }
}

/// `2^e`, `e` clamped to the normal exponents of `f64` (`−1022 ..= 1023`), exactly.
fn power_of_two(e: i32) -> f64 {
    let e = e.clamp(-1022, 1023);
    f64::from_bits(((e + 1023) as u64) << 52)
}

/// Every number of `model` finite, or an error naming the first that is not.
fn check_finite(model: &Model) -> Result<(), DeriveError> {
    let not_finite = |what: String, value: f64| DeriveError::NotFinite { what, value };
    let check =
        |what: &dyn Fn() -> String, values: &[f64]| match values.iter().find(|v| !v.is_finite()) {
            Some(&v) => Err(not_finite(what(), v)),
            None => Ok(()),
        };
    check(&|| "gravity_up".to_string(), &model.gravity_up)?;
    let base = &model.base;
    check(
        &|| "the base frame".to_string(),
        base.rotation.as_flattened(),
    )?;
    check(&|| "the base frame".to_string(), &base.translation)?;
    for (k, link) in model.links.iter().enumerate() {
        let at = |field: &str| format!("link {}'s {field}", k + 1);
        match &link.geometry {
            Geometry::Dh(row) => {
                check(&|| at("a"), &[row.a])?;
                check(&|| at("d"), &[row.d])?;
                check(&|| at("alpha"), &[row.alpha.radians()])?;
                check(&|| at("offset"), &[row.offset.radians()])?;
            }
            Geometry::Transform(t) => {
                check(&|| at("origin"), t.rotation.as_flattened())?;
                check(&|| at("origin"), &t.translation)?;
            }
        }
        check(&|| at("mass"), &[link.mass])?;
        check(&|| at("com"), &link.com)?;
        if let Some(inertia) = &link.inertia {
            check(&|| at("inertia"), inertia.as_flattened())?;
        }
        if let Limits::Range { lower, upper } = link.limits {
            check(&|| at("limits"), &[lower.radians(), upper.radians()])?;
        }
        check(&|| at("friction"), &[link.friction])?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_mass_scale_is_a_power_of_two_at_most_the_total() {
        for (masses, scale) in [
            (vec![10.0, 10.0, 10.0], 16.0),
            (vec![0.0, 0.0], 1.0),
            (vec![1e308, 1e308], 2f64.powi(1023)),
            (vec![1e-6, 1e6], 2f64.powi(19)),
            (vec![0.5], 0.5),
            (vec![31.999999999999996, 0.0], 16.0),
            (vec![32.0], 32.0),
            (vec![5e-324], 2f64.powi(-1022)),
        ] {
            assert_eq!(mass_scale(masses.into_iter()), scale);
        }
    }

    #[test]
    fn unit_gravity_does_not_overflow_or_underflow() {
        for (g, norm) in [([0.0, 9.8, 0.0], 9.8), ([0.0, 0.0, 1e-170], 1e-170)] {
            let (direction, n) = unit(g).unwrap_or(([0.0; 3], 0.0));
            assert_eq!(n, norm);
            assert_eq!(direction.iter().map(|x| x * x).sum::<f64>(), 1.0);
        }
        let (direction, n) = unit([1e300, 1e300, 0.0]).unwrap_or(([0.0; 3], 0.0));
        assert!((n / 1.414_213_562_373_095e300 - 1.0).abs() < 1e-15);
        assert!((direction[0] - std::f64::consts::FRAC_1_SQRT_2).abs() < 1e-15);
        assert_eq!(unit([0.0; 3]), None);
    }
}
