//! The FMI mapping against the model description: the layer's checks of every FMU
//! (`fmi2_export::testing::check_model`: every variable answered, start values read
//! back, every rule of the XML enforced), then what is this autopilot's own: calculated
//! parameters filled in by initialization, autoTune's gains held.

use fmi2_description::BaseType;
use fmi2_export::model::Model;

use crate::{vr, Autopilot};

fn with_start_values() -> Autopilot {
    fmi2_export::testing::with_start_values::<Autopilot>()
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
        model.set_real(vr::GAIN_MARGIN, 3.0).is_err(),
        "calculated parameters are not settable"
    );
    assert!(model.set_real(vr::OFF_HEADING_DELAY, 0.0).is_ok());
    assert!(model
        .set_integer(vr::RUDDER_DIRECTION, 0)
        .unwrap_err()
        .contains("!= 0"));
    model.set_integer(vr::RUDDER_DIRECTION, -1).unwrap();
    assert_eq!(model.get_integer(vr::RUDDER_DIRECTION), Some(-1));
    let error = model.set_integer(vr::STEERING_MODE, 4).unwrap_err();
    assert!(error.contains("<= 3"), "{error}");
    assert_eq!(model.get_integer(vr::STEERING_MODE), Some(2));
    model.set_integer(vr::STEERING_MODE, 1).unwrap();
    assert_eq!(model.parameters().mode(), crate::parameters::SteeringMode::Economy);
    model.set_boolean(vr::WAVE_FILTER, false).unwrap();
    assert!(!model.parameters().wave_filter);
    assert!(model.set_boolean(vr::CLOSED_LOOP_STABLE, true).is_err());
    assert!(
        model.set_real(vr::SHIP_GAIN, -0.07).is_ok(),
        "a hull with K < 0"
    );
}

