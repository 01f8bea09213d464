//! The `extern "C"` functions: each checks its pointers, calls the safe core
//! ([`crate::arms`]) inside [`guard`], which catches any panic, and returns a status code
//! (`swingarm_status_message` says what it means), writing the error's message into the
//! caller's buffer when one is given. Only construction allocates (the handle, and the
//! range finder when no lock ranges are given).

#![allow(
    unsafe_code,
    reason = "the boundary with C: pointers are checked for null and read or written \
              only as the header documents them"
)]

use core::ffi::{CStr, c_char};
use std::panic::{AssertUnwindSafe, catch_unwind};

use swingarm::dynamics::Motor;

use crate::arms::{AnyController, AnyPlant, ArmId, ControllerSpec, Rates};
use crate::error::{self, CapiError};
use crate::types::*;

/// An opaque controller of a bundled arm.
#[derive(Debug)]
pub struct SwingarmController(AnyController);

/// An opaque simulated arm.
#[derive(Debug)]
pub struct SwingarmPlant(AnyPlant);

/// `f()`'s status, its error's message written to `(message, len)` when not null; a
/// panic is caught and reported as [`error::PANIC`].
///
/// # Safety
/// `message` is null or points to `len` writable bytes.
unsafe fn guard(
    message: *mut c_char,
    len: usize,
    f: impl FnOnce() -> Result<(), CapiError>,
) -> i32 {
    let result = catch_unwind(AssertUnwindSafe(f)).unwrap_or(Err(CapiError::Panic));
    let code = result.map_or_else(|e| e.code(), |()| error::OK);
    if let Err(e) = result
        && !message.is_null()
        && len > 0
    {
        // SAFETY: the caller gives `len` writable bytes at `message`.
        let buffer = unsafe { core::slice::from_raw_parts_mut(message.cast::<u8>(), len) };
        error::write_message(buffer, &e);
    }
    code
}

/// `*p`, or a null-pointer error naming it.
///
/// # Safety
/// `p` is null or valid for reads.
unsafe fn read<'a, T>(p: *const T, what: &'static str) -> Result<&'a T, CapiError> {
    // SAFETY: non-null pointers are valid by the caller's contract.
    unsafe { p.as_ref() }.ok_or(CapiError::Null(what))
}

/// `*p` for writing, or a null-pointer error naming it.
///
/// # Safety
/// `p` is null or valid for writes.
unsafe fn write<'a, T>(p: *mut T, what: &'static str) -> Result<&'a mut T, CapiError> {
    // SAFETY: non-null pointers are valid by the caller's contract.
    unsafe { p.as_mut() }.ok_or(CapiError::Null(what))
}

/// `len` numbers at `p`, or a null-pointer error naming them.
///
/// # Safety
/// `p` is null or points to `len` readable numbers.
unsafe fn numbers<'a>(
    p: *const f64,
    len: usize,
    what: &'static str,
) -> Result<&'a [f64], CapiError> {
    if p.is_null() {
        return Err(CapiError::Null(what));
    }
    // SAFETY: the caller gives `len` numbers at `p`.
    Ok(unsafe { core::slice::from_raw_parts(p, len) })
}

/// The message of a status code: a static, NUL-terminated string.
#[unsafe(no_mangle)]
pub extern "C" fn swingarm_status_message(status: i32) -> *const c_char {
    let message: &'static CStr = error::status_message(status);
    message.as_ptr()
}

/// The number of joints of `arm` into `*dof`.
///
/// # Safety
/// `dof` is null or writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn swingarm_arm_dof(arm: i32, dof: *mut u32) -> i32 {
    // SAFETY: no message buffer.
    unsafe {
        guard(core::ptr::null_mut(), 0, || {
            let n = ArmId::of(arm)?.dof();
            *write(dof, "dof")? = u32::try_from(n).unwrap_or(u32::MAX);
            Ok(())
        })
    }
}

/// The runtime's default settings into `*settings`: 1 kHz, `W = I`, no motor.
///
/// # Safety
/// `settings` is null or writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn swingarm_settings_default(settings: *mut SwingarmSettings) -> i32 {
    // SAFETY: no message buffer.
    unsafe {
        guard(core::ptr::null_mut(), 0, || {
            *write(settings, "settings")? = crate::arms::default_settings();
            Ok(())
        })
    }
}

