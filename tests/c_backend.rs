//! The C printer's output compiled and held to the generated Rust: for every bundled arm
//! (`generated/c/`) and every compiled fixture (its C made now, from
//! `tests/fixtures/random_arm_K.toml`), the system C compiler (and clang where present)
//! builds the files with `-std=c99 -ffp-contract=off -Wall -Wextra -Wpedantic -Werror`
//! and links a driver that calls every entry point at 1,000 configurations (and at some
//! that are not finite); each answer must be the generated Rust's bit for bit (the C
//! runtime computes the sines, cosines and arctangents as the Rust's `swingarm::math`
//! does, operation for operation, and without contraction into fused multiply-adds the
//! two languages round alike), with the same swing states and the same entries written,
//! whether the runtime's batches are vectors (gcc's and clang's extensions, in SSE2 or
//! the machine's own registers) or computed lane by lane (`-DSWINGARM_NO_VECTORS`).
//! It is stricter than the 1e-12. A C++
//! compiler must accept every header, all of them in one translation unit, and the C
//! compiler the five bundled sources in one (a unity build).
//!
//! Without a C compiler the test says what it skipped; under `SWINGARM_CI` it fails.

#![allow(clippy::panic, reason = "a test fails by panicking")]

mod common;
#[allow(unreachable_pub, reason = "a module of this test crate")]
#[path = "c_backend/driver.rs"]
mod driver;
#[allow(unreachable_pub, reason = "a module of this test crate")]
#[path = "c_backend/tools.rs"]
mod tools;

#[rustfmt::skip]
#[allow(dead_code, unreachable_pub, reason = "generated items this test does not all use")]
#[path = "fixtures/random_arm_1.rs"]
mod random_arm_1;
#[rustfmt::skip]
#[allow(dead_code, unreachable_pub, reason = "generated items this test does not all use")]
#[path = "fixtures/random_arm_2.rs"]
mod random_arm_2;
#[rustfmt::skip]
#[allow(dead_code, unreachable_pub, reason = "generated items this test does not all use")]
#[path = "fixtures/random_arm_3.rs"]
mod random_arm_3;
#[rustfmt::skip]
#[allow(dead_code, unreachable_pub, reason = "generated items this test does not all use")]
#[path = "fixtures/random_arm_4.rs"]
mod random_arm_4;

use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};

use common::Sampler;
use driver::{Flat, Word, input, parse};
use swingarm_generated::{K1207i, Panda, Planar3R, UR5, XArm7};

flat!(Planar3R, 3);
flat!(K1207i, 7);
flat!(Panda, 7);
flat!(UR5, 6);
flat!(XArm7, 7);
flat!(random_arm_1::RandomArm1, 2);
flat!(random_arm_2::RandomArm2, 3);
flat!(random_arm_3::RandomArm3, 4);
flat!(random_arm_4::RandomArm4, 5);

/// The configurations drawn per arm.
const CONFIGURATIONS: usize = 1000;

fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

/// A fresh folder for `name`'s build.
fn scratch(name: &str) -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR"))
        .join("c_backend")
        .join(name);
    let _ = std::fs::remove_dir_all(&dir);
    if let Err(e) = std::fs::create_dir_all(&dir) {
        panic!("{}: {e}", dir.display());
    }
    dir
}

fn write(path: &Path, text: &str) {
    if let Err(e) = std::fs::write(path, text) {
        panic!("{}: {e}", path.display());
    }
}

fn copy(from: &Path, to: &Path) {
    if let Err(e) = std::fs::copy(from, to) {
        panic!("{} to {}: {e}", from.display(), to.display());
    }
}

/// `count` configurations: drawn in `[−2π, 2π]` per joint, exact zeros, quarter turns,
/// and some with a NaN or an infinity.
fn configurations<const N: usize>(seed: u64, count: usize) -> Vec<[f64; N]> {
    let mut sampler = Sampler::new(seed);
    let tau = std::f64::consts::TAU;
    let mut all: Vec<[f64; N]> = vec![[0.0; N], [std::f64::consts::FRAC_PI_2; N]];
    let mut bad = [0.5; N];
    bad[N - 1] = f64::NAN;
    all.push(bad);
    bad[N - 1] = f64::INFINITY;
    all.push(bad);
    while all.len() < count {
        all.push(std::array::from_fn(|_| sampler.between(-tau, tau)));
    }
    all
}

/// Whether two words agree: the same state, or the same bits (NaNs of any payload
/// counting as one).
fn agree(c: Word, rust: Word) -> bool {
    match (c, rust) {
        (Word::State(a), Word::State(b)) => a == b,
        (Word::Number(a), Word::Number(b)) => {
            (a.is_nan() && b.is_nan()) || a.to_bits() == b.to_bits()
        }
        _ => false,
    }
}

