//! The ship around a hull's equations, written once for NomotoShip and Kvlcc2Ship: its
//! parameters and the calculated parameters they give, the rudder command it holds over
//! each step, its motion state, the seaway with its clock ([`Seaway`]), the lifecycle
//! (parameters before initialization, initialize, step) and the outputs every hull in
//! this sea has (the measured heading and yaw rate with the wave-frequency motion, the
//! wave outputs), and the checks of a state read back from outside. A hull says what is
//! its own through [`HullModel`].

use std::fmt::Debug;

use fmi2_export::{time_tolerance, Restored};
use serde::de::DeserializeOwned;
use serde::{Deserialize, Serialize};

use crate::harmonics::HarmonicSea;
use crate::hull::{Hull, SeaParameters, Seaway};
use crate::waves::LinearWaveModel;

#[cfg(test)]
mod tests;

/// `angle` wrapped to [0, 2 pi), like a gyrocompass: the one definition, shared with the
/// autopilots.
pub use heading_control::angles::wrap_to_two_pi;

/// The hulls' input (the ShipContract part's `rudderCommand`), held over each step.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Inputs {
    /// The commanded rudder angle [rad]; positive turns to increasing heading. The
    /// steering machine limits it to +-rudderLimit.
    pub rudder_command: f64,
}

/// What a hull brings to the [`HullShell`]: its parameters, calculated parameters,
/// state and equations, and how each of them reads. Implemented by a marker type (the
/// derives of [`HullShell`] want it `Clone`, `Debug` and `PartialEq`).
pub trait HullModel: Clone + Debug + PartialEq {
    /// The parameters (the struct generated from the model description, with its
    /// single-parameter rules).
    type Parameters: Clone + Debug + Default + PartialEq + Serialize + DeserializeOwned;
    /// What the parameters give (the `calculatedParameter` variables and more).
    type Calculated: Clone + Debug + PartialEq + Serialize + DeserializeOwned;
    /// The equations [`Seaway::step`] integrates, and their state.
    type Equations: Hull<State = Self::State>;
    type State: Copy + Debug + Default + PartialEq + Serialize + DeserializeOwned;

    /// The parameters' rules (single and across parameters).
    fn validate(parameters: &Self::Parameters) -> Result<(), String>;
    /// The calculated parameters, or why the parameters give none that are finite.
    fn calculated(parameters: &Self::Parameters) -> Result<Self::Calculated, String>;
    /// The rule that the internal step resolves the model's fastest time scale.
    fn check_step_size(parameters: &Self::Parameters, calculated: &Self::Calculated) -> Result<(), String>;
    fn sea(parameters: &Self::Parameters, calculated: &Self::Calculated) -> SeaParameters;
    fn waves(calculated: &Self::Calculated) -> &LinearWaveModel;
    fn equations(parameters: &Self::Parameters, calculated: &Self::Calculated) -> Self::Equations;
    /// The state at the start, with y_w = 0 (the shell sets the sea's).
    fn initial_state(parameters: &Self::Parameters, calculated: &Self::Calculated) -> Self::State;
    fn internal_step_size(parameters: &Self::Parameters) -> f64;
    fn rudder_limit(parameters: &Self::Parameters) -> f64;
    /// waveHeadingGain [rad/m] and waveYawGain [1/(m s^2)] in use.
    fn wave_heading_gain(parameters: &Self::Parameters, calculated: &Self::Calculated) -> f64;
    fn wave_yaw_gain(parameters: &Self::Parameters, calculated: &Self::Calculated) -> f64;
    /// The ship's velocity along the waves' direction of travel in `state` [m/s].
    fn along_wave_speed(parameters: &Self::Parameters, state: &Self::State) -> f64;
    /// The largest along-wave speed a state may hold, and what that bound is called in
    /// an error.
    fn largest_speed(parameters: &Self::Parameters, calculated: &Self::Calculated) -> (f64, &'static str);
    /// The rules of a restored state that are the hull's own (beyond finite values and
    /// the rudder limit).
    fn check_state(_parameters: &Self::Parameters, _calculated: &Self::Calculated, _state: &Self::State) -> Result<(), String> {
        Ok(())
    }
    /// psi (low-frequency, continuous), r, delta and x_w1 of a state.
    fn low_frequency_heading(state: &Self::State) -> f64;
    fn low_frequency_yaw_rate(state: &Self::State) -> f64;
    fn rudder_angle(state: &Self::State) -> f64;
    fn wave_elevation_integral(state: &Self::State) -> f64;
}

/// A hull in its sea. Construct with [`HullShell::new`] (the description's start values)
/// or [`HullShell::with_parameters`], then [`HullShell::initialize`], then alternate
/// [`HullShell::set_rudder_command`] and [`HullShell::step`].
///
/// The fields are open to the hull crates (their tests edit them as a restored state
/// may be edited); [`HullShell::check_restored`] refuses what the methods cannot produce.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(bound = "")]
pub struct HullShell<M: HullModel> {
    pub parameters: M::Parameters,
    pub calculated: M::Calculated,
    pub inputs: Inputs,
    pub state: M::State,
    /// The sea and the clock (serialized in line with the fields above).
    #[serde(flatten)]
    pub seaway: Seaway,
}

impl<M: HullModel> Default for HullShell<M> {
    fn default() -> Self {
        Self::with_parameters(M::Parameters::default()).expect("the defaults obey the rules")
    }
}

impl<M: HullModel> HullShell<M> {
    /// A ship with the start values of its model description, not yet initialized.
    pub fn new() -> Self {
        Self::default()
    }

