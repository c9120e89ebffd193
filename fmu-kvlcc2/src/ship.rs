//! The ship: the MMG model (motion.rs) behind the steering gear, in NomotoShip's sea
//! (ship-waves): the Pierson-Moskowitz linear wave model driven by white noise, or a
//! JONSWAP sea of harmonics seen at the encounter frequencies of the ship's own
//! velocity. Its y_w reaches the ship as in NomotoShip, in two readings:
//!
//! * `waveYawGain`: w(t) = gain y_w, a low-frequency yaw acceleration added to r'
//!   of eq. 4, which moves the ship;
//! * `waveHeadingGain`: the first-order wave-frequency heading gain y_w, added to the
//!   measured heading only.
//!
//! Time as in NomotoShip, by the same code ([`ship_waves::hull`]): classic RK4 on a
//! fixed grid of cells of `internalStepSize`, one white-noise sample N(0, 1/dt) per
//! cell, cells counted as an integer, any communication step integrated segment by
//! segment without crossing a cell boundary.

use crate::binding::Inputs;
use crate::motion::{along_wave_speed, MotionState};
use crate::parameters::{self, CalculatedParameters, Parameters};
use serde::{Deserialize, Serialize};
use ship_waves::harmonics::HarmonicSea;
use ship_waves::hull::{SeaParameters, Seaway};

/// The most internal steps one call of [`Kvlcc2Ship::step`] takes.
pub use ship_waves::hull::MAX_INTERNAL_STEPS_PER_CALL;

/// `angle` wrapped to [0, 2 pi), like a gyrocompass: the one definition, shared with the
/// autopilots.
pub use heading_control::angles::wrap_to_two_pi;

mod restored;
#[cfg(test)]
mod tests;

/// The KVLCC2 ship. Construct with [`Kvlcc2Ship::new`] or
/// [`Kvlcc2Ship::with_parameters`], then [`Kvlcc2Ship::initialize`], then alternate
/// [`Kvlcc2Ship::set_rudder_command`] and [`Kvlcc2Ship::step`].
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Kvlcc2Ship {
    pub(crate) parameters: Parameters,
    pub(crate) calculated: CalculatedParameters,
    /// The input, `rudderCommand` [rad]; held over each step.
    pub(crate) inputs: Inputs,
    pub(crate) state: MotionState,
    /// The sea and the clock (serialized in line with the fields above).
    #[serde(flatten)]
    pub(crate) seaway: Seaway,
}

impl Default for Kvlcc2Ship {
    fn default() -> Self {
        Self::with_parameters(Parameters::default()).expect("the defaults obey the rules")
    }
}

impl Kvlcc2Ship {
    /// A ship with the start values of Kvlcc2Ship.xml, not yet initialized.
    pub fn new() -> Self {
        Self::default()
    }

    pub fn with_parameters(parameters: Parameters) -> Result<Self, String> {
        parameters.validate()?;
        let calculated = CalculatedParameters::finite(&parameters)?;
        let (seaway, _) = Seaway::new(&parameters.sea(&calculated));
        let mut ship = Self {
            parameters,
            calculated,
            inputs: Inputs::default(),
            state: MotionState::default(),
            seaway,
        };
        ship.reset_state();
        Ok(ship)
    }

    pub fn parameters(&self) -> &Parameters {
        &self.parameters
    }

    pub fn calculated(&self) -> &CalculatedParameters {
        &self.calculated
    }

    /// Replaces the parameters (all `fixed`: only before initialization) and restarts
    /// the state from them.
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
    /// [`Kvlcc2Ship::set_parameters`] does; None when `set` knows no such parameter.
    pub fn set_parameter(
        &mut self,
        set: impl FnOnce(&mut Parameters) -> Option<Result<(), String>>,
    ) -> Option<Result<(), String>> {
        let mut parameters = self.parameters.clone();
        let result = set(&mut parameters)?;
        Some(result.and_then(|()| self.set_parameters(parameters)))
    }

    /// Checks the rule that involves several parameters and starts at `start_time`:
    /// straight ahead at the approach speed U0 on `initialHeading` at the origin, the
    /// rudder amidships, the wave states at 0, the noise seeded from `waveSeed`.
    pub fn initialize(&mut self, start_time: f64) -> Result<(), String> {
        self.parameters.validate()?;
        self.calculated = CalculatedParameters::finite(&self.parameters)?;
        parameters::check_step_size(&self.parameters, &self.calculated)?;
        self.reset_state();
        self.seaway.start_time = start_time;
        self.seaway.initialized = true;
        Ok(())
    }

    fn reset_state(&mut self) {
        let wave_elevation_response = self.seaway.restart(&self.sea_parameters());
        self.state = MotionState {
            surge_velocity: self.calculated.service_speed,
            heading: self.parameters.initial_heading,
            wave_elevation_response,
            ..MotionState::default()
        };
    }

    /// The sea of the parameters, made exactly as NomotoShip makes it (the same seed
    /// gives the same harmonics).
    pub(crate) fn sea_parameters(&self) -> SeaParameters {
        self.parameters.sea(&self.calculated)
    }

    pub fn is_initialized(&self) -> bool {
        self.seaway.initialized
    }

