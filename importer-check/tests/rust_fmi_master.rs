//! The paper's closed loop (calm water, full load, 1 rad step, 600 s) with the Rust
//! `fmi` crate (rust-fmi) as the importer: it unpacks the packaged `target/fmu/*.fmu`,
//! loads their binaries and drives them as a co-simulation master, with the scenario
//! (step, stop time, initial values) read from `target/fmu/HeadingControl/
//! OspSystemStructure.xml` so that it runs what the system files say.
//!
//! Two master algorithms: Gauss-Seidel (autopilot, then ship with the new command, as
//! `shipcosim.closed_loop` does) and Jacobi (both step on the values of the last
//! exchange, as libcosim and fmpy.ssp do). Each writes its trajectory to
//! `target/importer-check/rust-fmi-<algorithm>.csv`; tests/test_importers.py compares
//! them with the other importers. Every FMI call must return OK (not Warning), and the
//! FMUs must log nothing but OK-status lines.
//!
//! Needs the FMUs: `cargo run --release -p build-fmu` first (tests/run.sh does).

use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common, InstanceCS};
use fmi::fmi2::Fmi2Res;
use fmi::traits::{FmiImport, FmiInstance};
use std::path::{Path, PathBuf};
use std::sync::Mutex;

/// Every line the FMUs logged (the fmi crate forwards them to the `log` crate with
/// module path "logger" and the instance name as target): (level, instance, message).
static FMU_LOG: Mutex<Vec<(log::Level, String, String)>> = Mutex::new(Vec::new());

struct Recorder;

impl log::Log for Recorder {
    fn enabled(&self, _: &log::Metadata) -> bool {
        true
    }
    fn log(&self, record: &log::Record) {
        if record.module_path() == Some("logger") {
            FMU_LOG.lock().unwrap().push((record.level(), record.target().to_string(), record.args().to_string()));
        }
    }
    fn flush(&self) {}
}

fn install_logger() {
    static ONCE: std::sync::Once = std::sync::Once::new();
    ONCE.call_once(|| {
        log::set_logger(&Recorder).expect("no other logger");
        log::set_max_level(log::LevelFilter::Trace);
    });
}

fn fmu_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).parent().unwrap().join("target").join("fmu")
}

/// What the OSP system structure says: base step, end time and, per simulator, the
/// real initial values.
struct Scenario {
    step: f64,
    stop: f64,
    initial_values: Vec<(String, String, f64)>,
}

fn element_text<'a>(xml: &'a str, tag: &str) -> &'a str {
    let open = format!("<{tag}>");
    let start = xml.find(&open).unwrap_or_else(|| panic!("no <{tag}> in OspSystemStructure.xml")) + open.len();
    let end = xml[start..].find('<').unwrap() + start;
    xml[start..end].trim()
}

/// The value of attribute `name` in `element`, the text after an element's name.
fn attribute(element: &str, name: &str) -> String {
    let element = format!(" {element}");
    let key = format!(" {name}=\"");
    let start = element.find(&key).unwrap_or_else(|| panic!("no {name} in {element}")) + key.len();
    let end = element[start..].find('"').unwrap() + start;
    element[start..end].to_string()
}

fn read_scenario() -> Scenario {
    let path = fmu_dir().join("HeadingControl").join("OspSystemStructure.xml");
    let xml = std::fs::read_to_string(&path)
        .unwrap_or_else(|e| panic!("{}: {e}; run `cargo run --release -p build-fmu` first", path.display()));
    let mut initial_values = Vec::new();
    for simulator in xml.split("<Simulator ").skip(1) {
        let name = attribute(simulator, "name");
        let body = &simulator[..simulator.find("</Simulator>").unwrap_or(simulator.len())];
        for initial in body.split("<InitialValue ").skip(1) {
            let variable = attribute(initial, "variable");
            assert!(initial.contains("<Real "), "{name}.{variable}: only Real initial values are expected");
            let value = attribute(initial, "value").parse().unwrap();
            initial_values.push((name.clone(), variable, value));
        }
    }
    Scenario {
        step: element_text(&xml, "BaseStepSize").parse().unwrap(),
        stop: element_text(&xml, "EndTime").parse().unwrap(),
        initial_values,
    }
}

/// One FMU, imported and instantiated, addressed by variable names.
struct Slave {
    name: &'static str,
    import: Fmi2Import,
    instance: InstanceCS,
}

fn ok(result: Result<Fmi2Res, fmi::fmi2::Fmi2Error>, what: &str) {
    match result {
        Ok(Fmi2Res::OK) => {}
        other => panic!("{what}: {other:?}; the FMUs logged {:?}", FMU_LOG.lock().unwrap()),
    }
}

impl Slave {
    fn new(model: &str, name: &'static str) -> Self {
        let path = fmu_dir().join(format!("{model}.fmu"));
        assert!(path.is_file(), "{} is missing: run `cargo run --release -p build-fmu` first", path.display());
        let import: Fmi2Import = fmi::import::from_path(&path).expect("rust-fmi imports the FMU");
        let instance = import.instantiate_cs(name, false, false).expect("rust-fmi instantiates it");
        Self { name, import, instance }
    }

    fn vr(&self, variable: &str) -> u32 {
        self.import
            .model_description()
            .model_variable_by_name(variable)
            .unwrap_or_else(|_| panic!("{} has no variable '{variable}'", self.name))
            .value_reference
    }

    fn set(&mut self, variable: &str, value: f64) {
        let vr = self.vr(variable);
        let what = format!("{}.set_real({variable})", self.name);
        ok(self.instance.set_real(&[vr], &[value]), &what);
    }

