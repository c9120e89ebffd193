//! One interface over the two C APIs of an FMU, [`Host`], so that a check written once
//! runs through FMI 2.0 ([`Slave`], from `fmi2-host`) and FMI 3.0 ([`Slave3`]): the
//! life cycle, values by the FMU's variables, steps, FMU states, the lines logged.
//! Statuses are compared as [`Status`], the same five in both standards.

use crate::fmi3_host::{fmi3_value_reference, Slave3};
use fmi2_description::{BaseType, ModelDescription, Variable};
use fmi2_host::ffi::*;
use fmi2_host::Slave;
use fmi3_sys::*;

/// fmi2Status and fmi3Status, which have the same five values.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub enum Status {
    Ok,
    Warning,
    Discard,
    Error,
    Fatal,
    /// fmi2Pending (FMI 2.0 only; never returned by these FMUs).
    Pending,
}

impl From<fmi2Status> for Status {
    fn from(s: fmi2Status) -> Status {
        match s {
            fmi2Status::fmi2OK => Status::Ok,
            fmi2Status::fmi2Warning => Status::Warning,
            fmi2Status::fmi2Discard => Status::Discard,
            fmi2Status::fmi2Error => Status::Error,
            fmi2Status::fmi2Fatal => Status::Fatal,
            fmi2Status::fmi2Pending => Status::Pending,
        }
    }
}

impl From<fmi3Status> for Status {
    fn from(s: fmi3Status) -> Status {
        match s {
            fmi3Status::fmi3OK => Status::Ok,
            fmi3Status::fmi3Warning => Status::Warning,
            fmi3Status::fmi3Discard => Status::Discard,
            fmi3Status::fmi3Error => Status::Error,
            fmi3Status::fmi3Fatal => Status::Fatal,
        }
    }
}

fn check(status: Status) -> Result<(), Status> {
    if status == Status::Ok { Ok(()) } else { Err(status) }
}

/// One line an FMU logged (not the call trace, `logCalls`).
#[derive(Debug, Clone, PartialEq)]
pub struct Line {
    pub status: Status,
    pub message: String,
}

/// The count and the pointers of a get call: as many values as `values` holds (as many
/// as `vrs`, or one, when it is NULL), NULL for `None`.
fn pointers(vrs: Option<&[u32]>, values: Option<&mut [f64]>) -> (usize, *const u32, *mut f64) {
    let n = values.as_ref().map_or(vrs.map_or(1, <[u32]>::len), |v| v.len());
    (n, vrs.map_or(std::ptr::null(), <[u32]>::as_ptr), values.map_or(std::ptr::null_mut(), <[f64]>::as_mut_ptr))
}

/// `time` and `set_time` of a slave whose `time` field is the next communication point.
macro_rules! clock {
    () => {
        fn time(&self) -> f64 {
            self.time
        }
        fn set_time(&mut self, time: f64) {
            self.time = time;
        }
    };
}

/// One instance of an FMU through one of its C APIs.
pub trait Host {
    /// "fmi2" or "fmi3": the prefix of the function names, for messages.
    fn abi(&self) -> &'static str;
    /// The FMU's variables (FMI 2.0 value references; [`Host::vr_of`] maps them).
    fn description(&self) -> &ModelDescription;
    /// The value reference of a variable in this API.
    fn vr_of(&self, v: &Variable) -> u32;
    /// The lines logged since the last call.
    fn take_log(&self) -> Vec<Line>;
    /// Initialization mode from `start` (fmi2SetupExperiment and
    /// fmi2EnterInitializationMode; fmi3EnterInitializationMode), no tolerance.
    fn enter_initialization_mode(&mut self, start: f64, stop: Option<f64>) -> Status;
    fn exit_initialization_mode(&mut self) -> Status;
    fn terminate(&mut self) -> Status;
    fn reset(&mut self) -> Status;
    /// A step from `t`, with noSetFMUStatePriorToCurrentPoint false (the checks restore
    /// earlier states); on success the next communication point is `t + h`.
    fn do_step(&mut self, t: f64, h: f64) -> Status;
    /// The next communication point.
    fn time(&self) -> f64;
    /// Sets the next communication point, as a master does after restoring a state
    /// saved at another time.
    fn set_time(&mut self, time: f64);
    /// Reals (FMI 3.0 Float64) by this API's value references, as many as `values`;
    /// NULL arrays when `None`.
    fn get_reals(&self, vrs: Option<&[u32]>, values: Option<&mut [f64]>) -> Status;
    fn set_reals(&mut self, vrs: &[u32], values: &[f64]) -> Status;
    /// An Integer or Enumeration (FMI 3.0: Int32, or Int64 for an Enumeration).
    fn get_integer(&self, v: &Variable) -> Result<i64, Status>;
    fn set_integer(&mut self, v: &Variable, value: i64) -> Status;
    fn get_boolean(&self, v: &Variable) -> Result<bool, Status>;
    fn set_boolean(&mut self, v: &Variable, value: bool) -> Status;
    /// The serialized FMU state of the instance as it is now.
    fn serialize(&self) -> Result<Vec<u8>, Status>;
    /// Deserializes `bytes` and sets the state.
    fn restore(&mut self, bytes: &[u8]) -> Result<(), Status>;
    /// Only deserializes `bytes`: the status, and whether a state was handed out (it
    /// is freed again at once).
    fn deserialize(&mut self, bytes: &[u8]) -> (Status, bool);
    /// Sets a NULL FMU state.
    fn set_null_state(&mut self) -> Status;

