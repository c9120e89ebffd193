//! NomotoShip: the ship of Li, Cao, Li 2018 ("Active disturbance rejection control
//! design and parameters configuration for ship steering with wave disturbance") as an
//! FMI 2.0 Co-Simulation FMU. A first-order Nomoto model (eqs. 1-3) behind a rate- and
//! angle-limited steering machine (eqs. 4-5), in a Pierson-Moskowitz sea through the
//! linear wave model (eqs. 6-11) or in a JONSWAP sea of harmonics seen at their
//! encounter frequencies, for the nine loading conditions of Table 5.
//!
//! Plain Rust: [`Ship`] can be used directly; `fmi.rs` maps it to the export layer's
//! `Model` trait, and the export layer provides the C ABI.
//!
//! ```
//! use fmu_ship::{Parameters, Ship};
//!
//! let mut ship = Ship::with_parameters(Parameters {
//!     significant_wave_height: 7.0, // Hs [m]
//!     loading_condition: 4,         // Table 5: half load, 9.5 m
//!     ..Parameters::default()   // the start values of NomotoShip.xml
//! })?;
//! ship.initialize(0.0)?;
//! ship.set_rudder_command(10.0_f64.to_radians());
//! for _ in 0..600 {
//!     ship.step(0.1)?; // any step > 0
//! }
//! assert!(ship.rudder_angle() > 9.9_f64.to_radians());
//! println!("heading {:.1} deg", ship.heading().to_degrees());
//! # Ok::<(), String>(())
//! ```

mod interface {
    include!(concat!(env!("OUT_DIR"), "/interface.rs"));
}

pub mod dynamics;
mod fmi;
pub mod loading;
pub mod parameters;
pub mod ship;
pub mod steering;
#[cfg(test)]
mod tests;

// The seaway lives in the shared crate ship-waves; re-exported under the module names
// it always had here, so `fmu_ship::waves` and friends keep working.
pub use ship_waves::{cells, harmonics, jonswap, noise, waves};

pub use dynamics::{ShipDynamics, ShipState};
pub use interface::{binding, vr, GUID, MODEL_DESCRIPTION, MODEL_IDENTIFIER};
pub use loading::{LoadingCondition, LOADING_CONDITIONS};
pub use parameters::{CalculatedParameters, Parameters};
pub use ship::Ship;
pub use steering::SteeringMachine;
pub use waves::LinearWaveModel;

// The FMI 2.0 Co-Simulation C API of NomotoShip.
fmi2_export::export_fmi2!(crate::Ship);
// The FMI 3.0 Co-Simulation C API of the same model, in the same library: the fmi3*
// names differ from the fmi2* ones, so one binary serves the FMI 2.0 and the FMI 3.0 archive.
fmi3_export::export_fmi3!(crate::Ship);
