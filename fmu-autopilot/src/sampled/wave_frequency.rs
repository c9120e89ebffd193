//! Online estimate of the wave peak (encounter) frequency from the wave-frequency part
//! of the measured heading (not in the paper; see docs/wave-filtering.md).
//!
//! The autopilot does not know the sea. It estimates the peak of the spectrum of the
//! wave motion it filters out, with a bank of exponentially windowed discrete Fourier
//! sums (a sliding periodogram):
//! - the wave signal (measured heading less the filtered low-frequency heading) is
//!   averaged over blocks of about one second;
//! - for each candidate frequency w_i (0.25 .. 1.5 rad/s, 0.01 apart) a complex sum
//!   X_i <- e^{-D/tau_w} e^{-j w_i D} X_i + x_m is kept and windowed once more the same
//!   way (Y_i; tau_w = 30 s, two cascaded windows of about 60 s together), and the power
//!   |Y_i|^2 is averaged over tau_p = 200 s;
//! - the peak of that spectrum, smoothed over +-0.04 rad/s and refined by a parabola
//!   through the three bins around it, is the raw estimate; the frequency in use
//!   follows it with a 60 s time constant, so the notch moves smoothly.
//!
//! Guards: the spectrum takes nothing during turns (the reference model moving, when the
//! heading change is not wave motion; the amplitude is measured on through them), nor
//! in calm water (wave motion below
//! `MINIMUM_WAVE_AMPLITUDE` RMS), and no raw estimate outside `FREQUENCY_RANGE` (the
//! encounter peak of wind seas for a ship under way) is taken; until the first
//! accepted estimate, and whenever the guards hold it, the frequency stays as it was
//! (the starting value: `INITIAL_FREQUENCY`).

use serde::{Deserialize, Serialize};

/// Lowest and highest candidate frequency of the bank [rad/s].
const LOWEST_BIN: f64 = 0.25;
const BIN_SPACING: f64 = 0.01;
const BINS: usize = 126;
/// Accepted range of the peak estimate [rad/s].
pub const FREQUENCY_RANGE: (f64, f64) = (0.3, 1.3);
/// Where the estimate starts before the first accepted peak [rad/s] (a moderate sea,
/// Hs about 4.5 m in the Pierson-Moskowitz model).
pub const INITIAL_FREQUENCY: f64 = 0.6;
/// Wave-frequency heading below this RMS is calm water [rad] (0.01 deg).
pub const MINIMUM_WAVE_AMPLITUDE: f64 = 0.01 * std::f64::consts::PI / 180.0;
/// Block length over which the signal is averaged before the bank [s].
const BLOCK: f64 = 1.0;
/// Window of each Fourier sum, averaging of the powers, response of the estimate [s].
const WINDOW: f64 = 30.0;
const POWER_AVERAGING: f64 = 200.0;
const RESPONSE: f64 = 60.0;
/// Accumulated (unfrozen) time before the first estimate is accepted [s].
const WARM_UP: f64 = 120.0;
/// Half-width of the smoothing of the spectrum across bins.
const SMOOTHING_BINS: usize = 4;

/// The estimator's constants for one sample period.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct EstimatorDesign {
    /// Samples per block.
    block_samples: u32,
    /// Block duration D [s].
    block: f64,
}

impl EstimatorDesign {
    pub fn new(sample_period: f64) -> Self {
        let block_samples = (BLOCK / sample_period).round().clamp(1.0, 1e6) as u32;
        Self {
            block_samples,
            block: f64::from(block_samples) * sample_period,
        }
    }

    /// Whether the wave band can be seen at all: blocks short enough that the highest
    /// candidate frequency is below the Nyquist frequency.
    pub fn can_estimate(&self) -> bool {
        frequency_of(BINS - 1) * self.block < std::f64::consts::PI
    }
}

fn frequency_of(bin: usize) -> f64 {
    LOWEST_BIN + BIN_SPACING * bin as f64
}

/// The estimator's memory.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FrequencyEstimator {
    /// The estimate in use [rad/s].
    pub frequency: f64,
    block_sum: f64,
    /// The same block sum of the residual that measures the wave motion's amplitude.
    residual_sum: f64,
    block_count: u32,
    /// A turn during the present block (its wave signal is not used).
    turned: bool,
    /// Re and Im of each bin's windowed sum, and of the same sum windowed once more
    /// (two cascaded exponential windows: spectral leakage falling as 1/dw^4, not as
    /// 1/dw^2, so the heavy high-frequency tail of a wave spectrum does not pull the
    /// peak up).
    sums: Vec<[f64; 2]>,
    smoothed_sums: Vec<[f64; 2]>,
    powers: Vec<f64>,
    /// The two previous block means of the residual, and the averaged square of the
    /// second difference of successive block means [rad^2]: the wave band's power, with
    /// slow heading changes (a turn, an observer's lag: offsets, ramps and parabolas)
    /// differenced away.
    previous_means: Option<[f64; 2]>,
    variance: f64,
    /// Unfrozen time accumulated [s].
    accumulated: f64,
}

