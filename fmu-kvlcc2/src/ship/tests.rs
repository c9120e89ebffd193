use super::*;
use crate::parameters::{Parameters, JONSWAP};
use crate::scale::MODEL_7M;

/// A ship of these parameters, initialized at 0.
fn initialized(parameters: Parameters) -> Kvlcc2Ship {
    let mut ship = Kvlcc2Ship::with_parameters(parameters).unwrap();
    ship.initialize(0.0).unwrap();
    ship
}

fn sea(spectrum: i32) -> Kvlcc2Ship {
    initialized(Parameters { significant_wave_height: 7.0, wave_spectrum: spectrum, ..Parameters::default() })
}

/// As NomotoShip: any communication step that is a multiple of internalStepSize gives
/// the same trajectory bit for bit, in both seas.
#[test]
fn communication_steps_do_not_change_the_trajectory() {
    for spectrum in [parameters::LINEAR_MODEL, JONSWAP] {
        let mut short = sea(spectrum);
        let mut long = short.clone();
        short.set_rudder_command(0.2);
        long.set_rudder_command(0.2);
        for _ in 0..200 {
            short.step(0.05).unwrap();
        }
        long.step(10.0).unwrap();
        assert_eq!(short.state(), long.state());
        assert_eq!(short.time(), long.time());
    }
}

/// The sea reaches the ship through both readings: the measured heading differs from
/// the low-frequency one by the wave heading, and the wave yaw acceleration moves it.
#[test]
fn the_waves_reach_the_heading() {
    for spectrum in [parameters::LINEAR_MODEL, JONSWAP] {
        let mut ship = sea(spectrum);
        let mut calm = Kvlcc2Ship::new();
        calm.initialize(0.0).unwrap();
        let mut largest: f64 = 0.0;
        for _ in 0..3000 {
            ship.step(0.1).unwrap();
            calm.step(0.1).unwrap();
            largest = largest.max(ship.wave_heading().abs());
            let difference = ship.continuous_heading() - ship.state().heading;
            assert!((difference - ship.wave_heading()).abs() < 1e-15);
        }
        assert!(
            largest > 0.2_f64.to_radians() && largest < 10.0_f64.to_radians(),
            "{largest}"
        );
        assert!(ship.state().heading != 0.0);
        assert_eq!(calm.state().heading, 0.0);
        assert_eq!(calm.heading(), 0.0);
        assert!(ship.peak_encounter_frequency() > 0.0);
    }
}

/// The default internal step (0.05 s) against 0.01 s: the 35 deg turn at model scale
/// (the smallest time constants) agrees to 1e-3 L after 60 s.
#[test]
fn the_default_internal_step_is_converged() {
    let run = |dt: f64| {
        let mut ship = Kvlcc2Ship::with_parameters(Parameters {
            scale: MODEL_7M,
            internal_step_size: dt,
            ..Parameters::default()
        })
        .unwrap();
        ship.initialize(0.0).unwrap();
        ship.set_rudder_command(35.0_f64.to_radians());
        for _ in 0..600 {
            ship.step(0.1).unwrap();
        }
        *ship.state()
    };
    let (coarse, fine) = (run(0.05), run(0.01));
    assert!(
        (coarse.north_position - fine.north_position).abs() < 7e-3,
        "{coarse:?} {fine:?}"
    );
    assert!((coarse.east_position - fine.east_position).abs() < 7e-3);
    assert!((coarse.heading - fine.heading).abs() < 1e-3);
}

#[test]
fn parameters_are_fixed_after_initialization() {
    let mut ship = Kvlcc2Ship::new();
    ship.initialize(0.0).unwrap();
    assert!(ship.set_parameters(Parameters::default()).is_err());
    assert!(ship.step(0.0).is_err() && ship.step(f64::NAN).is_err());
    assert!(Kvlcc2Ship::new().step(0.1).is_err());
    let too_long = Parameters {
        scale: MODEL_7M,
        steering_time_constant: 0.1, // 0.015 s at model scale
        ..Parameters::default()
    };
    let mut ship = Kvlcc2Ship::with_parameters(too_long).unwrap();
    let error = ship.initialize(0.0).unwrap_err();
    assert!(
        error.starts_with("internalStepSize 0.05 s is too large"),
        "{error}"
    );
}

/// A state that is no longer finite ends the step with an error.
#[test]
fn a_state_that_is_no_longer_finite_fails_the_step() {
    let mut ship = Kvlcc2Ship::new();
    ship.initialize(0.0).unwrap();
    ship.step(0.1).unwrap();
    ship.state.sway_velocity = f64::NAN;
    let error = ship.step(0.1).unwrap_err();
    assert!(error.starts_with("the state is no longer finite at t = 0.2"), "{error}");
}

