//! The FMI 3.0 Co-Simulation face of the same FMUs, driven through their `fmi3*` C
//! functions: the function table the checks call ([`Fmi3Api`], loaded from the
//! `x86_64-linux` or `x86_64-windows` binary of `target/fmu/fmi3/<id>.fmu`), the FMU
//! loaded ([`LoadedFmu3`]) and one instance ([`Slave3`]) with every line it logs.
//!
//! The variables are those of the FMU's FMI 2.0 description (the FMI 2.0 archive beside
//! it, written from the same declaration), with their FMI 3.0 value references from the
//! fixed mapping of `fmi3_description::vr`; loading checks that the FMI 3.0 description
//! has the same instantiation token and every variable under its mapped reference.
#![allow(non_snake_case)]

use fmi2_description::{BaseType, ModelDescription, Variable};
use fmi3_sys::*;
use std::ffi::{c_void, CStr, CString};
use std::os::raw::c_char;
use std::path::{Path, PathBuf};
use std::sync::{Arc, Mutex};

type Instantiate = unsafe extern "C" fn(
    fmi3String,
    fmi3String,
    fmi3String,
    fmi3Boolean,
    fmi3Boolean,
    fmi3Boolean,
    fmi3Boolean,
    *const fmi3ValueReference,
    usize,
    fmi3InstanceEnvironment,
    fmi3LogMessageCallback,
    fmi3IntermediateUpdateCallback,
) -> fmi3Instance;
type Lifecycle = unsafe extern "C" fn(fmi3Instance) -> fmi3Status;
type Get<T> = unsafe extern "C" fn(fmi3Instance, *const fmi3ValueReference, usize, *mut T, usize) -> fmi3Status;
type Set<T> = unsafe extern "C" fn(fmi3Instance, *const fmi3ValueReference, usize, *const T, usize) -> fmi3Status;

/// The FMI 3.0 functions these checks call (a binary must export all 75; build-fmu
/// checks that).
#[derive(Clone)]
pub struct Fmi3Api {
    pub fmi3GetVersion: unsafe extern "C" fn() -> *const c_char,
    pub fmi3SetDebugLogging: unsafe extern "C" fn(fmi3Instance, fmi3Boolean, usize, *const fmi3String) -> fmi3Status,
    pub fmi3InstantiateCoSimulation: Instantiate,
    pub fmi3FreeInstance: unsafe extern "C" fn(fmi3Instance),
    pub fmi3EnterInitializationMode: unsafe extern "C" fn(fmi3Instance, fmi3Boolean, f64, f64, fmi3Boolean, f64) -> fmi3Status,
    pub fmi3ExitInitializationMode: Lifecycle,
    pub fmi3Terminate: Lifecycle,
    pub fmi3Reset: Lifecycle,
    pub fmi3GetFloat64: Get<f64>,
    pub fmi3SetFloat64: Set<f64>,
    pub fmi3GetInt32: Get<i32>,
    pub fmi3SetInt32: Set<i32>,
    pub fmi3GetInt64: Get<i64>,
    pub fmi3SetInt64: Set<i64>,
    pub fmi3GetBoolean: Get<fmi3Boolean>,
    pub fmi3SetBoolean: Set<fmi3Boolean>,
    pub fmi3DoStep: unsafe extern "C" fn(
        fmi3Instance,
        f64,
        f64,
        fmi3Boolean,
        *mut fmi3Boolean,
        *mut fmi3Boolean,
        *mut fmi3Boolean,
        *mut f64,
    ) -> fmi3Status,
    pub fmi3GetFMUState: unsafe extern "C" fn(fmi3Instance, *mut fmi3FMUState) -> fmi3Status,
    pub fmi3SetFMUState: unsafe extern "C" fn(fmi3Instance, fmi3FMUState) -> fmi3Status,
    pub fmi3FreeFMUState: unsafe extern "C" fn(fmi3Instance, *mut fmi3FMUState) -> fmi3Status,
    pub fmi3SerializedFMUStateSize: unsafe extern "C" fn(fmi3Instance, fmi3FMUState, *mut usize) -> fmi3Status,
    pub fmi3SerializeFMUState: unsafe extern "C" fn(fmi3Instance, fmi3FMUState, *mut fmi3Byte, usize) -> fmi3Status,
    pub fmi3DeserializeFMUState: unsafe extern "C" fn(fmi3Instance, *const fmi3Byte, usize, *mut fmi3FMUState) -> fmi3Status,
    /// Keeps a loaded library mapped as long as any copy of the table lives; `None` for
    /// functions linked into this process. Public only for [`linked_fmi3_api!`].
    #[doc(hidden)]
    pub library: Option<Arc<libloading::Library>>,
}

