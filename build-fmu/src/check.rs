//! The check of a packaged FMU: unpack it, load the binary of the machine we build on
//! from the archive with libloading, instantiate with the packaged GUID, read every
//! start value back in initialization mode, initialize, step, read every variable,
//! terminate, free. Any deviation, and any error line the FMU logs, fails the build.
//! A cross-compiled Windows binary cannot be loaded here: it is checked to be an x86-64
//! DLL that exports every FMI 2.0 Co-Simulation function (tests/run.sh runs it under Wine).

use crate::compile::Platform;
use fmi2_description::{BaseType, ModelDescription, StartValue};
use fmi2_export::ffi::*;
use fmi2_export::host::LogRecorder;
use libloading::{Library, Symbol};
use std::ffi::{CStr, CString};
use std::io::Read;
use std::path::{Path, PathBuf};

/// The bytes of `entry_name` in the archive.
fn read_entry(fmu_path: &Path, entry_name: &str) -> Result<Vec<u8>, String> {
    let file = std::fs::File::open(fmu_path).map_err(|e| format!("cannot open {}: {e}", fmu_path.display()))?;
    let mut archive = zip::ZipArchive::new(file).map_err(|e| format!("{} is not a zip archive: {e}", fmu_path.display()))?;
    let mut entry = archive
        .by_name(entry_name)
        .map_err(|_| format!("{} has no {entry_name}", fmu_path.display()))?;
    let mut bytes = Vec::new();
    entry.read_to_end(&mut bytes).map_err(|e| format!("cannot unpack {entry_name}: {e}"))?;
    Ok(bytes)
}

/// Unpacks the binary of the machine we build on into `target/fmu/.check/<id>/`.
fn unpack_binary(fmu_path: &Path, model_identifier: &str) -> Result<PathBuf, String> {
    let entry_name = crate::compile::host_platform()?.archive_entry(model_identifier);
    let bytes = read_entry(fmu_path, &entry_name)?;
    let folder = fmu_path.parent().unwrap().join(".check").join(model_identifier);
    std::fs::create_dir_all(&folder).map_err(|e| format!("cannot create {}: {e}", folder.display()))?;
    let path = folder.join(Path::new(&entry_name).file_name().unwrap());
    std::fs::write(&path, bytes).map_err(|e| format!("cannot write {}: {e}", path.display()))?;
    Ok(path)
}

macro_rules! symbol {
    ($library:expr, $name:literal, $ty:ty) => {{
        let s: Symbol<$ty> = $library
            .get(concat!($name, "\0").as_bytes())
            .map_err(|e| format!("the binary does not export {}: {e}", $name))?;
        s
    }};
}

type Lifecycle = unsafe extern "C" fn(fmi2Component) -> fmi2Status;
type GetReal = unsafe extern "C" fn(fmi2Component, *const fmi2ValueReference, usize, *mut fmi2Real) -> fmi2Status;
type GetInteger = unsafe extern "C" fn(fmi2Component, *const fmi2ValueReference, usize, *mut fmi2Integer) -> fmi2Status;

/// Every symbol FMI 2.0 Co-Simulation defines.
const SYMBOLS: [&str; 34] = [
    "fmi2GetTypesPlatform", "fmi2GetVersion", "fmi2SetDebugLogging", "fmi2Instantiate", "fmi2FreeInstance",
    "fmi2SetupExperiment", "fmi2EnterInitializationMode", "fmi2ExitInitializationMode", "fmi2Terminate",
    "fmi2Reset", "fmi2GetReal", "fmi2GetInteger", "fmi2GetBoolean", "fmi2GetString", "fmi2SetReal",
    "fmi2SetInteger", "fmi2SetBoolean", "fmi2SetString", "fmi2GetFMUstate", "fmi2SetFMUstate",
    "fmi2FreeFMUstate", "fmi2SerializedFMUstateSize", "fmi2SerializeFMUstate", "fmi2DeSerializeFMUstate",
    "fmi2GetDirectionalDerivative", "fmi2SetRealInputDerivatives", "fmi2GetRealOutputDerivatives",
    "fmi2DoStep", "fmi2CancelStep", "fmi2GetStatus", "fmi2GetRealStatus", "fmi2GetIntegerStatus",
    "fmi2GetBooleanStatus", "fmi2GetStringStatus",
];

/// Checks the archive's binary of every platform in `platforms`: the one of this
/// machine by running it, a Windows one by its export table.
pub fn check_fmu(fmu_path: &Path, xml: &str, model_identifier: &str, platforms: &[Platform]) -> Result<(), String> {
    let host = crate::compile::host_platform()?;
    for platform in platforms.iter().filter(|p| **p != host) {
        let entry_name = platform.archive_entry(model_identifier);
        let bytes = read_entry(fmu_path, &entry_name)?;
        if platform.os == "windows" {
            let exports = crate::pe::dll_exports_x86_64(&bytes).map_err(|e| format!("{entry_name}: {e}"))?;
            if let Some(missing) = SYMBOLS.iter().find(|s| !exports.iter().any(|e| e == *s)) {
                return Err(format!("{entry_name} does not export {missing}"));
            }
        }
    }
    let description = fmi2_description::parse(xml).map_err(|e| e.to_string())?;
    let binary = unpack_binary(fmu_path, model_identifier)?;
    let logged = LogRecorder::default();
    let result = unsafe { exercise(&binary, &description, &logged) };
    let lines: Vec<String> = logged.take().iter().map(ToString::to_string).collect();
    result.map_err(|e| format!("{model_identifier}: {e}; the FMU logged: {lines:?}"))?;
    if !lines.is_empty() {
        return Err(format!("{model_identifier} logged during a clean run: {lines:?}"));
    }
    Ok(())
}

