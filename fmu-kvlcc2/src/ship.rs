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
//!
//! The lifecycle, the outputs both hulls have and the restored-state rules are
//! ship-waves' [`HullShell`]; [`MmgHull`] says what is this hull's, and
//! [`Kvlcc2Ship`] adds the outputs of its planar motion.

use crate::motion::{along_wave_speed, ManoeuvringModel, MotionState};
use crate::parameters::{self, CalculatedParameters, Parameters};
use ship_waves::waves::LinearWaveModel;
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

/// The KVLCC2 ship: the MMG hull in ship-waves' [`HullShell`], whose methods it has
/// (`Deref`). Construct with [`Kvlcc2Ship::new`] or [`Kvlcc2Ship::with_parameters`],
/// then `initialize`, then alternate `set_rudder_command` (positive turns to
/// increasing heading, starboard: the sign of the MMG paper's delta) and `step`.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(transparent)]
pub struct Kvlcc2Ship(pub HullShell<MmgHull>);

impl std::ops::Deref for Kvlcc2Ship {
    type Target = HullShell<MmgHull>;
    fn deref(&self) -> &Self::Target {
        &self.0
    }
}

impl std::ops::DerefMut for Kvlcc2Ship {
    fn deref_mut(&mut self) -> &mut Self::Target {
        &mut self.0
    }
}

impl Kvlcc2Ship {
    /// A ship with the start values of Kvlcc2Ship.xml, not yet initialized.
    pub fn new() -> Self {
        Self::default()
    }

    /// A ship with these parameters, not yet initialized. Err names the broken rule.
    pub fn with_parameters(parameters: Parameters) -> Result<Self, String> {
        HullShell::with_parameters(parameters).map(Self)
    }

    /// The largest speed through the water a restored state may hold: ten times the
    /// approach speed (the ship cannot go faster than its propeller pushes it).
    pub fn largest_speed(&self) -> f64 {
        largest_speed(&self.calculated)
    }

    pub fn surge_velocity(&self) -> f64 {
        self.state.surge_velocity
    }

    pub fn sway_velocity(&self) -> f64 {
        self.state.sway_velocity
    }

    /// `speed` U = sqrt(u^2 + vm^2) [m/s].
    pub fn speed(&self) -> f64 {
        self.state.speed()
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

fn largest_speed(calculated: &CalculatedParameters) -> f64 {
    10.0 * calculated.service_speed
}

/// The MMG hull of KVLCC2 (motion.rs) behind its steering gear, at the chosen scale.
#[derive(Clone, Debug, PartialEq)]
pub struct MmgHull;

impl HullModel for MmgHull {
    type Parameters = Parameters;
    type Calculated = CalculatedParameters;
    type Equations = ManoeuvringModel;
    type State = MotionState;

    fn validate(parameters: &Parameters) -> Result<(), String> {
        parameters.validate()
    }

    fn calculated(parameters: &Parameters) -> Result<CalculatedParameters, String> {
        CalculatedParameters::finite(parameters)
    }

    fn check_step_size(parameters: &Parameters, calculated: &CalculatedParameters) -> Result<(), String> {
        parameters::check_step_size(parameters, calculated)
    }

    /// The sea made exactly as NomotoShip makes it (the same seed gives the same
    /// harmonics).
    fn sea(parameters: &Parameters, calculated: &CalculatedParameters) -> SeaParameters {
        parameters.sea(calculated)
    }

    fn waves(calculated: &CalculatedParameters) -> &LinearWaveModel {
        &calculated.waves
    }

    fn equations(parameters: &Parameters, calculated: &CalculatedParameters) -> ManoeuvringModel {
        parameters::model(parameters, calculated)
    }

    /// Straight ahead at the approach speed U0 on `initialHeading` at the origin, the
    /// rudder amidships.
    fn initial_state(parameters: &Parameters, calculated: &CalculatedParameters) -> MotionState {
        MotionState {
            surge_velocity: calculated.service_speed,
            heading: parameters.initial_heading,
            ..MotionState::default()
        }
    }

    fn internal_step_size(parameters: &Parameters) -> f64 {
        parameters.internal_step_size
    }

    fn rudder_limit(parameters: &Parameters) -> f64 {
        parameters.rudder_limit
    }

    /// The gains at this scale.
    fn wave_heading_gain(_parameters: &Parameters, calculated: &CalculatedParameters) -> f64 {
        calculated.wave_heading_gain
    }

    fn wave_yaw_gain(_parameters: &Parameters, calculated: &CalculatedParameters) -> f64 {
        calculated.wave_yaw_gain
    }

    /// The ship's own velocity along the waves' direction chi at its heading psi.
    fn along_wave_speed(parameters: &Parameters, state: &MotionState) -> f64 {
        along_wave_speed(state, state.heading, parameters.wave_direction)
    }

    fn largest_speed(_parameters: &Parameters, calculated: &CalculatedParameters) -> (f64, &'static str) {
        (largest_speed(calculated), "ten times the approach speed")
    }

    /// The speed through the water within [`Kvlcc2Ship::largest_speed`].
    fn check_state(_parameters: &Parameters, calculated: &CalculatedParameters, state: &MotionState) -> Result<(), String> {
        if !(state.speed() <= largest_speed(calculated)) {
            return Err(format!("the speed {} m/s exceeds ten times the approach speed", state.speed()));
        }
        Ok(())
    }

    fn low_frequency_heading(state: &MotionState) -> f64 {
        state.heading
    }

    fn low_frequency_yaw_rate(state: &MotionState) -> f64 {
        state.yaw_rate
    }

    fn rudder_angle(state: &MotionState) -> f64 {
        state.rudder_angle
    }

    fn wave_elevation_integral(state: &MotionState) -> f64 {
        state.wave_elevation_integral
    }
}