    fn variable(&self, name: &str) -> Variable {
        self.description()
            .by_name(name)
            .unwrap_or_else(|| panic!("{} has no variable '{name}'", self.description().model_identifier))
            .clone()
    }

    fn vr(&self, name: &str) -> u32 {
        self.vr_of(&self.variable(name))
    }

    fn get_real(&self, vr: u32) -> Result<f64, Status> {
        let mut x = [f64::NAN];
        check(self.get_reals(Some(&[vr]), Some(&mut x))).map(|()| x[0])
    }

    fn set_real(&mut self, vr: u32, value: f64) -> Status {
        self.set_reals(&[vr], &[value])
    }

    /// A Real, Integer, Enumeration or Boolean variable as f64; NaN if refused.
    fn get(&self, name: &str) -> f64 {
        let v = self.variable(name);
        let value = match v.base_type {
            BaseType::Real => self.get_real(self.vr_of(&v)),
            BaseType::Integer | BaseType::Enumeration => self.get_integer(&v).map(|i| i as f64),
            BaseType::Boolean => self.get_boolean(&v).map(f64::from),
            BaseType::String => panic!("cannot get a String"),
        };
        value.unwrap_or(f64::NAN)
    }

    /// Sets a Real, Integer, Enumeration or Boolean variable from an f64.
    fn set(&mut self, name: &str, value: f64) -> Status {
        let v = self.variable(name);
        match v.base_type {
            BaseType::Real => self.set_real(self.vr_of(&v), value),
            BaseType::Integer | BaseType::Enumeration => self.set_integer(&v, value as i64),
            BaseType::Boolean => self.set_boolean(&v, value != 0.0),
            BaseType::String => panic!("cannot set a String"),
        }
    }

    /// From t = 0 with `parameters` set in initialization mode; panics on any error.
    fn initialize(&mut self, stop: Option<f64>, parameters: &[(&str, f64)]) {
        let ok = |status: Status, what: &str, host: &Self| assert_eq!(status, Status::Ok, "{what}: {:?}", host.take_log());
        let status = self.enter_initialization_mode(0.0, stop);
        ok(status, "enter initialization mode", self);
        for (name, value) in parameters {
            let status = self.set(name, *value);
            ok(status, name, self);
        }
        let status = self.exit_initialization_mode();
        ok(status, "exit initialization mode", self);
    }

    /// A step from the current time.
    fn step(&mut self, h: f64) -> Status {
        let t = self.time();
        self.do_step(t, h)
    }
}

