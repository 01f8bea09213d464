//! Wall-clock time of one controller step, generated code against the numeric reference
//! in one run: for each bundled scenario, in each phase, the first step and the step with
//! the most calls of the arm (by `swingarm_bench::control::worst_ticks`). Report the
//! ratios reference / generated. These are times on this machine under its load; the
//! machine-independent bounds are the counted one (`tests/control_work.rs`) and the
//! instruction counts (`control_instructions.sh`).

#![allow(clippy::expect_used, missing_docs, reason = "benchmark harness")]

use criterion::{Criterion, criterion_group, criterion_main};
use std::hint::black_box;
use swingarm::Reference;
use swingarm::control::scenario::{K1207I_JOINT2, PLANAR_FIG5, PLANAR_LINE, Scenario};
use swingarm::failure::FailureKinematics;
use swingarm_bench::control::{counted_steps, paused};
use swingarm_generated::{K1207i, Planar3R};

/// The steps of `scenario` worth timing: per phase, the first and the one with the most
/// calls (the earliest of equals).
fn ticks<A: FailureKinematics<N>, const N: usize>(
    arm: &A,
    scenario: &Scenario<N>,
) -> Vec<(u64, String)> {
    let steps = counted_steps(arm, scenario).expect("the scenario runs");
    let mut phases: Vec<&str> = steps.iter().map(|s| s.phase).collect();
    phases.dedup();
    let mut picked = Vec::new();
    for phase in phases {
        let of_phase = || steps.iter().filter(|s| s.phase == phase);
        let first = of_phase().next().expect("a step").tick;
        let most = of_phase()
            .max_by_key(|s| (s.work.total(), std::cmp::Reverse(s.tick)))
            .expect("a step")
            .tick;
        picked.push((first, format!("{phase}/first")));
        if most != first {
            picked.push((most, format!("{phase}/most_calls")));
        }
    }
    picked.sort_by_key(|(tick, _)| *tick);
    picked
}

fn bench_scenario<A: FailureKinematics<N>, const N: usize>(
    c: &mut Criterion,
    implementation: &str,
    arm: &A,
    scenario: &Scenario<N>,
    ticks: &[(u64, String)],
) {
    let at: Vec<u64> = ticks.iter().map(|(tick, _)| *tick).collect();
    let points = paused(arm, scenario, &at).expect("the scenario replays");
    let mut group = c.benchmark_group(format!("step/{}", scenario.name));
    for (point, (_, name)) in points.iter().zip(ticks) {
        group.bench_function(format!("{implementation}/{name}"), |b| {
            b.iter(|| point.controller.clone().step(black_box(&point.measured)))
        });
    }
    group.finish();
}

fn control(c: &mut Criterion) {
    for scenario in [PLANAR_FIG5, PLANAR_LINE] {
        let ticks = ticks(&Planar3R, &scenario);
        bench_scenario(c, "generated", &Planar3R, &scenario, &ticks);
        let reference = Reference::new("Planar3R", *swingarm::Arm::chain(&Planar3R));
        bench_scenario(c, "reference", &reference, &scenario, &ticks);
    }
    let ticks = ticks(&K1207i, &K1207I_JOINT2);
    bench_scenario(c, "generated", &K1207i, &K1207I_JOINT2, &ticks);
}

criterion_group!(benches, control);
criterion_main!(benches);