    /// The commanded rudder angle [rad]; positive turns to increasing heading
    /// (starboard), the sign of the MMG paper's delta.
    pub fn set_rudder_command(&mut self, rudder_command: f64) {
        self.inputs.rudder_command = rudder_command;
    }

    pub fn rudder_command(&self) -> f64 {
        self.inputs.rudder_command
    }

    pub fn check_step(&self, step_size: f64) -> Result<(), String> {
        ship_waves::hull::check_step(step_size, self.parameters.internal_step_size)
    }

    /// Advances the ship by `step_size` > 0 with the rudder command held: RK4 through
    /// the cells of the sea ([`Seaway::step`]), in the harmonic sea with the phases
    /// turned at the encounter frequencies of the velocity and the heading predicted
    /// for the middle of each RK4 step.
    pub fn step(&mut self, step_size: f64) -> Result<(), String> {
        let model = parameters::model(&self.parameters, &self.calculated);
        let dt = self.parameters.internal_step_size;
        self.seaway.step(&model, &mut self.state, self.inputs.rudder_command, step_size, dt)
    }

    /// The ship's velocity along the waves' direction chi at its heading psi.
    fn along_wave_speed(&self) -> f64 {
        along_wave_speed(&self.state, self.state.heading, self.parameters.wave_direction)
    }

    /// The largest speed through the water a restored state may hold: ten times the
    /// approach speed (the ship cannot go faster than its propeller pushes it).
    pub fn largest_speed(&self) -> f64 {
        10.0 * self.calculated.service_speed
    }

    pub fn check_sea(&self) -> Result<(), String> {
        self.seaway
            .check_sea(&self.sea_parameters(), self.largest_speed())
            // The shared check names NomotoShip's parameter; here the bound is ours.
            .map_err(|e| e.replace("shipSpeed", "ten times the approach speed"))
    }

    pub fn harmonics(&self) -> Option<&HarmonicSea> {
        self.seaway.sea.as_ref()
    }

    /// `peakEncounterFrequency` [rad/s] (as NomotoShip's, with the ship's own velocity).
    pub fn peak_encounter_frequency(&self) -> f64 {
        self.seaway
            .peak_encounter_frequency(&self.calculated.waves, || self.along_wave_speed())
    }

    pub fn time(&self) -> f64 {
        self.seaway.time(self.parameters.internal_step_size)
    }

    pub fn state(&self) -> &MotionState {
        &self.state
    }

    pub fn wave_elevation_response(&self) -> f64 {
        self.state.wave_elevation_response
    }

    /// `waveHeading` = waveHeadingGain (at this scale) y_w [rad].
    pub fn wave_heading(&self) -> f64 {
        self.calculated.wave_heading_gain * self.state.wave_elevation_response
    }

    /// `waveYawAcceleration` w(t) [rad/s^2].
    pub fn wave_yaw_acceleration(&self) -> f64 {
        self.calculated.wave_yaw_gain * self.state.wave_elevation_response
    }

    /// `lowFrequencyHeading` psi wrapped to [0, 2 pi).
    pub fn low_frequency_heading(&self) -> f64 {
        wrap_to_two_pi(self.state.heading)
    }

    /// `heading` = psi + waveHeading, wrapped to [0, 2 pi).
    pub fn heading(&self) -> f64 {
        wrap_to_two_pi(self.state.heading + self.wave_heading())
    }

    /// `continuousHeading` = psi + waveHeading, not wrapped.
    pub fn continuous_heading(&self) -> f64 {
        self.state.heading + self.wave_heading()
    }

    /// `yawRate` = r + the rate of the wave heading (NomotoShip's definition: without
    /// the white-noise feedthrough for linearModel, exact for jonswap).
    pub fn yaw_rate(&self) -> f64 {
        let state = &self.state;
        let wave_rate = self.seaway.wave_elevation_rate(
            &self.calculated.waves,
            state.wave_elevation_integral,
            state.wave_elevation_response,
            || self.along_wave_speed(),
        );
        state.yaw_rate + self.calculated.wave_heading_gain * wave_rate
    }

    /// `lowFrequencyYawRate` r [rad/s].
    pub fn low_frequency_yaw_rate(&self) -> f64 {
        self.state.yaw_rate
    }

    pub fn rudder_angle(&self) -> f64 {
        self.state.rudder_angle
    }

    pub fn surge_velocity(&self) -> f64 {
        self.state.surge_velocity
    }

    pub fn sway_velocity(&self) -> f64 {
        self.state.sway_velocity
    }

    /// `speed` U = sqrt(u^2 + vm^2) [m/s].
    pub fn speed(&self) -> f64 {
        self.state.surge_velocity.hypot(self.state.sway_velocity)
    }

    /// `driftAngle` beta = atan2(-vm, u) [rad] (MMG: positive with the bow to starboard
    /// of the course, as in a starboard turn).
    pub fn drift_angle(&self) -> f64 {
        (-self.state.sway_velocity).atan2(self.state.surge_velocity)
    }

    pub fn north_position(&self) -> f64 {
        self.state.north_position
    }

    pub fn east_position(&self) -> f64 {
        self.state.east_position
    }
}

