//! A joint-space trajectory through sampled configurations: a clamped cubic spline (rest
//! to rest), so a controller gets positions, velocities and accelerations between the
//! samples of a [`Tracer`](crate::trajectory::Tracer).

use super::{DynamicsError, JointVector};
use crate::parameter::ParameterError;
use crate::traits::Config;
use crate::trajectory::Sample;

/// A C² cubic spline through `(t_k, q_k)` with zero velocity at both ends, held at the
/// first configuration before `t_0` and at the last after `t_n`.
///
/// Clamped, not natural: the trajectories of Sec. 6.1.3 start and stop at rest but
/// accelerate at once (the trapezoid's speed-up), so the end velocities are known (zero)
/// and the end accelerations are not.
#[derive(Clone, Debug, PartialEq)]
pub struct JointSpline<const N: usize> {
    times: Vec<f64>,
    values: Vec<Config<N>>,
    /// Second derivatives at the knots.
    curvature: Vec<JointVector<N>>,
}

impl<const N: usize> JointSpline<N> {
    /// The spline through `samples` (as a [`Tracer`](crate::trajectory::Tracer) gives
    /// them).
    pub fn from_samples(samples: &[Sample<N>]) -> Result<Self, DynamicsError> {
        let times: Vec<f64> = samples.iter().map(|s| s.t).collect();
        let values: Vec<Config<N>> = samples.iter().map(|s| s.q).collect();
        JointSpline::new(times, values)
    }

    /// The spline through `values[k]` at `times[k]`: at least two knots, strictly
    /// increasing finite times, finite values.
    pub fn new(times: Vec<f64>, values: Vec<Config<N>>) -> Result<Self, DynamicsError> {
        let increasing = times.windows(2).all(|w| w[0] < w[1]);
        if times.len() < 2 || times.len() != values.len() || !increasing {
            return Err(DynamicsError::Parameter(ParameterError {
                name: "JointSpline::new times",
                value: times.len() as f64,
                admissible: "two or more samples at increasing times, one per value",
            }));
        }
        if !times.iter().all(|t| t.is_finite())
            || !values.iter().all(|q| q.iter().all(|x| x.is_finite()))
        {
            return Err(DynamicsError::NonFinite {
                what: "a trajectory sample",
            });
        }
        let curvature = clamped_curvature(&times, &values);
        if !curvature.iter().all(|m| m.iter().all(|x| x.is_finite())) {
            return Err(DynamicsError::NonFinite {
                what: "the spline's curvature (samples too close in time)",
            });
        }
        Ok(JointSpline {
            times,
            values,
            curvature,
        })
    }

    /// When the trajectory starts (s).
    pub fn start(&self) -> f64 {
        self.times[0]
    }

    /// When the trajectory stops (s).
    pub fn end(&self) -> f64 {
        self.times[self.times.len() - 1]
    }

    /// The last configuration, where the trajectory stops.
    pub fn stop(&self) -> Config<N> {
        self.values[self.values.len() - 1]
    }

    /// Position, velocity and acceleration at `t`: the spline's on `[t_0, t_n]`, ends
    /// included (so the acceleration there is the spline's, not the hold's zero), the held
    /// first or last configuration at rest outside (the first for a NaN `t`).
    pub fn at(&self, t: f64) -> (Config<N>, JointVector<N>, JointVector<N>) {
        let zero = JointVector::zeros();
        if t.is_nan() || t < self.start() {
            return (self.values[0], zero, zero);
        }
        if t > self.end() {
            return (self.stop(), zero, zero);
        }
        // times[k] ≤ t ≤ times[k + 1]
        let k = self
            .times
            .partition_point(|&x| x <= t)
            .clamp(1, self.times.len() - 1)
            - 1;
        let h = self.times[k + 1] - self.times[k];
        let a = (self.times[k + 1] - t) / h;
        let b = 1.0 - a;
        let (y0, y1) = (self.values[k], self.values[k + 1]);
        let (m0, m1) = (self.curvature[k], self.curvature[k + 1]);
        let q = y0 * a + y1 * b + (m0 * (a * a * a - a) + m1 * (b * b * b - b)) * (h * h / 6.0);
        let qd = (y1 - y0) / h - m0 * ((3.0 * a * a - 1.0) * h / 6.0)
            + m1 * ((3.0 * b * b - 1.0) * h / 6.0);
        let qdd = m0 * a + m1 * b;
        (q, qd, qdd)
    }
}

/// The knots' second derivatives of the spline with zero end slopes, by the Thomas
/// algorithm on the tridiagonal system (every joint shares the matrix).
fn clamped_curvature<const N: usize>(times: &[f64], values: &[Config<N>]) -> Vec<JointVector<N>> {
    let n = times.len();
    let h: Vec<f64> = times.windows(2).map(|w| w[1] - w[0]).collect();
    let slope: Vec<JointVector<N>> = (0..n - 1)
        .map(|k| (values[k + 1] - values[k]) / h[k])
        .collect();
    // Row k: sub[k] m[k−1] + diag[k] m[k] + sup[k] m[k+1] = rhs[k].
    let row = |k: usize| -> (f64, f64, f64, JointVector<N>) {
        if k == 0 {
            (0.0, 2.0 * h[0], h[0], slope[0] * 6.0)
        } else if k == n - 1 {
            (h[k - 1], 2.0 * h[k - 1], 0.0, -slope[k - 1] * 6.0)
        } else {
            let rhs = (slope[k] - slope[k - 1]) * 6.0;
            (h[k - 1], 2.0 * (h[k - 1] + h[k]), h[k], rhs)
        }
    };
    let mut sup = Vec::with_capacity(n);
    let mut rhs = Vec::with_capacity(n);
    for k in 0..n {
        let (a, b, c, d) = row(k);
        let (previous_sup, previous_rhs) = match k {
            0 => (0.0, JointVector::zeros()),
            _ => (sup[k - 1], rhs[k - 1]),
        };
        let pivot = b - a * previous_sup;
        sup.push(c / pivot);
        rhs.push((d - previous_rhs * a) / pivot);
    }
    let mut curvature = rhs;
    for k in (0..n - 1).rev() {
        let next = curvature[k + 1];
        curvature[k] -= next * sup[k];
    }
    curvature
}
