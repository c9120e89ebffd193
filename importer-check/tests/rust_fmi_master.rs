//! The heading control system of the system files (NomotoShip, two GyroCompass
//! instances, LadrcAutopilot; the paper's scenario: calm water, full load, 1 rad step,
//! 600 s) with the Rust `fmi` crate (rust-fmi) as the importer: it unpacks the packaged
//! `target/fmu/*.fmu`, loads their binaries and drives them as a co-simulation master.
//! The components and connections are those the system files are written from
//! (`system_files::system`), the scenario (step, stop time, initial values) is read from
//! `target/fmu/HeadingControl/OspSystemStructure.xml`, so that it runs what the system
//! files say.
//!
//! Each FMU is imported twice, as its FMI 2.0 archive `target/fmu/<model>.fmu` and as
//! its FMI 3.0 archive `target/fmu/fmi3/<model>.fmu` (rust-fmi's `fmi3` feature), and the
//! same master runs both: the FMI 3.0 system must give the FMI 2.0 trajectory bit for
//! bit (one binary, one model, serves both archives).
//!
//! Two master algorithms: Gauss-Seidel (in `GAUSS_SEIDEL_ORDER`: the gyros on the
//! ship's present outputs, the autopilot on the gyros' new ones, the ship on the new
//! command, as `shipcosim.heading_system` does) and Jacobi (all step on the values of
//! the last exchange, as libcosim and fmpy.ssp do). Before the first step every
//! connected input is given its source's initial output (as libcosim's initialization
//! does). Each writes its trajectory to `target/importer-check/rust-fmi-<algorithm>.csv` (FMI
//! 2.0) and `rust-fmi3-<algorithm>.csv` (FMI 3.0); tests/test_importers.py compares them
//! with the other importers. Every FMI call must
//! return OK (not Warning), and the FMUs must log nothing but OK-status lines.
//!
//! Needs the FMUs: `cargo run --release -p build-fmu` first (tests/run.sh does).

mod importers;

use fmi::fmi2::instance::Common as _;
use fmi::fmi3::GetSet as _;
use importers::fmi2::Fmi2Component;
use importers::fmi3::Fmi3Component;
use importers::{fmu_dir, install_logger, logged, Component, Value};
use std::path::PathBuf;
use system_files::system::{COMPONENTS, CONNECTIONS, GAUSS_SEIDEL_ORDER};

/// An initial value of the OSP system structure.
#[derive(Clone, Copy, Debug)]
enum Initial {
    Real(f64),
    Integer(i32),
}

/// What the OSP system structure says: base step, end time and, per simulator, the
/// initial values.
struct Scenario {
    step: f64,
    stop: f64,
    initial_values: Vec<(String, String, Initial)>,
    connections: usize,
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
            let text = attribute(initial, "value");
            let value = if initial.contains("<Real ") {
                Initial::Real(text.parse().unwrap())
            } else if initial.contains("<Integer ") {
                Initial::Integer(text.parse().unwrap())
            } else {
                panic!("{name}.{variable}: only Real and Integer initial values are expected")
            };
            initial_values.push((name.clone(), variable, value));
        }
    }
    Scenario {
        step: element_text(&xml, "BaseStepSize").parse().unwrap(),
        stop: element_text(&xml, "EndTime").parse().unwrap(),
        initial_values,
        connections: xml.matches("<VariableGroupConnection>").count() + xml.matches("<VariableConnection>").count(),
    }
}

/// Initialization from t = 0: the scenario's initial values of this component, then
/// `inputs` (its connected inputs).
fn initialize(component: &mut dyn Component, scenario: &Scenario, inputs: &[(&str, Value)]) {
    component.enter_initialization_mode(scenario.stop);
    let name = component.name();
    for (_, variable, value) in scenario.initial_values.iter().filter(|(s, _, _)| s == name) {
        match *value {
            Initial::Real(x) => component.set_real(variable, x),
            Initial::Integer(i) => component.set_integer(variable, i),
        }
    }
    for (variable, value) in inputs {
        component.set_value(variable, *value);
    }
    component.exit_initialization_mode();
}

/// Which archives the system is made of.
#[derive(Clone, Copy, PartialEq, Debug)]
enum Version {
    Fmi2,
    Fmi3,
}

