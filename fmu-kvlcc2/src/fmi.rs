//! The ship behind the export layer's [`Model`] trait (what every hull shell answers the
//! same way: ship-waves' `shell_variables!` and `shell_lifecycle!`): its variables through the binding
//! generated from Kvlcc2Ship.xml (the `Variables` below hands it the input, the outputs,
//! the parameters and the calculated ones; the generated `Parameters` keeps the XML's
//! rules), and the ship's lifecycle.

use crate::binding::{CalculatedParameters, Variables};
use crate::ship::Kvlcc2Ship;
use fmi2_export::model::Model;

impl Variables for Kvlcc2Ship {
    ship_waves::shell_variables!(crate::ship::MmgHull, crate::binding);

    fn fmi_calculated_parameters(&self) -> CalculatedParameters {
        let c = self.calculated();
        CalculatedParameters {
            ship_length: c.length,
            service_speed: c.service_speed,
            effective_propeller_speed: c.propeller_speed,
            effective_rudder_rate_limit: c.rudder_rate_limit,
            effective_steering_time_constant: c.steering_time_constant,
            wave_peak_frequency: c.waves.peak_frequency,
            wave_gain: c.waves.gain,
        }
    }
}

impl Model for Kvlcc2Ship {
    const MODEL_DESCRIPTION: &'static str = crate::MODEL_DESCRIPTION;

    fn new() -> Self {
        Kvlcc2Ship::new()
    }

    fmi2_export::variables_from!(crate::binding);

    ship_waves::shell_lifecycle!();
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::vr;
    use fmi2_export::model::Restored;
    use fmi2_export::testing;

    #[test]
    fn every_variable_of_the_description_answers() {
        testing::check_every_variable_is_answered::<Kvlcc2Ship>();
        let ship = <Kvlcc2Ship as Model>::new();
        assert_eq!(ship.get_real(999), None);
        assert_eq!(ship.get_integer(999), None);
    }

    /// `Kvlcc2Ship::new()` holds the XML start values, and applying them through the
    /// setters, as the layer does, succeeds and changes nothing.
    #[test]
    fn defaults_are_the_start_values_of_the_description() {
        testing::check_start_values_apply_unchanged::<Kvlcc2Ship>();
    }

    /// The XML's rules of each parameter are `check_parameter_rules`' (in `check_model`
    /// below) and the refused outputs and calculated parameters
    /// `check_settable_variables`'; what is left is the input's own rule (the layer
    /// refuses a non-finite value first) and a value reference that does not exist.
    #[test]
    fn a_non_finite_rudder_command_and_unknown_references_are_refused_and_change_nothing() {
        let mut ship = <Kvlcc2Ship as Model>::new();
        let before = ship.clone();
        assert!(ship.set_real(vr::RUDDER_COMMAND, f64::NAN).is_err());
        assert!(ship.set_real(999, 1.0).is_err());
        assert_eq!(ship, before);
    }

    #[test]
    fn settable_variables_are_the_parameters_and_inputs() {
        testing::check_settable_variables::<Kvlcc2Ship>();
    }

    /// What `holds_initial_value` claims: before initialization every variable already
    /// has the value initialization gives it.
    #[test]
    fn every_value_before_initialization_is_the_initial_value() {
        let mut other = <Kvlcc2Ship as Model>::new();
        for (reference, value) in [
            (vr::INITIAL_HEADING, 1.0),
            (vr::SIGNIFICANT_WAVE_HEIGHT, 7.0),
            (vr::RUDDER_COMMAND, 0.2),
            (vr::PROPELLER_SPEED, 1.2),
        ] {
            other.set_real(reference, value).unwrap();
        }
        other.set_integer(vr::WAVE_SEED, 77).unwrap();
        let mut model = <Kvlcc2Ship as Model>::new();
        model
            .set_integer(vr::SCALE, crate::scale::MODEL_7M)
            .unwrap();
        model.set_integer(vr::WAVE_SPECTRUM, 2).unwrap();
        model.set_real(vr::SIGNIFICANT_WAVE_HEIGHT, 0.15).unwrap();
        for v in &testing::description::<Kvlcc2Ship>().variables {
            assert!(model.holds_initial_value(v.access_type(), v.value_reference), "{}", v.name);
        }
        testing::check_initial_values_before_initialization(
            [<Kvlcc2Ship as Model>::new(), other, model],
            12.5,
        );
    }

    #[test]
    fn the_scales_have_their_calculated_parameters() {
        let mut ship = <Kvlcc2Ship as Model>::new();
        assert_eq!(ship.get_real(vr::SHIP_LENGTH), Some(320.0));
        let full_n = ship.get_real(vr::EFFECTIVE_PROPELLER_SPEED).unwrap();
        assert!(
            (full_n - 10.4 / (320.0f64 / 7.0).sqrt()).abs() < 1e-9,
            "{full_n}"
        );
        ship.set_integer(vr::SCALE, crate::scale::MODEL_7M).unwrap();
        assert_eq!(ship.get_real(vr::SHIP_LENGTH), Some(7.0));
        assert_eq!(ship.get_real(vr::SERVICE_SPEED), Some(1.179));
        assert_eq!(ship.get_real(vr::SPEED), Some(1.179));
        assert!((ship.get_real(vr::EFFECTIVE_PROPELLER_SPEED).unwrap() - 10.4).abs() < 1e-9);
        let rate = ship
            .get_real(vr::EFFECTIVE_RUDDER_RATE_LIMIT)
            .unwrap()
            .to_degrees();
        assert!((rate - 15.69).abs() < 0.01, "{rate}");
    }