/// A controller of `arm` moving its hand from where `start` (`n` numbers) puts it to
/// `target` (3 numbers) in `duration` s; `lock_ranges` is `2 n` numbers (`K_i` of each
/// joint as lower, upper; NaN, NaN for none) or null, to find them now with the range
/// finder (Sec. 5.1). The only call that allocates; `*out` is freed with
/// `swingarm_controller_free`.
///
/// # Safety
/// Every pointer is null or valid for its documented length; `message` for `len` bytes.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn swingarm_controller_new(
    arm: i32,
    settings: *const SwingarmSettings,
    lock_ranges: *const f64,
    start: *const f64,
    target: *const f64,
    duration: f64,
    out: *mut *mut SwingarmController,
    message: *mut c_char,
    len: usize,
) -> i32 {
    // SAFETY: the pointers as the caller's contract gives them.
    unsafe {
        guard(message, len, || {
            let out = write(out, "out")?;
            *out = core::ptr::null_mut();
            let id = ArmId::of(arm)?;
            let n = id.dof();
            let ranges = if lock_ranges.is_null() {
                None
            } else {
                Some(numbers(lock_ranges, 2 * n, "lock_ranges")?)
            };
            let target = numbers(target, 3, "target")?;
            let spec = ControllerSpec {
                settings: read(settings, "settings")?,
                ranges,
                start: numbers(start, n, "start")?,
                target: [target[0], target[1], target[2]],
                duration,
            };
            let controller = AnyController::new(id, &spec)?;
            *out = Box::into_raw(Box::new(SwingarmController(controller)));
            Ok(())
        })
    }
}

/// Frees a controller (null is ignored).
///
/// # Safety
/// `controller` is null or from `swingarm_controller_new`, not freed before.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn swingarm_controller_free(controller: *mut SwingarmController) {
    if !controller.is_null() {
        // SAFETY: made by `Box::into_raw` in `swingarm_controller_new`, freed once.
        drop(unsafe { Box::from_raw(controller) });
    }
}

/// One control tick: `*measured` in, `*command` out (torques, brake switches, the event).
/// A measurement the controller cannot trust is its fault path, not an error: the
/// command applies every brake and reports `SWINGARM_EVENT_FAULT`.
///
/// # Safety
/// `controller` is from `swingarm_controller_new`; the others null or valid.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn swingarm_controller_step(
    controller: *mut SwingarmController,
    measured: *const SwingarmMeasurement,
    command: *mut SwingarmCommand,
) -> i32 {
    // SAFETY: no message buffer; the pointers as the caller's contract gives them.
    unsafe {
        guard(core::ptr::null_mut(), 0, || {
            let command = write(command, "command")?;
            *command = SwingarmCommand::ZERO;
            let controller = write(controller, "controller")?;
            *command = controller.0.step(read(measured, "measured")?);
            Ok(())
        })
    }
}

/// The controller's phase (`SWINGARM_PHASE_…`) into `*phase` and its time (s) into
/// `*time` (either may be null).
///
/// # Safety
/// `controller` is from `swingarm_controller_new`; the others null or writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn swingarm_controller_phase(
    controller: *const SwingarmController,
    phase: *mut i32,
    time: *mut f64,
) -> i32 {
    // SAFETY: no message buffer; the pointers as the caller's contract gives them.
    unsafe {
        guard(core::ptr::null_mut(), 0, || {
            let controller = read(controller, "controller")?;
            if let Some(phase) = phase.as_mut() {
                *phase = controller.0.phase();
            }
            if let Some(time) = time.as_mut() {
                *time = controller.0.time();
            }
            Ok(())
        })
    }
}

/// The latched fault's message into `(message, len)` (empty when there is none); returns
/// `SWINGARM_CONTROL_ERROR` when there is one.
///
/// # Safety
/// `controller` is from `swingarm_controller_new`; `message` null or `len` bytes.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn swingarm_controller_fault(
    controller: *const SwingarmController,
    message: *mut c_char,
    len: usize,
) -> i32 {
    if !message.is_null() && len > 0 {
        // SAFETY: `len` writable bytes at `message`.
        unsafe { *message = 0 };
    }
    // SAFETY: the pointers as the caller's contract gives them.
    unsafe {
        guard(message, len, || {
            let controller = read(controller, "controller")?;
            match controller.0.fault() {
                Some(e) => Err(CapiError::Control(e)),
                None => Ok(()),
            }
        })
    }
}

