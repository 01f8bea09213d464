//! What a call of the interface returns: a status code, and a message written into the
//! caller's buffer without allocating.

use core::fmt::{self, Write as _};

use swingarm::control::ControlError;
use swingarm::dynamics::DynamicsError;
use swingarm::failure::FailureError;

/// Success.
pub const OK: i32 = 0;
/// A pointer that must not be null was.
pub const NULL_POINTER: i32 = 1;
/// An argument out of its range (an unknown arm, a joint it does not have, a number that
/// is not finite).
pub const INVALID_ARGUMENT: i32 = 2;
/// The controller refused its settings, ranges or start.
pub const CONTROL_ERROR: i32 = 3;
/// A failure-mode computation has no answer (Sec. 3).
pub const FAILURE_ERROR: i32 = 4;
/// The simulated arm's dynamics failed.
pub const DYNAMICS_ERROR: i32 = 5;
/// A bug: the library panicked; the panic was caught at the boundary.
pub const PANIC: i32 = 6;

/// Why a call failed.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum CapiError {
    /// The pointer named was null.
    Null(&'static str),
    /// The argument named is out of range.
    Argument(&'static str),
    /// The controller's error.
    Control(ControlError),
    /// A failure-mode computation's.
    Failure(FailureError),
    /// The dynamics'.
    Dynamics(DynamicsError),
    /// A panic, caught.
    Panic,
}

impl CapiError {
    /// The status code.
    pub fn code(&self) -> i32 {
        match self {
            CapiError::Null(_) => NULL_POINTER,
            CapiError::Argument(_) => INVALID_ARGUMENT,
            CapiError::Control(_) => CONTROL_ERROR,
            CapiError::Failure(_) => FAILURE_ERROR,
            CapiError::Dynamics(_) => DYNAMICS_ERROR,
            CapiError::Panic => PANIC,
        }
    }
}

impl fmt::Display for CapiError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            CapiError::Null(what) => write!(f, "{what} is a null pointer"),
            CapiError::Argument(what) => f.write_str(what),
            CapiError::Control(e) => write!(f, "{e}"),
            CapiError::Failure(e) => write!(f, "{e}"),
            CapiError::Dynamics(e) => write!(f, "{e}"),
            CapiError::Panic => f.write_str("swingarm panicked (a bug); the call did nothing"),
        }
    }
}

impl From<ControlError> for CapiError {
    fn from(e: ControlError) -> Self {
        CapiError::Control(e)
    }
}

impl From<FailureError> for CapiError {
    fn from(e: FailureError) -> Self {
        CapiError::Failure(e)
    }
}

impl From<DynamicsError> for CapiError {
    fn from(e: DynamicsError) -> Self {
        CapiError::Dynamics(e)
    }
}

/// The message of a status code, for `swingarm_status_message`.
pub fn status_message(code: i32) -> &'static core::ffi::CStr {
    match code {
        OK => c"ok",
        NULL_POINTER => c"a pointer that must not be null was",
        INVALID_ARGUMENT => c"an argument is out of its range",
        CONTROL_ERROR => c"the controller refused its settings, ranges or start",
        FAILURE_ERROR => c"a failure-mode computation has no answer",
        DYNAMICS_ERROR => c"the simulated arm's dynamics failed",
        PANIC => c"swingarm panicked (a bug); the call did nothing",
        _ => c"unknown status code",
    }
}

/// A writer into a byte buffer that keeps its last byte for the terminating NUL and cuts
/// the text at a character boundary when it does not fit.
struct Bounded<'a> {
    buffer: &'a mut [u8],
    len: usize,
}

impl fmt::Write for Bounded<'_> {
    fn write_str(&mut self, s: &str) -> fmt::Result {
        let room = self.buffer.len().saturating_sub(1 + self.len);
        let mut take = s.len().min(room);
        while !s.is_char_boundary(take) {
            take -= 1;
        }
        let (Some(to), Some(from)) = (
            self.buffer.get_mut(self.len..self.len + take),
            s.as_bytes().get(..take),
        ) else {
            return Ok(());
        };
        to.copy_from_slice(from);
        self.len += take;
        Ok(())
    }
}

/// `message` written into `buffer` as a NUL-terminated string (cut to fit); nothing for
/// an empty buffer.
pub fn write_message(buffer: &mut [u8], message: &dyn fmt::Display) {
    if buffer.is_empty() {
        return;
    }
    let mut writer = Bounded { buffer, len: 0 };
    let _ = write!(writer, "{message}");
    let end = writer.len;
    if let Some(nul) = writer.buffer.get_mut(end) {
        *nul = 0;
    }
}

#[cfg(test)]
mod tests {
    use super::write_message;

    #[test]
    fn a_message_is_cut_at_a_character_and_terminated() {
        let mut buffer = [0xffu8; 6];
        write_message(&mut buffer, &"θ̂ab");
        // "θ" is two bytes, the combining hat two more; five bytes fit before the NUL.
        assert_eq!(&buffer[..5], "θ̂a".as_bytes());
        assert_eq!(buffer[5], 0);
        let mut small = [0xffu8; 1];
        write_message(&mut small, &"anything");
        assert_eq!(small, [0]);
    }
}
