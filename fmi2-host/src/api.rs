//! The FMI 2.0 Co-Simulation functions as a table of C function pointers, from a shared
//! library loaded at run time ([`Fmi2Api::load`]) or from an FMU crate linked into the
//! process ([`linked_fmi2_api!`]), so one host drives both the same way.
#![allow(non_snake_case)]

use fmi2_sys::*;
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
    /// Keeps a loaded library mapped as long as any copy of the table lives; `None` for
    /// functions linked into this process. Public only for [`linked_fmi2_api!`].
    #[doc(hidden)]
    pub library: Option<Arc<libloading::Library>>,
}

/// Calls `$callback!($argument; <the 34 function names>)`: the one list of the
/// functions FMI 2.0 Co-Simulation defines, from which the table, the symbol names
/// and both ways of filling the table are made.
#[doc(hidden)]
#[macro_export]
macro_rules! __with_fmi2_functions {
    ([$($callback:tt)+], $argument:tt) => {
        $($callback)+!($argument;
            fmi2GetTypesPlatform fmi2GetVersion fmi2SetDebugLogging fmi2Instantiate fmi2FreeInstance
            fmi2SetupExperiment fmi2EnterInitializationMode fmi2ExitInitializationMode fmi2Terminate
            fmi2Reset fmi2GetReal fmi2GetInteger fmi2GetBoolean fmi2GetString fmi2SetReal
            fmi2SetInteger fmi2SetBoolean fmi2SetString fmi2GetFMUstate fmi2SetFMUstate
            fmi2FreeFMUstate fmi2SerializedFMUstateSize fmi2SerializeFMUstate fmi2DeSerializeFMUstate
            fmi2GetDirectionalDerivative fmi2SetRealInputDerivatives fmi2GetRealOutputDerivatives
            fmi2DoStep fmi2CancelStep fmi2GetStatus fmi2GetRealStatus fmi2GetIntegerStatus
            fmi2GetBooleanStatus fmi2GetStringStatus)
    };
}

#[doc(hidden)]
#[macro_export]
macro_rules! __linked_table {
    ($module:ident; $($name:ident)*) => {
        $crate::Fmi2Api { $($name: $module::$name,)* library: None }
    };
}

/// The [`Fmi2Api`] of an FMU crate linked into this process, from the module its
/// `export_fmi2!` wrote (`fmu_ship::fmi2_functions`): the very code of the FMU's shared
/// library, without unpacking an archive, for tests that call the C functions directly.
#[macro_export]
macro_rules! linked_fmi2_api {
    ($($module:ident)::+) => {{
        use $($module)::+ as linked_functions;
        $crate::__with_fmi2_functions!([$crate::__linked_table], linked_functions)
    }};
}

macro_rules! symbol_names {
    ($unused:tt; $($name:ident)*) => {
        [$(stringify!($name)),*]
    };
}

/// The name of every function FMI 2.0 Co-Simulation defines, which an FMU's binary must
/// export (build-fmu checks a cross-compiled DLL's export table against it).
pub const SYMBOLS: [&str; 34] = __with_fmi2_functions!([symbol_names], ());

impl Fmi2Api {
    /// The functions of a shared library (the binary of an FMU); an error names the
    /// first function it does not export.
    ///
    /// # Safety
    /// Loading a library runs its initializers; it must be an FMI 2.0 binary.
    pub unsafe fn load(path: &Path) -> Result<Fmi2Api, String> {
        let library = libloading::Library::new(path).map_err(|e| format!("cannot load {}: {e}", path.display()))?;
        macro_rules! loaded {
            ($unused:tt; $($name:ident)*) => {
                Fmi2Api {
                    $($name: *library
                        .get(concat!(stringify!($name), "\0").as_bytes())
                        .map_err(|e| format!("{} does not export {}: {e}", path.display(), stringify!($name)))?,)*
                    library: None,
                }
            };
        }
        let api = __with_fmi2_functions!([loaded], ());
        Ok(Fmi2Api { library: Some(Arc::new(library)), ..api })
    }

    /// What `fmi2GetVersion` returns ("2.0" for FMI 2.0).
    pub fn version(&self) -> String {
        // SAFETY: the function takes no argument and returns a static C string.
        unsafe { crate::log::text((self.fmi2GetVersion)()) }
    }

    /// What `fmi2GetTypesPlatform` returns ("default" for the standard's types).
    pub fn types_platform(&self) -> String {
        // SAFETY: as for `version`.
        unsafe { crate::log::text((self.fmi2GetTypesPlatform)()) }
    }
}
