//! For Rust code that hosts an FMU (build-fmu's check, the tests): the logger callback
//! of `fmi2CallbackFunctions` from a plain Rust function.
//!
//! The C logger is variadic, and stable Rust cannot define a variadic function. The
//! FMUs of this workspace call the logger with exactly five arguments and no variadic
//! ones (see `logger`), which a non-variadic C callee receives alike on the ABIs FMI
//! targets, so a five-argument function can stand in for it when hosting them.

use crate::ffi::{fmi2CallbackLogger, fmi2ComponentEnvironment, fmi2Status, fmi2String};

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
