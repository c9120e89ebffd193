//! Long runs at Hs = 7 m through the C API: 24 simulated hours (6 in a debug build;
//! LONG_RUN_HOURS overrides) of the ship alone, and of the closed loop with
//! LadrcAutopilot.fmu holding and turning (once `build-fmu` has made it). No value may
//! become NaN, the heading reference must not drift, and the statistics of the first
//! hour must match those of the last within their own sampling error (4 standard
//! errors, estimated from ten 6-minute blocks per hour).

use fmi2_export::ffi::fmi2Status;
use fmu_conformance::closed_loop::ClosedLoop;
use fmu_conformance::fmu_file::{linked_ship, LoadedFmu, Packaged};
use fmu_conformance::statistics::{window, WindowStatistics};
use fmu_conformance::Slave;
use std::f64::consts::PI;

const STEP: f64 = 0.1;
const PER_SECOND: usize = 10;
const HOUR: usize = 3600;
const SIGMAS: f64 = 4.0;

fn hours() -> usize {
    std::env::var("LONG_RUN_HOURS").ok().and_then(|h| h.parse().ok()).unwrap_or(if cfg!(debug_assertions) { 6 } else { 24 })
}

fn sea() -> Vec<(&'static str, f64)> {
    vec![("significantWaveHeight", 7.0), ("waveSeed", 11.0)]
}

/// The sea of the ship-alone run: a wave damping other than the default 0.2567, so the
/// run checks that the parameter reaches the waves (issue 14).
fn sea_alone() -> Vec<(&'static str, f64)> {
    let mut sea = sea();
    sea.push(("waveDamping", 0.35));
    sea
}

fn ship() -> Slave {
    let (api, description) = linked_ship();
    Slave::new(&api, &description, "ship")
}

fn wrap(angle: f64) -> f64 {
    (angle + PI).rem_euclid(2.0 * PI) - PI
}

fn report(what: &str, first: &WindowStatistics, last: &WindowStatistics) {
    println!(
        "{what}: first hour std {:.5} ± {:.5}, mean {:+.5} ± {:.5}, up-crossing period {:.3} ± {:.3} s; \
         last hour std {:.5} ± {:.5}, mean {:+.5} ± {:.5}, period {:.3} ± {:.3} s (z = {:+.2}, {:+.2}, {:+.2})",
        first.standard_deviation.value, first.standard_deviation.error, first.mean.value, first.mean.error,
        first.up_crossing_period.value, first.up_crossing_period.error,
        last.standard_deviation.value, last.standard_deviation.error, last.mean.value, last.mean.error,
        last.up_crossing_period.value, last.up_crossing_period.error,
        first.standard_deviation.z_score(&last.standard_deviation), first.mean.z_score(&last.mean),
        first.up_crossing_period.z_score(&last.up_crossing_period),
    );
}

/// First and last hour of a 1 Hz signal: the same stationary process.
fn unchanged(what: &str, samples: &[f64]) {
    let first = window(&samples[..HOUR], 1.0, 10);
    let last = window(&samples[samples.len() - HOUR..], 1.0, 10);
    report(what, &first, &last);
    assert!(first.standard_deviation.agrees_with(&last.standard_deviation, SIGMAS), "{what}: std changed");
    assert!(first.mean.agrees_with(&last.mean, SIGMAS), "{what}: mean changed");
    assert!(first.up_crossing_period.agrees_with(&last.up_crossing_period, SIGMAS), "{what}: period changed");
}

