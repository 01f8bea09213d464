//! Weighted minimum-norm joint rates (Eqs. 18, 21, 25) and the one-dimensional solutions
//! of the mode switches (Eqs. 29 and 32).

use nalgebra::{Cholesky, Const, SMatrix, SVector, SymmetricEigen};

use super::{FailureError, Weight};
use crate::swing::Gradient;

/// Which part of the hand's motion a task prescribes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Task {
    /// Hand position only (rows 1–3 of the Jacobian).
    Position,
    /// Position and orientation (all six rows).
    Pose,
}

/// Task dimensions (1 to 6 rows) whose `J W⁻¹ Jᵀ` can be decomposed: nalgebra's
/// symmetric eigen-decomposition for each concrete size.
pub trait TaskRows<const M: usize> {
    /// Eigenvalues and eigenvectors (columns) of a symmetric matrix.
    fn symmetric_eigen(m: SMatrix<f64, M, M>) -> (SVector<f64, M>, SMatrix<f64, M, M>);
}

macro_rules! task_rows {
    ($($m:literal),*) => {$(
        impl TaskRows<$m> for Const<$m> {
            fn symmetric_eigen(m: SMatrix<f64, $m, $m>) -> (SVector<f64, $m>, SMatrix<f64, $m, $m>) {
                let eigen = SymmetricEigen::new(m);
                (eigen.eigenvalues, eigen.eigenvectors)
            }
        }
    )*};
}

task_rows!(1, 2, 3, 4, 5, 6);

/// Eigenvalues of `J W⁻¹ Jᵀ` below this fraction of the largest count as zero.
const RANK_TOLERANCE: f64 = 1e-12;

/// The Cholesky factor of a symmetric positive-definite `W`.
fn factor<const N: usize>(weight: &Weight<N>) -> Result<Cholesky<f64, Const<N>>, FailureError> {
    let scale = weight.abs().max();
    if !(scale.is_finite() && scale > 0.0)
        || (weight - weight.transpose()).abs().max() > 1e-12 * scale
    {
        return Err(FailureError::IndefiniteWeight);
    }
    Cholesky::new(*weight).ok_or(FailureError::IndefiniteWeight)
}

/// The joint rates `q̇` of least `q̇ᵀ W q̇` with `J q̇ = ẋ` (Eq. 18 with Eq. 19's metric),
/// plus, with `null`, that motion's projection onto the null space of `J` (in `W`'s
/// metric). Directions `J` cannot move in are dropped (its rank may be below `M`); a
/// request that needs one of them is [`FailureError::RankDeficient`].
pub fn weighted_min_norm<const M: usize, const N: usize>(
    jacobian: &SMatrix<f64, M, N>,
    weight: &Weight<N>,
    xdot: &SVector<f64, M>,
    null: Option<&SVector<f64, N>>,
) -> Result<SVector<f64, N>, FailureError>
where
    Const<M>: TaskRows<M>,
{
    let chol = factor(weight)?;
    let w_inv_jt: SMatrix<f64, N, M> = chol.solve(&jacobian.transpose());
    let gram: SMatrix<f64, M, M> = jacobian * w_inv_jt;
    let gram = (gram + gram.transpose()) * 0.5;
    let (eigenvalues, eigenvectors) = <Const<M> as TaskRows<M>>::symmetric_eigen(gram);
    let largest = eigenvalues.iter().fold(0.0f64, |m, &v| m.max(v.abs()));
    let pseudo_inverse = |v: &SVector<f64, M>| -> SVector<f64, M> {
        let projected = eigenvectors.transpose() * v;
        let scaled = projected.zip_map(&eigenvalues, |p, lambda| {
            if largest > 0.0 && lambda > RANK_TOLERANCE * largest {
                p / lambda
            } else {
                0.0
            }
        });
        eigenvectors * scaled
    };
    let mut rates = w_inv_jt * pseudo_inverse(xdot);
    let residual = (jacobian * rates - xdot).norm();
    if residual > 1e-9 * (1.0 + xdot.norm()) {
        return Err(FailureError::RankDeficient { residual });
    }
    if let Some(z) = null {
        rates += z - w_inv_jt * pseudo_inverse(&(jacobian * z));
    }
    Ok(rates)
}

/// `W⁻¹ g / (gᵀ W⁻¹ g)`: the least-`W` rates that change `gᵀ q` at unit speed.
fn unit_rates<const N: usize>(
    weight: &Weight<N>,
    gradient: &Gradient<N>,
) -> Result<SVector<f64, N>, FailureError> {
    let chol = factor(weight)?;
    let w_inv_g = chol.solve(gradient);
    let denominator = gradient.dot(&w_inv_g);
    let scale = gradient.norm();
    let usable = scale > 1e-12 && denominator > 0.0;
    if !usable {
        return Err(FailureError::ZeroReducedGradient);
    }
    Ok(w_inv_g / denominator)
}

/// Eq. 29: healthy rates `ⁱq̇` changing a locked joint's swing angle at `swing_rate`, from
/// `ⁱW` and `ⁱ∇θ̂_i` (both reduced, see [`super::locked_weight`]).
pub fn rates_for_swing_rate<const N: usize>(
    locked_weight: &Weight<N>,
    reduced_gradient: &Gradient<N>,
    swing_rate: f64,
) -> Result<SVector<f64, N>, FailureError> {
    Ok(unit_rates(locked_weight, reduced_gradient)? * swing_rate)
}

/// Eq. 32: healthy rates `ⁱq̇` moving a free-swinging joint at `joint_rate`, from `ⁱŴ`
/// (Eq. 27) and `ⁱ∇θ̂_i`.
pub fn rates_for_joint_rate<const N: usize>(
    free_weight: &Weight<N>,
    reduced_gradient: &Gradient<N>,
    joint_rate: f64,
) -> Result<SVector<f64, N>, FailureError> {
    Ok(unit_rates(free_weight, reduced_gradient)? * joint_rate)
}