    /// A ship with these parameters in its initial state, not yet initialized. Err
    /// names the broken rule.
    pub fn with_parameters(parameters: M::Parameters) -> Result<Self, String> {
        M::validate(&parameters)?;
        let calculated = M::calculated(&parameters)?;
        let (seaway, _) = Seaway::new(&M::sea(&parameters, &calculated));
        let state = M::initial_state(&parameters, &calculated);
        let mut ship = Self { parameters, calculated, inputs: Inputs::default(), state, seaway };
        ship.reset_state();
        Ok(ship)
    }

    pub fn parameters(&self) -> &M::Parameters {
        &self.parameters
    }

    /// The calculated parameters, always those of the current parameters.
    pub fn calculated(&self) -> &M::Calculated {
        &self.calculated
    }

    /// Replaces the parameters (all are `fixed`: only before [`HullShell::initialize`]).
    /// Recomputes the calculated parameters and restarts the state from the new initial
    /// values, so outputs read before initialization are consistent.
    pub fn set_parameters(&mut self, parameters: M::Parameters) -> Result<(), String> {
        if self.seaway.initialized {
            return Err("is a fixed parameter: it can only be set before initialization".into());
        }
        M::validate(&parameters)?;
        self.calculated = M::calculated(&parameters)?;
        self.parameters = parameters;
        self.reset_state();
        Ok(())
    }

    /// Changes the parameters with `set` (a generated setter by value reference) as
    /// [`HullShell::set_parameters`] does; None when `set` knows no such parameter.
    pub fn set_parameter(
        &mut self,
        set: impl FnOnce(&mut M::Parameters) -> Option<Result<(), String>>,
    ) -> Option<Result<(), String>> {
        let mut parameters = self.parameters.clone();
        let result = set(&mut parameters)?;
        Some(result.and_then(|()| self.set_parameters(parameters)))
    }

    /// Checks the rules that involve several parameters and the internal step, and
    /// starts the state at `start_time` from the initial values, the wave states at
    /// their start, the noise seeded from waveSeed. May be called again to restart.
    pub fn initialize(&mut self, start_time: f64) -> Result<(), String> {
        M::validate(&self.parameters)?;
        self.calculated = M::calculated(&self.parameters)?;
        M::check_step_size(&self.parameters, &self.calculated)?;
        self.reset_state();
        self.seaway.start_time = start_time;
        self.seaway.initialized = true;
        Ok(())
    }

