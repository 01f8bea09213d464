//! The boundary holds: every pointer that must not be null is checked, every code out of
//! range is an argument error with a message, a hostile measurement is the controller's
//! fault path (every brake applied, finite torques) rather than an error, and the rates
//! are those of the runtime's failure-mode kinematics (Eqs. 21, 29, 32).

#![allow(
    unsafe_code,
    clippy::panic,
    clippy::undocumented_unsafe_blocks,
    reason = "a test of a C interface calls it as C does; a test fails by panicking"
)]

use std::ffi::{CStr, c_char};
use std::ptr::{null, null_mut};

use swingarm_capi::error::{CONTROL_ERROR, INVALID_ARGUMENT, NULL_POINTER, OK};
use swingarm_capi::ffi::*;
use swingarm_capi::types::*;

const START: [f64; 3] = [-1.2, 0.4, 0.3];
const TARGET: [f64; 3] = [-2.5, 0.0, 0.0];
/// Fig. 5's K_1, so that construction does not run the range finder in every test.
const RANGES: [f64; 6] = [-2.6, -2.2, f64::NAN, f64::NAN, f64::NAN, f64::NAN];

fn settings() -> SwingarmSettings {
    let mut s = swingarm_capi::arms::default_settings();
    s.weights[..3].copy_from_slice(&[9.0, 4.0, 1.0]);
    s
}

fn text(buffer: &[c_char]) -> String {
    unsafe { CStr::from_ptr(buffer.as_ptr()) }
        .to_string_lossy()
        .into_owned()
}

