//! The FMI face of the autopilot: value references of `LadrcAutopilot.xml` mapped to
//! the fields of `Autopilot`. The export layer does the FMI state machine and checks
//! types, causality, variability, finiteness and min/max before calling these.

use fmi2_export::model::Model;

use crate::autopilot::Autopilot;
use crate::parameters::{Parameters, Rule};
use crate::vr;

/// The parameter field behind a value reference, and its rule.
fn parameter_field(p: &mut Parameters, value_reference: u32) -> Option<(&mut f64, Rule)> {
    use Rule::*;
    Some(match value_reference {
        vr::OBSERVER_BANDWIDTH => (&mut p.observer_bandwidth, Positive),
        vr::CONTROL_BANDWIDTH => (&mut p.control_bandwidth, Positive),
        vr::CONTROL_GAIN => (&mut p.control_gain, Positive),
        vr::SERVO_RATE_LIMIT => (&mut p.servo_rate_limit, Positive),
        vr::SERVO_GAIN => (&mut p.servo_gain, Positive),
        vr::STEERING_TIME_CONSTANT => (&mut p.steering_time_constant, Positive),
        vr::REFERENCE_DAMPING => (&mut p.reference_damping, Positive),
        vr::REFERENCE_NATURAL_FREQUENCY => (&mut p.reference_natural_frequency, Positive),
        vr::RUDDER_LIMIT => (&mut p.rudder_limit, Positive),
        vr::SAMPLE_PERIOD => (&mut p.sample_period, Positive),
        vr::OFF_HEADING_LIMIT => (&mut p.off_heading_limit, Positive),
        vr::OFF_HEADING_DELAY => (&mut p.off_heading_delay, NonNegative),
        _ => return None,
    })
}

impl Model for Autopilot {
    const MODEL_DESCRIPTION: &'static str =
        include_str!("../../model-descriptions/LadrcAutopilot.xml");

    fn new() -> Self {
        Autopilot::new()
    }

    fn get_real(&self, value_reference: u32) -> Option<f64> {
        let i = &self.inputs;
        let o = self.outputs();
        Some(match value_reference {
            vr::HEADING_SETPOINT => i.heading_setpoint,
            vr::HEADING => i.heading,
            vr::RUDDER_ANGLE => i.rudder_angle,
            vr::RUDDER_COMMAND => o.rudder_command,
            vr::RUDDER_DEMAND => o.rudder_demand,
            vr::HEADING_REFERENCE => o.heading_reference,
            vr::HEADING_REFERENCE_RATE => o.heading_reference_rate,
            vr::ESTIMATED_HEADING => o.estimated_heading,
            vr::ESTIMATED_YAW_RATE => o.estimated_yaw_rate,
            vr::ESTIMATED_DISTURBANCE => o.estimated_disturbance,
            vr::HEADING_ERROR => o.heading_error,
            other => {
                let mut parameters = self.parameters().clone();
                return parameter_field(&mut parameters, other).map(|(value, _)| *value);
            }
        })
    }

    fn get_boolean(&self, value_reference: u32) -> Option<bool> {
        let o = self.outputs();
        match value_reference {
            vr::RUDDER_LIMIT_REACHED => Some(o.rudder_limit_reached),
            vr::OFF_HEADING_ALARM => Some(o.off_heading_alarm),
            _ => None,
        }
    }

    fn set_real(&mut self, value_reference: u32, value: f64) -> Result<(), String> {
        match value_reference {
            vr::HEADING_SETPOINT => self.inputs.heading_setpoint = value,
            vr::HEADING => self.inputs.heading = value,
            vr::RUDDER_ANGLE => self.inputs.rudder_angle = value,
            other => {
                let (field, rule) = parameter_field(self.parameters_mut(), other)
                    .ok_or_else(|| format!("value reference {other} is not a settable Real"))?;
                rule.check(value)?;
                *field = value;
            }
        }
        Ok(())
    }

    fn initialize(&mut self, start_time: f64) -> Result<(), String> {
        Autopilot::initialize(self, start_time)
    }

    fn step(&mut self, time: f64, step_size: f64) -> Result<(), String> {
        Autopilot::step(self, time, step_size)
    }
}

#[cfg(test)]
mod tests {
    use fmi2_description::{BaseType, Causality, StartValue, Variability};
    use fmi2_export::model::Model;

    use crate::{vr, Autopilot, Parameters};

    fn description() -> fmi2_description::ModelDescription {
        fmi2_description::parse(<Autopilot as Model>::MODEL_DESCRIPTION).unwrap()
    }

