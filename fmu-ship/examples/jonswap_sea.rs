//! Measures the JONSWAP sea against the linear wave model at Hs = 7 m (full load,
//! rudder amidships, zero speed): wave heading, low-frequency wander, how long the
//! harmonic sum takes to (nearly) repeat, and the encounter peak at 6.945 m/s.
//!
//! cargo run --release -p fmu-ship --example jonswap_sea [seconds]

use fmu_ship::harmonics::encounter_frequency;
use fmu_ship::parameters::{JONSWAP, LINEAR_MODEL};
use fmu_ship::{Ship, Parameters};

fn ship(wave_spectrum: i32, seed: i32, ship_speed: f64) -> Ship {
    let mut ship = Ship::with_parameters(Parameters {
        significant_wave_height: 7.0,
        wave_spectrum,
        wave_seed: seed,
        ship_speed,
        ..Parameters::default()
    })
    .expect("valid parameters");
    ship.initialize(0.0).expect("initialize");
    ship
}

/// The largest |rho(tau)| = |sum cos(w_i tau)| / N for tau in [from, to] (every 0.25 s):
/// the normalised autocorrelation of a sum of equal-amplitude harmonics.
fn largest_correlation(frequencies: &[f64], from: f64, to: f64) -> (f64, f64) {
    let mut best = (0.0, 0.0);
    let mut tau = from;
    while tau <= to {
        let rho = frequencies
            .iter()
            .map(|w| (w * tau).cos())
            .sum::<f64>()
            .abs()
            / frequencies.len() as f64;
        if rho > best.0 {
            best = (rho, tau);
        }
        tau += 0.25;
    }
    best
}

fn main() {
    let duration: f64 = std::env::args()
        .nth(1)
        .map_or(100_000.0, |a| a.parse().expect("seconds"));
    println!(
        "Hs = 7 m, full load (12.8 m), rudder 0, zero speed, {duration} s per seed after 2000 s"
    );
    for (name, spectrum) in [("linear model", LINEAR_MODEL), ("JONSWAP", JONSWAP)] {
        let (mut wave, mut low, mut samples) = (0.0, 0.0, 0.0);
        for seed in 1..=4 {
            let mut ship = ship(spectrum, seed, 0.0);
            ship.step(2_000.0).unwrap();
            let start = ship.state().low_frequency_heading;
            for _ in 0..(duration as usize) {
                ship.step(1.0).unwrap();
                wave += ship.wave_heading().powi(2);
                low += (ship.state().low_frequency_heading - start).powi(2);
                samples += 1.0;
            }
        }
        println!(
            "{name:>12}: wave heading std {:.3} deg, low-frequency heading rms {:.3} deg",
            (wave / samples).sqrt().to_degrees(),
            (low / samples).sqrt().to_degrees()
        );
    }
    let jonswap = ship(JONSWAP, 1, 0.0);
    let frequencies = jonswap.harmonics().unwrap().frequencies().to_vec();
    let (low, high) = (frequencies[0], frequencies[frequencies.len() - 1]);
    println!(
        "{} harmonics from {low:.3} to {high:.3} rad/s (wp {:.3})",
        frequencies.len(),
        jonswap.calculated().waves.peak_frequency
    );
    let (rho, tau) = largest_correlation(&frequencies, 300.0, 100_000.0);
    println!(
        "  random frequencies: largest |autocorrelation| for 300 s..1e5 s: {rho:.3} at {tau:.0} s"
    );
    let spacing = (high - low) / (frequencies.len() - 1) as f64;
    let comb: Vec<f64> = (0..frequencies.len())
        .map(|i| low + i as f64 * spacing)
        .collect();
    let period = std::f64::consts::TAU / spacing;
    let (rho, tau) = largest_correlation(&comb, 300.0, 1.5 * period);
    println!("  an equally spaced comb (dw {spacing:.4}) repeats after 2 pi / dw = {period:.0} s: |rho| {rho:.3} at {tau:.0} s");
    let wp = jonswap.calculated().waves.peak_frequency;
    let speed = fmu_ship::Parameters::default().ship_speed;
    for (name, cosine) in [("head", -1.0), ("beam", 0.0), ("following", 1.0)] {
        println!(
            "  {name:>9} seas at {speed} m/s: peak encounter frequency {:.3} rad/s",
            encounter_frequency(wp, speed * cosine).abs()
        );
    }
}
