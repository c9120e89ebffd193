//! The rules a PidAutopilot read from a serialized FMU state must keep (the export
//! layer's `Model::check_restored`): those that `set_parameters`, `initialize` and
//! `step` keep, run again on its fields, so that an edited and re-sealed state is
//! refused instead of hanging a step or freezing the controller.

use fmi2_export::time_tolerance;
use fmi2_export::Restored;

use super::PidAutopilot;

impl PidAutopilot {
    /// `Err` with the broken rule unless this autopilot is one the normal path can
    /// produce in the FMI state that `restored` describes.
    pub(crate) fn check_restored(&self, restored: Restored) -> Result<(), String> {
        self.parameters().validate()?;
        let Some((clock, design_is_current, has_state)) = self.run_summary() else {
            return match restored {
                Restored::Initialized { .. } => Err("the autopilot is not initialized, but its FMI state says it is".into()),
                _ => Ok(()),
            };
        };
        if matches!(restored, Restored::BeforeInitialization) {
            return Err("the autopilot is initialized, but its FMI state says it is not".into());
        }
        // The clock's own rules (a sample period > 0 and finite times), run again.
        if clock.sample_period() != self.parameters().sample_period {
            return Err(format!(
                "the sample clock runs at {} s, samplePeriod is {} s (fixed after initialization)",
                clock.sample_period(),
                self.parameters().sample_period
            ));
        }
        heading_control::clock::SampleClock::new(clock.sample_time(0), clock.sample_period())?;
        if !design_is_current {
            return Err("the design of the last sample is not the one its parameters give".into());
        }
        if has_state != (clock.next_sample() > 0) {
            return Err("the controller state does not match the samples taken".into());
        }
        if let Restored::Initialized { start_time, time } = restored {
            let rounding = 2.0 * time_tolerance(time) + 1e-4 * clock.sample_period();
            if clock.sample_time(0) != start_time {
                return Err(format!(
                    "the sample clock started at {} s, the experiment at {start_time} s",
                    clock.sample_time(0)
                ));
            }
            let next = clock.next_sample_time();
            let last_before = clock.next_sample() == 0 || clock.sample_time(clock.next_sample() - 1) < time + rounding;
            if !(next >= time - rounding && last_before) {
                return Err(format!(
                    "the sample clock ({} samples) is not at the communication point {time} s",
                    clock.next_sample()
                ));
            }
        }
        Ok(())
    }
}
