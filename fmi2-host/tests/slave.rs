//! The host driving a small model exported by fmi2-export and linked into this test
//! (`linked_fmi2_api!`): every method of `Slave` against what the model must answer,
//! computed here, and the refusals passed on as they came.

use fmi2_host::ffi::fmi2Status::{fmi2Error, fmi2OK};
use fmi2_host::{linked_fmi2_api, Fmi2Api, Slave, SYMBOLS};
use fmi2_description::ModelDescription;
use serde::{Deserialize, Serialize};
use std::sync::Arc;

/// y' = gain * u from y(0) = 0 (each step adds gain * u * h); `steps` counts the
/// steps; `hold` (Boolean) keeps y as it is.
#[derive(Clone, Serialize, Deserialize)]
struct Integrator {
    u: f64,
    y: f64,
    gain: f64,
    steps: i32,
    hold: bool,
}

impl fmi2_export::Model for Integrator {
    const MODEL_DESCRIPTION: &'static str = r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Integrator" guid="@GUID@">
  <CoSimulation modelIdentifier="Integrator" canHandleVariableCommunicationStepSize="true"/>
  <LogCategories>
    <Category name="logStatusError"/><Category name="logStatusWarning"/><Category name="logCalls"/>
  </LogCategories>
  <ModelVariables>
    <ScalarVariable name="u" valueReference="0" causality="input" variability="continuous"><Real start="1.5"/></ScalarVariable>
    <ScalarVariable name="y" valueReference="1" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <ScalarVariable name="gain" valueReference="2" causality="parameter" variability="tunable"><Real start="2" min="0" max="10"/></ScalarVariable>
    <ScalarVariable name="steps" valueReference="0" causality="output" variability="discrete" initial="calculated"><Integer/></ScalarVariable>
    <ScalarVariable name="hold" valueReference="0" causality="input" variability="discrete"><Boolean start="false"/></ScalarVariable>
  </ModelVariables>
  <ModelStructure><Outputs><Unknown index="2"/><Unknown index="4"/></Outputs></ModelStructure>
</fmiModelDescription>"#;
    fn new() -> Self {
        Integrator { u: 0.0, y: 0.0, gain: 0.0, steps: 0, hold: false }
    }
    fn get_real(&self, vr: u32) -> Option<f64> {
        [self.u, self.y, self.gain].get(vr as usize).copied()
    }
    fn get_integer(&self, vr: u32) -> Option<i32> {
        (vr == 0).then_some(self.steps)
    }
    fn get_boolean(&self, vr: u32) -> Option<bool> {
        (vr == 0).then_some(self.hold)
    }
    fn set_real(&mut self, vr: u32, value: f64) -> Result<(), String> {
        match vr {
            0 => self.u = value,
            2 => self.gain = value,
            _ => return Err("not settable".into()),
        }
        Ok(())
    }
    fn set_boolean(&mut self, _vr: u32, value: bool) -> Result<(), String> {
        self.hold = value;
        Ok(())
    }
    fn initialize(&mut self, _start_time: f64) -> Result<(), String> {
        Ok(())
    }
    fn check_restored(&self, _restored: fmi2_export::Restored) -> Result<(), String> {
        Ok(())
    }
    fn step(&mut self, _time: f64, step_size: f64) -> Result<(), String> {
        if !self.hold {
            self.y += self.gain * self.u * step_size;
        }
        self.steps += 1;
        Ok(())
    }
}

fmi2_export::export_fmi2!(Integrator);

fn integrator() -> (Fmi2Api, Arc<ModelDescription>) {
    let description = fmi2_export::description_of::<Integrator>().expect("the model description");
    (linked_fmi2_api!(fmi2_functions), Arc::new(description))
}

fn new_slave() -> Slave {
    let (api, description) = integrator();
    Slave::new(&api, &description, "integrator")
}

#[test]
fn the_table_answers_version_and_types_platform_and_the_symbols_are_the_34_functions() {
    let (api, _) = integrator();
    assert_eq!(api.version(), "2.0");
    assert_eq!(api.types_platform(), "default");
    assert_eq!(SYMBOLS.len(), 34);
    let mut names = SYMBOLS.to_vec();
    names.sort_unstable();
    names.dedup();
    assert_eq!(names.len(), 34, "no name twice");
    for name in ["fmi2GetTypesPlatform", "fmi2Instantiate", "fmi2DoStep", "fmi2DeSerializeFMUstate", "fmi2GetStringStatus"] {
        assert!(SYMBOLS.contains(&name), "{name}");
    }
}

