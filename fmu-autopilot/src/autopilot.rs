//! The sampled-data autopilot: parameters, inputs, held outputs and the sample clock.
//!
//! The sample clock is heading-control's `SampleClock`, as in PidAutopilot: samples
//! fall at t_k = startTime + k samplePeriod (an integer counter, so no time drift
//! accumulates), and `step(time, h)` executes every sample not yet taken with
//! t_k < time + h (less a tolerance of 1e-4 samplePeriod, so a communication point that
//! drifted to just below or above k samplePeriod neither takes sample k early nor two
//! samples in one step): with h = samplePeriod that is exactly one sample, at the start
//! of the step, with the inputs as set. Outputs are held between samples. Trajectories
//! are therefore the same for any communication step sizes that see the same inputs at
//! the sample instants.
//!
//! `initialize` takes no sample: it works out the `CalculatedParameters` (autoTune's gains,
//! the loop analysis of section 4) and computes the outputs the first sample would
//! give with the inputs and parameters as they are then (a preview); the first sample
//! proper is taken by the first `step`, with the inputs as set at that time.
//!
//! Parameters may change at any time (in FMI only the tunable ones after
//! initialization); a change takes effect at the next sample, bumplessly (see
//! `sampled`). The parameters of variability "fixed" (the sample period,
//! rudderDirection, waveFilter, waveFrequency and the loop design's) are fixed once
//! initialized; with autoTune on, so are the gains it chose.

use serde::{Deserialize, Serialize};

use crate::calculated::CalculatedParameters;
use crate::parameters::{Parameters, TUNABLE, TUNED_PARAMETERS};
use crate::sampled::{engage, sample, track, ControllerState, Design};
use crate::signals::{Inputs, Outputs};

mod restored;

pub use heading_control::clock::MAX_SAMPLES_PER_STEP;
use heading_control::clock::SampleClock;
use heading_control::run::{self, SampledRun};
use heading_control::signals::SystemOutputs;
use heading_control::speed::SpeedSchedule;
use heading_control::system::steering_gear::{Gear};
use heading_control::system::{HeadingControlSystem, LawRun, SystemParameters};

/// The LADRC heading autopilot of Li, Cao, Li 2018 as a sampled-data controller.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Autopilot {
    parameters: Parameters,
    /// From `initialize` on.
    calculated: Option<CalculatedParameters>,
    /// The inputs, read at each sample; set them freely between steps.
    pub inputs: Inputs,
    outputs: Outputs,
    run: Option<Run>,
}

/// The sample clock and controller state, from `initialize` on.
type Run = SampledRun<Design, ControllerState>;

impl Default for Autopilot {
    fn default() -> Self {
        Self::new()
    }
}

