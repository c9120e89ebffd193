//! The gyrocompass: its parameters, its inputs, and the updates that make its outputs.
//!
//! Every update k, at t_k = startTime + k samplePeriod (an integer counter, the
//! autopilots' `SampleClock`), takes the inputs as they are then and:
//! 1. adds the uncorrected speed error delta(V, C, latitude) to the true heading (none
//!    when `speedErrorCorrected`),
//! 2. lags that through the follow-up (exact for an input linear between updates),
//! 3. stores the measurement (that heading and the yaw rate) in the delay line and
//!    reads back the one of `latency` seconds ago,
//! 4. adds the noise of update k, then the fault's effect at t_k,
//! 5. quantizes the heading to `resolution` and wraps it to [0, 2 pi).
//!
//! The outputs hold between updates. Nothing depends on the communication steps but
//! the inputs the master gives at the update instants.

use crate::delay::{delay_in_updates, DelayLine, Measurement};
use crate::errors::{quantized, speed_error, standard_normals, FollowUp};
use crate::fault::{self, Effect, Fault};
use crate::Parameters;
use heading_control::angles::smallest_signed_angle;
use heading_control::clock::SampleClock;
use serde::{Deserialize, Serialize};

mod restored;
#[cfg(test)]
mod tests;

/// The inputs, as the master set them last, and the outputs of the last update: the
/// structs generated from GyroCompass.xml (`heading` in [0, 2 pi), `headingError` the
/// heading less the true heading of the same update, in [-pi, pi)).
pub use crate::binding::{Inputs, Outputs};

/// The outputs before the first update: zero, both flags valid.
pub(crate) fn outputs_before_initialization() -> Outputs {
    Outputs { heading_valid: true, rate_of_turn_valid: true, ..Outputs::default() }
}

/// What an initialized gyro keeps between updates.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub(crate) struct Run {
    pub(crate) clock: SampleClock,
    /// `None` until the first update, which settles it on the heading it sees.
    pub(crate) follow_up: Option<FollowUp>,
    pub(crate) delay: DelayLine,
}

/// The gyrocompass of GyroCompass.xml.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct GyroCompass {
    pub(crate) parameters: Parameters,
    pub(crate) inputs: Inputs,
    pub(crate) outputs: Outputs,
    /// `None` before initialization.
    pub(crate) run: Option<Run>,
}

impl Default for GyroCompass {
    fn default() -> Self {
        Self::new()
    }
}

impl GyroCompass {
    /// A gyro with the start values of the model description, not initialized.
    pub fn new() -> Self {
        Self::with_parameters(Parameters::default())
    }

    pub fn with_parameters(parameters: Parameters) -> Self {
        Self { parameters, inputs: Inputs::default(), outputs: outputs_before_initialization(), run: None }
    }

    pub fn parameters(&self) -> &Parameters {
        &self.parameters
    }

    /// The parameters, to change before initialization; `Err` after it (they are fixed).
    pub fn parameters_mut(&mut self) -> Result<&mut Parameters, String> {
        match self.run {
            None => Ok(&mut self.parameters),
            Some(_) => Err("the parameters are fixed after initialization".into()),
        }
    }

    pub fn inputs(&self) -> &Inputs {
        &self.inputs
    }

    pub fn outputs(&self) -> &Outputs {
        &self.outputs
    }

    pub fn set_true_heading(&mut self, heading: f64) {
        self.inputs.true_heading = heading;
    }

    pub fn set_yaw_rate(&mut self, rate: f64) {
        self.inputs.yaw_rate = rate;
    }

    pub fn set_speed(&mut self, speed: f64) {
        self.inputs.speed = speed;
    }

    /// `updateRate` [Hz].
    pub fn update_rate(&self) -> f64 {
        1.0 / self.parameters.sample_period
    }

    /// The number of updates taken since the start.
    pub fn updates(&self) -> u64 {
        self.run.as_ref().map_or(0, |run| run.clock.next_sample())
    }

    /// Starts the clock at `start_time` and computes the outputs the first update
    /// would compute from the inputs as they are (that update, at startTime, is taken
    /// by the first step with the inputs then). `Err` for parameters that break a rule.
    pub fn initialize(&mut self, start_time: f64) -> Result<(), String> {
        self.parameters.validate()?;
        Fault::of(&self.parameters)?;
        let run = Run { clock: SampleClock::new(start_time, self.parameters.sample_period)?, follow_up: None, delay: DelayLine::default() };
        let mut first = Self { run: Some(run.clone()), ..self.clone() };
        first.update();
        self.outputs = first.outputs;
        self.run = Some(run);
        Ok(())
    }

    /// `Err` for a step that would take more updates than one call may.
    pub fn check_step(&self, time: f64, step_size: f64) -> Result<(), String> {
        let run = self.run.as_ref().ok_or("the gyro is not initialized")?;
        run.clock.samples_due(time, step_size).map(|_| ())
    }

    /// Takes the updates due from `time` [s] by `step_size` [s] with the inputs as set.
    pub fn step(&mut self, time: f64, step_size: f64) -> Result<(), String> {
        let run = self.run.as_ref().ok_or("the gyro is not initialized")?;
        for _ in 0..run.clock.samples_due(time, step_size)? {
            self.update();
        }
        Ok(())
    }

    /// One update at the clock's next sample instant (see the module documentation).
    fn update(&mut self) {
        let p = &self.parameters;
        let Some(run) = self.run.as_mut() else { return };
        let k = run.clock.next_sample();
        let time = run.clock.next_sample_time();
        let period = p.sample_period;
        let true_heading = self.inputs.true_heading;
        let delta = if p.speed_error_corrected { 0.0 } else { speed_error(self.inputs.speed, true_heading, p.latitude) };
        let sensed = true_heading + delta;
        let indicated = match run.follow_up.as_mut() {
            Some(follow_up) => follow_up.advance(sensed, period, p.follow_up_time_constant),
            None => run.follow_up.insert(FollowUp::settled(sensed)).output(),
        };
        let (updates, fraction) = delay_in_updates(p.latency, period);
        run.delay.push(Measurement { heading: quantized(indicated, 0.0), rate: self.inputs.yaw_rate }, updates);
        let delayed = run.delay.delayed(updates, fraction).unwrap_or(Measurement { heading: 0.0, rate: 0.0 });
        let (heading_noise, rate_noise) = standard_normals(p.seed, k);
        let measured_heading = delayed.heading + p.heading_noise * heading_noise;
        let measured_rate = delayed.rate + p.rate_noise * rate_noise;
        // A fault that holds from the very first update has nothing to hold yet: that
        // update's values are held, with the fault's flags.
        let (offset, hold, valid) = match fault::effect(p, time, period) {
            Effect::None => (0.0, false, true),
            Effect::Hold { valid } => (0.0, k > 0, valid),
            Effect::Offset(angle) => (angle, false, true),
        };
        let o = &mut self.outputs;
        if !hold {
            o.heading = quantized(measured_heading + offset, p.resolution);
            o.rate_of_turn = measured_rate;
        }
        o.heading_valid = valid;
        o.rate_of_turn_valid = valid;
        o.heading_error = smallest_signed_angle(o.heading - true_heading);
        o.speed_error = delta;
        run.clock.advance();
    }
}