    /// The FMU state through serde, as the layer stores it: a ship read back runs on bit
    /// for bit, and passes check_restored; an edited one does not.
    #[test]
    fn a_serialized_state_restores_and_is_checked() {
        for spectrum in [1, 2] {
            let mut ship = <Kvlcc2Ship as Model>::new();
            ship.set_real(vr::SIGNIFICANT_WAVE_HEIGHT, 5.0).unwrap();
            ship.set_integer(vr::WAVE_SPECTRUM, spectrum).unwrap();
            Model::initialize(&mut ship, 0.0).unwrap();
            ship.set_real(vr::RUDDER_COMMAND, 0.2).unwrap();
            for _ in 0..123 {
                Model::step(&mut ship, 0.0, 0.1).unwrap();
            }
            let text = serde_json::to_string(&ship).unwrap();
            let mut restored: Kvlcc2Ship = serde_json::from_str(&text).unwrap();
            assert_eq!(restored, ship);
            let at = Restored::Initialized {
                start_time: 0.0,
                time: 12.3,
                drift: 0.0,
            };
            Model::check_restored(&restored, at).unwrap();
            for _ in 0..50 {
                ship.0.step(0.1).unwrap();
                restored.0.step(0.1).unwrap();
            }
            assert_eq!(restored, ship);
            let edited = text.replace("\"initialized\":true", "\"initialized\":false");
            let edited: Kvlcc2Ship = serde_json::from_str(&edited).unwrap();
            let error = Model::check_restored(&edited, at).unwrap_err();
            assert_eq!(Err(error), edited.check_restored(at));
            let late = Restored::Initialized {
                start_time: 0.0,
                time: 20.0,
                drift: 0.0,
            };
            let read: Kvlcc2Ship = serde_json::from_str(&text).unwrap();
            assert!(read.check_restored(late).is_err());
        }
        let fresh = <Kvlcc2Ship as Model>::new();
        fresh
            .check_restored(Restored::BeforeInitialization)
            .unwrap();
    }

    /// The layer asks before each step: a step of more cells than the clock counts is
    /// refused (the seaway's rule, tested in ship-waves), one of a cell is not.
    #[test]
    fn the_layer_checks_a_step_by_the_ships_rule() {
        let ship = <Kvlcc2Ship as Model>::new();
        let dt = ship.get_real(vr::INTERNAL_STEP_SIZE).unwrap();
        assert_eq!(Model::check_step(&ship, 0.0, dt), Ok(()));
        let error = Model::check_step(&ship, 0.0, 1e7).unwrap_err();
        assert_eq!(Err(error), ship.0.check_step(1e7));
    }

    /// Each output read through the layer is its definition on the state, in a
    /// starboard turn through north (psi beyond 2 pi) in a JONSWAP sea.
    #[test]
    fn the_outputs_are_their_definitions_on_the_state() {
        use std::f64::consts::TAU;
        let mut ship = <Kvlcc2Ship as Model>::new();
        ship.set_real(vr::INITIAL_HEADING, 6.2).unwrap();
        ship.set_real(vr::SIGNIFICANT_WAVE_HEIGHT, 5.0).unwrap();
        ship.set_integer(vr::WAVE_SPECTRUM, 2).unwrap();
        Model::initialize(&mut ship, 0.0).unwrap();
        ship.set_real(vr::RUDDER_COMMAND, 0.35).unwrap();
        Model::step(&mut ship, 0.0, 100.0).unwrap();
        let (s, c) = (*ship.state(), *ship.calculated());
        assert!(s.heading > TAU && s.sway_velocity.abs() > 0.1 && s.wave_elevation_response.abs() > 1e-3, "{s:?}");
        let wave_heading = c.wave_heading_gain * s.wave_elevation_response;
        for (reference, expected) in [
            (vr::LOW_FREQUENCY_HEADING, s.heading - TAU),
            (vr::WAVE_HEADING, wave_heading),
            (vr::HEADING, s.heading + wave_heading - TAU),
            (vr::CONTINUOUS_HEADING, s.heading + wave_heading),
            (vr::WAVE_YAW_ACCELERATION, c.wave_yaw_gain * s.wave_elevation_response),
            (vr::WAVE_ELEVATION_RESPONSE, s.wave_elevation_response),
            (vr::LOW_FREQUENCY_YAW_RATE, s.yaw_rate),
            (vr::RUDDER_ANGLE, s.rudder_angle),
            (vr::SURGE_VELOCITY, s.surge_velocity),
            (vr::SWAY_VELOCITY, s.sway_velocity),
            (vr::SPEED, s.surge_velocity.hypot(s.sway_velocity)),
            (vr::DRIFT_ANGLE, (-s.sway_velocity).atan2(s.surge_velocity)),
            (vr::NORTH_POSITION, s.north_position),
            (vr::EAST_POSITION, s.east_position),
        ] {
            let value = ship.get_real(reference).unwrap();
            assert!((value - expected).abs() <= 1e-12 * expected.abs(), "{reference}: {value} vs {expected}");
        }
        // The turn is to starboard with the bow inside it: r > 0, beta > 0, and the
        // ship has moved from the origin.
        assert!(s.yaw_rate > 0.0 && ship.get_real(vr::DRIFT_ANGLE).unwrap() > 0.0);
        assert!(s.north_position.hypot(s.east_position) > 100.0);
    }

    #[test]
    fn the_model_keeps_its_model_description() {
        // Every variable answered, defaults = XML start values, steps and serializes.
        fmi2_export::testing::check_model::<crate::Kvlcc2Ship>(0.1);
    }
}
