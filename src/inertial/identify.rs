//! Identification of the links' inertial parameters from static poses: the holding torque
//! is linear in every link's mass and first moment (`g(q) = Y(q) · π`,
//! [`gravity_regressor`]), so measured torques `τ` at rest at configurations `q` give `π`
//! by linear least squares. The fit is the smallest change of the description's `π₀` that
//! explains the measurements (`π = π₀ + Y⁺ (τ − Y π₀)`, by the singular value
//! decomposition of the stacked regressor), so what the poses cannot tell apart — the
//! regressor's null space, reported by name — keeps the description's values. The swing
//! angles depend on `π` only through the gravity torques, so they are identified as well
//! as the torques are, whatever the null space holds.
//!
//! Parameters are named `link{i}_mass` and `link{i}_moment.x|y|z`, the first moment
//! `link{i}_mass · link{i}_com.x` in frame `i`. A payload, if one is held, is taken as
//! known (its columns are link `N`'s: only their sum could be identified).

use nalgebra::{DMatrix, DVector};

use super::Inertials;
use crate::admissible::{MAX_MASS, MIN_MASS};
use crate::chain::ChainError;
use crate::dynamics::{DynamicsError, GravityRegressor, JointVector, gravity_regressor, moments};
use crate::joint::Joint;
use crate::parameter::ParameterError;
use crate::traits::Config;

/// The most poses one fit reads.
pub const MAX_POSES: usize = 20_000;

/// One measurement: the arm at rest at `q`, its actuators holding it with `tau`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StaticPose<const N: usize> {
    /// The configuration (rad).
    pub q: Config<N>,
    /// The joint torques holding it (N·m).
    pub tau: JointVector<N>,
}

/// How singular values are told from zero.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct IdentifyOptions {
    /// A singular value below this fraction of the largest is zero (1e-15 to 1e-2).
    pub rank_tolerance: f64,
}

impl Default for IdentifyOptions {
    fn default() -> Self {
        IdentifyOptions {
            rank_tolerance: 1e-9,
        }
    }
}

/// Why no fit was made.
#[derive(Clone, Copy, Debug, PartialEq, thiserror::Error)]
pub enum IdentifyError {
    /// The description's chain is outside the admissible ranges.
    #[error(transparent)]
    Chain(#[from] ChainError),
    /// An option, or the number of poses, is out of range.
    #[error(transparent)]
    Parameter(#[from] ParameterError),
    /// A pose's numbers are not finite.
    #[error("pose {pose}: {source}")]
    Pose {
        /// The pose, from 1.
        pose: usize,
        /// What is wrong.
        source: DynamicsError,
    },
    /// A pose's torque is not finite.
    #[error("pose {pose}: the torque of joint {joint} is not finite")]
    Torque {
        /// The pose, from 1.
        pose: usize,
        /// The joint, from 1.
        joint: usize,
    },
    /// The fit gives a link a mass no arm can have: the poses do not fit this arm.
    #[error(
        "the fit gives link {link} the mass {mass:.6e} kg, outside 1e-6 to 1e6 kg: the poses do not fit this arm, or too few of them see the link"
    )]
    Mass {
        /// The link, from 1.
        link: usize,
        /// The fitted mass (kg).
        mass: f64,
    },
    /// The singular value decomposition did not converge.
    #[error("the least-squares fit did not converge")]
    NoConvergence,
}

/// One direction of the regressor's null space: a combination of the parameters that no
/// static torque measures, as `(name, coefficient)` pairs, the first coefficient 1.
#[derive(Clone, Debug, PartialEq)]
pub struct Combination {
    /// The terms, in parameter order.
    pub terms: Vec<(String, f64)>,
}

impl core::fmt::Display for Combination {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        for (k, (name, coefficient)) in self.terms.iter().enumerate() {
            let sign = if *coefficient < 0.0 { "−" } else { "+" };
            let magnitude = coefficient.abs();
            match (k, (magnitude - 1.0).abs() < 1e-12) {
                (0, true) if *coefficient > 0.0 => write!(f, "{name}")?,
                (0, _) => write!(
                    f,
                    "{}{magnitude:.6}·{name}",
                    if *coefficient < 0.0 { "−" } else { "" }
                )?,
                (_, true) => write!(f, " {sign} {name}")?,
                (_, false) => write!(f, " {sign} {magnitude:.6}·{name}")?,
            }
        }
        Ok(())
    }
}

