//! A minimal FMI 2.0 importer on top of [`Fmi2Api`]: one instance, its variables by
//! name, and every line it logs.

use crate::api::Fmi2Api;
use fmi2_description::{BaseType, ModelDescription};
use fmi2_export::ffi::*;
use std::ffi::CString;
use std::sync::Arc;

/// One logged line, and everything an instance logged (the component environment
/// points at the log): the export layer's host helpers.
pub use fmi2_export::host::{LogRecorder as Log, LoggedLine as Line};

/// Callbacks whose logger appends to `log` (which must outlive every instance using them).
pub fn callbacks(log: &Log) -> fmi2CallbackFunctions {
    log.callbacks()
}

/// One instance of an FMU. Freed on drop.
pub struct Slave {
    pub api: Fmi2Api,
    pub description: Arc<ModelDescription>,
    pub c: fmi2Component,
    pub log: Box<Log>,
    /// The communication point of the next step.
    pub time: f64,
}

// An FMI instance may move between threads as long as one thread at a time uses it.
unsafe impl Send for Slave {}

impl Slave {
    pub fn new(api: &Fmi2Api, description: &Arc<ModelDescription>, name: &str) -> Slave {
        Slave::try_new(api, description, name, false).expect("fmi2Instantiate")
    }

    pub fn try_new(api: &Fmi2Api, description: &Arc<ModelDescription>, name: &str, logging_on: bool) -> Result<Slave, String> {
        let log = Box::<Log>::default();
        let functions = callbacks(&log);
        let name = CString::new(name).unwrap();
        let guid = CString::new(description.guid.clone()).unwrap();
        let c = unsafe {
            (api.fmi2Instantiate)(name.as_ptr(), fmi2CoSimulation, guid.as_ptr(), std::ptr::null(), &functions, 0, logging_on as fmi2Boolean)
        };
        if c.is_null() {
            return Err(format!("fmi2Instantiate returned NULL: {:?}", log.lines()));
        }
        Ok(Slave { api: api.clone(), description: description.clone(), c, log, time: 0.0 })
    }

    /// The value reference and access type of a variable.
    pub fn vr(&self, name: &str) -> (u32, BaseType) {
        let v = self
            .description
            .by_name(name)
            .unwrap_or_else(|| panic!("{} has no variable '{name}'", self.description.model_identifier));
        (v.value_reference, v.access_type())
    }

    /// Sets a Real, Integer/Enumeration or Boolean variable from an f64.
    pub fn set(&mut self, name: &str, value: f64) -> fmi2Status {
        let (vr, kind) = self.vr(name);
        unsafe {
            match kind {
                BaseType::Real => (self.api.fmi2SetReal)(self.c, &vr, 1, &value),
                BaseType::Integer => (self.api.fmi2SetInteger)(self.c, &vr, 1, &(value as i32)),
                BaseType::Boolean => (self.api.fmi2SetBoolean)(self.c, &vr, 1, &((value != 0.0) as i32)),
                other => panic!("cannot set a {other:?}"),
            }
        }
    }

    /// A Real, Integer/Enumeration or Boolean variable as f64; NaN if refused.
    pub fn get(&self, name: &str) -> f64 {
        let (vr, kind) = self.vr(name);
        unsafe {
            match kind {
                BaseType::Real => {
                    let mut x = f64::NAN;
                    let s = (self.api.fmi2GetReal)(self.c, &vr, 1, &mut x);
                    if s == fmi2Status::fmi2OK { x } else { f64::NAN }
                }
                BaseType::Integer | BaseType::Boolean => {
                    let mut i = 0;
                    let get = if kind == BaseType::Integer { self.api.fmi2GetInteger } else { self.api.fmi2GetBoolean };
                    if get(self.c, &vr, 1, &mut i) == fmi2Status::fmi2OK { f64::from(i) } else { f64::NAN }
                }
                other => panic!("cannot get a {other:?}"),
            }
        }
    }

    /// Setup, initialization mode with `parameters` set, exit; panics on any error.
    pub fn initialize(&mut self, stop_time: Option<f64>, parameters: &[(&str, f64)]) -> &mut Self {
        unsafe {
            ok((self.api.fmi2SetupExperiment)(self.c, 0, 0.0, 0.0, stop_time.is_some() as i32, stop_time.unwrap_or(0.0)), "setup", &self.log);
            ok((self.api.fmi2EnterInitializationMode)(self.c), "enter", &self.log);
            for (name, value) in parameters {
                ok(self.set(name, *value), name, &self.log);
            }
            ok((self.api.fmi2ExitInitializationMode)(self.c), "exit", &self.log);
        }
        self.time = 0.0;
        self
    }

    /// fmi2DoStep from the current time; the time advances on success.
    pub fn step(&mut self, h: f64) -> fmi2Status {
        let status = unsafe { (self.api.fmi2DoStep)(self.c, self.time, h, 1) };
        if status == fmi2Status::fmi2OK {
            self.time += h;
        }
        status
    }

    /// The serialized FMU state of the instance as it is now.
    pub fn serialize(&self) -> Result<Vec<u8>, fmi2Status> {
        unsafe {
            let mut state: fmi2FMUstate = std::ptr::null_mut();
            check((self.api.fmi2GetFMUstate)(self.c, &mut state))?;
            let mut size = 0usize;
            let result = check((self.api.fmi2SerializedFMUstateSize)(self.c, state, &mut size)).and_then(|_| {
                let mut bytes = vec![0u8; size];
                check((self.api.fmi2SerializeFMUstate)(self.c, state, bytes.as_mut_ptr() as *mut fmi2Byte, size))?;
                Ok(bytes)
            });
            check((self.api.fmi2FreeFMUstate)(self.c, &mut state))?;
            result
        }
    }

    /// Restores a serialized FMU state.
    pub fn restore(&mut self, bytes: &[u8]) -> Result<(), fmi2Status> {
        unsafe {
            let mut state: fmi2FMUstate = std::ptr::null_mut();
            check((self.api.fmi2DeSerializeFMUstate)(self.c, bytes.as_ptr() as *const fmi2Byte, bytes.len(), &mut state))?;
            let result = check((self.api.fmi2SetFMUstate)(self.c, state));
            check((self.api.fmi2FreeFMUstate)(self.c, &mut state))?;
            result
        }
    }
}

impl Drop for Slave {
    fn drop(&mut self) {
        unsafe { (self.api.fmi2FreeInstance)(self.c) };
    }
}

fn check(status: fmi2Status) -> Result<(), fmi2Status> {
    if status == fmi2Status::fmi2OK {
        Ok(())
    } else {
        Err(status)
    }
}

/// Panics with the log unless `status` is fmi2OK.
pub fn ok(status: fmi2Status, what: &str, log: &Log) {
    assert_eq!(status, fmi2Status::fmi2OK, "{what}: {:?}", log.lines());
}
