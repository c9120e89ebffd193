//! Serialized FMU states that must be refused by NomotoShip with Error and one log
//! line, through FMI 2.0 and FMI 3.0 alike, leaving the instance as it was: every truncation, every single-bit corruption,
//! an older format version, the same model from another build (other GUID), a state of
//! another FMU (a second test model of this file, and LadrcAutopilot once it is built),
//! and FMU-state pointers of another FMU; and states whose content was edited and
//! re-sealed so that it breaks a rule of the ship (issue 12: some hung the next
//! fmi2DoStep). (Restoring in another process is in tests/test_ship_fmu.py.)

use fmi2_export::ffi::*;
use fmi2_export::{abi, Model};
use fmu_conformance::fmu_file::{linked_ship, linked_ship3, LoadedFmu, LoadedFmu3, Packaged};
use fmu_conformance::host::{Host, Status};
use fmu_conformance::{Log, Slave, Slave3};
use serde::{Deserialize, Serialize};
use std::ffi::CString;

const XML: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Tank" guid="@GUID@">
  <CoSimulation modelIdentifier="Tank"/>
  <LogCategories>
    <Category name="logStatusError"/><Category name="logStatusWarning"/><Category name="logCalls"/>
  </LogCategories>
  <ModelVariables>
    <ScalarVariable name="level" valueReference="0" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
  </ModelVariables>
  <ModelStructure><Outputs><Unknown index="1"/></Outputs></ModelStructure>
</fmiModelDescription>"#;

/// A second FMU of the same layer, never exported: its states must not fit the ship.
#[derive(Clone, Serialize, Deserialize)]
struct Tank {
    level: f64,
}

impl Model for Tank {
    const MODEL_DESCRIPTION: &'static str = XML;
    fn new() -> Self {
        Tank { level: 1.0 }
    }
    fn get_real(&self, vr: u32) -> Option<f64> {
        (vr == 0).then_some(self.level)
    }
    fn set_real(&mut self, _vr: u32, _value: f64) -> Result<(), String> {
        Err("nothing to set".into())
    }
    fn initialize(&mut self, _start_time: f64) -> Result<(), String> {
        Ok(())
    }
    fn check_restored(&self, _restored: fmi2_export::Restored) -> Result<(), String> {
        if self.level > 0.0 { Ok(()) } else { Err("the level must be > 0".into()) }
    }
    fn step(&mut self, _time: f64, step_size: f64) -> Result<(), String> {
        self.level *= 1.0 - 0.01 * step_size;
        Ok(())
    }
}

fn fnv1a64(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325u64, |h, b| (h ^ u64::from(*b)).wrapping_mul(0x0000_0100_0000_01b3))
}

/// Re-seals a modified buffer with a valid checksum, so only the intended defect remains.
fn reseal(mut bytes: Vec<u8>) -> Vec<u8> {
    let n = bytes.len() - 8;
    let sum = fnv1a64(&bytes[..n]);
    bytes[n..].copy_from_slice(&sum.to_le_bytes());
    bytes
}

/// The linked ship through FMI 2.0.
fn ship2() -> Slave {
    let (api, description) = linked_ship();
    Slave::new(&api, &description, "ship")
}

/// The linked ship through FMI 3.0.
fn ship3() -> Slave3 {
    let (api, description) = linked_ship3();
    Slave3::new(&api, &description, "ship")
}

fn stepped<H: Host>(mut s: H) -> H {
    s.initialize(None, &[("significantWaveHeight", 7.0)]);
    for _ in 0..20 {
        assert_eq!(s.step(0.5), Status::Ok);
    }
    s
}

/// `bytes` must be refused by deserialization with one line containing `why`.
fn refused<H: Host>(s: &mut H, bytes: &[u8], why: &str) {
    let before = s.serialize().unwrap();
    s.take_log();
    let (status, handed_out) = s.deserialize(bytes);
    let lines = s.take_log();
    let abi = s.abi();
    assert_eq!(status, Status::Error, "{abi}: {why}: accepted");
    assert!(!handed_out, "{abi}: {why}: a state was handed out");
    assert_eq!(lines.len(), 1, "{abi}: {why}: {lines:?}");
    assert!(lines[0].message.contains(why), "{abi}: expected '{why}' in {}", lines[0].message);
    assert_eq!(s.serialize().unwrap(), before);
}

#[test]
fn every_truncation_and_every_single_bit_corruption_is_refused() {
    truncations_and_corruptions(stepped(ship2()));
    truncations_and_corruptions(stepped(ship3()));
}

fn truncations_and_corruptions<H: Host>(mut s: H) {
    let good = s.serialize().unwrap();
    for length in 0..good.len() {
        // Either too short for a field, or the payload length no longer fits.
        refused(&mut s, &good[..length], "serialized FMU state refused");
    }
    for position in 0..good.len() {
        let mut bad = good.clone();
        bad[position] ^= 1 << (position % 8);
        refused(&mut s, &bad, "serialized FMU state refused");
    }
    let mut longer = good.clone();
    longer.push(0);
    refused(&mut s, &longer, "trailing bytes");
    // And the good one still restores, bit for bit.
    let heading = s.get("heading");
    assert_eq!(s.step(0.5), Status::Ok);
    s.restore(&good).unwrap();
    assert_eq!(s.get("heading"), heading);
    assert_eq!(s.serialize().unwrap(), good);
}

