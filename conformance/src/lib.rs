//! Test and benchmark support for the FMUs of this workspace, driven only through their
//! C APIs: FMI 2.0 by the workspace's host crate, `fmi2-host` (its function table
//! [`Fmi2Api`] and instance [`Slave`]), FMI 3.0 by [`fmi3_host`] ([`Slave3`]), and both
//! behind one interface, [`host::Host`], for the checks written once for both.
//! NomotoShip linked into this crate (its exported `fmi2*` and `fmi3*` functions, the
//! very code of the shared library, [`fmu_file::linked_ship`]) or the packaged
//! `target/fmu/*.fmu` and `target/fmu/fmi3/*.fmu` of this workspace, refused when stale
//! under CI ([`fmu_file::Packaged`]); the closed loop, the platform checks, a seeded
//! PRNG for the fuzz test, a watchdog and the statistics of the long run.

pub mod closed_loop;
pub mod fmi3_host;
pub mod fmu_file;
pub mod fmu_state;
pub mod host;
pub mod platform_checks;
pub mod rng;
pub mod statistics;
pub mod watchdog;

pub use fmi2_host::{Fmi2Api, LogRecorder as Log, Slave};
pub use fmi3_host::Slave3;