fn controller() -> *mut SwingarmController {
    let mut out = null_mut();
    let mut message = [0 as c_char; 256];
    let s = settings();
    let code = unsafe {
        swingarm_controller_new(
            ARM_PLANAR3R,
            &s,
            RANGES.as_ptr(),
            START.as_ptr(),
            TARGET.as_ptr(),
            20.0,
            &mut out,
            message.as_mut_ptr(),
            message.len(),
        )
    };
    assert_eq!(code, OK, "{}", text(&message));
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
fn null_pointers_are_errors_naming_them() {
    let mut message = [0 as c_char; 128];
    let s = settings();
    let mut out = null_mut();
    let code = unsafe {
        swingarm_controller_new(
            ARM_PLANAR3R,
            null(),
            null(),
            START.as_ptr(),
            TARGET.as_ptr(),
            20.0,
            &mut out,
            message.as_mut_ptr(),
            message.len(),
        )
    };
    assert_eq!(
        (code, text(&message).as_str()),
        (NULL_POINTER, "settings is a null pointer")
    );
    assert!(out.is_null());
    let code = unsafe {
        swingarm_controller_new(
            ARM_PLANAR3R,
            &s,
            null(),
            null(),
            TARGET.as_ptr(),
            20.0,
            &mut out,
            message.as_mut_ptr(),
            message.len(),
        )
    };
    assert_eq!(
        (code, text(&message).as_str()),
        (NULL_POINTER, "start is a null pointer")
    );
    let code = unsafe {
        swingarm_controller_new(
            ARM_PLANAR3R,
            &s,
            null(),
            START.as_ptr(),
            TARGET.as_ptr(),
            20.0,
            null_mut(),
            message.as_mut_ptr(),
            message.len(),
        )
    };
    assert_eq!(code, NULL_POINTER);
    let mut command = SwingarmCommand::ZERO;
    let measured = SwingarmMeasurement {
        q: [0.0; MAX_JOINTS],
        qd: [0.0; MAX_JOINTS],
    };
    assert_eq!(
        unsafe { swingarm_controller_step(null_mut(), &measured, &mut command) },
        NULL_POINTER
    );
    let c = controller();
    assert_eq!(
        unsafe { swingarm_controller_step(c, null(), &mut command) },
        NULL_POINTER
    );
    assert_eq!(
        unsafe { swingarm_controller_step(c, &measured, null_mut()) },
        NULL_POINTER
    );
    assert_eq!(
        unsafe { swingarm_controller_phase(null(), null_mut(), null_mut()) },
        NULL_POINTER
    );
    assert_eq!(
        unsafe { swingarm_controller_fault(null(), null_mut(), 0) },
        NULL_POINTER
    );
    assert_eq!(
        unsafe { swingarm_plant_measure(null(), null_mut()) },
        NULL_POINTER
    );
    assert_eq!(
        unsafe { swingarm_plant_advance(null_mut(), &command, 1e-3, null_mut(), 0) },
        NULL_POINTER
    );
    assert_eq!(
        unsafe { swingarm_plant_fail(null_mut(), 1, MODE_LOCKED) },
        NULL_POINTER
    );
    assert_eq!(
        unsafe { swingarm_hand_position(ARM_PLANAR3R, null(), null_mut()) },
        NULL_POINTER
    );
    assert_eq!(
        unsafe { swingarm_arm_dof(ARM_PLANAR3R, null_mut()) },
        NULL_POINTER
    );
    assert_eq!(
        unsafe { swingarm_settings_default(null_mut()) },
        NULL_POINTER
    );
    let w = [1.0; 3];
    assert_eq!(
        unsafe {
            swingarm_failure_rates(
                ARM_PLANAR3R,
                1,
                MODE_LOCKED,
                START.as_ptr(),
                w.as_ptr(),
                null(),
                null_mut(),
                null_mut(),
                0,
            )
        },
        NULL_POINTER
    );
    unsafe {
        swingarm_controller_free(c);
        swingarm_controller_free(null_mut());
        swingarm_plant_free(null_mut());
    }
}

#[test]
fn codes_out_of_range_are_argument_errors() {
    let mut dof = 0;
    assert_eq!(unsafe { swingarm_arm_dof(ARM_XARM7, &mut dof) }, OK);
    assert_eq!(dof, 7);
    assert_eq!(unsafe { swingarm_arm_dof(5, &mut dof) }, INVALID_ARGUMENT);
    assert_eq!(unsafe { swingarm_arm_dof(-1, &mut dof) }, INVALID_ARGUMENT);
    let p = plant();
    assert_eq!(
        unsafe { swingarm_plant_fail(p, 0, MODE_LOCKED) },
        INVALID_ARGUMENT
    );
    assert_eq!(
        unsafe { swingarm_plant_fail(p, 4, MODE_LOCKED) },
        INVALID_ARGUMENT
    );
    assert_eq!(unsafe { swingarm_plant_fail(p, 1, 7) }, INVALID_ARGUMENT);
    let mut command = SwingarmCommand::ZERO;
    command.brakes[0] = 9;
    let mut message = [0 as c_char; 128];
    let code =
        unsafe { swingarm_plant_advance(p, &command, 1e-3, message.as_mut_ptr(), message.len()) };
    assert_eq!(code, INVALID_ARGUMENT);
    assert!(
        text(&message).contains("brake switch"),
        "{}",
        text(&message)
    );
    let mut rates = [0.0; 3];
    let w = [1.0; 3];
    let v = [0.1, 0.0, 0.0];
    let code = unsafe {
        swingarm_failure_rates(
            ARM_PLANAR3R,
            4,
            MODE_LOCKED,
            START.as_ptr(),
            w.as_ptr(),
            v.as_ptr(),
            rates.as_mut_ptr(),
            message.as_mut_ptr(),
            message.len(),
        )
    };
    assert_eq!(code, INVALID_ARGUMENT);
    assert!(text(&message).contains("joint"), "{}", text(&message));
    // A setting out of its bound: the controller's own check, with its message.
    let mut s = settings();
    s.period = -1.0;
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
            message.as_mut_ptr(),
            message.len(),
        )
    };
    assert_eq!(code, CONTROL_ERROR);
    assert!(out.is_null());
    assert!(text(&message).contains("period"), "{}", text(&message));
    let status = unsafe { CStr::from_ptr(swingarm_status_message(code)) };
    assert_eq!(
        status.to_str(),
        Ok("the controller refused its settings, ranges or start")
    );
    unsafe { swingarm_plant_free(p) };
}

#[test]
fn a_hostile_measurement_is_the_fault_path() {
    let c = controller();
    let mut measured = SwingarmMeasurement {
        q: [0.0; MAX_JOINTS],
        qd: [0.0; MAX_JOINTS],
    };
    measured.q[..3].copy_from_slice(&START);
    measured.q[1] = f64::NAN;
    let mut command = SwingarmCommand::ZERO;
    assert_eq!(
        unsafe { swingarm_controller_step(c, &measured, &mut command) },
        OK
    );
    assert_eq!(command.event.kind, EVENT_FAULT);
    assert_eq!(&command.brakes[..3], &[BRAKE_APPLY; 3]);
    assert!(command.torque.iter().all(|t| t.is_finite()));
    let (mut phase, mut time) = (-1, -1.0);
    assert_eq!(
        unsafe { swingarm_controller_phase(c, &mut phase, &mut time) },
        OK
    );
    assert_eq!(phase, PHASE_FAULTED);
    let mut message = [0 as c_char; 256];
    assert_eq!(
        unsafe { swingarm_controller_fault(c, message.as_mut_ptr(), message.len()) },
        CONTROL_ERROR
    );
    assert!(!text(&message).is_empty());
    unsafe { swingarm_controller_free(c) };
}

