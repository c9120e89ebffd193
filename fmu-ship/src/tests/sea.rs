//! Tests of the ship in the JONSWAP sea (waveSpectrum = jonswap) and of the cell
//! counting for long steps (issue 12, item 3), for both spectra.

use crate::harmonics::{encounter_frequency, WaveSamples, RESYNC_CELLS};
use ship_waves::hull::Hull;
use crate::jonswap::jonswap_spectrum;
use crate::parameters::{Parameters, JONSWAP, LINEAR_MODEL};
use crate::Ship;
use crate::waves::GRAVITY;
use std::f64::consts::PI;

pub(super) fn jonswap_ship(change: impl FnOnce(&mut Parameters)) -> Ship {
    let mut parameters = Parameters {
        significant_wave_height: 7.0,
        wave_spectrum: JONSWAP,
        ..Parameters::default()
    };
    change(&mut parameters);
    let mut ship = Ship::with_parameters(parameters).unwrap();
    ship.initialize(0.0).unwrap();
    ship
}

/// y_w sampled every `period` for `duration` seconds.
fn record(ship: &mut Ship, period: f64, duration: f64) -> Vec<f64> {
    let samples = (duration / period).round() as usize;
    (0..samples)
        .map(|_| {
            ship.step(period).unwrap();
            ship.wave_elevation_response()
        })
        .collect()
}

fn variance(samples: &[f64]) -> f64 {
    samples.iter().map(|y| y * y).sum::<f64>() / samples.len() as f64
}

/// Zero up-crossings per second.
fn up_crossing_rate(samples: &[f64], period: f64) -> f64 {
    let crossings = samples
        .windows(2)
        .filter(|w| w[0] < 0.0 && w[1] >= 0.0)
        .count();
    crossings as f64 / (samples.len() as f64 * period)
}

/// sqrt(m2 / m0) / (2 pi) of the harmonics seen at along-wave speed v: the mean
/// up-crossing rate (Rice) of a sum of equal-amplitude harmonics.
fn expected_up_crossing_rate(ship: &Ship, along_wave_speed: f64) -> f64 {
    let frequencies = ship.harmonics().unwrap().frequencies();
    let m2: f64 = frequencies
        .iter()
        .map(|&w| encounter_frequency(w, along_wave_speed).powi(2))
        .sum::<f64>()
        / frequencies.len() as f64;
    m2.sqrt() / (2.0 * PI)
}

/// At zero speed y_w has the linear model's variance Kw^2 / (4 lambda wp) (1.13 m^2 at
/// Hs 7 m, not the elevation's Hs^2/16 = 3.06 m^2), so the default waveHeadingGain
/// gives 1 deg of wave heading with either spectrum.
#[test]
fn the_realised_variance_is_that_of_the_linear_model() {
    for seed in [1, 2] {
        let mut ship = jonswap_ship(|p| {
            p.ship_speed = 0.0;
            p.wave_seed = seed;
        });
        let expected = ship.calculated().waves.output_variance();
        assert!((expected - 1.129).abs() < 0.001);
        let sea = ship.harmonics().unwrap();
        let sum_of_powers = sea.frequencies().len() as f64 * sea.amplitude().powi(2) / 2.0;
        assert!((sum_of_powers / expected - 1.0).abs() < 1e-12);
        let samples = record(&mut ship, 0.5, 20_000.0);
        let measured = variance(&samples);
        assert!(
            (measured / expected - 1.0).abs() < 0.03,
            "seed {seed}: var(y_w) {measured}, linear model {expected}"
        );
        let wave_heading = (measured.sqrt() * ship.parameters().wave_heading_gain).to_degrees();
        assert!((wave_heading - 1.0).abs() < 0.03, "{wave_heading} deg");
    }
}