fn import(version: Version, model: &str, instance: &'static str) -> Box<dyn Component> {
    match version {
        Version::Fmi2 => Box::new(Fmi2Component::new(model, instance)),
        Version::Fmi3 => Box::new(Fmi3Component::new(model, instance)),
    }
}

#[derive(Clone, Copy, PartialEq, Debug)]
enum Algorithm {
    GaussSeidel,
    Jacobi,
}

/// The system's components, instantiated, by instance name.
struct System {
    slaves: Vec<Box<dyn Component>>,
}

impl System {
    fn slave(&mut self, instance: &str) -> &mut dyn Component {
        self.slaves.iter_mut().map(|s| s.as_mut()).find(|s| s.name() == instance).unwrap_or_else(|| panic!("no component {instance}"))
    }

    /// The values of the connections ending at `instance`, from their sources now.
    fn inputs_of(&mut self, instance: &str) -> Vec<(&'static str, Value)> {
        CONNECTIONS
            .iter()
            .filter(|(_, _, ii, _)| *ii == instance)
            .map(|(oi, ov, _, iv)| (*iv, self.slave(oi).get_value(ov)))
            .collect()
    }
}

/// Runs the system; returns rows (time, ship heading, ship rudderAngle, autopilot
/// rudderCommand).
fn run(scenario: &Scenario, algorithm: Algorithm, version: Version) -> Vec<[f64; 4]> {
    let mut system = System { slaves: COMPONENTS.iter().map(|(instance, model)| import(version, model, instance)).collect() };
    // Initialized in Gauss-Seidel order after the ship (whose one input, the command,
    // starts at its start value): each component's connected inputs start at its
    // sources' initial outputs (bumpless start), as libcosim's initialization gives them.
    initialize(system.slave("ship"), scenario, &[]);
    for instance in GAUSS_SEIDEL_ORDER.iter().filter(|i| **i != "ship") {
        let inputs: Vec<_> = CONNECTIONS
            .iter()
            .filter(|(oi, _, ii, _)| ii == instance && *oi != "autopilot")
            .map(|(oi, ov, _, iv)| (*iv, system.slave(oi).get_value(ov)))
            .collect();
        initialize(system.slave(instance), scenario, &inputs);
    }
    let steps = (scenario.stop / scenario.step).round() as usize;
    let row = |system: &mut System, t: f64| {
        let ship = system.slave("ship");
        let (heading, rudder) = (ship.get_real("heading"), ship.get_real("rudderAngle"));
        [t, heading, rudder, system.slave("autopilot").get_real("rudderCommand")]
    };
    let mut rows = vec![row(&mut system, 0.0)];
    for k in 0..steps {
        let t = k as f64 * scenario.step;
        match algorithm {
            Algorithm::GaussSeidel => {
                for instance in GAUSS_SEIDEL_ORDER {
                    for (variable, value) in system.inputs_of(instance) {
                        system.slave(instance).set_value(variable, value);
                    }
                    system.slave(instance).do_step(t, scenario.step);
                }
            }
            Algorithm::Jacobi => {
                let exchange: Vec<_> = COMPONENTS.iter().map(|(instance, _)| (*instance, system.inputs_of(instance))).collect();
                for (instance, inputs) in exchange {
                    for (variable, value) in inputs {
                        system.slave(instance).set_value(variable, value);
                    }
                }
                for slave in &mut system.slaves {
                    slave.do_step(t, scenario.step);
                }
            }
        }
        rows.push(row(&mut system, (k + 1) as f64 * scenario.step));
    }
    for mut slave in system.slaves {
        slave.terminate();
    }
    rows
}

