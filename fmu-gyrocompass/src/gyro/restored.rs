//! The rules a gyro read from a serialized FMU state must keep (the export layer's
//! `Model::check_restored`): those that the setters, `initialize` and `step` keep, run
//! again on its fields, so that an edited and re-sealed state is refused instead of
//! giving outputs no gyro of these parameters gives.

use super::{GyroCompass, Run};
use crate::delay::{delay_in_updates, DelayLine};
use crate::fault::Fault;
use fmi2_export::{time_tolerance, Restored};
use std::f64::consts::{FRAC_PI_2, PI, TAU};

impl GyroCompass {
    /// `Err` with the broken rule unless this gyro is one the normal path can produce
    /// in the FMI state that `restored` describes.
    pub(crate) fn check_restored(&self, restored: Restored) -> Result<(), String> {
        self.parameters.validate()?;
        let fault = Fault::of(&self.parameters)?;
        let Some(run) = &self.run else {
            return match restored {
                Restored::Initialized { .. } => Err("the gyro is not initialized, but its FMI state says it is".into()),
                _ if self.outputs != super::outputs_before_initialization() => Err("before initialization the outputs must be the defaults".into()),
                _ => Ok(()),
            };
        };
        let (start_time, time) = match restored {
            Restored::BeforeInitialization => return Err("the gyro is initialized, but its FMI state says it is not".into()),
            // The clock samples the master's time: compared with `time`, not less the drift.
            Restored::Initialized { start_time, time, .. } => (start_time, Some(time)),
            Restored::InError => (run.clock.sample_time(0), None),
        };
        let rounding = time.map_or(0.0, |t| 2.0 * time_tolerance(t, start_time));
        run.clock.check_restored(self.parameters.sample_period, start_time, time, rounding)?;
        self.check_run(run)?;
        self.check_outputs(fault)
    }

    /// The follow-up and the delay line as the updates taken leave them.
    fn check_run(&self, run: &Run) -> Result<(), String> {
        let taken = run.clock.next_sample();
        match &run.follow_up {
            Some(follow_up) if taken > 0 => follow_up.check()?,
            None if taken == 0 => {}
            _ => return Err(format!("the follow-up state does not match the {taken} updates taken")),
        }
        let (updates, _) = delay_in_updates(self.parameters.latency, self.parameters.sample_period);
        let expected = taken.min(DelayLine::capacity(updates) as u64);
        if run.delay.len() as u64 != expected {
            return Err(format!("the delay line holds {} measurements, {expected} after {taken} updates", run.delay.len()));
        }
        run.delay.check()
    }

    /// The outputs within what an update gives.
    fn check_outputs(&self, fault: Fault) -> Result<(), String> {
        let o = &self.outputs;
        if !(o.heading >= 0.0 && o.heading < TAU) {
            return Err(format!("the heading {} rad is not in [0, 2 pi)", o.heading));
        }
        if !(o.heading_error >= -PI && o.heading_error < PI) {
            return Err(format!("the heading error {} rad is not in [-pi, pi)", o.heading_error));
        }
        if o.speed_error.is_nan() || o.speed_error.abs() >= FRAC_PI_2 || (self.parameters.speed_error_corrected && o.speed_error != 0.0) {
            return Err(format!("the speed error {} rad is not one these parameters give", o.speed_error));
        }
        if o.heading_valid != o.rate_of_turn_valid || (!o.heading_valid && fault != Fault::Invalid) {
            return Err("the validity flags are not those the fault gives".into());
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Parameters;

    /// A gyro turning, 2 s after its start at 0, with a latency of 0.35 s.
    fn stepped() -> GyroCompass {
        let mut gyro = GyroCompass::with_parameters(Parameters { latency: 0.35, ..Parameters::default() });
        gyro.initialize(0.0).unwrap();
        let mut time = 0.0;
        for k in 0..20 {
            gyro.set_true_heading(0.05 * k as f64);
            gyro.set_yaw_rate(0.5);
            gyro.step(time, 0.1).unwrap();
            time += 0.1;
        }
        gyro
    }

    const AT_2_S: Restored = Restored::Initialized { start_time: 0.0, time: 2.0, drift: 0.0 };

    #[test]
    fn a_gyro_of_the_normal_path_passes() {
        stepped().check_restored(AT_2_S).unwrap();
        stepped().check_restored(Restored::InError).unwrap();
        let mut fresh = GyroCompass::new();
        fresh.set_true_heading(3.0); // the inputs may be anything before initialization
        fresh.check_restored(Restored::BeforeInitialization).unwrap();
        fresh.initialize(0.0).unwrap();
        fresh.check_restored(Restored::Initialized { start_time: 0.0, time: 0.0, drift: 0.0 }).unwrap();
    }

    /// Each rule refuses the edit that breaks it, naming the rule.
    #[test]
    fn each_rule_refuses_its_edit() {
        type Edit = fn(&mut GyroCompass);
        let edits: [(Edit, &str); 11] = [
            (|g| g.parameters.sample_period = 0.0, "samplePeriod: must be"),
            (|g| g.parameters.fault = 9, "fault:"),
            (|g| g.parameters.sample_period = 0.2, "the sample clock runs at 0.1 s"),
            (|g| g.run.as_mut().unwrap().follow_up = None, "the follow-up state does not match"),
            (|g| g.run.as_mut().unwrap().follow_up = Some(crate::errors::FollowUp::settled(f64::NAN)), "the follow-up state is not finite"),
            (|g| g.run.as_mut().unwrap().delay = DelayLine::default(), "the delay line holds 0 measurements, 5"),
            (|g| g.outputs.heading = TAU, "the heading 6.28"),
            (|g| g.outputs.heading_error = PI, "the heading error"),
            (|g| g.outputs.speed_error = 0.01, "the speed error 0.01 rad"),
            (|g| g.outputs.heading_valid = false, "the validity flags"),
            (|g| g.run = None, "the gyro is not initialized"),
        ];
        for (edit, why) in edits {
            let mut gyro = stepped();
            edit(&mut gyro);
            let error = gyro.check_restored(AT_2_S).unwrap_err();
            assert!(error.starts_with(why), "{why}: {error}");
        }
        let error = stepped().check_restored(Restored::Initialized { start_time: 0.0, time: 1.0, drift: 0.0 }).unwrap_err();
        assert!(error.contains("not at the communication point 1 s"), "{error}");
        let error = stepped().check_restored(Restored::BeforeInitialization).unwrap_err();
        assert!(error.contains("says it is not"), "{error}");
        let mut fresh = GyroCompass::new();
        fresh.outputs.heading = 1.0;
        let error = fresh.check_restored(Restored::BeforeInitialization).unwrap_err();
        assert!(error.contains("the outputs must be the defaults"), "{error}");
    }
}
