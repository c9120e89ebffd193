//! The heading control system as a system of four FMUs: NomotoShip, two GyroCompass
//! instances measuring its heading and rate of turn, and LadrcAutopilot steering on them
//! (primary gyro, second gyro for the heading monitor and changeover, the primary's
//! rate of turn). The scenario is the paper's (Li, Cao, Li 2018, section 6.3: calm
//! water, full load 12.8 m, 1 rad setpoint step, 600 s); its components, connections
//! and parameter values are checked against the packaged model descriptions. `ssp` and
//! `osp` write it in the SSP 1.0 and the OSP formats.

use fmi2_description::{BaseType, Causality, ModelDescription};

/// Start time, stop time and the fixed communication step of the scenario [s]. The
/// step is a tenth of the autopilot's and the gyros' 0.1 s sample period and the
/// ship's internal step: libcosim and fmpy.ssp are Jacobi masters, which hand each
/// FMU the outputs of the previous step (ship -> gyro -> autopilot -> ship: three
/// steps round the loop); at 0.01 s that keeps the heading within hundredths of a
/// degree of a Gauss-Seidel master's.
pub const START_TIME: f64 = 0.0;
pub const STOP_TIME: f64 = 600.0;
pub const STEP_SIZE: f64 = 0.01;

/// The system's name, also the `.ssp` file stem and the OSP folder's name.
pub const SYSTEM_NAME: &str = "HeadingControl";

/// (instance name, modelIdentifier = FMU file stem).
pub const COMPONENTS: [(&str, &str); 4] =
    [("ship", "NomotoShip"), ("gyro1", "GyroCompass"), ("gyro2", "GyroCompass"), ("autopilot", "LadrcAutopilot")];

/// The order in which a Gauss-Seidel master steps the components, each on the newest
/// outputs of the others: the sensors on the ship's present state, the autopilot on
/// the sensors' new values, the ship on the new command (as `shipcosim.heading_system`
/// and importer-check's rust-fmi master do). Jacobi masters (libcosim, fmpy.ssp) step
/// them all on the values of the last exchange.
pub const GAUSS_SEIDEL_ORDER: [&str; 4] = ["gyro1", "gyro2", "autopilot", "ship"];

/// (output instance, output variable, input instance, input variable). Real and
/// Boolean (the sensors' status flags) connections; NomotoShip has no speed output, so
/// the gyros' `speed` input stays at its start (15 kn), which their speed-error
/// correction (on by default) makes irrelevant.
///
/// gyro1.headingValid is NOT connected to autopilot.headingValid, which stays at its
/// start, true: fmpy.ssp (0.3.32) starts every connector at 0.0 and sets each input
/// connector from it before the first step, so the autopilot would take its primary
/// heading as flagged invalid for the first 0.01 s, drop to no heading, and come back
/// with a bumpless re-engagement (the setpoint approached from the present heading over
/// 30 s): 10 deg behind libcosim in the turn. The other flags start false in the
/// autopilot and are false in fmpy.ssp's first step too, so they are connected; libcosim
/// takes all three, and takes gyro1.headingValid as well (tests/test_importers.py runs
/// a copy with it in libcosim and in fmpy.ssp and shows the difference). The price: a
/// gyro1 `invalid` fault does not reach the autopilot through these files (a frozen,
/// jumping or drifting gyro1 still does, through its heading).
pub const CONNECTIONS: [(&str, &str, &str, &str); 11] = [
    ("ship", "heading", "gyro1", "trueHeading"),
    ("ship", "yawRate", "gyro1", "yawRate"),
    ("ship", "heading", "gyro2", "trueHeading"),
    ("ship", "yawRate", "gyro2", "yawRate"),
    ("gyro1", "heading", "autopilot", "heading"),
    ("gyro1", "rateOfTurn", "autopilot", "rateOfTurn"),
    ("gyro1", "rateOfTurnValid", "autopilot", "rateOfTurnValid"),
    ("gyro2", "heading", "autopilot", "secondHeading"),
    ("gyro2", "headingValid", "autopilot", "secondHeadingValid"),
    ("ship", "rudderAngle", "autopilot", "rudderAngle"),
    ("autopilot", "rudderCommand", "ship", "rudderCommand"),
];

/// A parameter (or input start) value, as written into the system files.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Value {
    Real(f64),
    /// For Integer (and Enumeration) variables: the gyros' noise seeds.
    Integer(i32),
}

const DEG: f64 = std::f64::consts::PI / 180.0;

