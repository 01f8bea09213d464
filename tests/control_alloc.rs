//! The control loop of Fig. 5's scenario as an embedded controller runs it, at 1 kHz on the
//! generated planar arm: no step allocates (controller and plant, counted by a counting
//! global allocator), and every controller step fits in the control period.
//!
//! Alone in its test binary, so no other test allocates while the loop is counted; only
//! the loop's own calls are inside the counted windows.

#![allow(clippy::panic, reason = "a test fails by panicking")]

use std::alloc::System;
use std::time::Instant;

use stats_alloc::{INSTRUMENTED_SYSTEM, Region, StatsAlloc};
use swingarm::control::scenario::{PLANAR_FIG5, lock_ranges};
use swingarm::control::{Controller, Phase, Plant};
use swingarm::{Arm, Config, Joint};
use swingarm_generated::Planar3R;

#[global_allocator]
static GLOBAL: &StatsAlloc<System> = &INSTRUMENTED_SYSTEM;

/// Each controller step's time is the least of `REPEATS` runs from the same state (the
/// controller is `Copy`), which removes interruptions by other processes; the worst of
/// those must be under the 1 ms control period.
#[test]
fn every_control_step_is_allocation_free_and_within_the_period() {
    const REPEATS: usize = 3;
    let (scenario, arm) = (PLANAR_FIG5, Planar3R);
    let settings = scenario.settings();
    let start = Config::from(scenario.start);
    let failed = Joint::new(scenario.failed).unwrap_or_else(|| panic!("joint 1"));
    let ranges = lock_ranges(&arm);
    let target = scenario.target.into();
    let mut controller = Controller::new(&arm, settings, ranges, &start, target, scenario.duration)
        .unwrap_or_else(|why| panic!("{why}"));
    let mut plant = Plant::new(arm.chain(), scenario.motor, start, 1);
    let (mut worst, mut total, mut ticks, mut allocations) = (0.0f64, 0.0f64, 0usize, 0usize);
    while !matches!(controller.phase(), Phase::Holding { .. }) && ticks < 60_000 {
        if plant.failed().is_none() && controller.time() >= scenario.failure_time {
            plant.fail(failed, scenario.failure);
        }
        let counted = Region::new(GLOBAL);
        let measured = plant.measure();
        let (mut best, mut stepped) = (f64::INFINITY, None);
        for _ in 0..REPEATS {
            let mut attempt = controller;
            let clock = Instant::now();
            let command = attempt.step(&measured);
            best = best.min(clock.elapsed().as_secs_f64());
            stepped = Some((attempt, command));
        }
        let Some((next, command)) = stepped else {
            panic!("no step")
        };
        let advanced = plant.advance(&command, settings.period);
        let change = counted.change();
        allocations += change.allocations + change.reallocations;
        controller = next;
        (worst, total, ticks) = (worst.max(best), total + best, ticks + 1);
        assert!(advanced.is_ok(), "the plant: {advanced:?}");
        assert!(!matches!(controller.phase(), Phase::Faulted { .. }));
    }
    assert!(
        matches!(controller.phase(), Phase::Holding { .. }),
        "arrived within 60 s"
    );
    assert_eq!(allocations, 0, "allocations in {ticks} control steps");
    println!(
        "{ticks} control steps: worst {:.1} µs, mean {:.2} µs, period {:.0} µs",
        worst * 1e6,
        total / ticks as f64 * 1e6,
        settings.period * 1e6
    );
    assert!(
        worst < settings.period,
        "the slowest step took {worst:.2e} s, more than the control period"
    );
}