impl Host for Slave {
    fn abi(&self) -> &'static str {
        "fmi2"
    }
    fn description(&self) -> &ModelDescription {
        &self.description
    }
    fn vr_of(&self, v: &Variable) -> u32 {
        v.value_reference
    }
    fn take_log(&self) -> Vec<Line> {
        let lines = self.log.take().into_iter().filter(|l| l.category != "logCalls");
        lines.map(|l| Line { status: l.status.into(), message: l.message }).collect()
    }
    fn enter_initialization_mode(&mut self, start: f64, stop: Option<f64>) -> Status {
        let status = Status::from(self.setup_experiment(start, stop));
        if status != Status::Ok {
            return status;
        }
        Slave::enter_initialization_mode(self).into()
    }
    fn exit_initialization_mode(&mut self) -> Status {
        Slave::exit_initialization_mode(self).into()
    }
    fn terminate(&mut self) -> Status {
        Slave::terminate(self).into()
    }
    fn reset(&mut self) -> Status {
        unsafe { (self.api.fmi2Reset)(self.c) }.into()
    }
    fn do_step(&mut self, t: f64, h: f64) -> Status {
        let status = unsafe { (self.api.fmi2DoStep)(self.c, t, h, 0) };
        if status == fmi2Status::fmi2OK {
            self.time = t + h;
        }
        status.into()
    }
    clock!();
    fn get_reals(&self, vrs: Option<&[u32]>, values: Option<&mut [f64]>) -> Status {
        let (n, vrs, values) = pointers(vrs, values);
        unsafe { (self.api.fmi2GetReal)(self.c, vrs, n, values) }.into()
    }
    fn set_reals(&mut self, vrs: &[u32], values: &[f64]) -> Status {
        assert_eq!(vrs.len(), values.len());
        unsafe { (self.api.fmi2SetReal)(self.c, vrs.as_ptr(), vrs.len(), values.as_ptr()) }.into()
    }
    fn get_integer(&self, v: &Variable) -> Result<i64, Status> {
        Slave::get_integer(self, v.value_reference).map(i64::from).map_err(Status::from)
    }
    fn set_integer(&mut self, v: &Variable, value: i64) -> Status {
        let value = i32::try_from(value).unwrap_or(if value < 0 { i32::MIN } else { i32::MAX });
        Slave::set_integer(self, v.value_reference, value).into()
    }
    fn get_boolean(&self, v: &Variable) -> Result<bool, Status> {
        Slave::get_boolean(self, v.value_reference).map(|b| b != 0).map_err(Status::from)
    }
    fn set_boolean(&mut self, v: &Variable, value: bool) -> Status {
        Slave::set_boolean(self, v.value_reference, value).into()
    }
    fn serialize(&self) -> Result<Vec<u8>, Status> {
        Slave::serialize(self).map_err(Status::from)
    }
    fn restore(&mut self, bytes: &[u8]) -> Result<(), Status> {
        Slave::restore(self, bytes).map_err(Status::from)
    }
    fn deserialize(&mut self, bytes: &[u8]) -> (Status, bool) {
        unsafe {
            let mut state: fmi2FMUstate = std::ptr::null_mut();
            let status = (self.api.fmi2DeSerializeFMUstate)(self.c, bytes.as_ptr() as *const fmi2Byte, bytes.len(), &mut state);
            let handed_out = !state.is_null();
            if handed_out {
                (self.api.fmi2FreeFMUstate)(self.c, &mut state);
            }
            (status.into(), handed_out)
        }
    }
    fn set_null_state(&mut self) -> Status {
        unsafe { (self.api.fmi2SetFMUstate)(self.c, std::ptr::null_mut()) }.into()
    }
}

