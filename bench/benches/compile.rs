//! Compile cost: what `robot!` does for the K-1207i (load and validate the description,
//! derive, decide the facts, emit every entry point) and what `swingarm compile` adds
//! (formatting with prettyplease), with its run-time payload and without; the same for general spatial chains of 4, 8 and 12
//! joints (`swingarm_bench::chain`; `bench/compile_cost.sh` adds peak memory, 2 to 12).

#![allow(clippy::expect_used, missing_docs, reason = "benchmark harness")]

use criterion::{Criterion, criterion_group, criterion_main};
use std::hint::black_box;
use std::path::Path;

fn compile(c: &mut Criterion) {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../robots/k1207i.toml");
    let model = swingarm_codegen::load(&path)
        .expect("the bundled K-1207i loads")
        .model;
    let declaration = swingarm_codegen::describe::declaration_of(&model);
    let mut group = c.benchmark_group("compile_k1207i");
    group.sample_size(10);
    group.bench_function("load_and_emit", |b| {
        b.iter(|| {
            let model = swingarm_codegen::load(black_box(&path))
                .expect("the bundled K-1207i loads")
                .model;
            let derivation = swingarm_codegen::derive(&model).expect("the K-1207i derives");
            swingarm_codegen::emit::arm(&derivation, &declaration)
        })
    });
    // The same without the run-time parameters: what the payload's code adds.
    group.bench_function("load_and_emit_without_parameters", |b| {
        b.iter(|| {
            let mut model = swingarm_codegen::load(black_box(&path))
                .expect("the bundled K-1207i loads")
                .model;
            model.parameters = Default::default();
            let derivation = swingarm_codegen::derive(&model).expect("the K-1207i derives");
            swingarm_codegen::emit::arm(&derivation, &declaration)
        })
    });
    group.bench_function("source_file", |b| {
        b.iter(|| swingarm_codegen::source_file(black_box(&model), "k1207i.toml", "-"))
    });
    group.finish();
}

fn chains(c: &mut Criterion) {
    let mut group = c.benchmark_group("compile_chain");
    group.sample_size(10);
    for joints in [4, 8, 12] {
        let text = swingarm_bench::chain::urdf(joints);
        let options = swingarm_codegen::describe::urdf::UrdfOptions::default();
        let file = format!("chain{joints}.urdf");
        group.bench_function(format!("{joints}_joints"), |b| {
            b.iter(|| {
                let model =
                    swingarm_codegen::describe::urdf::parse(black_box(&text), &file, &options)
                        .expect("the generated chain is valid")
                        .model;
                swingarm_codegen::source_file(&model, &file, "-").expect("the chain compiles")
            })
        });
    }
    group.finish();
}

criterion_group!(benches, compile, chains);
criterion_main!(benches);
