//! The guaranteed post-failure workspaces of the planar arm (Fig. 4) with the default
//! options, generated code against the numeric reference.

#![allow(clippy::expect_used, missing_docs, reason = "benchmark harness")]

use criterion::{Criterion, criterion_group, criterion_main};
use std::hint::black_box;
use swingarm::workspace::{WorkspaceOptions, workspaces};
use swingarm::{Arm, Reference};
use swingarm_generated::Planar3R;

fn planar_workspaces(c: &mut Criterion) {
    let options = WorkspaceOptions::default();
    let reference = Reference::new(Planar3R.name(), *Planar3R.chain());
    let mut group = c.benchmark_group("workspace/planar3r");
    group.sample_size(10);
    group.bench_function("generated", |b| {
        b.iter(|| workspaces(black_box(&Planar3R), &options).expect("the planar arm is planar"))
    });
    group.bench_function("reference", |b| {
        b.iter(|| workspaces(black_box(&reference), &options).expect("the planar arm is planar"))
    });
    group.finish();
}

criterion_group!(benches, planar_workspaces);
criterion_main!(benches);