impl Autopilot {
    /// An autopilot with the default parameters (`Parameters::default()`), inputs 0.
    pub fn new() -> Self {
        Self {
            parameters: Parameters::default(),
            calculated: None,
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
    /// changed) if one breaks its rule, or, after `initialize`, if one of variability
    /// "fixed" changes (the sample period, rudderDirection, waveFilter, waveFrequency
    /// and the loop-design parameters) or one autoTune chose and holds. The FMI path
    /// sets parameters through here too.
    pub fn set_parameters(&mut self, parameters: Parameters) -> Result<(), String> {
        parameters.validate()?;
        for name in self.parameters.changed(&parameters) {
            if self.run.is_some() && !TUNABLE.contains(&name) {
                return Err(format!("{name}: is fixed after initialization"));
            }
            self.check_tunable(name)?;
        }
        let previous = std::mem::replace(&mut self.parameters, parameters);
        if let Err(rule) = self.check_rudder_limit_against_the_tuning() {
            self.parameters = previous;
            return Err(format!("rudderLimit: {rule}"));
        }
        Ok(())
    }

    /// `Err` if the parameter `name` is one that autoTune chose and holds.
    pub(crate) fn check_tunable(&self, name: &str) -> Result<(), String> {
        let held = self.calculated.as_ref().is_some_and(|c| c.auto_tuned);
        if held && TUNED_PARAMETERS.contains(&name) {
            Err(format!(
                "{name}: is chosen by autoTune and held after initialization (its value in use: the tuned* calculated parameters)"
            ))
        } else {
            Ok(())
        }
    }

    /// The gains in use and the loop analysis, from `initialize` on.
    pub fn calculated(&self) -> Option<&CalculatedParameters> {
        self.calculated.as_ref()
    }

    /// The parameters the controller uses: with autoTune's gains when it is on.
    pub fn parameters_in_use(&self) -> Parameters {
        match &self.calculated {
            Some(c) => c.apply(&self.parameters),
            None => self.parameters.clone(),
        }
    }

    /// The outputs of the last sample (of the preview after `initialize`; all zero
    /// and false before).
    pub fn outputs(&self) -> &Outputs {
        &self.outputs
    }

    /// During the run, autoTune's design rule turnRudderLimit <= rudderLimit (checked
    /// across parameters at initialization) also holds for a retuned rudderLimit.
    pub(crate) fn check_rudder_limit_against_the_tuning(&self) -> Result<(), String> {
        let p = self.parameters();
        let limit = p.rudder_limit;
        if self.is_initialized() && p.auto_tune && limit < p.turn_rudder_limit {
            return Err(format!(
                "must not go below turnRudderLimit {:.2} deg while autoTune is on (got {:.2} deg)",
                p.turn_rudder_limit.to_degrees(),
                limit.to_degrees()
            ));
        }
        Ok(())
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
        let calculated = CalculatedParameters::new(&self.parameters)?;
        let mut speed = SpeedSchedule::default();
        let ratio = speed.update(self.inputs.ship_speed, self.parameters.nominal_speed);
        let design = Design::scheduled(&calculated.apply(&self.parameters).at_speed(ratio), ratio);
        // The preview runs the system on a copy: the first sample proper starts afresh.
        let mut system = HeadingControlSystem::default();
        let (_, preview) = sample_in_system(&mut system, &design, None, None, &self.inputs, 0);
        if !preview.all_finite() {
            return Err("the initial outputs are not finite".into());
        }
        self.outputs = preview;
        self.calculated = Some(calculated);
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

    /// Whether [`Autopilot::step`] takes this step (bounded work per call).
    pub fn check_step(&self, time: f64, step_size: f64) -> Result<(), String> {
        run::check_step(self.run.as_ref(), time, step_size)
    }

    /// The controller state left by the last sample (for tests of the crate).
    /// The parameters of the design the last sample used (scheduled on the speed).
    #[cfg(test)]
    pub(crate) fn design_parameters(&self) -> Option<&Parameters> {
        self.run.as_ref().map(|run| &run.design.parameters)
    }

    #[cfg(test)]
    pub(crate) fn controller_state(&self) -> Option<&ControllerState> {
        self.run.as_ref().and_then(|run| run.state.as_ref())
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
        let mut in_use = self.parameters_in_use();
        let run = self.run.as_mut().expect("initialized");
        let ratio = run.speed.update(self.inputs.ship_speed, in_use.nominal_speed);
        in_use = in_use.at_speed(ratio);
        if in_use.sample_period != run.clock.sample_period() {
            return Err("samplePeriod changed after initialization".into());
        }
        let previous_design = (run.design.parameters != in_use || run.design.speed_ratio() != ratio).then(|| {
            let new = Design::scheduled(&in_use, ratio);
            std::mem::replace(&mut run.design, new)
        });
        let (state, outputs) = sample_in_system(
            &mut run.system,
            &run.design,
            previous_design.as_ref(),
            run.state.as_ref(),
            &self.inputs,
            run.clock.next_sample(),
        );
        if !outputs.all_finite() {
            return Err(format!(
                "sample {}: the outputs are not finite",
                run.clock.next_sample()
            ));
        }
        run.record(state);
        self.outputs = outputs;
        Ok(())
    }
}

/// One sample of the LADRC law inside the heading control system. A restart (after
/// manual steering or a time without heading) starts the law afresh, bumplessly from
/// the measured rudder; the rudder travel carries on.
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
        steering_gear: Gear { rate: p.steering_gear_rate, time_constant: p.steering_time_constant },
        rudder_limit: p.rudder_limit,
    };
    let law = |law_previous: Option<&ControllerState>, inputs: &Inputs, run: LawRun| {
        let (mut state, mut outputs) = match (run, law_previous) {
            (LawRun::Engage, Some(tracked)) => engage(design, previous_design, tracked, inputs, index),
            _ => sample(design, previous_design, law_previous, inputs, index),
        };
        if let (None, Some(before)) = (law_previous, previous) {
            state.rudder_travel = before.rudder_travel + (inputs.rudder_angle - before.measured_rudder).abs();
            outputs.rudder_travel = state.rudder_travel;
        }
        if run == LawRun::Track {
            state = track(design, state, inputs);
        }
        (state, outputs)
    };
    system.sample(index, inputs, &system_parameters, p.sample_period, previous, law, |outputs| &mut outputs.rudder_command)
}
