//! A seeded fuzz test of LadrcAutopilot through the C functions of its packaged FMU,
//! FMI 2.0 and FMI 3.0 alike:
//! random sets of every variable (settable or not) with often hostile values, random
//! steps (some huge, some from the wrong time), reads, state round trips and resets,
//! in step mode. The oracle: every call returns OK or Error, never panics; an Error logs
//! exactly one line and changes nothing (the serialized state is equal); after a
//! successful step every Real output is finite.
//!
//! Bounded in time: FUZZ_SECONDS per API (default 4 s; CI), FUZZ_SEED (default 1).

use fmi2_description::BaseType;
use fmu_conformance::fmu_file::{LoadedFmu, LoadedFmu3, Packaged};
use fmu_conformance::host::{Host, Status};
use fmu_conformance::rng::Rng;
use fmu_conformance::{Slave, Slave3};
use std::time::{Duration, Instant};

/// Runs `check` on a new autopilot instance through each API, if the packaged FMUs are
/// there and fresh (under CI their absence is a failure).
fn through_both_apis(check2: impl Fn(Slave), check3: impl Fn(Slave3)) {
    let (Some(fmu), Some(fmu3)) = (LoadedFmu::fresh("LadrcAutopilot"), LoadedFmu3::fresh("LadrcAutopilot")) else { return };
    check2(Slave::new(&fmu.api, &fmu.description, "autopilot"));
    check3(Slave3::new(&fmu3.api, &fmu3.description, "autopilot"));
}

fn env_or<T: std::str::FromStr>(name: &str, default: T) -> T {
    std::env::var(name).ok().and_then(|s| s.parse().ok()).unwrap_or(default)
}

#[test]
fn random_calls_keep_the_autopilot_consistent() {
    through_both_apis(random_calls, random_calls);
}

fn random_calls<H: Host>(mut s: H) {
    s.initialize(None, &[]);
    let mut rng = Rng::new(env_or("FUZZ_SEED", 1));
    let budget = Duration::from_secs_f64(env_or("FUZZ_SECONDS", 4.0));
    let variables: Vec<_> = s.description().variables.clone();
    let reals: Vec<_> = variables.iter().filter(|v| v.access_type() == BaseType::Real).cloned().collect();
    let started = Instant::now();
    let (mut calls, mut refused) = (0u64, 0u64);
    while started.elapsed() < budget {
        let before = s.serialize().expect("serialize");
        s.take_log();
        let (what, status) = match rng.below(10) {
            0..=3 => {
                let v = rng.pick(&variables).clone();
                let value = if rng.chance(0.5) {
                    rng.nasty_real()
                } else {
                    match &v.min {
                        Some(min) => rng.uniform(*min, v.max.unwrap_or(min + 10.0)),
                        None => rng.uniform(-10.0, 10.0),
                    }
                };
                (format!("set {} = {value}", v.name), s.set(&v.name, value))
            }
            4..=7 => {
                let h = if rng.chance(0.9) { *rng.pick(&[0.05, 0.1, 0.3, 1.0, 7.5]) } else { rng.nasty_real() };
                let status = if rng.chance(0.05) {
                    let wrong = s.time() + 1.0;
                    s.do_step(wrong, h)
                } else {
                    s.step(h)
                };
                if status == Status::Ok {
                    for v in &reals {
                        let x = s.get(&v.name);
                        assert!(x.is_finite(), "after step {h}: '{}' = {x}", v.name);
                    }
                }
                (format!("doStep {h}"), status)
            }
            8 => {
                let bytes = before.clone();
                (String::from("restore"), s.restore(&bytes).err().unwrap_or(Status::Ok))
            }
            _ => {
                let v = rng.pick(&variables).clone();
                let x = s.get(&v.name);
                assert!(x.is_finite(), "'{}' reads {x}", v.name);
                (format!("get {}", v.name), Status::Ok)
            }
        };
        calls += 1;
        let lines = s.take_log();
        let what = format!("{}: {what}", s.abi());
        assert!(lines.iter().all(|l| !l.message.contains("internal error")), "{what}: {lines:?}");
        match status {
            Status::Ok => assert!(lines.is_empty(), "{what}: OK but logged {lines:?}"),
            Status::Error => {
                refused += 1;
                if let Ok(path) = std::env::var("FUZZ_DUMP") {
                    std::fs::write(path, &before).ok();
                }
                assert_eq!(lines.len(), 1, "{what}: {lines:?}");
                assert!(s.serialize().expect("serialize after a refusal") == before, "{what} changed the instance: {lines:?}; before: {}", String::from_utf8_lossy(&before[62..before.len().min(1500)]));
            }
            other => panic!("{what}: status {other:?}"),
        }
        if rng.chance(0.002) {
            assert_eq!(s.reset(), Status::Ok);
            s.initialize(None, &[]);
        }
    }
    eprintln!("fuzz_autopilot, {}: {calls} calls, {refused} refused, in {:.1} s", s.abi(), started.elapsed().as_secs_f64());
    assert!(calls > 100 && refused > 0 && refused < calls);
}

/// Every field of a stepped autopilot's state negated, scaled, zeroed, nulled, made a
/// list of zeros or removed, and re-sealed: each is refused or, accepted, steps without
/// hanging (before issue 12 a negated sample period of the clock hung the step).
#[test]
fn every_alteration_of_every_field_is_refused_or_steps() {
    through_both_apis(every_alteration, every_alteration);
}

fn every_alteration<H: Host>(mut s: H) {
    s.initialize(None, &[]);
    s.set("headingSetpoint", 0.3);
    for _ in 0..30 {
        assert_eq!(s.step(0.25), Status::Ok);
    }
    let good = s.serialize().unwrap();
    let found = fmu_conformance::fmu_state::alter_every_field(&mut s, &good, 0.25);
    println!("autopilot, {}: {found:?}", s.abi());
    assert!(found.refused > 100 && found.accepted > 10, "{found:?}");
    assert_eq!(found.refused + found.accepted, fmu_conformance::fmu_state::applicable_alterations(&good), "{found:?}");
    assert_eq!(found.stepped + found.failed_steps, found.accepted, "{found:?}");
}
