//! swingarm's C interface: the failure-tolerant controller of a bundled arm (its
//! kinematics compiled in, nothing loaded), a simulated arm to run it against, the hand's
//! position and the failure-mode rates of Eqs. 21–32, for controllers written in C or
//! C++. The header is `include/swingarm.h`; build the crate as a static or dynamic
//! library (`cargo build -p swingarm-capi --release`) and link it.
//!
//! Every function returns a status code (`SWINGARM_OK` and the error codes of
//! [`error`]), writes an error's message into the caller's buffer where it takes one,
//! and never lets a panic cross the boundary. Only construction allocates.

pub mod arms;
pub mod error;
pub mod ffi;
pub mod types;

#[cfg(test)]
mod tests {
    use crate::error::{CapiError, PANIC};

    #[test]
    fn a_panic_is_a_status_code_and_a_message() {
        let mut buffer = [0 as core::ffi::c_char; 64];
        let hook = std::panic::take_hook();
        std::panic::set_hook(Box::new(|_| {}));
        // SAFETY: 64 writable bytes.
        let code = unsafe {
            crate::ffi::guard_for_tests(
                buffer.as_mut_ptr(),
                buffer.len(),
                || -> Result<(), CapiError> { panic!("a bug") },
            )
        };
        std::panic::set_hook(hook);
        assert_eq!(code, PANIC);
        let message = unsafe { core::ffi::CStr::from_ptr(buffer.as_ptr()) };
        assert_eq!(
            message.to_str(),
            Ok("swingarm panicked (a bug); the call did nothing")
        );
    }
}
