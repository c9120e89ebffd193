//! fmi2ExitInitializationMode with a model whose initialization can overflow: the
//! layer refuses an initialization that would give a non-finite value, names the
//! variable, and leaves the instance in initialization mode, so that the host can mend
//! the parameter and try again.

mod common;

use common::{callbacks, ok, Log};
use fmi2_export::ffi::*;
use fmi2_export::{abi, Model, Restored};
use serde::{Deserialize, Serialize};
use std::ffi::CString;

/// y = 2 x, computed at initialization; x has no bounds.
#[derive(Clone, Serialize, Deserialize)]
struct Doubler {
    x: f64,
    y: f64,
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
        Doubler { x: 0.0, y: 0.0 }
    }
    fn get_real(&self, vr: u32) -> Option<f64> {
        [self.x, self.y].get(vr as usize).copied()
    }
    fn set_real(&mut self, vr: u32, value: f64) -> Result<(), String> {
        if vr != 0 {
            return Err(fmi2_export::model::not_settable(vr, vr == 1));
        }
        self.x = value;
        Ok(())
    }
    fn initialize(&mut self, _start_time: f64) -> Result<(), String> {
        self.y = 2.0 * self.x;
        Ok(())
    }
    fn check_restored(&self, _restored: Restored) -> Result<(), String> {
        Ok(())
    }
    fn step(&mut self, _time: f64, _step_size: f64) -> Result<(), String> {
        Ok(())
    }
}

#[test]
fn an_initialization_that_would_overflow_is_refused_naming_the_variable() {
    let log = Log::default();
    let f = callbacks(&log);
    let name = CString::new("doubler").unwrap();
    let guid = CString::new(fmi2_description::guid_of_template(Doubler::MODEL_DESCRIPTION)).unwrap();
    unsafe {
        let c = abi::instantiate::<Doubler>(name.as_ptr(), fmi2CoSimulation, guid.as_ptr(), std::ptr::null(), &f, 0, 0);
        assert!(!c.is_null());
        ok(abi::setup_experiment::<Doubler>(c, 0, 0.0, 0.0, 0, 0.0));
        ok(abi::enter_initialization_mode::<Doubler>(c));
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