#[test]
fn a_slave_is_set_up_initialized_stepped_and_terminated() {
    let mut s = new_slave();
    assert_eq!(s.setup_experiment(0.0, Some(10.0)), fmi2OK);
    assert_eq!(s.enter_initialization_mode(), fmi2OK);
    // The start values, by value reference and by name.
    assert_eq!(s.get_real(0), Ok(1.5));
    assert_eq!(s.get_real(2), Ok(2.0));
    assert_eq!(s.get_boolean(0), Ok(0));
    assert_eq!(s.get("u"), 1.5);
    assert_eq!(s.set("gain", 4.0), fmi2OK);
    assert_eq!(s.set_real(0, 0.25), fmi2OK);
    assert_eq!(s.exit_initialization_mode(), fmi2OK);
    for _ in 0..10 {
        assert_eq!(s.step(0.125), fmi2OK);
    }
    assert_eq!(s.time, 1.25);
    // 10 steps of 4 * 0.25 * 0.125 (exact in binary).
    assert_eq!(s.get_real(1), Ok(1.25));
    assert_eq!(s.get("y"), 1.25);
    assert_eq!(s.get_integer(0), Ok(10));
    assert_eq!(s.get("steps"), 10.0);
    assert_eq!(s.set("hold", 1.0), fmi2OK);
    assert_eq!(s.get_boolean(0), Ok(1));
    assert_eq!(s.get("hold"), 1.0);
    assert_eq!(s.step(0.125), fmi2OK);
    assert_eq!(s.get("y"), 1.25, "held");
    assert_eq!(s.set_boolean(0, false), fmi2OK);
    assert_eq!(s.get("hold"), 0.0);
    assert_eq!(s.terminate(), fmi2OK);
    assert_eq!(s.terminate(), fmi2Error, "terminated already");
    let lines = s.free();
    assert_eq!(lines.len(), 1, "logging off: only the refused second terminate: {lines:?}");
    assert!(lines[0].message.starts_with("fmi2Terminate"), "{lines:?}");
}

#[test]
fn refusals_come_back_as_the_status_and_reads_as_nan() {
    let mut s = new_slave();
    // Nothing can be read before initialization mode.
    assert_eq!(s.get_real(1), Err(fmi2Error));
    assert_eq!(s.get_integer(0), Err(fmi2Error));
    assert_eq!(s.get_boolean(0), Err(fmi2Error));
    assert!(s.get("y").is_nan() && s.get("steps").is_nan() && s.get("hold").is_nan());
    assert_eq!(s.step(0.1), fmi2Error);
    assert_eq!(s.time, 0.0, "a refused step keeps the time");
    assert_eq!(s.setup_experiment(f64::NAN, None), fmi2Error);
    assert_eq!(s.time, 0.0, "a refused setup keeps the time");
    assert_eq!(s.setup_experiment(5.0, None), fmi2OK);
    assert_eq!(s.time, 5.0, "the start time is the first communication point");
    assert_eq!(s.enter_initialization_mode(), fmi2OK);
    assert_eq!(s.set("gain", 11.0), fmi2Error, "above max");
    assert_eq!(s.set_real(1, 0.0), fmi2Error, "an output");
    assert_eq!(s.set_integer(0, 1), fmi2Error, "an output");
    assert_eq!(s.exit_initialization_mode(), fmi2OK);
    assert_eq!(s.step(0.5), fmi2OK, "from t = 5");
    assert_eq!(s.time, 5.5);
    assert_eq!(s.step(-1.0), fmi2Error);
    assert_eq!(s.time, 5.5);
    let lines = s.free();
    assert_eq!(lines.len(), 12, "one error line per refusal: {lines:?}");
    assert!(lines.iter().all(|l| l.status == fmi2Error && l.instance == "integrator"), "{lines:?}");
}

