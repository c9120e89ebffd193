//! The ship: Nomoto model (eqs. 1-3) behind a steering machine (eqs. 4-5), disturbed
//! by a Pierson-Moskowitz sea through the linear wave model (eqs. 6-11), or
//! (`waveSpectrum` = jonswap) by a JONSWAP sea realised as harmonics seen at their
//! encounter frequencies (jonswap.rs, harmonics.rs), whose y_w takes the linear
//! model's place in the same two readings below.
//!
//! # How the waves reach the ship
//!
//! The wave model's output y_w (eq. 10) is in the units of the spectrum (wave
//! elevation, m), and the paper never says how it enters the yaw. The ship makes both
//! readings explicit, each with its own gain:
//!
//! * `waveYawGain` [1/(m s^2)]: y_w as the yaw-acceleration disturbance w(t) of eq. 3,
//!   w = waveYawGain * y_w, which moves the low-frequency ship;
//! * `waveHeadingGain` [rad/m]: y_w as first-order wave-frequency heading added to the
//!   measured heading (Fossen's convention), heading = psi_LF + waveHeadingGain * y_w.
//!
//! Defaults (start values of NomotoShip.xml; the reasons in README.md, "Wave gains"):
//! `waveHeadingGain` = 0.0164 rad/m gives about 1 deg standard deviation of wave
//! heading at Hs = 7 m; `waveYawGain` = 0.0003 1/(m s^2) gives about 0.5 deg of
//! low-frequency heading wander for the full-load ship with the rudder amidships at
//! Hs = 7 m.
//!
//! # Time, integration and noise
//!
//! Classic RK4 on a fixed internal grid of cells of `internalStepSize`, one white-noise
//! sample N(0, 1/dt) per cell, cells counted as an integer, any communication step
//! integrated segment by segment without crossing a cell boundary: the plumbing both
//! hulls share, in ship-waves ([`ship_waves::hull`], where the reasons are), so that
//! trajectories do not depend on the communication step.
//!
//! # What is the Nomoto hull's own
//!
//! The lifecycle, the outputs and the restored-state rules are ship-waves'
//! [`HullShell`], which both hulls share; [`NomotoHull`] says what is this hull's: its
//! parameters, equations and state, and how they read.

use crate::dynamics::{ShipDynamics, ShipState};
use crate::parameters::{self, CalculatedParameters, Parameters};
use crate::waves::LinearWaveModel;
use serde::{Deserialize, Serialize};
use ship_waves::hull::SeaParameters;
use ship_waves::shell::{HullModel, HullShell};

/// The most internal steps one call of [`HullShell::step`] takes.
pub use ship_waves::hull::MAX_INTERNAL_STEPS_PER_CALL;

/// `angle` wrapped to [0, 2 pi), like a gyrocompass: the one definition, shared with the
/// autopilots.
pub use heading_control::angles::wrap_to_two_pi;

#[cfg(test)]
mod restored;
#[cfg(test)]
mod tests;

/// The ship model: the Nomoto hull in ship-waves' [`HullShell`], whose methods it has
/// (`Deref`). Construct with [`Ship::new`] (XML defaults) or [`Ship::with_parameters`],
/// then `initialize`, then alternate `set_rudder_command` and `step`.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(transparent)]
pub struct Ship(pub HullShell<NomotoHull>);

impl std::ops::Deref for Ship {
    type Target = HullShell<NomotoHull>;
    fn deref(&self) -> &Self::Target {
        &self.0
    }
}

impl std::ops::DerefMut for Ship {
    fn deref_mut(&mut self) -> &mut Self::Target {
        &mut self.0
    }
}

impl Ship {
    /// A ship with the start values of NomotoShip.xml, not yet initialized.
    pub fn new() -> Self {
        Self::default()
    }

    /// A ship with these parameters, not yet initialized. Err names the broken rule.
    pub fn with_parameters(parameters: Parameters) -> Result<Self, String> {
        HullShell::with_parameters(parameters).map(Self)
    }
}

/// The first-order Nomoto hull behind its steering machine (eqs. 1-5), in the sea at
/// `shipSpeed`.
#[derive(Clone, Debug, PartialEq)]
pub struct NomotoHull;

impl HullModel for NomotoHull {
    type Parameters = Parameters;
    type Calculated = CalculatedParameters;
    type Equations = ShipDynamics;
    type State = ShipState;

    fn validate(parameters: &Parameters) -> Result<(), String> {
        parameters.validate()
    }

    fn calculated(parameters: &Parameters) -> Result<CalculatedParameters, String> {
        CalculatedParameters::finite(parameters)
    }

    fn check_step_size(parameters: &Parameters, calculated: &CalculatedParameters) -> Result<(), String> {
        parameters::check_step_size(parameters, calculated)
    }

    fn sea(parameters: &Parameters, calculated: &CalculatedParameters) -> SeaParameters {
        parameters.sea(calculated)
    }

    fn waves(calculated: &CalculatedParameters) -> &LinearWaveModel {
        &calculated.waves
    }

    fn equations(parameters: &Parameters, calculated: &CalculatedParameters) -> ShipDynamics {
        parameters::dynamics(parameters, calculated)
    }

    /// psi_LF = initialHeading, r_LF = initialYawRate, the rudder amidships, the wave
    /// states at 0 (calm at the start; the sea builds up within a few wave periods,
    /// 1/(lambda wp) ~ 8 s at Hs = 7 m).
    fn initial_state(parameters: &Parameters, _calculated: &CalculatedParameters) -> ShipState {
        ShipState {
            low_frequency_heading: parameters.initial_heading,
            low_frequency_yaw_rate: parameters.initial_yaw_rate,
            ..ShipState::default()
        }
    }

    fn internal_step_size(parameters: &Parameters) -> f64 {
        parameters.internal_step_size
    }

    fn rudder_limit(parameters: &Parameters) -> f64 {
        parameters.rudder_limit
    }

    fn wave_heading_gain(parameters: &Parameters, _calculated: &CalculatedParameters) -> f64 {
        parameters.wave_heading_gain
    }

    fn wave_yaw_gain(parameters: &Parameters, _calculated: &CalculatedParameters) -> f64 {
        parameters.wave_yaw_gain
    }

    /// U cos(psi_LF - chi), at the low-frequency heading.
    fn along_wave_speed(parameters: &Parameters, state: &ShipState) -> f64 {
        parameters.along_wave_speed(state.low_frequency_heading)
    }

    /// shipSpeed: the Nomoto ship goes at that speed on every heading.
    fn largest_speed(parameters: &Parameters, _calculated: &CalculatedParameters) -> (f64, &'static str) {
        (parameters.ship_speed, "shipSpeed")
    }

    fn low_frequency_heading(state: &ShipState) -> f64 {
        state.low_frequency_heading
    }

    fn low_frequency_yaw_rate(state: &ShipState) -> f64 {
        state.low_frequency_yaw_rate
    }

    fn rudder_angle(state: &ShipState) -> f64 {
        state.rudder_angle
    }

    fn wave_elevation_integral(state: &ShipState) -> f64 {
        state.wave_elevation_integral
    }
}
