//! The rules an autopilot read from a serialized FMU state must keep (the export
//! layer's `Model::check_restored`): those that `set_parameters`, `initialize` and
//! `step` keep, run again on its fields, so that an edited and re-sealed state is
//! refused instead of hanging a step (a negative sample period) or silently freezing
//! the controller (a sample clock that is not at the communication point).

use fmi2_export::time_tolerance;
use fmi2_export::Restored;

use super::Autopilot;
use crate::sampled::Design;
use crate::signals::Outputs;

impl Autopilot {
    /// `Err` with the broken rule unless this autopilot is one the normal path can
    /// produce in the FMI state that `restored` describes.
    pub(crate) fn check_restored(&self, restored: Restored) -> Result<(), String> {
        self.parameters.validate()?;
        let initialized = self.run.is_some();
        match restored {
            Restored::BeforeInitialization if initialized || self.calculated.is_some() => {
                return Err(
                    "the autopilot is initialized, but its FMI state says it is not".into(),
                );
            }
            Restored::BeforeInitialization if self.outputs != Outputs::default() => {
                return Err("before initialization the outputs must be 0 and false".into());
            }
            Restored::Initialized { .. } if !initialized => {
                return Err(
                    "the autopilot is not initialized, but its FMI state says it is".into(),
                );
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
        // The clock's own rules, run again, and the clock at the communication point.
        let (start_time, time) = match restored {
            Restored::Initialized { start_time, time } => (start_time, Some(time)),
            _ => (run.clock.sample_time(0), None),
        };
        let rounding = time.map_or(0.0, |t| 2.0 * time_tolerance(t));
        run.clock.check_restored(self.parameters.sample_period, start_time, time, rounding)?;
        if calculated.auto_tuned != self.parameters.auto_tune {
            return Err("the calculated parameters do not follow autoTune".into());
        }
        self.parameters_in_use()
            .validate()
            .map_err(|rule| format!("the gains in use: {rule}"))?;
        self.check_rudder_limit_against_the_tuning()
            .map_err(|rule| format!("rudderLimit: {rule}"))?;
        run.design
            .parameters
            .validate()
            .map_err(|rule| format!("the design of the last sample: {rule}"))?;
        if run.design.parameters.sample_period != run.clock.sample_period()
            || run.design != Design::new(&run.design.parameters)
        {
            return Err("the design of the last sample is not the one its parameters give".into());
        }
        if run.state.is_none() != (run.clock.next_sample() == 0) {
            return Err("the controller state does not match the samples taken".into());
        }
        if let Some(state) = run.state.as_ref() {
            state.check_wave_state(&run.design)?;
        }
        Ok(())
    }
}
