//! Hand trajectories (Sec. 3.2, Sec. 6.1.3): a path, a trapezoidal velocity profile, and a
//! tracer that follows them in a failure mode, one allocation-free sample at a time.
//!
//! Bounded work: a profile lasts from [`MIN_DURATION`] to [`MAX_DURATION`]; a tracer takes
//! at most [`MAX_PATH_SAMPLES`] samples, each at most `Tolerances::max_iterations` Newton
//! steps, along a path whose points lie within [`MAX_HAND_DISTANCE`] of the base.

use core::fmt;

use nalgebra::{Matrix3, Vector3};

use crate::admissible::{MAX_DURATION, MAX_HAND_DISTANCE, MAX_PATH_SAMPLES, MIN_DURATION};
use crate::chain::ChainError;
use crate::failure::{FailedJoint, FailureError, FailureKinematics, Task, Tolerances, Weight};
use crate::parameter::ParameterError;
use crate::traits::{Config, Pose};

/// A trapezoidal velocity profile over `duration`: constant acceleration for the
/// `speed_up` fraction, constant speed, constant deceleration for the `slow_down`
/// fraction (20 % each in Sec. 6.1.3).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Trapezoid {
    duration: f64,
    speed_up: f64,
    slow_down: f64,
}

/// Why a profile cannot be built.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum ProfileError {
    /// The duration is not a number of seconds from [`MIN_DURATION`] to [`MAX_DURATION`].
    Duration(f64),
    /// The speed-up and slow-down fractions are not within `[0, 1]` with a sum of at most 1.
    Fractions(f64, f64),
}

impl core::fmt::Display for ProfileError {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        match self {
            ProfileError::Duration(d) => write!(
                f,
                "the duration must be from {MIN_DURATION:e} to {MAX_DURATION:e} s, not {d:e}"
            ),
            ProfileError::Fractions(a, b) => {
                write!(
                    f,
                    "speed-up {a} and slow-down {b} must be fractions in [0, 1] adding up to at most 1"
                )
            }
        }
    }
}

impl core::error::Error for ProfileError {}

impl Trapezoid {
    /// The paper's profile: 20 % speed-up, 20 % slow-down.
    pub fn new(duration: f64) -> Result<Self, ProfileError> {
        Trapezoid::with_fractions(duration, 0.2, 0.2)
    }

    /// A profile with the given speed-up and slow-down fractions; the duration from
    /// [`MIN_DURATION`] to [`MAX_DURATION`] seconds.
    pub fn with_fractions(
        duration: f64,
        speed_up: f64,
        slow_down: f64,
    ) -> Result<Self, ProfileError> {
        if !(MIN_DURATION..=MAX_DURATION).contains(&duration) {
            return Err(ProfileError::Duration(duration));
        }
        let fraction = |x: f64| (0.0..=1.0).contains(&x);
        if !(fraction(speed_up) && fraction(slow_down) && speed_up + slow_down <= 1.0) {
            return Err(ProfileError::Fractions(speed_up, slow_down));
        }
        Ok(Trapezoid {
            duration,
            speed_up,
            slow_down,
        })
    }

    /// The duration (s).
    pub fn duration(&self) -> f64 {
        self.duration
    }

    /// Cruise speed in path fractions per second.
    fn cruise(&self) -> f64 {
        1.0 / (self.duration * (1.0 - 0.5 * (self.speed_up + self.slow_down)))
    }

    /// The fraction of the path covered at time `t` (0 before, 1 after).
    pub fn progress(&self, t: f64) -> f64 {
        let (total, v) = (self.duration, self.cruise());
        let (ta, td) = (self.speed_up * total, self.slow_down * total);
        let t = t.clamp(0.0, total);
        if t < ta {
            0.5 * v * t * t / ta
        } else if t <= total - td {
            v * (t - 0.5 * ta)
        } else {
            let left = total - t;
            1.0 - 0.5 * v * left * left / td
        }
    }

