//! The release experiment of Sec. 2.3 (Fig. 3): one joint let go from an offset `ε_0`
//! with the other joints held, simulated with the full nonlinear Eq. 9 and, beside it,
//! with the linear model of Eq. 12.

use super::settle::joint_inertia;
use super::simulate::{STEP, steps};
use crate::admissible::{MAX_DURATION, MIN_DURATION};
use crate::parameter::ParameterError;
use super::{DynamicsError, JointVector, Motor, Settling, motion_terms, rk4, settling};
use crate::joint::Joint;
use crate::traits::{Config, SwingAngles};

/// Step size, length and recording of a release.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ReleaseOptions {
    /// The RK4 step (s).
    pub step: f64,
    /// How long to simulate after the release (s).
    pub duration: f64,
    /// Time between recorded samples (s; Fig. 3 recorded every 100 ms); rounded to a
    /// whole number of steps.
    pub record_interval: f64,
    /// What a still-engaged motor adds to the joint.
    pub motor: Motor,
}

impl Default for ReleaseOptions {
    /// 1 ms steps for 10 s, samples every 10 ms, no motor.
    fn default() -> Self {
        ReleaseOptions {
            step: 1e-3,
            duration: 10.0,
            record_interval: 1e-2,
            motor: Motor::NONE,
        }
    }
}

impl ReleaseOptions {
    /// `Ok` when every option is within its bounds: `step` from 1e-6 to 1 s, `duration`
    /// from 1e-6 s to [`MAX_DURATION`] (and at most [`MAX_SIMULATION_STEPS`] steps),
    /// `record_interval` from 1e-6 s to [`MAX_DURATION`], the motor's parts from 0 to 1e6.
    ///
    /// [`MAX_SIMULATION_STEPS`]: crate::admissible::MAX_SIMULATION_STEPS
    pub fn check(&self) -> Result<(), DynamicsError> {
        let within = ParameterError::within;
        within("ReleaseOptions::step", self.step, STEP, "from 1e-6 to 1 s")?;
        let time = (MIN_DURATION, MAX_DURATION);
        within("ReleaseOptions::duration", self.duration, time, "from 1e-6 to 1e6 s")?;
        let name = "ReleaseOptions::record_interval";
        within(name, self.record_interval, time, "from 1e-6 to 1e6 s")?;
        self.motor.validated().map(|_| ())
    }
}

/// A released joint's offset from its equilibrium over time, nonlinear and linear.
#[derive(Clone, Debug, PartialEq)]
pub struct Release {
    /// The equilibrium `q_i = θ̂_i|_{q_i=0}` (Eq. 10) the joint settles to (rad).
    pub equilibrium: f64,
    /// The linear model's figures (Eqs. 13–15).
    pub settling: Settling,
    /// Sample times from the release (s).
    pub time: Vec<f64>,
    /// `ε = q_i − equilibrium` under the full dynamics (Eqs. 9, 11) (rad).
    pub nonlinear: Vec<f64>,
    /// `ε` under the linear model of Eq. 12 (rad).
    pub linear: Vec<f64>,
}

/// Releases `joint` at `offset` (rad) from its equilibrium, the other joints held at
/// their values in `q`, after checking the chain and the options, and records `ε` under Eq. 9 (row `i` with `τ_i = 0`, the held
/// joints' rates and accelerations zero) and under Eq. 12.
pub fn release<A: SwingAngles<N>, const N: usize>(
    arm: &A,
    joint: Joint<N>,
    q: &Config<N>,
    offset: f64,
    options: &ReleaseOptions,
) -> Result<Release, DynamicsError> {
    arm.chain().check()?;
    options.check()?;
    if !offset.is_finite() {
        return Err(DynamicsError::NonFinite { what: "the offset" });
    }
    let (chain, i, motor) = (arm.chain(), joint.index(), options.motor);
    let settling = settling(arm, joint, q, motor)?;
    // ∂θ̂_i/∂q_i = −1, so q_i + θ̂_i(q) is where the swing angle vanishes.
    let equilibrium = q[i] + arm.swing_angle(joint, q).angle();
    let nonlinear = |_: f64, q: &Config<N>, qd: &JointVector<N>| {
        let terms = motion_terms(chain, q, qd)?.with_motor(joint, qd, motor);
        let mut qdd = JointVector::zeros();
        qdd[i] = -terms.bias()[i] / joint_inertia(&terms.mass, i)?;
        Ok(qdd)
    };
    let (damping, stiffness) = (
        settling.friction / settling.inertia,
        settling.stiffness / settling.inertia,
    );
    let linear = |_: f64, e: &Config<1>, ed: &JointVector<1>| Ok(-(ed * damping + e * stiffness));
    let mut start = *q;
    start[i] = equilibrium + offset;
    let mut full = (start, JointVector::zeros());
    let mut model = (Config::<1>::new(offset), JointVector::<1>::zeros());
    let dt = options.step;
    let steps = steps(options.duration, dt, 0)?;
    let every = libm::round(options.record_interval / dt).max(1.0) as usize;
    let mut run = Release {
        equilibrium,
        settling,
        time: Vec::with_capacity(steps / every + 1),
        nonlinear: Vec::with_capacity(steps / every + 1),
        linear: Vec::with_capacity(steps / every + 1),
    };
    for step in 0..=steps {
        let t = step as f64 * dt;
        if step % every == 0 {
            run.time.push(t);
            run.nonlinear.push(full.0[i] - equilibrium);
            run.linear.push(model.0[0]);
        }
        if step < steps {
            full = rk4(t, dt, full, nonlinear)?;
            model = rk4(t, dt, model, linear)?;
        }
    }
    Ok(run)
}
