//! The sampled-data PID autopilot: parameters, inputs, held outputs and the sample clock
//! (`heading_control::clock`: samples at startTime + k samplePeriod, an integer counter;
//! `step(time, h)` takes every sample due in [time, time + h), so with h = samplePeriod
//! exactly one, at the start of the step, with the inputs as set).
//!
//! `initialize` takes no sample: it computes the outputs the first sample would give
//! with the inputs and parameters as they are then (a preview); the first sample proper
//! is taken by the first `step`, with the inputs as set at that time.
//!
//! After `initialize` only the tunable parameters (`parameters::TUNABLE`: the rudder
//! limit and the alarm's) may change; a change takes effect at the next sample.

use serde::{Deserialize, Serialize};

use heading_control::clock::SampleClock;
use heading_control::run::{self, SampledRun};
use heading_control::signals::SystemOutputs;
use heading_control::speed::SpeedSchedule;
use heading_control::system::steering_gear::{Gear, GEAR_TIME_CONSTANT};
use heading_control::system::{HeadingControlSystem, LawRun, SystemParameters};

use crate::sampled::{sample, ControllerState, Design};
use crate::gains::Gains;
use crate::parameters::{Parameters, TUNABLE};
use crate::signals::{Inputs, Outputs};

mod restored;

/// Fossen's PID heading autopilot with reference feed-forward and wave filter.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PidAutopilot {
    parameters: Parameters,
    /// The inputs, read at each sample; set them freely between steps.
    pub inputs: Inputs,
    outputs: Outputs,
    run: Option<Run>,
}

/// The sample clock and controller state, from `initialize` on.
type Run = SampledRun<Design, ControllerState>;

impl Default for PidAutopilot {
    fn default() -> Self {
        Self::new()
    }
}

impl PidAutopilot {
    /// An autopilot with the default parameters (`Parameters::default()`), inputs 0.
    pub fn new() -> Self {
        Self {
            parameters: Parameters::default(),
            inputs: Inputs::default(),
            outputs: Outputs::default(),
            run: None,
        }
    }

    /// An autopilot with `parameters`, or the first rule they break.
    pub fn with_parameters(parameters: Parameters) -> Result<Self, String> {
        let mut autopilot = Self::new();
        autopilot.set_parameters(parameters)?;
        Ok(autopilot)
    }

    pub fn parameters(&self) -> &Parameters {
        &self.parameters
    }

    /// Replaces all parameters; they take effect at the next sample. `Err` (and nothing
    /// changed) if one breaks its rule, or if one that is not tunable changes after
    /// `initialize`.
    pub fn set_parameters(&mut self, parameters: Parameters) -> Result<(), String> {
        parameters.validate()?;
        if self.run.is_some() {
            if let Some(name) = self
                .parameters
                .changed(&parameters)
                .into_iter()
                .find(|n| !TUNABLE.contains(n))
            {
                return Err(format!("{name}: is fixed after initialization"));
            }
        }
        self.parameters = parameters;
        Ok(())
    }

    /// For the FMI mapping: the export layer has already checked the variable's
    /// variability, range and rule.
    pub(crate) fn parameters_mut(&mut self) -> &mut Parameters {
        &mut self.parameters
    }

    /// Kp, Kd, Ki of the design at nominalSpeed (the calculated parameters; the gains
    /// in use follow the speed, `Parameters::at_speed`).
    pub fn gains(&self) -> Gains {
        let p = &self.parameters;
        Gains::pole_placement(p.ship_gain, p.ship_time_constant, p.design_natural_frequency, p.design_damping)
    }

    /// The outputs of the last sample (of the preview after `initialize`; all zero and
    /// false before).
    pub fn outputs(&self) -> &Outputs {
        &self.outputs
    }

    pub fn is_initialized(&self) -> bool {
        self.run.is_some()
    }

    /// How many samples have been taken.
    pub fn samples_taken(&self) -> u64 {
        self.run.as_ref().map_or(0, Run::samples_taken)
    }

    /// The time of the next sample (None before `initialize`).
    pub fn next_sample_time(&self) -> Option<f64> {
        self.run.as_ref().map(Run::next_sample_time)
    }

    /// Starts the sample clock at `start_time` and computes the outputs the first
    /// sample would give now. Resets the controller state if called again.
    pub fn initialize(&mut self, start_time: f64) -> Result<(), String> {
        self.parameters.validate()?;
        let clock = SampleClock::new(start_time, self.parameters.sample_period)?;
        self.check_inputs()?;
        let mut speed = SpeedSchedule::default();
        let design = Design::new(&self.parameters.at_speed(speed.update(self.inputs.ship_speed, self.parameters.nominal_speed)));
        // The preview runs the system on a copy: the first sample proper starts afresh.
        let mut system = HeadingControlSystem::default();
        let (_, preview) = sample_in_system(&mut system, &design, None, None, &self.inputs, 0);
        if !preview.all_finite() {
            return Err("the initial outputs are not finite".into());
        }
        self.outputs = preview;
        self.run = Some(Run::new(clock, design, speed));
        Ok(())
    }

    /// Takes every sample due in [time, time + step_size) (see the module comment).
    pub fn step(&mut self, time: f64, step_size: f64) -> Result<(), String> {
        let due = run::samples_due(self.run.as_ref(), time, step_size)?;
        if due > 0 {
            self.check_inputs()?;
        }
        for _ in 0..due {
            self.take_sample()?;
        }
        Ok(())
    }

