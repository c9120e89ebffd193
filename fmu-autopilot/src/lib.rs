//! LadrcAutopilot: the sampled-data LADRC heading autopilot of Li, Cao, Li 2018
//! ("Active disturbance rejection control design and parameters configuration for ship
//! steering with wave disturbance", Control Theory & Applications 35(11)), as an FMI 2.0
//! Co-Simulation FMU and as a plain Rust library (`Autopilot`).
//!
//! Per sample: extended state observer (eqs. 14-15, exact ZOH current-estimator form),
//! setpoint reference model (eq. 45), bandwidth-parameterized PD law (eq. 16), rudder
//! limit with indication, rudder servo law (eqs. 30-33), off-heading alarm. Headings may
//! wrap; positive rudder turns to increasing heading (rudderDirection -1 for hulls the
//! other way round).
//!
//! At initialization: the frequency analysis of section 4 (`loop_analysis`: bandwidth,
//! margins, poles of the paper's linear loop around the nominal ship), the same for the
//! loop as implemented (`implemented_loop`: observer fed with the measured rudder,
//! servo-law actuator), with the wave filter on the same for the loop with the wave
//! observer in it (`wave_loop`), and, when asked for, the parameter configuration rules
//! of section 5 (`auto_tune`, on the paper's loop; its gains must also keep the wave
//! loop within the constraints).

mod interface {
    include!(concat!(env!("OUT_DIR"), "/interface.rs"));
}
pub use interface::{binding, vr};
pub use interface::{GUID, MODEL_DESCRIPTION, MODEL_IDENTIFIER};

// Shared with PidAutopilot (crate heading-control); re-exported under their old paths.
pub use heading_control::{alarm, angles, reference, zoh};

pub mod autopilot;
pub mod calculated;
pub mod design;
mod fmi;
pub mod parameters;
pub mod sampled;
pub mod signals;

#[cfg(test)]
mod tests;

pub use autopilot::Autopilot;
pub use parameters::Parameters;
pub use signals::{Inputs, Outputs};

// The FMI 2.0 Co-Simulation C API of LadrcAutopilot.
fmi2_export::export_fmi2!(crate::Autopilot);
// The FMI 3.0 Co-Simulation C API of the same model, in the same library: the fmi3*
// names differ from the fmi2* ones, so one binary serves the FMI 2.0 and the FMI 3.0 archive.
fmi3_export::export_fmi3!(crate::Autopilot);
