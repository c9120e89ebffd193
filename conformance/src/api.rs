//! The FMI 2.0 Co-Simulation functions as a table of C function pointers, from the
//! linked NomotoShip or from a shared library loaded at run time.
#![allow(non_snake_case)]

use fmi2_export::ffi::*;
use std::os::raw::c_char;
use std::path::Path;
use std::sync::Arc;

pub type Lifecycle = unsafe extern "C" fn(fmi2Component) -> fmi2Status;
pub type Instantiate = unsafe extern "C" fn(
    fmi2String,
    fmi2Type,
    fmi2String,
    fmi2String,
    *const fmi2CallbackFunctions,
    fmi2Boolean,
    fmi2Boolean,
) -> fmi2Component;
pub type GetValues<T> = unsafe extern "C" fn(fmi2Component, *const fmi2ValueReference, usize, *mut T) -> fmi2Status;
pub type SetValues<T> = unsafe extern "C" fn(fmi2Component, *const fmi2ValueReference, usize, *const T) -> fmi2Status;
pub type StatusQuery<T> = unsafe extern "C" fn(fmi2Component, fmi2StatusKind, *mut T) -> fmi2Status;
pub type Derivatives<T> =
    unsafe extern "C" fn(fmi2Component, *const fmi2ValueReference, usize, *const fmi2Integer, T) -> fmi2Status;

/// Every function of `fmi2Functions.h` for Co-Simulation.
#[derive(Clone)]
pub struct Fmi2Api {
    pub fmi2GetTypesPlatform: extern "C" fn() -> *const c_char,
    pub fmi2GetVersion: extern "C" fn() -> *const c_char,
    pub fmi2SetDebugLogging: unsafe extern "C" fn(fmi2Component, fmi2Boolean, usize, *const fmi2String) -> fmi2Status,
    pub fmi2Instantiate: Instantiate,
    pub fmi2FreeInstance: unsafe extern "C" fn(fmi2Component),
    pub fmi2SetupExperiment:
        unsafe extern "C" fn(fmi2Component, fmi2Boolean, fmi2Real, fmi2Real, fmi2Boolean, fmi2Real) -> fmi2Status,
    pub fmi2EnterInitializationMode: Lifecycle,
    pub fmi2ExitInitializationMode: Lifecycle,
    pub fmi2Terminate: Lifecycle,
    pub fmi2Reset: Lifecycle,
    pub fmi2GetReal: GetValues<fmi2Real>,
    pub fmi2GetInteger: GetValues<fmi2Integer>,
    pub fmi2GetBoolean: GetValues<fmi2Boolean>,
    pub fmi2GetString: GetValues<fmi2String>,
    pub fmi2SetReal: SetValues<fmi2Real>,
    pub fmi2SetInteger: SetValues<fmi2Integer>,
    pub fmi2SetBoolean: SetValues<fmi2Boolean>,
    pub fmi2SetString: SetValues<fmi2String>,
    pub fmi2GetFMUstate: unsafe extern "C" fn(fmi2Component, *mut fmi2FMUstate) -> fmi2Status,
    pub fmi2SetFMUstate: unsafe extern "C" fn(fmi2Component, fmi2FMUstate) -> fmi2Status,
    pub fmi2FreeFMUstate: unsafe extern "C" fn(fmi2Component, *mut fmi2FMUstate) -> fmi2Status,
    pub fmi2SerializedFMUstateSize: unsafe extern "C" fn(fmi2Component, fmi2FMUstate, *mut usize) -> fmi2Status,
    pub fmi2SerializeFMUstate: unsafe extern "C" fn(fmi2Component, fmi2FMUstate, *mut fmi2Byte, usize) -> fmi2Status,
    pub fmi2DeSerializeFMUstate:
        unsafe extern "C" fn(fmi2Component, *const fmi2Byte, usize, *mut fmi2FMUstate) -> fmi2Status,
    pub fmi2GetDirectionalDerivative: unsafe extern "C" fn(
        fmi2Component,
        *const fmi2ValueReference,
        usize,
        *const fmi2ValueReference,
        usize,
        *const fmi2Real,
        *mut fmi2Real,
    ) -> fmi2Status,
    pub fmi2SetRealInputDerivatives: Derivatives<*const fmi2Real>,
    pub fmi2GetRealOutputDerivatives: Derivatives<*mut fmi2Real>,
    pub fmi2DoStep: unsafe extern "C" fn(fmi2Component, fmi2Real, fmi2Real, fmi2Boolean) -> fmi2Status,
    pub fmi2CancelStep: Lifecycle,
    pub fmi2GetStatus: StatusQuery<fmi2Status>,
    pub fmi2GetRealStatus: StatusQuery<fmi2Real>,
    pub fmi2GetIntegerStatus: StatusQuery<fmi2Integer>,
    pub fmi2GetBooleanStatus: StatusQuery<fmi2Boolean>,
    pub fmi2GetStringStatus: StatusQuery<fmi2String>,
    /// Keeps a loaded library mapped as long as any copy of the table lives.
    _library: Option<Arc<libloading::Library>>,
}

