//! The ship behind the export layer's [`Model`] trait (what every hull shell answers the
//! same way: ship-waves' `shell_variables!` and `shell_lifecycle!`): its variables through the binding
//! generated from NomotoShip.xml (the `Variables` below hands it the input, the outputs,
//! the parameters and the calculated ones; the generated `Parameters` keeps the XML's
//! rules), and the ship's lifecycle.

use crate::binding::{CalculatedParameters, Variables};
use crate::ship::Ship;
use fmi2_export::model::Model;

impl Variables for Ship {
    ship_waves::shell_variables!(crate::ship::NomotoHull, crate::binding);

    fn fmi_calculated_parameters(&self) -> CalculatedParameters {
        let c = self.calculated();
        CalculatedParameters {
            effective_nomoto_gain: c.nomoto_gain,
            effective_nomoto_time_constant: c.nomoto_time_constant,
            draft: c.draft,
            loading_condition_speed: c.loading_condition_speed,
            wave_peak_frequency: c.waves.peak_frequency,
            wave_gain: c.waves.gain,
        }
    }
}

impl Model for Ship {
    const MODEL_DESCRIPTION: &'static str = crate::MODEL_DESCRIPTION;

    fn new() -> Self {
        Ship::new()
    }

    fmi2_export::variables_from!(crate::binding);

    ship_waves::shell_lifecycle!();
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::vr;
    use fmi2_export::model::{BaseType, Restored};
    use fmi2_export::testing;

    /// ship-waves' own item values, which both hulls' seas use, are the JonswapSea
    /// part's (the generated enum is that part's).
    #[test]
    fn the_sea_items_are_the_declarations() {
        use crate::binding::WaveSpectrum;
        assert_eq!(WaveSpectrum::ITEMS, [WaveSpectrum::LinearModel, WaveSpectrum::Jonswap]);
        assert_eq!(WaveSpectrum::LinearModel.item(), ship_waves::hull::LINEAR_MODEL);
        assert_eq!(WaveSpectrum::Jonswap.item(), ship_waves::hull::JONSWAP);
    }

    #[test]
    fn every_variable_of_the_description_answers() {
        testing::check_every_variable_is_answered::<Ship>();
        let ship = <Ship as Model>::new();
        assert_eq!(ship.get_real(999), None);
        assert_eq!(ship.get_integer(999), None);
        assert_eq!(ship.get_integer(vr::WAVE_DAMPING), None);
    }

    /// `Ship::new()` must already hold the XML start values (the defaults of the
    /// non-FMI API), and applying them through the setters, as the layer does, must
    /// succeed and change nothing.
    #[test]
    fn defaults_are_the_start_values_of_the_description() {
        testing::check_start_values_apply_unchanged::<Ship>();
    }

    /// The XML's rules of each parameter are `check_parameter_rules`' (in `check_model`
    /// below) and the refused outputs and calculated parameters
    /// `check_settable_variables`'; what is left is the input's own rule (the layer
    /// refuses a non-finite value first) and value references that do not exist.
    #[test]
    fn a_non_finite_rudder_command_and_unknown_references_are_refused_and_change_nothing() {
        let mut ship = <Ship as Model>::new();
        let before = ship.clone();
        assert!(ship.set_real(vr::RUDDER_COMMAND, f64::NAN).is_err());
        assert!(ship.set_real(999, 1.0).is_err());
        assert!(ship.set_integer(vr::RUDDER_COMMAND + 100, 1).is_err());
        assert_eq!(ship, before);
        ship.set_real(vr::SIGNIFICANT_WAVE_HEIGHT, 0.0).unwrap();
    }

    #[test]
    fn a_restored_state_is_checked_by_the_ship() {
        let mut ship = <Ship as Model>::new();
        let initialized = Restored::Initialized { start_time: 0.0, time: 0.0, drift: 0.0 };
        let error = Model::check_restored(&ship, initialized).unwrap_err();
        assert_eq!(Err(error), ship.check_restored(initialized));
        Model::initialize(&mut ship, 0.0).unwrap();
        assert_eq!(Model::check_restored(&ship, initialized), Ok(()));
    }

    #[test]
    fn calculated_parameters_follow_the_parameters() {
        let mut ship = <Ship as Model>::new();
        ship.set_real(vr::SIGNIFICANT_WAVE_HEIGHT, 7.0).unwrap();
        let wp = ship.get_real(vr::WAVE_PEAK_FREQUENCY).unwrap();
        assert!((wp - 0.475).abs() < 0.0005);
        assert!((ship.get_real(vr::WAVE_GAIN).unwrap() - 0.742).abs() < 0.0005);
        ship.set_integer(vr::LOADING_CONDITION, 0).unwrap();
        ship.set_real(vr::NOMOTO_GAIN, 0.2).unwrap();
        Model::initialize(&mut ship, 0.0).unwrap();
        assert_eq!(ship.get_real(vr::EFFECTIVE_NOMOTO_GAIN), Some(0.2));
        assert_eq!(ship.get_real(vr::DRAFT), Some(0.0));
    }