impl Host for Slave3 {
    fn abi(&self) -> &'static str {
        "fmi3"
    }
    fn description(&self) -> &ModelDescription {
        &self.description
    }
    fn vr_of(&self, v: &Variable) -> u32 {
        fmi3_value_reference(v)
    }
    fn take_log(&self) -> Vec<Line> {
        self.reports().into_iter().map(|l| Line { status: l.status.into(), message: l.message }).collect()
    }
    fn enter_initialization_mode(&mut self, start: f64, stop: Option<f64>) -> Status {
        let status = unsafe { (self.api.fmi3EnterInitializationMode)(self.c, 0, 0.0, start, stop.is_some() as u8, stop.unwrap_or(0.0)) };
        if status == fmi3Status::fmi3OK {
            self.time = start;
        }
        status.into()
    }
    fn exit_initialization_mode(&mut self) -> Status {
        unsafe { (self.api.fmi3ExitInitializationMode)(self.c) }.into()
    }
    fn terminate(&mut self) -> Status {
        unsafe { (self.api.fmi3Terminate)(self.c) }.into()
    }
    fn reset(&mut self) -> Status {
        unsafe { (self.api.fmi3Reset)(self.c) }.into()
    }
    fn do_step(&mut self, t: f64, h: f64) -> Status {
        let (mut event, mut terminate, mut early, mut last) = (1, 1, 1, f64::NAN);
        let status = unsafe { (self.api.fmi3DoStep)(self.c, t, h, 0, &mut event, &mut terminate, &mut early, &mut last) };
        if status == fmi3Status::fmi3OK {
            assert_eq!((event, terminate, early), (0, 0, 0), "fmi3DoStep: no event, termination or early return");
            self.time = last;
        }
        status.into()
    }
    clock!();
    fn get_reals(&self, vrs: Option<&[u32]>, values: Option<&mut [f64]>) -> Status {
        let (n, vrs, values) = pointers(vrs, values);
        unsafe { (self.api.fmi3GetFloat64)(self.c, vrs, n, values, n) }.into()
    }
    fn set_reals(&mut self, vrs: &[u32], values: &[f64]) -> Status {
        unsafe { (self.api.fmi3SetFloat64)(self.c, vrs.as_ptr(), vrs.len(), values.as_ptr(), values.len()) }.into()
    }
    fn get_integer(&self, v: &Variable) -> Result<i64, Status> {
        let vr = fmi3_value_reference(v);
        if v.base_type == BaseType::Enumeration {
            let mut i = 0i64;
            check(unsafe { (self.api.fmi3GetInt64)(self.c, &vr, 1, &mut i, 1) }.into()).map(|()| i)
        } else {
            let mut i = 0i32;
            check(unsafe { (self.api.fmi3GetInt32)(self.c, &vr, 1, &mut i, 1) }.into()).map(|()| i64::from(i))
        }
    }
    fn set_integer(&mut self, v: &Variable, value: i64) -> Status {
        let vr = fmi3_value_reference(v);
        if v.base_type == BaseType::Enumeration {
            unsafe { (self.api.fmi3SetInt64)(self.c, &vr, 1, &value, 1) }.into()
        } else {
            let value = i32::try_from(value).unwrap_or(if value < 0 { i32::MIN } else { i32::MAX });
            unsafe { (self.api.fmi3SetInt32)(self.c, &vr, 1, &value, 1) }.into()
        }
    }
    fn get_boolean(&self, v: &Variable) -> Result<bool, Status> {
        let vr = fmi3_value_reference(v);
        let mut b = 0u8;
        check(unsafe { (self.api.fmi3GetBoolean)(self.c, &vr, 1, &mut b, 1) }.into()).map(|()| b != 0)
    }
    fn set_boolean(&mut self, v: &Variable, value: bool) -> Status {
        let vr = fmi3_value_reference(v);
        unsafe { (self.api.fmi3SetBoolean)(self.c, &vr, 1, &(value as u8), 1) }.into()
    }
    fn serialize(&self) -> Result<Vec<u8>, Status> {
        unsafe {
            let mut state: fmi3FMUState = std::ptr::null_mut();
            check((self.api.fmi3GetFMUState)(self.c, &mut state).into())?;
            let mut size = 0usize;
            let result = check((self.api.fmi3SerializedFMUStateSize)(self.c, state, &mut size).into()).and_then(|()| {
                let mut bytes = vec![0u8; size];
                check((self.api.fmi3SerializeFMUState)(self.c, state, bytes.as_mut_ptr(), size).into())?;
                Ok(bytes)
            });
            check((self.api.fmi3FreeFMUState)(self.c, &mut state).into())?;
            result
        }
    }
    fn restore(&mut self, bytes: &[u8]) -> Result<(), Status> {
        unsafe {
            let mut state: fmi3FMUState = std::ptr::null_mut();
            check((self.api.fmi3DeserializeFMUState)(self.c, bytes.as_ptr(), bytes.len(), &mut state).into())?;
            let result = check((self.api.fmi3SetFMUState)(self.c, state).into());
            check((self.api.fmi3FreeFMUState)(self.c, &mut state).into())?;
            result
        }
    }
    fn deserialize(&mut self, bytes: &[u8]) -> (Status, bool) {
        unsafe {
            let mut state: fmi3FMUState = std::ptr::null_mut();
            let status = (self.api.fmi3DeserializeFMUState)(self.c, bytes.as_ptr(), bytes.len(), &mut state);
            let handed_out = !state.is_null();
            if handed_out {
                (self.api.fmi3FreeFMUState)(self.c, &mut state);
            }
            (status.into(), handed_out)
        }
    }
    fn set_null_state(&mut self) -> Status {
        unsafe { (self.api.fmi3SetFMUState)(self.c, std::ptr::null_mut()) }.into()
    }
}