/// Welch's estimate (Hann windows of 1024 s, half overlapping) from 40,000 s of y_w at
/// zero speed: the energy in bands around the peak is the JONSWAP spectrum's, and the
/// estimate peaks at wp.
#[test]
fn the_spectrum_estimated_from_a_long_realisation_is_jonswap() {
    let period = 0.5;
    let mut ship = jonswap_ship(|p| {
        p.ship_speed = 0.0;
        p.wave_seed = 7;
    });
    let samples = record(&mut ship, period, 40_000.0);
    let (length, hop) = (2048, 1024);
    let window: Vec<f64> = (0..length)
        .map(|i| 0.5 - 0.5 * (2.0 * PI * i as f64 / length as f64).cos())
        .collect();
    let resolution = 2.0 * PI / (length as f64 * period);
    let wp = ship.calculated().waves.peak_frequency;
    // The bins up to 6 wp, where the harmonics end (a direct DFT with a table of
    // exp(-2 pi i n / length)).
    let bins = (6.0 * wp / resolution) as usize + 1;
    let table: Vec<(f64, f64)> = (0..length)
        .map(|n| (2.0 * PI * n as f64 / length as f64).sin_cos())
        .collect();
    let mut power = vec![0.0; bins];
    let mut start = 0;
    while start + length <= samples.len() {
        let segment: Vec<f64> = (0..length)
            .map(|i| window[i] * samples[start + i])
            .collect();
        for (bin, power) in power.iter_mut().enumerate() {
            let (mut re, mut im) = (0.0, 0.0);
            for (i, value) in segment.iter().enumerate() {
                let (s, c) = table[bin * i % length];
                re += value * c;
                im -= value * s;
            }
            *power += re * re + im * im;
        }
        start += hop;
    }
    let peak_bin = (0..bins)
        .max_by(|&a, &b| power[a].total_cmp(&power[b]))
        .unwrap();
    let peak = peak_bin as f64 * resolution;
    assert!(
        (peak / wp - 1.0).abs() < 0.05,
        "estimated peak {peak}, wp {wp}"
    );
    // Energy fractions of the estimate and of S_J in bands of the spectrum.
    let total_estimate: f64 = power.iter().sum();
    let energy = |low: f64, high: f64| {
        let steps = 2000;
        let dw = (high - low) / steps as f64;
        (0..steps)
            .map(|i| jonswap_spectrum(low + (i as f64 + 0.5) * dw, 7.0, 3.3) * dw)
            .sum::<f64>()
    };
    let total_spectrum = energy(0.5 * wp, 6.0 * wp);
    for (low, high) in [
        (0.8, 0.95),
        (0.95, 1.05),
        (1.05, 1.2),
        (1.2, 1.5),
        (1.5, 2.5),
    ] {
        let (low, high) = (low * wp, high * wp);
        let estimate: f64 = (0..bins)
            .filter(|&b| (low..high).contains(&(b as f64 * resolution)))
            .map(|b| power[b])
            .sum::<f64>()
            / total_estimate;
        let spectrum = energy(low, high) / total_spectrum;
        assert!(
            (estimate / spectrum - 1.0).abs() < 0.15,
            "band {low:.3}..{high:.3} rad/s: estimate {estimate:.4}, JONSWAP {spectrum:.4}"
        );
    }
}

/// Head seas raise the frequencies (w + w^2 U / g), following seas lower them (some
/// harmonics then run backwards, w_e < 0, and are seen at |w_e|), beam seas leave
/// them: peakEncounterFrequency and the measured up-crossing rate of y_w both show it.
#[test]
fn the_encounter_shift() {
    let speed = 6.945;
    let mut rates = Vec::new();
    for (direction, cosine) in [(PI, -1.0), (0.0, 1.0), (PI / 2.0, 0.0)] {
        // Hs = 1.5 m (wp = 1.03 rad/s): a fifth of the energy lies above g / U.
        let mut ship = jonswap_ship(|p| {
            p.significant_wave_height = 1.5;
            p.wave_direction = direction;
            p.wave_yaw_gain = 0.0; // the ship keeps its heading 0 exactly
            p.wave_seed = 3;
        });
        let wp = ship.calculated().waves.peak_frequency;
        let expected_peak = (wp - wp * wp * speed * cosine / GRAVITY).abs();
        assert!((ship.peak_encounter_frequency() - expected_peak).abs() < 1e-12);
        let along = speed * cosine;
        if cosine > 0.0 {
            let backwards = ship
                .harmonics()
                .unwrap()
                .frequencies()
                .iter()
                .filter(|&&w| encounter_frequency(w, along) < 0.0)
                .count();
            assert!(
                backwards > 20,
                "following seas: {backwards} harmonics overtaken"
            );
        }
        let (samples, derivative): (Vec<f64>, Vec<f64>) = (0..300_000)
            .map(|_| {
                ship.step(0.01).unwrap();
                let sea = ship.harmonics().unwrap();
                (ship.wave_elevation_response(), sea.elevation_rate(along))
            })
            .unzip();
        let measured = up_crossing_rate(&samples, 0.01);
        let expected = expected_up_crossing_rate(&ship, along);
        // m2 / m0 measured: the variance of dy_w/dt over that of y_w.
        let measured_m2 = (variance(&derivative) / variance(&samples)).sqrt() / (2.0 * PI);
        assert!(
            (measured_m2 / expected - 1.0).abs() < 0.04,
            "direction {direction}: sqrt(m2/m0)/2pi {measured_m2}, expected {expected}"
        );
        // Counted crossings follow Rice's formula where the record holds many cycles
        // of every component; in following seas the harmonics near w = g / U are
        // seen at |w_e| < 0.01 rad/s, offsets that a 3000 s record cannot average
        // (there the count is 15 % high, so it is only compared with the others).
        if cosine <= 0.0 {
            assert!(
                (measured / expected - 1.0).abs() < 0.04,
                "direction {direction}: {measured} up-crossings/s, expected {expected}"
            );
        }
        rates.push((ship.peak_encounter_frequency(), measured));
    }
    let (head, following, beam) = (rates[0], rates[1], rates[2]);
    assert!(head.0 > beam.0 && beam.0 > following.0);
    // Following seas lower the peak (1.03 -> 0.28 rad/s) but flip the short waves of
    // the tail (w > g / U) to large |w_e| (6 rad/s -> 20 rad/s), so their crossing
    // rate is not simply lower; head seas raise both.
    assert!(head.1 > 1.5 * beam.1, "{head:?} {beam:?}");
    assert!(following.0 < 0.3 * beam.0);
    let zero_speed = jonswap_ship(|p| p.ship_speed = 0.0);
    assert_eq!(zero_speed.harmonics().unwrap().frequencies().len(), 200);
    assert_eq!(
        zero_speed.peak_encounter_frequency(),
        zero_speed.calculated().waves.peak_frequency
    );
}

