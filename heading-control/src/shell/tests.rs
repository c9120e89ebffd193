//! The shell around a toy law: rudder = gain (setpoint - heading), its state the count
//! of samples, its design the gain scaled by the speed ratio.

use super::*;
use crate::run::SampledRun;

#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
struct ToyParameters {
    gain: f64,
    sample_period: f64,
    nominal_speed: f64,
    /// Tunable; must not exceed `gain` (the rule across parameters).
    limit: f64,
}

fn parameters() -> ToyParameters {
    ToyParameters { gain: 2.0, sample_period: 0.5, nominal_speed: 5.0, limit: 1.0 }
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
struct ToyDesign {
    gain: f64,
    ratio: f64,
    sample_period: f64,
}

#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
struct ToyOutputs {
    rudder: f64,
    /// Whether the sample saw a changed design.
    redesigned: bool,
}

#[derive(Debug, Clone, PartialEq)]
struct Toy;

impl ControlLaw for Toy {
    type Parameters = ToyParameters;
    type Calculated = f64;
    type Design = ToyDesign;
    type State = u64;
    type Outputs = ToyOutputs;

    const TUNABLE: &'static [&'static str] = &["limit"];

    fn validate(p: &ToyParameters) -> Result<(), String> {
        if p.sample_period > 0.0 && p.gain.is_finite() {
            Ok(())
        } else {
            Err("samplePeriod: must be > 0".into())
        }
    }

    fn changed(old: &ToyParameters, new: &ToyParameters) -> Vec<&'static str> {
        let mut names = Vec::new();
        if old.gain != new.gain {
            names.push("gain");
        }
        if old.limit != new.limit {
            names.push("limit");
        }
        if old.sample_period != new.sample_period {
            names.push("samplePeriod");
        }
        names
    }

    fn sample_period(p: &ToyParameters) -> f64 {
        p.sample_period
    }

    fn nominal_speed(p: &ToyParameters) -> f64 {
        p.nominal_speed
    }

    /// "Tunes" the gain: twice the parameter's.
    fn calculate(p: &ToyParameters) -> Result<f64, String> {
        Ok(2.0 * p.gain)
    }

    fn in_use(p: &ToyParameters, calculated: Option<&f64>) -> ToyParameters {
        ToyParameters { gain: calculated.copied().unwrap_or(p.gain), ..p.clone() }
    }

    fn at_speed(p: &ToyParameters, ratio: f64) -> ToyParameters {
        ToyParameters { gain: p.gain / ratio, ..p.clone() }
    }

    fn design(p: &ToyParameters, ratio: f64) -> ToyDesign {
        ToyDesign { gain: p.gain, ratio, sample_period: p.sample_period }
    }

    fn is_design_of(design: &ToyDesign, p: &ToyParameters, ratio: f64) -> bool {
        *design == Self::design(p, ratio)
    }

    fn sample_in_system(
        _system: &mut HeadingControlSystem,
        design: &ToyDesign,
        previous_design: Option<&ToyDesign>,
        previous: Option<&u64>,
        inputs: &Inputs,
        _index: u64,
    ) -> (u64, ToyOutputs) {
        let rudder = design.gain * (inputs.heading_setpoint - inputs.heading);
        (previous.map_or(1, |n| n + 1), ToyOutputs { rudder, redesigned: previous_design.is_some() })
    }

    fn outputs_finite(outputs: &ToyOutputs) -> bool {
        outputs.rudder.is_finite()
    }

    fn check_change(autopilot: &AutopilotShell<Self>, name: &str) -> Result<(), String> {
        if name == "gain" && autopilot.parameters.limit < 0.0 {
            return Err("gain: held while limit is negative".into());
        }
        Ok(())
    }

    fn check_across(autopilot: &AutopilotShell<Self>) -> Result<(), String> {
        if autopilot.parameters.limit > autopilot.parameters.gain {
            return Err("limit: must not exceed gain".into());
        }
        Ok(())
    }

    fn check_restored_law(
        autopilot: &AutopilotShell<Self>,
        calculated: &f64,
        run: &SampledRun<ToyDesign, u64>,
    ) -> Result<(), String> {
        if *calculated != 2.0 * autopilot.parameters.gain {
            return Err("the tuned gain is not the parameters'".into());
        }
        if run.state.is_some_and(|n| n != run.samples_taken()) {
            return Err("the count is not the samples taken".into());
        }
        Ok(())
    }
}

type ToyAutopilot = AutopilotShell<Toy>;

