//! Fault injection for the controller's tests: hostile changes to one measurement, an arm
//! whose evaluations can be made to fail, and the bundled scenarios paused in every phase
//! of the switching plan.
#![allow(
    dead_code,
    unreachable_pub,
    clippy::panic,
    reason = "shared by several test crates, each using a part; a test fails by panicking"
)]

use std::cell::Cell;

use swingarm::control::scenario::{Run, Scenario, lock_ranges};
use swingarm::control::{Measurement, Phase};
use swingarm::{
    Arm, Chain, Config, Derivatives, Gradient, Jacobian, Joint, Kinematics, Pose, Swing,
    SwingAngles, Terms,
};

/// The phases of the plan a scenario goes through, in order.
pub const PHASES: [&str; 5] = [
    "tracking",
    "balancing",
    "swinging",
    "approaching",
    "holding",
];

/// A hostile change to one joint's reading.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Injection {
    /// `q_i` replaced by a value that is not finite.
    Value(f64),
    /// `q̇_i` replaced by a value that is not finite.
    Rate(f64),
    /// `q_i` offset by a jump no joint makes in one tick.
    ValueSpike(f64),
    /// `q̇_i` moved away from zero by a change no joint makes in one tick.
    RateSpike(f64),
    /// `q_i` and `q̇_i` repeat what the controller was given last, from now on.
    Frozen,
}

/// Every injection the suites try, by class.
pub const HOSTILE: [Injection; 15] = [
    Injection::Value(f64::NAN),
    Injection::Value(f64::INFINITY),
    Injection::Value(f64::NEG_INFINITY),
    Injection::Rate(f64::NAN),
    Injection::Rate(f64::INFINITY),
    Injection::Rate(f64::NEG_INFINITY),
    Injection::ValueSpike(0.05),
    Injection::ValueSpike(-1.0),
    Injection::ValueSpike(3.0e2),
    Injection::ValueSpike(1e300),
    Injection::RateSpike(1.0),
    Injection::RateSpike(20.0),
    Injection::RateSpike(1e6),
    Injection::RateSpike(1e300),
    Injection::Frozen,
];

impl Injection {
    /// Its class, as the report counts them.
    pub fn class(self) -> &'static str {
        match self {
            Injection::Value(_) => "non-finite q",
            Injection::Rate(_) => "non-finite q̇",
            Injection::ValueSpike(_) => "spike in q",
            Injection::RateSpike(_) => "spike in q̇",
            Injection::Frozen => "frozen sensor",
        }
    }

    /// `measured` with `joint`'s reading changed; `given` is what the controller was
    /// given last.
    pub fn apply<const N: usize>(
        self,
        joint: Joint<N>,
        measured: &Measurement<N>,
        given: &Measurement<N>,
    ) -> Measurement<N> {
        let mut out = *measured;
        match self {
            Injection::Value(v) => *joint.entry_mut(&mut out.q) = v,
            Injection::ValueSpike(by) => *joint.entry_mut(&mut out.q) += by,
            Injection::Rate(v) => *joint.entry_mut(&mut out.qd) = v,
            Injection::RateSpike(by) => {
                let rate = joint.entry_mut(&mut out.qd);
                *rate += by.copysign(*rate);
            }
            Injection::Frozen => {
                *joint.entry_mut(&mut out.q) = joint.entry(&given.q);
                *joint.entry_mut(&mut out.qd) = joint.entry(&given.qd);
            }
        }
        out
    }

    /// Whether it stays on after its first tick.
    pub fn persists(self) -> bool {
        self == Injection::Frozen
    }
}

/// An evaluation of the arm that [`Hostile`] can make fail.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Broken {
    /// Every evaluation is right.
    Nothing,
    /// The hand pose is NaN.
    HandPose,
    /// The Jacobian is NaN.
    Jacobian,
    /// The swing angle is a regular NaN.
    SwingAngle,
    /// The swing gradient is NaN.
    SwingGradient,
}

/// An arm that evaluates as `A` does until told to break one of its evaluations.
#[derive(Debug)]
pub struct Hostile<A> {
    arm: A,
    broken: Cell<Broken>,
}

impl<A> Hostile<A> {
    /// `arm`, working.
    pub fn new(arm: A) -> Self {
        Hostile {
            arm,
            broken: Cell::new(Broken::Nothing),
        }
    }

    /// Breaks `what` from now on.
    pub fn breaks(&self, what: Broken) {
        self.broken.set(what);
    }

    fn is(&self, what: Broken) -> bool {
        self.broken.get() == what
    }
}

impl<A: Arm<N>, const N: usize> Arm<N> for Hostile<A> {
    fn name(&self) -> &str {
        self.arm.name()
    }

    fn chain(&self) -> &Chain<N> {
        self.arm.chain()
    }
}

