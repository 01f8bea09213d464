//! One control step of the failure-tolerant controller (Fig. 5's scenario, in each phase
//! of the switching plan) on the generated planar arm and on the numeric reference, in
//! one run. Report the ratios reference / generated.

#![allow(clippy::expect_used, missing_docs, reason = "benchmark harness")]

use criterion::{Criterion, criterion_group, criterion_main};
use std::hint::black_box;
use swingarm::control::scenario::{PLANAR_FIG5, lock_ranges};
use swingarm::control::{Controller, Measurement, Plant};
use swingarm::failure::FailureKinematics;
use swingarm::{Config, Joint, Reference};
use swingarm_generated::Planar3R;

/// The controller and its measurement at the first tick of each phase of Fig. 5's
/// scenario, run on `arm`.
fn snapshots<A: FailureKinematics<3>>(
    arm: &A,
) -> Vec<(&'static str, Controller<'_, A, 3>, Measurement<3>)> {
    let scenario = PLANAR_FIG5;
    let settings = scenario.settings();
    let start = Config::from(scenario.start);
    let ranges = lock_ranges(arm);
    let mut controller = Controller::new(
        arm,
        settings,
        ranges,
        &start,
        scenario.target.into(),
        scenario.duration,
    )
    .expect("the scenario's controller");
    let mut plant = Plant::new(arm.chain(), scenario.motor, start, 1);
    let failed = Joint::new(scenario.failed).expect("joint 1");
    let mut taken: Vec<(&'static str, Controller<'_, A, 3>, Measurement<3>)> = Vec::new();
    while taken.len() < 5 && controller.time() < 60.0 {
        if plant.failed().is_none() && controller.time() >= scenario.failure_time {
            plant.fail(failed, scenario.failure);
        }
        let measured = plant.measure();
        let phase = controller.phase().name();
        if taken.last().is_none_or(|(name, _, _)| *name != phase) {
            taken.push((phase, controller, measured));
        }
        let command = controller.step(&measured);
        plant.advance(&command, settings.period).expect("the plant");
    }
    taken
}

fn control(c: &mut Criterion) {
    let reference = Reference::new("Planar3R", *swingarm::Arm::chain(&Planar3R));
    let mut group = c.benchmark_group("planar3r_step");
    for (name, controller, measured) in snapshots(&Planar3R) {
        group.bench_function(format!("generated/{name}"), |b| {
            b.iter(|| controller.clone().step(black_box(&measured)))
        });
    }
    for (name, controller, measured) in snapshots(&reference) {
        group.bench_function(format!("reference/{name}"), |b| {
            b.iter(|| controller.clone().step(black_box(&measured)))
        });
    }
    group.finish();
}

criterion_group!(benches, control);
criterion_main!(benches);
