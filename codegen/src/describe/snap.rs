//! Snapping: reading numbers that a vendor rounded (`rpy="1.5708"`, `rpy="3.14159"`,
//! `axis="0 0.0000001 1"`) as the quarter turns and coordinate axes they stand for.
//!
//! Snapping is asked for, never guessed: `snap = 1e-4` in a TOML description that points
//! to a URDF, or `--snap 1e-4` on the command line. With a tolerance `TOL`,
//!
//! - an angle within `TOL` rad of a multiple of π/2 is read as that multiple, exactly
//!   (cosine and sine exactly 0 and ±1, so whole terms vanish from the derived code);
//! - a joint axis whose direction is within `TOL` rad of a coordinate axis (its other two
//!   components have a norm of at most `TOL`) is read as that axis.
//!
//! Every snap is counted, and the description reports one summary ([`Snapped`]) with the
//! counts and the largest change, instead of one warning per number. `TOL` is at most
//! [`MAX_SNAP`]: a larger tolerance would move geometry that is meant.

use std::fmt;

use crate::angle::Angle;

/// The largest snapping tolerance accepted (rad): 0.01 rad (0.57°), more than any
/// rounding of a written decimal and less than any intended offset of a real arm.
pub const MAX_SNAP: f64 = 1e-2;

/// A snapping tolerance, checked: `0 < tolerance <= MAX_SNAP`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Snap(f64);

impl Snap {
    /// The tolerance `tolerance` (rad), or why it is refused.
    pub fn new(tolerance: f64) -> Result<Snap, String> {
        if tolerance.is_finite() && tolerance > 0.0 && tolerance <= MAX_SNAP {
            Ok(Snap(tolerance))
        } else {
            Err(format!(
                "a snapping tolerance is a number of radians above 0 and at most {MAX_SNAP} \
                 (e.g. 1e-4 for angles written to four decimals); {tolerance} is not"
            ))
        }
    }

    /// The tolerance (rad).
    pub fn tolerance(self) -> f64 {
        self.0
    }

    /// `x` (rad) as the exact multiple of π/2 within the tolerance, if there is one, with
    /// the change; `None` when no multiple is that close (or `x` is already one).
    pub fn angle(self, x: f64) -> Option<(Angle, f64)> {
        let k = (x / core::f64::consts::FRAC_PI_2).round();
        // Angles a description admits are within a few turns; |k| <= 64 keeps the cast exact.
        if !k.is_finite() || k.abs() > 64.0 {
            return None;
        }
        let exact = Angle::pi_rational(k as i64, 2)?;
        let change = (x - exact.radians()).abs();
        (change <= self.0).then_some((exact, change))
    }

    /// The unit `axis` as the coordinate axis within the tolerance, if there is one, with
    /// the angle between them; `None` when none is that close.
    pub fn axis(self, axis: [f64; 3]) -> Option<([f64; 3], f64)> {
        let k = (0..3).max_by(|&a, &b| axis[a].abs().total_cmp(&axis[b].abs()))?;
        let off: f64 = (0..3)
            .filter(|&c| c != k)
            .map(|c| axis[c] * axis[c])
            .sum::<f64>()
            .sqrt();
        if off == 0.0 || off > self.0 {
            return None;
        }
        let mut snapped = [0.0; 3];
        snapped[k] = axis[k].signum();
        Some((snapped, off.asin()))
    }
}

/// What snapping changed in one description: counts and the largest change of each kind.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Snapped {
    /// The tolerance applied (rad).
    pub tolerance: f64,
    /// Angles read as multiples of π/2.
    pub angles: usize,
    /// The largest change of an angle (rad).
    pub largest_angle: f64,
    /// Joint axes read as coordinate axes.
    pub axes: usize,
    /// The largest angle between an axis as written and as read (rad).
    pub largest_axis: f64,
}

impl Snapped {
    /// Nothing snapped yet under `snap`.
    pub fn under(snap: Snap) -> Snapped {
        Snapped {
            tolerance: snap.tolerance(),
            ..Snapped::default()
        }
    }

    /// Counts a snapped angle that changed by `change`.
    pub fn angle(&mut self, change: f64) {
        self.angles += 1;
        self.largest_angle = self.largest_angle.max(change);
    }

    /// Counts a snapped axis that turned by `change`.
    pub fn axis(&mut self, change: f64) {
        self.axes += 1;
        self.largest_axis = self.largest_axis.max(change);
    }
}

impl fmt::Display for Snapped {
    /// `snapped 14 angles to multiples of π/2 (by at most 3.7e-6 rad) and 0 axes (within
    /// 1e-4 rad)`.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let plural =
            |n: usize, one: &str, many: &str| format!("{n} {}", if n == 1 { one } else { many });
        write!(
            f,
            "snapped {} to multiples of π/2",
            plural(self.angles, "angle", "angles")
        )?;
        if self.angles > 0 {
            write!(f, " (by at most {:.1e} rad)", self.largest_angle)?;
        }
        write!(
            f,
            " and {} to coordinate axes",
            plural(self.axes, "joint axis", "joint axes")
        )?;
        if self.axes > 0 {
            write!(f, " (by at most {:.1e} rad)", self.largest_axis)?;
        }
        write!(f, ", within the tolerance {:e} rad", self.tolerance)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn snap(tolerance: f64) -> Snap {
        Snap::new(tolerance).unwrap_or(Snap(MAX_SNAP))
    }

    #[test]
    #[allow(
        clippy::approx_constant,
        reason = "the rounded quarter turns vendors write are the point"
    )]
    fn rounded_quarter_turns_snap_and_others_do_not() {
        let s = snap(1e-4);
        let cases = [
            (1.5708, Some(1)),
            (-1.5708, Some(-1)),
            (3.14159, Some(2)),
            (-3.1416, Some(-2)),
            (4.71239, Some(3)),
            (0.00005, Some(0)),
            (1.57, None),
            (0.3, None),
        ];
        for (x, quarter_turns) in cases {
            let found = s.angle(x).map(|(a, _)| a);
            let expected = quarter_turns.and_then(|k| Angle::pi_rational(k, 2));
            assert_eq!(found, expected, "{x}");
        }
    }

    #[test]
    fn nearly_coordinate_axes_snap() {
        let s = snap(1e-4);
        let tilted = [0.0, 2e-5, -(1.0f64 - 4e-10).sqrt()];
        let (axis, change) = s.axis(tilted).unwrap_or(([9.0; 3], 9.0));
        assert_eq!(axis, [0.0, 0.0, -1.0]);
        assert!((change - 2e-5).abs() < 1e-12, "{change}");
        assert_eq!(
            s.axis([0.0, 0.0, 1.0]),
            None,
            "an exact axis is not counted"
        );
        assert_eq!(s.axis([0.6, 0.8, 0.0]), None);
    }

    #[test]
    fn tolerances_outside_the_range_are_refused() {
        for bad in [0.0, -1e-4, 0.1, f64::NAN, f64::INFINITY] {
            assert!(Snap::new(bad).is_err(), "{bad}");
        }
        assert!(Snap::new(MAX_SNAP).is_ok());
    }

    #[test]
    fn the_summary_counts_and_names_the_largest_change() {
        let mut snapped = Snapped::under(snap(1e-4));
        snapped.angle(3.7e-6);
        snapped.angle(1e-6);
        assert_eq!(
            snapped.to_string(),
            "snapped 2 angles to multiples of π/2 (by at most 3.7e-6 rad) and 0 joint axes \
             to coordinate axes, within the tolerance 1e-4 rad"
        );
    }
}