/// One internal step in the harmonic sea is the RK4 step of the MMG model in the sea
/// that the harmonics give at the ship's velocity along the waves at the heading
/// predicted for the middle of the step, u cos(a) - vm sin(a), a = psi + r h / 2 - chi,
/// starting from the y_w the state holds and ending on the sea's y_w, bit for bit.
#[test]
fn a_step_in_the_harmonic_sea_meets_the_sea_at_the_middle_heading() {
    use ship_waves::harmonics::{WaveSamples, RESYNC_CELLS};
    use ship_waves::hull::Hull;
    // A wave direction other than 0 and pi, where the sine and cosine of psi - chi and
    // psi + chi agree.
    let mut ship = Kvlcc2Ship::with_parameters(Parameters {
        significant_wave_height: 7.0,
        wave_spectrum: JONSWAP,
        wave_direction: 1.0,
        ..Parameters::default()
    })
    .unwrap();
    ship.initialize(0.0).unwrap();
    ship.set_rudder_command(0.3);
    ship.step(30.0).unwrap();
    let (p, s) = (ship.parameters().clone(), *ship.state());
    assert!(s.yaw_rate.abs() > 1e-4 && s.sway_velocity.abs() > 1e-3, "{s:?}");
    let h = p.internal_step_size;
    let (sin, cos) = (s.heading + 0.5 * h * s.yaw_rate - p.wave_direction).sin_cos();
    let speed = s.surge_velocity * cos - s.sway_velocity * sin;
    let mut harmonics = ship.harmonics().unwrap().clone();
    let resync = ship.seaway.cell_index % RESYNC_CELLS == 0;
    let (middle, end) = harmonics.advance_full_cell(speed, resync);
    let wave = WaveSamples { start: s.wave_elevation_response, middle, end };
    let model = parameters::model(&p, ship.calculated());
    let expected = model.runge_kutta_step_in_sea(&s, 0.3, wave, h);
    ship.step(h).unwrap();
    assert_eq!(*ship.state(), MotionState { wave_elevation_response: end, ..expected });
    assert_eq!(ship.harmonics(), Some(&harmonics));
}

/// One call takes at most 1e8 internal steps; and the ship says whether it is
/// initialized.
#[test]
fn a_step_of_more_than_1e8_internal_steps_is_refused() {
    let mut ship = Kvlcc2Ship::new();
    assert!(!ship.is_initialized());
    ship.initialize(0.0).unwrap();
    assert!(ship.is_initialized());
    let error = ship.check_step(5e6 * 1.5).unwrap_err();
    assert!(error.starts_with("more than 1e8 internal steps of 0.05 s"), "{error}");
    assert!(ship.step(5e6 * 1.5).is_err());
    ship.check_step(5e6).unwrap();
}

/// In the harmonic sea, with the ship turning and drifting: the harmonic sea starts at
/// its elevation; peakEncounterFrequency is |wp - wp^2 V / g| for the ship's velocity
/// V = u cos(psi - chi) - vm sin(psi - chi) along the waves; yawRate is the derivative
/// of the continuous heading (a central difference over 2 ms agrees).
#[test]
fn the_harmonic_sea_is_met_at_the_ship_s_own_velocity() {
    let mut ship = Kvlcc2Ship::with_parameters(Parameters {
        significant_wave_height: 7.0,
        wave_spectrum: JONSWAP,
        internal_step_size: 0.001,
        wave_direction: 2.0,
        ..Parameters::default()
    })
    .unwrap();
    let elevation = ship.harmonics().unwrap().elevation();
    assert!(elevation.abs() > 1e-3 && ship.wave_elevation_response() == elevation);
    ship.initialize(0.0).unwrap();
    assert_eq!(ship.wave_elevation_response(), elevation);
    ship.set_rudder_command(0.6);
    ship.step(60.0).unwrap();
    let (s, p) = (*ship.state(), ship.parameters().clone());
    assert!(s.sway_velocity.abs() > 0.1, "{s:?}");
    let (sin, cos) = (s.heading - p.wave_direction).sin_cos();
    let v = s.surge_velocity * cos - s.sway_velocity * sin;
    let wp = ship.calculated().waves.peak_frequency;
    let expected = (wp - wp * wp * v / ship_waves::waves::GRAVITY).abs();
    assert!((ship.peak_encounter_frequency() - expected).abs() < 1e-12);
    let mut largest: f64 = 0.0;
    for _ in 0..500 {
        let before = ship.continuous_heading();
        ship.step(0.001).unwrap();
        let rate = ship.yaw_rate();
        ship.step(0.001).unwrap();
        let difference = (ship.continuous_heading() - before) / 0.002;
        assert!((difference - rate).abs() < 1e-6, "{difference} vs {rate}");
        largest = largest.max((rate - ship.low_frequency_yaw_rate()).abs());
    }
    assert!(largest > 1e-4, "the wave heading must move: {largest}");
}

/// The clock starts at the start time and counts whole internal steps.
#[test]
fn the_clock_counts_from_the_start_time() {
    let mut ship = Kvlcc2Ship::new();
    ship.initialize(12.5).unwrap();
    assert_eq!(ship.time(), 12.5);
    ship.step(1.0).unwrap();
    assert!((ship.time() - 13.5).abs() < 1e-12, "{}", ship.time());
    ship.step(0.02).unwrap(); // inside a cell of 0.05 s
    assert!((ship.time() - 13.52).abs() < 1e-12, "{}", ship.time());
}

/// Initialization puts the ship straight ahead at U0 on initialHeading at the origin,
/// the rudder amidships, in any sea.
#[test]
fn the_ship_starts_on_its_initial_heading_at_the_service_speed() {
    for spectrum in [parameters::LINEAR_MODEL, JONSWAP] {
        let ship = initialized(Parameters { initial_heading: 2.5, wave_spectrum: spectrum, ..Parameters::default() });
        let s = *ship.state();
        assert_eq!(s.heading, 2.5);
        assert_eq!(ship.low_frequency_heading(), 2.5);
        assert_eq!(s.surge_velocity, ship.calculated().service_speed);
        assert_eq!((s.sway_velocity, s.yaw_rate, s.rudder_angle), (0.0, 0.0, 0.0));
        assert_eq!((s.north_position, s.east_position), (0.0, 0.0));
    }
}
