//! The Rust loop `bench.py` compares `swingarm.arms.K1207i.swing(q, gradient=True)` with:
//! the generated flat entry point `gradients_into` over `N` configurations (uniform in
//! ±π, SplitMix64), into preallocated arrays laid out as the Python package's (`θ̂` `N × 7`,
//! `∇` `N × 7 × 7`, states `N × 7`). Prints the best of five runs, in ns per
//! configuration, as JSON.

use std::time::Instant;

use swingarm::SwingState;
use swingarm::sample::Sampler;
use swingarm_generated::K1207i;

fn main() {
    let count: usize = std::env::args()
        .nth(1)
        .and_then(|n| n.parse().ok())
        .unwrap_or(1_000_000);
    let mut sampler = Sampler::new(7);
    let q: Vec<[f64; 7]> = (0..count)
        .map(|_| {
            core::array::from_fn(|_| sampler.between(-core::f64::consts::PI, core::f64::consts::PI))
        })
        .collect();
    let mut theta = vec![[0.0; 7]; count];
    let mut gradient = vec![[0.0; 49]; count];
    let mut states = vec![[0u8; 7]; count];
    let mut best = f64::INFINITY;
    for _ in 0..5 {
        let start = Instant::now();
        run(&q, &mut theta, &mut gradient, &mut states);
        best = best.min(start.elapsed().as_secs_f64());
    }
    // As a Python call must: new output arrays each time.
    let mut fresh = f64::INFINITY;
    let mut checksum = 0.0;
    for _ in 0..5 {
        let start = Instant::now();
        let mut theta = vec![[0.0; 7]; count];
        let mut gradient = vec![[0.0; 49]; count];
        let mut states = vec![[0u8; 7]; count];
        run(&q, &mut theta, &mut gradient, &mut states);
        fresh = fresh.min(start.elapsed().as_secs_f64());
        checksum = theta.iter().flatten().sum::<f64>() + gradient.iter().flatten().sum::<f64>();
    }
    let per = |t: f64| t * 1e9 / count as f64;
    println!(
        "{{\"configurations\": {count}, \"ns_per_configuration\": {}, \"ns_per_configuration_fresh_outputs\": {}, \"checksum\": {checksum}}}",
        per(best),
        per(fresh)
    );
}

/// One pass over every configuration.
fn run(q: &[[f64; 7]], theta: &mut [[f64; 7]], gradient: &mut [[f64; 49]], states: &mut [[u8; 7]]) {
    for (((q, theta), gradient), states) in q.iter().zip(theta).zip(gradient).zip(states) {
        let found = K1207i::gradients_into(q, theta, gradient);
        for (state, found) in states.iter_mut().zip(found) {
            *state = match found {
                SwingState::Regular => 0,
                SwingState::AxisAligned => 1,
                SwingState::Inverted => 2,
                SwingState::Invalid => 3,
            };
        }
    }
}