#[test]
fn an_older_format_version_and_another_build_are_refused_even_when_sealed() {
    versions_and_builds(stepped(ship2()));
    versions_and_builds(stepped(ship3()));
}

fn versions_and_builds<H: Host>(mut s: H) {
    let good = s.serialize().unwrap();
    let mut older = good.clone();
    older[8..12].copy_from_slice(&0u32.to_le_bytes());
    refused(&mut s, &reseal(older), "format version 0");
    let mut newer = good.clone();
    newer[8..12].copy_from_slice(&2u32.to_le_bytes());
    refused(&mut s, &reseal(newer), "format version 2");
    // The GUID starts after magic, version and its length: change one hex digit.
    let mut other_build = good.clone();
    other_build[17] = if other_build[17] == b'0' { b'1' } else { b'0' };
    refused(&mut s, &reseal(other_build), "it belongs to the FMU with GUID");
    // A state name the format does not know, same length, sealed.
    let needle = b"\"StepComplete\"";
    let at = good.windows(needle.len()).position(|w| w == needle).expect("the state is recorded by name");
    let mut bogus_state = good.clone();
    bogus_state[at..at + needle.len()].copy_from_slice(b"\"StepComplote\"");
    refused(&mut s, &reseal(bogus_state), "unreadable content");
    refused(&mut s, b"RSFMI2ST", "truncated");
    refused(&mut s, &[0u8; 64], "not an FMU state of this exporter");
}

#[test]
fn states_of_another_fmu_are_refused_as_bytes_and_as_pointers() {
    let log = Log::default();
    let f = log.callbacks();
    let name = CString::new("tank").unwrap();
    let guid = CString::new(fmi2_description::guid_of_template(XML)).unwrap();
    let tank = unsafe { abi::instantiate::<Tank>(name.as_ptr(), fmi2CoSimulation, guid.as_ptr(), std::ptr::null(), &f, 0, 0) };
    assert!(!tank.is_null(), "{:?}", log.lines());
    let mut s = stepped(ship2());
    unsafe {
        let mut tank_state: fmi2FMUstate = std::ptr::null_mut();
        assert_eq!(abi::get_fmu_state::<Tank>(tank, &mut tank_state), fmi2Status::fmi2OK);
        let mut size = 0;
        assert_eq!(abi::serialized_fmu_state_size::<Tank>(tank, tank_state, &mut size), fmi2Status::fmi2OK);
        let mut bytes = vec![0u8; size];
        assert_eq!(abi::serialize_fmu_state::<Tank>(tank, tank_state, bytes.as_mut_ptr() as *mut fmi2Byte, size), fmi2Status::fmi2OK);
        refused(&mut s, &bytes, "it belongs to the FMU with GUID");

        // A Tank FMUstate pointer handed to the ship, and a ship state to the Tank.
        let before = s.serialize().unwrap();
        s.log.take();
        assert_eq!((s.api.fmi2SetFMUstate)(s.c, tank_state), fmi2Status::fmi2Error);
        let mut size = 0;
        assert_eq!((s.api.fmi2SerializedFMUstateSize)(s.c, tank_state, &mut size), fmi2Status::fmi2Error);
        let mut pointer = tank_state;
        assert_eq!((s.api.fmi2FreeFMUstate)(s.c, &mut pointer), fmi2Status::fmi2Error);
        assert_eq!(pointer, tank_state, "not freed by the wrong FMU");
        let lines = s.log.take();
        assert_eq!(lines.len(), 3, "{lines:?}");
        assert!(lines.iter().all(|l| l.message.contains("belongs to another FMU")), "{lines:?}");
        assert_eq!(s.serialize().unwrap(), before);

        let ship_bytes = s.serialize().unwrap();
        let mut into_tank: fmi2FMUstate = std::ptr::null_mut();
        let status = abi::de_serialize_fmu_state::<Tank>(tank, ship_bytes.as_ptr() as *const fmi2Byte, ship_bytes.len(), &mut into_tank);
        assert_eq!(status, fmi2Status::fmi2Error);
        assert!(into_tank.is_null());
        // A ship component handed to the Tank's functions.
        assert_eq!(abi::do_step::<Tank>(s.c, 10.0, 0.1, 1), fmi2Status::fmi2Error);
        assert_eq!(s.step(0.5), fmi2Status::fmi2OK, "the ship is untouched");

        assert_eq!(abi::free_fmu_state::<Tank>(tank, &mut tank_state), fmi2Status::fmi2OK);
        abi::free_instance::<Tank>(tank);
    }
}

