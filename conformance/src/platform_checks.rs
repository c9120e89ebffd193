//! Checks of any FMU of this workspace through the binary of one platform, driven by
//! its model description alone (so a new FMU is checked without naming it here): the
//! state machine of FMI 2.0 Co-Simulation (section 4.2.4) along the path instantiated,
//! initialization mode, step complete, terminated, reset, and bad arguments in each of
//! those states. Every refused call must return fmi2Error with exactly one error line
//! and leave the instance as it was (its serialized FMU state compares equal); every
//! legal call must return fmi2OK. Used by the `platform_check` program, which runs
//! natively and, cross-compiled for Windows, under Wine against the win64 binaries.

use fmi2_host::{LoadedFmu, LogRecorder, Slave};
use fmi2_description::{BaseType, Causality, Variability};
use fmi2_export::ffi::*;
use std::ffi::CString;

/// Counts the checks that passed; the first failure ends the run with what went wrong.
#[derive(Default)]
pub struct Checks {
    pub passed: usize,
}

type Outcome = Result<(), String>;

impl Checks {
    fn ok(&mut self, status: fmi2Status, what: &str, slave: &Slave) -> Outcome {
        if status != fmi2Status::fmi2OK {
            return Err(format!("{what}: expected fmi2OK, got {status:?}; log {:?}", slave.log.lines()));
        }
        slave.log.take();
        self.passed += 1;
        Ok(())
    }

