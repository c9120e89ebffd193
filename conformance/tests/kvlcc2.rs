//! Kvlcc2Ship.fmu through its C APIs, FMI 2.0 and FMI 3.0 (skipped until build-fmu has
//! made it, a failure under CI, as the other FMUs' tests; `Packaged::fresh`): bad
//! parameters refused with one line naming the variable and the rule, the FMU state
//! got, set, serialized and read back (the trajectory goes on bit for bit), and every
//! alteration of a serialized state refused or stepped without hanging.

use fmu_conformance::fmu_file::{LoadedFmu, LoadedFmu3, Packaged};
use fmu_conformance::host::{Host, Status};
use fmu_conformance::{Slave, Slave3};

/// Runs `check` on a new instance through each API, if the packaged FMUs are there and
/// fresh (under CI their absence is a failure).
fn through_both_apis(check2: impl Fn(Slave), check3: impl Fn(Slave3)) {
    let (Some(fmu), Some(fmu3)) = (LoadedFmu::fresh("Kvlcc2Ship"), LoadedFmu3::fresh("Kvlcc2Ship")) else { return };
    check2(Slave::new(&fmu.api, &fmu.description, "kvlcc2"));
    check3(Slave3::new(&fmu3.api, &fmu3.description, "kvlcc2"));
}

#[test]
fn bad_parameters_are_refused_with_one_line_naming_them() {
    through_both_apis(bad_parameters, bad_parameters);
}

fn bad_parameters<H: Host>(mut s: H) {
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
        s.take_log();
        assert_eq!(s.set(name, value), Status::Error, "{name} = {value}");
        let lines = s.take_log();
        assert_eq!(lines.len(), 1, "{name}: {lines:?}");
        assert!(lines[0].message.contains(&format!("'{name}'")), "{}", lines[0].message);
        assert!(lines[0].message.contains(rule), "{}", lines[0].message);
        assert_eq!(s.serialize().unwrap(), before, "{name}: the instance changed");
    }
    // A rule between parameters (the steering lag of the 7 m model against the step)
    // refuses exit of initialization mode with one line.
    assert_eq!(s.enter_initialization_mode(0.0, None), Status::Ok);
    assert_eq!(s.set("scale", 1.0), Status::Ok);
    assert_eq!(s.set("steeringTimeConstant", 0.1), Status::Ok);
    s.take_log();
    assert_eq!(s.exit_initialization_mode(), Status::Error);
    let lines = s.take_log();
    assert!(lines.len() == 1 && lines[0].message.contains("internalStepSize"), "{lines:?}");
    assert_eq!(s.set("internalStepSize", 0.01), Status::Ok);
    assert_eq!(s.exit_initialization_mode(), Status::Ok);
    assert_eq!(s.step(0.1), Status::Ok);
    assert_eq!(s.get("shipLength"), 7.0);
}

#[test]
fn the_fmu_state_restores_and_the_trajectory_goes_on_bit_for_bit() {
    for spectrum in [1.0, 2.0] {
        through_both_apis(|s| state_restores(s, spectrum), |s| state_restores(s, spectrum));
    }
}

fn state_restores<H: Host>(mut s: H, spectrum: f64) {
    s.initialize(None, &[("significantWaveHeight", 7.0), ("waveSpectrum", spectrum)]);
    assert_eq!(s.set("rudderCommand", 0.3), Status::Ok);
    for _ in 0..50 {
        assert_eq!(s.step(0.5), Status::Ok);
    }
    let saved = s.serialize().unwrap();
    let run = |s: &mut H| {
        (0..40)
            .map(|_| {
                assert_eq!(s.step(0.5), Status::Ok);
                ["heading", "speed", "northPosition", "eastPosition", "driftAngle"].map(|n| s.get(n).to_bits())
            })
            .collect::<Vec<_>>()
    };
    let first = run(&mut s);
    let time = s.time();
    s.restore(&saved).unwrap();
    s.set_time(time - 20.0);
    assert_eq!(run(&mut s), first, "{}, waveSpectrum {spectrum}", s.abi());
}

#[test]
fn every_alteration_of_every_field_is_refused_or_steps() {
    through_both_apis(every_alteration, every_alteration);
}

fn every_alteration<H: Host>(mut s: H) {
    s.initialize(None, &[("significantWaveHeight", 7.0)]);
    assert_eq!(s.set("rudderCommand", -0.2), Status::Ok);
    for _ in 0..20 {
        assert_eq!(s.step(0.5), Status::Ok);
    }
    let good = s.serialize().unwrap();
    let found = fmu_conformance::fmu_state::alter_every_field(&mut s, &good, 0.5);
    println!("kvlcc2, {}: {found:?}", s.abi());
    assert!(found.refused > 100 && found.accepted > 10, "{found:?}");
    assert_eq!(found.refused + found.accepted, fmu_conformance::fmu_state::applicable_alterations(&good), "{found:?}");
    assert_eq!(found.stepped + found.failed_steps, found.accepted, "{found:?}");
}
