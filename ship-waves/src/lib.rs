//! The seaway of the ship FMUs, one crate for all of them (NomotoShip, Kvlcc2Ship):
//!
//! * [`waves`]: the Pierson-Moskowitz spectrum and the second-order linear wave model
//!   fitted to it (Li, Cao, Li 2018, eqs. 6-11);
//! * [`jonswap`]: the JONSWAP spectrum and the frequencies of its harmonics;
//! * [`harmonics`]: the JONSWAP sea as harmonics seen at their encounter frequencies;
//! * [`noise`]: the deterministic Gaussian white noise that drives the linear model;
//! * [`cells`]: the ship's clock in whole cells of the internal grid;
//! * [`hull`]: what a hull in this sea needs besides its own equations: its sea and
//!   clock ([`hull::Seaway`]), stepping through whole cells, RK4, the restored-state checks;
//! * [`shell`]: the ship around a hull's equations ([`shell::HullShell`]): parameters,
//!   rudder input, state, lifecycle, the outputs every hull has, the restored-state
//!   rules; a hull brings its own through [`shell::HullModel`]; [`fmi`]: the FMI face
//!   of the shell, as macros for the hull crates' impls.
//!
//! Plain Rust, no FFI; the ships own their equations and decide how the wave output
//! y_w reaches their motion.

pub mod cells;
pub mod fmi;
pub mod harmonics;
pub mod hull;
pub mod jonswap;
pub mod noise;
pub mod shell;
pub mod waves;