/// The Jacobian's position rows times `rates`.
fn hand_velocity(q: &[f64; 3], rates: &[f64; 3]) -> [f64; 3] {
    use swingarm::Kinematics as _;
    let j = swingarm_generated::Planar3R.jacobian(&(*q).into());
    std::array::from_fn(|r| (0..3).map(|k| j[(r, k)] * rates[k]).sum())
}

#[test]
fn the_rates_are_those_of_eqs_21_29_and_32() {
    use swingarm::{Joint, SwingAngles as _};
    let q = START;
    let w = [9.0, 4.0, 1.0];
    let v = [0.05, -0.02, 0.0];
    let mut message = [0 as c_char; 256];
    // Eq. 21, joint 1 locked: the hand moves at v, joint 1 not at all.
    let mut rates = [f64::NAN; 3];
    let code = unsafe {
        swingarm_failure_rates(
            ARM_PLANAR3R,
            1,
            MODE_LOCKED,
            q.as_ptr(),
            w.as_ptr(),
            v.as_ptr(),
            rates.as_mut_ptr(),
            message.as_mut_ptr(),
            message.len(),
        )
    };
    assert_eq!(code, OK, "{}", text(&message));
    assert_eq!(rates[0], 0.0);
    let moved = hand_velocity(&q, &rates);
    for k in 0..2 {
        assert!(
            (moved[k] - v[k]).abs() < 1e-12,
            "Eq. 21: {moved:?} against {v:?}"
        );
    }
    // Eq. 29, joint 1 locked: the swing angle changes at the asked rate.
    let joint = Joint::<3>::new(1).unwrap_or_else(|| panic!("joint 1"));
    let gradient = match swingarm_generated::Planar3R
        .swing_gradient(joint, &q.into())
        .gradient()
    {
        Some(g) => *g,
        None => panic!("a regular swing angle at the start"),
    };
    let code = unsafe {
        swingarm_rates_for_swing_rate(
            ARM_PLANAR3R,
            1,
            q.as_ptr(),
            w.as_ptr(),
            0.3,
            rates.as_mut_ptr(),
            message.as_mut_ptr(),
            message.len(),
        )
    };
    assert_eq!(code, OK, "{}", text(&message));
    assert_eq!(rates[0], 0.0);
    let rate: f64 = (1..3).map(|k| gradient[k] * rates[k]).sum();
    assert!((rate - 0.3).abs() < 1e-12, "Eq. 29: {rate}");
    // Eq. 32, joint 1 free-swinging: the healthy rates are the runtime's.
    let code = unsafe {
        swingarm_rates_for_joint_rate(
            ARM_PLANAR3R,
            1,
            q.as_ptr(),
            w.as_ptr(),
            -0.2,
            rates.as_mut_ptr(),
            message.as_mut_ptr(),
            message.len(),
        )
    };
    assert_eq!(code, OK, "{}", text(&message));
    let weight = swingarm::failure::Weight::<3>::from_diagonal(&w.into());
    let expected = swingarm::failure::rates_for_joint_rate(
        &swingarm::failure::free_weight(&weight, joint, &gradient),
        &swingarm::failure::reduced_gradient(&gradient, joint),
        -0.2,
    )
    .unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(&rates[..], expected.as_slice());
    // Free-swinging (Eq. 25): the failed joint moves at the rate gravity gives it.
    let code = unsafe {
        swingarm_failure_rates(
            ARM_PLANAR3R,
            1,
            MODE_FREE_SWINGING,
            q.as_ptr(),
            w.as_ptr(),
            v.as_ptr(),
            rates.as_mut_ptr(),
            message.as_mut_ptr(),
            message.len(),
        )
    };
    assert_eq!(code, OK, "{}", text(&message));
    let moved = hand_velocity(&q, &rates);
    for k in 0..2 {
        assert!(
            (moved[k] - v[k]).abs() < 1e-12,
            "Eq. 25: {moved:?} against {v:?}"
        );
    }
}