/// In a turn the phases follow phi_i0 + w_i t - k_i s(t), s(t) the ship's distance
/// travelled along the wave direction (the integral of U cos(psi_LF - chi), here by the
/// trapezoidal rule over the recorded heading): the frequencies change smoothly.
#[test]
fn a_turn_changes_the_encounter_frequencies() {
    let mut ship = jonswap_ship(|p| {
        p.wave_yaw_gain = 0.0;
        p.wave_seed = 4;
    });
    let (speed, direction) = (
        ship.parameters().ship_speed,
        ship.parameters().wave_direction,
    );
    let sea = ship.harmonics().unwrap().clone();
    let (initial_phases, amplitude) = (sea.phases(), sea.amplitude());
    ship.set_rudder_command(20.0_f64.to_radians());
    let dt = 0.01;
    let (mut distance, mut previous_speed) = (0.0, speed * (0.0 - direction).cos());
    let (mut largest_error, mut largest_change): (f64, f64) = (0.0, 0.0);
    let mut previous_peak = ship.peak_encounter_frequency();
    let start_peak = previous_peak;
    for cell in 1..=60_000 {
        ship.step(dt).unwrap();
        let along = speed * (ship.state().low_frequency_heading - direction).cos();
        distance += 0.5 * (previous_speed + along) * dt;
        previous_speed = along;
        if cell % 500 == 0 {
            let t = cell as f64 * dt;
            let expected: f64 = sea
                .frequencies()
                .iter()
                .zip(&initial_phases)
                .map(|(&w, phase)| (phase + w * t - w * w / GRAVITY * distance).cos())
                .sum::<f64>()
                * amplitude;
            largest_error = largest_error.max((ship.wave_elevation_response() - expected).abs());
        }
        let peak = ship.peak_encounter_frequency();
        largest_change = largest_change.max((peak - previous_peak).abs());
        previous_peak = peak;
    }
    // 600 s at 20 deg rudder turns the ship through head, beam and following seas.
    assert!(
        ship.state().low_frequency_heading > PI,
        "{}",
        ship.state().low_frequency_heading
    );
    println!("largest error {largest_error:e}, largest change {largest_change:e}");
    assert!(
        largest_error < 1e-5,
        "y_w against the phase integral: {largest_error}"
    );
    assert!(
        largest_change < 1e-4,
        "largest change per 0.01 s: {largest_change}"
    );
    assert!(start_peak - ship.peak_encounter_frequency() > 0.05);
}