#[test]
fn runs_through_the_model_trait() {
    let mut model = with_start_values();
    model.set_real(vr::HEADING_SETPOINT, 0.5).unwrap();
    model.set_real(vr::HEADING, 6.2).unwrap();
    assert_eq!(
        model.get_real(vr::CLOSED_LOOP_BANDWIDTH),
        Some(0.0),
        "0 before initialization"
    );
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

#[test]
fn calculated_parameters_come_from_initialization() {
    let mut model = with_start_values();
    Model::initialize(&mut model, 0.0).unwrap();
    let a = model.calculated().unwrap().analysis.clone();
    let get = |r| model.get_real(r).unwrap();
    assert_eq!(get(vr::CLOSED_LOOP_BANDWIDTH), a.bandwidth);
    assert_eq!(get(vr::GAIN_MARGIN), a.margins.gain_margin.unwrap().value);
    assert_eq!(
        get(vr::PHASE_CROSSOVER_FREQUENCY),
        a.margins.gain_margin.unwrap().frequency
    );
    assert_eq!(
        get(vr::LOWER_GAIN_MARGIN),
        a.margins.lower_gain_margin.unwrap().value
    );
    assert_eq!(get(vr::PHASE_MARGIN), a.margins.phase_margin.value);
    assert_eq!(
        get(vr::GAIN_CROSSOVER_FREQUENCY),
        a.margins.phase_margin.frequency
    );
    assert_eq!(get(vr::TUNED_OBSERVER_BANDWIDTH), 0.3);
    assert_eq!(get(vr::TUNED_CONTROL_GAIN), 0.00065);
    assert_eq!(model.get_boolean(vr::CLOSED_LOOP_STABLE), Some(true));
    assert_eq!(model.get_boolean(vr::GAIN_MARGIN_EXISTS), Some(true));
    // eq. 29: 2 K 20 deg / 1 rad.
    assert!((get(vr::MAX_CONTROL_BANDWIDTH) - 2.0 * 0.0702 * 20f64.to_radians()).abs() < 1e-15);

    // An unstable loop (the nominal ship 4x the gain the controller expects): no
    // gain margins, 0 by convention.
    let mut unstable = with_start_values();
    unstable.set_real(vr::SHIP_GAIN, 4.0 * 0.0702).unwrap();
    unstable
        .set_real(vr::CONTROL_GAIN, 0.0702 / 141.6738)
        .unwrap();
    Model::initialize(&mut unstable, 0.0).unwrap();
    assert_eq!(unstable.get_boolean(vr::CLOSED_LOOP_STABLE), Some(false));
    assert_eq!(unstable.get_boolean(vr::GAIN_MARGIN_EXISTS), Some(false));
    assert_eq!(unstable.get_real(vr::GAIN_MARGIN), Some(0.0));
    assert_eq!(unstable.get_real(vr::LOWER_GAIN_MARGIN), Some(0.0));
    assert!(
        unstable
            .get_real(vr::LARGEST_CLOSED_LOOP_POLE_REAL_PART)
            .unwrap()
            > 0.0
    );
}

#[test]
fn auto_tune_gains_are_in_use_and_held() {
    let mut model = with_start_values();
    model.set_boolean(vr::AUTO_TUNE, true).unwrap();
    model.set_real(vr::OBSERVER_BANDWIDTH, 1.0).unwrap();
    Model::initialize(&mut model, 0.0).unwrap();
    let tuned = model.get_real(vr::TUNED_OBSERVER_BANDWIDTH).unwrap();
    assert!(tuned != 1.0 && model.parameters_in_use().observer_bandwidth == tuned);
    assert_eq!(
        model.get_real(vr::OBSERVER_BANDWIDTH),
        Some(1.0),
        "the parameter stays as set"
    );
    assert_eq!(
        model.get_real(vr::TUNED_CONTROL_GAIN),
        Some(0.0702 / 141.6738)
    );
    let error = model.set_real(vr::OBSERVER_BANDWIDTH, 0.5).unwrap_err();
    assert!(error.contains("autoTune"), "{error}");
    model.set_real(vr::RUDDER_LIMIT, 0.5).unwrap();
    // The design rule turnRudderLimit <= rudderLimit holds during the run too.
    let turn_limit = model.get_real(vr::TURN_RUDDER_LIMIT).unwrap();
    let error = model
        .set_real(vr::RUDDER_LIMIT, turn_limit * 0.5)
        .unwrap_err();
    assert!(error.contains("turnRudderLimit"), "{error}");
    // And an impossible request fails initialization with the constraint.
    let mut impossible = with_start_values();
    impossible.set_boolean(vr::AUTO_TUNE, true).unwrap();
    impossible.set_real(vr::MINIMUM_PHASE_MARGIN, 1.2).unwrap();
    let error = Model::initialize(&mut impossible, 0.0).unwrap_err();
    assert!(error.contains("minimumPhaseMargin"), "{error}");
}

/// The waveFilter* calculated parameters: 0 before initialization, the wave loop's
/// analysis (`wave_loop`) for the steering mode and the wave frequency at
/// initialization after it, 0 and false with the filter off.
#[test]
fn wave_filter_loop_parameters_come_from_initialization() {
    const REALS: [u32; 6] = [
        vr::WAVE_FILTER_PHASE_MARGIN,
        vr::WAVE_FILTER_GAIN_CROSSOVER_FREQUENCY,
        vr::WAVE_FILTER_GAIN_MARGIN,
        vr::WAVE_FILTER_LOWER_GAIN_MARGIN,
        vr::WAVE_FILTER_LARGEST_CLOSED_LOOP_POLE_REAL_PART,
        vr::WAVE_FILTER_ANALYSIS_FREQUENCY,
    ];
    let before = with_start_values();
    assert!(REALS.iter().all(|&r| before.get_real(r) == Some(0.0)));
    assert_eq!(before.get_boolean(vr::WAVE_FILTER_CLOSED_LOOP_STABLE), Some(false));

    let mut model = with_start_values();
    Model::initialize(&mut model, 0.0).unwrap();
    let w = model.calculated().unwrap().wave_loop.clone();
    let get = |r| model.get_real(r).unwrap();
    assert_eq!(get(vr::WAVE_FILTER_PHASE_MARGIN), w.margins.phase_margin.value);
    assert_eq!(get(vr::WAVE_FILTER_GAIN_CROSSOVER_FREQUENCY), w.margins.phase_margin.frequency);
    assert_eq!(get(vr::WAVE_FILTER_GAIN_MARGIN), w.margins.gain_margin.map_or(0.0, |m| m.value));
    assert_eq!(get(vr::WAVE_FILTER_LOWER_GAIN_MARGIN), w.margins.lower_gain_margin.map_or(0.0, |m| m.value));
    assert_eq!(get(vr::WAVE_FILTER_LARGEST_CLOSED_LOOP_POLE_REAL_PART), w.margins.largest_pole_real_part);
    // waveFrequency 0 (estimated online): the estimator's starting value.
    assert_eq!(get(vr::WAVE_FILTER_ANALYSIS_FREQUENCY), crate::sampled::wave_frequency::INITIAL_FREQUENCY);
    assert_eq!(model.get_boolean(vr::WAVE_FILTER_CLOSED_LOOP_STABLE), Some(true));
    // The default loop around the full-load ship (normal mode, w0 0.6 rad/s): about
    // 76 deg at 0.109 rad/s, less than the same gains and wo without the filter.
    let pm = get(vr::WAVE_FILTER_PHASE_MARGIN).to_degrees();
    assert!((70.0..80.0).contains(&pm), "{pm}");
    assert!(get(vr::WAVE_FILTER_LARGEST_CLOSED_LOOP_POLE_REAL_PART) < 0.0);

    // A given wave frequency and another steering mode are what is analysed.
    let mut given = with_start_values();
    given.set_real(vr::WAVE_FREQUENCY, 0.475).unwrap();
    given.set_integer(vr::STEERING_MODE, 1).unwrap();
    Model::initialize(&mut given, 0.0).unwrap();
    assert_eq!(given.get_real(vr::WAVE_FILTER_ANALYSIS_FREQUENCY), Some(0.475));
    let economy = crate::design::wave_loop::WaveLoop {
        ship_gain: 0.0702,
        ship_time_constant: 141.6738,
        control_bandwidth: 0.04,
        control_gain: 0.00065,
        observer_bandwidth: crate::parameters::SteeringMode::Economy.observer_bandwidth(),
        wave_frequency: 0.475,
        servo_rate_limit: 0.05,
        servo_gain: 20.0,
    }
    .analyse()
    .unwrap();
    assert_eq!(given.get_real(vr::WAVE_FILTER_PHASE_MARGIN), Some(economy.margins.phase_margin.value));
    assert_ne!(given.get_real(vr::WAVE_FILTER_PHASE_MARGIN), model.get_real(vr::WAVE_FILTER_PHASE_MARGIN));

    // Filter off: nothing to analyse.
    let mut off = with_start_values();
    off.set_boolean(vr::WAVE_FILTER, false).unwrap();
    Model::initialize(&mut off, 0.0).unwrap();
    assert!(REALS.iter().all(|&r| off.get_real(r) == Some(0.0)));
    assert_eq!(off.get_boolean(vr::WAVE_FILTER_CLOSED_LOOP_STABLE), Some(false));
    assert_eq!(off.get_boolean(vr::IMPLEMENTED_CLOSED_LOOP_STABLE), Some(true));

    // A nominal ship 4 x the gain the controller expects: the wave loop is unstable
    // too, and says so.
    let mut unstable = with_start_values();
    unstable.set_real(vr::SHIP_GAIN, 4.0 * 0.0702).unwrap();
    unstable.set_real(vr::CONTROL_GAIN, 0.0702 / 141.6738).unwrap();
    Model::initialize(&mut unstable, 0.0).unwrap();
    assert_eq!(unstable.get_boolean(vr::WAVE_FILTER_CLOSED_LOOP_STABLE), Some(false));
    assert!(unstable.get_real(vr::WAVE_FILTER_LARGEST_CLOSED_LOOP_POLE_REAL_PART).unwrap() > 0.0);
    assert_eq!(unstable.get_real(vr::WAVE_FILTER_GAIN_MARGIN), Some(0.0));
}

#[test]
fn implemented_loop_parameters_come_from_initialization() {
    let mut model = with_start_values();
    Model::initialize(&mut model, 0.0).unwrap();
    let c = model.calculated().unwrap().clone();
    let (u, y) = (&c.implemented.at_rudder_demand, &c.implemented.at_heading);
    let get = |r| model.get_real(r).unwrap();
    assert_eq!(get(vr::IMPLEMENTED_PHASE_MARGIN), u.phase_margin.value);
    assert_eq!(
        get(vr::IMPLEMENTED_GAIN_CROSSOVER_FREQUENCY),
        u.phase_margin.frequency
    );
    assert_eq!(
        get(vr::IMPLEMENTED_GAIN_MARGIN),
        u.gain_margin.map_or(0.0, |m| m.value)
    );
    assert_eq!(
        get(vr::IMPLEMENTED_LOWER_GAIN_MARGIN),
        u.lower_gain_margin.map_or(0.0, |m| m.value)
    );
    assert_eq!(
        get(vr::IMPLEMENTED_SHIP_GAIN_MARGIN),
        y.gain_margin.unwrap().value
    );
    assert_eq!(
        get(vr::IMPLEMENTED_LOWER_SHIP_GAIN_MARGIN),
        y.lower_gain_margin.unwrap().value
    );
    assert_eq!(
        get(vr::IMPLEMENTED_LARGEST_CLOSED_LOOP_POLE_REAL_PART),
        u.largest_pole_real_part
    );
    assert_eq!(
        model.get_boolean(vr::IMPLEMENTED_CLOSED_LOOP_STABLE),
        Some(true)
    );
    assert_eq!(
        model.get_boolean(vr::IMPLEMENTED_GAIN_MARGIN_EXISTS),
        Some(u.gain_margin.is_some())
    );
    // The implemented loop has more margin than the paper's: larger phase margin, wider
    // K range.
    assert!(get(vr::IMPLEMENTED_PHASE_MARGIN) > get(vr::PHASE_MARGIN));
    assert!(get(vr::IMPLEMENTED_SHIP_GAIN_MARGIN) > get(vr::GAIN_MARGIN));

    // 3.5 x K with b0 = K/T of the nominal ship: the paper's loop is unstable, the
    // implemented one is not; at 4 x K neither is (implemented limit 3.67 x K). So
    // close to the limit the phase margin is small: a 0.01 s sample period keeps the
    // continuous figures valid (see sampling_bound).
    for (factor, implemented_stable) in [(3.5, true), (4.0, false)] {
        let mut m = with_start_values();
        m.set_real(vr::SAMPLE_PERIOD, 0.01).unwrap();
        m.set_real(vr::SHIP_GAIN, factor * 0.0702).unwrap();
        m.set_real(vr::CONTROL_GAIN, 0.0702 / 141.6738).unwrap();
        Model::initialize(&mut m, 0.0).unwrap();
        assert_eq!(m.get_boolean(vr::CLOSED_LOOP_STABLE), Some(false));
        assert_eq!(
            m.get_boolean(vr::IMPLEMENTED_CLOSED_LOOP_STABLE),
            Some(implemented_stable)
        );
        let pole = m
            .get_real(vr::IMPLEMENTED_LARGEST_CLOSED_LOOP_POLE_REAL_PART)
            .unwrap();
        assert_eq!(pole < 0.0, implemented_stable);
        if !implemented_stable {
            assert_eq!(
                m.get_boolean(vr::IMPLEMENTED_GAIN_MARGIN_EXISTS),
                Some(false)
            );
            for r in [
                vr::IMPLEMENTED_GAIN_MARGIN,
                vr::IMPLEMENTED_SHIP_GAIN_MARGIN,
                vr::IMPLEMENTED_LOWER_SHIP_GAIN_MARGIN,
            ] {
                assert_eq!(m.get_real(r), Some(0.0));
            }
        }
    }
}

/// Issue 12, defect 4, through the export layer: with autoTune asked for a gain margin
/// it cannot reach, initialization mode still reads back every parameter and input as
/// set; what autoTune would compute is refused, saying why.
#[test]
fn an_impossible_auto_tune_reads_back_in_initialization_mode() {
    use fmi2_export::{Logger, CallError, Instance, Value};
    let description = std::sync::Arc::new(fmi2_export::description_of::<Autopilot>().unwrap());
    let logger = Logger::new(
        None,
        std::ptr::null_mut(),
        "autopilot",
        &description.log_categories,
        false,
    );
    let mut instance = Instance::<Autopilot>::new(description, logger).unwrap();
    instance.enter_initialization_mode().unwrap();
    instance
        .set_values(&[vr::AUTO_TUNE], |_| Value::Boolean(true))
        .unwrap();
    instance
        .set_values(&[vr::MINIMUM_GAIN_MARGIN, vr::HEADING_SETPOINT], |i| {
            Value::Real([1000.0, 0.5][i])
        })
        .unwrap();
    let mut booleans = Vec::new();
    instance
        .get_values(&[vr::AUTO_TUNE], BaseType::Boolean, |_, v| booleans.push(v))
        .unwrap();
    assert_eq!(booleans, [Value::Boolean(true)]);
    let mut reals = Vec::new();
    let wanted = [
        vr::MINIMUM_GAIN_MARGIN,
        vr::HEADING_SETPOINT,
        vr::OBSERVER_BANDWIDTH,
        vr::SAMPLE_PERIOD,
    ];
    instance
        .get_values(&wanted, BaseType::Real, |_, v| reals.push(v))
        .unwrap();
    assert_eq!(
        reals,
        [
            Value::Real(1000.0),
            Value::Real(0.5),
            Value::Real(0.3),
            Value::Real(0.1)
        ]
    );
    let mut integers = Vec::new();
    instance
        .get_values(&[vr::RUDDER_DIRECTION], BaseType::Integer, |_, v| {
            integers.push(v)
        })
        .unwrap();
    assert_eq!(integers, [Value::Integer(1)]);
    let Err(CallError::Refused(why)) =
        instance.get_values(&[vr::TUNED_OBSERVER_BANDWIDTH], BaseType::Real, |_, _| {})
    else {
        panic!("tunedObserverBandwidth cannot be computed");
    };
    assert!(
        why.contains("'tunedObserverBandwidth' cannot be computed"),
        "{why}"
    );
    assert!(why.contains("minimumGainMargin"), "{why}");
}

/// Issue 12, defect 2: edited and re-sealed content that breaks a rule of the
/// autopilot is refused by fmi2DeSerializeFMUstate, naming the rule (a negative sample
/// period of the clock hung the next step before), and an edit that keeps the rules
/// is accepted.
#[test]
fn resealed_states_with_edited_content_are_refused_by_their_rules() {
    use fmi2_export::{serialized_payload, with_serialized_payload};
    use fmi2_export::{Logger, CallError, Instance};
    use serde_json::json;
    let description = std::sync::Arc::new(fmi2_export::description_of::<Autopilot>().unwrap());
    let logger = Logger::new(
        None,
        std::ptr::null_mut(),
        "autopilot",
        &description.log_categories,
        false,
    );
    let mut instance = Instance::<Autopilot>::new(description, logger).unwrap();
    instance.setup_experiment(5.0, None).unwrap();
    instance.enter_initialization_mode().unwrap();
    instance.exit_initialization_mode().unwrap();
    let mut time = 5.0;
    for _ in 0..25 {
        instance.do_step(time, 0.25).unwrap();
        time += 0.25;
    }
    let state = instance.get_fmu_state(std::ptr::null_mut()).unwrap();
    let good = instance.serialize_fmu_state(state).unwrap();
    let edited = |edit: fn(&mut serde_json::Value)| {
        let mut json: serde_json::Value =
            serde_json::from_slice(serialized_payload(&good).unwrap()).unwrap();
        edit(&mut json);
        with_serialized_payload(&good, &serde_json::to_vec(&json).unwrap()).unwrap()
    };
    type Edit = fn(&mut serde_json::Value);
    let forged: [(Edit, &str); 10] = [
        (
            |j| j["model"]["run"]["clock"]["sample_period"] = json!(-0.1),
            "sample period must be > 0 and finite, got -0.1",
        ),
        (
            |j| j["model"]["parameters"]["sample_period"] = json!(-0.1),
            "'samplePeriod' must be >= 0.001",
        ),
        (
            |j| j["model"]["run"]["clock"]["next_sample"] = json!(1000000),
            "is not at the communication point 11.25 s",
        ),
        (
            |j| j["model"]["run"]["clock"]["next_sample"] = json!(3),
            "is not at the communication point 11.25 s",
        ),
        (
            |j| j["model"]["run"]["clock"]["start_time"] = json!(0.0),
            "the sample clock started at 0 s",
        ),
        (
            |j| j["model"]["run"]["design"]["parameters"]["control_gain"] = json!(0.5),
            "the design of the last sample is not",
        ),
        (
            |j| j["model"]["run"]["state"] = json!(null),
            "the controller state does not match",
        ),
        (
            |j| j["model"]["parameters"]["minimum_gain_margin"] = json!(0.5),
            "'minimumGainMargin' must be >= 1",
        ),
        (
            |j| j["model"]["run"] = json!(null),
            "the autopilot is not initialized",
        ),
        (|j| j["state"] = json!("Fatal"), "the FMI state 'fatal'"),
    ];
    for (edit, why) in forged {
        match instance.deserialize_fmu_state(&edited(edit)) {
            Err(CallError::Refused(message)) => {
                assert!(message.contains(why), "expected '{why}' in {message}")
            }
            Err(other) => panic!("{why}: {other:?}"),
            Ok(_) => panic!("{why}: accepted"),
        }
    }
    assert_eq!(instance.serialize_fmu_state(state).unwrap(), good);
    let turned = instance
        .deserialize_fmu_state(&edited(|j| {
            j["model"]["inputs"]["heading_setpoint"] = json!(0.2)
        }))
        .unwrap();
    instance.set_fmu_state(turned).unwrap();
    instance.do_step(time, 0.25).unwrap();
    assert_eq!(instance.model().inputs.heading_setpoint, 0.2);
}

/// The "also" of issue 12: at a 30 or 60 s sample period the continuous loop figures
/// do not describe the sampled autopilot; closedLoopStable and
/// implementedClosedLoopStable say false and initialization warns, saying the bound;
/// so does waveFilterClosedLoopStable (its bound, with the filter's extra half sample,
/// 76 deg / (2 x 0.1086 rad/s) = 6.1 s). At the default 0.1 s they say true without a
/// warning.
#[test]
fn stability_flags_account_for_the_sample_period() {
    for (h, stable) in [(0.1, true), (3.0, true), (30.0, false), (60.0, false)] {
        let mut model = with_start_values();
        model.set_real(vr::SAMPLE_PERIOD, h).unwrap();
        Model::initialize(&mut model, 0.0).unwrap();
        let implemented_stable = h < 4.9;
        let wave_stable = h < 6.1;
        assert_eq!(model.get_boolean(vr::WAVE_FILTER_CLOSED_LOOP_STABLE), Some(wave_stable), "{h}");
        assert_eq!(
            model.get_boolean(vr::CLOSED_LOOP_STABLE),
            Some(stable),
            "{h}"
        );
        assert_eq!(
            model.get_boolean(vr::IMPLEMENTED_CLOSED_LOOP_STABLE),
            Some(implemented_stable),
            "{h}"
        );
        let warnings = model.initialization_warnings();
        assert_eq!(
            warnings.len(),
            [!stable, !implemented_stable, !implemented_stable, !wave_stable]
                .iter()
                .filter(|w| **w)
                .count(),
            "{h}: {warnings:?}"
        );
        for w in &warnings {
            assert!(
                w.contains(&format!("samplePeriod {h} s is too long"))
                    && w.contains("hold for samplePeriod <"),
                "{w}"
            );
        }
    }
}

/// Issue 12: the heading inputs had no bounds (1e300 has no digits left for a wrap);
/// the model description bounds them to 1000 turns, and the layer refuses more.
#[test]
fn heading_inputs_are_bounded() {
    use fmi2_export::{Logger, CallError, Instance, Value};
    let description = std::sync::Arc::new(fmi2_export::description_of::<Autopilot>().unwrap());
    let logger = Logger::new(
        None,
        std::ptr::null_mut(),
        "autopilot",
        &description.log_categories,
        false,
    );
    let mut instance = Instance::<Autopilot>::new(description, logger).unwrap();
    for (reference, name) in [
        (vr::HEADING, "heading"),
        (vr::HEADING_SETPOINT, "headingSetpoint"),
    ] {
        let Err(CallError::Refused(why)) =
            instance.set_values(&[reference], |_| Value::Real(1e300))
        else {
            panic!("{name} 1e300 accepted");
        };
        assert!(
            why.starts_with(&format!("'{name}' must be <= 6283.18")),
            "{why}"
        );
        instance
            .set_values(&[reference], |_| {
                Value::Real(-999.0 * std::f64::consts::TAU)
            })
            .unwrap();
    }
}

#[test]
fn the_model_keeps_its_model_description() {
    // Every variable answered, defaults = XML start values, steps and serializes.
    fmi2_export::testing::check_model::<crate::Autopilot>(0.1);
}