    fn get(&mut self, variable: &str) -> f64 {
        let vr = self.vr(variable);
        let mut value = [f64::NAN];
        let what = format!("{}.get_real({variable})", self.name);
        ok(self.instance.get_real(&[vr], &mut value), &what);
        value[0]
    }

    fn initialize(&mut self, scenario: &Scenario, inputs: &[(&str, f64)]) {
        ok(FmiInstance::enter_initialization_mode(&mut self.instance, None, 0.0, Some(scenario.stop)), "enter init");
        let name = self.name;
        for (_, variable, value) in scenario.initial_values.iter().filter(|(s, _, _)| s == name) {
            self.set(variable, *value);
        }
        for (variable, value) in inputs {
            self.set(variable, *value);
        }
        ok(FmiInstance::exit_initialization_mode(&mut self.instance), "exit init");
    }

    fn step(&mut self, time: f64, step: f64) {
        let what = format!("{}.do_step({time})", self.name);
        ok(self.instance.do_step(time, step, true), &what);
    }

    fn finish(mut self) {
        ok(FmiInstance::terminate(&mut self.instance), "terminate");
    }
}

#[derive(Clone, Copy, PartialEq, Debug)]
enum Algorithm {
    GaussSeidel,
    Jacobi,
}

/// Runs the loop; returns rows (time, heading, rudderAngle, rudderCommand).
fn run(scenario: &Scenario, algorithm: Algorithm) -> Vec<[f64; 4]> {
    let mut ship = Slave::new("NomotoShip", "ship");
    let mut autopilot = Slave::new("LadrcAutopilot", "autopilot");
    ship.initialize(scenario, &[]);
    // Bumpless start: the autopilot starts from the ship's initial outputs.
    let (heading, rudder) = (ship.get("heading"), ship.get("rudderAngle"));
    autopilot.initialize(scenario, &[("heading", heading), ("rudderAngle", rudder)]);
    let steps = (scenario.stop / scenario.step).round() as usize;
    let mut rows = vec![[0.0, heading, rudder, autopilot.get("rudderCommand")]];
    for k in 0..steps {
        let t = k as f64 * scenario.step;
        let (heading, rudder) = (ship.get("heading"), ship.get("rudderAngle"));
        let held_command = autopilot.get("rudderCommand");
        autopilot.set("heading", heading);
        autopilot.set("rudderAngle", rudder);
        if algorithm == Algorithm::Jacobi {
            ship.set("rudderCommand", held_command);
        }
        autopilot.step(t, scenario.step);
        if algorithm == Algorithm::GaussSeidel {
            let command = autopilot.get("rudderCommand");
            ship.set("rudderCommand", command);
        }
        ship.step(t, scenario.step);
        rows.push([(k + 1) as f64 * scenario.step, ship.get("heading"), ship.get("rudderAngle"), autopilot.get("rudderCommand")]);
    }
    ship.finish();
    autopilot.finish();
    rows
}

fn write_csv(rows: &[[f64; 4]], algorithm: Algorithm) -> PathBuf {
    let dir = fmu_dir().parent().unwrap().join("importer-check");
    std::fs::create_dir_all(&dir).unwrap();
    let file = match algorithm {
        Algorithm::GaussSeidel => "rust-fmi-gauss-seidel.csv",
        Algorithm::Jacobi => "rust-fmi-jacobi.csv",
    };
    let mut text = String::from("time,heading,rudderAngle,rudderCommand\n");
    for r in rows {
        text.push_str(&format!("{:?},{:?},{:?},{:?}\n", r[0], r[1], r[2], r[3]));
    }
    let path = dir.join(file);
    std::fs::write(&path, text).unwrap();
    path
}

#[test]
fn rust_fmi_runs_the_paper_loop_cleanly_with_both_master_algorithms() {
    install_logger();
    let scenario = read_scenario();
    assert!(scenario.step > 0.0 && scenario.stop > 0.0);
    for algorithm in [Algorithm::GaussSeidel, Algorithm::Jacobi] {
        let rows = run(&scenario, algorithm);
        let last = rows.last().unwrap();
        assert!((last[0] - scenario.stop).abs() < 1e-9);
        // The turn completes: within 0.1 deg of the 1 rad setpoint at 600 s.
        assert!((last[1] - 1.0).abs() < 0.1f64.to_radians(), "{algorithm:?}: heading {} at {} s", last[1], last[0]);
        // The rudder stays within its 35 deg limit.
        assert!(rows.iter().all(|r| r[2].abs() <= 35f64.to_radians() + 1e-12));
        let path = write_csv(&rows, algorithm);
        println!("{algorithm:?}: {} rows -> {}", rows.len(), path.display());
    }
    let log = FMU_LOG.lock().unwrap();
    let ours = |instance: &String| instance == "ship" || instance == "autopilot";
    let bad: Vec<_> = log.iter().filter(|(level, instance, _)| ours(instance) && *level != log::Level::Info).collect();
    assert!(bad.is_empty(), "the FMUs logged warnings or errors under rust-fmi: {bad:?}");
    println!("FMU log lines under rust-fmi: {}", log.len());
}

#[test]
fn the_log_capture_sees_an_fmu_error() {
    // An out-of-range parameter: the FMU refuses it and says why, and the recorder
    // above receives it, so the clean-run check is not blind.
    install_logger();
    let mut probe = Slave::new("LadrcAutopilot", "probe");
    let vr = probe.vr("observerBandwidth");
    ok(FmiInstance::enter_initialization_mode(&mut probe.instance, None, 0.0, None), "enter init");
    assert!(probe.instance.set_real(&[vr], &[-1.0]).is_err());
    let log = FMU_LOG.lock().unwrap();
    assert!(
        log.iter().any(|(level, instance, message)| *level == log::Level::Error && instance == "probe" && message.contains("observerBandwidth")),
        "{log:?}"
    );
}