fn initialized() -> ToyAutopilot {
    let mut autopilot = ToyAutopilot::with_parameters(parameters()).unwrap();
    autopilot.inputs.heading_setpoint = 0.25;
    autopilot.initialize(1.0).unwrap();
    autopilot
}

#[test]
fn initialize_previews_the_first_sample_with_what_it_worked_out() {
    let fresh = ToyAutopilot::with_parameters(parameters()).unwrap();
    assert!(!fresh.is_initialized());
    assert_eq!((fresh.calculated(), fresh.next_sample_time(), fresh.design()), (None, None, None));
    assert_eq!(fresh.parameters_in_use().gain, 2.0);
    let autopilot = initialized();
    assert!(autopilot.is_initialized());
    assert_eq!(autopilot.calculated(), Some(&4.0));
    assert_eq!(autopilot.parameters_in_use().gain, 4.0);
    // The preview: the tuned gain at the nominal speed (no speed log), no sample taken.
    assert_eq!(autopilot.outputs().rudder, 1.0);
    assert_eq!((autopilot.samples_taken(), autopilot.next_sample_time()), (0, Some(1.0)));
    assert_eq!(autopilot.controller_state(), None);
    assert_eq!(autopilot.design().map(|d| d.gain), Some(4.0));
    assert_eq!(autopilot.system_outputs(), SystemOutputs::default());
    // What the run's system reports is the autopilot's.
    let mut lost = autopilot.clone();
    let p = crate::system::SystemParameters {
        heading_monitor_limit: 0.1,
        steering_gear: crate::system::steering_gear::Gear { rate: 0.04, time_constant: 1.0 },
        rudder_limit: 0.6,
    };
    let invalid = Inputs { heading_valid: false, ..Inputs::default() };
    let system = &mut lost.run.as_mut().unwrap().system;
    system.begin(0, &invalid, &p, 0.5);
    let reported = system.end(0, &invalid, &p, 0.5, 0.0);
    assert!(reported.heading_sensor_alarm);
    assert_eq!(lost.system_outputs(), reported);
}

#[test]
fn a_step_takes_the_samples_due_and_reads_the_inputs_then() {
    let mut autopilot = ToyAutopilot::with_parameters(parameters()).unwrap();
    assert_eq!(autopilot.step(0.0, 1.0).unwrap_err(), "step before initialize");
    assert_eq!(autopilot.check_step(0.0, f64::NAN), Ok(()));
    let mut autopilot = initialized();
    assert!(autopilot.check_step(1.0, f64::NAN).is_err());
    // Samples at 1.0 and 1.5 lie in [1.0, 2.0).
    autopilot.step(1.0, 1.0).unwrap();
    assert_eq!((autopilot.samples_taken(), autopilot.controller_state()), (2, Some(&2)));
    assert_eq!(autopilot.next_sample_time(), Some(2.0));
    autopilot.inputs.heading = 0.5;
    autopilot.step(2.0, 0.5).unwrap();
    assert_eq!(autopilot.outputs().rudder, -1.0);
    // A bad input is not read by a step with no sample due, and refused (changing
    // nothing) by the next sample.
    autopilot.inputs.heading_setpoint = f64::INFINITY;
    let before = autopilot.clone();
    autopilot.step(2.4, 0.05).unwrap();
    assert_eq!(autopilot, before);
    assert!(autopilot.step(2.5, 0.4).unwrap_err().starts_with("headingSetpoint"));
    assert_eq!(autopilot, before);
}

#[test]
fn the_design_follows_the_speed_and_a_sample_sees_the_change() {
    let mut autopilot = initialized();
    autopilot.step(1.0, 0.5).unwrap();
    assert!(!autopilot.outputs().redesigned);
    autopilot.inputs.ship_speed = 10.0; // twice the nominal speed
    autopilot.step(1.5, 0.5).unwrap();
    assert!(autopilot.outputs().redesigned);
    assert_eq!(autopilot.design(), Some(&ToyDesign { gain: 2.0, ratio: 2.0, sample_period: 0.5 }));
    assert_eq!(autopilot.outputs().rudder, 0.5);
    autopilot.step(2.0, 0.5).unwrap();
    assert!(!autopilot.outputs().redesigned);
    // A tunable parameter outside the design leaves it as it is.
    autopilot.set_parameters(ToyParameters { limit: 0.5, ..parameters() }).unwrap();
    autopilot.step(2.5, 0.5).unwrap();
    assert!(!autopilot.outputs().redesigned, "the limit is not in the design");
}

