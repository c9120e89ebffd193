//! Bad arguments to the exported functions of NomotoShip (linked, the code of its
//! shared library) and, once it is built, of LadrcAutopilot.fmu, the parameter rules
//! through FMI 2.0 and FMI 3.0 alike, the arguments of the FMI 2.0 functions (those of
//! FMI 3.0 are fmi3-export's tests/bad_arguments.rs): each is refused with
//! the standard's status and exactly one log line naming the variable or argument and
//! the rule; the instance keeps its previous values (its serialized FMU state compares
//! equal) and keeps working.

use fmi2_export::ffi::*;
use fmu_conformance::fmu_file::{linked_ship, linked_ship3, LoadedFmu, LoadedFmu3, Packaged};
use fmu_conformance::host::{Host, Status};
use fmu_conformance::{Log, Slave, Slave3};
use std::ffi::CString;

fn ship() -> Slave {
    let (api, description) = linked_ship();
    Slave::new(&api, &description, "ship")
}

fn ship3() -> Slave3 {
    let (api, description) = linked_ship3();
    Slave3::new(&api, &description, "ship")
}

/// `call` must be refused with one error line containing every one of `words`, and
/// change nothing.
fn refused<H: Host, S: Into<Status>>(slave: &mut H, words: &[&str], call: impl FnOnce(&mut H) -> S) {
    let before = slave.serialize().expect("serialize before");
    slave.take_log();
    let status = call(slave).into();
    let lines = slave.take_log();
    let abi = slave.abi();
    assert_eq!(status, Status::Error, "{abi}: {words:?}: {lines:?}");
    assert_eq!(lines.len(), 1, "{abi}: {words:?}: exactly one line, got {lines:?}");
    assert_eq!(lines[0].status, Status::Error);
    for w in words {
        assert!(lines[0].message.contains(w), "{abi}: '{w}' missing in: {}", lines[0].message);
    }
    assert_eq!(slave.serialize().expect("serialize after"), before, "{abi}: {words:?}: the instance changed");
}

#[test]
fn physically_impossible_ship_parameters_are_refused_before_and_during_initialization() {
    impossible_ship_parameters(ship());
    impossible_ship_parameters(ship3());
}

fn impossible_ship_parameters<H: Host>(mut s: H) {
    let cases: [(&str, f64, &str); 19] = [
        // Found by the fuzz test: a positive Hs too small for f64 gave wp = inf, Kw = NaN.
        ("significantWaveHeight", 1e-200, "no finite wave model"),
        ("significantWaveHeight", 5e-324, "no finite wave model"),
        ("nomotoTimeConstant", 0.0, "must be > 0"),
        ("nomotoTimeConstant", -1.0, "must be > 0"),
        ("nomotoGain", 0.0, "must be > 0"),
        ("steeringTimeConstant", 0.0, "must be > 0"),
        ("rudderLimit", 0.0, "must be > 0"),
        ("rudderLimit", -0.1, "must be > 0"),
        ("rudderLimit", 2.0, "must be <= 1.57"),
        ("rudderRateLimit", 0.0, "must be > 0"),
        ("significantWaveHeight", -0.5, "must be >= 0"),
        ("significantWaveHeight", 25.0, "must be <= 20"),
        ("waveDamping", 0.0, "must be > 0"),
        ("internalStepSize", 0.0, "must be >= 0.0001"),
        ("initialYawRate", 2.0, "must be <= 1"),
        ("loadingCondition", 10.0, "is not one of the enumeration items"),
        ("loadingCondition", -1.0, "is not one of the enumeration items"),
        ("initialHeading", f64::NAN, "must be a finite number"),
        ("waveYawGain", f64::INFINITY, "must be a finite number"),
    ];
    for phase in ["instantiated", "initialization mode"] {
        for (name, value, rule) in cases {
            refused(&mut s, &[&format!("'{name}'"), rule], |s| s.set(name, value));
        }
        assert_eq!(s.get("significantWaveHeight").is_nan(), phase == "instantiated");
        if phase == "instantiated" {
            assert_eq!(s.enter_initialization_mode(0.0, None), Status::Ok);
        }
    }
    // Start values kept: the ship still initializes and steps.
    assert_eq!(s.exit_initialization_mode(), Status::Ok);
    assert_eq!(s.get("nomotoTimeConstant"), 141.6738);
    assert_eq!(s.step(0.1), Status::Ok);
}

#[test]
fn a_rule_between_parameters_refuses_exit_and_the_instance_can_be_fixed() {
    a_rule_between_parameters(ship());
    a_rule_between_parameters(ship3());
}

