//! Turns at a set rate or radius (`turnMode`), and the design scheduled on the speed.

use crate::autopilot::Autopilot;
use crate::tests::test_ship::{closed_loop, Record, TestShip};

const DEG: f64 = std::f64::consts::PI / 180.0;
const NOMINAL: f64 = 6.945;

fn autopilot(ship: &TestShip, setpoint: f64, configure: impl FnOnce(&mut crate::Parameters), speed: f64) -> Autopilot {
    let mut p = crate::Parameters::default();
    configure(&mut p);
    let mut autopilot = Autopilot::with_parameters(p).unwrap();
    autopilot.inputs.heading_setpoint = setpoint;
    autopilot.inputs.heading = ship.measured_heading();
    autopilot.inputs.rudder_angle = ship.rudder;
    autopilot.inputs.ship_speed = speed;
    autopilot.initialize(0.0).unwrap();
    autopilot
}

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

/// The mean yaw rate over the middle of the time the reference turns at `rate`.
fn steady_rate(records: &[Record], rate: f64) -> f64 {
    let steady: Vec<&Record> = records.iter().filter(|r| (r.outputs.heading_reference_rate - rate).abs() <= 1e-9 * rate).collect();
    assert!(steady.len() > 1000, "a steady part: {} samples", steady.len());
    let (a, b) = (steady[steady.len() / 2], steady[steady.len() - 1]);
    (b.heading - a.heading) / (b.time - a.time)
}

#[test]
fn a_turn_at_a_set_rate_keeps_the_rate_and_lands_without_overshoot() {
    let rate = 10.0 * DEG / 60.0;
    let setpoint = 120.0 * DEG;
    let mut ship = TestShip::full_load(0.0);
    let mut ap = autopilot(&ship, setpoint, |p| (p.turn_mode, p.turn_rate) = (2, rate), NOMINAL);
    let records = closed_loop(&mut ap, &mut ship, setpoint, 0.0, 1800.0, 0.1);
    let measured = steady_rate(&records, rate);
    assert!((measured / rate - 1.0).abs() < 0.01, "{} deg/min", measured / DEG * 60.0);
    assert!(overshoot(&records, setpoint) < 0.2 * DEG, "{} deg", overshoot(&records, setpoint) / DEG);
    assert!((records.last().unwrap().heading - setpoint).abs() < 0.02 * DEG);
    // The rate ramps in: no step of the reference rate, and never beyond the turn rate.
    for pair in records.windows(2) {
        let step = (pair[1].outputs.heading_reference_rate - pair[0].outputs.heading_reference_rate).abs();
        assert!(step <= rate / 100.0 && pair[1].outputs.heading_reference_rate <= rate * (1.0 + 1e-12));
    }
    // No off-heading alarm in the turn nor after it.
    assert!(records.iter().all(|r| !r.outputs.off_heading_alarm));
}

#[test]
fn the_radius_mode_turns_at_the_speed_over_the_radius() {
    let speed = 5.0;
    let mut ship = ship_at(speed / NOMINAL);
    // Long enough to reach the rate: the ramps of 2 T at this speed take 80 deg.
    let setpoint = 170.0 * DEG;
    let mut ap = autopilot(&ship, setpoint, |p| (p.turn_mode, p.turn_radius) = (3, 1000.0), speed);
    let records = closed_loop(&mut ap, &mut ship, setpoint, 0.0, 2400.0, 0.1);
    let rate = speed / 1000.0;
    let peak = records.iter().map(|r| r.outputs.heading_reference_rate).fold(0.0, f64::max);
    assert!((peak - rate).abs() < 1e-12, "{peak} vs {rate}");
    assert!((steady_rate(&records, rate) / rate - 1.0).abs() < 0.01);
    assert!(overshoot(&records, setpoint) < 0.2 * DEG);
}

