//! The validation manoeuvres of the 7 m model (Yasukawa & Yoshimura 2015, section 4:
//! the MMG calculation of the KVLCC2 free-running tests at U0 = 1.179 m/s), computed
//! by the plain model and asserted against the paper's figures, and the same
//! manoeuvres at full scale. The manoeuvre logic is the minimum for these tests.

use crate::parameters::{self, Parameters};
use crate::Kvlcc2Ship;
use crate::scale::{FULL_SCALE, MODEL_7M};

fn ship(scale: i32) -> Kvlcc2Ship {
    let mut ship = Kvlcc2Ship::with_parameters(Parameters {
        scale,
        internal_step_size: 0.01,
        ..Parameters::default()
    })
    .unwrap();
    ship.initialize(0.0).unwrap();
    ship
}

/// The communication step: 0.02 s for the model, Froude-scaled at full scale.
fn step(ship: &Kvlcc2Ship) -> f64 {
    0.02 * (ship.calculated().length / 7.0).sqrt()
}

/// The value of `b` where `a` crosses `level` between two samples, linearly.
fn at_crossing((a0, b0): (f64, f64), (a1, b1): (f64, f64), level: f64) -> f64 {
    b0 + (b1 - b0) * (level - a0) / (a1 - a0)
}

/// Turning circle with `rudder` [deg] executed at t = 0 from the approach: advance
/// (forward travel at 90 deg change of heading) and tactical diameter (lateral travel
/// at 180 deg), both / L, by the midship position.
pub fn turning_circle(scale: i32, rudder: f64) -> (f64, f64) {
    let mut ship = ship(scale);
    let h = step(&ship);
    let sign = rudder.signum();
    ship.set_rudder_command(rudder.to_radians());
    let (mut advance, mut tactical) = (None, None);
    let mut before = (0.0, 0.0, 0.0);
    while tactical.is_none() {
        ship.step(h).unwrap();
        let s = ship.state();
        let now = (
            sign * s.heading.to_degrees(),
            s.north_position,
            sign * s.east_position,
        );
        if advance.is_none() && now.0 >= 90.0 {
            advance = Some(at_crossing((before.0, before.1), (now.0, now.1), 90.0));
        }
        if now.0 >= 180.0 {
            tactical = Some(at_crossing((before.0, before.2), (now.0, now.2), 180.0));
        }
        before = now;
        assert!(ship.time() < 20_000.0 * h, "no turn");
    }
    let l = ship.calculated().length;
    (advance.unwrap() / l, tactical.unwrap() / l)
}

/// `angle`/`angle` zig-zag, `first` = +1 starboard first, -1 port first: the first and
/// second overshoot angles [deg] (heading beyond +-angle after each reversal).
pub fn zig_zag(scale: i32, angle: f64, first: f64) -> (f64, f64) {
    let mut ship = ship(scale);
    let h = step(&ship);
    let mut side = first;
    ship.set_rudder_command((side * angle).to_radians());
    let mut overshoots = Vec::new();
    let mut reversals = 0;
    let mut extreme = 0.0_f64;
    while overshoots.len() < 2 {
        ship.step(h).unwrap();
        let psi = ship.state().heading.to_degrees();
        if side * psi >= angle && side * ship.rudder_command() > 0.0 {
            // Heading reached the execute angle: reverse the rudder.
            if reversals > 0 {
                overshoots.push(extreme - angle);
            }
            reversals += 1;
            side = -side;
            ship.set_rudder_command((side * angle).to_radians());
            extreme = 0.0;
        }
        // The overshoot is in the direction of the previous rudder: -side.
        extreme = extreme.max(-side * psi);
        assert!(ship.time() < 50_000.0 * h, "no zig-zag");
    }
    (overshoots[0], overshoots[1])
}

fn within_percent(ours: f64, target: f64, percent: f64) -> bool {
    ((ours - target) / target).abs() * 100.0 <= percent
}

#[test]
fn the_self_propulsion_point_holds_the_approach_speed() {
    for scale in [MODEL_7M, FULL_SCALE] {
        let mut ship = ship(scale);
        let u0 = ship.calculated().service_speed;
        let model = parameters::model(ship.parameters(), ship.calculated());
        let [x, y, n] = model.forces(ship.state());
        let resistance = model.force_scale * u0 * u0 * model.coefficients.resistance;
        assert!(
            x.abs() < 1e-12 * resistance,
            "X = {x} N of R0 {resistance} N"
        );
        assert_eq!((y, n), (0.0, 0.0));
        for _ in 0..1000 {
            ship.step(0.1).unwrap();
        }
        assert!((ship.speed() / u0 - 1.0).abs() < 1e-9, "{}", ship.speed());
    }
}

#[test]
fn starboard_rudder_increases_the_heading() {
    let mut ship = ship(FULL_SCALE);
    ship.set_rudder_command(10.0_f64.to_radians());
    for _ in 0..600 {
        ship.step(0.1).unwrap();
    }
    assert!(ship.state().heading > 0.1 && ship.yaw_rate() > 0.0);
    assert!(
        ship.east_position() > 0.0,
        "turns to starboard, east of a north course"
    );
    assert!(ship.drift_angle() > 0.0 && ship.sway_velocity() < 0.0);
}

#[test]
fn turning_circles_match_the_paper() {
    let mut failures = 0;
    for (rudder, advance_target, tactical_target) in [(35.0, 3.31, 3.36), (-35.0, 3.26, 3.26)] {
        let (advance, tactical) = turning_circle(MODEL_7M, rudder);
        println!("7 m, {rudder} deg: advance {advance:.3} L (paper {advance_target}), tactical diameter {tactical:.3} L (paper {tactical_target})");
        let (full_advance, full_tactical) = turning_circle(FULL_SCALE, rudder);
        println!("320 m, {rudder} deg: advance {full_advance:.3} L, tactical diameter {full_tactical:.3} L");
        failures += !within_percent(advance, advance_target, 4.0) as u32;
        failures += !within_percent(tactical, tactical_target, 4.0) as u32;
    }
    assert_eq!(failures, 0);
}

#[test]
fn zig_zags_match_the_paper() {
    let cases = [
        (10.0, 1.0, Some((5.2, 15.8)), 1.0),
        (10.0, -1.0, Some((7.6, 10.2)), 1.0),
        (20.0, 1.0, Some((10.9, f64::NAN)), 1.5),
        (20.0, -1.0, Some((14.5, f64::NAN)), 1.5),
    ];
    let mut failures = 0;
    for (angle, first, targets, tolerance) in cases {
        let (first_overshoot, second_overshoot) = zig_zag(MODEL_7M, angle, first);
        let (full_first, full_second) = zig_zag(FULL_SCALE, angle, first);
        let side = if first > 0.0 { "starboard" } else { "port" };
        let (t1, t2) = targets.unwrap();
        println!("7 m, {angle}/{angle} {side} first: overshoots {first_overshoot:.2} / {second_overshoot:.2} deg (paper {t1} / {t2}); 320 m: {full_first:.2} / {full_second:.2} deg");
        failures += ((first_overshoot - t1).abs() > tolerance) as u32;
        failures += (t2.is_finite() && (second_overshoot - t2).abs() > tolerance) as u32;
    }
    assert_eq!(failures, 0);
}