impl FrequencyEstimator {
    pub fn new(initial_frequency: f64) -> Self {
        Self {
            frequency: initial_frequency,
            block_sum: 0.0,
            residual_sum: 0.0,
            block_count: 0,
            turned: false,
            sums: vec![[0.0; 2]; BINS],
            smoothed_sums: vec![[0.0; 2]; BINS],
            powers: vec![0.0; BINS],
            previous_means: None,
            variance: 0.0,
            accumulated: 0.0,
        }
    }

    /// Whether every number is finite and the bank has its `BINS` bins (for a state
    /// read back from outside).
    pub fn is_finite(&self) -> bool {
        [self.sums.len(), self.smoothed_sums.len(), self.powers.len()] == [BINS; 3]
            && self.frequency.is_finite()
            && self.block_sum.is_finite()
            && self.residual_sum.is_finite()
            && self.variance.is_finite()
            && self.previous_means.is_none_or(|m| m.iter().all(|x| x.is_finite()))
            && self.accumulated.is_finite()
            && self.sums.iter().chain(&self.smoothed_sums).flatten().chain(&self.powers).all(|x| x.is_finite())
    }

    /// The wave motion's amplitude as seen in the residual [rad]: the RMS of the
    /// residual's second differences of block means scaled back by their gain
    /// (2 sin(w D / 2))^2 at the frequency in use (the RMS of a narrow band around it).
    pub fn wave_amplitude(&self, design: &EstimatorDesign) -> f64 {
        let gain = (2.0 * (self.frequency * design.block / 2.0).sin()).powi(2).max(1e-6);
        self.variance.sqrt() / gain
    }

    /// One sample of the wave signal `wave` [rad] (whose spectrum's peak is sought) and
    /// of the `residual` [rad] that measures the amplitude (a signal that holds the
    /// wave motion, or part of it, and nothing slow that lasts: the paper's LESO's
    /// heading residual); `hold` freezes the estimate (a turn).
    pub fn update(&mut self, design: &EstimatorDesign, wave: f64, residual: f64, hold: bool) {
        if !design.can_estimate() {
            return;
        }
        // The residual's block runs on through turns (the LESO follows a turn, so its
        // residual holds the waves and little else: the amplitude stays known); the
        // wave signal's block is spoilt by a turn and dropped.
        self.turned |= hold;
        self.block_sum += wave;
        self.residual_sum += residual;
        self.block_count += 1;
        if self.block_count < design.block_samples {
            return;
        }
        let count = f64::from(self.block_count);
        let (mean, residual) = (self.block_sum / count, self.residual_sum / count);
        let turned = std::mem::take(&mut self.turned);
        self.block_sum = 0.0;
        self.residual_sum = 0.0;
        self.block_count = 0;
        let averaging = design.block / POWER_AVERAGING;
        match self.previous_means {
            Some([before, previous]) => {
                let second_difference = residual - 2.0 * previous + before;
                self.variance += averaging * (second_difference.powi(2) - self.variance);
                self.previous_means = Some([previous, residual]);
            }
            None => self.previous_means = Some([residual, residual]),
        }
        if !turned {
            self.add_block(design, mean);
        }
    }

    fn add_block(&mut self, design: &EstimatorDesign, mean: f64) {
        let block = design.block;
        let decay = (-block / WINDOW).exp();
        let averaging = block / POWER_AVERAGING;
        let bins = self.sums.iter_mut().zip(self.smoothed_sums.iter_mut()).zip(self.powers.iter_mut());
        for (bin, ((sum, smoothed), power)) in bins.enumerate() {
            let (sin, cos) = (frequency_of(bin) * block).sin_cos();
            // X <- decay e^{-j w D} X + x, then Y <- decay e^{-j w D} Y + X
            let rotate = |[re, im]: [f64; 2]| [decay * (cos * re + sin * im), decay * (cos * im - sin * re)];
            let [re, im] = rotate(*sum);
            *sum = [re + mean, im];
            let [re, im] = rotate(*smoothed);
            *smoothed = [re + sum[0], im + sum[1]];
            *power += averaging * (smoothed[0] * smoothed[0] + smoothed[1] * smoothed[1] - *power);
        }
        self.accumulated += block;
        if self.accumulated < WARM_UP || self.wave_amplitude(design) < MINIMUM_WAVE_AMPLITUDE {
            return;
        }
        if let Some(peak) = self.peak() {
            self.frequency += (block / RESPONSE).min(1.0) * (peak - self.frequency);
        }
    }

