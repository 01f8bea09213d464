//! Hand trajectories (Sec. 3.2, Sec. 6.1.3): a path, a trapezoidal velocity profile, and a
//! tracer that follows them in a failure mode, one allocation-free sample at a time.

use nalgebra::{Matrix3, Vector3};

use crate::failure::{FailedJoint, FailureError, FailureKinematics, Task, Tolerances, Weight};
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

/// Why a profile or a path cannot be built.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum ProfileError {
    /// The duration is not a positive finite number.
    Duration(f64),
    /// The speed-up and slow-down fractions are not within `[0, 1]` with a sum of at most 1.
    Fractions(f64, f64),
}

impl core::fmt::Display for ProfileError {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        match self {
            ProfileError::Duration(d) => write!(
                f,
                "the duration must be a positive number of seconds, not {d}"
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

    /// A profile with the given speed-up and slow-down fractions.
    pub fn with_fractions(
        duration: f64,
        speed_up: f64,
        slow_down: f64,
    ) -> Result<Self, ProfileError> {
        if !(duration.is_finite() && duration > 0.0) {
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

impl<'a, A: FailureKinematics<N>, P: HandPath, const N: usize> Tracer<'a, A, P, N> {
    /// A tracer from `start` along `path` in `steps` equal time steps.
    pub fn new(
        arm: &'a A,
        path: &'a P,
        profile: Trapezoid,
        failed: FailedJoint<N>,
        weight: Weight<N>,
        start: Config<N>,
        steps: usize,
    ) -> Self {
        Tracer {
            arm,
            path,
            profile,
            failed,
            weight,
            tolerances: Tolerances::default(),
            q: start,
            steps: steps.max(1),
            next: 0,
        }
    }

    /// The same tracer with other tolerances.
    pub fn with_tolerances(mut self, tolerances: Tolerances) -> Self {
        self.tolerances = tolerances;
        self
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
