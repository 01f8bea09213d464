//! A real-time bound that does not depend on the machine's load: every step of the three
//! bundled scenarios, counted by a wrapper arm, makes no more calls of the arm's traits
//! than `swingarm::control::STEP_WORK` and `STEP_CALLS`, the bounds derived from the
//! controller's loop limits (`LINE_ITERATIONS`, `LOCK_ITERATIONS`; see
//! `src/control/work.rs`); in the safe state a step makes none. Instructions of the worst
//! steps: `bench/control_instructions.sh`.

#![allow(clippy::panic, reason = "a test fails by panicking")]

use swingarm::control::scenario::{K1207I_JOINT2, PLANAR_FIG5, PLANAR_LINE, Run, Scenario};
use swingarm::control::{Event, STEP_CALLS, STEP_WORK, Work};
use swingarm::failure::FailureKinematics;
use swingarm_bench::control::{Counting, counted_steps};
use swingarm_generated::{K1207i, Planar3R};

/// The most calls of any step of `scenario`, checked against the bounds.
fn worst<A: FailureKinematics<N>, const N: usize>(arm: &A, scenario: &Scenario<N>) -> Work {
    let steps = counted_steps(arm, scenario).unwrap_or_else(|why| panic!("{why}"));
    let mut worst = Work::default();
    for step in &steps {
        assert!(
            step.work.within(&STEP_WORK) && step.work.total() <= STEP_CALLS,
            "{} tick {} ({}): {:?} beyond {STEP_WORK:?} or {STEP_CALLS} calls",
            scenario.name,
            step.tick,
            step.phase,
            step.work
        );
        worst = worst.max(step.work);
    }
    let most = steps.iter().map(|s| s.work.total()).max().unwrap_or(0);
    println!(
        "{}: {} steps, at most {most} calls in one ({worst:?}); bound {STEP_CALLS}",
        scenario.name,
        steps.len()
    );
    worst
}

#[test]
fn every_control_step_is_within_the_counted_bound() {
    let worst = [
        worst(&Planar3R, &PLANAR_FIG5),
        worst(&Planar3R, &PLANAR_LINE),
        worst(&K1207i, &K1207I_JOINT2),
    ]
    .into_iter()
    .fold(Work::default(), Work::max);
    // The balancing ticks try lock candidates with Newton: the bound's leading term.
    assert!(worst.hand_poses > 10, "{worst:?}");
}

#[test]
fn a_faulted_step_calls_the_arm_nowhere() {
    let counting = Counting::new(&Planar3R);
    let ranges = swingarm::control::scenario::lock_ranges(&Planar3R);
    let mut run = Run::new(&PLANAR_FIG5, &counting, ranges).unwrap_or_else(|why| panic!("{why}"));
    for tick in 0..700 {
        let mut measured = run.measure();
        if tick == 600 {
            measured.q[0] = f64::NAN;
        }
        counting.take();
        let command = run.step(&measured);
        let work = counting.take();
        if tick > 600 {
            assert_eq!(work, Work::default(), "tick {tick}");
            assert!(command.event.is_none());
        }
        if tick == 600 {
            assert!(matches!(command.event, Some(Event::Fault(_))));
        }
        run.actuate(&command).unwrap_or_else(|why| panic!("{why}"));
    }
}