#[test]
fn set_parameters_keeps_every_rule_and_changes_nothing_when_it_refuses() {
    let mut autopilot = ToyAutopilot::default();
    let bad = ToyParameters { sample_period: 0.0, ..parameters() };
    assert_eq!(autopilot.set_parameters(bad).unwrap_err(), "samplePeriod: must be > 0");
    assert_eq!(*autopilot.parameters(), ToyParameters::default());
    // The rule across parameters undoes the change.
    let over = ToyParameters { limit: 3.0, ..parameters() };
    assert_eq!(autopilot.set_parameters(over).unwrap_err(), "limit: must not exceed gain");
    assert_eq!(*autopilot.parameters(), ToyParameters::default());
    let mut negative = ToyAutopilot::with_parameters(ToyParameters { limit: -1.0, ..parameters() }).unwrap();
    assert_eq!(
        negative.set_parameters(ToyParameters { gain: 3.0, limit: -1.0, ..parameters() }).unwrap_err(),
        "gain: held while limit is negative"
    );
    // After initialize only the tunable ones change.
    let mut autopilot = initialized();
    let before = autopilot.clone();
    let error = autopilot.set_parameters(ToyParameters { gain: 3.0, ..parameters() }).unwrap_err();
    assert_eq!(error, "gain: is fixed after initialization");
    assert_eq!(autopilot, before);
    autopilot.set_parameters(ToyParameters { limit: 0.5, ..parameters() }).unwrap();
    assert_eq!(autopilot.parameters().limit, 0.5);
}

#[test]
fn a_sample_refuses_a_changed_sample_period_and_outputs_that_are_not_finite() {
    let mut autopilot = initialized();
    autopilot.parameters.sample_period = 0.25;
    assert_eq!(autopilot.step(1.0, 0.5).unwrap_err(), "samplePeriod changed after initialization");
    let mut autopilot = initialized();
    autopilot.inputs.heading = 1e308;
    autopilot.inputs.heading_setpoint = -1e308;
    assert_eq!(autopilot.step(1.0, 0.5).unwrap_err(), "sample 0: the outputs are not finite");
    assert_eq!(autopilot.samples_taken(), 0);
    let mut preview = ToyAutopilot::with_parameters(parameters()).unwrap();
    preview.inputs.heading = 1e308;
    preview.inputs.heading_setpoint = -1e308;
    assert_eq!(preview.initialize(0.0).unwrap_err(), "the initial outputs are not finite");
    assert!(!preview.is_initialized());
}

#[test]
fn a_restored_autopilot_must_be_one_the_methods_make() {
    let at = |time: f64| Restored::Initialized { start_time: 1.0, time, drift: 0.0 };
    let fresh = ToyAutopilot::with_parameters(parameters()).unwrap();
    assert_eq!(fresh.check_restored(Restored::BeforeInitialization), Ok(()));
    assert_eq!(fresh.check_restored(Restored::InError), Ok(()));
    assert!(fresh.check_restored(at(1.0)).unwrap_err().contains("not initialized, but"));
    let mut with_outputs = fresh.clone();
    with_outputs.outputs.rudder = 1.0;
    assert!(with_outputs.check_restored(Restored::BeforeInitialization).unwrap_err().contains("the outputs must be 0"));
    let mut tuned = fresh.clone();
    tuned.calculated = Some(4.0);
    assert!(tuned.check_restored(Restored::BeforeInitialization).unwrap_err().contains("is initialized, but"));
    assert_eq!(tuned.check_restored(Restored::InError).unwrap_err(), "calculated parameters without a sample clock");

    let mut run = initialized();
    run.step(1.0, 1.0).unwrap();
    assert_eq!(run.check_restored(at(2.0)), Ok(()));
    assert!(run.check_restored(Restored::BeforeInitialization).unwrap_err().contains("is initialized, but"));
    assert!(run.check_restored(at(2.5)).unwrap_err().contains("not at the communication point"));
    let mut invalid = run.clone();
    invalid.parameters.sample_period = -1.0;
    assert_eq!(invalid.check_restored(at(2.0)).unwrap_err(), "samplePeriod: must be > 0");
    let mut untuned = run.clone();
    untuned.calculated = None;
    assert_eq!(untuned.check_restored(at(2.0)).unwrap_err(), "a sample clock without calculated parameters");
    let mut law = run.clone();
    law.calculated = Some(5.0);
    assert_eq!(law.check_restored(at(2.0)).unwrap_err(), "the tuned gain is not the parameters'");
    let mut lost = run.clone();
    lost.run.as_mut().unwrap().state = None;
    assert!(lost.check_restored(at(2.0)).unwrap_err().contains("does not match the samples taken"));
}
