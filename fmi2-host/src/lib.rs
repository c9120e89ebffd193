//! The one Rust host of the FMI 2.0 Co-Simulation FMUs of this workspace, used by
//! build-fmu's check of each packaged FMU, the conformance crate and fmi2-export's
//! tests, so that they load and drive an FMU the same way:
//!
//! - [`Fmi2Api`]: the table of the 34 C functions, loaded from a shared library with
//!   libloading or taken from an FMU crate linked into the process
//!   ([`linked_fmi2_api!`]); [`SYMBOLS`], their names;
//! - [`LogRecorder`]: the logger callback, recording every line an FMU logs;
//! - [`LoadedFmu`]: a `.fmu` archive unpacked, its model description read and the
//!   binary of this platform loaded;
//! - [`Slave`]: one instance, with a method per call the hosts make.
//!
//! The C types are the `fmi2-sys` crate's, re-exported as [`ffi`].

mod api;
mod archive;
mod log;
mod slave;

pub use api::{Fmi2Api, SYMBOLS};
pub use archive::{binary_entry, library_extension, platform_folder, read_entry, LoadedFmu};
pub use fmi2_sys as ffi;
pub use log::{logger_callback, LogRecorder, LoggedLine, PlainLogger};
pub use slave::{check, expect_ok, Slave};