    /// For `restored`: the run, and whether the last sample's design is the one its
    /// parameters give.
    pub(crate) fn run_summary(&self) -> Option<(&Run, bool)> {
        self.run.as_ref().map(|run| {
            let current = run.design.parameters.validate().is_ok() && run.design == Design::new(&run.design.parameters);
            (run, current)
        })
    }

    /// The parameters of the design the last sample used (scheduled on the speed).
    #[cfg(test)]
    pub(crate) fn design_parameters(&self) -> Option<&Parameters> {
        self.run.as_ref().map(|run| &run.design.parameters)
    }

    /// Whether [`PidAutopilot::step`] takes this step (bounded work per call).
    pub fn check_step(&self, time: f64, step_size: f64) -> Result<(), String> {
        run::check_step(self.run.as_ref(), time, step_size)
    }

    fn check_inputs(&self) -> Result<(), String> {
        self.inputs.check()
    }

    /// What the heading control system reported at the last sample (all false and
    /// the primary heading before the first).
    pub fn system_outputs(&self) -> SystemOutputs {
        self.run.as_ref().map_or_else(SystemOutputs::default, Run::system_outputs)
    }

    fn take_sample(&mut self) -> Result<(), String> {
        let run = self.run.as_mut().expect("initialized");
        let in_use = self.parameters.at_speed(run.speed.update(self.inputs.ship_speed, self.parameters.nominal_speed));
        let previous_design = (run.design.parameters != in_use).then(|| std::mem::replace(&mut run.design, Design::new(&in_use)));
        let index = run.clock.next_sample();
        let (state, outputs) =
            sample_in_system(&mut run.system, &run.design, previous_design.as_ref(), run.state.as_ref(), &self.inputs, index);
        if !outputs.all_finite() {
            return Err(format!("sample {index}: the outputs are not finite"));
        }
        run.record(state);
        self.outputs = outputs;
        Ok(())
    }
}

/// One sample of the PID law inside the heading control system.
fn sample_in_system(
    system: &mut HeadingControlSystem,
    design: &Design,
    previous_design: Option<&Design>,
    previous: Option<&ControllerState>,
    inputs: &Inputs,
    index: u64,
) -> (ControllerState, Outputs) {
    let p = &design.parameters;
    let system_parameters = SystemParameters {
        heading_monitor_limit: p.heading_monitor_limit,
        steering_gear: Gear { rate: p.steering_gear_rate, time_constant: GEAR_TIME_CONSTANT },
        rudder_limit: p.rudder_limit,
    };
    system.sample(
        index,
        inputs,
        &system_parameters,
        p.sample_period,
        previous,
        // The PID law follows the ship under manual steering by starting afresh at
        // every sample, and starts afresh at engagement (its start is bumpless, with
        // the setpoint approaching the input's).
        |previous, inputs, run| {
            let fresh = matches!(run, LawRun::Track | LawRun::Engage);
            sample(design, previous_design, if fresh { None } else { previous }, inputs, index)
        },
        |outputs| &mut outputs.rudder_command,
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    fn initialized() -> PidAutopilot {
        let mut autopilot = PidAutopilot::new();
        autopilot.initialize(2.5).unwrap();
        autopilot
    }

    #[test]
    fn the_clock_is_there_from_initialize_on() {
        let fresh = PidAutopilot::new();
        assert!(!fresh.is_initialized());
        assert_eq!(fresh.next_sample_time(), None);
        let mut autopilot = initialized();
        assert!(autopilot.is_initialized());
        assert_eq!(autopilot.next_sample_time(), Some(2.5));
        // Samples at 2.5, 2.6 and 2.7 s lie in [2.5, 2.75).
        autopilot.step(2.5, 0.25).unwrap();
        assert_eq!(autopilot.samples_taken(), 3);
        assert!((autopilot.next_sample_time().unwrap() - 2.8).abs() < 1e-12);
    }

    #[test]
    fn inputs_are_read_and_checked_at_a_sample_only() {
        let mut autopilot = initialized();
        autopilot.step(2.5, 0.05).unwrap();
        autopilot.inputs.heading_setpoint = f64::NAN;
        // No sample in [2.55, 2.6): the setpoint is not read, and the step is fine.
        autopilot.step(2.55, 0.05).unwrap();
        assert_eq!(autopilot.samples_taken(), 1);
        // The next sample reads it: refused with the inputs' rule, nothing changed.
        let before = serde_json::to_string(&autopilot).unwrap();
        let error = autopilot.step(2.6, 0.1).unwrap_err();
        assert!(error.starts_with("headingSetpoint: must be finite"), "{error}");
        assert_eq!(serde_json::to_string(&autopilot).unwrap(), before);
    }

    #[test]
    fn check_step_refuses_what_step_refuses() {
        let mut autopilot = initialized();
        for (time, step_size) in [(2.5, -0.1), (f64::NAN, 0.1), (2.5, f64::INFINITY), (2.5, 1e9)] {
            let refusal = autopilot.check_step(time, step_size).unwrap_err();
            assert_eq!(autopilot.step(time, step_size), Err(refusal));
        }
        assert_eq!(autopilot.check_step(2.5, 100.0), Ok(()));
        assert_eq!(autopilot.samples_taken(), 0, "check_step takes no sample");
    }
}
