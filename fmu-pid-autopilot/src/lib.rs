//! PidAutopilot: the reference PID heading autopilot of Fossen (Handbook of Marine Craft
//! Hydrodynamics and Motion Control, Wiley 2011/2021, the PID heading autopilot with
//! reference feed-forward and wave filter), as an FMI 2.0 Co-Simulation FMU and as a plain
//! Rust library (`PidAutopilot`). It is the baseline that LadrcAutopilot is measured
//! against, and a user's alternative with the same connection contract.
//!
//! Per sample (`sampled`):
//! - setpoint reference model of Li, Cao, Li 2018 eq. 45 (as LadrcAutopilot):
//!   psi_d, r_d = psi_d', r_d' = psi_d'';
//! - heading error e = psi - psi_d on the continuous (unwrapped) heading, through the
//!   wave filter (`wave_filter`: notch at the wave peak frequency in series with a
//!   second-order low-pass, discretized exactly for a first-order (triangle) hold), which
//!   gives the filtered error e_f and its derivative e_f';
//! - PID law with pole placement on the Nomoto model (`gains`): delta = delta_ff - Kp e_f -
//!   Kd e_f' + Ki-term, delta_ff = (T r_d' + r_d) / K; the integral stops growing towards
//!   the rudder limit (conditional integration) and stays within it;
//! - rudder limit with indication, rudderDirection, off-heading alarm.

mod interface {
    include!(concat!(env!("OUT_DIR"), "/interface.rs"));
}
pub use interface::{binding, vr};
pub use interface::{GUID, MODEL_DESCRIPTION, MODEL_IDENTIFIER};

pub mod autopilot;
mod fmi;
pub mod gains;
pub mod parameters;
pub mod sampled;
pub mod signals;
pub mod wave_filter;

#[cfg(test)]
mod tests;

pub use autopilot::PidAutopilot;
pub use gains::Gains;
pub use parameters::Parameters;
pub use signals::{Inputs, Outputs};

// The FMI 2.0 Co-Simulation C API of PidAutopilot.
fmi2_export::export_fmi2!(crate::PidAutopilot);
// The FMI 3.0 Co-Simulation C API of the same model, in the same library: the fmi3*
// names differ from the fmi2* ones, so one binary serves the FMI 2.0 and the FMI 3.0 archive.
fmi3_export::export_fmi3!(crate::PidAutopilot);
