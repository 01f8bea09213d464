//! Stepping the controller and simulating the arm through the interface allocate
//! nothing after construction, on the regular path and the fault path: a counting global
//! allocator around Fig. 5's first 1.5 s (the failure, its detection, balancing) and a
//! hostile measurement. Alone in its test binary, so no other test's allocations count.

#![allow(
    unsafe_code,
    clippy::panic,
    clippy::undocumented_unsafe_blocks,
    reason = "a test of a C interface calls it as C does; a test fails by panicking"
)]

use std::alloc::System;
use std::ptr::null_mut;

use stats_alloc::{INSTRUMENTED_SYSTEM, Region, StatsAlloc};
use swingarm_capi::error::OK;
use swingarm_capi::ffi::*;
use swingarm_capi::types::*;

#[global_allocator]
static GLOBAL: &StatsAlloc<System> = &INSTRUMENTED_SYSTEM;

const START: [f64; 3] = [-1.2, 0.4, 0.3];
const TARGET: [f64; 3] = [-2.5, 0.0, 0.0];
/// A K_1 for joint 1, so that construction does not run the range finder.
const RANGES: [f64; 6] = [-2.6, -2.2, f64::NAN, f64::NAN, f64::NAN, f64::NAN];

fn controller() -> *mut SwingarmController {
    let mut s = swingarm_capi::arms::default_settings();
    s.weights[..3].copy_from_slice(&[9.0, 4.0, 1.0]);
    let mut out = null_mut();
    let code = unsafe {
        swingarm_controller_new(
            ARM_PLANAR3R,
            &s,
            RANGES.as_ptr(),
            START.as_ptr(),
            TARGET.as_ptr(),
            20.0,
            &mut out,
            null_mut(),
            0,
        )
    };
    assert_eq!(code, OK);
    out
}

fn plant() -> *mut SwingarmPlant {
    let mut out = null_mut();
    let code = unsafe {
        swingarm_plant_new(
            ARM_PLANAR3R,
            0.0,
            0.0,
            START.as_ptr(),
            1,
            &mut out,
            null_mut(),
            0,
        )
    };
    assert_eq!(code, OK);
    out
}

#[test]
fn stepping_and_simulating_allocate_nothing() {
    let (c, p) = (controller(), plant());
    let mut measured = SwingarmMeasurement {
        q: [0.0; MAX_JOINTS],
        qd: [0.0; MAX_JOINTS],
    };
    let mut command = SwingarmCommand::ZERO;
    let region = Region::new(GLOBAL);
    // Through the failure at 0.5 s, its detection and the start of balancing.
    for tick in 0..1500 {
        if tick == 500 {
            assert_eq!(unsafe { swingarm_plant_fail(p, 1, MODE_LOCKED) }, OK);
        }
        assert_eq!(unsafe { swingarm_plant_measure(p, &mut measured) }, OK);
        assert_eq!(
            unsafe { swingarm_controller_step(c, &measured, &mut command) },
            OK
        );
        assert_eq!(
            unsafe { swingarm_plant_advance(p, &command, 1e-3, null_mut(), 0) },
            OK
        );
    }
    // The fault path too.
    measured.qd[0] = f64::INFINITY;
    assert_eq!(
        unsafe { swingarm_controller_step(c, &measured, &mut command) },
        OK
    );
    let change = region.change();
    assert_eq!((change.allocations, change.reallocations), (0, 0));
    let mut phase = -1;
    assert_eq!(
        unsafe { swingarm_controller_phase(c, &mut phase, null_mut()) },
        OK
    );
    assert_eq!(phase, PHASE_FAULTED);
    unsafe {
        swingarm_controller_free(c);
        swingarm_plant_free(p);
    }
}
