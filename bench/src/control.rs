//! The controller's work per step, measured two ways that do not depend on the machine's
//! load: calls of the arm's traits counted by a wrapper arm ([`Counting`], for
//! `tests/control_work.rs`, held to `swingarm::control::STEP_WORK`), and the instructions
//! of one step under callgrind ([`step_planar3r`], [`step_k1207i`]: the functions
//! `control_instructions.sh` counts, at the ticks [`worst_ticks`] picks).

use std::cell::Cell;

use swingarm::control::scenario::{K1207I_JOINT2, PLANAR_FIG5, PLANAR_LINE, Run, Scenario};
use swingarm::control::{Command, Controller, Measurement, Phase, Work};
use swingarm::failure::FailureKinematics;
use swingarm::{
    Arm, Chain, Config, Derivatives, Gradient, Jacobian, Joint, Kinematics, Pose, Swing,
    SwingAngles, Terms,
};
use swingarm_generated::{K1207i, Planar3R};

/// The bundled scenarios' names.
pub const SCENARIOS: [&str; 3] = [PLANAR_FIG5.name, PLANAR_LINE.name, K1207I_JOINT2.name];

/// How long a replay goes on holding after the plan ends (s).
const HOLD: f64 = 1.0;

/// The arm `A`, counting every evaluation it is asked for.
#[derive(Debug)]
pub struct Counting<'a, A> {
    arm: &'a A,
    calls: Cell<Work>,
}

impl<'a, A> Counting<'a, A> {
    /// `arm`, nothing counted yet.
    pub fn new(arm: &'a A) -> Self {
        Counting {
            arm,
            calls: Cell::new(Work::default()),
        }
    }

    /// The calls since the last `take`, and a fresh count.
    pub fn take(&self) -> Work {
        self.calls.take()
    }

    fn count(&self, kind: fn(&mut Work) -> &mut usize) {
        let mut calls = self.calls.get();
        *kind(&mut calls) += 1;
        self.calls.set(calls);
    }
}

impl<A: Arm<N>, const N: usize> Arm<N> for Counting<'_, A> {
    fn name(&self) -> &str {
        self.arm.name()
    }

    fn chain(&self) -> &Chain<N> {
        self.arm.chain()
    }
}

impl<A: Kinematics<N>, const N: usize> Kinematics<N> for Counting<'_, A> {
    fn hand_pose(&self, q: &Config<N>) -> Pose {
        self.count(|w| &mut w.hand_poses);
        self.arm.hand_pose(q)
    }

    fn jacobian(&self, q: &Config<N>) -> Jacobian<N> {
        self.count(|w| &mut w.jacobians);
        self.arm.jacobian(q)
    }
}

impl<A: SwingAngles<N>, const N: usize> SwingAngles<N> for Counting<'_, A> {
    fn swing_terms(&self, joint: Joint<N>, q: &Config<N>) -> Terms {
        self.count(|w| &mut w.others);
        self.arm.swing_terms(joint, q)
    }

    fn swing_angle(&self, joint: Joint<N>, q: &Config<N>) -> Swing<()> {
        self.count(|w| &mut w.swing_angles);
        self.arm.swing_angle(joint, q)
    }

    fn swing_gradient(&self, joint: Joint<N>, q: &Config<N>) -> Swing<Gradient<N>> {
        self.count(|w| &mut w.swing_gradients);
        self.arm.swing_gradient(joint, q)
    }

    fn swing_hessian(&self, joint: Joint<N>, q: &Config<N>) -> Swing<Derivatives<N>> {
        self.count(|w| &mut w.others);
        self.arm.swing_hessian(joint, q)
    }

    fn swing_angles(&self, q: &Config<N>) -> [Swing<()>; N] {
        self.count(|w| &mut w.others);
        self.arm.swing_angles(q)
    }

    fn swing_gradients(&self, q: &Config<N>) -> [Swing<Gradient<N>>; N] {
        self.count(|w| &mut w.others);
        self.arm.swing_gradients(q)
    }

    fn swing_hessians(&self, q: &Config<N>) -> [Swing<Derivatives<N>>; N] {
        self.count(|w| &mut w.others);
        self.arm.swing_hessians(q)
    }
}

/// What one step of a replay did.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Step {
    /// The tick, from 0.
    pub tick: u64,
    /// The phase the step started in.
    pub phase: &'static str,
    /// The calls it made.
    pub work: Work,
}