    /// `d progress / dt` at time `t`.
    pub fn speed(&self, t: f64) -> f64 {
        let (total, v) = (self.duration, self.cruise());
        let (ta, td) = (self.speed_up * total, self.slow_down * total);
        if !(0.0..=total).contains(&t) {
            0.0
        } else if t < ta {
            v * t / ta
        } else if t <= total - td {
            v
        } else {
            v * (total - t) / td
        }
    }
}

/// A path of the hand's position, parametrised by arc length.
pub trait HandPath {
    /// Its length (m).
    fn length(&self) -> f64;

    /// The point at arc length `arc` (clamped to the path).
    fn point(&self, arc: f64) -> Vector3<f64>;
}

/// A straight segment.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Segment {
    /// Where it starts.
    pub from: Vector3<f64>,
    /// Where it ends.
    pub to: Vector3<f64>,
}

impl HandPath for Segment {
    fn length(&self) -> f64 {
        (self.to - self.from).norm()
    }

    fn point(&self, arc: f64) -> Vector3<f64> {
        let length = self.length();
        if length == 0.0 {
            return self.from;
        }
        self.from + (self.to - self.from) * (arc / length).clamp(0.0, 1.0)
    }
}

/// Straight segments through `points`, in order.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Polyline<'a> {
    /// The corners, at least one.
    pub points: &'a [Vector3<f64>],
}

impl Polyline<'_> {
    /// The segments between consecutive corners.
    fn segments(&self) -> impl Iterator<Item = Segment> + '_ {
        (self.points.iter().zip(self.points.iter().skip(1)))
            .map(|(&from, &to)| Segment { from, to })
    }
}

impl HandPath for Polyline<'_> {
    fn length(&self) -> f64 {
        self.segments().map(|segment| segment.length()).sum()
    }

    fn point(&self, arc: f64) -> Vector3<f64> {
        let mut left = arc.max(0.0);
        for segment in self.segments() {
            let length = segment.length();
            if left <= length {
                return segment.point(left);
            }
            left -= length;
        }
        self.points.last().copied().unwrap_or_else(Vector3::zeros)
    }
}

/// One sample of a traced trajectory.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sample<const N: usize> {
    /// Time (s).
    pub t: f64,
    /// Configuration.
    pub q: Config<N>,
    /// Where the path wants the hand.
    pub target: Vector3<f64>,
    /// Where the hand is.
    pub hand: Vector3<f64>,
    /// The failed joint's swing angle.
    pub swing_angle: f64,
}

/// Follows a hand path in a failure mode (position task): at each sample the healthy
/// rates come from Eq. 21 (locked) or Eq. 25 (free-swinging) and Newton corrections keep
/// the hand on the path; a free-swinging joint gets the paper's correction (its swing
/// angle added after each step), so `θ̂_i` stays at zero. An iterator of samples, the
/// first at `t = 0`; it allocates nothing.
pub struct Tracer<'a, A, P, const N: usize> {
    arm: &'a A,
    path: &'a P,
    profile: Trapezoid,
    failed: FailedJoint<N>,
    weight: Weight<N>,
    tolerances: Tolerances,
    q: Config<N>,
    steps: usize,
    next: usize,
}

/// Why a tracer cannot be made.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum TraceError {
    /// The arm's chain is outside the admissible ranges.
    Chain(ChainError),
    /// A parameter is out of range: the steps, the start, the locked value, the weight,
    /// the path or the tolerances.
    Parameter(ParameterError),
}

impl fmt::Display for TraceError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            TraceError::Chain(error) => error.fmt(f),
            TraceError::Parameter(error) => error.fmt(f),
        }
    }
}

impl core::error::Error for TraceError {}

impl From<ChainError> for TraceError {
    fn from(error: ChainError) -> Self {
        TraceError::Chain(error)
    }
}

impl From<ParameterError> for TraceError {
    fn from(error: ParameterError) -> Self {
        TraceError::Parameter(error)
    }
}

/// `Ok` when every entry of `values` is finite and at most `bound` in magnitude.
fn bounded<'v>(
    name: &'static str,
    values: impl IntoIterator<Item = &'v f64>,
    bound: f64,
    admissible: &'static str,
) -> Result<(), ParameterError> {
    match values.into_iter().find(|x| x.is_nan() || x.abs() > bound) {
        Some(&value) => Err(ParameterError {
            name,
            value,
            admissible,
        }),
        None => Ok(()),
    }
}