    fn reset_state(&mut self) {
        let wave_elevation_response = self.seaway.restart(&self.sea_parameters());
        let state = M::initial_state(&self.parameters, &self.calculated);
        self.state = M::Equations::with_wave_elevation_response(state, wave_elevation_response);
    }

    /// The sea of the parameters (the JONSWAP sea: `SeaParameters::harmonic_sea`).
    pub fn sea_parameters(&self) -> SeaParameters {
        M::sea(&self.parameters, &self.calculated)
    }

    pub fn is_initialized(&self) -> bool {
        self.seaway.initialized
    }

    /// Sets the commanded rudder angle [rad] (any time; the steering machine limits it).
    pub fn set_rudder_command(&mut self, rudder_command: f64) {
        self.inputs.rudder_command = rudder_command;
    }

    pub fn rudder_command(&self) -> f64 {
        self.inputs.rudder_command
    }

    /// Whether a step of `step_size` is one the ship takes: bounded work per call (and
    /// past 2^53 internal steps the loop of [`HullShell::step`] would never end).
    pub fn check_step(&self, step_size: f64) -> Result<(), String> {
        crate::hull::check_step(step_size, M::internal_step_size(&self.parameters))
    }

    /// Advances the ship by `step_size` > 0 (any value) with the rudder command held:
    /// RK4 through the cells of the sea ([`Seaway::step`]).
    pub fn step(&mut self, step_size: f64) -> Result<(), String> {
        let equations = M::equations(&self.parameters, &self.calculated);
        let dt = M::internal_step_size(&self.parameters);
        self.seaway.step(&equations, &mut self.state, self.inputs.rudder_command, step_size, dt)
    }

    /// Whether the harmonic sea is the one the parameters make, run on, or absent where
    /// they make none (see [`Seaway::check_sea`]).
    pub fn check_sea(&self) -> Result<(), String> {
        let (largest, name) = M::largest_speed(&self.parameters, &self.calculated);
        self.seaway.check_sea(&self.sea_parameters(), largest, name)
    }

    /// The harmonic sea, when waveSpectrum = jonswap in a sea (Hs > 0).
    pub fn harmonics(&self) -> Option<&HarmonicSea> {
        self.seaway.sea.as_ref()
    }

    fn along_wave_speed(&self) -> f64 {
        M::along_wave_speed(&self.parameters, &self.state)
    }

    /// `peakEncounterFrequency` [rad/s] (see [`Seaway::peak_encounter_frequency`]):
    /// for jonswap |wp - wp^2 v / g| with v the speed along the waves.
    pub fn peak_encounter_frequency(&self) -> f64 {
        self.seaway.peak_encounter_frequency(M::waves(&self.calculated), || self.along_wave_speed())
    }

    /// The simulated time, start time + cells * dt + time in the current cell.
    pub fn time(&self) -> f64 {
        self.seaway.time(M::internal_step_size(&self.parameters))
    }

    pub fn state(&self) -> &M::State {
        &self.state
    }

    /// `waveElevationResponse` y_w = x_w2 [m] (eq. 10), or the harmonic sum.
    pub fn wave_elevation_response(&self) -> f64 {
        M::Equations::wave_elevation_response(&self.state)
    }

    /// `waveHeading` = waveHeadingGain * y_w [rad], not wrapped (it is small).
    pub fn wave_heading(&self) -> f64 {
        M::wave_heading_gain(&self.parameters, &self.calculated) * self.wave_elevation_response()
    }

    /// `waveYawAcceleration` w(t) = waveYawGain * y_w [rad/s^2] (eq. 3).
    pub fn wave_yaw_acceleration(&self) -> f64 {
        M::wave_yaw_gain(&self.parameters, &self.calculated) * self.wave_elevation_response()
    }

