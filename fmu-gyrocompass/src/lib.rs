//! GyroCompass: a gyrocompass heading and rate-of-turn sensor as an FMI 2.0
//! Co-Simulation FMU, with the errors of a real one (ISO 22090-1; IMO A.424, A.821,
//! MSC.116(73)): the uncorrected speed error, the follow-up lag, an update rate with
//! sample-and-hold outputs, the heading's resolution, a transmission latency, seeded
//! white noise, and scripted faults (freeze, invalid, jump, drift).
//!
//! Plain Rust: [`GyroCompass`] can be used directly; `fmi.rs` maps it to the export
//! layer's `Model` trait, and the export layer provides the C ABI.
//!
//! ```
//! use fmu_gyrocompass::{GyroCompass, Parameters};
//!
//! let mut gyro = GyroCompass::with_parameters(Parameters {
//!     speed_error_corrected: false, // show the speed error
//!     ..Parameters::default()       // the start values of GyroCompass.xml
//! });
//! gyro.set_true_heading(0.0); // due north at the default 15 kn and 50 deg latitude
//! gyro.initialize(0.0)?;
//! let mut time = 0.0;
//! for _ in 0..10 {
//!     gyro.step(time, 0.1)?;
//!     time += 0.1;
//! }
//! // A northerly course reads high (the gyro's north is west of true north).
//! assert!(gyro.outputs().heading_error > 0.5_f64.to_radians());
//! # Ok::<(), String>(())
//! ```

mod interface {
    include!(concat!(env!("OUT_DIR"), "/interface.rs"));
}

pub mod delay;
pub mod errors;
pub mod fault;
mod fmi;
pub mod gyro;

pub use fault::Fault;
pub use gyro::{GyroCompass, Inputs, Outputs};
pub use interface::parameters::Parameters;
pub use interface::{binding, vr, GUID, MODEL_DESCRIPTION, MODEL_IDENTIFIER};

// The FMI 2.0 Co-Simulation C API of GyroCompass.
fmi2_export::export_fmi2!(crate::GyroCompass);
// The FMI 3.0 Co-Simulation C API of the same model, in the same library: the fmi3*
// names differ from the fmi2* ones, so one binary serves the FMI 2.0 and the FMI 3.0 archive.
fmi3_export::export_fmi3!(crate::GyroCompass);
