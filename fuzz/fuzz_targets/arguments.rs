//! Command-line values: every typed argument parser of `swingarm` answers any text, and a
//! value accepted is finite and within the bound its help text documents.
#![no_main]

use libfuzzer_sys::fuzz_target;
use swingarm_cli::args::{self, DURATIONS, MAX_ANGLE, MAX_DISTANCE, MAX_OFFSET_DEG, MAX_STEPS};

/// `Ok` values of `values` are finite and within `[lower, upper]`.
fn within(values: &[f64], (lower, upper): (f64, f64)) {
    for &x in values {
        assert!(x.is_finite() && lower <= x && x <= upper, "{x}");
    }
}

fuzz_target!(|data: &[u8]| {
    let Some((&selector, rest)) = data.split_first() else {
        return;
    };
    let Ok(text) = std::str::from_utf8(rest) else {
        return;
    };
    let angle = (-MAX_ANGLE, MAX_ANGLE);
    match selector % 10 {
        0 => {
            if let Ok(a) = args::angles(text) {
                within(&a.0, angle);
            }
        }
        1 => {
            if let Ok(x) = args::one_angle(text) {
                within(&[x], angle);
            }
        }
        2 => {
            if let Ok(r) = args::lock_range(text) {
                within(&[r.lower, r.upper], angle);
                assert!(r.lower < r.upper);
            }
        }
        3 => {
            if let Ok(p) = args::point(text) {
                within(&p.0, (-MAX_DISTANCE, MAX_DISTANCE));
            }
        }
        4 => {
            if let Ok(w) = args::weights(text) {
                within(&w.0, args::WEIGHTS);
            }
        }
        5 => {
            if let Ok(t) = args::duration(text) {
                within(&[t], DURATIONS);
            }
        }
        6 => {
            if let Ok(d) = args::durations(text) {
                within(&d.0, DURATIONS);
                assert!(d.0.len() <= args::MAX_RUNS);
            }
        }
        7 => {
            if let Ok(n) = args::steps(text) {
                assert!((1..=MAX_STEPS).contains(&n));
            }
        }
        8 => {
            if let Ok(x) = args::offset_deg(text) {
                within(&[x], (-MAX_OFFSET_DEG, MAX_OFFSET_DEG));
            }
        }
        _ => {
            if let Ok(name) = args::robot_name(text) {
                assert!(!name.is_empty() && name.chars().count() <= args::MAX_NAME);
            }
        }
    }
});
