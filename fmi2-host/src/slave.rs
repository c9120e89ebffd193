//! One instance of an FMU on top of [`Fmi2Api`]: the calls every host here makes
//! (instantiate, setup, initialization mode, get and set, doStep, terminate, FMU state,
//! free) as methods, its variables by name, and every line it logs. The raw table and
//! component stay public, for the tests that make calls the wrapper has no method for
//! (NULL arrays, bad states).

use crate::api::Fmi2Api;
use crate::log::{LogRecorder, LoggedLine};
use fmi2_description::{BaseType, ModelDescription};
use fmi2_sys::*;
use std::ffi::CString;
use std::sync::Arc;

/// One instance of an FMU. Freed on drop, or by [`Slave::free`].
pub struct Slave {
    pub api: Fmi2Api,
    pub description: Arc<ModelDescription>,
    pub c: fmi2Component,
    /// Boxed so that its address, the component environment the FMU logs to, stays put.
    pub log: Box<LogRecorder>,
    /// The communication point of the next step.
    pub time: f64,
}

// An FMI instance may move between threads as long as one thread at a time uses it.
unsafe impl Send for Slave {}

/// `Ok` for fmi2OK, the status otherwise.
pub fn check(status: fmi2Status) -> Result<(), fmi2Status> {
    if status == fmi2Status::fmi2OK {
        Ok(())
    } else {
        Err(status)
    }
}

/// `Ok` for fmi2OK, otherwise an error saying what returned which status.
pub fn expect_ok(status: fmi2Status, what: &str) -> Result<(), String> {
    check(status).map_err(|status| format!("{what} returned {status:?}"))
}

/// Panics with the log unless `status` is fmi2OK.
fn ok(status: fmi2Status, what: &str, log: &LogRecorder) {
    assert_eq!(status, fmi2Status::fmi2OK, "{what}: {:?}", log.lines());
}

impl Slave {
    /// A Co-Simulation instance with logging off; panics if the FMU refuses.
    pub fn new(api: &Fmi2Api, description: &Arc<ModelDescription>, name: &str) -> Slave {
        Slave::try_new(api, description, name, false).expect("fmi2Instantiate")
    }

    /// A Co-Simulation instance with the description's GUID, no resource location, not
    /// visible; the error holds what the FMU logged when it returned NULL.
    pub fn try_new(api: &Fmi2Api, description: &Arc<ModelDescription>, name: &str, logging_on: bool) -> Result<Slave, String> {
        let log = Box::<LogRecorder>::default();
        let functions = log.callbacks();
        let name = CString::new(name).map_err(|_| "an instance name with a NUL byte".to_string())?;
        let guid = CString::new(description.guid.clone()).map_err(|_| "a GUID with a NUL byte".to_string())?;
        // SAFETY: valid C strings and callbacks; the log outlives the instance (dropped after it).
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

    // The calls below pass the live component and pointers to one value each, so they
    // are safe to call; what the FMU answers is the returned status.

    /// No tolerance; the start time becomes the first communication point (`time`)
    /// when the FMU accepts it.
    pub fn setup_experiment(&mut self, start_time: f64, stop_time: Option<f64>) -> fmi2Status {
        let (defined, stop) = (stop_time.is_some() as fmi2Boolean, stop_time.unwrap_or(0.0));
        let status = unsafe { (self.api.fmi2SetupExperiment)(self.c, 0, 0.0, start_time, defined, stop) };
        if status == fmi2Status::fmi2OK {
            self.time = start_time;
        }
        status
    }

    pub fn enter_initialization_mode(&mut self) -> fmi2Status {
        unsafe { (self.api.fmi2EnterInitializationMode)(self.c) }
    }

    pub fn exit_initialization_mode(&mut self) -> fmi2Status {
        unsafe { (self.api.fmi2ExitInitializationMode)(self.c) }
    }

    pub fn terminate(&mut self) -> fmi2Status {
        unsafe { (self.api.fmi2Terminate)(self.c) }
    }

    /// The value, or the status of the refusal (a refused read has no value to trust).
    pub fn get_real(&self, vr: u32) -> Result<f64, fmi2Status> {
        let mut x = f64::NAN;
        check(unsafe { (self.api.fmi2GetReal)(self.c, &vr, 1, &mut x) }).map(|()| x)
    }

    pub fn get_integer(&self, vr: u32) -> Result<i32, fmi2Status> {
        let mut i = 0;
        check(unsafe { (self.api.fmi2GetInteger)(self.c, &vr, 1, &mut i) }).map(|()| i)
    }

    /// The fmi2Boolean as the FMU returned it (fmi2True is 1; any other non-zero is true too).
    pub fn get_boolean(&self, vr: u32) -> Result<fmi2Boolean, fmi2Status> {
        let mut b = 0;
        check(unsafe { (self.api.fmi2GetBoolean)(self.c, &vr, 1, &mut b) }).map(|()| b)
    }

    pub fn set_real(&mut self, vr: u32, value: f64) -> fmi2Status {
        unsafe { (self.api.fmi2SetReal)(self.c, &vr, 1, &value) }
    }

    pub fn set_integer(&mut self, vr: u32, value: i32) -> fmi2Status {
        unsafe { (self.api.fmi2SetInteger)(self.c, &vr, 1, &value) }
    }

    pub fn set_boolean(&mut self, vr: u32, value: bool) -> fmi2Status {
        unsafe { (self.api.fmi2SetBoolean)(self.c, &vr, 1, &(value as fmi2Boolean)) }
    }

    /// Sets a Real, Integer/Enumeration or Boolean variable from an f64.
    pub fn set(&mut self, name: &str, value: f64) -> fmi2Status {
        match self.vr(name) {
            (vr, BaseType::Real) => self.set_real(vr, value),
            (vr, BaseType::Integer) => self.set_integer(vr, value as i32),
            (vr, BaseType::Boolean) => self.set_boolean(vr, value != 0.0),
            (_, other) => panic!("cannot set a {other:?}"),
        }
    }

    /// A Real, Integer/Enumeration or Boolean variable as f64; NaN if refused.
    pub fn get(&self, name: &str) -> f64 {
        let value = match self.vr(name) {
            (vr, BaseType::Real) => self.get_real(vr),
            (vr, BaseType::Integer) => self.get_integer(vr).map(f64::from),
            (vr, BaseType::Boolean) => self.get_boolean(vr).map(f64::from),
            (_, other) => panic!("cannot get a {other:?}"),
        };
        value.unwrap_or(f64::NAN)
    }

    /// Setup at t = 0, initialization mode with `parameters` set, exit; panics on any error.
    pub fn initialize(&mut self, stop_time: Option<f64>, parameters: &[(&str, f64)]) -> &mut Self {
        ok(self.setup_experiment(0.0, stop_time), "setup", &self.log);
        ok(self.enter_initialization_mode(), "enter", &self.log);
        for (name, value) in parameters {
            ok(self.set(name, *value), name, &self.log);
        }
        ok(self.exit_initialization_mode(), "exit", &self.log);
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

    /// Frees the instance now and returns every line it logged, fmi2FreeInstance's too.
    pub fn free(mut self) -> Vec<LoggedLine> {
        unsafe { (self.api.fmi2FreeInstance)(self.c) };
        self.c = std::ptr::null_mut();
        self.log.take()
    }
}

impl Drop for Slave {
    fn drop(&mut self) {
        if !self.c.is_null() {
            unsafe { (self.api.fmi2FreeInstance)(self.c) };
        }
    }
}
