//! Tests of the ship against independent (analytic or closed-form) solutions.

use super::*;
use std::f64::consts::TAU;
use crate::loading::LOADING_CONDITIONS;

fn ship_with(change: impl FnOnce(&mut Parameters)) -> Ship {
    let mut parameters = Parameters::default();
    change(&mut parameters);
    let mut ship = Ship::with_parameters(parameters).unwrap();
    ship.initialize(0.0).unwrap();
    ship
}

fn rough_sea(seed: i32) -> Ship {
    ship_with(|p| {
        p.significant_wave_height = 7.0;
        p.wave_seed = seed;
    })
}

fn bits(state: &ShipState) -> [u64; 5] {
    [
        state.low_frequency_heading.to_bits(),
        state.low_frequency_yaw_rate.to_bits(),
        state.rudder_angle.to_bits(),
        state.wave_elevation_integral.to_bits(),
        state.wave_elevation_response.to_bits(),
    ]
}

/// A rudder command that changes every 0.1 s, the same for every stepping scheme.
fn command_at(time: f64) -> f64 {
    0.3 * (0.05 * time).sin() + 0.1 * (0.31 * time).cos()
}

#[test]
fn wrap_to_two_pi_lands_in_range() {
    assert_eq!(wrap_to_two_pi(0.0), 0.0);
    assert_eq!(wrap_to_two_pi(-1e-20), 0.0);
    assert!((wrap_to_two_pi(-0.5) - (TAU - 0.5)).abs() < 1e-15);
    assert!((wrap_to_two_pi(7.0) - (7.0 - TAU)).abs() < 1e-15);
    assert!((wrap_to_two_pi(-20.0) - (-20.0 + 4.0 * TAU)).abs() < 1e-13);
    assert_eq!(wrap_to_two_pi(TAU), 0.0);
}

/// Eq. 5 with a large step command: the rudder ramps at the rate limit R until the lag
/// asks for less, at delta_1 = c - R T_E (t_1 = delta_1 / R), then approaches c as
/// c - R T_E exp(-(t - t_1) / T_E).
#[test]
fn steering_machine_ramps_then_relaxes_exponentially() {
    let mut ship = ship_with(|_| {});
    let p = ship.parameters().clone();
    let (time_constant, rate) = (p.steering_time_constant, p.rudder_rate_limit);
    let command = 0.5;
    let switch_angle = command - rate * time_constant;
    let switch_time = switch_angle / rate;
    ship.set_rudder_command(command);
    let mut worst: f64 = 0.0;
    for i in 1..=400 {
        ship.step(0.1).unwrap();
        let t = i as f64 * 0.1;
        let exact = if t <= switch_time {
            rate * t
        } else {
            command - rate * time_constant * (-(t - switch_time) / time_constant).exp()
        };
        worst = worst.max((ship.rudder_angle() - exact).abs());
    }
    assert!(worst < 1e-7, "largest error {worst} rad");
    assert!((ship.rudder_angle() - command).abs() < 1e-6);
}

#[test]
fn rudder_respects_its_angle_and_rate_limits() {
    let mut ship = ship_with(|p| p.significant_wave_height = 7.0);
    let p = ship.parameters().clone();
    let mut previous = ship.rudder_angle();
    for i in 0..3000 {
        ship.set_rudder_command(if (i / 500) % 2 == 0 { 2.0 } else { -2.0 });
        ship.step(0.01).unwrap();
        let angle = ship.rudder_angle();
        assert!(angle.abs() <= p.rudder_limit);
        assert!((angle - previous).abs() <= p.rudder_rate_limit * 0.01 * (1.0 + 1e-12));
        previous = angle;
    }
}

