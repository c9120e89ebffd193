//! Issue 14, the parameters of the JONSWAP sea (waveSpectrum, jonswapGamma,
//! waveComponents, shipSpeed, waveDirection): as in `parameters`, each set through the
//! FMI model interface and checked against a value computed here from the spectrum.

use super::parameters::{linear_model_variance, mean_square, out, pm_peak, pm_spectrum, run, ship};
use crate::vr;
use crate::Ship;
use std::f64::consts::PI;

/// JONSWAP (DNV-RP-C205, Goda's normalisation), written out here: S_PM(w) (1 - 0.287 ln
/// gamma) gamma^exp(-(w - wp)^2 / (2 s^2 wp^2)), s = 0.07 / 0.09 below / above wp.
fn jonswap(w: f64, hs: f64, gamma: f64) -> f64 {
    let wp = pm_peak(hs);
    let sigma: f64 = if w <= wp { 0.07 } else { 0.09 };
    let r = (-(w - wp).powi(2) / (2.0 * sigma * sigma * wp * wp)).exp();
    pm_spectrum(w, hs) * (1.0 - 0.287 * gamma.ln()) * gamma.powf(r)
}

/// Mean zero up-crossing rate sqrt(m2 / m0) / (2 pi) (Rice) of a spectrum on [0.5, 6] wp
/// seen at encounter frequencies w - w^2 v / g (v: speed along the waves).
fn rice_rate(spectrum: impl Fn(f64) -> f64, wp: f64, along_wave_speed: f64) -> f64 {
    let (low, high, n) = (0.5 * wp, 6.0 * wp, 200_000);
    let dw = (high - low) / n as f64;
    let (mut m0, mut m2) = (0.0, 0.0);
    for i in 0..n {
        let w = low + (i as f64 + 0.5) * dw;
        let s = spectrum(w) * dw;
        let we = w - w * w * along_wave_speed / 9.81;
        m0 += s;
        m2 += we * we * s;
    }
    (m2 / m0).sqrt() / (2.0 * PI)
}

fn up_crossings_per_second(ship: &mut Ship, duration: f64) -> f64 {
    let h = 0.1;
    let mut t = 0.0;
    let mut previous = out(ship, vr::WAVE_ELEVATION_RESPONSE);
    let mut count = 0;
    for _ in 0..(duration / h) as usize {
        t = run(ship, t, h, 1);
        let y = out(ship, vr::WAVE_ELEVATION_RESPONSE);
        if previous < 0.0 && y >= 0.0 {
            count += 1;
        }
        previous = y;
    }
    count as f64 / duration
}

/// waveSpectrum, jonswapGamma, waveComponents, shipSpeed and waveDirection: the JONSWAP
/// sea's up-crossing rate is Rice's sqrt(m2 / m0) / 2 pi of the spectrum of that gamma
/// seen at the encounter frequencies of speed U cos(psi - chi); its variance is the
/// linear model's (lambda wp S_PM(wp)) for any number of components.
#[test]
fn jonswap_parameters_set_the_sea_the_ship_meets() {
    let hs = 6.0;
    let wp = pm_peak(hs);
    let cases = [
        // (gamma, components, speed, direction, heading)
        (1.0, 200, 0.0, 0.0, 0.0),
        (5.0, 200, 0.0, 0.0, 0.0),
        (3.3, 400, 0.0, 0.0, 0.0),
        (3.3, 200, 4.0, 0.0, 0.0),      // following sea: fewer encounters
        (3.3, 200, 4.0, PI, 0.0),       // head sea: more
        (3.3, 200, 4.0, 0.0, 0.5 * PI), // beam sea: as at rest
    ];
    let mut rates = Vec::new();
    for (gamma, components, speed, direction, heading) in cases {
        let mut ship = ship(
            &[
                (vr::SIGNIFICANT_WAVE_HEIGHT, hs),
                (vr::JONSWAP_GAMMA, gamma),
                (vr::SHIP_SPEED, speed),
                (vr::WAVE_DIRECTION, direction),
                (vr::INITIAL_HEADING, heading),
                // The harmonic sea is exact at cell boundaries: 0.1 s cells, sampled
                // every 0.1 s, keep the test fast.
                (vr::INTERNAL_STEP_SIZE, 0.1),
            ],
            &[
                (vr::WAVE_SPECTRUM, 2),
                (vr::WAVE_COMPONENTS, components),
                (vr::WAVE_SEED, 21),
            ],
        );
        let v = speed * (heading - direction).cos();
        let expected_peak = (wp - wp * wp * v / 9.81).abs();
        assert!((out(&ship, vr::PEAK_ENCOUNTER_FREQUENCY) - expected_peak).abs() < 1e-12);
        let expected = rice_rate(|w| jonswap(w, hs, gamma), wp, v);
        let measured = up_crossings_per_second(&mut ship, 20_000.0);
        assert!(
            (measured / expected - 1.0).abs() < 0.03,
            "gamma {gamma} N {components} U {speed} chi {direction}: {measured} vs {expected}"
        );
        rates.push(expected);
    }
    // The cases differ by more than the tolerance, so each parameter is seen.
    assert!((rates[0] / rates[1] - 1.0).abs() > 0.06, "{rates:?}");
    assert!(
        rates[3] < 0.8 * rates[2] && rates[4] > 1.2 * rates[2],
        "{rates:?}"
    );
    assert!((rates[5] / rates[2] - 1.0).abs() < 1e-9);
}