    /// `call` must be refused with one error line and change nothing.
    fn refused(&mut self, slave: &mut Slave, what: &str, call: impl FnOnce(&mut Slave) -> fmi2Status) -> Outcome {
        let before = slave.serialize().map_err(|s| format!("{what}: serialize before: {s:?}"))?;
        slave.log.take();
        let status = call(slave);
        let lines = slave.log.take();
        if status != fmi2Status::fmi2Error {
            return Err(format!("{what}: expected fmi2Error, got {status:?}; log {lines:?}"));
        }
        if lines.len() != 1 || lines[0].status != fmi2Status::fmi2Error {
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

fn real_out(slave: &Slave) -> Option<u32> {
    slave
        .description
        .variables
        .iter()
        .find(|v| v.causality == Causality::Output && v.access_type() == BaseType::Real)
        .map(|v| v.value_reference)
}

/// A value reference no variable of `access` has.
fn unknown_reference(slave: &Slave, access: BaseType) -> u32 {
    let used = slave.description.variables.iter().filter(|v| v.access_type() == access).map(|v| v.value_reference);
    used.max().map_or(0, |m| m + 1000)
}

/// Bad values for every settable Real and Integer of the description, each refused.
fn bad_values(checks: &mut Checks, slave: &mut Slave, settable: impl Fn(Causality, Variability) -> bool) -> Outcome {
    let variables: Vec<_> = slave
        .description
        .variables
        .iter()
        .filter(|v| settable(v.causality, v.variability))
        .cloned()
        .collect();
    for v in variables {
        let vr = v.value_reference;
        match v.access_type() {
            BaseType::Real => {
                let mut bad = vec![f64::NAN, f64::INFINITY];
                if let Some(max) = v.max {
                    bad.push(max + max.abs().max(1.0));
                }
                if let Some(min) = v.min {
                    bad.push(min - min.abs().max(1.0));
                }
                for x in bad {
                    checks.refused(slave, &format!("fmi2SetReal '{}' = {x}", v.name), |s| s.set_real(vr, x))?;
                }
            }
            BaseType::Integer => {
                if let Some(max) = v.max {
                    let i = max as i32 + 1;
                    checks.refused(slave, &format!("fmi2SetInteger '{}' = {i}", v.name), |s| s.set_integer(vr, i))?;
                }
            }
            _ => {}
        }
    }
    Ok(())
}

/// Unknown value references, NULL arrays and writes to outputs, each refused.
fn bad_references(checks: &mut Checks, slave: &mut Slave) -> Outcome {
    let unknown_real = unknown_reference(slave, BaseType::Real);
    let unknown_integer = unknown_reference(slave, BaseType::Integer);
    checks.refused(slave, "fmi2GetReal of an unknown value reference", |s| unsafe {
        let mut x = 0.0;
        (s.api.fmi2GetReal)(s.c, &unknown_real, 1, &mut x)
    })?;
    checks.refused(slave, "fmi2SetReal of an unknown value reference", |s| s.set_real(unknown_real, 0.0))?;
    checks.refused(slave, "fmi2GetInteger of an unknown value reference", |s| unsafe {
        let mut i = 0;
        (s.api.fmi2GetInteger)(s.c, &unknown_integer, 1, &mut i)
    })?;
    if let Some(out) = real_out(slave) {
        checks.refused(slave, "fmi2GetReal into a NULL array", |s| unsafe {
            (s.api.fmi2GetReal)(s.c, &out, 1, std::ptr::null_mut())
        })?;
        checks.refused(slave, "fmi2GetReal with a NULL value reference array", |s| unsafe {
            let mut x = 0.0;
            (s.api.fmi2GetReal)(s.c, std::ptr::null(), 1, &mut x)
        })?;
        checks.refused(slave, "fmi2SetReal of an output", |s| s.set_real(out, 0.0))?;
    }
    Ok(())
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

/// Runs every check on one FMU; returns how many passed.
pub fn check_fmu(fmu: &LoadedFmu) -> Result<usize, String> {
    let mut checks = Checks::default();
    let id = fmu.description.model_identifier.clone();
    if fmu.api.types_platform() != "default" || fmu.api.version() != "2.0" {
        return Err(format!("{id}: fmi2GetTypesPlatform must be \"default\" and fmi2GetVersion \"2.0\""));
    }
    bad_instantiation(&mut checks, fmu)?;
    let mut s = Slave::try_new(&fmu.api, &fmu.description, "checked", false)?;
    let out = real_out(&s).ok_or_else(|| format!("{id} has no Real output"))?;
    let get_out = move |s: &mut Slave| unsafe {
        let mut x = 0.0;
        (s.api.fmi2GetReal)(s.c, &out, 1, &mut x)
    };
    let do_step = |t: f64, h: f64| move |s: &mut Slave| unsafe { (s.api.fmi2DoStep)(s.c, t, h, 1) };

    // Instantiated.
    checks.refused(&mut s, "fmi2DoStep when instantiated", do_step(0.0, 0.1))?;
    checks.refused(&mut s, "fmi2ExitInitializationMode when instantiated", |s| s.exit_initialization_mode())?;
    checks.refused(&mut s, "fmi2Terminate when instantiated", |s| s.terminate())?;
    checks.refused(&mut s, "fmi2GetReal when instantiated", get_out)?;
    checks.refused(&mut s, "fmi2SetupExperiment with a NaN start time", |s| s.setup_experiment(f64::NAN, None))?;
    bad_values(&mut checks, &mut s, |c, v| matches!(c, Causality::Parameter | Causality::Input) && v != Variability::Constant)?;
    let status = s.setup_experiment(0.0, None);
    checks.ok(status, "fmi2SetupExperiment", &s)?;
    let status = s.enter_initialization_mode();
    checks.ok(status, "fmi2EnterInitializationMode", &s)?;

    // Initialization mode.
    checks.refused(&mut s, "fmi2SetupExperiment in initialization mode", |s| s.setup_experiment(0.0, None))?;
    checks.refused(&mut s, "fmi2EnterInitializationMode twice", |s| s.enter_initialization_mode())?;
    checks.refused(&mut s, "fmi2DoStep in initialization mode", do_step(0.0, 0.1))?;
    checks.refused(&mut s, "fmi2Terminate in initialization mode", |s| s.terminate())?;
    bad_values(&mut checks, &mut s, |c, v| matches!(c, Causality::Parameter | Causality::Input) && v != Variability::Constant)?;
    bad_references(&mut checks, &mut s)?;
    let status = s.exit_initialization_mode();
    checks.ok(status, "fmi2ExitInitializationMode", &s)?;

    // Step complete.
    checks.refused(&mut s, "fmi2EnterInitializationMode after initialization", |s| s.enter_initialization_mode())?;
    checks.refused(&mut s, "fmi2ExitInitializationMode after initialization", |s| s.exit_initialization_mode())?;
    for (t, h, what) in [(0.0, -0.1, "a negative step"), (0.0, 0.0, "a zero step"), (0.0, f64::NAN, "a NaN step"), (5.0, 0.1, "a wrong communication point")] {
        checks.refused(&mut s, &format!("fmi2DoStep with {what}"), do_step(t, h))?;
    }
    let fixed: Vec<(String, u32)> = s
        .description
        .variables
        .iter()
        .filter(|v| v.causality == Causality::Parameter && v.variability == Variability::Fixed && v.access_type() == BaseType::Real)
        .map(|v| (v.name.clone(), v.value_reference))
        .collect();
    for (name, vr) in fixed {
        let x = s.get(&name);
        checks.refused(&mut s, &format!("fmi2SetReal of the fixed parameter '{name}' after initialization"), |s| s.set_real(vr, x))?;
    }
    bad_values(&mut checks, &mut s, |c, v| c == Causality::Input || (c == Causality::Parameter && v == Variability::Tunable))?;
    bad_references(&mut checks, &mut s)?;
    let garbage = [0x5au8; 64];
    checks.refused(&mut s, "fmi2DeSerializeFMUstate of bytes that are no FMU state", |s| unsafe {
        let mut state: fmi2FMUstate = std::ptr::null_mut();
        (s.api.fmi2DeSerializeFMUstate)(s.c, garbage.as_ptr() as *const fmi2Byte, garbage.len(), &mut state)
    })?;
    checks.refused(&mut s, "fmi2SetFMUstate of NULL", |s| unsafe { (s.api.fmi2SetFMUstate)(s.c, std::ptr::null_mut()) })?;
    for k in 0..10 {
        let status = s.step(0.1);
        checks.ok(status, &format!("fmi2DoStep {k}"), &s)?;
    }
    let status = get_out(&mut s);
    checks.ok(status, "fmi2GetReal after stepping", &s)?;
    let status = s.terminate();
    checks.ok(status, "fmi2Terminate", &s)?;

    // Terminated.
    let time = s.time;
    checks.refused(&mut s, "fmi2DoStep when terminated", do_step(time, 0.1))?;
    checks.refused(&mut s, "fmi2Terminate twice", |s| s.terminate())?;
    let status = get_out(&mut s);
    checks.ok(status, "fmi2GetReal when terminated", &s)?;

    // Reset: instantiated again, and usable.
    let status = unsafe { (s.api.fmi2Reset)(s.c) };
    checks.ok(status, "fmi2Reset", &s)?;
    checks.refused(&mut s, "fmi2GetReal after fmi2Reset", get_out)?;
    s.initialize(None, &[]);
    let status = s.step(0.1);
    checks.ok(status, "fmi2DoStep after fmi2Reset and a new initialization", &s)?;
    Ok(checks.passed)
}