/// Eq. 2 with the rudder already at delta: r(t) = K delta (1 - e^{-t/T}),
/// psi(t) = psi_0 + K delta (t - T (1 - e^{-t/T})).
#[test]
fn constant_rudder_turn_follows_the_nomoto_solution() {
    let mut ship = ship_with(|p| p.initial_heading = 0.3);
    let rudder = 0.1;
    ship.state.rudder_angle = rudder;
    ship.set_rudder_command(rudder);
    let (k, t) = (
        ship.calculated().nomoto_gain,
        ship.calculated().nomoto_time_constant,
    );
    for i in 1..=60 {
        ship.step(10.0).unwrap();
        let time = i as f64 * 10.0;
        let decay = (-time / t).exp();
        let rate = k * rudder * (1.0 - decay);
        let heading = 0.3 + k * rudder * (time - t * (1.0 - decay));
        assert_eq!(ship.rudder_angle(), rudder);
        assert!(
            (ship.low_frequency_yaw_rate() - rate).abs() < 1e-13,
            "t {time}"
        );
        assert!(
            (ship.state().low_frequency_heading - heading).abs() < 1e-10,
            "t {time}"
        );
        assert_eq!(ship.yaw_rate(), ship.low_frequency_yaw_rate());
        assert!((ship.heading() - wrap_to_two_pi(heading)).abs() < 1e-10);
    }
    // 3.5 rad turned so far; another 600 s passes 2 pi.
    ship.step(600.0).unwrap();
    assert!(
        ship.state().low_frequency_heading > TAU,
        "the internal heading is continuous"
    );
    assert!((0.0..TAU).contains(&ship.heading()));
    assert!((0.0..TAU).contains(&ship.low_frequency_heading()));
}

/// Each loading condition's K and T drive the ship: after one time constant with the
/// rudder held, r = K delta (1 - 1/e).
#[test]
fn the_nine_loading_conditions() {
    for (index, condition) in LOADING_CONDITIONS.iter().enumerate() {
        let mut ship = ship_with(|p| {
            p.loading_condition = index as i32 + 1;
            p.internal_step_size = 0.1;
        });
        let c = *ship.calculated();
        assert_eq!(c.nomoto_gain, condition.nomoto_gain);
        assert_eq!(c.nomoto_time_constant, condition.nomoto_time_constant);
        assert_eq!(c.draft, condition.draft);
        assert_eq!(c.loading_condition_speed, condition.ship_speed);
        ship.state.rudder_angle = 0.2;
        ship.set_rudder_command(0.2);
        ship.step(condition.nomoto_time_constant).unwrap();
        let expected = condition.nomoto_gain * 0.2 * (1.0 - (-1.0_f64).exp());
        let rate = ship.low_frequency_yaw_rate();
        assert!(
            (rate / expected - 1.0).abs() < 1e-9,
            "{}: {rate} vs {expected}",
            condition.name
        );
    }
}

fn wave_response_variance(ship: &mut Ship, warm_up: f64, duration: f64) -> f64 {
    ship.step(warm_up).unwrap();
    let h = ship.parameters().internal_step_size;
    let steps = (duration / h).round() as usize;
    let mut sum_of_squares = 0.0;
    for _ in 0..steps {
        ship.step(h).unwrap();
        sum_of_squares += ship.wave_elevation_response().powi(2);
    }
    sum_of_squares / steps as f64
}

/// var(y_w) = Kw^2 / (4 lambda wp) for unit-intensity white noise, and it does not
/// depend on the internal step (the noise samples are N(0, 1/dt)).
#[test]
fn wave_response_variance_matches_theory() {
    for (internal_step, seed) in [(0.01, 11), (0.05, 12)] {
        let mut ship = ship_with(|p| {
            p.significant_wave_height = 7.0;
            p.internal_step_size = internal_step;
            p.wave_seed = seed;
        });
        let expected = ship.calculated().waves.output_variance();
        let measured = wave_response_variance(&mut ship, 200.0, 20_000.0);
        assert!(
            (measured / expected - 1.0).abs() < 0.1,
            "dt {internal_step}: var(y_w) {measured}, theory {expected}"
        );
    }
}

