//! Shared by the benchmarks.

use swingarm::{Config, JointLimits};

/// A configuration inside the limits, away from any degeneracy.
pub(crate) fn middle<const N: usize>(limits: &[JointLimits; N]) -> Config<N> {
    Config::from_fn(|k, _| match limits[k] {
        JointLimits::Free => 0.3 + 0.2 * k as f64,
        JointLimits::Range { lower, upper } => lower + (upper - lower) * (0.3 + 0.05 * k as f64),
    })
}