#[test]
fn the_design_follows_the_speed_by_the_nomoto_scaling() {
    let ship = TestShip::full_load(0.0);
    let nominal = crate::Parameters::default();
    for (speed, ratio) in [(NOMINAL / 2.0, 0.5), (NOMINAL * 1.5, 1.5), (0.0, 1.0), (-3.0, 1.0), (0.1, 0.25), (NOMINAL, 1.0)] {
        let mut ap = autopilot(&ship, 0.0, |_| (), speed);
        ap.step(0.0, 0.1).unwrap();
        let d = ap.design_parameters().unwrap();
        assert_eq!(d.control_gain, nominal.control_gain * ratio * ratio, "{speed}");
        assert_eq!(d.control_bandwidth, nominal.control_bandwidth * ratio);
        assert_eq!(d.observer_bandwidth, nominal.observer_bandwidth * ratio);
        assert_eq!(d.reference_natural_frequency, nominal.reference_natural_frequency * ratio);
        assert_eq!(d.ship_gain, nominal.ship_gain * ratio);
        assert_eq!(d.ship_time_constant, nominal.ship_time_constant / ratio);
        assert_eq!((d.servo_rate_limit, d.rudder_limit), (nominal.servo_rate_limit, nominal.rudder_limit));
    }
}

#[test]
fn at_the_nominal_speed_nothing_changes() {
    // `None`: no speed log (shipSpeed 0, its start).
    let run = |speed: Option<f64>| {
        let mut ship = TestShip::full_load(0.0);
        ship.disturbance = 1e-5;
        let mut ap = autopilot(&ship, 0.5, |_| (), speed.unwrap_or(0.0));
        closed_loop(&mut ap, &mut ship, 0.5, 0.0, 300.0, 0.1).iter().map(|r| r.outputs.rudder_command).collect::<Vec<_>>()
    };
    assert_eq!(crate::Inputs::default().ship_speed, 0.0);
    // A log reading the nominal speed to within the schedule's fraction moves nothing.
    assert_eq!(run(Some(NOMINAL * 1.004)), run(None));
    assert_eq!(run(Some(NOMINAL)), run(None));
    assert_ne!(run(Some(NOMINAL * 1.006)), run(None));
}

#[test]
fn a_change_of_speed_is_bumpless() {
    let mut ship = TestShip::full_load(0.0);
    ship.disturbance = 2e-5;
    let mut ap = autopilot(&ship, 0.3, |_| (), NOMINAL);
    let before = closed_loop(&mut ap, &mut ship, 0.3, 0.0, 200.0, 0.1);
    let last = before.last().unwrap().outputs.rudder_demand;
    ap.inputs.ship_speed = 0.6 * NOMINAL;
    let after = closed_loop(&mut ap, &mut ship, 0.3, 200.0, 300.0, 0.1);
    let jump = (after[0].outputs.rudder_demand - last).abs();
    let next = (after[1].outputs.rudder_demand - after[0].outputs.rudder_demand).abs();
    assert!(jump < 0.02 * DEG && next < 0.02 * DEG, "{} then {} deg", jump / DEG, next / DEG);
    let b0 = ap.design_parameters().unwrap().control_gain;
    assert!((b0 / (crate::Parameters::default().control_gain * 0.36) - 1.0).abs() < 1e-12, "{b0}");
    assert!((after.last().unwrap().heading - 0.3).abs() < 0.1 * DEG);
}

#[test]
fn at_half_speed_the_scheduled_loop_is_the_nominal_one_run_slower() {
    // The ship at half speed (K / 2, 2 T): with the speed input the 20 deg turn takes
    // twice as long and overshoots as the nominal one does; the rudder is the same.
    let turn = |ratio: f64, connected: bool| {
        let mut ship = ship_at(ratio);
        let setpoint = 20.0 * DEG;
        let mut ap = autopilot(&ship, setpoint, |_| (), if connected { ratio * NOMINAL } else { NOMINAL });
        let records = closed_loop(&mut ap, &mut ship, setpoint, 0.0, 1200.0 / ratio, 0.1);
        let reached = records.iter().find(|r| r.heading >= 0.98 * setpoint).unwrap().time;
        let peak_rudder = records.iter().map(|r| r.rudder.abs()).fold(0.0, f64::max);
        (reached, overshoot(&records, setpoint), peak_rudder)
    };
    let (t0, o0, r0) = turn(1.0, true);
    let (t1, o1, r1) = turn(0.5, true);
    assert!((t1 / t0 - 2.0).abs() < 0.1, "{t1} s against {t0} s");
    assert!((o1 - o0).abs() < 0.1 * DEG, "{} against {} deg", o1 / DEG, o0 / DEG);
    assert!((r1 / r0 - 1.0).abs() < 0.1, "{} against {} deg", r1 / DEG, r0 / DEG);
    // Without the input the design is the nominal one on a ship that answers slower.
    let (t2, _, _) = turn(0.5, false);
    assert!((t2 / t1 - 1.0).abs() > 0.1, "{t2} s, scheduled {t1} s");
}