/// The fit.
#[derive(Clone, Debug, PartialEq)]
pub struct Identified<const N: usize> {
    /// The corrected arm (the payload as given).
    pub inertials: Inertials<N>,
    /// The fitted `π`, link by link.
    pub parameters: Vec<f64>,
    /// Their names, in the same order.
    pub names: Vec<String>,
    /// The rank of the stacked regressor (of `4 N` parameters).
    pub rank: usize,
    /// The combinations the poses cannot measure, one per missing rank.
    pub null_space: Vec<Combination>,
    /// The root mean square torque residual before the fit (the description's `π₀`, N·m).
    pub prior_rms: f64,
    /// The same after the fit (N·m).
    pub residual_rms: f64,
    /// The torque noise the residual implies, `rms · √(n / (n − rank))` (N·m).
    pub noise: f64,
    /// `(YᵀY)⁺`, row-major, `4 N × 4 N`: the covariance of `π` per unit torque variance.
    spread: DMatrix<f64>,
}

/// The names of the `4 N` parameters, link by link.
pub fn parameter_names<const N: usize>() -> Vec<String> {
    Joint::<N>::all()
        .flat_map(|link| {
            let i = link.number();
            [
                format!("link{i}_mass"),
                format!("link{i}_moment.x"),
                format!("link{i}_moment.y"),
                format!("link{i}_moment.z"),
            ]
        })
        .collect()
}

/// The rows of `Y(q)` as a `N × 4 N` block.
fn block<const N: usize>(regressor: &GravityRegressor<N>) -> DMatrix<f64> {
    let mut rows = DMatrix::zeros(N, 4 * N);
    for (l, link) in regressor.links.iter().enumerate() {
        for (i, row) in link.iter().enumerate() {
            for (k, y) in row.iter().enumerate() {
                rows[(i, 4 * l + k)] = *y;
            }
        }
    }
    rows
}

/// Fits the links' `π` of `prior` to `poses` (1 to [`MAX_POSES`], every number finite).
pub fn identify<const N: usize>(
    prior: &Inertials<N>,
    poses: &[StaticPose<N>],
    options: &IdentifyOptions,
) -> Result<Identified<N>, IdentifyError> {
    prior.loaded().check()?;
    prior.payload.check()?;
    ParameterError::count(
        "identify poses",
        poses.len(),
        (1, MAX_POSES),
        "1 to 20000 poses",
    )?;
    ParameterError::within(
        "IdentifyOptions::rank_tolerance",
        options.rank_tolerance,
        (1e-15, 1e-2),
        "from 1e-15 to 1e-2",
    )?;
    let (rows, columns) = (N * poses.len(), 4 * N);
    let mut a = DMatrix::zeros(rows, columns);
    let mut b = DVector::zeros(rows);
    let pi0 = DVector::from_iterator(
        columns,
        prior
            .chain
            .links
            .iter()
            .flat_map(|l| moments(l.mass, l.com)),
    );
    for (p, pose) in poses.iter().enumerate() {
        if let Some(joint) = Joint::<N>::all().find(|j| !j.entry(&pose.tau).is_finite()) {
            return Err(IdentifyError::Torque {
                pose: p + 1,
                joint: joint.number(),
            });
        }
        let regressor =
            gravity_regressor(&prior.chain, &pose.q).map_err(|source| IdentifyError::Pose {
                pose: p + 1,
                source,
            })?;
        // The payload is known: its torque is taken off the measurement.
        let held = regressor.torques(&zero_links(&prior.chain), &prior.payload);
        let y = block(&regressor);
        a.view_mut((N * p, 0), (N, columns)).copy_from(&y);
        for i in 0..N {
            b[N * p + i] = pose.tau[i] - held[i];
        }
    }
    let residual0 = &b - &a * &pi0;
    let svd = a
        .clone()
        .try_svd(true, true, f64::EPSILON, 10_000)
        .ok_or(IdentifyError::NoConvergence)?;
    let (u, v_t) = match (&svd.u, &svd.v_t) {
        (Some(u), Some(v_t)) => (u, v_t),
        _ => return Err(IdentifyError::NoConvergence),
    };
    let largest = svd.singular_values.max();
    let cut = options.rank_tolerance * largest;
    let mut delta = DVector::zeros(columns);
    let mut spread = DMatrix::zeros(columns, columns);
    let mut rank = 0;
    let mut null = Vec::new();
    for (k, sigma) in svd.singular_values.iter().enumerate() {
        let v = v_t.row(k).transpose();
        if *sigma > cut && *sigma > 0.0 {
            rank += 1;
            let coefficient = u.column(k).dot(&residual0) / sigma;
            delta += &v * coefficient;
            spread += &v * v.transpose() / (sigma * sigma);
        } else {
            null.push(v);
        }
    }
    // Columns beyond the rows (fewer rows than parameters) are null too.
    for k in svd.singular_values.len()..columns {
        null.push(v_t.row(k).transpose());
    }
    let pi = &pi0 + &delta;
    let residual = &b - &a * &pi;
    let rms = |r: &DVector<f64>| (r.norm_squared() / rows as f64).sqrt();
    let names = parameter_names::<N>();
    let inertials = corrected(prior, &pi)?;
    inertials.loaded().check()?;
    let dof = rows.saturating_sub(rank).max(1) as f64;
    Ok(Identified {
        inertials,
        parameters: pi.iter().copied().collect(),
        null_space: readable(&null, columns, &names),
        names,
        rank,
        prior_rms: rms(&residual0),
        residual_rms: rms(&residual),
        noise: (residual.norm_squared() / dof).sqrt(),
        spread,
    })
}