#[test]
fn initialize_sets_the_parameters_by_name_and_starts_at_zero() {
    let mut s = new_slave();
    s.initialize(Some(1.0), &[("gain", 8.0), ("u", 0.5), ("hold", 0.0)]);
    assert_eq!(s.time, 0.0);
    assert_eq!((s.get("gain"), s.get("u")), (8.0, 0.5));
    assert_eq!(s.step(0.25), fmi2OK);
    assert_eq!(s.get("y"), 1.0);
    assert_eq!(s.step(1.0), fmi2Error, "past the stop time given to setup");
}

#[test]
#[should_panic(expected = "gain")]
fn initialize_panics_with_the_log_when_a_parameter_is_refused() {
    new_slave().initialize(None, &[("gain", 20.0)]);
}

#[test]
fn a_restored_state_is_the_state_serialized() {
    let mut s = new_slave();
    s.initialize(None, &[]);
    s.step(0.5);
    let at_half = s.serialize().expect("serialize");
    s.step(0.5);
    assert_eq!(s.get("y"), 3.0);
    assert_eq!(s.restore(&at_half), Ok(()));
    assert_eq!((s.get("y"), s.get("steps")), (1.5, 1.0));
    assert_eq!(s.serialize(), Ok(at_half));
    assert_eq!(s.restore(&[0x5a; 16]), Err(fmi2Error));
    assert_eq!(s.get("y"), 1.5, "a refused state changes nothing");
}

#[test]
fn logging_on_logs_every_call_and_free_returns_its_own_line_too() {
    let (api, description) = integrator();
    let mut quiet = Slave::try_new(&api, &description, "quiet", false).expect("instance");
    assert_eq!(quiet.setup_experiment(0.0, None), fmi2OK);
    assert!(quiet.free().is_empty());
    let mut s = Slave::try_new(&api, &description, "loud", true).expect("instance");
    assert_eq!(s.setup_experiment(0.0, None), fmi2OK);
    let lines = s.free();
    assert!(lines.iter().any(|l| l.message.contains("fmi2SetupExperiment")), "{lines:?}");
    assert!(lines.last().is_some_and(|l| l.message.contains("fmi2FreeInstance")), "{lines:?}");
    assert!(lines.iter().all(|l| l.instance == "loud"));
}

#[test]
fn an_instance_the_fmu_refuses_is_an_error_with_what_it_logged() {
    let (api, description) = integrator();
    let mut wrong = (*description).clone();
    wrong.guid = "{00000000-0000-0000-0000-000000000000}".into();
    let error = Slave::try_new(&api, &Arc::new(wrong), "wrong", false).err().expect("refused");
    assert!(error.starts_with("fmi2Instantiate returned NULL: ["), "{error}");
    assert!(error.to_lowercase().contains("guid"), "{error}");
    let error = Slave::try_new(&api, &description, "a\0b", false).err().expect("refused");
    assert!(error.contains("NUL"), "{error}");
}

#[test]
fn variables_are_found_by_name_with_their_access_type() {
    let s = new_slave();
    assert_eq!(s.vr("gain"), (2, fmi2_description::BaseType::Real));
    assert_eq!(s.vr("steps"), (0, fmi2_description::BaseType::Integer));
    assert_eq!(s.vr("hold"), (0, fmi2_description::BaseType::Boolean));
}

#[test]
#[should_panic(expected = "Integrator has no variable 'nothing'")]
fn an_unknown_name_panics_naming_it() {
    new_slave().vr("nothing");
}

#[test]
fn check_and_expect_ok_pass_only_fmi2ok() {
    use fmi2_host::{check, expect_ok};
    assert_eq!(check(fmi2OK), Ok(()));
    assert_eq!(check(fmi2Error), Err(fmi2Error));
    assert_eq!(expect_ok(fmi2OK, "fmi2DoStep"), Ok(()));
    assert_eq!(expect_ok(fmi2Error, "fmi2DoStep").unwrap_err(), "fmi2DoStep returned fmi2Error");
}

/// Dropping a slave frees its instance: with logging on, fmi2FreeInstance logs into the
/// recorder the instance was given, taken out of the slave before the drop.
#[test]
fn dropping_a_slave_frees_its_instance() {
    let (api, description) = integrator();
    let mut s = Slave::try_new(&api, &description, "dropped", true).expect("instance");
    let log = std::mem::take(&mut s.log);
    drop(s);
    let lines = log.take();
    assert_eq!(lines.len(), 1, "{lines:?}");
    assert!(lines[0].message.contains("fmi2FreeInstance"), "{lines:?}");
}
