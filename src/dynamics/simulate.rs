//! Simulation of Eq. 9 with a free-swinging joint (Sec. 6.1.3, Figs. 6 and 7): fixed-step
//! RK4, the failed joint passive (`τ_i = 0`, its viscous friction acting), the healthy
//! joints tracking a kinematic trajectory under computed-torque control.

use nalgebra::Vector3;

use super::settle::joint_inertia;
use crate::admissible::{MAX_DURATION, MAX_SIMULATION_STEPS, MIN_DURATION};
use crate::parameter::ParameterError;
use super::{DynamicsError, JointSpline, JointVector, MotionTerms, Motor, motion_terms, rk4};
use crate::joint::Joint;
use crate::traits::{Config, Kinematics};

/// PD gains of the healthy joints' feedback, on top of the computed torque:
/// `q̈* = q̈_d + damping (q̇_d − q̇) + stiffness (q_d − q)`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Gains {
    /// Position gain (1/s²).
    pub stiffness: f64,
    /// Velocity gain (1/s).
    pub damping: f64,
}

/// Step size, length and recording of a simulation.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SimulationOptions {
    /// The RK4 step (s).
    pub step: f64,
    /// How long to go on after the trajectory stops, the healthy joints held (s).
    pub settle: f64,
    /// Time between recorded samples (s); rounded to a whole number of steps. The stop and
    /// the end are recorded too.
    pub record_interval: f64,
    /// The healthy joints' feedback.
    pub gains: Gains,
    /// What a still-engaged motor adds to the failed joint.
    pub motor: Motor,
}

impl Default for SimulationOptions {
    /// 1 ms steps, 8 s of settling, samples every 10 ms, feedback critically damped at
    /// 10 rad/s, no motor.
    fn default() -> Self {
        SimulationOptions {
            step: 1e-3,
            settle: 8.0,
            record_interval: 1e-2,
            gains: Gains {
                stiffness: 100.0,
                damping: 20.0,
            },
            motor: Motor::NONE,
        }
    }
}

impl SimulationOptions {
    /// `Ok` when every option is within its bounds: `step` from 1e-6 to 1 s, `settle`
    /// from 0 to [`MAX_DURATION`], `record_interval` from 1e-6 s to [`MAX_DURATION`], the
    /// gains from 0 to 1e6, the motor's parts from 0 to 1e6.
    pub fn check(&self) -> Result<(), DynamicsError> {
        let within = ParameterError::within;
        within("SimulationOptions::step", self.step, STEP, "from 1e-6 to 1 s")?;
        let time = "from 0 to 1e6 s";
        within("SimulationOptions::settle", self.settle, (0.0, MAX_DURATION), time)?;
        let interval = (MIN_DURATION, MAX_DURATION);
        let name = "SimulationOptions::record_interval";
        within(name, self.record_interval, interval, "from 1e-6 to 1e6 s")?;
        let gain = (0.0, 1e6);
        within("Gains::stiffness", self.gains.stiffness, gain, "from 0 to 1e6 1/s^2")?;
        within("Gains::damping", self.gains.damping, gain, "from 0 to 1e6 1/s")?;
        self.motor.validated().map(|_| ())
    }
}

/// The RK4 step of a simulation (s).
pub(super) const STEP: (f64, f64) = (1e-6, 1.0);

/// The number of RK4 steps of at most `step` over `length` seconds, when the simulation
/// stays within [`MAX_SIMULATION_STEPS`] (`so_far` steps taken before).
pub(super) fn steps(length: f64, step: f64, so_far: usize) -> Result<usize, DynamicsError> {
    let steps = libm::ceil(length / step);
    let total = steps + so_far as f64;
    let admissible = "at most 2^24 steps: shorten the motion or lengthen the step";
    ParameterError::within("the simulation's steps (duration / step)", total, (0.0, MAX_SIMULATION_STEPS as f64), admissible)?;
    Ok(steps as usize)
}

/// A simulated trajectory with a free-swinging joint: time series at the recorded
/// samples, and maxima over every step.
#[derive(Clone, Debug, PartialEq)]
pub struct Tracking<const N: usize> {
    /// The free-swinging joint.
    pub joint: Joint<N>,
    /// When the kinematic trajectory stops (s).
    pub duration: f64,
    /// Sample times (s).
    pub time: Vec<f64>,
    /// The simulated configuration.
    pub q: Vec<Config<N>>,
    /// The kinematic trajectory's configuration (the prediction).
    pub planned: Vec<Config<N>>,
    /// The failed joint's error `q_i − q_i^kinematic` (rad; Fig. 6).
    pub failed_error: Vec<f64>,
    /// The simulated hand position (Fig. 7).
    pub hand: Vec<Vector3<f64>>,
    /// The hand position of the kinematic trajectory.
    pub planned_hand: Vec<Vector3<f64>>,
    /// The largest `|q_i − q_i^kinematic|` (rad).
    pub max_failed_error: f64,
    /// The largest hand error, horizontal and vertical together (m; Fig. 7).
    pub max_hand_error: f64,
    /// The largest tracking error of a healthy joint (rad): how well the control works.
    pub max_healthy_error: f64,
}

/// Computed torque for the coupled system with joint `i` passive: the healthy joints get
/// `q̈*` exactly, the failed joint the acceleration row `i` of Eq. 9 allows with `τ_i = 0`,
/// `q̈_i = −(Σ_{j≠i} M_ij q̈*_j + c_i + v_i + g_i) / M_ii`; then `τ = M q̈ + C q̇ + V q̇ + g`
/// with `τ_i = 0`.
fn computed_torque<const N: usize>(
    terms: &MotionTerms<N>,
    i: usize,
    mut wanted: JointVector<N>,
) -> Result<JointVector<N>, DynamicsError> {
    let bias = terms.bias();
    wanted[i] = 0.0;
    let coupled = (terms.mass.row(i) * wanted)[0];
    wanted[i] = -(coupled + bias[i]) / joint_inertia(&terms.mass, i)?;
    let mut tau = terms.torques(&wanted);
    tau[i] = 0.0;
    Ok(tau)
}

