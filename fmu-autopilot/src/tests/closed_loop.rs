//! The autopilot in closed loop with the test ship: step response, turns across north,
//! observer convergence on a circling ship, off-heading alarm.

use std::f64::consts::TAU;

use crate::angles::smallest_signed_angle;
use crate::autopilot::Autopilot;
use crate::tests::test_ship::{closed_loop, started_autopilot, TestShip};

fn deg(x: f64) -> f64 {
    x.to_radians()
}

#[test]
fn one_radian_step_is_smooth_fast_enough_and_within_the_rudder_limits() {
    let mut ship = TestShip::full_load(0.0);
    let mut autopilot = started_autopilot(&ship, 1.0);
    let records = closed_loop(&mut autopilot, &mut ship, 1.0, 0.0, 600.0, 0.1);
    let p = autopilot.parameters().clone();

    // Heading converges like e^{-t/T1}, T1 = 2/wc (section 3.2): 98 % in about 4 T1.
    let t98 = records
        .iter()
        .find(|r| r.heading >= 0.98)
        .expect("reaches 98 %")
        .time;
    // The README claims 192-197 s for the three drafts (this test ship, the design
    // ship, measured 196.4 s): near 4 T1 = 200 s and within the claim, not the loose
    // 150-260 s this test once allowed (issue 14).
    let four_t1 = 4.0 * 2.0 / p.control_bandwidth;
    assert!(
        (192.0..=197.0).contains(&t98) && t98 < four_t1,
        "98 % at {t98} s, 4 T1 = {four_t1} s"
    );
    let overshoot = records.iter().map(|r| r.heading).fold(f64::MIN, f64::max) - 1.0;
    assert!(
        overshoot < deg(1.0),
        "overshoot {} deg",
        overshoot.to_degrees()
    );
    let last = records.last().unwrap();
    assert!(
        (last.heading - 1.0).abs() < deg(0.05),
        "final heading {}",
        last.heading
    );

    // The rudder saturates early in the turn (no windup: see the overshoot), stays
    // within the limit and moves no faster than k1 = servoRateLimit.
    assert!(records.iter().any(|r| r.outputs.rudder_limit_reached));
    assert!(!last.outputs.rudder_limit_reached);
    for r in &records {
        assert!(
            r.rudder.abs() <= p.rudder_limit + 1e-9,
            "rudder {} at {}",
            r.rudder,
            r.time
        );
        assert!(r.outputs.rudder_demand.abs() <= p.rudder_limit);
        assert!(
            r.largest_rudder_rate <= p.servo_rate_limit * 1.001,
            "rate {} at {}",
            r.largest_rudder_rate,
            r.time
        );
    }
}

#[test]
fn setpoint_across_north_is_reached_the_short_way() {
    // Heading 10 deg, setpoint 350 deg: a 20 deg turn to port, across north.
    let mut ship = TestShip::full_load(deg(10.0));
    let setpoint = deg(350.0);
    let mut autopilot = started_autopilot(&ship, setpoint);
    let records = closed_loop(&mut autopilot, &mut ship, setpoint, 0.0, 600.0, 0.1);
    assert!(
        records[0].outputs.rudder_command < 0.0,
        "first command to port"
    );
    for r in &records {
        assert!(
            r.heading <= deg(10.0) + 1e-9,
            "turned to starboard: {}",
            r.heading.to_degrees()
        );
        // The observer stays on the measured heading while that wraps from 0 to 2 pi.
        let estimate_error =
            smallest_signed_angle(r.outputs.estimated_heading - (r.heading - 0.1 * r.yaw_rate));
        assert!(
            estimate_error.abs() < deg(0.2),
            "z1 off by {} deg at {}",
            estimate_error.to_degrees(),
            r.time
        );
        assert!((0.0..TAU).contains(&r.outputs.heading_reference));
        assert!((0.0..TAU).contains(&r.outputs.estimated_heading));
    }
    let last = records.last().unwrap();
    assert!(
        (last.heading - deg(-10.0)).abs() < deg(0.1),
        "final {}",
        last.heading.to_degrees()
    );
    assert!(last.outputs.heading_error.abs() < deg(0.1));
    assert!(records.iter().any(|r| r.heading < 0.0), "crossed north");
}