/// Calls `$callback!($argument; <the names of the functions of [`Fmi3Api`]>)`: the one
/// list from which the table is filled from a library or from linked functions.
#[doc(hidden)]
#[macro_export]
macro_rules! __with_fmi3_functions {
    ([$($callback:tt)+], $argument:tt) => {
        $($callback)+!($argument;
            fmi3GetVersion fmi3SetDebugLogging fmi3InstantiateCoSimulation fmi3FreeInstance
            fmi3EnterInitializationMode fmi3ExitInitializationMode fmi3Terminate fmi3Reset
            fmi3GetFloat64 fmi3SetFloat64 fmi3GetInt32 fmi3SetInt32 fmi3GetInt64 fmi3SetInt64
            fmi3GetBoolean fmi3SetBoolean fmi3DoStep fmi3GetFMUState fmi3SetFMUState fmi3FreeFMUState
            fmi3SerializedFMUStateSize fmi3SerializeFMUState fmi3DeserializeFMUState)
    };
}

#[doc(hidden)]
#[macro_export]
macro_rules! __linked_fmi3_table {
    ($module:ident; $($name:ident)*) => {
        $crate::fmi3_host::Fmi3Api { $($name: $module::$name,)* library: None }
    };
}

/// The [`Fmi3Api`] of an FMU crate linked into this process, from the module its
/// `export_fmi3!` wrote (`fmu_ship::fmi3_functions`): the very code of the FMU's shared
/// library, for tests that call the C functions directly.
#[macro_export]
macro_rules! linked_fmi3_api {
    ($($module:ident)::+) => {{
        use $($module)::+ as linked_functions;
        $crate::__with_fmi3_functions!([$crate::__linked_fmi3_table], linked_functions)
    }};
}

impl Fmi3Api {
    /// The functions of a shared library (an FMU's binary); an error names the first
    /// one it does not export.
    ///
    /// # Safety
    /// Loading a library runs its initializers; it must be an FMI 3.0 binary.
    pub unsafe fn load(path: &Path) -> Result<Fmi3Api, String> {
        let library = libloading::Library::new(path).map_err(|e| format!("cannot load {}: {e}", path.display()))?;
        macro_rules! loaded {
            ($unused:tt; $($name:ident)*) => {
                Fmi3Api {
                    $($name: *library
                        .get(concat!(stringify!($name), "\0").as_bytes())
                        .map_err(|e| format!("{} does not export {}: {e}", path.display(), stringify!($name)))?,)*
                    library: None,
                }
            };
        }
        let api = __with_fmi3_functions!([loaded], ());
        Ok(Fmi3Api { library: Some(Arc::new(library)), ..api })
    }

    /// What `fmi3GetVersion` returns ("3.0").
    pub fn version(&self) -> String {
        // SAFETY: no argument, a static C string.
        unsafe { CStr::from_ptr((self.fmi3GetVersion)()).to_string_lossy().into_owned() }
    }
}

/// The folder of this platform's binaries in an FMI 3.0 archive.
pub fn platform_folder() -> Result<&'static str, String> {
    match (std::env::consts::ARCH, std::env::consts::OS) {
        ("x86_64", "linux") => Ok("x86_64-linux"),
        ("x86_64", "windows") => Ok("x86_64-windows"),
        ("x86_64", "macos") => Ok("x86_64-darwin"),
        ("aarch64", "macos") => Ok("aarch64-darwin"),
        (arch, os) => Err(format!("no FMI 3.0 platform folder for {arch}-{os}")),
    }
}

/// The FMI 3.0 archive of the FMU whose FMI 2.0 archive is `fmi2_archive`:
/// `fmi3/<name>` beside it.
pub fn fmi3_archive_of(fmi2_archive: &Path) -> PathBuf {
    let name = fmi2_archive.file_name().unwrap_or_default();
    fmi2_archive.parent().unwrap_or(Path::new(".")).join("fmi3").join(name)
}

/// An FMI 3.0 archive, its binary for this platform loaded.
pub struct LoadedFmu3 {
    pub api: Fmi3Api,
    /// The FMU's variables (see the module comment): FMI 2.0 value references.
    pub description: Arc<ModelDescription>,
    pub instantiation_token: String,
    pub archive: PathBuf,
}

/// The attribute `name="..."` of the first element that has it in `xml`.
fn attribute<'a>(xml: &'a str, name: &str) -> Option<&'a str> {
    xml.split(&format!(" {name}=\"")).nth(1)?.split('"').next()
}

