//! Batch evaluation against one configuration at a time, in one run, on the K-1207i:
//! joint 2's swing angle (value; with gradient; with gradient and Hessian) at 1024
//! configurations within the limits, from the numeric reference (dual numbers), from
//! `BatchReference` one configuration a call and [`swingarm::batch::LANES`] a call (the
//! `*_batch` methods), and from the generated code one at a time; then the range finder
//! and the table on the reference and on `BatchReference`. Every group reports
//! throughput (configurations or analyses per second): the ratios within a group are the
//! gain.

#![allow(clippy::expect_used, missing_docs, reason = "benchmark harness")]

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use std::hint::black_box;
use swingarm::batch::BatchReference;
use swingarm::ranges::{RangeOptions, joint_ranges};
use swingarm::sample::Sampler;
use swingarm::table::Table;
use swingarm::{Arm, Config, Joint, Reference, Swing, SwingAngles};
use swingarm_generated::K1207i;

const COUNT: usize = 1024;

fn configurations() -> Vec<Config<7>> {
    let mut sampler = Sampler::new(0xba7c4);
    let limits = K1207i.chain().limits();
    (0..COUNT).map(|_| sampler.config(&limits)).collect()
}

/// One order of derivatives: one at a time on `reference`, `batch` and `K1207i`, and
/// `batch`'s batch method, each over every configuration.
macro_rules! order {
    ($c:expr, $arms:expr, $name:literal, $one:ident, $many:ident) => {{
        let (reference, batch, q) = $arms;
        let joint = Joint::<7>::new(2).expect("joint 2");
        let mut group = $c.benchmark_group(concat!("k1207i/joint2_", $name));
        group.throughput(Throughput::Elements(COUNT as u64));
        let mut out = vec![Swing::Invalid; COUNT];
        group.bench_function("reference/one_at_a_time", |b| {
            b.iter(|| {
                q.iter()
                    .map(|q| reference.$one(joint, black_box(q)))
                    .fold(0.0, |s, w| s + w.angle())
            })
        });
        group.bench_function("batch/one_at_a_time", |b| {
            b.iter(|| {
                q.iter()
                    .map(|q| batch.$one(joint, black_box(q)))
                    .fold(0.0, |s, w| s + w.angle())
            })
        });
        group.bench_function("batch/lanes", |b| {
            b.iter(|| {
                batch
                    .$many(joint, black_box(q), &mut out)
                    .map(|()| out[COUNT - 1].angle())
            })
        });
        group.bench_function("generated/one_at_a_time", |b| {
            b.iter(|| {
                q.iter()
                    .map(|q| K1207i.$one(joint, black_box(q)))
                    .fold(0.0, |s, w| s + w.angle())
            })
        });
        group.finish();
    }};
}

fn evaluations(c: &mut Criterion) {
    let reference = Reference::new("K1207i", *K1207i.chain());
    let batch = BatchReference::from_reference(reference.clone());
    let q = configurations();
    let arms = (&reference, &batch, &q);
    order!(c, arms, "value", swing_angle, swing_angles_batch);
    order!(c, arms, "gradient", swing_gradient, swing_gradients_batch);
    order!(c, arms, "hessian", swing_hessian, swing_hessians_batch);
}

fn analyses(c: &mut Criterion) {
    let reference = Reference::new("K1207i", *K1207i.chain());
    let batch = BatchReference::from_reference(reference.clone());
    let options = RangeOptions::default();
    let mut group = c.benchmark_group("k1207i/analysis");
    group.sample_size(10);
    group.throughput(Throughput::Elements(1));
    group.bench_function("ranges/reference", |b| {
        b.iter(|| joint_ranges(&reference, black_box(&options)))
    });
    group.bench_function("ranges/batch", |b| {
        b.iter(|| joint_ranges(&batch, black_box(&options)))
    });
    let ranges = joint_ranges(&batch, &options).expect("the K-1207i is admissible");
    group.bench_function("table/reference", |b| {
        b.iter(|| Table::build(&reference, "K1207i", black_box(&ranges)))
    });
    group.bench_function("table/batch", |b| {
        b.iter(|| Table::build(&batch, "K1207i", black_box(&ranges)))
    });
    group.finish();
}

criterion_group!(benches, evaluations, analyses);
criterion_main!(benches);
