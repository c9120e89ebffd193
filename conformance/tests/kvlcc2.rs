//! Kvlcc2Ship.fmu through its C API (skipped until build-fmu has made it, a failure
//! under CI, as the other FMUs' tests; `Packaged::fresh`): bad
//! parameters refused with one line naming the variable and the rule, the FMU state
//! got, set, serialized and read back (the trajectory goes on bit for bit), and every
//! alteration of a serialized state refused or stepped without hanging.

use fmi2_export::ffi::fmi2Status;
use fmu_conformance::fmu_file::{LoadedFmu, Packaged};
use fmu_conformance::Slave;

const ERROR: fmi2Status = fmi2Status::fmi2Error;

/// The packaged FMU if it is there and fresh; under CI its absence is a failure.
fn loaded() -> Option<LoadedFmu> {
    LoadedFmu::fresh("Kvlcc2Ship")
}

#[test]
fn bad_parameters_are_refused_with_one_line_naming_them() {
    let Some(fmu) = loaded() else { return };
    let mut s = Slave::new(&fmu.api, &fmu.description, "kvlcc2");
    let cases: [(&str, f64, &str); 7] = [
        ("scale", 3.0, "is not one of the enumeration items"),
        ("propellerSpeed", -1.0, "must be >= 0"),
        ("rudderLimit", 2.0, "must be <= 1.57"),
        ("steeringTimeConstant", 0.0, "must be > 0"),
        ("rudderRateLimit", 0.0, "must be > 0"),
        ("significantWaveHeight", 1e-200, "no finite wave model"),
        ("initialHeading", f64::NAN, "must be a finite number"),
    ];
    for (name, value, rule) in cases {
        let before = s.serialize().unwrap();
        s.log.take();
        assert_eq!(s.set(name, value), ERROR, "{name} = {value}");
        let lines = s.log.take();
        assert_eq!(lines.len(), 1, "{name}: {lines:?}");
        assert!(lines[0].message.contains(&format!("'{name}'")), "{}", lines[0].message);
        assert!(lines[0].message.contains(rule), "{}", lines[0].message);
        assert_eq!(s.serialize().unwrap(), before, "{name}: the instance changed");
    }
    // A rule between parameters (the steering lag of the 7 m model against the step)
    // refuses exit of initialization mode with one line.
    unsafe { assert_eq!((s.api.fmi2EnterInitializationMode)(s.c), fmi2Status::fmi2OK) };
    assert_eq!(s.set("scale", 1.0), fmi2Status::fmi2OK);
    assert_eq!(s.set("steeringTimeConstant", 0.1), fmi2Status::fmi2OK);
    s.log.take();
    assert_eq!(unsafe { (s.api.fmi2ExitInitializationMode)(s.c) }, ERROR);
    let lines = s.log.take();
    assert!(lines.len() == 1 && lines[0].message.contains("internalStepSize"), "{lines:?}");
    assert_eq!(s.set("internalStepSize", 0.01), fmi2Status::fmi2OK);
    assert_eq!(unsafe { (s.api.fmi2ExitInitializationMode)(s.c) }, fmi2Status::fmi2OK);
    assert_eq!(s.step(0.1), fmi2Status::fmi2OK);
    assert_eq!(s.get("shipLength"), 7.0);
}

#[test]
fn the_fmu_state_restores_and_the_trajectory_goes_on_bit_for_bit() {
    let Some(fmu) = loaded() else { return };
    for spectrum in [1.0, 2.0] {
        let mut s = Slave::new(&fmu.api, &fmu.description, "kvlcc2");
        s.initialize(None, &[("significantWaveHeight", 7.0), ("waveSpectrum", spectrum)]);
        assert_eq!(s.set("rudderCommand", 0.3), fmi2Status::fmi2OK);
        for _ in 0..50 {
            assert_eq!(s.step(0.5), fmi2Status::fmi2OK);
        }
        let saved = s.serialize().unwrap();
        let run = |s: &mut Slave| {
            (0..40)
                .map(|_| {
                    assert_eq!(s.step(0.5), fmi2Status::fmi2OK);
                    ["heading", "speed", "northPosition", "eastPosition", "driftAngle"].map(|n| s.get(n).to_bits())
                })
                .collect::<Vec<_>>()
        };
        let first = run(&mut s);
        let time = s.time;
        s.restore(&saved).unwrap();
        s.time = time - 20.0;
        assert_eq!(run(&mut s), first, "waveSpectrum {spectrum}");
    }
}

#[test]
fn every_alteration_of_every_field_is_refused_or_steps() {
    let Some(fmu) = loaded() else { return };
    let mut s = Slave::new(&fmu.api, &fmu.description, "kvlcc2");
    s.initialize(None, &[("significantWaveHeight", 7.0)]);
    assert_eq!(s.set("rudderCommand", -0.2), fmi2Status::fmi2OK);
    for _ in 0..20 {
        assert_eq!(s.step(0.5), fmi2Status::fmi2OK);
    }
    let good = s.serialize().unwrap();
    let found = fmu_conformance::fmu_state::alter_every_field(&mut s, &good, 0.5);
    println!("kvlcc2: {found:?}");
    assert!(found.refused > 100 && found.accepted > 10, "{found:?}");
    assert_eq!(found.refused + found.accepted, fmu_conformance::fmu_state::applicable_alterations(&good), "{found:?}");
    assert_eq!(found.stepped + found.failed_steps, found.accepted, "{found:?}");
}
