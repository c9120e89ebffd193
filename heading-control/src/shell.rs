//! The sampled-data autopilot around a control law, written once for LadrcAutopilot and
//! PidAutopilot: parameters, inputs, held outputs, the calculated parameters worked out at
//! `initialize`, and the run ([`SampledRun`]: the sample clock of `heading_control::clock`,
//! the design, the law's state, the heading control system, the speed schedule). A law
//! says what is its own through [`ControlLaw`].
//!
//! Samples fall at t_k = startTime + k samplePeriod (an integer counter, no drift), and
//! `step(time, h)` takes every sample not yet taken with t_k < time + h (less a tolerance
//! of 1e-4 samplePeriod): with h = samplePeriod exactly one, at the start of the step,
//! with the inputs as set. Outputs are held between samples.
//!
//! `initialize` takes no sample: it works out the calculated parameters and computes the
//! outputs the first sample would give with the inputs and parameters as they are then
//! (a preview); the first sample proper is taken by the first `step`. Parameters may
//! change at any time (after `initialize` only the law's tunable ones); a change takes
//! effect at the next sample, where the design follows it and the speed schedule.

use std::fmt::Debug;

use fmi2_export::Restored;
use serde::de::DeserializeOwned;
use serde::{Deserialize, Serialize};

use crate::clock::SampleClock;
use crate::run::{self, SampledRun};
use crate::signals::{Inputs, SystemOutputs};
use crate::speed::SpeedSchedule;
use crate::system::HeadingControlSystem;

#[cfg(test)]
mod tests;

/// What a control law brings to the [`AutopilotShell`]. Implemented by a marker type
/// (the derives of the shell want it `Clone`, `Debug` and `PartialEq`).
pub trait ControlLaw: Clone + Debug + PartialEq {
    /// The parameters (the struct generated from the model description).
    type Parameters: Clone + Debug + Default + PartialEq + Serialize + DeserializeOwned;
    /// What `initialize` works out once from the parameters and holds.
    type Calculated: Clone + Debug + PartialEq + Serialize + DeserializeOwned;
    /// The law's design for the parameters in use at a speed ratio.
    type Design: Clone + Debug + PartialEq + Serialize + DeserializeOwned;
    /// The law's state between samples.
    type State: Clone + Debug + PartialEq + Serialize + DeserializeOwned;
    type Outputs: Clone + Debug + Default + PartialEq + Serialize + DeserializeOwned;

    /// The parameters that may change after `initialize`.
    const TUNABLE: &'static [&'static str];

    fn validate(parameters: &Self::Parameters) -> Result<(), String>;
    /// The names of the parameters that differ between `old` and `new`.
    fn changed(old: &Self::Parameters, new: &Self::Parameters) -> Vec<&'static str>;
    fn sample_period(parameters: &Self::Parameters) -> f64;
    fn nominal_speed(parameters: &Self::Parameters) -> f64;
    fn calculate(parameters: &Self::Parameters) -> Result<Self::Calculated, String>;
    /// The parameters the law uses, with what `initialize` worked out (None before).
    fn in_use(parameters: &Self::Parameters, calculated: Option<&Self::Calculated>) -> Self::Parameters;
    /// The parameters scheduled at the speed ratio U / nominalSpeed.
    fn at_speed(parameters: &Self::Parameters, ratio: f64) -> Self::Parameters;
    fn design(parameters: &Self::Parameters, ratio: f64) -> Self::Design;
    /// Whether `design` is the one of these parameters (at speed) and ratio.
    fn is_design_of(design: &Self::Design, parameters: &Self::Parameters, ratio: f64) -> bool;
    /// One sample of the law inside the heading control system: the design and the
    /// previous sample's design when it changed, the law's previous state, the inputs,
    /// the sample's index.
    fn sample_in_system(
        system: &mut HeadingControlSystem,
        design: &Self::Design,
        previous_design: Option<&Self::Design>,
        previous: Option<&Self::State>,
        inputs: &Inputs,
        index: u64,
    ) -> (Self::State, Self::Outputs);
    fn outputs_finite(outputs: &Self::Outputs) -> bool;
    /// A change of the parameter `name` the law refuses beyond the tunable rule.
    fn check_change(_autopilot: &AutopilotShell<Self>, _name: &str) -> Result<(), String> {
        Ok(())
    }
    /// The rules across parameters that hold for the autopilot as it is (run after a
    /// change; a broken one undoes it).
    fn check_across(_autopilot: &AutopilotShell<Self>) -> Result<(), String> {
        Ok(())
    }
    /// The law's rules of a restored run (its calculated parameters, design and state).
    fn check_restored_law(
        autopilot: &AutopilotShell<Self>,
        calculated: &Self::Calculated,
        run: &SampledRun<Self::Design, Self::State>,
    ) -> Result<(), String>;
}