/// `Ok` when `path` has a finite length of at most `10 · MAX_HAND_DISTANCE` and ends
/// within [`MAX_HAND_DISTANCE`] of the base.
fn check_path(path: &impl HandPath) -> Result<(), ParameterError> {
    let length = path.length();
    let admissible = "finite, at most 1e6 m";
    ParameterError::within("HandPath::length", length, (0.0, 1e6), admissible)?;
    let (first, last) = (path.point(0.0), path.point(length));
    let ends = first.iter().chain(last.iter());
    bounded("HandPath::point", ends, MAX_HAND_DISTANCE, "within 1e5 m of the base")
}

impl<'a, A: FailureKinematics<N>, P: HandPath, const N: usize> Tracer<'a, A, P, N> {
    /// A tracer from `start` along `path` in `steps` equal time steps, after checking the
    /// chain and every parameter: 1 to [`MAX_PATH_SAMPLES`] steps; `start` (and a locked
    /// value) finite within ±4π rad; a finite weight; a path of finite length (at most
    /// 1e6 m) whose ends lie within [`MAX_HAND_DISTANCE`] of the base.
    pub fn new(
        arm: &'a A,
        path: &'a P,
        profile: Trapezoid,
        failed: FailedJoint<N>,
        weight: Weight<N>,
        start: Config<N>,
        steps: usize,
    ) -> Result<Self, TraceError> {
        arm.chain().check()?;
        let range = (1, MAX_PATH_SAMPLES);
        ParameterError::count("Tracer::new steps", steps, range, "from 1 to 100000")?;
        let travel = crate::admissible::MAX_TRAVEL;
        let within_travel = "finite, within [-4pi, 4pi] rad";
        bounded("Tracer::new start", start.iter(), travel, within_travel)?;
        if let crate::failure::Mode::Locked { at } = failed.mode {
            bounded("Mode::Locked at", [at].iter(), travel, within_travel)?;
        }
        bounded("Tracer::new weight", weight.iter(), f64::MAX, "finite")?;
        check_path(path)?;
        Ok(Tracer {
            arm,
            path,
            profile,
            failed,
            weight,
            tolerances: Tolerances::default(),
            q: start,
            steps,
            next: 0,
        })
    }

    /// Continues from `q` rather than the last sample's configuration: a correction made
    /// between two samples (the planner's self-motion away from the limits) carries on.
    pub fn continue_from(&mut self, q: Config<N>) {
        self.q = q;
    }

    /// The same tracer with other tolerances, once they are within their bounds
    /// ([`Tolerances::check`]).
    pub fn with_tolerances(mut self, tolerances: Tolerances) -> Result<Self, TraceError> {
        tolerances.check()?;
        self.tolerances = tolerances;
        Ok(self)
    }
}

impl<A: FailureKinematics<N>, P: HandPath, const N: usize> Iterator for Tracer<'_, A, P, N> {
    type Item = Result<Sample<N>, FailureError>;

    fn next(&mut self) -> Option<Self::Item> {
        if self.next > self.steps {
            return None;
        }
        let t = self.profile.duration() * self.next as f64 / self.steps as f64;
        self.next += 1;
        let target = self
            .path
            .point(self.profile.progress(t) * self.path.length());
        let pose = Pose {
            position: target,
            rotation: Matrix3::identity(),
        };
        let reached = self.arm.reach(
            &self.failed,
            &self.q,
            &self.weight,
            Task::Position,
            &pose,
            &self.tolerances,
        );
        Some(reached.map(|q| {
            self.q = q;
            let swing_angle = self.arm.swing_angle(self.failed.joint, &q).angle();
            Sample {
                t,
                q,
                target,
                hand: self.arm.hand_pose(&q).position,
                swing_angle,
            }
        }))
        .inspect(|sample| {
            if sample.is_err() {
                self.next = self.steps + 1;
            }
        })
    }
}