/// Builds `stem`'s C in `dir` with `compiler`, links the driver, runs it on every
/// configuration and compares each line with the Rust answers.
fn check<A: Flat<N>, const N: usize>(
    arm: &A,
    stem: &str,
    dir: &Path,
    compiler: &str,
    optimisation: &str,
    seed: u64,
) -> Result<(), String> {
    write(&dir.join("driver.c"), &driver::source(stem, N));
    let source = format!("{stem}.c");
    let mut flags: Vec<&str> = tools::STRICT.to_vec();
    flags.extend(optimisation.split_whitespace());
    flags.extend(["-c", &source]);
    tools::run(dir, compiler, &flags)?;
    let mut flags: Vec<&str> = tools::STRICT.to_vec();
    flags.extend(["-O1", "-c", "driver.c"]);
    tools::run(dir, compiler, &flags)?;
    let object = format!("{stem}.o");
    tools::run(dir, compiler, &["-o", "driver", "driver.o", &object, "-lm"])?;
    let configurations = configurations::<N>(seed, CONFIGURATIONS);
    let text: String = configurations.iter().map(input).collect();
    let input_path = dir.join("input.txt");
    write(&input_path, &text);
    let stdin = std::fs::File::open(&input_path).map_err(|e| e.to_string())?;
    let output = Command::new(dir.join("driver"))
        .stdin(Stdio::from(stdin))
        .output()
        .map_err(|e| format!("the driver: {e}"))?;
    if !output.status.success() {
        return Err(format!(
            "{stem} ({compiler}): the driver failed: {}",
            output.status
        ));
    }
    let stdout = String::from_utf8_lossy(&output.stdout);
    let lines: Vec<&str> = stdout.lines().collect();
    if lines.len() != configurations.len() {
        return Err(format!(
            "{stem} ({compiler}): the driver answered {} of {} configurations",
            lines.len(),
            configurations.len()
        ));
    }
    for (q, line) in configurations.iter().zip(lines) {
        let c = parse(line)?;
        let rust = driver::expected(arm, q);
        if c.len() != rust.len() {
            return Err(format!(
                "{stem} ({compiler}) at {q:?}: {} words from C, {} from Rust",
                c.len(),
                rust.len()
            ));
        }
        if let Some(k) = (0..c.len()).find(|&k| !agree(c[k], rust[k])) {
            return Err(format!(
                "{stem} ({compiler}) at {q:?}: word {k} is {:?} in C and {:?} in Rust",
                c[k], rust[k]
            ));
        }
    }
    Ok(())
}

/// The C files of a bundled arm, as checked in.
fn bundled(stem: &str, dir: &Path) {
    for ext in ["h", "c"] {
        let name = format!("{stem}.{ext}");
        copy(&root().join("generated/c").join(&name), &dir.join(&name));
    }
}

/// The C files of fixture `number`, made now from its checked-in description.
fn fixture(number: usize, dir: &Path) -> String {
    let toml = format!("tests/fixtures/random_arm_{number}.toml");
    let model = match swingarm_codegen::load(&root().join(&toml)) {
        Ok(described) => described.model,
        Err(errors) => panic!("{toml}: {errors}"),
    };
    let files = match swingarm_codegen::c_files(&model, &toml, "cargo test --test c_backend") {
        Ok(files) => files,
        Err(error) => panic!("{toml}: {error}"),
    };
    write(&dir.join(files.header_name()), &files.header);
    write(&dir.join(files.source_name()), &files.source);
    files.stem
}

/// Every compiler on one arm, the arm's C built with each of `optimisations` (flags
/// separated by spaces): the runtime's four-lane batches as vectors, in SSE2 registers
/// or (`-march=native`) in those the machine has, or lane by lane
/// (`-DSWINGARM_NO_VECTORS`, the code of a compiler without vector extensions); none may
/// change a bit.
fn check_all<A: Flat<N>, const N: usize>(
    arm: &A,
    tools: &tools::Tools,
    name: &str,
    stem_of: impl Fn(&Path) -> String,
    optimisations: &[&str],
    seed: u64,
) {
    for compiler in &tools.c {
        for optimisation in optimisations {
            let flags = optimisation.replace(' ', "");
            let dir = scratch(&format!("{name}-{compiler}{flags}"));
            let stem = stem_of(&dir);
            if let Err(why) = check(arm, &stem, &dir, compiler, optimisation, seed) {
                panic!("{why}");
            }
        }
    }
}

/// The builds of a bundled arm's C: lightly and fully optimised, for the machine the
/// test runs on (its AVX or AVX-512 registers for the runtime's vectors; gcc 12's
/// straight-line vectoriser is off there, as it forms fused multiply-add-subtracts of
/// the bodies' products in spite of `-ffp-contract=off`), and without the vector
/// extensions.
const BATCHES: &[&str] = &[
    "-O1",
    "-O3",
    "-O3 -march=native -fno-tree-slp-vectorize",
    "-O3 -DSWINGARM_NO_VECTORS",
];

