//! Eq. 9's terms for both bundled robots, as a controller would evaluate them each cycle:
//! the mass matrix (composite rigid bodies), the recursive Newton–Euler torques, all terms
//! at once, forward dynamics (planar arm; the K-1207i's point masses make its M singular),
//! and the settling figures of Eqs. 13–15.

#![allow(clippy::expect_used, missing_docs, reason = "benchmark harness")]

mod common;

use common::middle;
use criterion::{Criterion, criterion_group, criterion_main};
use std::hint::black_box;
use swingarm::dynamics::{
    Gravity, JointVector, Motor, forward_dynamics, mass_matrix, motion_terms, rnea, settling,
};
use swingarm::{Joint, SwingAngles};
use swingarm_generated::{K1207i, Planar3R};

fn bench_arm<const N: usize, A: SwingAngles<N>>(c: &mut Criterion, name: &str, arm: &A) {
    let chain = arm.chain();
    let q = middle(&chain.limits());
    let qd = JointVector::<N>::from_fn(|k, _| 0.5 - 0.1 * k as f64);
    let joint = Joint::<N>::new(2).expect("both arms have a joint 2");
    let mut group = c.benchmark_group(name);
    group.bench_function("mass_matrix", |b| {
        b.iter(|| mass_matrix(chain, black_box(&q)))
    });
    group.bench_function("rnea", |b| {
        b.iter(|| rnea(chain, black_box(&q), &qd, &qd, Gravity::On))
    });
    group.bench_function("motion_terms", |b| {
        b.iter(|| motion_terms(chain, black_box(&q), &qd))
    });
    group.bench_function("forward_dynamics", |b| {
        b.iter(|| forward_dynamics(chain, black_box(&q), &qd, &qd))
    });
    group.bench_function("settling_joint2", |b| {
        b.iter(|| settling(arm, joint, black_box(&q), Motor::NONE))
    });
    group.finish();
}

fn dynamics(c: &mut Criterion) {
    bench_arm(c, "planar3r", &Planar3R);
    bench_arm(c, "k1207i", &K1207i);
}

criterion_group!(benches, dynamics);
criterion_main!(benches);
