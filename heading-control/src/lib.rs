//! What the heading autopilots of this workspace share (LadrcAutopilot in
//! `fmu-autopilot`, PidAutopilot in `fmu-pid-autopilot`), as plain Rust with no FFI:
//! each FMU crate is a cdylib exporting the fmi2 C symbols, so neither may depend on the
//! other, and both depend on this one.
//!
//! - `angles`: heading arithmetic on the circle (wrap, smallest signed angle, unwrap);
//! - `reference`: the setpoint reference model of Li, Cao, Li 2018 eq. 45 (phi_d, phi_d',
//!   phi_d''), discretized exactly;
//! - `zoh`: the exact zero-order-hold discretization and a small matrix exponential;
//! - `alarm`: the off-heading alarm of IMO A.342(IX);
//! - `clock`: the integer sample clock of a sampled-data controller inside doStep;
//! - `signals`: the connection contract (inputs: the struct both autopilots' generated
//!   FMI binding uses, `inputs = ".."` in their `[package.metadata.fmu]`) and what the
//!   system reports;
//! - `turn`: turns at a set rate of turn or radius (`turnMode`), and `speed`: the
//!   design scheduled on the ship's speed by the Nomoto scaling;
//! - `system`: the heading control system around a control law (heading in use,
//!   heading monitor, manual steering, steering failure);
//! - `run`: the run of a sampled autopilot from `initialize` on (clock, design, law
//!   state, system, speed schedule) and the rules of a restored run;
//! - `shell`: the sampled-data autopilot around a control law (`AutopilotShell`: the
//!   lifecycle, parameters, inputs, held outputs, the restored-state rules), which both
//!   autopilots are; a law brings its own through `ControlLaw`.
//!
//! The rules parameter values keep live in the FMUs' model descriptions (`min`, `max`
//! and the fmi2-export `Rule` annotation), read by the code the build scripts generate.

pub mod alarm;
pub mod angles;
pub mod clock;
pub mod reference;
pub mod rudder;
pub mod run;
pub mod shell;
pub mod signals;
pub mod speed;
pub mod system;
pub mod turn;
pub mod zoh;