#[test]
fn the_bundled_arms_c_agrees_with_their_rust() {
    let Some(tools) = tools::tools("the C backend's bundled arms") else {
        return;
    };
    let copy = |stem: &'static str| {
        move |dir: &Path| {
            bundled(stem, dir);
            stem.to_string()
        }
    };
    check_all(&Planar3R, &tools, "planar3r", copy("planar3r"), BATCHES, 1);
    check_all(&K1207i, &tools, "k1207i", copy("k1207i"), BATCHES, 2);
    check_all(&Panda, &tools, "panda", copy("panda"), BATCHES, 3);
    check_all(&UR5, &tools, "ur5", copy("ur5"), BATCHES, 4);
    check_all(&XArm7, &tools, "xarm7", copy("xarm7"), BATCHES, 5);
}

#[test]
fn the_fixture_arms_c_agrees_with_their_rust() {
    let Some(tools) = tools::tools("the C backend's fixture arms") else {
        return;
    };
    let made = |number: usize| move |dir: &Path| fixture(number, dir);
    check_all(
        &random_arm_1::RandomArm1,
        &tools,
        "fixture1",
        made(1),
        &["-O1", "-O1 -DSWINGARM_NO_VECTORS"],
        11,
    );
    check_all(
        &random_arm_2::RandomArm2,
        &tools,
        "fixture2",
        made(2),
        &["-O1", "-O1 -DSWINGARM_NO_VECTORS"],
        12,
    );
    check_all(
        &random_arm_3::RandomArm3,
        &tools,
        "fixture3",
        made(3),
        &["-O1", "-O1 -DSWINGARM_NO_VECTORS"],
        13,
    );
    check_all(
        &random_arm_4::RandomArm4,
        &tools,
        "fixture4",
        made(4),
        &["-O1", "-O1 -DSWINGARM_NO_VECTORS"],
        14,
    );
}

const STEMS: [&str; 5] = ["planar3r", "k1207i", "panda", "ur5", "xarm7"];

#[test]
fn every_header_compiles_as_c_and_cxx_together_and_the_sources_as_one_unit() {
    let Some(tools) = tools::tools("the C backend's headers") else {
        return;
    };
    let dir = scratch("together");
    let mut all_headers = String::new();
    let mut all_sources = String::new();
    for stem in STEMS {
        bundled(stem, &dir);
        all_headers.push_str(&format!("#include \"{stem}.h\"\n"));
        all_sources.push_str(&format!("#include \"{stem}.c\"\n"));
    }
    // Twice: the include guards hold.
    let headers =
        format!("{all_headers}{all_headers}int main(void) {{ return PLANAR3R_DOF - 3; }}\n");
    write(&dir.join("headers.c"), &headers);
    write(&dir.join("headers.cpp"), &headers.replace("(void)", "()"));
    write(&dir.join("unity.c"), &all_sources);
    for compiler in &tools.c {
        let mut flags: Vec<&str> = tools::STRICT.to_vec();
        flags.extend(["-fsyntax-only", "headers.c"]);
        tools::run(&dir, compiler, &flags).unwrap_or_else(|e| panic!("{e}"));
        let mut flags: Vec<&str> = tools::STRICT.to_vec();
        flags.extend(["-O0", "-c", "unity.c"]);
        tools::run(&dir, compiler, &flags).unwrap_or_else(|e| panic!("{e}"));
    }
    match &tools.cxx {
        Some(cxx) => {
            let mut flags: Vec<&str> = tools::STRICT_CXX.to_vec();
            flags.extend(["-fsyntax-only", "headers.cpp"]);
            tools::run(&dir, cxx, &flags).unwrap_or_else(|e| panic!("{e}"));
        }
        None => eprintln!("skipped the headers under C++: no C++ compiler"),
    }
}

#[test]
fn the_generated_c_needs_only_standard_headers() {
    for stem in STEMS {
        for ext in ["h", "c"] {
            let path = root().join("generated/c").join(format!("{stem}.{ext}"));
            let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{e}"));
            let includes: Vec<&str> = text
                .lines()
                .filter(|l| l.trim_start().starts_with("#include"))
                .collect();
            let allowed = [
                format!("#include \"{stem}.h\""),
                "#include <math.h>".to_string(),
                "#include <stdint.h>".to_string(),
                "#include <string.h>".to_string(),
            ];
            for include in includes {
                assert!(
                    allowed.iter().any(|a| a == include),
                    "{}: {include}",
                    path.display()
                );
            }
            for word in ["malloc", "calloc", "free(", "static double", "static int"] {
                assert!(!text.contains(word), "{}: {word}", path.display());
            }
        }
    }
}
