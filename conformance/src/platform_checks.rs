//! Checks of any FMU of this workspace through the binary of one platform and either C
//! API, FMI 2.0 ([`check_fmu`]) or FMI 3.0 ([`check_fmu3`]), driven by its model
//! description alone (so a new FMU is checked without naming it here): the state
//! machine of Co-Simulation (FMI 2.0 section 4.2.4, FMI 3.0 section 4.2.1) along the
//! path instantiated, initialization mode, step complete, terminated, reset, and bad
//! arguments in each of those states. Every refused call must return Error with exactly
//! one error line and leave the instance as it was (its serialized FMU state compares
//! equal); every legal call must return OK. The path is written once over
//! [`Host`]; what one API alone has (fmi2SetupExperiment, instantiation arguments)
//! is checked beside it. Used by the conformance tests and by the `platform_check`
//! program, which runs natively and, cross-compiled for Windows, under Wine against the
//! Windows binaries.

use crate::fmi3_host::{record, Log3, LoadedFmu3, Slave3};
use crate::host::{Host, Status};
use fmi2_description::{BaseType, Causality, Variability};
use fmi2_host::ffi::*;
use fmi2_host::{LoadedFmu, LogRecorder, Slave};
use std::ffi::CString;

/// Counts the checks that passed; the first failure ends the run with what went wrong.
#[derive(Default)]
pub struct Checks {
    pub passed: usize,
}

type Outcome = Result<(), String>;

impl Checks {
    fn ok<H: Host>(&mut self, status: Status, what: &str, slave: &H) -> Outcome {
        if status != Status::Ok {
            return Err(format!("{what}: expected OK, got {status:?}; log {:?}", slave.take_log()));
        }
        slave.take_log();
        self.passed += 1;
        Ok(())
    }

    /// `call` must be refused with one error line and change nothing.
    fn refused<H: Host>(&mut self, slave: &mut H, what: &str, call: impl FnOnce(&mut H) -> Status) -> Outcome {
        let what = format!("{}: {what}", slave.abi());
        let before = slave.serialize().map_err(|s| format!("{what}: serialize before: {s:?}"))?;
        slave.take_log();
        let status = call(slave);
        let lines = slave.take_log();
        if status != Status::Error {
            return Err(format!("{what}: expected Error, got {status:?}; log {lines:?}"));
        }
        if lines.len() != 1 || lines[0].status != Status::Error {
            return Err(format!("{what}: expected exactly one error line, got {lines:?}"));
        }
        let after = slave.serialize().map_err(|s| format!("{what}: serialize after: {s:?}"))?;
        if after != before {
            return Err(format!("{what}: the refused call changed the instance"));
        }
        self.passed += 1;
        Ok(())
    }
}

/// The value reference (in the slave's API) of the first Real output.
fn real_out<H: Host>(slave: &H) -> Option<u32> {
    let description = slave.description();
    let v = description.variables.iter().find(|v| v.causality == Causality::Output && v.base_type == BaseType::Real)?;
    Some(slave.vr_of(v))
}

/// A value reference no variable of `access` has, in the slave's API.
fn unknown_reference<H: Host>(slave: &H, access: BaseType) -> u32 {
    let description = slave.description();
    let used = description.variables.iter().filter(|v| v.access_type() == access).map(|v| slave.vr_of(v));
    used.max().map_or(0, |m| m + 1000)
}