#[test]
fn observer_tracks_a_circling_ship_across_many_wraps() {
    // Rudder held at 0.3 rad (autopilot in the loop only as an observer): the ship turns
    // at K delta = 0.021 rad/s, about ten full turns, its gyro reading wrapping each time.
    let mut ship = TestShip::full_load(0.0);
    ship.rudder = 0.3;
    ship.rudder_rate_limit = 0.0;
    let mut autopilot = started_autopilot(&ship, 0.0);
    let (k, t, b0) = (
        ship.nomoto_gain,
        ship.nomoto_time_constant,
        autopilot.parameters().control_gain,
    );
    let h = 0.1;
    for n in 0..30_000 {
        let time = n as f64 * h;
        autopilot.inputs.heading = ship.measured_heading();
        autopilot.inputs.rudder_angle = ship.rudder;
        let (heading, yaw_rate) = (ship.heading, ship.yaw_rate);
        autopilot.step(time, h).unwrap();
        ship.advance(ship.rudder, h);
        if time < 100.0 {
            continue;
        }
        let o = autopilot.outputs();
        // Total disturbance of eq. 13 for this plant: f = -r/T + (K/T - b0) delta.
        let f = -yaw_rate / t + (k / t - b0) * ship.rudder;
        // While the turn builds up f changes slowly and the observer lags a little;
        // in the steady turn it is exact.
        let (z1_error, z2_error, z3_error) = (
            smallest_signed_angle(o.estimated_heading - heading).abs(),
            (o.estimated_yaw_rate - yaw_rate).abs(),
            (o.estimated_disturbance - f).abs(),
        );
        assert!(
            z1_error < 1e-4 && z2_error < 0.005 * yaw_rate.abs() && z3_error < 0.1 * f.abs(),
            "at {time}"
        );
        if time > 2000.0 {
            assert!(
                z1_error < 1e-9 && z2_error < 1e-9 && z3_error < 1e-9,
                "at {time}"
            );
        }
    }
    assert!(
        ship.heading > 9.0 * TAU,
        "only {} turns",
        ship.heading / TAU
    );
}

/// phi_d of the critically damped reference model from rest at 0 (closed form).
fn reference_heading(wn: f64, t: f64, step: f64) -> f64 {
    step * (1.0 - (1.0 + wn * t) * (-wn * t).exp())
}

#[test]
fn off_heading_alarm_with_a_jammed_rudder() {
    // The rudder stays at 0 whatever the command: the ship keeps heading 0 while phi_d
    // runs towards the 1 rad setpoint. The alarm is suppressed while the commanded turn
    // lasts (phi_d more than 0.2 deg from the setpoint or moving), and raised
    // offHeadingDelay after it.
    let mut autopilot = Autopilot::new();
    autopilot.inputs.heading_setpoint = 1.0;
    autopilot.initialize(0.0).unwrap();
    let p = autopilot.parameters().clone();
    let h = 0.1;
    let mut turn_end = None;
    let mut first_alarm = None;
    let wn = p.reference_natural_frequency;
    for n in 0..4000 {
        let time = n as f64 * h;
        autopilot.step(time, h).unwrap();
        let phi_d = reference_heading(wn, time, 1.0);
        assert!((autopilot.outputs().heading_reference - phi_d).abs() < 1e-9);
        let rate = wn * wn * time * (-wn * time).exp();
        let turning = (1.0 - phi_d).abs() > 0.2_f64.to_radians() || rate > 0.01_f64.to_radians();
        if !turning && turn_end.is_none() {
            turn_end = Some(time);
        }
        if autopilot.outputs().off_heading_alarm {
            assert!(turn_end.is_some(), "alarm in the turn at {time}");
            first_alarm.get_or_insert(time);
        } else {
            assert!(first_alarm.is_none(), "alarm dropped at {time}");
        }
    }
    let (end, alarm) = (turn_end.unwrap(), first_alarm.expect("alarm raised"));
    let delay = p.off_heading_delay;
    assert!(end > 200.0, "the turn lasts: {end}");
    assert!(
        alarm - end > delay && alarm - end <= delay + h + 1e-9,
        "turn over at {end}, alarm at {alarm}"
    );
    assert!(
        autopilot.outputs().rudder_limit_reached,
        "demand saturated with the jammed rudder"
    );

    // Back within the limit: the alarm clears at the next sample.
    let phi_d = autopilot.controller_state().unwrap().reference.heading;
    autopilot.inputs.heading = phi_d;
    autopilot.step(4000.0 * h, h).unwrap();
    assert!(!autopilot.outputs().off_heading_alarm);
}
