//! Worst case against median: each entry point timed at 2000 reproducible random
//! configurations within the limits (each time the least of 5 rounds of 16 calls, so a
//! preempted round does not count), then the median, the 99th percentile and the worst
//! over configurations. Generated code is straight-line (no data-dependent loops), so its
//! worst case should stay near its median; the numeric reference, measured in the same
//! run, is the yardstick. Prints `worst / median` for each and `reference / generated`
//! at the median.

#![allow(missing_docs, reason = "benchmark harness")]

use std::hint::black_box;
use std::time::Instant;

use swingarm::{Config, JointLimits, Kinematics, Reference, SwingAngles};
use swingarm_generated::{K1207i, Planar3R};

const CONFIGS: usize = 2000;
const ROUNDS: usize = 5;
const CALLS: usize = 16;

/// Reproducible configurations within `limits` (SplitMix64).
fn configs<const N: usize>(limits: &[JointLimits; N]) -> Vec<Config<N>> {
    let mut state = 0x5EED_u64;
    let mut unit = move || {
        state = state.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = state;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
    };
    (0..CONFIGS)
        .map(|_| {
            Config::from_fn(|k, _| match limits[k] {
                JointLimits::Free => std::f64::consts::PI * (2.0 * unit() - 1.0),
                JointLimits::Range { lower, upper } => lower + (upper - lower) * unit(),
            })
        })
        .collect()
}

/// Median, 99th percentile and worst time per call (ns) of `f` over `configs`.
fn profile<const N: usize, T>(configs: &[Config<N>], f: impl Fn(&Config<N>) -> T) -> [f64; 3] {
    let mut times: Vec<f64> = configs
        .iter()
        .map(|q| {
            black_box(f(black_box(q)));
            (0..ROUNDS)
                .map(|_| {
                    let start = Instant::now();
                    for _ in 0..CALLS {
                        black_box(f(black_box(q)));
                    }
                    start.elapsed().as_nanos() as f64 / CALLS as f64
                })
                .fold(f64::INFINITY, f64::min)
        })
        .collect();
    times.sort_by(f64::total_cmp);
    let at = |p: f64| times[((times.len() - 1) as f64 * p) as usize];
    [at(0.5), at(0.99), at(1.0)]
}

fn report(what: &str, generated: [f64; 3], reference: [f64; 3]) {
    println!(
        "{what:<28} generated {:>9.1} ns median, p99/median {:.2}, worst/median {:.2} | reference {:>9.1} ns, p99/median {:.2}, worst/median {:.2} | reference/generated {:.1}",
        generated[0],
        generated[1] / generated[0],
        generated[2] / generated[0],
        reference[0],
        reference[1] / reference[0],
        reference[2] / reference[0],
        reference[0] / generated[0],
    );
}

fn bench_arm<const N: usize, A: Kinematics<N> + SwingAngles<N>>(arm: &A) {
    let reference = Reference::new(arm.name(), *arm.chain());
    let configs = configs(&arm.chain().limits());
    let name = arm.name();
    report(
        &format!("{name} values"),
        profile(&configs, |q| arm.swing_angles(q)),
        profile(&configs, |q| reference.swing_angles(q)),
    );
    report(
        &format!("{name} gradients"),
        profile(&configs, |q| arm.swing_gradients(q)),
        profile(&configs, |q| reference.swing_gradients(q)),
    );
    report(
        &format!("{name} hessians"),
        profile(&configs, |q| arm.swing_hessians(q)),
        profile(&configs, |q| reference.swing_hessians(q)),
    );
    report(
        &format!("{name} pose + Jacobian"),
        profile(&configs, |q| (arm.hand_pose(q), arm.jacobian(q))),
        profile(&configs, |q| {
            (reference.hand_pose(q), reference.jacobian(q))
        }),
    );
}

fn main() {
    // `cargo test --benches` runs bench binaries with `--bench` absent: keep that quick.
    if !std::env::args().any(|a| a == "--bench") {
        return;
    }
    println!("worst case against median over {CONFIGS} random configurations within limits");
    bench_arm(&Planar3R);
    bench_arm(&K1207i);
}