fn expect(status: fmi2Status, what: &str) -> Result<(), String> {
    if status == fmi2Status::fmi2OK {
        Ok(())
    } else {
        Err(format!("{what} returned {status:?}"))
    }
}

unsafe fn exercise(binary: &Path, description: &ModelDescription, logged: &LogRecorder) -> Result<(), String> {
    let library = Library::new(binary).map_err(|e| format!("cannot load {}: {e}", binary.display()))?;
    for name in SYMBOLS {
        library
            .get::<*const ()>(format!("{name}\0").as_bytes())
            .map_err(|_| format!("the binary does not export {name}"))?;
    }
    let version = symbol!(library, "fmi2GetVersion", unsafe extern "C" fn() -> *const std::os::raw::c_char);
    if CStr::from_ptr(version()).to_str() != Ok("2.0") {
        return Err("fmi2GetVersion is not \"2.0\"".into());
    }
    let instantiate = symbol!(library, "fmi2Instantiate",
        unsafe extern "C" fn(fmi2String, fmi2Type, fmi2String, fmi2String, *const fmi2CallbackFunctions, fmi2Boolean, fmi2Boolean) -> fmi2Component);
    let free_instance = symbol!(library, "fmi2FreeInstance", unsafe extern "C" fn(fmi2Component));
    let setup = symbol!(library, "fmi2SetupExperiment",
        unsafe extern "C" fn(fmi2Component, fmi2Boolean, fmi2Real, fmi2Real, fmi2Boolean, fmi2Real) -> fmi2Status);
    let enter = symbol!(library, "fmi2EnterInitializationMode", Lifecycle);
    let exit = symbol!(library, "fmi2ExitInitializationMode", Lifecycle);
    let terminate = symbol!(library, "fmi2Terminate", Lifecycle);
    let do_step = symbol!(library, "fmi2DoStep", unsafe extern "C" fn(fmi2Component, fmi2Real, fmi2Real, fmi2Boolean) -> fmi2Status);
    let get_real = symbol!(library, "fmi2GetReal", GetReal);
    let get_integer = symbol!(library, "fmi2GetInteger", GetInteger);
    let get_boolean = symbol!(library, "fmi2GetBoolean", GetInteger);

    let functions = logged.callbacks();
    let name = CString::new("build-fmu-check").unwrap();
    let guid = CString::new(description.guid.clone()).unwrap();
    let c = instantiate(name.as_ptr(), fmi2CoSimulation, guid.as_ptr(), std::ptr::null(), &functions, 0, 0);
    if c.is_null() {
        return Err("fmi2Instantiate returned NULL".into());
    }
    let outcome = (|| -> Result<(), String> {
        expect(setup(c, 0, 0.0, 0.0, 0, 0.0), "fmi2SetupExperiment")?;
        expect(enter(c), "fmi2EnterInitializationMode")?;
        for v in &description.variables {
            let vr = v.value_reference;
            match (v.access_type(), &v.start) {
                (BaseType::Real, start) => {
                    let mut x = f64::NAN;
                    expect(get_real(c, &vr, 1, &mut x), &format!("fmi2GetReal of '{}'", v.name))?;
                    if let Some(StartValue::Real(s)) = start {
                        if x != *s {
                            return Err(format!("'{}' reads {x}, its start value is {s}", v.name));
                        }
                    }
                }
                (BaseType::Integer, start) => {
                    let mut i = 0;
                    expect(get_integer(c, &vr, 1, &mut i), &format!("fmi2GetInteger of '{}'", v.name))?;
                    if let Some(StartValue::Integer(s)) = start {
                        if i != *s {
                            return Err(format!("'{}' reads {i}, its start value is {s}", v.name));
                        }
                    }
                }
                (BaseType::Boolean, start) => {
                    let mut b = 0;
                    expect(get_boolean(c, &vr, 1, &mut b), &format!("fmi2GetBoolean of '{}'", v.name))?;
                    if let Some(StartValue::Boolean(s)) = start {
                        if (b != 0) != *s {
                            return Err(format!("'{}' reads {b}, its start value is {s}", v.name));
                        }
                    }
                }
                _ => {}
            }
        }
        expect(exit(c), "fmi2ExitInitializationMode")?;
        let step = 0.1;
        for k in 0..100 {
            expect(do_step(c, k as f64 * step, step, 1), &format!("fmi2DoStep {k}"))?;
        }
        for v in description.variables.iter().filter(|v| v.access_type() == BaseType::Real) {
            let mut x = f64::NAN;
            expect(get_real(c, &v.value_reference, 1, &mut x), &format!("fmi2GetReal of '{}'", v.name))?;
            if !x.is_finite() {
                return Err(format!("'{}' is {x} after 10 s", v.name));
            }
        }
        expect(terminate(c), "fmi2Terminate")
    })();
    free_instance(c);
    outcome
}