    /// A model as the export layer prepares it: new, then every start value applied.
    fn with_start_values() -> Autopilot {
        let mut model = <Autopilot as Model>::new();
        for v in &description().variables {
            if let Some(StartValue::Real(start)) = v.start {
                model
                    .set_real(v.value_reference, start)
                    .unwrap_or_else(|e| panic!("{}: {e}", v.name));
            }
        }
        model
    }

    #[test]
    fn every_variable_of_the_model_description_is_answered() {
        let d = description();
        assert_eq!(d.model_identifier, crate::MODEL_IDENTIFIER);
        let model = with_start_values();
        for v in &d.variables {
            match v.base_type {
                BaseType::Real => {
                    assert!(model.get_real(v.value_reference).is_some(), "{}", v.name)
                }
                BaseType::Boolean => {
                    assert!(model.get_boolean(v.value_reference).is_some(), "{}", v.name)
                }
                other => panic!("{}: unexpected type {other:?}", v.name),
            }
        }
        let reals = d
            .variables
            .iter()
            .filter(|v| v.base_type == BaseType::Real)
            .count() as u32;
        assert_eq!(reals, 23);
        assert!(model.get_real(reals).is_none() && model.get_boolean(2).is_none());
        // Value references 0.. without gaps in each namespace.
        for base in [BaseType::Real, BaseType::Boolean] {
            let mut refs: Vec<u32> = d
                .variables
                .iter()
                .filter(|v| v.base_type == base)
                .map(|v| v.value_reference)
                .collect();
            refs.sort();
            assert!(
                refs.iter().enumerate().all(|(i, r)| *r == i as u32),
                "{base:?}: {refs:?}"
            );
        }
    }

    #[test]
    fn start_values_are_the_rust_defaults_and_obey_the_rules() {
        assert_eq!(with_start_values().parameters(), &Parameters::default());
        for v in description()
            .variables
            .iter()
            .filter(|v| v.causality == Causality::Parameter)
        {
            let Some(StartValue::Real(start)) = v.start else {
                panic!("{} has no Real start", v.name)
            };
            assert!(
                v.min.is_some_and(|min| min <= start) && v.max.is_some_and(|max| start <= max),
                "{}",
                v.name
            );
            let expected = if v.name == "samplePeriod" {
                Variability::Fixed
            } else {
                Variability::Tunable
            };
            assert_eq!(v.variability, expected, "{}", v.name);
        }
    }

    #[test]
    fn invalid_parameter_values_are_rejected_and_change_nothing() {
        let d = description();
        for v in d
            .variables
            .iter()
            .filter(|v| v.causality == Causality::Parameter)
        {
            let mut model = with_start_values();
            let before = model.get_real(v.value_reference).unwrap();
            // The variable's own min is inclusive; the rules forbid 0 for all but the delay.
            let bad = if v.name == "offHeadingDelay" {
                -1.0
            } else {
                0.0
            };
            let error = model.set_real(v.value_reference, bad).unwrap_err();
            assert!(error.contains("must be"), "{}: {error}", v.name);
            assert_eq!(
                model.get_real(v.value_reference),
                Some(before),
                "{}",
                v.name
            );
            assert!(
                model.set_real(v.value_reference, f64::INFINITY).is_err(),
                "{}",
                v.name
            );
        }
        let mut model = with_start_values();
        assert!(
            model.set_real(vr::RUDDER_COMMAND, 0.1).is_err(),
            "outputs are not settable"
        );
        assert!(model.set_real(vr::OFF_HEADING_DELAY, 0.0).is_ok());
    }

    #[test]
    fn runs_through_the_model_trait() {
        let mut model = with_start_values();
        model.set_real(vr::HEADING_SETPOINT, 0.5).unwrap();
        model.set_real(vr::HEADING, 6.2).unwrap();
        Model::initialize(&mut model, 0.0).unwrap();
        let first = model.get_real(vr::RUDDER_DEMAND).unwrap();
        assert!(
            first > 0.0,
            "6.2 rad -> 0.5 rad is a turn to starboard across north"
        );
        assert_eq!(
            model.get_real(vr::HEADING_ERROR),
            Some(crate::angles::smallest_signed_angle(6.2 - 0.5))
        );
        Model::step(&mut model, 0.0, 0.1).unwrap();
        assert_eq!(model.get_real(vr::RUDDER_DEMAND), Some(first));
        // wn^2 0.58 rad / b0 = 0.81 rad: the 35 deg limit is reached.
        assert_eq!(model.get_boolean(vr::RUDDER_LIMIT_REACHED), Some(true));
        assert_eq!(model.get_real(vr::RUDDER_LIMIT), Some(first));
        model.set_real(vr::CONTROL_BANDWIDTH, 0.06).unwrap();
        Model::step(&mut model, 0.1, 0.1).unwrap();
        assert_eq!(model.get_real(vr::CONTROL_BANDWIDTH), Some(0.06));
    }
}