fn a_rule_between_parameters<H: Host>(mut s: H) {
    assert_eq!(s.enter_initialization_mode(0.0, None), Status::Ok);
    assert_eq!(s.set("steeringTimeConstant", 0.005), Status::Ok);
    let exit = format!("{}ExitInitializationMode", s.abi());
    refused(&mut s, &[&exit, "internalStepSize"], |s| s.exit_initialization_mode());
    assert_eq!(s.set("internalStepSize", 0.001), Status::Ok);
    assert_eq!(s.exit_initialization_mode(), Status::Ok);
    assert_eq!(s.step(0.1), Status::Ok);
}

#[test]
fn fixed_parameters_after_initialization_outputs_and_calculated_parameters_cannot_be_set() {
    settable_after_initialization(ship());
    settable_after_initialization(ship3());
}

fn settable_after_initialization<H: Host>(mut s: H) {
    s.initialize(None, &[("significantWaveHeight", 7.0)]);
    assert_eq!(s.step(1.0), Status::Ok);
    for name in ["significantWaveHeight", "nomotoGain", "internalStepSize", "loadingCondition", "waveSeed"] {
        refused(&mut s, &[&format!("'{name}'"), "fixed"], |s| s.set(name, 1.0));
    }
    refused(&mut s, &["'heading'", "output"], |s| s.set("heading", 1.0));
    refused(&mut s, &["'wavePeakFrequency'", "calculated parameter"], |s| s.set("wavePeakFrequency", 1.0));
    refused(&mut s, &["'rudderCommand'", "finite"], |s| s.set("rudderCommand", f64::NEG_INFINITY));
    // All or nothing: a good input next to a bad parameter is not applied either.
    let rudder = s.vr("rudderCommand");
    let hs = s.vr("significantWaveHeight");
    refused(&mut s, &["'significantWaveHeight'"], |s| s.set_reals(&[rudder, hs], &[0.2, 1.0]));
    assert_eq!(s.get("rudderCommand"), 0.0);
    assert_eq!(s.set("rudderCommand", 0.2), Status::Ok);
    assert_eq!(s.step(1.0), Status::Ok);
}