impl<A: Kinematics<N>, const N: usize> Kinematics<N> for Hostile<A> {
    fn hand_pose(&self, q: &Config<N>) -> Pose {
        let mut pose = self.arm.hand_pose(q);
        if self.is(Broken::HandPose) {
            pose.position.fill(f64::NAN);
        }
        pose
    }

    fn jacobian(&self, q: &Config<N>) -> Jacobian<N> {
        let mut jacobian = self.arm.jacobian(q);
        if self.is(Broken::Jacobian) {
            jacobian.fill(f64::NAN);
        }
        jacobian
    }
}

impl<A: SwingAngles<N>, const N: usize> SwingAngles<N> for Hostile<A> {
    fn swing_terms(&self, joint: Joint<N>, q: &Config<N>) -> Terms {
        self.arm.swing_terms(joint, q)
    }

    fn swing_angle(&self, joint: Joint<N>, q: &Config<N>) -> Swing<()> {
        if self.is(Broken::SwingAngle) {
            return Swing::Regular {
                angle: f64::NAN,
                derivatives: (),
            };
        }
        self.arm.swing_angle(joint, q)
    }

    fn swing_gradient(&self, joint: Joint<N>, q: &Config<N>) -> Swing<Gradient<N>> {
        let swing = self.arm.swing_gradient(joint, q);
        if self.is(Broken::SwingGradient) {
            return swing.map(|mut gradient| {
                gradient.fill(f64::NAN);
                gradient
            });
        }
        swing
    }

    fn swing_hessian(&self, joint: Joint<N>, q: &Config<N>) -> Swing<Derivatives<N>> {
        self.arm.swing_hessian(joint, q)
    }
}

/// A run paused at one tick: the run (a copy, to go on from), the measurement the
/// controller was given on the tick before, and the phase.
#[derive(Debug)]
pub struct Paused<'a, A, const N: usize> {
    /// The run, before this tick's measurement.
    pub run: Run<'a, A, N>,
    /// What the controller was given on the last tick.
    pub given: Measurement<N>,
    /// The phase's name.
    pub phase: &'static str,
}

impl<A, const N: usize> Clone for Paused<'_, A, N> {
    fn clone(&self) -> Self {
        *self
    }
}

impl<A, const N: usize> Copy for Paused<'_, A, N> {}

/// `scenario` on `arm` paused in every phase: two ticks after it is entered and in its
/// middle (holding: its first second).
pub fn paused<'a, A: swingarm::failure::FailureKinematics<N>, const N: usize>(
    arm: &'a A,
    scenario: &Scenario<N>,
) -> Vec<Paused<'a, A, N>> {
    let spans = phase_spans(arm, scenario);
    let mut wanted: Vec<u64> = spans
        .iter()
        .flat_map(|&(_, first, last)| [first + 2, first + (last - first) / 2])
        .collect();
    wanted.sort_unstable();
    let mut run = start(arm, scenario);
    let mut taken = Vec::new();
    let mut given = run.measure();
    while let Some(&next) = wanted.first() {
        if run.tick() == next {
            let phase = run.controller().phase().name();
            taken.push(Paused { run, given, phase });
            wanted.remove(0);
            continue;
        }
        given = run.measure();
        let command = run.step(&given);
        run.actuate(&command)
            .unwrap_or_else(|why| panic!("{}: {why}", scenario.name));
    }
    taken
}

/// The first and last tick of every phase `scenario` goes through (holding: its first
/// second).
fn phase_spans<A: swingarm::failure::FailureKinematics<N>, const N: usize>(
    arm: &A,
    scenario: &Scenario<N>,
) -> Vec<(&'static str, u64, u64)> {
    let mut run = start(arm, scenario);
    let mut spans: Vec<(&'static str, u64, u64)> = Vec::new();
    loop {
        let phase = run.controller().phase();
        let name = phase.name();
        match spans.last_mut() {
            Some(span) if span.0 == name => span.2 = run.tick(),
            _ => spans.push((name, run.tick(), run.tick())),
        }
        if matches!(phase, Phase::Holding { .. }) && spans.last().is_some_and(|s| s.2 - s.1 >= 1000)
        {
            break;
        }
        assert!(
            !matches!(phase, Phase::Faulted { .. }) && run.time() < scenario.time_limit,
            "{}: the scenario runs to its end ({name})",
            scenario.name
        );
        let measured = run.measure();
        let command = run.step(&measured);
        run.actuate(&command)
            .unwrap_or_else(|why| panic!("{}: {why}", scenario.name));
    }
    let names: Vec<_> = spans.iter().map(|s| s.0).collect();
    assert_eq!(names, PHASES, "{}", scenario.name);
    spans
}

/// `scenario` at its start on `arm`, with the range finder's `K_i`.
pub fn start<'a, A: swingarm::failure::FailureKinematics<N>, const N: usize>(
    arm: &'a A,
    scenario: &Scenario<N>,
) -> Run<'a, A, N> {
    Run::new(scenario, arm, lock_ranges(arm)).unwrap_or_else(|why| panic!("{why}"))
}
