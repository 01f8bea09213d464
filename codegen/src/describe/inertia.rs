//! Physical plausibility of an inertia tensor: positive semi-definite, triangle inequality.
//!
//! Both conditions are on the principal moments (the eigenvalues), so a tensor with
//! products of inertia is diagonalised first (cyclic Jacobi; a diagonal tensor is left
//! untouched and its checks name `ixx`, `iyy`, `izz`).
//!
//! Files round their numbers: a tensor that misses a condition by at most [`ROUNDING`]
//! of its largest principal moment is *clamped* — the offending moment set onto the
//! boundary (a negative moment to 0, a moment above the sum of the other two to that
//! sum), the principal axes kept — and the description says what was clamped. A tensor
//! that misses by more is refused.

/// Relative slack within which a tensor is plausible as written: a thin rod sits exactly
/// on the triangle boundary (`0 + 5/6 = 5/6`), up to the rounding of the arithmetic.
const SLACK: f64 = 1e-9;

/// The rounding a file's inertia may carry, relative to its largest principal moment:
/// 1e-4, what a tensor written to four or five significant digits can miss a condition
/// by. Within it a tensor is clamped onto the boundary (with a warning); beyond, refused.
pub(crate) const ROUNDING: f64 = 1e-4;

/// A tensor checked.
#[derive(Clone, Debug, PartialEq)]
pub(crate) enum Plausible {
    /// Plausible as written.
    AsWritten,
    /// Within [`ROUNDING`] of plausible: the clamped tensor, and what was clamped.
    Clamped([[f64; 3]; 3], String),
}

/// What is wrong with the finite, symmetric `tensor`, if anything (at most one message):
/// `Ok` when plausible as written or within rounding (clamped), `Err` with the reason.
pub(crate) fn check(tensor: &[[f64; 3]; 3]) -> Result<Plausible, String> {
    let diagonal = tensor[0][1] == 0.0 && tensor[0][2] == 0.0 && tensor[1][2] == 0.0;
    let (moments, axes) = if diagonal {
        ([tensor[0][0], tensor[1][1], tensor[2][2]], IDENTITY)
    } else {
        eigen(tensor)
    };
    let largest = moments.iter().fold(0.0_f64, |m, x| m.max(x.abs()));
    let scale = tensor.iter().flatten().fold(largest, |m, x| m.max(x.abs()));
    let (slack, rounding) = (SLACK * scale, ROUNDING * scale);
    let names = ["ixx", "iyy", "izz"];
    let mut clamped = moments;
    let mut what = Vec::new();
    if let Some(i) = (0..3).find(|&i| moments[i] < -rounding) {
        return Err(if diagonal {
            format!(
                "`inertia` is not positive semi-definite: `{}` = {:?} < 0; a rigid body's \
                 moments of inertia are all >= 0",
                names[i], moments[i]
            )
        } else {
            format!(
                "`inertia` is not positive semi-definite: its principal moments are {:?}, \
                 {:?}, {:?} kg·m²; a rigid body's are all >= 0",
                moments[0], moments[1], moments[2]
            )
        });
    }
    for i in (0..3).filter(|&i| moments[i] < -slack) {
        clamped[i] = 0.0;
        what.push(format!(
            "a principal moment of {:.3e} kg·m² to 0",
            moments[i]
        ));
    }
    for k in 0..3 {
        let (i, j) = ((k + 1) % 3, (k + 2) % 3);
        let (i, j) = (i.min(j), i.max(j));
        let deficit = clamped[k] - (clamped[i] + clamped[j]);
        if deficit <= slack {
            continue;
        }
        if deficit > rounding {
            let explanation = "each moment of inertia of a rigid body is at most the sum of \
                               the other two (equal for a thin rod or a flat plate)";
            return Err(if diagonal {
                format!(
                    "`inertia` violates the triangle inequality: {} + {} = {:?} < {} = {:?}; {}",
                    names[i],
                    names[j],
                    moments[i] + moments[j],
                    names[k],
                    moments[k],
                    explanation
                )
            } else {
                format!(
                    "`inertia` violates the triangle inequality: its principal moments are \
                     {:?}, {:?}, {:?} kg·m²; {}",
                    moments[0], moments[1], moments[2], explanation
                )
            });
        }
        what.push(format!(
            "a principal moment of {:.6e} kg·m² to the sum of the other two, {:.6e}",
            clamped[k],
            clamped[i] + clamped[j]
        ));
        clamped[k] = clamped[i] + clamped[j];
    }
    if what.is_empty() {
        return Ok(Plausible::AsWritten);
    }
    let tensor: [[f64; 3]; 3] = core::array::from_fn(|r| {
        core::array::from_fn(|c| (0..3).map(|k| axes[r][k] * clamped[k] * axes[c][k]).sum())
    });
    let message = format!(
        "`inertia` misses plausibility by at most the rounding a file carries ({ROUNDING:e} of \
         its largest principal moment): clamped {}",
        what.join(" and ")
    );
    Ok(Plausible::Clamped(tensor, message))
}

