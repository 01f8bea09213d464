//! Generated code against the numeric reference, in one run: every joint's swing angle
//! (value; value and gradient; value, gradient and Hessian) and joint 2 alone, for both
//! bundled robots. Report the ratios reference / generated.

#![allow(clippy::expect_used, missing_docs, reason = "benchmark harness")]

mod common;

use common::middle;
use criterion::{Criterion, criterion_group, criterion_main};
use std::hint::black_box;
use swingarm::{Joint, Reference, SwingAngles};
use swingarm_generated::{K1207i, Planar3R};

fn bench_arm<const N: usize, A: SwingAngles<N>>(c: &mut Criterion, name: &str, arm: &A) {
    let reference = Reference::new(arm.name(), *arm.chain());
    let q = middle(&arm.chain().limits());
    let joint =
        Joint::<N>::new(2).unwrap_or_else(|| Joint::<N>::all().next().expect("an arm has a joint"));
    let mut group = c.benchmark_group(name);
    group.bench_function("generated/values", |b| {
        b.iter(|| arm.swing_angles(black_box(&q)))
    });
    group.bench_function("reference/values", |b| {
        b.iter(|| reference.swing_angles(black_box(&q)))
    });
    group.bench_function("generated/gradients", |b| {
        b.iter(|| arm.swing_gradients(black_box(&q)))
    });
    group.bench_function("reference/gradients", |b| {
        b.iter(|| reference.swing_gradients(black_box(&q)))
    });
    group.bench_function("generated/hessians", |b| {
        b.iter(|| arm.swing_hessians(black_box(&q)))
    });
    group.bench_function("reference/hessians", |b| {
        b.iter(|| reference.swing_hessians(black_box(&q)))
    });
    group.bench_function("generated/joint2_hessian", |b| {
        b.iter(|| arm.swing_hessian(joint, black_box(&q)))
    });
    group.bench_function("reference/joint2_hessian", |b| {
        b.iter(|| reference.swing_hessian(joint, black_box(&q)))
    });
    group.finish();
}

fn swing_angles(c: &mut Criterion) {
    bench_arm(c, "k1207i", &K1207i);
    bench_arm(c, "planar3r", &Planar3R);
}

criterion_group!(benches, swing_angles);
criterion_main!(benches);