/// (instance, variable, value): the paper's scenario, and two gyros that differ. The
/// autopilot values are its defaults too; they are written out so that the system file
/// says what it runs.
///
/// The ship's `loadingCondition` is left at its default, 9 = full load 12.8 m, the
/// scenario's: it is an FMI 2.0 Enumeration, and libcosim ignores Enumeration
/// variables altogether ("FMI 2.0 Enumeration variable type not supported"), so an
/// initial value for it makes libcosim refuse an OSP configuration ("No such variable")
/// and warn on an SSP. For the same reason the gyros' `fault` (an Enumeration) is not
/// set: none.
///
/// The gyros (as `shipcosim.heading_system`'s PRIMARY_GYRO and SECOND_GYRO): gyro1 with
/// 0.05 deg of heading noise and 0.01 deg/s of rate noise (seed 11), gyro2 noisier
/// (0.1 deg, 0.02 deg/s, seed 23) and 0.5 s late; both sample at 10 Hz with 0.1 deg
/// resolution and a 0.05 s follow-up lag (their defaults). The autopilot's heading
/// monitor compares the two (its limit, 5 deg by default, is widened in a turn by 2 s
/// of the rate of turn, which covers gyro2's latency); it steers on gyro1 and keeps
/// gyro2 for a changeover.
pub const PARAMETERS: [(&str, &str, Value); 14] = [
    ("ship", "significantWaveHeight", Value::Real(0.0)),
    ("gyro1", "headingNoise", Value::Real(0.05 * DEG)),
    ("gyro1", "rateNoise", Value::Real(0.01 * DEG)),
    ("gyro1", "seed", Value::Integer(11)),
    ("gyro2", "headingNoise", Value::Real(0.1 * DEG)),
    ("gyro2", "rateNoise", Value::Real(0.02 * DEG)),
    ("gyro2", "latency", Value::Real(0.5)),
    ("gyro2", "seed", Value::Integer(23)),
    ("autopilot", "headingSetpoint", Value::Real(1.0)),
    ("autopilot", "observerBandwidth", Value::Real(0.3)),
    ("autopilot", "controlBandwidth", Value::Real(0.04)),
    ("autopilot", "controlGain", Value::Real(0.00065)),
    ("autopilot", "servoRateLimit", Value::Real(0.05)),
    ("autopilot", "servoGain", Value::Real(20.0)),
];

/// The packaged model descriptions of the components, by instance name.
pub struct System<'a> {
    pub descriptions: Vec<(&'static str, &'static str, &'a ModelDescription)>,
}

impl<'a> System<'a> {
    /// Pairs each component with its description (given by modelIdentifier) and checks
    /// every connection and parameter against them.
    pub fn new(by_identifier: &[&'a ModelDescription]) -> Result<Self, String> {
        let mut descriptions = Vec::new();
        for (instance, identifier) in COMPONENTS {
            let d = by_identifier
                .iter()
                .find(|d| d.model_identifier == identifier)
                .ok_or_else(|| format!("no model description for {identifier}"))?;
            descriptions.push((instance, identifier, *d));
        }
        let system = Self { descriptions };
        system.check()?;
        Ok(system)
    }

    pub fn description(&self, instance: &str) -> &'a ModelDescription {
        self.descriptions.iter().find(|(i, _, _)| *i == instance).map(|(_, _, d)| *d).expect("known instance")
    }