/// What is wrong with the finite, symmetric `tensor` beyond rounding, if anything.
#[cfg(test)]
pub(crate) fn implausibility(tensor: &[[f64; 3]; 3]) -> Option<String> {
    check(tensor).err()
}

const IDENTITY: [[f64; 3]; 3] = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];

/// Eigenvalues of a finite symmetric 3×3 matrix and its eigenvectors (the columns of the
/// second matrix), by cyclic Jacobi rotations.
fn eigen(tensor: &[[f64; 3]; 3]) -> ([f64; 3], [[f64; 3]; 3]) {
    let mut a = *tensor;
    let mut v = IDENTITY;
    let size = a.iter().flatten().fold(0.0_f64, |m, x| m.max(x.abs()));
    for _sweep in 0..64 {
        let off = a[0][1].abs() + a[0][2].abs() + a[1][2].abs();
        if off <= f64::EPSILON * 1e-3 * size {
            break;
        }
        for (p, q) in [(0, 1), (0, 2), (1, 2)] {
            if a[p][q] == 0.0 {
                continue;
            }
            // The rotation that zeroes a[p][q] (Numerical Recipes' stable form).
            let theta = (a[q][q] - a[p][p]) / (2.0 * a[p][q]);
            let t = theta.signum() / (theta.abs() + (theta * theta + 1.0).sqrt());
            let c = 1.0 / (t * t + 1.0).sqrt();
            let s = t * c;
            for row in &mut a {
                let (kp, kq) = (row[p], row[q]);
                row[p] = c * kp - s * kq;
                row[q] = s * kp + c * kq;
            }
            for k in 0..3 {
                let (pk, qk) = (a[p][k], a[q][k]);
                a[p][k] = c * pk - s * qk;
                a[q][k] = s * pk + c * qk;
            }
            for row in &mut v {
                let (kp, kq) = (row[p], row[q]);
                row[p] = c * kp - s * kq;
                row[q] = s * kp + c * kq;
            }
        }
    }
    ([a[0][0], a[1][1], a[2][2]], v)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn jacobi_finds_the_principal_moments_of_a_rotated_box() {
        // diag(1, 2, 3) rotated 30° about z.
        let (c, s) = (30_f64.to_radians().cos(), 30_f64.to_radians().sin());
        let xx = c * c * 1.0 + s * s * 2.0;
        let yy = s * s * 1.0 + c * c * 2.0;
        let xy = c * s * (1.0 - 2.0);
        let (mut moments, _) = eigen(&[[xx, xy, 0.0], [xy, yy, 0.0], [0.0, 0.0, 3.0]]);
        moments.sort_by(f64::total_cmp);
        for (found, expected) in moments.iter().zip([1.0, 2.0, 3.0]) {
            assert!((found - expected).abs() < 1e-12, "{moments:?}");
        }
    }

    #[test]
    fn thin_rod_is_plausible() {
        let rod = [
            [0.0, 0.0, 0.0],
            [0.0, 0.8333333333333334, 0.0],
            [0.0, 0.0, 0.8333333333333334],
        ];
        assert_eq!(implausibility(&rod), None);
    }

    #[test]
    fn off_diagonal_tensor_that_is_indefinite_is_rejected() {
        let tensor = [[1.0, 2.0, 0.0], [2.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
        let message = implausibility(&tensor).unwrap_or_default();
        assert!(message.contains("not positive semi-definite"), "{message}");
    }

    #[test]
    fn rounding_is_clamped_and_said() {
        // A box's tensor rotated 30° about z whose smallest moment rounded to -1e-7 of 1.
        let (c, s) = (30_f64.to_radians().cos(), 30_f64.to_radians().sin());
        let m = [-1e-7, 1.0, 1.0];
        let xx = c * c * m[0] + s * s * m[1];
        let yy = s * s * m[0] + c * c * m[1];
        let xy = c * s * (m[0] - m[1]);
        let tensor = [[xx, xy, 0.0], [xy, yy, 0.0], [0.0, 0.0, m[2]]];
        let Ok(Plausible::Clamped(clamped, message)) = check(&tensor) else {
            panic!("{:?}", check(&tensor));
        };
        assert!(message.contains("to 0"), "{message}");
        let (mut moments, _) = eigen(&clamped);
        moments.sort_by(f64::total_cmp);
        assert!(
            moments[0].abs() < 1e-12 && (moments[1] - 1.0).abs() < 1e-12,
            "{moments:?}"
        );
        // Beyond rounding: refused.
        let tensor = [[-1e-3, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
        assert!(check(&tensor).is_err());
        // A triangle deficit within rounding: the largest moment set to the sum.
        let tensor = [[0.5, 0.0, 0.0], [0.0, 0.5, 0.0], [0.0, 0.0, 1.00005]];
        let Ok(Plausible::Clamped(clamped, _)) = check(&tensor) else {
            panic!("{:?}", check(&tensor));
        };
        assert!((clamped[2][2] - 1.0).abs() < 1e-15, "{clamped:?}");
    }
}
