//! The FMI mapping against the model description: the layer's checks of every FMU
//! (`fmi2_export::testing::check_model`: every variable answered, start values read
//! back, every rule of the XML enforced), then what is this autopilot's own: the
//! connection contract, the gains calculated.

use fmi2_description::{BaseType, Causality, StartValue};
use fmi2_export::model::Model;

use crate::{vr, Parameters, PidAutopilot};

fn description() -> fmi2_description::ModelDescription {
    fmi2_export::testing::description::<PidAutopilot>()
}

fn with_start_values() -> PidAutopilot {
    fmi2_export::testing::with_start_values::<PidAutopilot>()
}

#[test]
fn the_connection_contract_is_ladrc_autopilots() {
    let d = description();
    let find = |name: &str| {
        d.variables
            .iter()
            .find(|v| v.name == name)
            .unwrap_or_else(|| panic!("{name}"))
    };
    for name in ["headingSetpoint", "heading", "rudderAngle"] {
        let v = find(name);
        assert_eq!(
            (v.causality, v.base_type),
            (Causality::Input, BaseType::Real),
            "{name}"
        );
    }
    let v = find("rudderCommand");
    assert_eq!(
        (v.causality, v.base_type),
        (Causality::Output, BaseType::Real)
    );
    let v = find("waveFilter");
    assert_eq!(
        (v.base_type, v.start.clone()),
        (BaseType::Boolean, Some(StartValue::Boolean(true)))
    );
}

#[test]
fn invalid_parameter_values_are_rejected_and_change_nothing() {
    // Every rule of the XML: fmi2_export::testing::check_parameter_rules (below); here
    // what the XML does not say.
    let mut model = with_start_values();
    assert!(
        model.set_real(vr::RUDDER_COMMAND, 0.1).is_err(),
        "outputs are not settable"
    );
    assert!(
        model.set_real(vr::PROPORTIONAL_GAIN, 3.0).is_err(),
        "calculated parameters are not settable"
    );
    assert!(
        model.set_real(vr::NOTCH_DAMPING, 0.0).is_ok(),
        "an infinitely deep notch"
    );
    assert!(model
        .set_integer(vr::RUDDER_DIRECTION, 0)
        .unwrap_err()
        .contains("!= 0"));
    model.set_integer(vr::RUDDER_DIRECTION, -1).unwrap();
    assert_eq!(model.get_integer(vr::RUDDER_DIRECTION), Some(-1));
    assert!(model.set_boolean(vr::RUDDER_LIMIT_REACHED, true).is_err());
    model.set_boolean(vr::WAVE_FILTER, false).unwrap();
    assert_eq!(model.get_boolean(vr::WAVE_FILTER), Some(false));
}

#[test]
fn runs_through_the_model_trait() {
    let mut model = with_start_values();
    model.set_real(vr::HEADING_SETPOINT, 0.5).unwrap();
    model.set_real(vr::HEADING, 6.2).unwrap();
    Model::initialize(&mut model, 0.0).unwrap();
    // At the first sample psi_d = psi: only the feed-forward T r_d' / K acts,
    // r_d' = wn^2 (psi_r - psi), a turn to starboard across north.
    let first = model.get_real(vr::RUDDER_DEMAND).unwrap();
    let turn = heading_control::angles::smallest_signed_angle(0.5 - 6.2);
    let expected = 141.6738 * 0.03 * 0.03 * turn / 0.0702;
    assert!((first - expected).abs() < 1e-12, "{first} vs {expected}");
    assert_eq!(model.get_real(vr::FEED_FORWARD_RUDDER), Some(first));
    assert_eq!(
        model.get_real(vr::HEADING_ERROR),
        Some(heading_control::angles::smallest_signed_angle(6.2 - 0.5))
    );
    Model::step(&mut model, 0.0, 0.1).unwrap();
    assert_eq!(model.get_real(vr::RUDDER_DEMAND), Some(first));
    // 1.0 rad: beyond the 35 deg limit.
    assert_eq!(model.get_boolean(vr::RUDDER_LIMIT_REACHED), Some(true));
    assert_eq!(
        model.get_real(vr::RUDDER_COMMAND),
        model.get_real(vr::RUDDER_LIMIT)
    );
    model.set_real(vr::RUDDER_LIMIT, 0.2).unwrap();
    Model::step(&mut model, 0.1, 0.1).unwrap();
    assert_eq!(model.get_real(vr::RUDDER_COMMAND), Some(0.2));
}