/// `chain` with every link's mass zero: what [`GravityRegressor::torques`] needs to
/// give the payload's torque alone.
fn zero_links<const N: usize>(chain: &crate::chain::Chain<N>) -> crate::chain::Chain<N> {
    let mut chain = *chain;
    for link in &mut chain.links {
        link.mass = 0.0;
    }
    chain
}

/// The arm with `pi`'s masses and centres of mass.
fn corrected<const N: usize>(
    prior: &Inertials<N>,
    pi: &DVector<f64>,
) -> Result<Inertials<N>, IdentifyError> {
    let mut arm = *prior;
    for (l, link) in arm.chain.links.iter_mut().enumerate() {
        let mass = pi[4 * l];
        let moment = [pi[4 * l + 1], pi[4 * l + 2], pi[4 * l + 3]];
        // A mass of zero stays zero only if its moments are; else it must be admissible.
        let negligible = mass.abs() < MIN_MASS && moment.iter().all(|m| m.abs() < MIN_MASS * 1e-3);
        if negligible && link.mass == 0.0 {
            link.com = [0.0; 3];
            continue;
        }
        if !(MIN_MASS..=MAX_MASS).contains(&mass) {
            return Err(IdentifyError::Mass { link: l + 1, mass });
        }
        link.mass = mass;
        link.com = moment.map(|m| m / mass);
    }
    Ok(arm)
}

/// The null space as combinations that read: the basis in reduced row echelon form, so
/// each starts with its own parameter (coefficient 1) that no other one has.
fn readable(null: &[DVector<f64>], columns: usize, names: &[String]) -> Vec<Combination> {
    if null.is_empty() {
        return Vec::new();
    }
    let mut m = DMatrix::from_fn(null.len(), columns, |r, c| null[r][c]);
    let mut lead = 0;
    let mut pivot_row = 0;
    while pivot_row < m.nrows() && lead < columns {
        let (best, value) = (pivot_row..m.nrows())
            .map(|r| (r, m[(r, lead)].abs()))
            .fold((pivot_row, -1.0), |a, b| if b.1 > a.1 { b } else { a });
        if value < 1e-9 {
            lead += 1;
            continue;
        }
        m.swap_rows(pivot_row, best);
        let p = m[(pivot_row, lead)];
        for c in 0..columns {
            m[(pivot_row, c)] /= p;
        }
        for r in 0..m.nrows() {
            if r != pivot_row {
                let f = m[(r, lead)];
                if f != 0.0 {
                    for c in 0..columns {
                        let x = m[(pivot_row, c)];
                        m[(r, c)] -= f * x;
                    }
                }
            }
        }
        pivot_row += 1;
        lead += 1;
    }
    (0..pivot_row)
        .map(|r| Combination {
            terms: (0..columns)
                .filter(|&c| m[(r, c)].abs() > 1e-9)
                .map(|c| (names[c].clone(), m[(r, c)]))
                .collect(),
        })
        .collect()
}

impl<const N: usize> Identified<N> {
    /// The standard deviation of the identified holding torque of every joint at `q` per
    /// unit standard deviation of the measured torques: `√(yᵢᵀ (YᵀY)⁺ yᵢ)`, `yᵢ` joint
    /// `i`'s row of `Y(q)`. Times the measurements' noise it is the accuracy they allow.
    pub fn torque_spread(&self, q: &Config<N>) -> Result<JointVector<N>, DynamicsError> {
        let y = block(&gravity_regressor(&self.inertials.chain, q)?);
        Ok(JointVector::from_fn(|i, _| {
            let row = y.row(i);
            (row * &self.spread * row.transpose())[(0, 0)]
                .max(0.0)
                .sqrt()
        }))
    }
}