#[test]
fn unknown_and_wrongly_typed_value_references_and_null_arrays_are_refused() {
    let mut s = ship();
    s.initialize(None, &[]);
    let (mut x, mut i) = (0.0, 0);
    let mut text: fmi2String = std::ptr::null();
    let null_vr: *const u32 = std::ptr::null();
    unsafe {
        refused(&mut s, &["value reference 999 is not a Real"], |s| (s.api.fmi2GetReal)(s.c, &999, 1, &mut x));
        refused(&mut s, &["value reference 999 is not a Real"], |s| (s.api.fmi2SetReal)(s.c, &999, 1, &1.0));
        // vr 20 is the Real nomotoGain: there is no Integer 20.
        refused(&mut s, &["value reference 20 is not a Integer"], |s| (s.api.fmi2GetInteger)(s.c, &20, 1, &mut i));
        refused(&mut s, &["value reference 20 is not a Integer"], |s| (s.api.fmi2SetInteger)(s.c, &20, 1, &1));
        refused(&mut s, &["is not a Boolean"], |s| (s.api.fmi2GetBoolean)(s.c, &0, 1, &mut i));
        refused(&mut s, &["is not a Boolean"], |s| (s.api.fmi2SetBoolean)(s.c, &0, 1, &1));
        refused(&mut s, &["is not a String"], |s| (s.api.fmi2GetString)(s.c, &0, 1, &mut text));
        refused(&mut s, &["is not a String"], |s| (s.api.fmi2SetString)(s.c, &0, 1, &text));
        refused(&mut s, &["must be fmi2True (1) or fmi2False (0)"], |s| (s.api.fmi2SetBoolean)(s.c, &0, 1, &2));
        refused(&mut s, &["vr is NULL"], |s| (s.api.fmi2GetReal)(s.c, null_vr, 3, &mut x));
        refused(&mut s, &["value is NULL"], |s| (s.api.fmi2GetReal)(s.c, &1, 1, std::ptr::null_mut()));
        refused(&mut s, &["vr is NULL"], |s| (s.api.fmi2SetReal)(s.c, null_vr, 1, &1.0));
        refused(&mut s, &["value is NULL"], |s| (s.api.fmi2SetReal)(s.c, &0, 1, std::ptr::null()));
        refused(&mut s, &["value is NULL"], |s| (s.api.fmi2GetInteger)(s.c, &0, 1, std::ptr::null_mut()));
        refused(&mut s, &["vr is NULL"], |s| (s.api.fmi2SetInteger)(s.c, null_vr, 2, &1));
        refused(&mut s, &["value is NULL"], |s| (s.api.fmi2GetBoolean)(s.c, &0, 1, std::ptr::null_mut()));
        refused(&mut s, &["vr is NULL"], |s| (s.api.fmi2SetBoolean)(s.c, null_vr, 1, &1));
        refused(&mut s, &["value is NULL"], |s| (s.api.fmi2GetString)(s.c, &0, 1, std::ptr::null_mut()));
        refused(&mut s, &["value is NULL"], |s| (s.api.fmi2SetString)(s.c, &0, 1, std::ptr::null()));
        refused(&mut s, &["categories is NULL"], |s| (s.api.fmi2SetDebugLogging)(s.c, 1, 2, std::ptr::null()));
        let null_category: fmi2String = std::ptr::null();
        refused(&mut s, &["categories[0] is NULL"], |s| (s.api.fmi2SetDebugLogging)(s.c, 1, 1, &null_category));
        refused(&mut s, &["the value pointer is NULL"], |s| (s.api.fmi2GetRealStatus)(s.c, fmi2LastSuccessfulTime, std::ptr::null_mut()));
        refused(&mut s, &["the value pointer is NULL"], |s| (s.api.fmi2GetStatus)(s.c, fmi2DoStepStatus, std::ptr::null_mut()));
        refused(&mut s, &["the FMUstate pointer is NULL"], |s| (s.api.fmi2GetFMUstate)(s.c, std::ptr::null_mut()));
        refused(&mut s, &["FMUstate is NULL"], |s| (s.api.fmi2SetFMUstate)(s.c, std::ptr::null_mut()));
        refused(&mut s, &["the FMUstate pointer is NULL"], |s| (s.api.fmi2FreeFMUstate)(s.c, std::ptr::null_mut()));
        let mut state: fmi2FMUstate = std::ptr::null_mut();
        refused(&mut s, &["serializedState is NULL"], |s| (s.api.fmi2DeSerializeFMUstate)(s.c, std::ptr::null(), 10, &mut state));
        assert!(state.is_null());
        // Empty requests with NULL arrays are fine (nvr = 0).
        assert_eq!((s.api.fmi2GetReal)(s.c, null_vr, 0, std::ptr::null_mut()), fmi2Status::fmi2OK);
        assert_eq!((s.api.fmi2SetReal)(s.c, null_vr, 0, std::ptr::null()), fmi2Status::fmi2OK);
        assert_eq!((s.api.fmi2GetFMUstate)(s.c, &mut state), fmi2Status::fmi2OK);
        let mut size = 0usize;
        refused(&mut s, &["size is NULL"], |s| (s.api.fmi2SerializedFMUstateSize)(s.c, state, std::ptr::null_mut()));
        assert_eq!((s.api.fmi2SerializedFMUstateSize)(s.c, state, &mut size), fmi2Status::fmi2OK);
        let mut buffer = vec![0 as fmi2Byte; size + 1];
        refused(&mut s, &["ask fmi2SerializedFMUstateSize"], |s| (s.api.fmi2SerializeFMUstate)(s.c, state, buffer.as_mut_ptr(), size + 1));
        refused(&mut s, &["serializedState is NULL"], |s| (s.api.fmi2SerializeFMUstate)(s.c, state, std::ptr::null_mut(), size));
        assert_eq!((s.api.fmi2FreeFMUstate)(s.c, &mut state), fmi2Status::fmi2OK);
    }
    assert_eq!(s.step(0.1), fmi2Status::fmi2OK);
    assert!(s.log.is_empty());
}

#[test]
fn bad_steps_and_experiments_are_refused_and_stepping_continues() {
    let mut s = ship();
    unsafe {
        refused(&mut s, &["stopTime must be finite and >= startTime"], |s| (s.api.fmi2SetupExperiment)(s.c, 0, 0.0, 10.0, 1, 5.0));
        refused(&mut s, &["startTime must be finite"], |s| (s.api.fmi2SetupExperiment)(s.c, 0, 0.0, f64::NAN, 0, 0.0));
        refused(&mut s, &["stopTime"], |s| (s.api.fmi2SetupExperiment)(s.c, 0, 0.0, 0.0, 1, f64::INFINITY));
    }
    s.initialize(Some(1.0), &[("significantWaveHeight", 7.0)]);
    let c = s.c;
    let step = s.api.fmi2DoStep;
    for (t, h, words) in [
        (0.0, 0.0, "communicationStepSize must be finite and > 0"),
        (0.0, -0.1, "communicationStepSize must be finite and > 0"),
        (0.0, f64::NAN, "communicationStepSize"),
        (0.0, f64::INFINITY, "communicationStepSize"),
        (0.5, 0.1, "currentCommunicationPoint 0.5 is not the current time 0"),
        (-1e-3, 0.1, "is not the current time"),
        (f64::NAN, 0.1, "is not the current time"),
        (0.0, 1.5, "would pass the stopTime 1"),
    ] {
        refused(&mut s, &["fmi2DoStep", words], |_| unsafe { step(c, t, h, 1) });
    }
    for _ in 0..10 {
        assert_eq!(s.step(0.1), fmi2Status::fmi2OK);
    }
    refused(&mut s, &["stopTime"], |s| s.step(0.1));
    assert!(s.get("heading").is_finite());
}

