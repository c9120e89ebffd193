//! A small test model with its own model description, exported through the layer
//! under test, and a logger that records every line.

#![allow(dead_code)]

use fmi2_export::ffi::*;
use fmi2_host::LogRecorder;
use fmi2_export::{abi, Model, Restored};
use serde::{Deserialize, Serialize};
use std::ffi::CString;

pub const XML: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Counter" guid="@GUID@">
  <CoSimulation modelIdentifier="Counter" canHandleVariableCommunicationStepSize="true"/>
  <TypeDefinitions>
    <SimpleType name="Mode"><Enumeration><Item name="off" value="0"/><Item name="on" value="2"/></Enumeration></SimpleType>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logStatusError"/><Category name="logStatusWarning"/><Category name="logCalls"/>
  </LogCategories>
  <ModelVariables>
    <ScalarVariable name="u" valueReference="0" causality="input" variability="continuous"><Real start="1"/></ScalarVariable>
    <ScalarVariable name="y" valueReference="1" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <ScalarVariable name="gain" valueReference="2" causality="parameter" variability="tunable"><Real start="2" min="0" max="10"/></ScalarVariable>
    <ScalarVariable name="offset" valueReference="3" causality="parameter" variability="fixed"><Real start="0.5"/></ScalarVariable>
    <ScalarVariable name="doubleGain" valueReference="4" causality="calculatedParameter" variability="fixed" initial="calculated"><Real/></ScalarVariable>
    <ScalarVariable name="mode" valueReference="0" causality="parameter" variability="fixed"><Enumeration declaredType="Mode" start="2"/></ScalarVariable>
    <ScalarVariable name="steps" valueReference="1" causality="output" variability="discrete" initial="calculated"><Integer/></ScalarVariable>
    <ScalarVariable name="explode" valueReference="0" causality="input" variability="discrete"><Boolean start="false"/></ScalarVariable>
  </ModelVariables>
  <ModelStructure><Outputs><Unknown index="2"/><Unknown index="7"/></Outputs></ModelStructure>
</fmiModelDescription>"#;

/// y' = gain * u, y(0) = offset; `steps` counts doSteps and `elapsed` adds up their
/// sizes (a clock of its own, like a hull's); `explode` panics in step.
/// A rule across parameters, checked at initialization: offset <= 10 gain.
#[derive(Clone, Serialize, Deserialize, Debug, PartialEq)]
pub struct Counter {
    pub u: f64,
    pub y: f64,
    pub gain: f64,
    pub offset: f64,
    pub mode: i32,
    pub steps: i32,
    pub elapsed: f64,
    pub explode: bool,
}

impl Model for Counter {
    const MODEL_DESCRIPTION: &'static str = XML;
    fn new() -> Self {
        Counter { u: 0.0, y: 0.0, gain: 0.0, offset: 0.0, mode: 0, steps: 0, elapsed: 0.0, explode: false }
    }
    fn get_real(&self, vr: u32) -> Option<f64> {
        Some(match vr {
            0 => self.u,
            1 => self.y,
            2 => self.gain,
            3 => self.offset,
            4 => 2.0 * self.gain,
            _ => return None,
        })
    }
    fn get_integer(&self, vr: u32) -> Option<i32> {
        match vr {
            0 => Some(self.mode),
            1 => Some(self.steps),
            _ => None,
        }
    }
    fn get_boolean(&self, vr: u32) -> Option<bool> {
        (vr == 0).then_some(self.explode)
    }
    fn set_real(&mut self, vr: u32, value: f64) -> Result<(), String> {
        match vr {
            0 => self.u = value,
            2 if value == 0.0 => return Err("must be > 0".into()),
            2 => self.gain = value,
            3 => self.offset = value,
            _ => return Err("not settable".into()),
        }
        Ok(())
    }
    fn set_integer(&mut self, vr: u32, value: i32) -> Result<(), String> {
        if vr != 0 {
            return Err("not settable".into());
        }
        self.mode = value;
        Ok(())
    }
    fn set_boolean(&mut self, vr: u32, value: bool) -> Result<(), String> {
        if vr != 0 {
            return Err("not settable".into());
        }
        self.explode = value;
        Ok(())
    }
    fn initialize(&mut self, _start_time: f64) -> Result<(), String> {
        if self.offset > 10.0 * self.gain {
            return Err(format!("offset {} must not exceed 10 gain = {}", self.offset, 10.0 * self.gain));
        }
        self.y = self.offset;
        Ok(())
    }
    fn check_restored(&self, restored: Restored) -> Result<(), String> {
        assert!(self.offset != 1234.5, "a model whose own computation panics on absurd content");
        if self.gain == 0.0 {
            return Err("gain must be > 0".into());
        }
        if self.steps < 0 || (restored == Restored::BeforeInitialization && self.steps != 0) {
            return Err(format!("steps {} cannot be reached {restored:?}", self.steps));
        }
        // Its own clock at the communication point less the master's drift (to the
        // rounding of its sum and of the point).
        if let Restored::Initialized { start_time, time, drift } = restored {
            let stepped = (time - start_time) - drift;
            let rounding = 1e-6 + 4.0 * f64::EPSILON * time.abs().max(start_time.abs());
            if !((self.elapsed - stepped).abs() <= rounding) {
                return Err(format!("elapsed {} s is not {stepped} s", self.elapsed));
            }
        }
        Ok(())
    }
    fn initialization_warnings(&self) -> Vec<String> {
        if self.u > 100.0 {
            vec![format!("u = {} is more than 100", self.u)]
        } else {
            Vec::new()
        }
    }
    /// doubleGain is computed from gain whenever it is read; y only at initialization.
    fn holds_initial_value(&self, access: fmi2_description::BaseType, vr: u32) -> bool {
        access == fmi2_description::BaseType::Real && vr == 4
    }
    fn step(&mut self, _time: f64, step_size: f64) -> Result<(), String> {
        if self.explode {
            panic!("explode was set");
        }
        self.y += self.gain * self.u * step_size;
        self.steps += 1;
        self.elapsed += step_size;
        if self.u > 1e300 {
            return Err("u too large".into());
        }
        Ok(())
    }
}

