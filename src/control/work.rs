//! The most work one controller step does, counted in calls of the arm's traits and
//! derived from the loop limits of the code, phase by phase.
//!
//! Per step the controller evaluates Eq. 9's terms once ([`crate::dynamics::motion_terms`]),
//! and then, by phase:
//!
//! | phase | hand poses | Jacobians | swing angles | swing gradients |
//! |---|---|---|---|---|
//! | tracking: Newton steps of the healthy arm toward the line | `LINE` | `LINE` | 0 | 0 |
//! | balancing: one lock candidate (Newton, Eq. 21), the ramp of Eq. 29 | `LOCK` | `LOCK` | 3 | 1 |
//! | swinging: Eq. 32 with `ⁱŴ`, the settle, the arrival | 1 | 0 | 1 | 2 |
//! | approaching: Newton steps along the line (Eq. 21), the arrival | `LINE + 1` | `LINE` | 0 | 0 |
//! | holding, faulted | 0 | 0 | 0 | 0 |
//!
//! with `LINE` = [`LINE_ITERATIONS`] and `LOCK` = [`LOCK_ITERATIONS`]: each Newton
//! iteration evaluates the hand pose once and, unless it has converged, the Jacobian once.
//! [`STEP_WORK`] is the most of each column, [`STEP_CALLS`] the most of a row's sum: the
//! balancing tick that tries a lock candidate. Every call of the generated code is straight-line, so a step's
//! instructions are bounded by these counts times the costliest call, plus the fixed
//! linear algebra of each Newton iteration.

/// Newton iterations a tick may spend keeping the hand on its line.
pub const LINE_ITERATIONS: usize = 4;
/// Newton iterations a tick may spend trying one lock candidate (Eq. 21 from the
/// balanced configuration to the target).
pub const LOCK_ITERATIONS: usize = 100;

/// Calls of the arm's evaluation methods: a step's count, or a bound on it.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Work {
    /// `Kinematics::hand_pose`.
    pub hand_poses: usize,
    /// `Kinematics::jacobian`.
    pub jacobians: usize,
    /// `SwingAngles::swing_angle`.
    pub swing_angles: usize,
    /// `SwingAngles::swing_gradient`.
    pub swing_gradients: usize,
    /// Every other evaluation (`swing_terms`, `swing_hessian`, the all-joint methods).
    pub others: usize,
}

impl Work {
    /// Every call counted.
    pub const fn total(&self) -> usize {
        self.hand_poses + self.jacobians + self.swing_angles + self.swing_gradients + self.others
    }

    /// Whether every count is at most `bound`'s.
    pub const fn within(&self, bound: &Work) -> bool {
        self.hand_poses <= bound.hand_poses
            && self.jacobians <= bound.jacobians
            && self.swing_angles <= bound.swing_angles
            && self.swing_gradients <= bound.swing_gradients
            && self.others <= bound.others
    }

    /// The larger of each count.
    pub fn max(self, other: Work) -> Work {
        Work {
            hand_poses: self.hand_poses.max(other.hand_poses),
            jacobians: self.jacobians.max(other.jacobians),
            swing_angles: self.swing_angles.max(other.swing_angles),
            swing_gradients: self.swing_gradients.max(other.swing_gradients),
            others: self.others.max(other.others),
        }
    }
}

/// The most of each kind of call in one step, over every phase (the module's table).
pub const STEP_WORK: Work = Work {
    hand_poses: max(LOCK_ITERATIONS, LINE_ITERATIONS + 1),
    jacobians: max(LOCK_ITERATIONS, LINE_ITERATIONS),
    swing_angles: 3,
    swing_gradients: 2,
    others: 0,
};

/// The most calls in one step: the balancing tick, `2 LOCK + 4`.
pub const STEP_CALLS: usize = max(
    max(2 * LINE_ITERATIONS, 2 * LOCK_ITERATIONS + 4),
    max(4, 2 * LINE_ITERATIONS + 1),
);

const fn max(a: usize, b: usize) -> usize {
    if a > b { a } else { b }
}