/// A simulated `arm` at rest at `start` (`n` numbers), each joint's motor adding
/// `motor_inertia` and `motor_friction`, a period integrated in `substeps` RK4 steps.
/// Allocates the handle; freed with `swingarm_plant_free`.
///
/// # Safety
/// Every pointer is null or valid for its documented length; `message` for `len` bytes.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn swingarm_plant_new(
    arm: i32,
    motor_inertia: f64,
    motor_friction: f64,
    start: *const f64,
    substeps: u32,
    out: *mut *mut SwingarmPlant,
    message: *mut c_char,
    len: usize,
) -> i32 {
    // SAFETY: the pointers as the caller's contract gives them.
    unsafe {
        guard(message, len, || {
            let out = write(out, "out")?;
            *out = core::ptr::null_mut();
            let id = ArmId::of(arm)?;
            let motor = Motor {
                inertia: motor_inertia,
                friction: motor_friction,
            };
            let start = numbers(start, id.dof(), "start")?;
            let steps = usize::try_from(substeps).unwrap_or(usize::MAX);
            let plant = AnyPlant::new(id, motor, start, steps)?;
            *out = Box::into_raw(Box::new(SwingarmPlant(plant)));
            Ok(())
        })
    }
}

/// Frees a plant (null is ignored).
///
/// # Safety
/// `plant` is null or from `swingarm_plant_new`, not freed before.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn swingarm_plant_free(plant: *mut SwingarmPlant) {
    if !plant.is_null() {
        // SAFETY: made by `Box::into_raw` in `swingarm_plant_new`, freed once.
        drop(unsafe { Box::from_raw(plant) });
    }
}

/// Joint `joint` (from 1) of the plant fails: `SWINGARM_MODE_LOCKED` (its brake engages
/// where it is) or `SWINGARM_MODE_FREE_SWINGING`.
///
/// # Safety
/// `plant` is from `swingarm_plant_new`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn swingarm_plant_fail(
    plant: *mut SwingarmPlant,
    joint: i32,
    mode: i32,
) -> i32 {
    // SAFETY: no message buffer; the pointer as the caller's contract gives it.
    unsafe {
        guard(core::ptr::null_mut(), 0, || {
            write(plant, "plant")?.0.fail(joint, mode)
        })
    }
}

/// What the plant's sensors read, into `*measured`.
///
/// # Safety
/// `plant` is from `swingarm_plant_new`; `measured` null or writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn swingarm_plant_measure(
    plant: *const SwingarmPlant,
    measured: *mut SwingarmMeasurement,
) -> i32 {
    // SAFETY: no message buffer; the pointers as the caller's contract gives them.
    unsafe {
        guard(core::ptr::null_mut(), 0, || {
            *write(measured, "measured")? = read(plant, "plant")?.0.measure();
            Ok(())
        })
    }
}

/// The plant under `*command` for `period` s (Eq. 9).
///
/// # Safety
/// `plant` is from `swingarm_plant_new`; the others null or valid.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn swingarm_plant_advance(
    plant: *mut SwingarmPlant,
    command: *const SwingarmCommand,
    period: f64,
    message: *mut c_char,
    len: usize,
) -> i32 {
    // SAFETY: the pointers as the caller's contract gives them.
    unsafe {
        guard(message, len, || {
            let command = read(command, "command")?;
            write(plant, "plant")?.0.advance(command, period)
        })
    }
}

/// The hand's position (3 numbers) of `arm` at `q` (`n` numbers).
///
/// # Safety
/// `q` is null or `n` numbers, `position` null or 3 writable numbers.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn swingarm_hand_position(
    arm: i32,
    q: *const f64,
    position: *mut f64,
) -> i32 {
    // SAFETY: no message buffer; the pointers as the caller's contract gives them.
    unsafe {
        guard(core::ptr::null_mut(), 0, || {
            let id = ArmId::of(arm)?;
            let q = numbers(q, id.dof(), "q")?;
            if position.is_null() {
                return Err(CapiError::Null("position"));
            }
            let out = core::slice::from_raw_parts_mut(position, 3);
            out.copy_from_slice(&crate::arms::hand_position(id, q));
            Ok(())
        })
    }
}

