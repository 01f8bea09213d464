//! The checks a measurement passes before the controller acts on it: finite, and
//! plausible against the last accepted one for an arm within [`SensorBounds`] (the
//! module's safe state gives each bound and why it holds).

use super::{ControlError, Measurement, SensorBounds, SensorFault};
use crate::joint::Joint;

/// `Ok` when `measured` is finite and a joint within `bounds` can reach it in one
/// `period` from `last`; else the first joint (base to hand) that cannot, with why.
pub(super) fn check<const N: usize>(
    bounds: &SensorBounds,
    period: f64,
    last: &Measurement<N>,
    measured: &Measurement<N>,
) -> Result<(), ControlError> {
    for joint in Joint::<N>::all() {
        let reading = Reading {
            q: joint.entry(&measured.q),
            qd: joint.entry(&measured.qd),
        };
        let before = Reading {
            q: joint.entry(&last.q),
            qd: joint.entry(&last.qd),
        };
        if let Some(fault) = reading.fault(&before, bounds, period) {
            return Err(ControlError::Sensor {
                joint: joint.number(),
                fault,
            });
        }
    }
    Ok(())
}

/// `Ok` when every entry of `measured` is finite.
pub(super) fn check_finite<const N: usize>(measured: &Measurement<N>) -> Result<(), ControlError> {
    for joint in Joint::<N>::all() {
        let fault = if !joint.entry(&measured.q).is_finite() {
            SensorFault::NonFiniteValue
        } else if !joint.entry(&measured.qd).is_finite() {
            SensorFault::NonFiniteRate
        } else {
            continue;
        };
        return Err(ControlError::Sensor {
            joint: joint.number(),
            fault,
        });
    }
    Ok(())
}

/// One joint's value and rate.
#[derive(Clone, Copy, Debug)]
struct Reading {
    q: f64,
    qd: f64,
}

impl Reading {
    /// What makes this reading impossible one `period` after `before`, if anything.
    fn fault(&self, before: &Reading, bounds: &SensorBounds, period: f64) -> Option<SensorFault> {
        let (v, a, r) = (
            bounds.max_rate,
            bounds.max_acceleration,
            bounds.resolution,
        );
        if !self.q.is_finite() {
            return Some(SensorFault::NonFiniteValue);
        }
        if !self.qd.is_finite() {
            return Some(SensorFault::NonFiniteRate);
        }
        if self.qd.abs() > v {
            return Some(SensorFault::TooFast {
                rate: self.qd,
                bound: v,
            });
        }
        let (change, bound) = ((self.q - before.q).abs(), v * period + r);
        if change > bound {
            return Some(SensorFault::Jump { change, bound });
        }
        // A joint comes to rest at any rate (a brake stops it), but speeds up and changes
        // its rate no faster than `a`.
        let stopped = self.qd.abs() <= a * period;
        let (change, bound) = ((self.qd - before.qd).abs(), a * period);
        if !stopped && change > bound {
            return Some(SensorFault::RateJump { change, bound });
        }
        // At `q̇` at both ends of the tick the joint covers at least `|q̇| T − a T²/4`.
        let frozen = a * period / 4.0 + r / period;
        let repeated = self.q.to_bits() == before.q.to_bits()
            && self.qd.to_bits() == before.qd.to_bits();
        if repeated && self.qd.abs() > frozen {
            return Some(SensorFault::Frozen {
                rate: self.qd,
                bound: frozen,
            });
        }
        None
    }
}