fn write_csv(rows: &[[f64; 4]], algorithm: Algorithm, version: Version) -> PathBuf {
    let dir = fmu_dir().parent().unwrap().join("importer-check");
    std::fs::create_dir_all(&dir).unwrap();
    let importer = match version {
        Version::Fmi2 => "rust-fmi",
        Version::Fmi3 => "rust-fmi3",
    };
    let file = match algorithm {
        Algorithm::GaussSeidel => format!("{importer}-gauss-seidel.csv"),
        Algorithm::Jacobi => format!("{importer}-jacobi.csv"),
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
fn rust_fmi_runs_the_heading_control_system_cleanly_through_fmi_2_and_3_with_both_master_algorithms() {
    install_logger();
    let scenario = read_scenario();
    assert!(scenario.step > 0.0 && scenario.stop > 0.0);
    // The OSP file is the one written from these connections (not a stale one).
    assert_eq!(scenario.connections, CONNECTIONS.len(), "OspSystemStructure.xml is stale: run build-fmu");
    for algorithm in [Algorithm::GaussSeidel, Algorithm::Jacobi] {
        let rows = run(&scenario, algorithm, Version::Fmi2);
        let last = rows.last().unwrap();
        assert!((last[0] - scenario.stop).abs() < 1e-9);
        // The turn completes: within 0.1 deg of the 1 rad setpoint at 600 s.
        assert!((last[1] - 1.0).abs() < 0.1f64.to_radians(), "{algorithm:?}: heading {} at {} s", last[1], last[0]);
        // The rudder stays within its 35 deg limit.
        assert!(rows.iter().all(|r| r[2].abs() <= 35f64.to_radians() + 1e-12));
        let path = write_csv(&rows, algorithm, Version::Fmi2);
        println!("{algorithm:?}, FMI 2.0: {} rows -> {}", rows.len(), path.display());
        // The FMI 3.0 archives hold the same binaries: the same trajectory, bit for bit.
        let rows3 = run(&scenario, algorithm, Version::Fmi3);
        assert_eq!(rows3.len(), rows.len());
        for (r3, r2) in rows3.iter().zip(&rows) {
            assert_eq!(r3.map(f64::to_bits), r2.map(f64::to_bits), "{algorithm:?}: FMI 3.0 {r3:?}, FMI 2.0 {r2:?}");
        }
        let path = write_csv(&rows3, algorithm, Version::Fmi3);
        println!("{algorithm:?}, FMI 3.0: the FMI 2.0 trajectory bit for bit -> {}", path.display());
    }
    let ours = |instance: &String| COMPONENTS.iter().any(|(i, _)| i == instance);
    let log2 = logged(2);
    let bad: Vec<_> = log2.iter().filter(|(level, instance, _)| ours(instance) && *level != log::Level::Info).collect();
    assert!(bad.is_empty(), "the FMI 2.0 FMUs logged warnings or errors under rust-fmi: {bad:?}");
    // Only the error and warning categories are on: a clean FMI 3.0 run logs nothing.
    let log3 = logged(3);
    assert!(log3.is_empty(), "the FMI 3.0 FMUs logged under rust-fmi: {log3:?}");
    println!("FMU log lines under rust-fmi: {} (FMI 2.0), none (FMI 3.0)", log2.len());

    // An out-of-range parameter through FMI 3.0: the FMU refuses it and says why in
    // logStatusError, and the recorder receives it, so the clean-run check is not blind.
    let mut probe = Fmi3Component::new("LadrcAutopilot", "probe3");
    let (vr, _) = probe.variable("observerBandwidth");
    probe.enter_initialization_mode(scenario.stop);
    assert!(probe.instance().set_float64(&[vr], &[-1.0]).is_err());
    assert_error_logged(3, "logStatusError", "observerBandwidth");
}

/// Through FMI `version`, an error line from `source` (instance or category) naming
/// `word` was logged.
fn assert_error_logged(version: u8, source: &str, word: &str) {
    let log = logged(version);
    let found = log.iter().any(|(level, from, message)| *level == log::Level::Error && from == source && message.contains(word));
    assert!(found, "no error from {source} naming {word} in {log:?}");
}

#[test]
fn the_log_capture_sees_an_fmu_error() {
    // An out-of-range parameter: the FMU refuses it and says why, and the recorder
    // above receives it, so the clean-run check is not blind.
    install_logger();
    let mut probe = Fmi2Component::new("LadrcAutopilot", "probe");
    let vr = probe.vr("observerBandwidth");
    probe.enter_initialization_mode(600.0);
    assert!(probe.instance().set_real(&[vr], &[-1.0]).is_err());
    assert_error_logged(2, "probe", "observerBandwidth");
}
