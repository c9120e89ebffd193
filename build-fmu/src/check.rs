//! The check of a packaged FMU: unpack it and load the binary of the machine we build
//! on from the archive (`fmi2_host::LoadedFmu`), instantiate with the packaged GUID,
//! read every start value back in initialization mode, initialize, step, read every
//! variable, terminate, free. Any deviation, and any line the FMU logs, fails the build.
//! A cross-compiled Windows binary cannot be loaded here: it is checked to be an x86-64
//! DLL that exports every FMI 2.0 Co-Simulation function (tests/run.sh runs it under Wine).

use crate::compile::Platform;
use fmi2_description::{BaseType, StartValue};
use fmi2_host::{expect_ok, LoadedFmu, Slave, SYMBOLS};
use std::path::Path;

/// Checks the archive's binary of every platform in `platforms`: the one of this
/// machine by running it, a Windows one by its export table.
pub fn check_fmu(fmu_path: &Path, model_identifier: &str, platforms: &[Platform]) -> Result<(), String> {
    let host = crate::compile::host_platform()?;
    for platform in platforms.iter().filter(|p| **p != host) {
        let entry_name = platform.archive_entry(model_identifier);
        let bytes = fmi2_host::read_entry(fmu_path, &entry_name)?;
        if platform.os == "windows" {
            let exports = crate::pe::dll_exports_x86_64(&bytes).map_err(|e| format!("{entry_name}: {e}"))?;
            if let Some(missing) = SYMBOLS.iter().find(|s| !exports.iter().any(|e| e == *s)) {
                return Err(format!("{entry_name} does not export {missing}"));
            }
        }
    }
    let fmu = LoadedFmu::open(fmu_path)?;
    if fmu.api.version() != "2.0" {
        return Err("fmi2GetVersion is not \"2.0\"".into());
    }
    let mut slave = Slave::try_new(&fmu.api, &fmu.description, "build-fmu-check", false)
        .map_err(|e| format!("{model_identifier}: {e}"))?;
    let result = exercise(&mut slave);
    let lines: Vec<String> = slave.free().iter().map(ToString::to_string).collect();
    result.map_err(|e| format!("{model_identifier}: {e}; the FMU logged: {lines:?}"))?;
    if !lines.is_empty() {
        return Err(format!("{model_identifier} logged during a clean run: {lines:?}"));
    }
    Ok(())
}

/// What a read of the variable `name` gave (`what`: the function), against its start
/// value if it has one: each start value read back in initialization mode shows the
/// packaged XML and the binary agree.
fn start_value<T: PartialEq + std::fmt::Display>(
    got: Result<T, fmi2_host::ffi::fmi2Status>,
    start: Option<T>,
    what: &str,
    name: &str,
) -> Result<(), String> {
    let x = got.map_err(|status| format!("{what} of '{name}' returned {status:?}"))?;
    match start {
        Some(s) if x != s => Err(format!("'{name}' reads {x}, its start value is {s}")),
        _ => Ok(()),
    }
}

fn exercise(slave: &mut Slave) -> Result<(), String> {
    let description = slave.description.clone();
    expect_ok(slave.setup_experiment(0.0, None), "fmi2SetupExperiment")?;
    expect_ok(slave.enter_initialization_mode(), "fmi2EnterInitializationMode")?;
    for v in &description.variables {
        let (vr, name) = (v.value_reference, v.name.as_str());
        match (v.access_type(), &v.start) {
            (BaseType::Real, start) => {
                let start = if let Some(StartValue::Real(s)) = start { Some(*s) } else { None };
                start_value(slave.get_real(vr), start, "fmi2GetReal", name)?;
            }
            (BaseType::Integer, start) => {
                let start = if let Some(StartValue::Integer(s)) = start { Some(*s) } else { None };
                start_value(slave.get_integer(vr), start, "fmi2GetInteger", name)?;
            }
            (BaseType::Boolean, start) => {
                let start = if let Some(StartValue::Boolean(s)) = start { Some(*s) } else { None };
                start_value(slave.get_boolean(vr).map(|b| b != 0), start, "fmi2GetBoolean", name)?;
            }
            _ => {}
        }
    }
    expect_ok(slave.exit_initialization_mode(), "fmi2ExitInitializationMode")?;
    for k in 0..100 {
        expect_ok(slave.step(0.1), &format!("fmi2DoStep {k}"))?;
    }
    for v in description.variables.iter().filter(|v| v.access_type() == BaseType::Real) {
        let x = slave.get_real(v.value_reference).map_err(|s| format!("fmi2GetReal of '{}' returned {s:?}", v.name))?;
        if !x.is_finite() {
            return Err(format!("'{}' is {x} after 10 s", v.name));
        }
    }
    expect_ok(slave.terminate(), "fmi2Terminate")
}

#[cfg(test)]
mod tests {
    use super::start_value;
    use fmi2_host::ffi::fmi2Status::fmi2Error;

    #[test]
    fn a_start_value_must_be_read_back_exactly() {
        assert_eq!(start_value(Ok(0.5), Some(0.5), "fmi2GetReal", "gain"), Ok(()));
        assert_eq!(start_value(Ok(7), None, "fmi2GetInteger", "mode"), Ok(()), "no start value: any value");
        assert_eq!(
            start_value(Ok(0.25), Some(0.5), "fmi2GetReal", "gain"),
            Err("'gain' reads 0.25, its start value is 0.5".to_string())
        );
        assert_eq!(
            start_value(Err::<bool, _>(fmi2Error), Some(true), "fmi2GetBoolean", "on"),
            Err("fmi2GetBoolean of 'on' returned fmi2Error".to_string())
        );
    }
}