/// The shared part of the three rate functions.
///
/// # Safety
/// As each of them.
#[allow(
    clippy::too_many_arguments,
    reason = "the C functions' arguments, passed on"
)]
unsafe fn rates(
    arm: i32,
    joint: i32,
    q: *const f64,
    weights: *const f64,
    asked: Rates,
    out: *mut f64,
    message: *mut c_char,
    len: usize,
) -> i32 {
    // SAFETY: the pointers as the caller's contract gives them.
    unsafe {
        guard(message, len, || {
            let id = ArmId::of(arm)?;
            let n = id.dof();
            let q = numbers(q, n, "q")?;
            let weights = numbers(weights, n, "weights")?;
            if out.is_null() {
                return Err(CapiError::Null("rates"));
            }
            let out = core::slice::from_raw_parts_mut(out, n);
            out.fill(0.0);
            let solved = crate::arms::failure_rates(id, joint, q, weights, asked)?;
            for (slot, x) in out.iter_mut().zip(solved) {
                *slot = x;
            }
            Ok(())
        })
    }
}

/// Eqs. 21 and 25: joint rates (`n` into `rates`) moving the hand at `velocity` (3
/// numbers, m/s) with joint `joint` (from 1) failed in `mode` (`SWINGARM_MODE_LOCKED` at
/// its value in `q`, or `SWINGARM_MODE_FREE_SWINGING`), least in the metric of the weight
/// whose diagonal is `weights` (`n`); entry `joint` is 0 locked, the gravity-driven rate
/// (Eq. 24) free-swinging.
///
/// # Safety
/// The pointers valid for their documented lengths; `message` null or `len` bytes.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn swingarm_failure_rates(
    arm: i32,
    joint: i32,
    mode: i32,
    q: *const f64,
    weights: *const f64,
    velocity: *const f64,
    rates_out: *mut f64,
    message: *mut c_char,
    len: usize,
) -> i32 {
    // SAFETY: the pointers as the caller's contract gives them.
    unsafe {
        let v = match numbers(velocity, 3, "velocity") {
            Ok(v) => [v[0], v[1], v[2]],
            Err(e) => return guard(message, len, || Err(e)),
        };
        rates(
            arm,
            joint,
            q,
            weights,
            Rates::Hand { mode, velocity: v },
            rates_out,
            message,
            len,
        )
    }
}

/// Eq. 29: healthy joint rates (`n` into `rates`) changing locked joint `joint`'s swing
/// angle at `swing_rate` (rad/s), least in the locked weight (Eq. 22's reduction).
///
/// # Safety
/// The pointers valid for their documented lengths; `message` null or `len` bytes.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn swingarm_rates_for_swing_rate(
    arm: i32,
    joint: i32,
    q: *const f64,
    weights: *const f64,
    swing_rate: f64,
    rates_out: *mut f64,
    message: *mut c_char,
    len: usize,
) -> i32 {
    // SAFETY: the pointers as the caller's contract gives them.
    unsafe {
        rates(
            arm,
            joint,
            q,
            weights,
            Rates::SwingRate(swing_rate),
            rates_out,
            message,
            len,
        )
    }
}

/// Eq. 32: healthy joint rates (`n` into `rates`) moving free-swinging joint `joint` at
/// `joint_rate` (rad/s), least in the induced weight of Eq. 27.
///
/// # Safety
/// The pointers valid for their documented lengths; `message` null or `len` bytes.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn swingarm_rates_for_joint_rate(
    arm: i32,
    joint: i32,
    q: *const f64,
    weights: *const f64,
    joint_rate: f64,
    rates_out: *mut f64,
    message: *mut c_char,
    len: usize,
) -> i32 {
    // SAFETY: the pointers as the caller's contract gives them.
    unsafe {
        rates(
            arm,
            joint,
            q,
            weights,
            Rates::JointRate(joint_rate),
            rates_out,
            message,
            len,
        )
    }
}

#[cfg(test)]
mod tests {
    use super::{CapiError, guard};
    use crate::error::PANIC;

    #[test]
    fn a_panic_is_a_status_code_and_a_message() {
        let mut buffer = [0 as core::ffi::c_char; 64];
        let hook = std::panic::take_hook();
        std::panic::set_hook(Box::new(|_| {}));
        // SAFETY: 64 writable bytes.
        let code = unsafe {
            guard(
                buffer.as_mut_ptr(),
                buffer.len(),
                || -> Result<(), CapiError> { panic!("a bug") },
            )
        };
        std::panic::set_hook(hook);
        assert_eq!(code, PANIC);
        // SAFETY: `guard` wrote a NUL-terminated message into the buffer.
        let message = unsafe { core::ffi::CStr::from_ptr(buffer.as_ptr()) };
        assert_eq!(
            message.to_str(),
            Ok("swingarm panicked (a bug); the call did nothing")
        );
    }
}
