//! Measures what the wave gains do at Hs = 7 m for the full-load ship (Table 5,
//! 12.8 m) with the rudder fixed amidships, and compares with closed forms.
//!
//! cargo run --release -p fmu-ship --example wave_statistics [waveYawGain] [seconds]

use fmu_ship::{Ship, Parameters};

fn main() {
    let mut args = std::env::args().skip(1);
    let wave_yaw_gain: f64 = args
        .next()
        .map_or(fmu_ship::Parameters::default().wave_yaw_gain, |a| {
            a.parse().expect("waveYawGain")
        });
    let duration: f64 = args
        .next()
        .map_or(200_000.0, |a| a.parse().expect("seconds"));
    let warm_up = 2_000.0;
    let sample_period = 1.0;

    println!("Hs = 7 m, loadingCondition 9 (12.8 m), rudder 0, waveYawGain = {wave_yaw_gain}");
    println!("{duration} s per seed after {warm_up} s warm-up, sampled every {sample_period} s");
    let mut all_wave_heading = Vec::new();
    let mut all_low_frequency = Vec::new();
    let mut theory = (0.0, 0.0);
    for seed in 1..=4 {
        let parameters = Parameters {
            significant_wave_height: 7.0,
            wave_yaw_gain,
            wave_seed: seed,
            ..Parameters::default()
        };
        let mut ship = Ship::with_parameters(parameters).unwrap();
        ship.initialize(0.0).unwrap();
        ship.step(warm_up).unwrap();
        let samples = (duration / sample_period) as usize;
        let (mut wave_sq, mut lf_sum, mut lf_sq) = (0.0, 0.0, 0.0);
        for _ in 0..samples {
            ship.step(sample_period).unwrap();
            let wave = ship.wave_heading();
            let low_frequency = ship.state().low_frequency_heading; // unwrapped, starts at 0
            wave_sq += wave * wave;
            lf_sum += low_frequency;
            lf_sq += low_frequency * low_frequency;
        }
        let n = samples as f64;
        let wave_std = (wave_sq / n).sqrt();
        let lf_mean = lf_sum / n;
        let lf_std = (lf_sq / n).sqrt(); // about 0 mean by symmetry: rms
        println!(
            "seed {seed}: std(waveHeading) {:.4} deg, rms(psi_LF) {:.4} deg (mean {:.4} deg)",
            wave_std.to_degrees(),
            lf_std.to_degrees(),
            lf_mean.to_degrees()
        );
        all_wave_heading.push(wave_std);
        all_low_frequency.push(lf_std);
        let c = ship.calculated();
        let waves = c.waves;
        let wave_theory = ship.parameters().wave_heading_gain * waves.output_variance().sqrt();
        theory = (
            wave_theory,
            low_frequency_heading_std(wave_yaw_gain, c.nomoto_time_constant, waves),
        );
    }
    let rms = |v: &[f64]| (v.iter().map(|x| x * x).sum::<f64>() / v.len() as f64).sqrt();
    println!(
        "all seeds: std(waveHeading) {:.4} deg (theory {:.4}), rms(psi_LF) {:.4} deg (theory {:.4})",
        rms(&all_wave_heading).to_degrees(),
        theory.0.to_degrees(),
        rms(&all_low_frequency).to_degrees(),
        theory.1.to_degrees()
    );
}

/// psi_LF = waveYawGain * Kw n / ((s + 1/T)(s^2 + 2 lambda wp s + wp^2)) with the rudder
/// at 0 and zero initial states; its variance is (1/2pi) integral |H(jw)|^2 dw.
fn low_frequency_heading_std(
    gain: f64,
    time_constant: f64,
    waves: fmu_ship::LinearWaveModel,
) -> f64 {
    let (wp, lambda, kw) = (waves.peak_frequency, waves.damping, waves.gain);
    let a = 1.0 / time_constant;
    let squared = |w: f64| {
        let lag = w * w + a * a;
        let wave = (wp * wp - w * w).powi(2) + (2.0 * lambda * wp * w).powi(2);
        (gain * kw).powi(2) / (lag * wave)
    };
    // Substitution w = a tan(u) resolves the narrow 1/T peak at zero frequency.
    let steps = 2_000_000;
    let du = std::f64::consts::FRAC_PI_2 / steps as f64;
    let integral: f64 = (0..steps)
        .map(|i| {
            let u = (i as f64 + 0.5) * du;
            let w = a * u.tan();
            squared(w) * a / u.cos().powi(2) * du
        })
        .sum();
    (integral / std::f64::consts::PI).sqrt()
}
