//! Turns at a set rate (`turnMode`), and the design scheduled on the speed.

use crate::tests::test_ship::{closed_loop, started_autopilot, Record, TestShip};
use crate::Parameters;

const DEG: f64 = std::f64::consts::PI / 180.0;
const NOMINAL: f64 = 6.945;

/// The full-load ship at `ratio` times its nominal speed, by the Nomoto scaling.
fn ship_at(ratio: f64) -> TestShip {
    let mut ship = TestShip::full_load(0.0);
    ship.nomoto_gain *= ratio;
    ship.nomoto_time_constant /= ratio;
    ship
}

fn overshoot(records: &[Record], setpoint: f64) -> f64 {
    records.iter().map(|r| r.heading - setpoint).fold(0.0, f64::max)
}

#[test]
fn a_turn_at_a_set_rate_keeps_the_rate_and_lands_without_overshoot() {
    let rate = 10.0 * DEG / 60.0;
    let setpoint = 120.0 * DEG;
    let mut ship = TestShip::full_load(0.0);
    let parameters = Parameters { turn_mode: 2, turn_rate: rate, ..Parameters::default() };
    let mut ap = started_autopilot(&ship, setpoint, parameters);
    let records = closed_loop(&mut ap, &mut ship, |_| setpoint, 1800.0, 0.1);
    let steady: Vec<&Record> = records.iter().filter(|r| (r.outputs.heading_reference_rate - rate).abs() <= 1e-9 * rate).collect();
    let (a, b) = (steady[steady.len() / 2], steady[steady.len() - 1]);
    let measured = (b.heading - a.heading) / (b.time - a.time);
    assert!((measured / rate - 1.0).abs() < 0.01, "{} deg/min", measured / DEG * 60.0);
    assert!(overshoot(&records, setpoint) < 0.2 * DEG);
    assert!(records.iter().all(|r| !r.outputs.off_heading_alarm));
}

#[test]
fn the_design_follows_the_speed_by_the_nomoto_scaling() {
    let ship = TestShip::full_load(0.0);
    let nominal = Parameters::default();
    for (speed, ratio) in [(NOMINAL / 2.0, 0.5), (NOMINAL * 1.5, 1.5), (0.0, 1.0)] {
        let mut ap = started_autopilot(&ship, 0.0, Parameters::default());
        ap.inputs.ship_speed = speed;
        ap.step(0.0, 0.1).unwrap();
        let d = ap.design_parameters().unwrap();
        assert_eq!(d.ship_gain, nominal.ship_gain * ratio, "{speed}");
        assert_eq!(d.ship_time_constant, nominal.ship_time_constant / ratio);
        assert_eq!(d.design_natural_frequency, nominal.design_natural_frequency * ratio);
        assert_eq!(d.reference_natural_frequency, nominal.reference_natural_frequency * ratio);
        // The calculated parameters stay those of the nominal design.
        assert_eq!(ap.gains(), crate::gains::Gains::pole_placement(nominal.ship_gain, nominal.ship_time_constant, 0.025, 0.8));
    }
}

#[test]
fn a_change_of_speed_is_bumpless_and_the_transfer_decays() {
    let mut ship = TestShip::full_load(0.0);
    ship.disturbance = 2e-5;
    let mut ap = started_autopilot(&ship, 0.3, Parameters::default());
    let before = closed_loop(&mut ap, &mut ship, |_| 0.3, 300.0, 0.1);
    let last = before.last().unwrap().outputs.rudder_command;
    // The ship slows down to 60 %: its K and T follow, and the log says so.
    ap.inputs.ship_speed = 0.6 * NOMINAL;
    (ship.nomoto_gain, ship.nomoto_time_constant) = (ship.nomoto_gain * 0.6, ship.nomoto_time_constant / 0.6);
    let after = closed_loop(&mut ap, &mut ship, |_| 0.3, 3600.0, 0.1);
    // The demand of the new gains on the same error differs; the transfer offset takes
    // the difference up.
    let jump = (after[0].outputs.rudder_command - last).abs();
    assert!(jump < 0.02 * DEG, "{} deg", jump / DEG);
    assert!((after.last().unwrap().heading - 0.3).abs() < 0.1 * DEG, "{} deg", (after.last().unwrap().heading - 0.3) / DEG);
}

#[test]
fn a_change_of_turn_mode_in_the_turn_is_bumpless() {
    let mut ship = TestShip::full_load(0.0);
    let setpoint = 60.0 * DEG;
    let mut ap = started_autopilot(&ship, setpoint, Parameters::default());
    let before = closed_loop(&mut ap, &mut ship, |_| setpoint, 60.0, 0.1);
    let mut p = ap.parameters().clone();
    p.turn_mode = 2;
    ap.set_parameters(p).unwrap();
    let after = closed_loop(&mut ap, &mut ship, |_| setpoint, 1800.0, 0.1);
    let jump = (after[0].outputs.rudder_command - before.last().unwrap().outputs.rudder_command).abs();
    let usual = before.windows(2).map(|w| (w[1].outputs.rudder_command - w[0].outputs.rudder_command).abs()).fold(0.0, f64::max);
    assert!(jump <= usual + 1e-9, "{} deg, steps of up to {} deg before", jump / DEG, usual / DEG);
    assert!((after.last().unwrap().heading - setpoint).abs() < 0.05 * DEG, "{} deg", (after.last().unwrap().heading - setpoint) / DEG);
}

#[test]
fn at_half_speed_the_scheduled_loop_is_the_nominal_one_run_slower() {
    // Without the wave filter, whose notch and low-pass are set on the sea's frequencies
    // and so do not scale with the ship.
    let turn = |ratio: f64, connected: bool| {
        let mut ship = ship_at(ratio);
        let setpoint = 20.0 * DEG;
        let mut ap = started_autopilot(&ship, setpoint, Parameters { wave_filter: false, ..Parameters::default() });
        ap.inputs.ship_speed = if connected { ratio * NOMINAL } else { NOMINAL };
        let records = closed_loop(&mut ap, &mut ship, |_| setpoint, 1200.0 / ratio, 0.1);
        let reached = records.iter().find(|r| r.heading >= 0.98 * setpoint).unwrap().time;
        let peak_rudder = records.iter().map(|r| r.rudder.abs()).fold(0.0, f64::max);
        (reached, overshoot(&records, setpoint), peak_rudder)
    };
    let (t0, o0, r0) = turn(1.0, true);
    let (t1, o1, r1) = turn(0.5, true);
    assert!((t1 / t0 - 2.0).abs() < 0.1, "{t1} s against {t0} s");
    assert!((o1 - o0).abs() < 0.1 * DEG, "{} against {} deg", o1 / DEG, o0 / DEG);
    // The steering gear's rate limit is in seconds, not in the ship's time: at half
    // speed the gear has twice the time to follow the first demand of the turn.
    assert!(r1 >= r0 && r1 / r0 - 1.0 < 0.15, "{} against {} deg", r1 / DEG, r0 / DEG);
    let (t2, _, _) = turn(0.5, false);
    assert!((t2 / t1 - 1.0).abs() > 0.1, "{t2} s, scheduled {t1} s");
}
