//! The sampled-data PID autopilot: heading-control's [`AutopilotShell`] (parameters,
//! inputs, held outputs, the sample clock and the run, the same for LadrcAutopilot)
//! around the PID law ([`Pid`]). Samples at startTime + k samplePeriod, an integer
//! counter; `step(time, h)` takes every sample due in [time, time + h), so with h =
//! samplePeriod exactly one, at the start of the step, with the inputs as set.
//!
//! `initialize` takes no sample: it computes the outputs the first sample would give
//! with the inputs and parameters as they are then (a preview); the first sample proper
//! is taken by the first `step`, with the inputs as set at that time.
//!
//! After `initialize` only the tunable parameters (`parameters::TUNABLE`: the rudder
//! limit and the alarm's) may change; a change takes effect at the next sample.

use serde::{Deserialize, Serialize};

use heading_control::run::SampledRun;
use heading_control::shell::{AutopilotShell, ControlLaw};
use heading_control::system::steering_gear::{Gear, GEAR_TIME_CONSTANT};
use heading_control::system::{HeadingControlSystem, LawRun, SystemParameters};

use crate::gains::Gains;
use crate::parameters::{Parameters, TUNABLE};
use crate::sampled::{sample, ControllerState, Design};
use crate::signals::{Inputs, Outputs};

#[cfg(test)]
mod restored;

/// Fossen's PID heading autopilot with reference feed-forward and wave filter: the
/// [`Pid`] law in heading-control's [`AutopilotShell`], whose methods it has (`Deref`).
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
#[serde(transparent)]
pub struct PidAutopilot(pub AutopilotShell<Pid>);

impl std::ops::Deref for PidAutopilot {
    type Target = AutopilotShell<Pid>;
    fn deref(&self) -> &Self::Target {
        &self.0
    }
}

impl std::ops::DerefMut for PidAutopilot {
    fn deref_mut(&mut self) -> &mut Self::Target {
        &mut self.0
    }
}

impl PidAutopilot {
    /// An autopilot with the default parameters (`Parameters::default()`), inputs at
    /// their start values.
    pub fn new() -> Self {
        Self::default()
    }

    /// An autopilot with `parameters`, or the first rule they break.
    pub fn with_parameters(parameters: Parameters) -> Result<Self, String> {
        AutopilotShell::with_parameters(parameters).map(Self)
    }

    /// Kp, Kd, Ki of the design at nominalSpeed (the calculated parameters; the gains
    /// in use follow the speed, `Parameters::at_speed`).
    pub fn gains(&self) -> Gains {
        let p = self.parameters();
        Gains::pole_placement(p.ship_gain, p.ship_time_constant, p.design_natural_frequency, p.design_damping)
    }

    /// The parameters of the design the last sample used (scheduled on the speed).
    pub fn design_parameters(&self) -> Option<&Parameters> {
        self.design().map(|design| &design.parameters)
    }
}

/// The PID law (`sampled`): pole placement on the Nomoto model, reference
/// feed-forward, the wave filter. It works out nothing at `initialize`: its gains
/// follow from the parameters at every sample.
#[derive(Debug, Clone, PartialEq)]
pub struct Pid;

/// What the PID law works out at `initialize`: nothing (a struct with braces, so that a
/// serialized state tells "initialized" from "not yet": `{}` against null).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct NothingCalculated {}

impl ControlLaw for Pid {
    type Parameters = Parameters;
    type Calculated = NothingCalculated;
    type Design = Design;
    type State = ControllerState;
    type Outputs = Outputs;

    const TUNABLE: &'static [&'static str] = &TUNABLE;

    fn validate(parameters: &Parameters) -> Result<(), String> {
        parameters.validate()
    }

    fn changed(old: &Parameters, new: &Parameters) -> Vec<&'static str> {
        old.changed(new)
    }

    fn sample_period(parameters: &Parameters) -> f64 {
        parameters.sample_period
    }

    fn nominal_speed(parameters: &Parameters) -> f64 {
        parameters.nominal_speed
    }

    fn calculate(_parameters: &Parameters) -> Result<NothingCalculated, String> {
        Ok(NothingCalculated {})
    }

    fn in_use(parameters: &Parameters, _calculated: Option<&NothingCalculated>) -> Parameters {
        parameters.clone()
    }

    fn at_speed(parameters: &Parameters, ratio: f64) -> Parameters {
        parameters.at_speed(ratio)
    }

    /// The speed is in the parameters scheduled at it.
    fn design(parameters: &Parameters, _ratio: f64) -> Design {
        Design::new(parameters)
    }

    fn is_design_of(design: &Design, parameters: &Parameters, _ratio: f64) -> bool {
        design.parameters == *parameters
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

    fn outputs_finite(outputs: &Outputs) -> bool {
        outputs.all_finite()
    }

    /// The design of the last sample is the one its (valid) parameters give.
    fn check_restored_law(
        _autopilot: &AutopilotShell<Self>,
        _calculated: &NothingCalculated,
        run: &SampledRun<Design, ControllerState>,
    ) -> Result<(), String> {
        if run.design.parameters.validate().is_err() || run.design != Design::new(&run.design.parameters) {
            return Err("the design of the last sample is not the one its parameters give".into());
        }
        Ok(())
    }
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