    fn variable(&self, instance: &str, name: &str) -> Result<&'a fmi2_description::Variable, String> {
        self.description(instance)
            .by_name(name)
            .ok_or_else(|| format!("{instance} ({}) has no variable '{name}'", self.description(instance).model_identifier))
    }

    /// The variables a connector is made for: every connected one, in connection order
    /// (outputs and inputs of each component).
    pub fn connectors(&self, instance: &str) -> Vec<&'a fmi2_description::Variable> {
        let mut names: Vec<&str> = Vec::new();
        for (oi, ov, ii, iv) in CONNECTIONS {
            for (i, v) in [(oi, ov), (ii, iv)] {
                if i == instance && !names.contains(&v) {
                    names.push(v);
                }
            }
        }
        names.iter().map(|n| self.variable(instance, n).expect("checked")).collect()
    }

    /// An output to an input of the same type (Real or Boolean) and unit.
    fn check_connection(&self, (oi, ov, ii, iv): (&str, &str, &str, &str)) -> Result<(), String> {
        let (o, i) = (self.variable(oi, ov)?, self.variable(ii, iv)?);
        if o.causality != Causality::Output || i.causality != Causality::Input {
            return Err(format!("connection {oi}.{ov} -> {ii}.{iv} is not output -> input"));
        }
        if !matches!(o.base_type, BaseType::Real | BaseType::Boolean) || o.base_type != i.base_type || o.unit != i.unit {
            return Err(format!("connection {oi}.{ov} -> {ii}.{iv}: types or units differ"));
        }
        Ok(())
    }

    /// The components' distinct modelIdentifiers, in order of first use: one FMU file each.
    pub fn model_identifiers() -> Vec<&'static str> {
        let mut identifiers: Vec<&'static str> = Vec::new();
        for (_, identifier) in COMPONENTS {
            if !identifiers.contains(&identifier) {
                identifiers.push(identifier);
            }
        }
        identifiers
    }

    fn check(&self) -> Result<(), String> {
        for connection in CONNECTIONS {
            self.check_connection(connection)?;
        }
        for (instance, name, value) in PARAMETERS {
            let v = self.variable(instance, name)?;
            if !matches!(v.causality, Causality::Parameter | Causality::Input) {
                return Err(format!("{instance}.{name} is neither a parameter nor an input"));
            }
            let (ok, x) = match (value, v.base_type) {
                (Value::Real(x), BaseType::Real) => (true, x),
                (Value::Integer(i), BaseType::Integer | BaseType::Enumeration) => (true, f64::from(i)),
                _ => (false, 0.0),
            };
            if !ok {
                return Err(format!("{instance}.{name}: value {value:?} does not fit type {:?}", v.base_type));
            }
            if v.min.is_some_and(|m| x < m) || v.max.is_some_and(|m| x > m) {
                return Err(format!("{instance}.{name} = {x} is out of its range"));
            }
        }
        Ok(())
    }
}

/// A real number as XML text that reads back to the same f64.
pub fn real(x: f64) -> String {
    format!("{x:?}")
}

/// Escapes text for an XML attribute.
pub fn attr(text: &str) -> String {
    text.replace('&', "&amp;").replace('<', "&lt;").replace('>', "&gt;").replace('"', "&quot;")
}

#[cfg(test)]
pub mod tests {
    use super::*;

    /// The packaged model descriptions (one per FMU), from the templates.
    pub fn descriptions() -> Vec<ModelDescription> {
        let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).parent().unwrap();
        System::model_identifiers()
            .iter()
            .map(|id| {
                let template = fmi2_description::declaration::template(root, id).unwrap();
                let mut description = fmi2_description::parse(&template).unwrap();
                description.guid = fmi2_description::guid_of_template(&template);
                description
            })
            .collect()
    }

    #[test]
    fn the_scenario_fits_the_model_descriptions() {
        let d = descriptions();
        let system = System::new(&d.iter().collect::<Vec<_>>()).unwrap();
        let names: Vec<_> = system.connectors("ship").iter().map(|v| v.name.as_str()).collect();
        assert_eq!(names, ["heading", "yawRate", "rudderAngle", "rudderCommand"]);
        let names: Vec<_> = system.connectors("autopilot").iter().map(|v| v.name.as_str()).collect();
        assert_eq!(
            names,
            ["heading", "rateOfTurn", "rateOfTurnValid", "secondHeading", "secondHeadingValid", "rudderAngle", "rudderCommand"]
        );
        let names: Vec<_> = system.connectors("gyro2").iter().map(|v| v.name.as_str()).collect();
        assert_eq!(names, ["trueHeading", "yawRate", "heading", "headingValid"]);
    }

    #[test]
    fn the_gauss_seidel_order_holds_every_component_once() {
        let mut order = GAUSS_SEIDEL_ORDER.to_vec();
        order.sort_unstable();
        let mut instances: Vec<_> = COMPONENTS.iter().map(|(i, _)| *i).collect();
        instances.sort_unstable();
        assert_eq!(order, instances);
    }

    #[test]
    fn a_connection_of_different_types_is_refused() {
        let d = descriptions();
        let system = System::new(&d.iter().collect::<Vec<_>>()).unwrap();
        // The connection left out (see CONNECTIONS) is a valid one.
        assert!(system.check_connection(("gyro1", "headingValid", "autopilot", "headingValid")).is_ok());
        let refused = system.check_connection(("gyro1", "heading", "autopilot", "headingValid")).unwrap_err();
        assert!(refused.contains("types or units differ"), "{refused}");
        assert!(system.check_connection(("gyro1", "rateOfTurn", "autopilot", "heading")).is_err());
        assert!(system.check_connection(("gyro1", "headingValid", "autopilot", "rateOfTurnValid")).is_ok());
    }

    #[test]
    fn reals_read_back_exactly() {
        for x in [0.00065, 0.1, 1.0, 600.0, 0.6108652381980153] {
            assert_eq!(real(x).parse::<f64>().unwrap(), x);
        }
    }
}