impl LoadedFmu3 {
    /// Loads `archive` (FMI 3.0) with the variables of `fmi2_archive` (the same FMU's
    /// FMI 2.0 archive).
    pub fn open(archive: &Path, fmi2_archive: &Path) -> Result<LoadedFmu3, String> {
        let text = |archive: &Path| -> Result<String, String> {
            String::from_utf8(fmi2_host::read_entry(archive, "modelDescription.xml")?)
                .map_err(|_| format!("{}: modelDescription.xml is not UTF-8", archive.display()))
        };
        let xml = text(archive)?;
        let description = fmi2_description::parse(&text(fmi2_archive)?).map_err(|e| format!("{}: {e}", fmi2_archive.display()))?;
        let token = attribute(&xml, "instantiationToken").ok_or_else(|| format!("{}: no instantiationToken", archive.display()))?;
        if token != description.guid {
            return Err(format!("{}: instantiationToken {token} is not the FMI 2.0 GUID {}", archive.display(), description.guid));
        }
        for v in &description.variables {
            let vr = fmi3_value_reference(v);
            if !xml.contains(&format!(" name=\"{}\" valueReference=\"{vr}\"", v.name)) {
                return Err(format!("{}: no variable '{}' with value reference {vr}", archive.display(), v.name));
            }
        }
        let id = &description.model_identifier;
        let extension = fmi2_host::library_extension(std::env::consts::OS);
        let binary = fmi2_host::read_entry(archive, &format!("binaries/{}/{id}.{extension}", platform_folder()?))?;
        static COUNTER: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);
        let n = COUNTER.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
        let folder = std::env::temp_dir().join(format!("fmi3-host-{}-{n}", std::process::id()));
        std::fs::create_dir_all(&folder).map_err(|e| format!("cannot create {}: {e}", folder.display()))?;
        let library = folder.join(format!("{id}.{extension}"));
        let written = std::fs::write(&library, binary).map_err(|e| format!("cannot write {}: {e}", library.display()));
        // SAFETY: an FMU's binary is meant to be loaded by an importer.
        let api = written.and_then(|()| unsafe { Fmi3Api::load(&library) });
        let _ = std::fs::remove_dir_all(&folder);
        Ok(LoadedFmu3 { api: api?, description: Arc::new(description), instantiation_token: token.to_string(), archive: archive.to_path_buf() })
    }
}

/// The FMI 3.0 value reference of an FMI 2.0 variable.
pub fn fmi3_value_reference(v: &Variable) -> u32 {
    fmi3_description::vr::fmi3_value_reference(v.base_type, v.value_reference).expect("an FMI 2.0 value reference below 10000")
}

/// One line an FMI 3.0 FMU logged.
#[derive(Debug, Clone, PartialEq)]
pub struct Line3 {
    pub status: fmi3Status,
    pub category: String,
    pub message: String,
}

/// Every line an instance logs; its address is the instance environment.
#[derive(Default)]
pub struct Log3(Mutex<Vec<Line3>>);

/// The logMessage callback: records into the [`Log3`] behind the environment.
pub unsafe extern "C" fn record(environment: fmi3InstanceEnvironment, status: fmi3Status, category: fmi3String, message: fmi3String) {
    let log = &*(environment as *const Log3);
    let text = |p: fmi3String| if p.is_null() { String::new() } else { CStr::from_ptr(p).to_string_lossy().into_owned() };
    log.0.lock().unwrap().push(Line3 { status, category: text(category), message: text(message) });
}

impl Log3 {
    pub fn take(&self) -> Vec<Line3> {
        std::mem::take(&mut *self.0.lock().unwrap())
    }
    pub fn environment(&self) -> fmi3InstanceEnvironment {
        self as *const Log3 as *mut c_void
    }
}

/// One FMI 3.0 Co-Simulation instance, made with `loggingOn`: every category on, and
/// [`Log3::take`]'s callers skip `logCalls`.
pub struct Slave3 {
    pub api: Fmi3Api,
    pub description: Arc<ModelDescription>,
    pub c: fmi3Instance,
    pub log: Box<Log3>,
    /// The communication point of the next step.
    pub time: f64,
}

unsafe impl Send for Slave3 {}

impl Slave3 {
    /// A Co-Simulation instance with the instantiation token, logging on; the error
    /// holds what the FMU logged when it returned NULL.
    pub fn try_new(api: &Fmi3Api, description: &Arc<ModelDescription>, name: &str) -> Result<Slave3, String> {
        let log = Box::<Log3>::default();
        let name = CString::new(name).map_err(|_| "an instance name with a NUL byte".to_string())?;
        let token = CString::new(description.guid.clone()).map_err(|_| "a token with a NUL byte".to_string())?;
        // SAFETY: valid C strings; the log outlives the instance (dropped after it).
        let c = unsafe {
            (api.fmi3InstantiateCoSimulation)(name.as_ptr(), token.as_ptr(), std::ptr::null(), 0, 1, 0, 0, std::ptr::null(), 0, log.environment(), Some(record), None)
        };
        if c.is_null() {
            return Err(format!("fmi3InstantiateCoSimulation returned NULL: {:?}", log.take()));
        }
        Ok(Slave3 { api: api.clone(), description: description.clone(), c, log, time: 0.0 })
    }

    pub fn new(api: &Fmi3Api, description: &Arc<ModelDescription>, name: &str) -> Slave3 {
        Slave3::try_new(api, description, name).expect("fmi3InstantiateCoSimulation")
    }

    /// The FMI 3.0 value reference and base type of a variable.
    pub fn vr(&self, name: &str) -> (u32, BaseType) {
        let v = self
            .description
            .by_name(name)
            .unwrap_or_else(|| panic!("{} has no variable '{name}'", self.description.model_identifier));
        (fmi3_value_reference(v), v.base_type)
    }

    /// The lines logged since the last call, without the call trace (`logCalls`).
    pub fn reports(&self) -> Vec<Line3> {
        self.log.take().into_iter().filter(|l| l.category != "logCalls").collect()
    }
}

impl Drop for Slave3 {
    fn drop(&mut self) {
        if !self.c.is_null() {
            unsafe { (self.api.fmi3FreeInstance)(self.c) };
        }
    }
}
