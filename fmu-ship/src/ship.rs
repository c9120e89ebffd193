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

use crate::binding::Inputs;
use crate::dynamics::ShipState;
use crate::harmonics::HarmonicSea;
use crate::parameters::{self, CalculatedParameters, Parameters};
use serde::{Deserialize, Serialize};
use ship_waves::hull::{SeaParameters, Seaway};

/// The most internal steps one call of [`Ship::step`] takes (see [`Ship::check_step`]).
pub use ship_waves::hull::MAX_INTERNAL_STEPS_PER_CALL;

/// `angle` wrapped to [0, 2 pi), like a gyrocompass: the one definition, shared with the
/// autopilots.
pub use heading_control::angles::wrap_to_two_pi;

mod restored;
#[cfg(test)]
mod tests;

/// The ship model. Construct with [`Ship::new`] (XML defaults) or
/// [`Ship::with_parameters`], then [`Ship::initialize`], then alternate
/// [`Ship::set_rudder_command`] and [`Ship::step`].
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Ship {
    pub(crate) parameters: Parameters,
    pub(crate) calculated: CalculatedParameters,
    /// The input, delta_r = `rudderCommand` [rad]; held over each step.
    pub(crate) inputs: Inputs,
    pub(crate) state: ShipState,
    /// The sea and the clock (serialized in line with the fields above).
    #[serde(flatten)]
    pub(crate) seaway: Seaway,
}

impl Default for Ship {
    fn default() -> Self {
        Self::with_parameters(Parameters::default()).expect("the defaults obey the rules")
    }
}

impl Ship {
    /// A ship with the start values of NomotoShip.xml, not yet initialized.
    pub fn new() -> Self {
        Self::default()
    }

    /// A ship with these parameters, not yet initialized. Err names the broken rule.
    pub fn with_parameters(parameters: Parameters) -> Result<Self, String> {
        parameters.validate()?;
        let calculated = CalculatedParameters::finite(&parameters)?;
        let (seaway, _) = Seaway::new(&parameters.sea(&calculated));
        let mut ship = Self {
            parameters,
            calculated,
            inputs: Inputs::default(),
            state: ShipState::default(),
            seaway,
        };
        ship.reset_state();
        Ok(ship)
    }

    pub fn parameters(&self) -> &Parameters {
        &self.parameters
    }

    /// The calculated parameters, always those of the current parameters.
    pub fn calculated(&self) -> &CalculatedParameters {
        &self.calculated
    }

    /// Replaces the parameters (all are `fixed`: only before [`Ship::initialize`]).
    /// Recomputes the calculated parameters and restarts the state from the new
    /// initial values, so outputs read before initialization are consistent.
    pub fn set_parameters(&mut self, parameters: Parameters) -> Result<(), String> {
        if self.seaway.initialized {
            return Err("is a fixed parameter: it can only be set before initialization".into());
        }
        parameters.validate()?;
        self.calculated = CalculatedParameters::finite(&parameters)?;
        self.parameters = parameters;
        self.reset_state();
        Ok(())
    }

    /// Changes the parameters with `set` (a generated setter by value reference) as
    /// [`Ship::set_parameters`] does; None when `set` knows no such parameter.
    pub fn set_parameter(
        &mut self,
        set: impl FnOnce(&mut Parameters) -> Option<Result<(), String>>,
    ) -> Option<Result<(), String>> {
        let mut parameters = self.parameters.clone();
        let result = set(&mut parameters)?;
        Some(result.and_then(|()| self.set_parameters(parameters)))
    }

    /// Checks the rules that involve several parameters and starts the states at
    /// `start_time`: psi_LF = initialHeading, r_LF = initialYawRate, rudder at 0
    /// (amidships), wave states at 0 (calm at the start; the sea builds up within a few
    /// wave periods, 1/(lambda wp) ~ 8 s at Hs = 7 m), noise seeded from waveSeed.
    /// May be called again to restart.
    pub fn initialize(&mut self, start_time: f64) -> Result<(), String> {
        self.parameters.validate()?;
        self.calculated = CalculatedParameters::of(&self.parameters);
        parameters::check_step_size(&self.parameters, &self.calculated)?;
        self.reset_state();
        self.seaway.start_time = start_time;
        self.seaway.initialized = true;
        Ok(())
    }

    fn reset_state(&mut self) {
        let wave_elevation_response = self.seaway.restart(&self.sea_parameters());
        self.state = ShipState {
            low_frequency_heading: self.parameters.initial_heading,
            low_frequency_yaw_rate: self.parameters.initial_yaw_rate,
            wave_elevation_response,
            ..ShipState::default()
        };
    }

    /// The sea of the parameters (the JONSWAP sea: `SeaParameters::harmonic_sea`).
    pub(crate) fn sea_parameters(&self) -> SeaParameters {
        self.parameters.sea(&self.calculated)
    }

    pub fn is_initialized(&self) -> bool {
        self.seaway.initialized
    }

    /// Sets the commanded rudder angle delta_r [rad] (any time; the steering machine
    /// limits it to +-rudderLimit).
    pub fn set_rudder_command(&mut self, rudder_command: f64) {
        self.inputs.rudder_command = rudder_command;
    }