/// An autopilot of the law `L`. The fields are open to the autopilot crates (their tests
/// edit them as a restored state may be edited); [`AutopilotShell::check_restored`]
/// refuses what the methods cannot produce.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(bound = "")]
pub struct AutopilotShell<L: ControlLaw> {
    pub parameters: L::Parameters,
    /// From `initialize` on.
    pub calculated: Option<L::Calculated>,
    /// The inputs, read at each sample; set them freely between steps.
    pub inputs: Inputs,
    pub outputs: L::Outputs,
    /// From `initialize` on.
    pub run: Option<SampledRun<L::Design, L::State>>,
}

impl<L: ControlLaw> Default for AutopilotShell<L> {
    /// The default parameters, inputs at their start values, outputs 0, not initialized.
    fn default() -> Self {
        Self {
            parameters: L::Parameters::default(),
            calculated: None,
            inputs: Inputs::default(),
            outputs: L::Outputs::default(),
            run: None,
        }
    }
}

impl<L: ControlLaw> AutopilotShell<L> {
    /// An autopilot with `parameters`, or the first rule they break.
    pub fn with_parameters(parameters: L::Parameters) -> Result<Self, String> {
        let mut autopilot = Self::default();
        autopilot.set_parameters(parameters)?;
        Ok(autopilot)
    }

    pub fn parameters(&self) -> &L::Parameters {
        &self.parameters
    }

    /// Replaces all parameters; they take effect at the next sample. `Err` (and nothing
    /// changed) if one breaks its rule, if one that is not tunable changes after
    /// `initialize`, or if the law refuses the change.
    pub fn set_parameters(&mut self, parameters: L::Parameters) -> Result<(), String> {
        L::validate(&parameters)?;
        for name in L::changed(&self.parameters, &parameters) {
            if self.run.is_some() && !L::TUNABLE.contains(&name) {
                return Err(format!("{name}: is fixed after initialization"));
            }
            L::check_change(self, name)?;
        }
        let previous = std::mem::replace(&mut self.parameters, parameters);
        if let Err(rule) = L::check_across(self) {
            self.parameters = previous;
            return Err(rule);
        }
        Ok(())
    }

    /// What `initialize` worked out (None before).
    pub fn calculated(&self) -> Option<&L::Calculated> {
        self.calculated.as_ref()
    }

    /// The parameters the law uses (with what `initialize` worked out).
    pub fn parameters_in_use(&self) -> L::Parameters {
        L::in_use(&self.parameters, self.calculated.as_ref())
    }

    /// The outputs of the last sample (of the preview after `initialize`; all zero and
    /// false before).
    pub fn outputs(&self) -> &L::Outputs {
        &self.outputs
    }

    pub fn is_initialized(&self) -> bool {
        self.run.is_some()
    }

    /// How many samples have been taken.
    pub fn samples_taken(&self) -> u64 {
        self.run.as_ref().map_or(0, SampledRun::samples_taken)
    }

    /// The time of the next sample (None before `initialize`).
    pub fn next_sample_time(&self) -> Option<f64> {
        self.run.as_ref().map(SampledRun::next_sample_time)
    }

    /// The design the last sample used, scheduled on the speed (None before `initialize`).
    pub fn design(&self) -> Option<&L::Design> {
        self.run.as_ref().map(|run| &run.design)
    }

    /// The law's state the last sample left (None before the first).
    pub fn controller_state(&self) -> Option<&L::State> {
        self.run.as_ref().and_then(|run| run.state.as_ref())
    }

    /// What the heading control system reported at the last sample (all false and the
    /// primary heading before the first).
    pub fn system_outputs(&self) -> SystemOutputs {
        self.run.as_ref().map_or_else(SystemOutputs::default, SampledRun::system_outputs)
    }

    /// Starts the sample clock at `start_time`, works out the calculated parameters and
    /// computes the outputs the first sample would give now. Resets the controller state
    /// if called again.
    pub fn initialize(&mut self, start_time: f64) -> Result<(), String> {
        L::validate(&self.parameters)?;
        let clock = SampleClock::new(start_time, L::sample_period(&self.parameters))?;
        self.inputs.check()?;
        let calculated = L::calculate(&self.parameters)?;
        let in_use = L::in_use(&self.parameters, Some(&calculated));
        let mut speed = SpeedSchedule::default();
        let ratio = speed.update(self.inputs.ship_speed, L::nominal_speed(&in_use));
        let design = L::design(&L::at_speed(&in_use, ratio), ratio);
        // The preview runs the system on a copy: the first sample proper starts afresh.
        let mut system = HeadingControlSystem::default();
        let (_, preview) = L::sample_in_system(&mut system, &design, None, None, &self.inputs, 0);
        if !L::outputs_finite(&preview) {
            return Err("the initial outputs are not finite".into());
        }
        self.outputs = preview;
        self.calculated = Some(calculated);
        self.run = Some(SampledRun::new(clock, design, speed));
        Ok(())
    }

    /// Takes every sample due in [time, time + step_size) (see the module comment); the
    /// inputs are checked when a sample is due.
    pub fn step(&mut self, time: f64, step_size: f64) -> Result<(), String> {
        let due = run::samples_due(self.run.as_ref(), time, step_size)?;
        if due > 0 {
            self.inputs.check()?;
        }
        for _ in 0..due {
            self.take_sample()?;
        }
        Ok(())
    }