/// Simulates Eq. 9 from rest at the trajectory's start until `options.settle` after its
/// end, after checking the chain, the options and the length (at most
/// [`MAX_DURATION`] and [`MAX_SIMULATION_STEPS`] steps in all): `joint` free-swinging (`τ_i = 0`, its friction and the motor's acting), the
/// healthy joints under computed-torque control with PD feedback toward `trajectory`. The
/// controller's model is exact, so it and the plant share `M`, `C q̇`, `V q̇` and `g` at
/// each state; the plant's `q̈` comes from forward dynamics (Cholesky).
pub fn track<A: Kinematics<N>, const N: usize>(
    arm: &A,
    joint: Joint<N>,
    trajectory: &JointSpline<N>,
    options: &SimulationOptions,
) -> Result<Tracking<N>, DynamicsError> {
    arm.chain().check()?;
    options.check()?;
    let (chain, i, gains) = (arm.chain(), joint.index(), options.gains);
    let closed_loop = |moving: bool| {
        move |t: f64, q: &Config<N>, qd: &JointVector<N>| {
            let terms = motion_terms(chain, q, qd)?.with_motor(joint, qd, options.motor);
            let zero = JointVector::zeros();
            let (q_d, qd_d, qdd_d) = if moving {
                trajectory.at(t)
            } else {
                (trajectory.stop(), zero, zero)
            };
            let wanted = qdd_d + (qd_d - qd) * gains.damping + (q_d - q) * gains.stiffness;
            terms.accelerations(&computed_torque(&terms, i, wanted)?)
        }
    };
    let (start, end) = (trajectory.start(), trajectory.end());
    let duration = "from 0 to 1e6 s";
    ParameterError::within("JointSpline duration", end - start, (0.0, MAX_DURATION), duration)?;
    let moving = steps(end - start, options.step, 0)?;
    let phases = [
        (start, end - start, true, moving),
        (end, options.settle, false, steps(options.settle, options.step, moving)?),
    ];
    let mut run = Tracking::new(joint, end);
    let mut state = (trajectory.at(start).0, JointVector::zeros());
    // Moving, then stopped, each phase a whole number of equal steps no longer than
    // `options.step`: no step straddles the stop, where the wanted acceleration jumps.
    for (from, length, moving, steps) in phases {
        let dt = length / steps.max(1) as f64;
        let every = libm::round(options.record_interval / dt).max(1.0) as usize;
        let derivative = closed_loop(moving);
        for step in 0..steps {
            let t = from + step as f64 * dt;
            run.observe(arm, t, &state.0, &trajectory.at(t).0, step % every == 0);
            state = rk4(t, dt, state, derivative)?;
        }
    }
    run.observe(
        arm,
        end + options.settle,
        &state.0,
        &trajectory.stop(),
        true,
    );
    Ok(run)
}

impl<const N: usize> Tracking<N> {
    /// An empty record of a trajectory stopping at `duration`.
    fn new(joint: Joint<N>, duration: f64) -> Self {
        Tracking {
            joint,
            duration,
            time: Vec::new(),
            q: Vec::new(),
            planned: Vec::new(),
            failed_error: Vec::new(),
            hand: Vec::new(),
            planned_hand: Vec::new(),
            max_failed_error: 0.0,
            max_hand_error: 0.0,
            max_healthy_error: 0.0,
        }
    }

    /// Takes the state at `t` into the maxima, and into the series when `record`.
    fn observe<A: Kinematics<N>>(
        &mut self,
        arm: &A,
        t: f64,
        q: &Config<N>,
        planned: &Config<N>,
        record: bool,
    ) {
        let i = self.joint.index();
        let hand = arm.hand_pose(q).position;
        let planned_hand = arm.hand_pose(planned).position;
        let error = q - planned;
        self.max_failed_error = self.max_failed_error.max(error[i].abs());
        self.max_hand_error = self.max_hand_error.max((hand - planned_hand).norm());
        for k in (0..N).filter(|&k| k != i) {
            self.max_healthy_error = self.max_healthy_error.max(error[k].abs());
        }
        if record {
            self.time.push(t);
            self.q.push(*q);
            self.planned.push(*planned);
            self.failed_error.push(error[i]);
            self.hand.push(hand);
            self.planned_hand.push(planned_hand);
        }
    }
}

/// The period of an oscillation about zero, measured from the zero crossings of
/// `values` after time `after`: a decaying linear oscillation crosses zero every half
/// period whatever its amplitude and decay, so the period is twice the mean spacing of
/// the crossings (each placed by linear interpolation between samples). `None` with
/// fewer than three crossings.
pub fn oscillation_period(time: &[f64], values: &[f64], after: f64) -> Option<f64> {
    let mut crossings = time
        .windows(2)
        .zip(values.windows(2))
        .filter(|(t, v)| t[0] >= after && (v[0] < 0.0) != (v[1] < 0.0) && v[0] != v[1])
        .map(|(t, v)| t[0] + (t[1] - t[0]) * v[0] / (v[0] - v[1]));
    let first = crossings.next()?;
    let (count, last) = crossings.fold((1usize, first), |(n, _), t| (n + 1, t));
    (count >= 3).then(|| 2.0 * (last - first) / (count - 1) as f64)
}