    pub fn rudder_command(&self) -> f64 {
        self.inputs.rudder_command
    }

    /// Whether a step of `step_size` is one the ship takes: bounded work per call (and
    /// past 2^53 internal steps the loop of [`Ship::step`] would never end).
    pub fn check_step(&self, step_size: f64) -> Result<(), String> {
        ship_waves::hull::check_step(step_size, self.parameters.internal_step_size)
    }

    /// Advances the ship by `step_size` > 0 (any value) with the rudder command held:
    /// RK4 through the cells of the sea ([`Seaway::step`]), in the linear model's sea
    /// (eq. 10 integrated with the ship) or in the harmonic sea (its phases turned at
    /// the encounter frequencies of the heading predicted for the middle of each RK4
    /// step, psi_LF + r_LF step / 2).
    pub fn step(&mut self, step_size: f64) -> Result<(), String> {
        let dynamics = parameters::dynamics(&self.parameters, &self.calculated);
        let dt = self.parameters.internal_step_size;
        self.seaway.step(&dynamics, &mut self.state, self.inputs.rudder_command, step_size, dt)
    }

    /// Whether the harmonic sea is the one the parameters make, run on, or absent
    /// where they make none (see [`Seaway::check_sea`]; the largest speed along the
    /// waves is shipSpeed).
    pub fn check_sea(&self) -> Result<(), String> {
        self.seaway.check_sea(&self.sea_parameters(), self.parameters.ship_speed)
    }

    /// The harmonic sea, when waveSpectrum = jonswap in a sea (Hs > 0).
    pub fn harmonics(&self) -> Option<&HarmonicSea> {
        self.seaway.sea.as_ref()
    }

    /// `peakEncounterFrequency` [rad/s] (see [`Seaway::peak_encounter_frequency`]):
    /// for jonswap |wp - wp^2 U cos(psi_LF - chi) / g|.
    pub fn peak_encounter_frequency(&self) -> f64 {
        let heading = self.state.low_frequency_heading;
        self.seaway.peak_encounter_frequency(&self.calculated.waves, || {
            self.parameters.along_wave_speed(heading)
        })
    }

    /// The simulated time, start time + cells * dt + time in the current cell.
    pub fn time(&self) -> f64 {
        self.seaway.time(self.parameters.internal_step_size)
    }

    pub fn state(&self) -> &ShipState {
        &self.state
    }

    /// `waveElevationResponse` y_w = x_w2 [m] (eq. 10).
    pub fn wave_elevation_response(&self) -> f64 {
        self.state.wave_elevation_response
    }

    /// `waveHeading` = waveHeadingGain * y_w [rad], not wrapped (it is small).
    pub fn wave_heading(&self) -> f64 {
        self.parameters.wave_heading_gain * self.state.wave_elevation_response
    }

    /// `waveYawAcceleration` w(t) = waveYawGain * y_w [rad/s^2] (eq. 3).
    pub fn wave_yaw_acceleration(&self) -> f64 {
        self.parameters.wave_yaw_gain * self.state.wave_elevation_response
    }

    /// `lowFrequencyHeading` psi_LF wrapped to [0, 2 pi).
    pub fn low_frequency_heading(&self) -> f64 {
        wrap_to_two_pi(self.state.low_frequency_heading)
    }

    /// `lowFrequencyYawRate` r_LF [rad/s].
    pub fn low_frequency_yaw_rate(&self) -> f64 {
        self.state.low_frequency_yaw_rate
    }

    /// `heading` = psi_LF + waveHeading, wrapped to [0, 2 pi).
    pub fn heading(&self) -> f64 {
        wrap_to_two_pi(self.state.low_frequency_heading + self.wave_heading())
    }

    /// `yawRate` = r_LF + waveHeadingGain * (-wp^2 x_w1 - 2 lambda wp x_w2).
    ///
    /// The exact derivative of the wave heading waveHeadingGain * x_w2 is
    /// waveHeadingGain * x_w2', and x_w2' (eq. 10) contains the term Kw n: the white
    /// noise itself, of variance 1/dt per cell, which would make the output a
    /// step-size-dependent random spike train instead of a rate. The rate output is the
    /// derivative without that feedthrough term, i.e. the drift of eq. 10 (what a rate
    /// gyro, which cannot see an infinitely fast component, would measure).
    ///
    /// In the harmonic sea the wave heading has an exact derivative,
    /// waveHeadingGain * d y_w / dt = -waveHeadingGain a sum w_e,i sin phi_i, with the
    /// encounter frequencies of the current low-frequency heading.
    pub fn yaw_rate(&self) -> f64 {
        let state = &self.state;
        let wave_rate = self.seaway.wave_elevation_rate(
            &self.calculated.waves,
            state.wave_elevation_integral,
            state.wave_elevation_response,
            || self.parameters.along_wave_speed(state.low_frequency_heading),
        );
        state.low_frequency_yaw_rate + self.parameters.wave_heading_gain * wave_rate
    }

    /// `rudderAngle` delta [rad].
    pub fn rudder_angle(&self) -> f64 {
        self.state.rudder_angle
    }
}