    /// Whether [`AutopilotShell::step`] takes this step (bounded work per call).
    pub fn check_step(&self, time: f64, step_size: f64) -> Result<(), String> {
        run::check_step(self.run.as_ref(), time, step_size)
    }

    fn take_sample(&mut self) -> Result<(), String> {
        let in_use = L::in_use(&self.parameters, self.calculated.as_ref());
        let run = self.run.as_mut().expect("initialized");
        let ratio = run.speed.update(self.inputs.ship_speed, L::nominal_speed(&in_use));
        let in_use = L::at_speed(&in_use, ratio);
        if L::sample_period(&in_use) != run.clock.sample_period() {
            return Err("samplePeriod changed after initialization".into());
        }
        let previous_design = (!L::is_design_of(&run.design, &in_use, ratio))
            .then(|| std::mem::replace(&mut run.design, L::design(&in_use, ratio)));
        let index = run.clock.next_sample();
        let (state, outputs) =
            L::sample_in_system(&mut run.system, &run.design, previous_design.as_ref(), run.state.as_ref(), &self.inputs, index);
        if !L::outputs_finite(&outputs) {
            return Err(format!("sample {index}: the outputs are not finite"));
        }
        run.record(state);
        self.outputs = outputs;
        Ok(())
    }

    /// `Err` with the broken rule unless this autopilot is one the normal path can
    /// produce in the FMI state that `restored` describes (the export layer's
    /// `Model::check_restored`): the rules that `set_parameters`, `initialize` and
    /// `step` keep, run again on its fields, so that an edited and re-sealed state is
    /// refused instead of hanging a step (a negative sample period) or silently
    /// freezing the controller (a sample clock that is not at the communication point).
    pub fn check_restored(&self, restored: Restored) -> Result<(), String> {
        L::validate(&self.parameters)?;
        let initialized = self.run.is_some();
        match restored {
            Restored::BeforeInitialization if initialized || self.calculated.is_some() => {
                return Err("the autopilot is initialized, but its FMI state says it is not".into());
            }
            Restored::BeforeInitialization if self.outputs != L::Outputs::default() => {
                return Err("before initialization the outputs must be 0 and false".into());
            }
            Restored::Initialized { .. } if !initialized => {
                return Err("the autopilot is not initialized, but its FMI state says it is".into());
            }
            _ => {}
        }
        let Some(run) = self.run.as_ref() else {
            return match self.calculated {
                Some(_) => Err("calculated parameters without a sample clock".into()),
                None => Ok(()),
            };
        };
        let Some(calculated) = self.calculated.as_ref() else {
            return Err("a sample clock without calculated parameters".into());
        };
        run.check_restored_clock(L::sample_period(&self.parameters), restored)?;
        L::check_restored_law(self, calculated, run)?;
        run.check_restored_run()
    }
}

/// The export layer's types the macros name, so that an autopilot crate needs no path to
/// them.
#[doc(hidden)]
pub use fmi2_export::model::Restored as FmiRestored;

/// Inside an autopilot crate's `impl binding::Variables` for its newtype over the
/// [`AutopilotShell`] of `$law`: the inputs (the shared [`Inputs`]), the parameters and
/// their setter (through [`AutopilotShell::set_parameters`], which keeps the law's rules
/// across parameters for the FMI path as for Rust). The outputs and the calculated
/// parameters stay the law's own.
#[macro_export]
macro_rules! shell_variables {
    ($law:ty) => {
        fn fmi_inputs(&self) -> &$crate::signals::Inputs {
            &self.0.inputs
        }

        fn fmi_inputs_mut(&mut self) -> &mut $crate::signals::Inputs {
            &mut self.0.inputs
        }

        fn fmi_parameters(&self) -> &<$law as $crate::shell::ControlLaw>::Parameters {
            &self.0.parameters
        }

        fn fmi_set_parameters(
            &mut self,
            parameters: <$law as $crate::shell::ControlLaw>::Parameters,
        ) -> Result<(), String> {
            self.0.set_parameters(parameters)
        }
    };
}

/// Inside an autopilot crate's `impl Model` for its newtype over the [`AutopilotShell`]:
/// initialize, step, check_step and check_restored of the shell.
#[macro_export]
macro_rules! shell_lifecycle {
    () => {
        fn initialize(&mut self, start_time: f64) -> Result<(), String> {
            self.0.initialize(start_time)
        }

        fn check_restored(&self, restored: $crate::shell::FmiRestored) -> Result<(), String> {
            self.0.check_restored(restored)
        }

        fn check_step(&self, time: f64, step_size: f64) -> Result<(), String> {
            self.0.check_step(time, step_size)
        }

        fn step(&mut self, time: f64, step_size: f64) -> Result<(), String> {
            self.0.step(time, step_size)
        }
    };
}