    #[test]
    fn parameters_are_fixed_after_initialization_but_the_input_is_not() {
        let mut ship = <Ship as Model>::new();
        Model::initialize(&mut ship, 0.0).unwrap();
        assert!(ship.set_real(vr::NOMOTO_GAIN, 0.1).is_err());
        assert!(ship.set_integer(vr::WAVE_SEED, 5).is_err());
        ship.set_real(vr::RUDDER_COMMAND, 0.1).unwrap();
        assert_eq!(ship.get_real(vr::RUDDER_COMMAND), Some(0.1));
        Model::step(&mut ship, 0.0, 0.1).unwrap();
        assert!(ship.get_real(vr::RUDDER_ANGLE).unwrap() > 0.0);
    }

    /// Every settable variable of the description is one the ship accepts, and only
    /// parameters and inputs are.
    #[test]
    fn settable_variables_are_the_parameters_and_inputs() {
        testing::check_settable_variables::<Ship>();
    }

    /// What `holds_initial_value` claims: before initialization every variable already
    /// has the value initialization gives it, for the defaults and for a ship with
    /// other parameters.
    #[test]
    fn every_value_before_initialization_is_the_initial_value() {
        let mut other = <Ship as Model>::new();
        for (reference, value) in [
            (vr::INITIAL_HEADING, 1.0),
            (vr::INITIAL_YAW_RATE, -0.01),
            (vr::SIGNIFICANT_WAVE_HEIGHT, 7.0),
            (vr::RUDDER_COMMAND, 0.2),
        ] {
            other.set_real(reference, value).unwrap();
        }
        other.set_integer(vr::LOADING_CONDITION, 4).unwrap();
        other.set_integer(vr::WAVE_SEED, 77).unwrap();
        for v in &testing::description::<Ship>().variables {
            assert!(other.holds_initial_value(v.access_type(), v.value_reference));
        }
        testing::check_initial_values_before_initialization([<Ship as Model>::new(), other], 12.5);
    }

    /// Issue 12, defect 4, through the export layer: a steeringTimeConstant that breaks
    /// the internal-step rule leaves every value readable in initialization mode, and
    /// exit says why it cannot initialize.
    #[test]
    fn an_inconsistent_ship_reads_back_in_initialization_mode() {
        use fmi2_export::{Logger, Value};
        let description = std::sync::Arc::new(fmi2_export::description_of::<Ship>().unwrap());
        let logger = Logger::new(
            None,
            std::ptr::null_mut(),
            "ship",
            &description.log_categories,
            false,
        );
        let mut instance = fmi2_export::Instance::<Ship>::new(description, logger).unwrap();
        instance.enter_initialization_mode().unwrap();
        instance
            .set_values(&[vr::STEERING_TIME_CONSTANT], |_| Value::Real(0.005))
            .unwrap();
        let mut reals = Vec::new();
        let wanted = [
            vr::STEERING_TIME_CONSTANT,
            vr::INTERNAL_STEP_SIZE,
            vr::HEADING,
            vr::EFFECTIVE_NOMOTO_GAIN,
        ];
        instance
            .get_values(&wanted, BaseType::Real, |_, v| reals.push(v))
            .unwrap();
        assert_eq!(
            reals,
            [
                Value::Real(0.005),
                Value::Real(0.01),
                Value::Real(0.0),
                Value::Real(0.0702)
            ]
        );
        let mut seed = Vec::new();
        instance
            .get_values(&[vr::WAVE_SEED], BaseType::Integer, |_, v| seed.push(v))
            .unwrap();
        assert_eq!(seed, [Value::Integer(1)]);
        let Err(fmi2_export::CallError::Refused(why)) = instance.exit_initialization_mode() else {
            panic!("exit must refuse the inconsistent parameters");
        };
        assert!(
            why.contains("internalStepSize 0.01 s is too large"),
            "{why}"
        );
    }

    /// Issue 12: initialHeading = 1e300 was accepted and froze the heading output (its
    /// wrap to [0, 2 pi) has no digits left); the model description bounds it to 10
    /// turns, and the layer refuses more.
    #[test]
    fn initial_heading_is_bounded_to_a_few_turns() {
        use fmi2_export::{Logger, CallError, Value};
        let description = std::sync::Arc::new(fmi2_export::description_of::<Ship>().unwrap());
        let logger = Logger::new(
            None,
            std::ptr::null_mut(),
            "ship",
            &description.log_categories,
            false,
        );
        let mut instance = fmi2_export::Instance::<Ship>::new(description, logger).unwrap();
        for heading in [1e300, -63.0, 63.0] {
            let Err(CallError::Refused(why)) =
                instance.set_values(&[vr::INITIAL_HEADING], |_| Value::Real(heading))
            else {
                panic!("initialHeading {heading} accepted");
            };
            assert!(why.starts_with("'initialHeading' must be"), "{why}");
        }
        let four_turns = 4.0 * std::f64::consts::TAU + 0.5;
        instance
            .set_values(&[vr::INITIAL_HEADING], |_| Value::Real(four_turns))
            .unwrap();
        instance.enter_initialization_mode().unwrap();
        instance.exit_initialization_mode().unwrap();
        assert!((instance.model().heading() - 0.5).abs() < 1e-12);
    }


    #[test]
    fn the_model_keeps_its_model_description() {
        // Every variable answered, defaults = XML start values, steps and serializes.
        fmi2_export::testing::check_model::<Ship>(0.1);
    }
}
