//! The control loop as an embedded controller runs it, at 1 kHz on the generated code of
//! the three bundled scenarios: no step allocates, on the regular path (controller and
//! plant through every phase) or on the fault path (a NaN, a spike, a frozen sensor
//! injected in every phase, and the safe state after it), counted by a counting global
//! allocator. How much work a step does is bounded by counting, not by the clock:
//! `bench/tests/control_work.rs`, and `bench/control_instructions.sh` for instructions.
//!
//! Alone in its test binary, so no other test allocates while the loop is counted; only
//! the loop's own calls are inside the counted windows.

#![allow(clippy::panic, reason = "a test fails by panicking")]

mod injection;

use std::alloc::System;

use injection::{Injection, paused, start};
use stats_alloc::{INSTRUMENTED_SYSTEM, Region, StatsAlloc};
use swingarm::Joint;
use swingarm::control::Phase;
use swingarm::control::scenario::{K1207I_JOINT2, PLANAR_FIG5, PLANAR_LINE, Run, Scenario};
use swingarm::failure::FailureKinematics;
use swingarm_generated::{K1207i, Planar3R};

#[global_allocator]
static GLOBAL: &StatsAlloc<System> = &INSTRUMENTED_SYSTEM;

/// Allocations while `ticks` ticks of `run` are stepped and actuated, each tick's
/// measurement passed through `feed`.
fn counted<A: FailureKinematics<N>, const N: usize>(
    run: &mut Run<'_, A, N>,
    ticks: usize,
    mut feed: impl FnMut(usize, &swingarm::control::Measurement<N>) -> swingarm::control::Measurement<N>,
) -> usize {
    let region = Region::new(GLOBAL);
    for tick in 0..ticks {
        let measured = run.measure();
        let command = run.step(&feed(tick, &measured));
        if run.actuate(&command).is_err() {
            break;
        }
    }
    let change = region.change();
    change.allocations + change.reallocations
}

/// The regular loop through every phase, then the fault path from every paused tick.
fn scenario<A: FailureKinematics<N>, const N: usize>(arm: &A, scenario: &Scenario<N>) {
    let mut run = start(arm, scenario);
    let mut allocations = 0;
    while !matches!(run.controller().phase(), Phase::Holding { .. }) && run.time() < 90.0 {
        allocations += counted(&mut run, 1, |_, m| *m);
        assert!(run.controller().fault().is_none(), "{}", scenario.name);
    }
    assert!(matches!(run.controller().phase(), Phase::Holding { .. }));
    assert_eq!(
        allocations, 0,
        "{}: allocations on the regular path",
        scenario.name
    );
    let joint = Joint::<N>::all()
        .last()
        .unwrap_or_else(|| panic!("a joint"));
    for point in paused(arm, scenario) {
        for injection in [
            Injection::Value(f64::NAN),
            Injection::RateSpike(1e6),
            Injection::Frozen,
        ] {
            let mut run = point.run;
            let given = point.given;
            let allocations = counted(&mut run, 200, |tick, m| match tick {
                0 => injection.apply(joint, m, &given),
                _ => *m,
            });
            assert_eq!(
                allocations, 0,
                "{} in {}, {injection:?}: allocations on the fault path",
                scenario.name, point.phase
            );
        }
    }
}

#[test]
fn every_control_step_is_allocation_free_on_the_regular_and_the_fault_path() {
    scenario(&Planar3R, &PLANAR_FIG5);
    scenario(&Planar3R, &PLANAR_LINE);
    scenario(&K1207i, &K1207I_JOINT2);
}