#[test]
fn states_of_the_autopilot_fmu_are_refused_by_the_ship_and_the_other_way() {
    let (Some(fmu), Some(fmu3)) = (LoadedFmu::fresh("LadrcAutopilot"), LoadedFmu3::fresh("LadrcAutopilot")) else { return };
    autopilot_and_ship(Slave::new(&fmu.api, &fmu.description, "autopilot"), stepped(ship2()));
    autopilot_and_ship(Slave3::new(&fmu3.api, &fmu3.description, "autopilot"), stepped(ship3()));
}

fn autopilot_and_ship<H: Host>(mut autopilot: H, mut ship: H) {
    autopilot.initialize(None, &[]);
    assert_eq!(autopilot.step(0.1), Status::Ok);
    refused(&mut ship, &autopilot.serialize().unwrap(), "it belongs to the FMU with GUID");
    refused(&mut autopilot, &ship.serialize().unwrap(), "it belongs to the FMU with GUID");
}

/// Edited and re-sealed content that breaks a rule of the ship is refused, naming the
/// rule; before issue 12 each was accepted, and the first three hung the next
/// fmi2DoStep (an endless cell loop, an endless cell, a noise generator stuck at 0).
#[test]
fn resealed_states_with_edited_content_are_refused_by_their_rules() {
    edited_content(stepped(ship2()), ship2());
    edited_content(stepped(ship3()), ship3());
}

/// `s` stepped, `fresh` just instantiated.
fn edited_content<H: Host>(mut s: H, fresh: H) {
    use fmu_conformance::fmu_state::edited;
    use serde_json::json;
    let good = s.serialize().unwrap();
    type Edit = fn(&mut serde_json::Value);
    let forged: [(Edit, &str); 15] = [
        (|j| j["model"]["parameters"]["internal_step_size"] = json!(-0.01), "'internalStepSize' must be >= 0.0001"),
        (|j| j["model"]["cell_elapsed"] = json!(1e30), "the time spent in the current noise cell"),
        (|j| j["model"]["noise"]["uniform"]["state"] = json!([0, 0, 0, 0]), "all zero"),
        (|j| j["model"]["noise"]["spare"] = json!(-1e300), "the spare noise sample"),
        (|j| j["model"]["noise_sample"] = json!(1e9), "the noise sample 1000000000"),
        (|j| j["state"] = json!("Fatal"), "the FMI state 'fatal'"),
        (|j| j["time"] = json!(3.0), "the ship's clock, 10 s after its start, is not at 3 s, the communication point 3 s"),
        (|j| j["model"]["cell_index"] = json!(7), "the ship's clock, 0.07 s after its start, is not at 10 s"),
        (|j| j["drift"] = json!(7.0), "the ship's clock, 10 s after its start, is not at 3 s, the communication point 10 s"),
        (|j| j["model"]["initialized"] = json!(false), "the ship is not initialized"),
        (|j| j["model"]["parameters"]["steering_time_constant"] = json!(0.005), "internalStepSize 0.01 s is too large"),
        (|j| j["model"]["parameters"]["nomoto_gain"] = json!(-1.0), "'nomotoGain' must be > 0"),
        (|j| j["model"]["calculated"]["nomoto_gain"] = json!(5.0), "the calculated parameters are not those"),
        (|j| j["model"]["state"]["rudder_angle"] = json!(2.0), "the rudder angle 2 rad is beyond rudderLimit"),
        (|j| j["model"]["parameters"]["initial_heading"] = json!(1e300), "'initialHeading' must be <= 62.83"),
    ];
    for (edit, why) in forged {
        refused(&mut s, &edited(&good, edit), why);
    }
    // Before initialization the ship must be what its parameters give.
    let before = fresh.serialize().unwrap();
    let moved: Edit = |j| j["model"]["state"]["low_frequency_heading"] = json!(0.5);
    let mut fresh = fresh;
    refused(&mut fresh, &edited(&before, moved), "the initial state of its parameters");
    // An edit that keeps every rule is a state the ship could be in, and it steps.
    let turned: Edit = |j| j["model"]["state"]["low_frequency_heading"] = json!(0.5);
    s.restore(&edited(&good, turned)).unwrap();
    assert!((s.get("lowFrequencyHeading") - 0.5).abs() < 1e-12);
    assert_eq!(s.step(0.5), Status::Ok);
}

/// Every field of a stepped ship's state negated, scaled by 1e-300, 1e30 or 1e300,
/// zeroed, nulled, made a list of zeros or removed, and re-sealed: each is refused or,
/// accepted, steps without hanging (before issue 12 a negated internal step size
/// hung the step).
#[test]
fn every_alteration_of_every_field_is_refused_or_steps() {
    every_alteration(stepped(ship2()));
    every_alteration(stepped(ship3()));
}

fn every_alteration<H: Host>(mut s: H) {
    let good = s.serialize().unwrap();
    let found = fmu_conformance::fmu_state::alter_every_field(&mut s, &good, 0.5);
    println!("ship, {}: {found:?}", s.abi());
    assert!(found.refused > 100 && found.accepted > 10, "{found:?}");
    assert_eq!(found.refused + found.accepted, fmu_conformance::fmu_state::applicable_alterations(&good), "{found:?}");
    assert_eq!(found.stepped + found.failed_steps, found.accepted, "{found:?}");
}
