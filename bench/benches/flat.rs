//! Nanoseconds per evaluation of every variant of `swingarm_bench::VARIANTS` in one run:
//! the generated flat entry points, the `Swing`-returning ones, and the numeric reference
//! (plain `f64` values; num-dual dual and hyper-dual numbers for the derivatives), each
//! over the same cycle of configurations. Report the ratios reference / generated.

#![allow(missing_docs, reason = "benchmark harness")]

use criterion::{Criterion, criterion_group, criterion_main};
use std::hint::black_box;
use swingarm_bench::{Outputs, VARIANTS, configurations, evaluate};

fn flat(c: &mut Criterion) {
    let qs = configurations(64);
    let mut group = c.benchmark_group("k1207i");
    for variant in &VARIANTS {
        let mut out = Outputs::default();
        let mut next = qs.iter().cycle();
        group.bench_function(variant.name, |b| {
            b.iter(|| {
                let q = next.next().unwrap_or(&qs[0]);
                evaluate(variant, black_box(q), &mut out);
                black_box(&out);
            })
        });
    }
    group.finish();
}

criterion_group!(benches, flat);
criterion_main!(benches);