/// Bad values for every settable Real, Integer and Enumeration of the description,
/// each refused.
fn bad_values<H: Host>(checks: &mut Checks, slave: &mut H, settable: impl Fn(Causality, Variability) -> bool) -> Outcome {
    let variables: Vec<_> = slave.description().variables.iter().filter(|v| settable(v.causality, v.variability)).cloned().collect();
    for v in variables {
        let vr = slave.vr_of(&v);
        match v.base_type {
            BaseType::Real => {
                let mut bad = vec![f64::NAN, f64::INFINITY];
                if let Some(max) = v.max {
                    bad.push(max + max.abs().max(1.0));
                }
                if let Some(min) = v.min {
                    bad.push(min - min.abs().max(1.0));
                }
                for x in bad {
                    checks.refused(slave, &format!("set Real '{}' = {x}", v.name), |s| s.set_real(vr, x))?;
                }
            }
            BaseType::Integer | BaseType::Enumeration => {
                if let Some(max) = v.max {
                    let i = max as i64 + 1;
                    checks.refused(slave, &format!("set {:?} '{}' = {i}", v.base_type, v.name), |s| s.set_integer(&v, i))?;
                }
            }
            _ => {}
        }
    }
    Ok(())
}

/// Unknown value references, NULL arrays and writes to outputs, each refused.
fn bad_references<H: Host>(checks: &mut Checks, slave: &mut H) -> Outcome {
    let unknown_real = unknown_reference(slave, BaseType::Real);
    checks.refused(slave, "get Real of an unknown value reference", |s| s.get_real(unknown_real).err().unwrap_or(Status::Ok))?;
    checks.refused(slave, "set Real of an unknown value reference", |s| s.set_real(unknown_real, 0.0))?;
    let integers: Vec<_> = slave.description().variables.iter().filter(|v| v.base_type == BaseType::Integer).cloned().collect();
    if let Some(mut v) = integers.first().cloned() {
        // An Integer under a value reference (FMI 2.0 numbering, mapped by the API) no
        // Integer or Enumeration has.
        v.value_reference = slave.description().variables.iter().filter(|v| v.access_type() == BaseType::Integer).map(|v| v.value_reference).max().unwrap_or(0) + 1000;
        checks.refused(slave, "get Integer of an unknown value reference", |s| s.get_integer(&v).err().unwrap_or(Status::Ok))?;
    }
    if let Some(out) = real_out(slave) {
        checks.refused(slave, "get Real into a NULL array", |s| s.get_reals(Some(&[out]), None))?;
        checks.refused(slave, "get Real with a NULL value reference array", |s| s.get_reals(None, Some(&mut [0.0])))?;
        checks.refused(slave, "set Real of an output", |s| s.set_real(out, 0.0))?;
    }
    Ok(())
}

