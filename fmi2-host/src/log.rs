//! The logger callback of `fmi2CallbackFunctions` from a plain Rust function, and a
//! recorder of every line an FMU logs: what every host here (build-fmu's check, the
//! conformance crate, fmi2-export's tests, [`crate::Slave`]) hands an FMU.
//!
//! The C logger is variadic, and stable Rust cannot define a variadic function. The
//! FMUs of this workspace call the logger with exactly five arguments and no variadic
//! ones (see fmi2-export's `logger` module), which a non-variadic C callee receives alike on the ABIs FMI
//! targets, so a five-argument function can stand in for it when hosting them.

use fmi2_sys::{fmi2CallbackFunctions, fmi2CallbackLogger, fmi2ComponentEnvironment, fmi2Status, fmi2String};
use std::ffi::CStr;
use std::sync::Mutex;

/// A logger that takes the message as it is (no printf formatting).
pub type PlainLogger =
    unsafe extern "C" fn(fmi2ComponentEnvironment, fmi2String, fmi2Status, fmi2String, fmi2String);

/// The callback for `fmi2CallbackFunctions::logger`. Only for FMUs that pass no variadic
/// arguments, such as the ones this layer exports.
pub fn logger_callback(logger: PlainLogger) -> fmi2CallbackLogger {
    type Variadic = unsafe extern "C" fn(
        fmi2ComponentEnvironment,
        fmi2String,
        fmi2Status,
        fmi2String,
        fmi2String,
        ...
    );
    // SAFETY: see the module documentation.
    Some(unsafe { std::mem::transmute::<PlainLogger, Variadic>(logger) })
}

/// One line an FMU logged.
#[derive(Debug, Clone, PartialEq)]
pub struct LoggedLine {
    pub instance: String,
    pub status: fmi2Status,
    pub category: String,
    pub message: String,
}

impl std::fmt::Display for LoggedLine {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "[{:?}] [{}] {}", self.status, self.category, self.message)
    }
}

/// Every line the FMU instances given its [`LogRecorder::callbacks`] log. The
/// component environment points at the recorder, so it must outlive those instances.
#[derive(Default)]
pub struct LogRecorder {
    lines: Mutex<Vec<LoggedLine>>,
}

impl LogRecorder {
    /// `fmi2CallbackFunctions` that log into this recorder (no memory callbacks: the
    /// FMUs of this workspace never call them).
    pub fn callbacks(&self) -> fmi2CallbackFunctions {
        fmi2CallbackFunctions {
            logger: logger_callback(record),
            allocateMemory: None,
            freeMemory: None,
            stepFinished: None,
            componentEnvironment: self as *const LogRecorder as *mut _,
        }
    }

    pub fn lines(&self) -> Vec<LoggedLine> {
        self.lines.lock().unwrap().clone()
    }

    /// The lines so far, leaving the recorder empty.
    pub fn take(&self) -> Vec<LoggedLine> {
        std::mem::take(&mut *self.lines.lock().unwrap())
    }

    pub fn len(&self) -> usize {
        self.lines.lock().unwrap().len()
    }

    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
}

/// A C string from the FMU, as Rust text (invalid UTF-8 replaced); empty for NULL.
///
/// # Safety
/// `p` is NULL or points at a NUL-terminated string.
pub(crate) unsafe fn text(p: *const std::os::raw::c_char) -> String {
    if p.is_null() {
        String::new()
    } else {
        CStr::from_ptr(p).to_string_lossy().into_owned()
    }
}

unsafe extern "C" fn record(
    environment: fmi2ComponentEnvironment,
    instance: fmi2String,
    status: fmi2Status,
    category: fmi2String,
    message: fmi2String,
) {
    // SAFETY: the environment is the recorder of `LogRecorder::callbacks`; the strings
    // are NUL-terminated or NULL.
    let recorder = &*(environment as *const LogRecorder);
    let line = LoggedLine { instance: text(instance), status, category: text(category), message: text(message) };
    if let Ok(mut lines) = recorder.lines.lock() {
        lines.push(line);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::ffi::CString;

    /// The recorder through its own callback: every line, in order, with NULL strings as
    /// empty ones; len, is_empty and take agree; Display shows status, category, text.
    #[test]
    fn the_recorder_keeps_every_line_and_take_empties_it() {
        let recorder = LogRecorder::default();
        assert!(recorder.is_empty());
        assert_eq!(recorder.len(), 0);
        let f = recorder.callbacks();
        let logger = f.logger.expect("a logger");
        let (name, category, message) =
            (CString::new("ship").unwrap(), CString::new("logCalls").unwrap(), CString::new("100% sure").unwrap());
        unsafe {
            logger(f.componentEnvironment, name.as_ptr(), fmi2Status::fmi2Warning, category.as_ptr(), message.as_ptr());
            logger(f.componentEnvironment, std::ptr::null(), fmi2Status::fmi2Error, std::ptr::null(), std::ptr::null());
        }
        assert!(!recorder.is_empty());
        assert_eq!(recorder.len(), 2);
        let lines = recorder.lines();
        assert_eq!(
            lines[0],
            LoggedLine {
                instance: "ship".into(),
                status: fmi2Status::fmi2Warning,
                category: "logCalls".into(),
                message: "100% sure".into()
            }
        );
        assert_eq!(
            lines[1],
            LoggedLine { instance: String::new(), status: fmi2Status::fmi2Error, category: String::new(), message: String::new() }
        );
        assert_eq!(lines[0].to_string(), "[fmi2Warning] [logCalls] 100% sure");
        assert_eq!(recorder.take(), lines);
        assert!(recorder.is_empty());
        assert_eq!(recorder.len(), 0);
        assert!(f.allocateMemory.is_none() && f.freeMemory.is_none() && f.stepFinished.is_none());
    }
}