/// The JONSWAP sea has the linear model's variance lambda wp S_PM(wp) with any number of
/// components, and another realisation for another number of components.
#[test]
fn wave_components_keep_the_variance_and_change_the_realisation() {
    let hs = 7.0;
    let mut ends = Vec::new();
    for (components, damping) in [(100, 0.2567), (1000, 0.2567), (300, 0.7)] {
        let mut ship = ship(
            &[
                (vr::SIGNIFICANT_WAVE_HEIGHT, hs),
                (vr::WAVE_DAMPING, damping),
                (vr::INTERNAL_STEP_SIZE, 0.1),
            ],
            &[(vr::WAVE_SPECTRUM, 2), (vr::WAVE_COMPONENTS, components)],
        );
        let measured = mean_square(&mut ship, 0.0, 8000.0);
        let expected = linear_model_variance(hs, damping);
        assert!(
            (measured / expected - 1.0).abs() < 0.12,
            "N {components}: {measured} vs {expected}"
        );
        ends.push(out(&ship, vr::WAVE_ELEVATION_RESPONSE));
    }
    assert_ne!(ends[0], ends[1]);
}

/// linearModel vs jonswap: the linear model's y_w is driven by white noise (its slope
/// jumps every internal step), the harmonic sea's is smooth: the mean square of the
/// second difference over 0.01 s relative to the variance differs by orders of magnitude.
#[test]
fn wave_spectrum_chooses_rough_or_smooth_waves() {
    let roughness = |spectrum: i32| {
        let mut ship = ship(
            &[(vr::SIGNIFICANT_WAVE_HEIGHT, 7.0)],
            &[(vr::WAVE_SPECTRUM, spectrum)],
        );
        let mut t = run(&mut ship, 0.0, 1.0, 100);
        let y: Vec<f64> = (0..20_000)
            .map(|_| {
                t = run(&mut ship, t, 0.01, 1);
                out(&ship, vr::WAVE_ELEVATION_RESPONSE)
            })
            .collect();
        let second: f64 = y
            .windows(3)
            .map(|w| (w[2] - 2.0 * w[1] + w[0]).powi(2))
            .sum::<f64>();
        let var: f64 = y.iter().map(|v| v * v).sum::<f64>();
        second / var
    };
    let (linear, jonswap) = (roughness(1), roughness(2));
    // White noise: E (d2 y)^2 ~ Kw^2 h^3 per sample (noise N(0, 1/h) held one step);
    // smooth: ~ w^4 h^4 var.
    assert!(
        linear > 100.0 * jonswap,
        "linear {linear}, jonswap {jonswap}"
    );
}
