//! Test and benchmark support for the FMUs of this workspace, driven only through the
//! FMI 2.0 C API: a table of the 34 function pointers ([`api::Fmi2Api`]) taken either
//! from NomotoShip linked into this crate (its exported `fmi2*` functions, the very code
//! of the shared library) or from a shared library loaded at run time (an unpacked
//! `target/fmu/*.fmu`); a small importer on top of it ([`host::Slave`]) that records
//! every log line; a seeded PRNG for the fuzz test; and the statistics of the long run.

pub mod api;
pub mod closed_loop;
pub mod fmu_file;
pub mod fmu_state;
pub mod host;
pub mod platform_checks;
pub mod rng;
pub mod statistics;
pub mod watchdog;

pub use api::Fmi2Api;
pub use host::{Log, Slave};