    /// `lowFrequencyHeading` psi_LF wrapped to [0, 2 pi).
    pub fn low_frequency_heading(&self) -> f64 {
        wrap_to_two_pi(M::low_frequency_heading(&self.state))
    }

    /// `lowFrequencyYawRate` r_LF [rad/s].
    pub fn low_frequency_yaw_rate(&self) -> f64 {
        M::low_frequency_yaw_rate(&self.state)
    }

    /// `continuousHeading` = psi_LF + waveHeading, not wrapped.
    pub fn continuous_heading(&self) -> f64 {
        M::low_frequency_heading(&self.state) + self.wave_heading()
    }

    /// `heading` = psi_LF + waveHeading, wrapped to [0, 2 pi).
    pub fn heading(&self) -> f64 {
        wrap_to_two_pi(self.continuous_heading())
    }

    /// `yawRate` = r_LF + waveHeadingGain * the rate of y_w.
    ///
    /// In the linear model's sea the exact derivative of x_w2 (eq. 10) contains the
    /// term Kw n: the white noise itself, of variance 1/dt per cell, which would make
    /// the output a step-size-dependent random spike train instead of a rate. The rate
    /// output is the derivative without that feedthrough term, -wp^2 x_w1 - 2 lambda wp
    /// x_w2 (what a rate gyro, which cannot see an infinitely fast component, would
    /// measure). In the harmonic sea the rate is exact, -a sum w_e,i sin phi_i, at the
    /// encounter frequencies of the current state.
    pub fn yaw_rate(&self) -> f64 {
        let wave_rate = self.seaway.wave_elevation_rate(
            M::waves(&self.calculated),
            M::wave_elevation_integral(&self.state),
            self.wave_elevation_response(),
            || self.along_wave_speed(),
        );
        M::low_frequency_yaw_rate(&self.state) + M::wave_heading_gain(&self.parameters, &self.calculated) * wave_rate
    }

    /// `rudderAngle` delta [rad].
    pub fn rudder_angle(&self) -> f64 {
        M::rudder_angle(&self.state)
    }

    /// `Err` with the broken rule unless this ship is one the normal path can produce in
    /// the FMI state that `restored` describes (the export layer's
    /// `Model::check_restored`): the rules that `set_parameters`, `initialize` and `step`
    /// keep, run again on its fields, so that an edited and re-sealed state is refused
    /// instead of hanging or silently corrupting a simulation.
    pub fn check_restored(&self, restored: Restored) -> Result<(), String> {
        M::validate(&self.parameters)?;
        if self.calculated != M::calculated(&self.parameters)? {
            return Err("the calculated parameters are not those of the parameters".into());
        }
        let dt = M::internal_step_size(&self.parameters);
        if self.seaway.initialized {
            M::check_step_size(&self.parameters, &self.calculated)?;
        }
        self.seaway.check_restored(dt)?;
        if !M::Equations::is_finite(&self.state) {
            return Err("the state is not finite".into());
        }
        M::check_state(&self.parameters, &self.calculated, &self.state)?;
        self.check_sea()?;
        let (rudder_angle, rudder_limit) = (self.rudder_angle(), M::rudder_limit(&self.parameters));
        if !(rudder_angle.abs() <= rudder_limit) {
            return Err(format!("the rudder angle {rudder_angle} rad is beyond rudderLimit {rudder_limit} rad"));
        }
        match restored {
            // set_parameters restarts the state from the parameters: before
            // initialization the ship is the one its parameters give.
            Restored::BeforeInitialization => {
                let mut fresh = Self::with_parameters(self.parameters.clone())?;
                fresh.inputs = self.inputs;
                if fresh != *self {
                    return Err("before initialization the ship must be in the initial state of its parameters".into());
                }
            }
            Restored::Initialized { start_time, time, drift } => {
                self.seaway.check_restored_clock(dt, start_time, time, drift, time_tolerance(time, start_time))?
            }
            Restored::InError => {}
        }
        Ok(())
    }
}