#[test]
fn a_day_at_sea_alone_stays_finite_and_its_waves_stationary() {
    let mut s = ship();
    s.initialize(None, &sea_alone());
    let outputs = ["heading", "yawRate", "rudderAngle", "lowFrequencyHeading", "waveHeading", "waveYawAcceleration"];
    let mut wave_heading = Vec::new();
    let steps = hours() * HOUR * PER_SECOND;
    for k in 1..=steps {
        assert_eq!(s.step(STEP), fmi2Status::fmi2OK, "{:?}", s.log.lines());
        if k % PER_SECOND == 0 {
            for name in outputs {
                let x = s.get(name);
                assert!(x.is_finite(), "{name} = {x} at t = {} s", s.time);
            }
            wave_heading.push(s.get("waveHeading"));
        }
    }
    assert!((s.time - (hours() * HOUR) as f64).abs() < 1e-6, "time {}", s.time);
    unchanged("waveHeading [rad]", &wave_heading);
    // And both hours are the sea of the parameters the FMU reports: std = gain *
    // sqrt(var(y_w)), var(y_w) = lambda wp S(wp) of the linear wave model (eq. 8 with
    // Kw = 2 lambda wp sqrt(S(wp))), Pierson-Moskowitz written out here (eqs. 6, 9).
    let (hs, damping, gain) = (s.get("significantWaveHeight"), s.get("waveDamping"), s.get("waveHeadingGain"));
    assert_eq!((hs, damping), (7.0, 0.35), "the parameters of sea_alone()");
    let b = 3.11 / (hs * hs);
    let wp = (0.8 * b).powf(0.25);
    let spectrum = 8.1e-3 * 9.81 * 9.81 * wp.powi(-5) * (-b * wp.powi(-4)).exp();
    let theory = gain * (damping * wp * spectrum).sqrt();
    for part in [&wave_heading[..HOUR], &wave_heading[wave_heading.len() - HOUR..]] {
        let w = window(part, 1.0, 10);
        let z = (w.standard_deviation.value - theory) / w.standard_deviation.error;
        println!("waveHeading std {:.5} vs linear wave model {theory:.5} rad (z = {z:+.2})", w.standard_deviation.value);
        assert!(z.abs() < SIGMAS);
    }
}

/// 0 deg for two hours, 30 deg for two hours, and so on.
fn setpoint(t: f64) -> f64 {
    if (t / 7200.0) as usize % 2 == 0 { 0.0 } else { 30f64.to_radians() }
}

#[test]
fn a_day_of_holding_and_turning_with_the_autopilot() {
    let Some(fmu) = LoadedFmu::fresh("LadrcAutopilot") else { return };
    let autopilot = Slave::new(&fmu.api, &fmu.description, "autopilot");
    let mut cl = ClosedLoop::new(ship(), autopilot, &sea(), &[], setpoint(0.0));
    let hours = hours();
    let steps = hours * HOUR * PER_SECOND;
    let (mut wave_heading, mut error) = (Vec::new(), Vec::new());
    let (mut rudder_travel, mut last_rudder) = (0.0, 0.0);
    let mut turns = 0;
    for k in 0..steps {
        let t = k as f64 * STEP;
        cl.step(STEP, setpoint(t)).unwrap_or_else(|e| panic!("t = {t}: {e}"));
        let end = t + STEP;
        let rudder = cl.ship.get("rudderAngle");
        rudder_travel += (rudder - last_rudder).abs();
        last_rudder = rudder;
        if (k + 1) % PER_SECOND == 0 {
            for name in ["rudderCommand", "headingReference", "estimatedHeading", "estimatedYawRate", "estimatedDisturbance"] {
                assert!(cl.autopilot.get(name).is_finite(), "{name} at t = {end}");
            }
            let heading = cl.ship.get("heading");
            assert!(heading.is_finite() && rudder.is_finite(), "t = {end}");
            wave_heading.push(cl.ship.get("waveHeading"));
            error.push(wrap(heading - setpoint(t)));
        }
        // At the end of each two-hour hold the reference has settled on the setpoint.
        if ((k + 1) % (2 * HOUR * PER_SECOND)) == 0 {
            turns += 1;
            let reference = cl.autopilot.get("headingReference");
            assert!(wrap(reference - setpoint(t)).abs() < 1e-4, "reference {reference} vs setpoint {} at t = {end}", setpoint(t));
        }
    }
    assert!(cl.ship.log.is_empty() && cl.autopilot.log.is_empty(), "{:?} {:?}", cl.ship.log.lines(), cl.autopilot.log.lines());
    println!("closed loop: {hours} h, {turns} holds, rudder travel {:.1} deg/h", rudder_travel.to_degrees() / hours as f64);
    unchanged("waveHeading in the closed loop [rad]", &wave_heading);
    // The second hour of the first hold and of the last hold (the turns are over).
    let last_hold_end = (hours / 2) * 2 * HOUR;
    unchanged("heading error, second hour of a hold [rad]", &[&error[HOUR..2 * HOUR], &error[last_hold_end - HOUR..last_hold_end]].concat());
}