/// The path through the states, with the bad calls of each, on a fresh instance.
fn check_instance<H: Host>(checks: &mut Checks, s: &mut H) -> Outcome {
    let id = s.description().model_identifier.clone();
    let out = real_out(s).ok_or_else(|| format!("{id} has no Real output"))?;
    let get_out = move |s: &mut H| s.get_real(out).err().unwrap_or(Status::Ok);
    let do_step = |t: f64, h: f64| move |s: &mut H| s.do_step(t, h);
    let settable_before = |c: Causality, v: Variability| matches!(c, Causality::Parameter | Causality::Input) && v != Variability::Constant;

    // Instantiated.
    checks.refused(s, "doStep when instantiated", do_step(0.0, 0.1))?;
    checks.refused(s, "exitInitializationMode when instantiated", |s| s.exit_initialization_mode())?;
    checks.refused(s, "terminate when instantiated", |s| s.terminate())?;
    checks.refused(s, "get Real when instantiated", get_out)?;
    checks.refused(s, "a NaN start time", |s| s.enter_initialization_mode(f64::NAN, None))?;
    checks.refused(s, "a stop time before the start time", |s| s.enter_initialization_mode(1.0, Some(0.5)))?;
    bad_values(checks, s, settable_before)?;
    let status = s.enter_initialization_mode(0.0, None);
    checks.ok(status, "enter initialization mode", s)?;

    // Initialization mode.
    checks.refused(s, "enter initialization mode twice", |s| s.enter_initialization_mode(0.0, None))?;
    checks.refused(s, "doStep in initialization mode", do_step(0.0, 0.1))?;
    checks.refused(s, "terminate in initialization mode", |s| s.terminate())?;
    bad_values(checks, s, settable_before)?;
    bad_references(checks, s)?;
    let status = s.exit_initialization_mode();
    checks.ok(status, "exitInitializationMode", s)?;

    // Step complete.
    checks.refused(s, "enter initialization mode after initialization", |s| s.enter_initialization_mode(0.0, None))?;
    checks.refused(s, "exitInitializationMode after initialization", |s| s.exit_initialization_mode())?;
    for (t, h, what) in [(0.0, -0.1, "a negative step"), (0.0, 0.0, "a zero step"), (0.0, f64::NAN, "a NaN step"), (5.0, 0.1, "a wrong communication point")] {
        checks.refused(s, &format!("doStep with {what}"), do_step(t, h))?;
    }
    let fixed: Vec<_> = s
        .description()
        .variables
        .iter()
        .filter(|v| v.causality == Causality::Parameter && v.variability == Variability::Fixed && v.base_type == BaseType::Real)
        .cloned()
        .collect();
    for v in fixed {
        let (x, vr) = (s.get(&v.name), s.vr_of(&v));
        checks.refused(s, &format!("set Real of the fixed parameter '{}' after initialization", v.name), |s| s.set_real(vr, x))?;
    }
    bad_values(checks, s, |c, v| c == Causality::Input || (c == Causality::Parameter && v == Variability::Tunable))?;
    bad_references(checks, s)?;
    let garbage = [0x5au8; 64];
    checks.refused(s, "deserialize bytes that are no FMU state", |s| s.deserialize(&garbage).0)?;
    checks.refused(s, "set a NULL FMU state", |s| s.set_null_state())?;
    for k in 0..10 {
        let status = s.step(0.1);
        checks.ok(status, &format!("doStep {k}"), s)?;
    }
    let status = get_out(s);
    checks.ok(status, "get Real after stepping", s)?;
    let status = s.terminate();
    checks.ok(status, "terminate", s)?;

    // Terminated.
    let time = s.time();
    checks.refused(s, "doStep when terminated", do_step(time, 0.1))?;
    checks.refused(s, "terminate twice", |s| s.terminate())?;
    let status = get_out(s);
    checks.ok(status, "get Real when terminated", s)?;

    // Reset: instantiated again, and usable.
    let status = s.reset();
    checks.ok(status, "reset", s)?;
    checks.refused(s, "get Real after reset", get_out)?;
    s.initialize(None, &[]);
    let status = s.step(0.1);
    checks.ok(status, "doStep after reset and a new initialization", s)
}

/// fmi2Instantiate refuses a wrong GUID, Model Exchange and a NULL name with NULL.
fn bad_instantiation(checks: &mut Checks, fmu: &LoadedFmu) -> Outcome {
    let log = LogRecorder::default();
    let functions = log.callbacks();
    let name = CString::new("bad").unwrap();
    let guid = CString::new(fmu.description.guid.clone()).unwrap();
    let wrong_guid = CString::new("{00000000-0000-0000-0000-000000000000}").unwrap();
    let cases: [(&str, *const std::os::raw::c_char, fmi2Type, *const std::os::raw::c_char); 3] = [
        ("a wrong GUID", name.as_ptr(), fmi2CoSimulation, wrong_guid.as_ptr()),
        ("Model Exchange", name.as_ptr(), fmi2ModelExchange, guid.as_ptr()),
        ("a NULL instance name", std::ptr::null(), fmi2CoSimulation, guid.as_ptr()),
    ];
    for (what, instance_name, kind, guid) in cases {
        log.take();
        let c = unsafe { (fmu.api.fmi2Instantiate)(instance_name, kind, guid, std::ptr::null(), &functions, 0, 0) };
        let lines = log.take();
        if !c.is_null() {
            unsafe { (fmu.api.fmi2FreeInstance)(c) };
            return Err(format!("fmi2Instantiate with {what} returned an instance"));
        }
        if lines.len() != 1 {
            return Err(format!("fmi2Instantiate with {what}: expected one log line, got {lines:?}"));
        }
        checks.passed += 1;
    }
    Ok(())
}