/// Every step of `scenario` on `arm` until a second after the plan ends, with the calls
/// each made; `ranges` from the range finder on `arm`, before the loop.
pub fn counted_steps<A: FailureKinematics<N>, const N: usize>(
    arm: &A,
    scenario: &Scenario<N>,
) -> Result<Vec<Step>, String> {
    let counting = Counting::new(arm);
    let ranges = swingarm::control::scenario::lock_ranges(arm);
    let mut run = Run::new(scenario, &counting, ranges).map_err(|why| why.to_string())?;
    let mut steps = Vec::new();
    let mut arrived = None::<f64>;
    while arrived.is_none_or(|at| run.time() < at + HOLD) {
        if run.time() > scenario.time_limit {
            return Err(format!("{}: not arrived", scenario.name));
        }
        let phase = run.controller().phase().name();
        let measured = run.measure();
        counting.take();
        let command = run.step(&measured);
        steps.push(Step {
            tick: run.tick(),
            phase,
            work: counting.take(),
        });
        match run.controller().phase() {
            Phase::Faulted { error, .. } => return Err(format!("{}: {error}", scenario.name)),
            Phase::Holding { .. } => arrived = arrived.or(Some(run.time())),
            _ => {}
        }
        run.actuate(&command).map_err(|why| why.to_string())?;
    }
    Ok(steps)
}

/// The ticks worth measuring in `steps`: in each phase, the first step and the three
/// with the most calls (the earliest of equals).
pub fn worst_ticks(steps: &[Step]) -> Vec<Step> {
    let mut picked: Vec<Step> = Vec::new();
    let mut phases: Vec<&'static str> = steps.iter().map(|s| s.phase).collect();
    phases.dedup();
    for phase in phases {
        let mut of_phase: Vec<Step> = steps.iter().copied().filter(|s| s.phase == phase).collect();
        let first = of_phase.first().copied();
        of_phase.sort_by_key(|s| (std::cmp::Reverse(s.work.total()), s.tick));
        picked.extend(first.into_iter().chain(of_phase.into_iter().take(3)));
    }
    picked.sort_by_key(|s| s.tick);
    picked.dedup_by_key(|s| s.tick);
    picked
}

/// A controller paused at one tick of a replay, with what it measures there.
#[derive(Debug)]
pub struct Paused<'a, A, const N: usize> {
    /// The tick.
    pub tick: u64,
    /// The controller before its step of that tick (a copy steps from the same state).
    pub controller: Controller<'a, A, N>,
    /// What it measures at that tick.
    pub measured: Measurement<N>,
}

/// Replays `scenario` on `arm` and pauses at each of `ticks` (increasing).
pub fn paused<'a, A: FailureKinematics<N>, const N: usize>(
    arm: &'a A,
    scenario: &Scenario<N>,
    ticks: &[u64],
) -> Result<Vec<Paused<'a, A, N>>, String> {
    let ranges = swingarm::control::scenario::lock_ranges(arm);
    let mut run = Run::new(scenario, arm, ranges).map_err(|why| why.to_string())?;
    let mut taken = Vec::with_capacity(ticks.len());
    for &tick in ticks {
        while run.tick() < tick {
            let measured = run.measure();
            let command = run.step(&measured);
            run.actuate(&command).map_err(|why| why.to_string())?;
        }
        taken.push(Paused {
            tick,
            controller: *run.controller(),
            measured: run.measure(),
        });
    }
    Ok(taken)
}

/// Calls `measured_step` once on a copy of each paused controller: the steps
/// `control_instructions.sh` counts. Returns how many.
pub fn replay<A, const N: usize>(
    paused: &[Paused<'_, A, N>],
    measured_step: fn(&mut Controller<'_, A, N>, &Measurement<N>) -> Command<N>,
) -> usize {
    for point in paused {
        let mut copy = point.controller;
        std::hint::black_box(measured_step(
            &mut copy,
            std::hint::black_box(&point.measured),
        ));
    }
    paused.len()
}

/// One step of the planar arm's controller: a function of its own for callgrind.
#[inline(never)]
pub fn step_planar3r(
    controller: &mut Controller<'_, Planar3R, 3>,
    measured: &Measurement<3>,
) -> Command<3> {
    controller.step(measured)
}

/// One step of the K-1207i's controller: a function of its own for callgrind.
#[inline(never)]
pub fn step_k1207i(
    controller: &mut Controller<'_, K1207i, 7>,
    measured: &Measurement<7>,
) -> Command<7> {
    controller.step(measured)
}
