//! The global analyses on generated code: every joint's post-failure range, and the full
//! table of Sec. 5.2, for both bundled robots.

#![allow(missing_docs, reason = "benchmark harness")]

use criterion::{Criterion, criterion_group, criterion_main};
use std::hint::black_box;
use swingarm::ranges::{RangeOptions, joint_ranges};
use swingarm::table::Table;
use swingarm_generated::{K1207i, Planar3R};

fn analyses(c: &mut Criterion) {
    let options = RangeOptions::default();
    let mut group = c.benchmark_group("analysis");
    group.sample_size(20);
    group.bench_function("k1207i/ranges", |b| {
        b.iter(|| joint_ranges(&K1207i, black_box(&options)))
    });
    let ranges = joint_ranges(&K1207i, &options).expect("the K-1207i is admissible");
    group.bench_function("k1207i/table", |b| {
        b.iter(|| Table::build(&K1207i, "K1207i", black_box(&ranges)))
    });
    group.bench_function("planar3r/ranges", |b| {
        b.iter(|| joint_ranges(&Planar3R, black_box(&options)))
    });
    group.finish();
}

criterion_group!(benches, analyses);
criterion_main!(benches);
