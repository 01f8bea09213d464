//! Physical plausibility of an inertia tensor: positive semi-definite, triangle inequality.
//!
//! Both conditions are on the principal moments (the eigenvalues), so a tensor with
//! products of inertia is diagonalised first (cyclic Jacobi; a diagonal tensor is left
//! untouched and its checks name `ixx`, `iyy`, `izz`).

/// Relative slack on both checks: a thin rod sits exactly on the triangle boundary
/// (`0 + 5/6 = 5/6`), and written decimals round.
const SLACK: f64 = 1e-9;

/// What is wrong with the finite, symmetric `tensor`, if anything (at most one message).
pub(crate) fn implausibility(tensor: &[[f64; 3]; 3]) -> Option<String> {
    let diagonal = tensor[0][1] == 0.0 && tensor[0][2] == 0.0 && tensor[1][2] == 0.0;
    let moments = if diagonal {
        [tensor[0][0], tensor[1][1], tensor[2][2]]
    } else {
        eigenvalues(tensor)
    };
    let scale = tensor.iter().flatten().fold(0.0_f64, |m, x| m.max(x.abs()));
    let slack = SLACK * scale;
    let names = ["ixx", "iyy", "izz"];
    if let Some(i) = (0..3).find(|&i| moments[i] < -slack) {
        return Some(if diagonal {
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
    for k in 0..3 {
        let (i, j) = ((k + 1) % 3, (k + 2) % 3);
        let (i, j) = (i.min(j), i.max(j));
        if moments[i] + moments[j] < moments[k] - slack {
            let explanation = "each moment of inertia of a rigid body is at most the sum of \
                               the other two (equal for a thin rod or a flat plate)";
            return Some(if diagonal {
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
    }
    None
}

/// Eigenvalues of a finite symmetric 3×3 matrix by cyclic Jacobi rotations.
fn eigenvalues(tensor: &[[f64; 3]; 3]) -> [f64; 3] {
    let mut a = *tensor;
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
        }
    }
    [a[0][0], a[1][1], a[2][2]]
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
        let mut moments = eigenvalues(&[[xx, xy, 0.0], [xy, yy, 0.0], [0.0, 0.0, 3.0]]);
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
}
