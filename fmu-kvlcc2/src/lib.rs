//! Kvlcc2Ship: the KVLCC2 tanker by the MMG standard method (Yasukawa & Yoshimura
//! 2015, "Introduction of MMG standard method for ship maneuvering predictions",
//! J. Mar. Sci. Technol. 20:37-52) in 3 DOF (surge, sway, yaw at midship), as the 7 m
//! free-running model or the 320 m ship, in NomotoShip's sea (ship-waves).

//!
//! Plain Rust: [`Kvlcc2Ship`] can be used directly; `fmi.rs` maps it to the export
//! layer's `Model` trait, and the export layer provides the C ABI.
//!
//! ```
//! use fmu_kvlcc2::{scale, Parameters, Kvlcc2Ship};
//!
//! let mut ship = Kvlcc2Ship::with_parameters(Parameters {
//!     scale: scale::FULL_SCALE,
//!     significant_wave_height: 7.0,
//!     ..Parameters::default()
//! })?;
//! ship.initialize(0.0)?;
//! ship.set_rudder_command(10.0_f64.to_radians());
//! for _ in 0..600 {
//!     ship.step(0.1)?;
//! }
//! assert!(ship.low_frequency_yaw_rate() > 0.0); // starboard rudder, increasing heading
//! # Ok::<(), String>(())
//! ```

mod interface {
    include!(concat!(env!("OUT_DIR"), "/interface.rs"));
}

pub mod coefficients;
mod fmi;
pub mod hull;
pub mod kinematics;
pub mod motion;
pub mod parameters;
pub mod propeller;
pub mod rudder;
pub mod scale;
pub mod self_propulsion;
pub mod ship;
pub mod steering;
#[cfg(test)]
mod tests;

pub use interface::{binding, vr, GUID, MODEL_DESCRIPTION, MODEL_IDENTIFIER};
pub use parameters::{CalculatedParameters, Parameters};
pub use ship::Kvlcc2Ship;

// The FMI 2.0 Co-Simulation C API of Kvlcc2Ship.
fmi2_export::export_fmi2!(crate::Kvlcc2Ship);
// The FMI 3.0 Co-Simulation C API of the same model, in the same library: the fmi3*
// names differ from the fmi2* ones, so one binary serves the FMI 2.0 and the FMI 3.0 archive.
fmi3_export::export_fmi3!(crate::Kvlcc2Ship);
