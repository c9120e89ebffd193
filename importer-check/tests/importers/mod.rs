//! The FMUs as rust-fmi imports them, one module per FMI version, behind one interface
//! ([`Component`]) that the master drives by variable name, so that both versions run
//! the same master loop.

pub mod fmi2;
pub mod fmi3;

use std::path::{Path, PathBuf};
use std::sync::Mutex;

/// Every line the FMUs logged, as the fmi crate forwards it to the `log` crate:
/// (FMI version, level, source, message). The source is the instance name for FMI 2.0
/// (module path "logger") and the log category for FMI 3.0 (module path "fmu"; rust-fmi
/// 0.8 passes no instance environment, so an FMI 3.0 line does not say which instance).
pub static FMU_LOG: Mutex<Vec<(u8, log::Level, String, String)>> = Mutex::new(Vec::new());

struct Recorder;

impl log::Log for Recorder {
    fn enabled(&self, _: &log::Metadata) -> bool {
        true
    }
    fn log(&self, record: &log::Record) {
        let version = match record.module_path() {
            Some("logger") => 2,
            Some("fmu") => 3,
            _ => return,
        };
        FMU_LOG.lock().unwrap().push((version, record.level(), record.target().to_string(), record.args().to_string()));
    }
    fn flush(&self) {}
}

pub fn install_logger() {
    static ONCE: std::sync::Once = std::sync::Once::new();
    ONCE.call_once(|| {
        log::set_logger(&Recorder).expect("no other logger");
        log::set_max_level(log::LevelFilter::Trace);
    });
}

/// The lines logged so far through FMI `version`.
pub fn logged(version: u8) -> Vec<(log::Level, String, String)> {
    FMU_LOG.lock().unwrap().iter().filter(|l| l.0 == version).map(|(_, level, source, message)| (*level, source.clone(), message.clone())).collect()
}

/// Panics, with the log, unless an FMI call returned OK (not Warning).
pub fn ok<R: std::fmt::Debug, E: std::fmt::Debug>(result: Result<R, E>, what: &str) {
    let text = format!("{result:?}");
    if text != "Ok(OK)" {
        panic!("{what}: {text}; the FMUs logged {:?}", FMU_LOG.lock().unwrap());
    }
}

/// `target/fmu` (FMI 2.0 archives; the FMI 3.0 ones in `fmi3/` below it).
pub fn fmu_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).parent().unwrap().join("target").join("fmu")
}

/// A value passed along a connection.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Value {
    Real(f64),
    Boolean(bool),
}

/// One FMU, imported and instantiated, addressed by variable names; every call must
/// return OK.
pub trait Component {
    fn name(&self) -> &'static str;
    fn is_boolean(&self, variable: &str) -> bool;
    fn get_real(&mut self, variable: &str) -> f64;
    fn set_real(&mut self, variable: &str, value: f64);
    /// An Integer, or an Enumeration (FMI 3.0 sets those as Int64).
    fn set_integer(&mut self, variable: &str, value: i32);
    fn get_boolean(&mut self, variable: &str) -> bool;
    fn set_boolean(&mut self, variable: &str, value: bool);
    /// From t = 0, with this stop time.
    fn enter_initialization_mode(&mut self, stop: f64);
    fn exit_initialization_mode(&mut self);
    fn do_step(&mut self, time: f64, step: f64);
    fn terminate(&mut self);

    /// A connected variable's value, Real or Boolean.
    fn get_value(&mut self, variable: &str) -> Value {
        if self.is_boolean(variable) {
            Value::Boolean(self.get_boolean(variable))
        } else {
            Value::Real(self.get_real(variable))
        }
    }

    fn set_value(&mut self, variable: &str, value: Value) {
        match value {
            Value::Real(x) => self.set_real(variable, x),
            Value::Boolean(b) => self.set_boolean(variable, b),
        }
    }
}