#[test]
fn instantiate_refuses_bad_arguments_with_a_line_and_returns_null() {
    let (api, description) = linked_ship();
    let log = Log::default();
    let f = log.callbacks();
    let name = CString::new("ship").unwrap();
    let empty = CString::new("").unwrap();
    let guid = CString::new(description.guid.clone()).unwrap();
    let other = CString::new("{12345678-0000-0000-0000-000000000000}").unwrap();
    let null: fmi2String = std::ptr::null();
    for (n, kind, g, words) in [
        (null, fmi2CoSimulation, guid.as_ptr(), "instanceName must be a non-NULL"),
        (empty.as_ptr(), fmi2CoSimulation, guid.as_ptr(), "instanceName must not be empty"),
        (name.as_ptr(), fmi2ModelExchange, guid.as_ptr(), "Model Exchange"),
        (name.as_ptr(), 7, guid.as_ptr(), "fmuType 7"),
        (name.as_ptr(), fmi2CoSimulation, null, "fmuGUID must be a non-NULL"),
        (name.as_ptr(), fmi2CoSimulation, other.as_ptr(), "does not match"),
    ] {
        let c = unsafe { (api.fmi2Instantiate)(n, kind, g, null, &f, 0, 0) };
        assert!(c.is_null(), "{words}");
        let lines = log.take();
        assert_eq!(lines.len(), 1, "{words}: {lines:?}");
        assert!(lines[0].message.contains(words), "{words}: {lines:?}");
    }
    let c = unsafe { (api.fmi2Instantiate)(name.as_ptr(), fmi2CoSimulation, guid.as_ptr(), null, std::ptr::null(), 0, 0) };
    assert!(c.is_null(), "no callbacks, no instance");
}

/// The autopilot's own ranges (wo, samplePeriod, ...), once LadrcAutopilot.fmu exists.
#[test]
fn impossible_autopilot_parameters_are_refused() {
    let (Some(fmu), Some(fmu3)) = (LoadedFmu::fresh("LadrcAutopilot"), LoadedFmu3::fresh("LadrcAutopilot")) else { return };
    impossible_autopilot_parameters(Slave::new(&fmu.api, &fmu.description, "autopilot"));
    impossible_autopilot_parameters(Slave3::new(&fmu3.api, &fmu3.description, "autopilot"));
}

fn impossible_autopilot_parameters<H: Host>(mut s: H) {
    for (name, value) in [
        ("observerBandwidth", 0.0),
        ("observerBandwidth", -1.0),
        ("controlBandwidth", 0.0),
        ("samplePeriod", 0.0),
        ("samplePeriod", -0.1),
        ("rudderLimit", 0.0),
        ("servoRateLimit", f64::NAN),
        ("headingSetpoint", f64::INFINITY),
    ] {
        refused(&mut s, &[&format!("'{name}'")], |s| s.set(name, value));
    }
    s.initialize(None, &[]);
    refused(&mut s, &["'samplePeriod'"], |s| s.set("samplePeriod", 0.2));
    assert_eq!(s.step(0.1), Status::Ok);
}

/// Found by the fuzz test: fmi2DoStep(h = 1e300) never returned (the remaining time of
/// the step stopped decreasing below 2^53 internal steps). Now the ship gives up with
/// Error at once, through either API.
#[test]
fn an_absurdly_long_step_is_refused_at_once_instead_of_hanging() {
    absurdly_long_step(ship());
    absurdly_long_step(ship3());
}

fn absurdly_long_step<H: Host>(mut s: H) {
    s.initialize(None, &[]);
    let started = std::time::Instant::now();
    assert_eq!(s.step(1e300), Status::Error);
    assert!(started.elapsed().as_secs() < 5, "it returned");
    let lines = s.take_log();
    assert_eq!(lines.len(), 1);
    assert!(lines[0].message.contains("internal steps"), "{lines:?}");
    // A refused argument: the instance is as it was and keeps working.
    assert_eq!(s.step(0.1), Status::Ok);
}
