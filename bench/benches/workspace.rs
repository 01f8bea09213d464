//! The guaranteed post-failure workspaces of the planar arm (Fig. 4) with the default
//! options, generated code against the numeric reference; and the spatial workspaces on
//! the voxel lattice (issue 22): the cost against the voxel size (the planar arm's
//! section at 20, 10 and 5 cm) and against the joint count (the UR5's six joints and
//! the K-1207i's seven at 40 cm), on all cores.

#![allow(clippy::expect_used, missing_docs, reason = "benchmark harness")]

use criterion::{Criterion, criterion_group, criterion_main};
use std::hint::black_box;
use swingarm::workspace::spatial::{SpatialOptions, spatial_workspaces};
use swingarm::workspace::{WorkspaceOptions, workspaces};
use swingarm::{Arm, Reference};
use swingarm_generated::{K1207i, Planar3R, UR5};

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

fn spatial(c: &mut Criterion) {
    let mut group = c.benchmark_group("workspace/spatial");
    group.sample_size(10);
    for voxel in [0.2, 0.1, 0.05] {
        let options = SpatialOptions {
            voxel,
            section: true,
            ..SpatialOptions::default()
        };
        group.bench_function(format!("planar3r section, {voxel} m voxels"), |b| {
            b.iter(|| spatial_workspaces(black_box(&Planar3R), &options).expect("a section"))
        });
    }
    let options = SpatialOptions {
        voxel: 0.4,
        ..SpatialOptions::default()
    };
    group.bench_function("ur5, 6 joints, 0.4 m voxels", |b| {
        b.iter(|| spatial_workspaces(black_box(&UR5), &options).expect("volumes"))
    });
    group.bench_function("k1207i, 7 joints, 0.4 m voxels", |b| {
        b.iter(|| spatial_workspaces(black_box(&K1207i), &options).expect("volumes"))
    });
    group.finish();
}

criterion_group!(benches, planar_workspaces, spatial);
criterion_main!(benches);