/// fmi3InstantiateCoSimulation refuses a wrong token, a NULL name and event mode with
/// NULL and one line.
fn bad_instantiation3(checks: &mut Checks, fmu: &LoadedFmu3) -> Outcome {
    let log = Log3::default();
    let name = CString::new("bad").unwrap();
    let token = CString::new(fmu.instantiation_token.clone()).unwrap();
    let wrong = CString::new("{00000000-0000-0000-0000-000000000000}").unwrap();
    let cases: [(&str, *const std::os::raw::c_char, *const std::os::raw::c_char, u8); 3] = [
        ("a wrong instantiation token", name.as_ptr(), wrong.as_ptr(), 0),
        ("a NULL instance name", std::ptr::null(), token.as_ptr(), 0),
        ("eventModeUsed", name.as_ptr(), token.as_ptr(), 1),
    ];
    for (what, instance_name, token, event_mode) in cases {
        log.take();
        let c = unsafe {
            (fmu.api.fmi3InstantiateCoSimulation)(instance_name, token, std::ptr::null(), 0, 1, event_mode, 0, std::ptr::null(), 0, log.environment(), Some(record), None)
        };
        let lines: Vec<_> = log.take().into_iter().filter(|l| l.category != "logCalls").collect();
        if !c.is_null() {
            unsafe { (fmu.api.fmi3FreeInstance)(c) };
            return Err(format!("fmi3InstantiateCoSimulation with {what} returned an instance"));
        }
        if lines.len() != 1 {
            return Err(format!("fmi3InstantiateCoSimulation with {what}: expected one log line, got {lines:?}"));
        }
        checks.passed += 1;
    }
    Ok(())
}

/// Runs every check on one FMU through FMI 2.0; returns how many passed.
pub fn check_fmu(fmu: &LoadedFmu) -> Result<usize, String> {
    let mut checks = Checks::default();
    let id = fmu.description.model_identifier.clone();
    if fmu.api.types_platform() != "default" || fmu.api.version() != "2.0" {
        return Err(format!("{id}: fmi2GetTypesPlatform must be \"default\" and fmi2GetVersion \"2.0\""));
    }
    bad_instantiation(&mut checks, fmu)?;
    let mut s = Slave::try_new(&fmu.api, &fmu.description, "checked", false)?;
    // FMI 2.0 alone: the experiment is set up before initialization mode, and only then.
    checks.refused(&mut s, "fmi2SetupExperiment with an infinite stop time", |s| s.setup_experiment(0.0, Some(f64::INFINITY)).into())?;
    let status = s.setup_experiment(0.0, None).into();
    checks.ok(status, "fmi2SetupExperiment", &s)?;
    let status = s.enter_initialization_mode().into();
    checks.ok(status, "fmi2EnterInitializationMode", &s)?;
    checks.refused(&mut s, "fmi2SetupExperiment in initialization mode", |s| s.setup_experiment(0.0, None).into())?;
    checks.refused(&mut s, "fmi2EnterInitializationMode twice", |s| Slave::enter_initialization_mode(s).into())?;
    let status = Host::reset(&mut s);
    checks.ok(status, "fmi2Reset in initialization mode", &s)?;
    check_instance(&mut checks, &mut s).map_err(|e| format!("{id}: {e}"))?;
    Ok(checks.passed)
}

/// Runs every check on one FMU through FMI 3.0; returns how many passed.
pub fn check_fmu3(fmu: &LoadedFmu3) -> Result<usize, String> {
    let mut checks = Checks::default();
    let id = fmu.description.model_identifier.clone();
    if fmu.api.version() != "3.0" {
        return Err(format!("{id}: fmi3GetVersion must be \"3.0\""));
    }
    bad_instantiation3(&mut checks, fmu)?;
    let mut s = Slave3::try_new(&fmu.api, &fmu.description, "checked")?;
    check_instance(&mut checks, &mut s).map_err(|e| format!("{id} (FMI 3.0): {e}"))?;
    Ok(checks.passed)
}
