//! The run of a sampled autopilot from `initialize` on, the same for either control
//! law: its sample clock, the design of the last sample, the law's state, the heading
//! control system around the law and the speed schedule; how many samples a step takes;
//! and the rules of a restored run that do not depend on the law.

use fmi2_export::{time_tolerance, Restored};
use serde::{Deserialize, Serialize};

use crate::clock::SampleClock;
use crate::signals::SystemOutputs;
use crate::speed::SpeedSchedule;
use crate::system::HeadingControlSystem;

/// The sample clock and the controller state of a law whose design is `D` and whose
/// state is `S`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SampledRun<D, S> {
    /// Started at the start time with the sample period (fixed).
    pub clock: SampleClock,
    /// The design of the last sample taken (or of the preview, before the first).
    pub design: D,
    /// None until the first sample.
    pub state: Option<S>,
    /// The heading control system around the law.
    pub system: HeadingControlSystem,
    /// The speed ratio the design is scheduled at.
    pub speed: SpeedSchedule,
}

impl<D, S> SampledRun<D, S> {
    /// A run before its first sample, with a heading control system that starts afresh.
    pub fn new(clock: SampleClock, design: D, speed: SpeedSchedule) -> Self {
        Self { clock, design, state: None, system: HeadingControlSystem::default(), speed }
    }

    /// How many samples have been taken.
    pub fn samples_taken(&self) -> u64 {
        self.clock.next_sample()
    }

    pub fn next_sample_time(&self) -> f64 {
        self.clock.next_sample_time()
    }

    /// What the heading control system reported at the last sample.
    pub fn system_outputs(&self) -> SystemOutputs {
        self.system.outputs()
    }

    /// Keeps the state a sample left and moves the clock to the next sample.
    pub fn record(&mut self, state: S) {
        self.state = Some(state);
        self.clock.advance();
    }

    /// The clock's own rules, run again, and the clock at the communication point of
    /// `restored` (with twice the export layer's rounding of that point).
    pub fn check_restored_clock(&self, sample_period: f64, restored: Restored) -> Result<(), String> {
        let (start_time, time) = match restored {
            Restored::Initialized { start_time, time, .. } => (start_time, Some(time)),
            _ => (self.clock.sample_time(0), None),
        };
        let rounding = time.map_or(0.0, |t| 2.0 * time_tolerance(t, start_time));
        self.clock.check_restored(sample_period, start_time, time, rounding)
    }

    /// A state exactly when a sample has been taken, the speed schedule within its
    /// bounds, and the heading control system's own rules.
    pub fn check_restored_run(&self) -> Result<(), String> {
        if self.state.is_some() != (self.clock.next_sample() > 0) {
            return Err("the controller state does not match the samples taken".into());
        }
        if !self.speed.is_consistent() {
            return Err("the speed ratio of the design is outside its bounds".into());
        }
        self.system.check_restored()
    }
}

/// How many samples a step of `step_size` from `time` takes; Err before `initialize`
/// (no run) or for a step the clock refuses (not finite, negative, too many samples).
pub fn samples_due<D, S>(run: Option<&SampledRun<D, S>>, time: f64, step_size: f64) -> Result<u64, String> {
    match run {
        Some(run) => run.clock.samples_due(time, step_size),
        None => Err("step before initialize".into()),
    }
}

/// Whether a step is one the autopilot takes (bounded work per call): the clock's
/// rule once initialized; before, the export layer refuses the step itself.
pub fn check_step<D, S>(run: Option<&SampledRun<D, S>>, time: f64, step_size: f64) -> Result<(), String> {
    match run {
        Some(run) => run.clock.samples_due(time, step_size).map(|_| ()),
        None => Ok(()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn run(samples: u64) -> SampledRun<f64, u64> {
        let mut run = SampledRun::new(SampleClock::new(1.0, 0.5).unwrap(), 0.0, SpeedSchedule::default());
        for k in 0..samples {
            run.record(k);
        }
        run
    }

    #[test]
    fn a_run_counts_its_samples_and_keeps_the_last_state() {
        let run = run(3);
        assert_eq!((run.samples_taken(), run.state, run.next_sample_time()), (3, Some(2), 2.5));
        assert_eq!(samples_due(Some(&run), 2.5, 1.0), Ok(2));
        assert_eq!(samples_due::<f64, u64>(None, 2.5, 1.0).unwrap_err(), "step before initialize");
        assert_eq!(check_step::<f64, u64>(None, 2.5, f64::NAN), Ok(()));
        assert!(check_step(Some(&run), 2.5, f64::NAN).is_err());
        assert_eq!(check_step(Some(&run), 2.5, 1.0), Ok(()));
    }

    /// The system's report is the run's: a primary heading flagged invalid with no other
    /// source raises the heading sensor alarm.
    #[test]
    fn a_run_reports_what_its_system_reports() {
        use crate::signals::Inputs;
        use crate::system::steering_gear::{Gear, GEAR_TIME_CONSTANT};
        use crate::system::SystemParameters;
        let mut run = run(0);
        assert_eq!(run.system_outputs(), SystemOutputs::default());
        let p = SystemParameters {
            heading_monitor_limit: 0.1,
            steering_gear: Gear { rate: 0.04, time_constant: GEAR_TIME_CONSTANT },
            rudder_limit: 0.6,
        };
        let lost = Inputs { heading_valid: false, ..Inputs::default() };
        run.system.begin(0, &lost, &p, 0.5);
        let outputs = run.system.end(0, &lost, &p, 0.5, 0.0);
        assert!(outputs.heading_sensor_alarm);
        assert_eq!(run.system_outputs(), outputs);
    }

    #[test]
    fn a_restored_run_keeps_the_rules() {
        let at = |time: f64| Restored::Initialized { start_time: 1.0, time, drift: 0.0 };
        let three = run(3);
        assert_eq!(three.check_restored_clock(0.5, at(2.5)), Ok(()));
        assert_eq!(three.check_restored_clock(0.5, Restored::InError), Ok(()));
        assert!(three.check_restored_clock(0.5, at(3.0)).unwrap_err().contains("not at the communication point"));
        assert_eq!(three.check_restored_run(), Ok(()));
        assert_eq!(run(0).check_restored_run(), Ok(()));
        let mut lost = run(3);
        lost.state = None;
        assert!(lost.check_restored_run().unwrap_err().contains("does not match the samples taken"));
        let mut early = run(0);
        early.state = Some(1);
        assert!(early.check_restored_run().unwrap_err().contains("does not match the samples taken"));
        let mut fast = run(3);
        fast.speed.ratio = 100.0;
        assert!(fast.check_restored_run().unwrap_err().contains("outside its bounds"));
    }
}