#[test]
fn communication_step_multiple_of_internal_step_is_bit_identical() {
    let mut coarse = rough_sea(5);
    let mut fine = rough_sea(5);
    for i in 0..2000 {
        let command = command_at(i as f64 * 0.1);
        coarse.set_rudder_command(command);
        coarse.step(0.1).unwrap();
        fine.set_rudder_command(command);
        for _ in 0..10 {
            fine.step(0.01).unwrap();
        }
        assert_eq!(bits(coarse.state()), bits(fine.state()), "step {i}");
    }
    assert_eq!(coarse, fine);
    assert_eq!(coarse.seaway.cell_index, 20_000);
    assert!(coarse.state().wave_elevation_response != 0.0);
}

/// h = 0.037 splits cells into two RK4 segments with the same noise sample: not
/// bit-identical, but the same sea, within the integration error.
#[test]
fn other_communication_steps_give_a_consistent_trajectory() {
    let mut odd = rough_sea(5);
    let mut reference = rough_sea(5);
    let command = 0.2;
    odd.set_rudder_command(command);
    reference.set_rudder_command(command);
    for _ in 0..20 {
        for _ in 0..100 {
            odd.step(0.037).unwrap();
        }
        reference.step(3.7).unwrap();
        assert_eq!(odd.seaway.cell_index, reference.seaway.cell_index);
        assert!(odd.seaway.cell_elapsed < 1e-9 && reference.seaway.cell_elapsed == 0.0);
        let (a, b) = (odd.state(), reference.state());
        assert!((a.wave_elevation_response - b.wave_elevation_response).abs() < 1e-8);
        assert!((a.low_frequency_heading - b.low_frequency_heading).abs() < 1e-9);
        assert!((a.rudder_angle - b.rudder_angle).abs() < 1e-9);
    }
    assert!((odd.time() - 74.0).abs() < 1e-9);
}

#[test]
fn seeds_choose_the_sea() {
    let run = |seed| {
        let mut ship = rough_sea(seed);
        ship.step(100.0).unwrap();
        *ship.state()
    };
    assert_eq!(run(3), run(3));
    assert_ne!(
        run(3).wave_elevation_response,
        run(4).wave_elevation_response
    );
    assert_ne!(
        run(3).wave_elevation_response,
        run(-3).wave_elevation_response
    );
}

#[test]
fn calm_water_has_no_wave_motion() {
    let mut ship = ship_with(|p| p.wave_seed = 77);
    ship.set_rudder_command(0.05);
    for _ in 0..1000 {
        ship.step(0.1).unwrap();
        assert_eq!(ship.wave_elevation_response(), 0.0);
        assert_eq!(ship.state().wave_elevation_integral, 0.0);
        assert_eq!(ship.wave_heading(), 0.0);
        assert_eq!(ship.wave_yaw_acceleration(), 0.0);
        assert_eq!(ship.yaw_rate(), ship.low_frequency_yaw_rate());
        assert_eq!(ship.heading(), ship.low_frequency_heading());
    }
}

#[test]
fn serde_round_trip_continues_bit_for_bit() {
    let mut ship = rough_sea(9);
    ship.set_rudder_command(0.1);
    ship.step(12.345).unwrap(); // leaves the ship inside a cell
    assert!(ship.seaway.cell_elapsed > 0.0);
    let json = serde_json::to_string(&ship).unwrap();
    let mut restored: Ship = serde_json::from_str(&json).unwrap();
    assert_eq!(restored, ship);
    for i in 0..500 {
        let command = command_at(i as f64);
        ship.set_rudder_command(command);
        restored.set_rudder_command(command);
        ship.step(0.07).unwrap();
        restored.step(0.07).unwrap();
    }
    assert_eq!(bits(ship.state()), bits(restored.state()));
    assert_eq!(restored, ship);
}