    /// The peak of the smoothed spectrum, or None outside `FREQUENCY_RANGE`.
    fn peak(&self) -> Option<f64> {
        let smoothed: Vec<f64> = (0..BINS)
            .map(|i| {
                let (lo, hi) = (i.saturating_sub(SMOOTHING_BINS), (i + SMOOTHING_BINS).min(BINS - 1));
                (lo..=hi)
                    .map(|j| {
                        let weight = (SMOOTHING_BINS + 1 - i.abs_diff(j)) as f64;
                        weight * self.powers[j]
                    })
                    .sum::<f64>()
            })
            .collect();
        let (best, _) = smoothed
            .iter()
            .enumerate()
            .fold((0, f64::MIN), |(bi, bv), (i, &v)| if v > bv { (i, v) } else { (bi, bv) });
        if best == 0 || best == BINS - 1 {
            return None;
        }
        let (left, centre, right) = (smoothed[best - 1], smoothed[best], smoothed[best + 1]);
        let curvature = left - 2.0 * centre + right;
        let offset = if curvature < 0.0 { 0.5 * (left - right) / curvature } else { 0.0 };
        let peak = frequency_of(best) + offset.clamp(-0.5, 0.5) * BIN_SPACING;
        (FREQUENCY_RANGE.0..=FREQUENCY_RANGE.1).contains(&peak).then_some(peak)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A narrow-band random sea: a sum of sines with random phases around `peak`,
    /// amplitude `rms` [rad], from a fixed linear congruential sequence.
    fn sea(peak: f64, rms: f64, seed: u64) -> impl Fn(f64) -> f64 {
        let mut state = seed;
        let mut next = move || {
            state = state.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            (state >> 11) as f64 / (1u64 << 53) as f64
        };
        let components: Vec<(f64, f64, f64)> = (0..60)
            .map(|i| {
                let w = peak * (0.7 + 0.6 * (i as f64 + next()) / 60.0);
                // a spectrum falling off symmetric around the peak
                let a = (-((w - peak) / (0.12 * peak)).powi(2)).exp();
                (w, a, std::f64::consts::TAU * next())
            })
            .collect();
        let norm = (components.iter().map(|c| c.1 * c.1 / 2.0).sum::<f64>()).sqrt();
        move |t| components.iter().map(|&(w, a, p)| rms * a / norm * (w * t + p).sin()).sum()
    }

    fn run(estimator: &mut FrequencyEstimator, signal: impl Fn(f64) -> f64, from: f64, seconds: f64, h: f64) {
        let design = EstimatorDesign::new(h);
        for k in 0..(seconds / h) as usize {
            let x = signal(from + k as f64 * h);
            estimator.update(&design, x, x, false);
        }
    }

    #[test]
    fn converges_for_peaks_from_0_35_to_0_8_rad_s() {
        for (i, peak) in [0.35, 0.475, 0.6, 0.8].into_iter().enumerate() {
            for start in [0.4, 1.0] {
                let mut estimator = FrequencyEstimator::new(start);
                run(&mut estimator, sea(peak, 0.0175, 7 + i as u64), 0.0, 600.0, 0.1);
                let error = estimator.frequency / peak - 1.0;
                eprintln!("peak {peak} from {start}: error {:+.4}", error);
                assert!(error.abs() < 0.1, "peak {peak}, from {start}: {}", estimator.frequency);
            }
        }
    }

    #[test]
    fn holds_in_calm_water_and_during_turns() {
        let mut estimator = FrequencyEstimator::new(0.6);
        // Calm: a tiny residue below the amplitude guard.
        run(&mut estimator, sea(0.9, 0.2 * MINIMUM_WAVE_AMPLITUDE, 3), 0.0, 900.0, 0.1);
        assert_eq!(estimator.frequency, 0.6);
        // A turn with waves: frozen.
        let design = EstimatorDesign::new(0.1);
        let waves = sea(0.9, 0.0175, 4);
        for k in 0..6000 {
            let x = waves(k as f64 * 0.1);
            estimator.update(&design, x, x, true);
        }
        assert_eq!(estimator.frequency, 0.6);
        // Out of range peaks are not taken.
        run(&mut estimator, sea(0.2, 0.0175, 5), 0.0, 900.0, 0.1);
        assert!((estimator.frequency - 0.6).abs() < 0.05, "{}", estimator.frequency);
    }

    #[test]
    fn amplitude_is_the_rms_of_the_wave_band_and_ignores_slow_drift() {
        // 0.5 deg RMS of waves on top of a slowly decaying 10 deg offset, in blocks of
        // 1 s (h = 0.1 s) and of 1.2 s (three samples of 0.4 s).
        let rms = 0.5_f64.to_radians();
        let waves = sea(0.5, rms, 11);
        let drift = |t: f64| 10.0_f64.to_radians() * (-t / 100.0).exp();
        for h in [0.1, 0.4] {
            let mut estimator = FrequencyEstimator::new(0.5);
            let design = EstimatorDesign::new(h);
            for k in 0..(1200.0 / h) as usize {
                let t = k as f64 * h;
                estimator.update(&design, waves(t), waves(t) + drift(t), false);
            }
            let amplitude = estimator.wave_amplitude(&design);
            assert!((amplitude / rms - 1.0).abs() < 0.25, "h {h}: {} deg", amplitude.to_degrees());
        }
        let design = EstimatorDesign::new(0.1);
        // A slow swing alone (0.2 deg at 0.01 rad/s, twenty times the guard): below it.
        let mut calm = FrequencyEstimator::new(0.5);
        for k in 0..12_000 {
            let t = k as f64 * 0.1;
            calm.update(&design, 0.0, 0.2_f64.to_radians() * (0.01 * t).sin(), false);
        }
        assert!(calm.wave_amplitude(&design) < 0.5 * MINIMUM_WAVE_AMPLITUDE);
    }

    /// An estimator whose averaged spectrum is `power(w)` at each bin.
    fn with_powers(power: impl Fn(f64) -> f64) -> FrequencyEstimator {
        let mut estimator = FrequencyEstimator::new(0.6);
        estimator.powers = (0..BINS).map(|bin| power(frequency_of(bin))).collect();
        estimator
    }

    /// The peak of a symmetric spectrum is its centre, between the bins: the smoothing
    /// is symmetric and the parabola through the three bins around the largest finds
    /// the vertex to a small fraction of a bin (0.01 rad/s).
    #[test]
    fn the_peak_is_found_between_the_bins() {
        for centre in [0.3512, 0.4449, 0.6, 0.6234, 0.8791, 1.2468] {
            for width in [0.02, 0.06] {
                let estimator = with_powers(|w| (-((w - centre) / width).powi(2)).exp());
                let peak = estimator.peak().unwrap();
                assert!((peak - centre).abs() < 2e-4, "centre {centre}, width {width}: {peak}");
            }
        }
        // Largest at either end of the bank, or outside the accepted range: none.
        let (lowest, highest) = (frequency_of(0), frequency_of(BINS - 1));
        assert_eq!(with_powers(|w| (-(w - lowest) / 0.002).exp()).peak(), None);
        assert_eq!(with_powers(|w| ((w - highest) / 0.002).exp()).peak(), None);
        for centre in [0.28, 1.33] {
            assert_eq!(with_powers(|w| (-((w - centre) / 0.03).powi(2)).exp()).peak(), None, "{centre}");
        }
    }

    /// The smoothing is a triangle over +-0.04 rad/s (weights 5, 4, 3, 2, 1 bins
    /// away 0..4): a lone bin's power reaches the bins 4 away. So the parabola through
    /// the bins either side of the largest sees a second line 0.05 rad/s away, and not
    /// one 0.06 rad/s away. With a line of 1 and one of 0.5 five bins above it, the
    /// smoothed bins around the first are 4, 5, 4.5, whose parabola has its vertex 1/6
    /// of a bin above the first line.
    #[test]
    fn the_smoothing_reaches_0_04_rad_s() {
        let line = 50;
        let two_lines = |apart: usize| {
            let mut estimator = FrequencyEstimator::new(0.6);
            estimator.powers[line] = 1.0;
            estimator.powers[line + apart] = 0.5;
            estimator.peak().unwrap()
        };
        let pulled = (two_lines(5) - frequency_of(line)) / BIN_SPACING;
        assert!((pulled - 1.0 / 6.0).abs() < 1e-9, "{pulled} bins");
        assert_eq!(two_lines(6), frequency_of(line));
    }

    /// A pure tone, a degree in amplitude, in blocks of 1 s and of 1.2 s: the estimate
    /// settles on its frequency to a fraction of a bin.
    #[test]
    fn a_pure_tone_is_found_to_a_fraction_of_a_bin() {
        for h in [0.1, 0.4] {
            for tone in [0.4123, 0.6234, 0.9876] {
                let mut estimator = FrequencyEstimator::new(0.6);
                run(&mut estimator, |t| 1.0_f64.to_radians() * (tone * t).sin(), 0.0, 1500.0, h);
                let error = estimator.frequency - tone;
                eprintln!("h {h}, tone {tone}: error {error:+.5}");
                assert!(error.abs() < 5e-4, "h {h}, tone {tone}: {}", estimator.frequency);
            }
        }
    }

    /// The spectrum is a power: it does not depend on the phase of the wave motion
    /// (the same tone 0.6 rad later gives the same powers around the peak).
    #[test]
    fn the_spectrum_does_not_depend_on_the_phase() {
        let (mut sine, mut cosine) = (FrequencyEstimator::new(0.6), FrequencyEstimator::new(0.6));
        let amplitude = 1.0_f64.to_radians();
        run(&mut sine, |t| amplitude * (0.7 * t).sin(), 0.0, 1000.0, 0.1);
        run(&mut cosine, |t| amplitude * (0.7 * t + 0.6).sin(), 0.0, 1000.0, 0.1);
        let peak_bin = ((0.7 - LOWEST_BIN) / BIN_SPACING).round() as usize;
        let worst = (peak_bin - 5..=peak_bin + 5)
            .map(|bin| (sine.powers[bin] / cosine.powers[bin] - 1.0).abs())
            .fold(0.0, f64::max);
        eprintln!("phase dependence of the powers around the peak: {worst:e}");
        assert!(worst < 2e-3, "{worst}");
    }

    /// No estimate is taken before `WARM_UP` (120 s) of blocks: the 119th block leaves
    /// the starting frequency, the 120th takes the first step towards the tone.
    #[test]
    fn the_first_estimate_comes_after_120_s() {
        let tone = |t: f64| 1.0_f64.to_radians() * (0.9 * t).sin();
        let mut estimator = FrequencyEstimator::new(0.6);
        run(&mut estimator, tone, 0.0, 119.0, 0.1);
        assert_eq!(estimator.frequency, 0.6);
        run(&mut estimator, tone, 119.0, 1.0, 0.1);
        assert!(estimator.frequency > 0.6, "{}", estimator.frequency);
    }

    /// The calm-water guard sits at 0.01 deg RMS of wave motion: half of it holds the
    /// estimate, twice it lets the estimate follow the sea.
    #[test]
    fn the_calm_water_guard_is_at_0_01_deg_rms() {
        for (times, moves) in [(0.5, false), (2.0, true)] {
            let mut estimator = FrequencyEstimator::new(0.6);
            run(&mut estimator, sea(0.8, times * 0.01_f64.to_radians(), 9), 0.0, 900.0, 0.1);
            assert_eq!(estimator.frequency > 0.7, moves, "{times} x: {}", estimator.frequency);
            assert_eq!(estimator.frequency == 0.6, !moves, "{times} x: {}", estimator.frequency);
        }
    }

    #[test]
    fn too_long_sample_periods_hold_the_estimate() {
        assert!(EstimatorDesign::new(0.1).can_estimate());
        assert!(!EstimatorDesign::new(3.0).can_estimate());
        // One sample a block past 1.5 s: the highest bin, 1.5 rad/s, must stay below the
        // Nyquist frequency pi / D, and at it is not seen.
        assert!(EstimatorDesign::new(1.8).can_estimate());
        assert!(EstimatorDesign::new(2.09).can_estimate(), "1.5 rad/s at 2.09 s: below pi / D");
        assert!(!EstimatorDesign::new(2.2).can_estimate());
        let at_nyquist = std::f64::consts::PI / frequency_of(BINS - 1);
        assert_eq!(frequency_of(BINS - 1) * at_nyquist, std::f64::consts::PI);
        assert!(!EstimatorDesign::new(at_nyquist).can_estimate());
        let mut estimator = FrequencyEstimator::new(0.6);
        run(&mut estimator, sea(0.5, 0.0175, 6), 0.0, 3000.0, 3.0);
        assert_eq!(estimator.frequency, 0.6);
    }
}