#[test]
fn the_model_trait_checks_steps_and_restored_states_as_the_autopilot_does() {
    let mut model = with_start_values();
    let restored = fmi2_export::Restored::Initialized { start_time: 0.0, time: 0.0, drift: 0.0 };
    let error = Model::check_restored(&model, restored).unwrap_err();
    assert_eq!(Err(error), model.check_restored(restored));
    Model::initialize(&mut model, 0.0).unwrap();
    assert_eq!(Model::check_restored(&model, restored), Ok(()));
    let error = Model::check_step(&model, 0.0, -0.1).unwrap_err();
    assert_eq!(Err(error), model.check_step(0.0, -0.1));
    assert_eq!(Model::check_step(&model, 0.0, 0.1), Ok(()));
}

#[test]
fn the_gains_are_the_pole_placement_of_the_parameters() {
    let mut model = with_start_values();
    model.set_real(vr::SHIP_GAIN, 0.1663).unwrap();
    model.set_real(vr::SHIP_TIME_CONSTANT, 202.6424).unwrap();
    let expected = crate::Gains::pole_placement(0.1663, 202.6424, 0.025, 0.8);
    Model::initialize(&mut model, 0.0).unwrap();
    assert_eq!(
        model.get_real(vr::PROPORTIONAL_GAIN),
        Some(expected.proportional)
    );
    assert_eq!(
        model.get_real(vr::DERIVATIVE_GAIN),
        Some(expected.derivative)
    );
    assert_eq!(model.get_real(vr::INTEGRAL_GAIN), Some(expected.integral));
}

#[test]
fn fixed_parameters_stay_fixed_through_the_rust_api() {
    let mut autopilot = PidAutopilot::new();
    autopilot.initialize(0.0).unwrap();
    let p = Parameters {
        wave_frequency: 0.7,
        ..autopilot.parameters().clone()
    };
    assert_eq!(
        autopilot.set_parameters(p).unwrap_err(),
        "waveFrequency: is fixed after initialization"
    );
    let p = Parameters {
        wave_filter: false,
        ..autopilot.parameters().clone()
    };
    assert!(autopilot
        .set_parameters(p)
        .unwrap_err()
        .starts_with("waveFilter: "));
    let p = Parameters {
        rudder_limit: 0.3,
        off_heading_delay: 5.0,
        ..autopilot.parameters().clone()
    };
    autopilot.set_parameters(p).unwrap();
    assert_eq!(autopilot.parameters().rudder_limit, 0.3);
}

#[test]
fn the_model_keeps_its_model_description() {
    // Every variable answered, defaults = XML start values, steps and serializes.
    fmi2_export::testing::check_model::<PidAutopilot>(0.1);
}

/// heading-control's own enums, which both autopilots' laws use, are the Enumerations
/// of the HeadingControl part item by item (the generated enums are that part's).
#[test]
fn the_heading_control_enums_are_the_declarations() {
    use heading_control::signals::HeadingSource;
    use heading_control::turn::TurnMode;
    let sources = [HeadingSource::Primary, HeadingSource::Second, HeadingSource::DeadReckoning, HeadingSource::None];
    let generated: Vec<String> = crate::binding::HeadingSource::ITEMS.iter().map(|item| format!("{item:?}={}", item.item())).collect();
    let shared: Vec<String> = sources.iter().map(|source| format!("{source:?}={}", *source as i32)).collect();
    assert_eq!(shared, generated);
    let modes = [TurnMode::Heading, TurnMode::RateOfTurn, TurnMode::Radius];
    let generated: Vec<String> = crate::binding::TurnMode::ITEMS.iter().map(|item| format!("{item:?}={}", item.item())).collect();
    let shared: Vec<String> = modes.iter().map(|mode| format!("{mode:?}={}", *mode as i32)).collect();
    assert_eq!(shared, generated);
    for mode in modes {
        assert_eq!(TurnMode::from_item(mode as i32), mode);
    }
}