/// yawRate is the derivative of the heading without the white-noise feedthrough: with
/// the noise gain removed, a central difference of the unwrapped heading matches it.
#[test]
fn yaw_rate_is_the_derivative_of_the_heading() {
    let mut ship = rough_sea(1);
    ship.step(30.0).unwrap();
    ship.calculated.waves.gain = 0.0; // the wave oscillator keeps ringing, noise-free
    let unwrapped = |s: &Ship| s.state().low_frequency_heading + s.wave_heading();
    let mut largest_rate: f64 = 0.0;
    for _ in 0..200 {
        let before = unwrapped(&ship);
        ship.step(0.01).unwrap();
        let rate = ship.yaw_rate();
        ship.step(0.01).unwrap();
        let difference = (unwrapped(&ship) - before) / 0.02;
        // Central-difference error h^2/6 * (third derivative ~ 0.02 rad * wp^3) ~ 1e-7.
        assert!((difference - rate).abs() < 1e-7, "{difference} vs {rate}");
        largest_rate = largest_rate.max(rate.abs());
    }
    assert!(
        largest_rate > 1e-3,
        "the wave heading must actually move: {largest_rate}"
    );
}

#[test]
fn initialization_sets_the_start_state() {
    let mut ship = ship_with(|p| {
        p.initial_heading = -0.5;
        p.initial_yaw_rate = 0.002;
        p.significant_wave_height = 5.0;
    });
    assert_eq!(ship.state().low_frequency_heading, -0.5);
    assert!((ship.heading() - (TAU - 0.5)).abs() < 1e-15);
    assert_eq!(ship.low_frequency_yaw_rate(), 0.002);
    assert_eq!(ship.rudder_angle(), 0.0);
    assert_eq!(ship.wave_elevation_response(), 0.0);
    ship.initialize(50.0).unwrap();
    assert_eq!(ship.time(), 50.0);
    ship.step(1.0).unwrap();
    assert!((ship.time() - 51.0).abs() < 1e-12);
}

#[test]
fn stepping_needs_initialization_and_a_positive_step() {
    let mut ship = Ship::new();
    assert!(ship.step(0.1).is_err());
    ship.initialize(0.0).unwrap();
    assert!(ship.step(0.0).is_err());
    assert!(ship.step(-1.0).is_err());
    assert!(ship.step(f64::NAN).is_err());
    ship.step(1e-13).unwrap(); // below the boundary snap, still integrated
    assert!(ship.seaway.cell_elapsed > 0.0);
}

#[test]
fn initialization_rejects_an_unstable_internal_step() {
    let mut ship = Ship::with_parameters(Parameters {
        steering_time_constant: 0.001,
        ..Parameters::default()
    })
    .unwrap();
    assert!(ship.initialize(0.0).is_err());
    assert!(!ship.is_initialized());
}

/// A state that is no longer finite ends the step with an error (and a finite one
/// does not).
#[test]
fn a_state_that_is_no_longer_finite_fails_the_step() {
    let mut ship = ship_with(|_| {});
    ship.step(0.1).unwrap();
    ship.state.low_frequency_yaw_rate = f64::NAN;
    let error = ship.step(0.1).unwrap_err();
    assert!(error.starts_with("the state is no longer finite at t = 0.2"), "{error}");
}

/// One call takes at most 1e8 internal steps: longer steps are refused before any work
/// (through the model interface too), shorter ones are taken; and the ship says
/// whether it is initialized.
#[test]
fn a_step_of_more_than_1e8_internal_steps_is_refused() {
    let mut ship = Ship::new();
    assert!(!ship.is_initialized());
    ship.initialize(0.0).unwrap();
    assert!(ship.is_initialized());
    let error = ship.check_step(1e6 * 1.5).unwrap_err();
    assert!(error.starts_with("more than 1e8 internal steps of 0.01 s"), "{error}");
    assert!(ship.step(1e6 * 1.5).is_err());
    assert!(fmi2_export::Model::check_step(&ship, 0.0, 1e6 * 1.5).is_err());
    ship.check_step(1e6).unwrap();
    assert_eq!(ship.time(), 0.0);
}