macro_rules! table {
    ($get:ident, $library:expr) => {
        Fmi2Api {
            fmi2GetTypesPlatform: $get!(fmi2GetTypesPlatform),
            fmi2GetVersion: $get!(fmi2GetVersion),
            fmi2SetDebugLogging: $get!(fmi2SetDebugLogging),
            fmi2Instantiate: $get!(fmi2Instantiate),
            fmi2FreeInstance: $get!(fmi2FreeInstance),
            fmi2SetupExperiment: $get!(fmi2SetupExperiment),
            fmi2EnterInitializationMode: $get!(fmi2EnterInitializationMode),
            fmi2ExitInitializationMode: $get!(fmi2ExitInitializationMode),
            fmi2Terminate: $get!(fmi2Terminate),
            fmi2Reset: $get!(fmi2Reset),
            fmi2GetReal: $get!(fmi2GetReal),
            fmi2GetInteger: $get!(fmi2GetInteger),
            fmi2GetBoolean: $get!(fmi2GetBoolean),
            fmi2GetString: $get!(fmi2GetString),
            fmi2SetReal: $get!(fmi2SetReal),
            fmi2SetInteger: $get!(fmi2SetInteger),
            fmi2SetBoolean: $get!(fmi2SetBoolean),
            fmi2SetString: $get!(fmi2SetString),
            fmi2GetFMUstate: $get!(fmi2GetFMUstate),
            fmi2SetFMUstate: $get!(fmi2SetFMUstate),
            fmi2FreeFMUstate: $get!(fmi2FreeFMUstate),
            fmi2SerializedFMUstateSize: $get!(fmi2SerializedFMUstateSize),
            fmi2SerializeFMUstate: $get!(fmi2SerializeFMUstate),
            fmi2DeSerializeFMUstate: $get!(fmi2DeSerializeFMUstate),
            fmi2GetDirectionalDerivative: $get!(fmi2GetDirectionalDerivative),
            fmi2SetRealInputDerivatives: $get!(fmi2SetRealInputDerivatives),
            fmi2GetRealOutputDerivatives: $get!(fmi2GetRealOutputDerivatives),
            fmi2DoStep: $get!(fmi2DoStep),
            fmi2CancelStep: $get!(fmi2CancelStep),
            fmi2GetStatus: $get!(fmi2GetStatus),
            fmi2GetRealStatus: $get!(fmi2GetRealStatus),
            fmi2GetIntegerStatus: $get!(fmi2GetIntegerStatus),
            fmi2GetBooleanStatus: $get!(fmi2GetBooleanStatus),
            fmi2GetStringStatus: $get!(fmi2GetStringStatus),
            _library: $library,
        }
    };
}

impl Fmi2Api {
    /// NomotoShip's exported functions, linked into this process (the same code as the
    /// shared library inside NomotoShip.fmu).
    pub fn linked_ship() -> Fmi2Api {
        use fmu_ship::fmi2_functions as f;
        macro_rules! linked {
            ($name:ident) => {
                f::$name
            };
        }
        table!(linked, None)
    }

    /// The functions of a shared library (the binary of an FMU).
    ///
    /// # Safety
    /// Loading a library runs its initializers; it must be an FMI 2.0 binary.
    pub unsafe fn load(path: &Path) -> Result<Fmi2Api, String> {
        let library = libloading::Library::new(path).map_err(|e| format!("cannot load {}: {e}", path.display()))?;
        macro_rules! loaded {
            ($name:ident) => {
                *library
                    .get(concat!(stringify!($name), "\0").as_bytes())
                    .map_err(|e| format!("{} does not export {}: {e}", path.display(), stringify!($name)))?
            };
        }
        let api = table!(loaded, None);
        Ok(Fmi2Api { _library: Some(Arc::new(library)), ..api })
    }
}
