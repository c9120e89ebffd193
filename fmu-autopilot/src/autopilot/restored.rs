//! The rules a LadrcAutopilot read from a serialized FMU state must keep that are the
//! LADRC law's own; heading-control's `AutopilotShell::check_restored` runs those both
//! laws share (the FMI state, the clock at the communication point, the run) around them.

use heading_control::run::SampledRun;
use heading_control::shell::AutopilotShell;

use super::{check_rudder_limit_against_the_tuning, Ladrc};
use crate::calculated::CalculatedParameters;
use crate::sampled::{ControllerState, Design};

/// The LADRC law's rules of a restored run (heading-control's
/// `AutopilotShell::check_restored` runs the rules both laws share around them): the
/// calculated parameters follow autoTune, the gains in use and the rudder limit keep
/// their rules, the design of the last sample is the one its parameters and speed ratio
/// give, the wave state is there exactly when the wave filter is on.
pub(super) fn check_law(
    autopilot: &AutopilotShell<Ladrc>,
    calculated: &CalculatedParameters,
    run: &SampledRun<Design, ControllerState>,
) -> Result<(), String> {
    if calculated.auto_tuned != autopilot.parameters.auto_tune {
        return Err("the calculated parameters do not follow autoTune".into());
    }
    autopilot.parameters_in_use().validate().map_err(|rule| format!("the gains in use: {rule}"))?;
    check_rudder_limit_against_the_tuning(autopilot)?;
    run.design.parameters.validate().map_err(|rule| format!("the design of the last sample: {rule}"))?;
    if run.design.parameters.sample_period != run.clock.sample_period()
        || run.design != Design::scheduled(&run.design.parameters, run.design.speed_ratio())
    {
        return Err("the design of the last sample is not the one its parameters give".into());
    }
    if let Some(state) = run.state.as_ref() {
        state.check_wave_state(&run.design)?;
    }
    if run.design.speed_ratio() != run.speed.ratio {
        return Err("the speed ratio of the design is not the schedule's".into());
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{Autopilot, Parameters};
    use fmi2_export::Restored;

    fn initialized(parameters: Parameters, samples: usize) -> Autopilot {
        let mut autopilot = Autopilot::with_parameters(parameters).unwrap();
        autopilot.initialize(0.0).unwrap();
        autopilot.inputs.heading_setpoint = 0.2;
        for k in 0..samples {
            autopilot.step(k as f64 * 0.1, 0.1).unwrap();
        }
        autopilot
    }

    fn at(autopilot: &Autopilot, time: f64) -> Result<(), String> {
        autopilot.check_restored(Restored::Initialized { start_time: 0.0, time, drift: 0.0 })
    }

    fn refused(result: Result<(), String>, rule: &str) {
        let error = result.expect_err(rule);
        assert!(error.contains(rule), "{error}, expected: {rule}");
    }

    /// Each rule of `check_restored` against the one edit of a serialized state that
    /// breaks it; the autopilot the normal path leaves passes, in each FMI state.
    #[test]
    fn a_restored_autopilot_must_be_one_the_normal_path_leaves() {
        let fresh = Autopilot::new();
        assert_eq!(fresh.check_restored(Restored::BeforeInitialization), Ok(()));
        assert_eq!(fresh.check_restored(Restored::InError), Ok(()));
        refused(at(&fresh, 0.0), "not initialized, but its FMI state says it is");
        let mut bad_parameter = fresh.clone();
        bad_parameter.parameters.sample_period = -1.0;
        refused(bad_parameter.check_restored(Restored::BeforeInitialization), "samplePeriod: must be >= 0.001 s");
        let mut outputs = fresh.clone();
        outputs.outputs.rudder_command = 0.1;
        refused(outputs.check_restored(Restored::BeforeInitialization), "the outputs must be 0 and false");

        // Initialized, before and after samples.
        let preview = initialized(Parameters::default(), 0);
        assert_eq!(at(&preview, 0.0), Ok(()));
        let run = initialized(Parameters::default(), 5);
        assert_eq!(at(&run, 0.5), Ok(()));
        assert_eq!(run.check_restored(Restored::InError), Ok(()));
        refused(run.check_restored(Restored::BeforeInitialization), "is initialized, but its FMI state says it is not");
        refused(at(&run, 0.3), "is not at the communication point 0.3 s");
        refused(run.check_restored(Restored::Initialized { start_time: 1.0, time: 0.5, drift: 0.0 }), "started at 0 s");
        let mut no_run = fresh.clone();
        no_run.calculated = run.calculated.clone();
        refused(no_run.check_restored(Restored::BeforeInitialization), "is initialized, but its FMI state says it is not");
        refused(no_run.check_restored(Restored::InError), "calculated parameters without a sample clock");
        let mut no_calculated = run.clone();
        no_calculated.calculated = None;
        refused(at(&no_calculated, 0.5), "a sample clock without calculated parameters");
        let mut auto_tune = run.clone();
        auto_tune.parameters.auto_tune = true;
        refused(at(&auto_tune, 0.5), "the calculated parameters do not follow autoTune");

        // The design of the last sample: its own rules, the clock's period and the
        // design its parameters give.
        let mut design = run.clone();
        design.run.as_mut().unwrap().design.parameters.control_bandwidth = -1.0;
        refused(at(&design, 0.5), "the design of the last sample: ");
        let mut stale = run.clone();
        stale.run.as_mut().unwrap().design.parameters.control_bandwidth *= 1.5;
        refused(at(&stale, 0.5), "the design of the last sample is not the one its parameters give");
        let mut period = run.clone();
        let changed = Parameters { sample_period: 0.2, ..run.parameters.clone() };
        period.run.as_mut().unwrap().design = Design::new(&changed);
        refused(at(&period, 0.5), "the design of the last sample is not the one its parameters give");

        // The controller state exactly when a sample was taken, and its wave state.
        let mut lost = run.clone();
        lost.run.as_mut().unwrap().state = None;
        refused(at(&lost, 0.5), "does not match the samples taken");
        let mut early = preview.clone();
        early.run.as_mut().unwrap().state = run.run.as_ref().unwrap().state.clone();
        refused(at(&early, 0.0), "does not match the samples taken");
        let filtered = initialized(Parameters { wave_filter: true, ..Parameters::default() }, 5);
        assert_eq!(at(&filtered, 0.5), Ok(()));
        let mut wave = filtered.clone();
        wave.run.as_mut().unwrap().state.as_mut().unwrap().wave = None;
        refused(at(&wave, 0.5), "waveFilter is on, but the controller has no wave state");
        // The speed schedule: the design's ratio is the schedule's, within its bounds.
        let mut unscheduled = filtered.clone();
        unscheduled.run.as_mut().unwrap().speed.ratio = 1.5;
        refused(at(&unscheduled, 0.5), "the speed ratio of the design is not the schedule's");
    }

    /// With autoTune on: the gains in use (autoTune's, held in the calculated
    /// parameters) keep their rules, and so does the rudder limit against the tuning.
    #[test]
    fn a_restored_auto_tuned_autopilot_keeps_the_tuning_rules() {
        let run = initialized(Parameters { auto_tune: true, ..Parameters::default() }, 3);
        assert_eq!(at(&run, 0.3), Ok(()));
        let mut gains = run.clone();
        gains.calculated.as_mut().unwrap().gains.observer_bandwidth = 0.0;
        refused(at(&gains, 0.3), "the gains in use: ");
        let mut limit = run.clone();
        limit.parameters.rudder_limit = 0.5 * run.parameters.turn_rudder_limit;
        refused(at(&limit, 0.3), "rudderLimit: must not go below turnRudderLimit");
        let mut off = run.clone();
        off.calculated.as_mut().unwrap().auto_tuned = false;
        refused(at(&off, 0.3), "the calculated parameters do not follow autoTune");
    }
}
