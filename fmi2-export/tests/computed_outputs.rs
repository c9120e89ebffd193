//! A model whose output is computed from its parameter when read, and can overflow:
//! the layer refuses an initialization that would give a non-finite value, naming the
//! variable, and leaves the instance in initialization mode, so that the host can mend
//! the parameter and try again; and it refuses a restored FMU state whose output would
//! not be finite.

mod common;

use common::{callbacks, ok, resealed, serialize_of, Log};
use fmi2_export::ffi::*;
use fmi2_export::{abi, Model, Restored};
use serde::{Deserialize, Serialize};
use std::ffi::CString;

/// y = 2 x, computed whenever it is read; x has no bounds.
#[derive(Clone, Serialize, Deserialize)]
struct Doubler {
    x: f64,
}

impl Model for Doubler {
    const MODEL_DESCRIPTION: &'static str = r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Doubler" guid="@GUID@">
  <CoSimulation modelIdentifier="Doubler"/>
  <LogCategories><Category name="logStatusError"/><Category name="logStatusWarning"/><Category name="logCalls"/></LogCategories>
  <ModelVariables>
    <ScalarVariable name="x" valueReference="0" causality="parameter" variability="fixed"><Real start="1"/></ScalarVariable>
    <ScalarVariable name="y" valueReference="1" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
  </ModelVariables>
  <ModelStructure><Outputs><Unknown index="2"/></Outputs></ModelStructure>
</fmiModelDescription>"#;
    fn new() -> Self {
        Doubler { x: 0.0 }
    }
    fn get_real(&self, vr: u32) -> Option<f64> {
        [self.x, 2.0 * self.x].get(vr as usize).copied()
    }
    fn set_real(&mut self, vr: u32, value: f64) -> Result<(), String> {
        if vr != 0 {
            return Err(fmi2_export::model::not_settable(vr, vr == 1));
        }
        self.x = value;
        Ok(())
    }
    fn initialize(&mut self, _start_time: f64) -> Result<(), String> {
        Ok(())
    }
    fn check_restored(&self, _restored: Restored) -> Result<(), String> {
        Ok(())
    }
    fn step(&mut self, _time: f64, _step_size: f64) -> Result<(), String> {
        Ok(())
    }
}

/// An instance in initialization mode (start time 0, no stop time).
fn in_initialization_mode(f: &fmi2CallbackFunctions) -> fmi2Component {
    let name = CString::new("doubler").unwrap();
    let guid = CString::new(fmi2_description::guid_of_template(Doubler::MODEL_DESCRIPTION)).unwrap();
    unsafe {
        let c = abi::instantiate::<Doubler>(name.as_ptr(), fmi2CoSimulation, guid.as_ptr(), std::ptr::null(), f, 0, 0);
        assert!(!c.is_null());
        ok(abi::setup_experiment::<Doubler>(c, 0, 0.0, 0.0, 0, 0.0));
        ok(abi::enter_initialization_mode::<Doubler>(c));
        c
    }
}

#[test]
fn an_initialization_that_would_overflow_is_refused_naming_the_variable() {
    let log = Log::default();
    let f = callbacks(&log);
    unsafe {
        let c = in_initialization_mode(&f);
        let (x, huge) = (0u32, 1e308);
        ok(abi::set_real::<Doubler>(c, &x, 1, &huge));
        assert_eq!(abi::exit_initialization_mode::<Doubler>(c), fmi2Status::fmi2Error);
        let errors = log.errors();
        assert_eq!(errors.len(), 1, "{errors:?}");
        assert!(errors[0].contains("cannot initialize: 'y' would not be finite"), "{}", errors[0]);
        assert_eq!(abi::component::<Doubler>(c).unwrap().instance.state(), fmi2_export::State::InitializationMode);
        // Mended, it initializes.
        let mended = 3.0;
        ok(abi::set_real::<Doubler>(c, &x, 1, &mended));
        ok(abi::exit_initialization_mode::<Doubler>(c));
        let (y, mut value) = (1u32, f64::NAN);
        ok(abi::get_real::<Doubler>(c, &y, 1, &mut value));
        assert_eq!(value, 6.0);
        abi::free_instance::<Doubler>(c);
    }
}

/// A serialized state whose parameter is edited to 1e308 (as anyone can, with the
/// checksum recomputed) keeps the parameter's rules (no bounds) but would give
/// y = inf: refused, naming y; the same state with x = 4 is accepted.
#[test]
fn a_restored_state_whose_output_would_not_be_finite_is_refused() {
    let log = Log::default();
    let f = callbacks(&log);
    unsafe {
        let c = in_initialization_mode(&f);
        ok(abi::exit_initialization_mode::<Doubler>(c));
        let mut state: fmi2FMUstate = std::ptr::null_mut();
        ok(abi::get_fmu_state::<Doubler>(c, &mut state));
        let bytes = serialize_of::<Doubler>(c, state);
        for (x, accepted) in [(1e308, false), (4.0, true)] {
            let edited = resealed(&bytes, |json| json["model"]["x"] = serde_json::json!(x));
            let mut restored: fmi2FMUstate = std::ptr::null_mut();
            let status = abi::de_serialize_fmu_state::<Doubler>(c, edited.as_ptr() as *const fmi2Byte, edited.len(), &mut restored);
            assert_eq!(status == fmi2Status::fmi2OK, accepted, "x = {x}: {:?}", log.errors());
            if accepted {
                ok(abi::free_fmu_state::<Doubler>(c, &mut restored));
            }
        }
        let errors = log.errors();
        assert_eq!(errors.len(), 1, "{errors:?}");
        assert!(errors[0].contains("'y' is not finite (inf)"), "{}", errors[0]);
        ok(abi::free_fmu_state::<Doubler>(c, &mut state));
        abi::free_instance::<Doubler>(c);
    }
}