/// Everything the logger received, per test, as (instance, status, category, message).
#[derive(Default)]
pub struct Log(LogRecorder);

impl Log {
    pub fn lines(&self) -> Vec<(String, i32, String, String)> {
        self.0.lines().into_iter().map(|l| (l.instance, l.status as i32, l.category, l.message)).collect()
    }
    pub fn clear(&self) {
        self.0.take();
    }
    pub fn errors(&self) -> Vec<String> {
        self.lines().into_iter().filter(|l| l.1 == 3).map(|l| l.3).collect()
    }
}

pub fn callbacks(log: &Log) -> fmi2CallbackFunctions {
    log.0.callbacks()
}

pub fn guid() -> CString {
    CString::new(fmi2_description::guid_of_template(XML)).unwrap()
}

pub fn instantiate(functions: &fmi2CallbackFunctions) -> fmi2Component {
    let name = CString::new("counter").unwrap();
    unsafe {
        abi::instantiate::<Counter>(name.as_ptr(), fmi2CoSimulation, guid().as_ptr(), std::ptr::null(), functions, 0, 0)
    }
}

pub fn ok(status: fmi2Status) {
    assert_eq!(status, fmi2Status::fmi2OK);
}

pub fn get_real(c: fmi2Component, vr: u32) -> f64 {
    let mut value = f64::NAN;
    ok(unsafe { abi::get_real::<Counter>(c, &vr, 1, &mut value) });
    value
}

pub fn set_real(c: fmi2Component, vr: u32, value: f64) -> fmi2Status {
    unsafe { abi::set_real::<Counter>(c, &vr, 1, &value) }
}

/// Instantiated, set up from `start_time` with no stop time, the Reals `reals` (value
/// reference, value) set in initialization mode, initialized.
pub fn initialized_at(functions: &fmi2CallbackFunctions, start_time: f64, reals: &[(u32, f64)]) -> fmi2Component {
    let c = instantiate(functions);
    assert!(!c.is_null());
    unsafe {
        ok(abi::setup_experiment::<Counter>(c, 0, 0.0, start_time, 0, 0.0));
        ok(abi::enter_initialization_mode::<Counter>(c));
        for &(vr, value) in reals {
            ok(set_real(c, vr, value));
        }
        ok(abi::exit_initialization_mode::<Counter>(c));
    }
    c
}

/// Instantiated, initialized with defaults, in step-complete.
pub fn ready(functions: &fmi2CallbackFunctions) -> fmi2Component {
    let c = instantiate(functions);
    assert!(!c.is_null());
    unsafe {
        ok(abi::setup_experiment::<Counter>(c, 0, 0.0, 0.0, 1, 10.0));
        ok(abi::enter_initialization_mode::<Counter>(c));
        ok(abi::exit_initialization_mode::<Counter>(c));
    }
    c
}

/// Saves the FMU state of `c`, serializes it, deserializes and sets it again (all must
/// succeed), frees both states and returns the serialized bytes.
pub fn saved_and_restored(c: fmi2Component) -> Vec<u8> {
    unsafe {
        let mut state: fmi2FMUstate = std::ptr::null_mut();
        ok(abi::get_fmu_state::<Counter>(c, &mut state));
        let bytes = serialize(c, state);
        let mut copy: fmi2FMUstate = std::ptr::null_mut();
        ok(abi::de_serialize_fmu_state::<Counter>(c, bytes.as_ptr() as *const fmi2Byte, bytes.len(), &mut copy));
        ok(abi::set_fmu_state::<Counter>(c, copy));
        for mut s in [state, copy] {
            ok(abi::free_fmu_state::<Counter>(c, &mut s));
        }
        bytes
    }
}

/// The serialized form of FMU state `state` of `c`.
pub fn serialize(c: fmi2Component, state: fmi2FMUstate) -> Vec<u8> {
    serialize_of::<Counter>(c, state)
}

/// The same for an instance of any model `M`.
pub fn serialize_of<M: Model>(c: fmi2Component, state: fmi2FMUstate) -> Vec<u8> {
    let mut size = 0;
    ok(unsafe { abi::serialized_fmu_state_size::<M>(c, state, &mut size) });
    let mut bytes = vec![0 as fmi2Byte; size];
    ok(unsafe { abi::serialize_fmu_state::<M>(c, state, bytes.as_mut_ptr(), size) });
    bytes.into_iter().map(|b| b as u8).collect()
}

/// A serialized state with its JSON payload edited by `edit` and the checksum
/// recomputed, as anyone can.
pub fn resealed(bytes: &[u8], edit: impl FnOnce(&mut serde_json::Value)) -> Vec<u8> {
    let payload = fmi2_export::serialized_payload(bytes).unwrap();
    let mut json: serde_json::Value = serde_json::from_slice(payload).unwrap();
    edit(&mut json);
    fmi2_export::with_serialized_payload(bytes, &serde_json::to_vec(&json).unwrap()).unwrap()
}