/// yawRate is the analytic derivative of the heading: a central difference agrees
/// (over 2 ms, where its error, h^2/6 times the third derivative, is ~1e-8 rad/s in
/// head seas at 6.9 m/s).
#[test]
fn yaw_rate_is_the_derivative_of_the_heading_in_the_harmonic_sea() {
    let mut ship = jonswap_ship(|p| {
        p.wave_seed = 10;
        p.internal_step_size = 0.001;
    });
    ship.set_rudder_command(0.3);
    ship.step(60.0).unwrap();
    let unwrapped = |s: &Ship| s.state().low_frequency_heading + s.wave_heading();
    let mut largest_rate: f64 = 0.0;
    for _ in 0..3000 {
        let before = unwrapped(&ship);
        ship.step(0.001).unwrap();
        let rate = ship.yaw_rate();
        ship.step(0.001).unwrap();
        let difference = (unwrapped(&ship) - before) / 0.002;
        assert!((difference - rate).abs() < 1e-6, "{difference} vs {rate}");
        largest_rate = largest_rate.max((rate - ship.low_frequency_yaw_rate()).abs());
    }
    assert!(
        largest_rate > 1e-3,
        "the wave heading must move: {largest_rate}"
    );
}

#[test]
fn calm_water_and_the_linear_model_have_no_harmonics() {
    let mut calm = jonswap_ship(|p| p.significant_wave_height = 0.0);
    assert!(calm.harmonics().is_none());
    calm.step(100.0).unwrap();
    assert_eq!(calm.wave_elevation_response(), 0.0);
    assert_eq!(calm.peak_encounter_frequency(), 0.0);
    let linear = jonswap_ship(|p| p.wave_spectrum = LINEAR_MODEL);
    assert!(linear.harmonics().is_none());
    // The linear model's wp, whatever the speed and direction.
    assert_eq!(
        linear.peak_encounter_frequency(),
        linear.calculated().waves.peak_frequency
    );
}

/// One internal step in the harmonic sea is the RK4 step of the dynamics in the sea
/// that the harmonics give at the along-wave speed of the heading predicted for the
/// middle of the step, U cos(psi_LF + r_LF h / 2 - chi), starting from the y_w the
/// state holds and ending on the sea's y_w, bit for bit.
#[test]
fn a_step_in_the_harmonic_sea_meets_the_sea_at_the_middle_heading() {
    // A wave direction other than 0 and pi, where cos(psi - chi) = cos(psi + chi).
    let mut ship = jonswap_ship(|p| {
        p.initial_yaw_rate = 0.05;
        p.wave_direction = 1.0;
    });
    ship.set_rudder_command(0.2);
    ship.step(0.5).unwrap();
    let (p, s) = (ship.parameters().clone(), *ship.state());
    let h = p.internal_step_size;
    let middle_heading = s.low_frequency_heading + 0.5 * h * s.low_frequency_yaw_rate;
    let speed = p.ship_speed * (middle_heading - p.wave_direction).cos();
    let mut sea = ship.harmonics().unwrap().clone();
    let resync = ship.seaway.cell_index % RESYNC_CELLS == 0;
    let (middle, end) = sea.advance_full_cell(speed, resync);
    let wave = WaveSamples { start: s.wave_elevation_response, middle, end };
    let dynamics = crate::parameters::dynamics(&p, ship.calculated());
    let expected = dynamics.runge_kutta_step_in_sea(&s, 0.2, wave, h);
    ship.step(h).unwrap();
    let state = ship.state();
    assert_eq!(state.low_frequency_heading.to_bits(), expected.low_frequency_heading.to_bits());
    assert_eq!(state.low_frequency_yaw_rate.to_bits(), expected.low_frequency_yaw_rate.to_bits());
    assert_eq!(state.rudder_angle.to_bits(), expected.rudder_angle.to_bits());
    assert_eq!(state.wave_elevation_response.to_bits(), end.to_bits());
    assert_eq!(ship.harmonics(), Some(&sea));
}


/// The harmonic sea starts where its harmonics are: y_w at the start is their sum, not
/// the linear model's 0, before and after initialization.
#[test]
fn the_harmonic_sea_starts_at_its_elevation() {
    let ship = jonswap_ship(|_| {});
    let elevation = ship.harmonics().unwrap().elevation();
    assert!(elevation.abs() > 1e-3, "{elevation}");
    assert_eq!(ship.wave_elevation_response(), elevation);
    let fresh = Ship::with_parameters(ship.parameters().clone()).unwrap();
    assert_eq!(fresh.wave_elevation_response(), elevation);
}
