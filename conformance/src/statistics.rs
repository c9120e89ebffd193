//! Statistics of a stationary signal over a window, with standard errors from the
//! scatter of equal sub-blocks (batch means), so two windows can be compared within
//! their own sampling uncertainty instead of a hand-picked tolerance.

#[derive(Debug, Clone, Copy)]
pub struct Estimate {
    pub value: f64,
    /// Standard error from the scatter of the blocks.
    pub error: f64,
}

impl Estimate {
    /// Whether two estimates agree within `sigmas` combined standard errors.
    pub fn agrees_with(&self, other: &Estimate, sigmas: f64) -> bool {
        (self.value - other.value).abs() <= sigmas * self.error.hypot(other.error)
    }

    /// The difference in combined standard errors.
    pub fn z_score(&self, other: &Estimate) -> f64 {
        (self.value - other.value) / self.error.hypot(other.error)
    }
}

#[derive(Debug, Clone, Copy)]
pub struct WindowStatistics {
    pub mean: Estimate,
    pub standard_deviation: Estimate,
    /// Mean time between up-crossings of the window mean [s].
    pub up_crossing_period: Estimate,
    pub minimum: f64,
    pub maximum: f64,
}

fn mean(values: &[f64]) -> f64 {
    values.iter().sum::<f64>() / values.len() as f64
}

/// Mean and standard error of block values.
fn batch(values: &[f64]) -> Estimate {
    let m = mean(values);
    let n = values.len() as f64;
    let var = values.iter().map(|v| (v - m).powi(2)).sum::<f64>() / (n - 1.0);
    Estimate { value: m, error: (var / n).sqrt() }
}

fn up_crossings(samples: &[f64], level: f64) -> usize {
    samples.windows(2).filter(|w| w[0] < level && w[1] >= level).count()
}

/// Statistics of `samples` taken every `dt` seconds, errors from `blocks` blocks.
pub fn window(samples: &[f64], dt: f64, blocks: usize) -> WindowStatistics {
    assert!(blocks >= 2 && samples.len() >= 2 * blocks);
    let size = samples.len() / blocks;
    let overall = mean(samples);
    let mut means = Vec::new();
    let mut deviations = Vec::new();
    let mut periods = Vec::new();
    for block in samples.chunks_exact(size) {
        let m = mean(block);
        means.push(m);
        deviations.push((block.iter().map(|v| (v - m).powi(2)).sum::<f64>() / (block.len() - 1) as f64).sqrt());
        let crossings = up_crossings(block, overall).max(1);
        periods.push(block.len() as f64 * dt / crossings as f64);
    }
    WindowStatistics {
        mean: batch(&means),
        standard_deviation: batch(&deviations),
        up_crossing_period: batch(&periods),
        minimum: samples.iter().copied().fold(f64::INFINITY, f64::min),
        maximum: samples.iter().copied().fold(f64::NEG_INFINITY, f64::max),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rng::Rng;

    #[test]
    fn windows_of_one_white_noise_agree_and_of_two_levels_do_not() {
        let mut rng = Rng::new(3);
        let noise: Vec<f64> = (0..20_000).map(|_| rng.uniform(-1.0, 1.0)).collect();
        let a = window(&noise[..10_000], 1.0, 10);
        let b = window(&noise[10_000..], 1.0, 10);
        assert!(a.standard_deviation.agrees_with(&b.standard_deviation, 4.0), "{a:?} {b:?}");
        assert!((a.standard_deviation.value - (1.0f64 / 3.0).sqrt()).abs() < 0.02);
        let louder: Vec<f64> = noise[10_000..].iter().map(|x| 1.2 * x).collect();
        let c = window(&louder, 1.0, 10);
        assert!(!a.standard_deviation.agrees_with(&c.standard_deviation, 4.0), "{a:?} {c:?}");
    }

    /// Two estimates 10 apart with errors 3 and 4 (combined 5, exactly): 2 standard
    /// errors apart, which is within 2 sigmas and not within 1.9.
    #[test]
    fn estimates_agree_within_their_combined_error() {
        let a = Estimate { value: 0.0, error: 3.0 };
        let b = Estimate { value: 10.0, error: 4.0 };
        assert!(a.agrees_with(&b, 2.0) && b.agrees_with(&a, 2.0));
        assert!(!a.agrees_with(&b, 1.9) && !b.agrees_with(&a, 1.9));
        assert_eq!(a.z_score(&b), -2.0);
        assert_eq!(b.z_score(&a), 2.0);
    }

    /// The batch mean of 1, 2, 3, 4: 2.5, standard error sqrt(var / n) with the
    /// sample variance (n - 1 = 3): sqrt(5/3 / 4).
    #[test]
    fn a_batch_has_the_sample_mean_and_standard_error() {
        let e = batch(&[1.0, 2.0, 3.0, 4.0]);
        assert_eq!(e.value, 2.5);
        assert!((e.error - (5.0f64 / 12.0).sqrt()).abs() < 1e-15, "{e:?}");
    }

    /// A staircase 4, 5, 6, 5 repeated (0.5 s a sample): one up-crossing of its mean
    /// 5 in each 2 s (at 4 -> 5; 5 -> 6 starts at the level, not below it), each
    /// block's deviation sqrt(20/39) (10 periods of 40 samples, n - 1 = 39), the same
    /// in every block, so every standard error is 0.
    #[test]
    fn a_staircase_has_its_period_deviation_and_extremes() {
        let samples: Vec<f64> = (0..400).map(|i| [4.0, 5.0, 6.0, 5.0][i % 4]).collect();
        let w = window(&samples, 0.5, 10);
        assert_eq!(w.mean.value, 5.0);
        assert_eq!(w.mean.error, 0.0);
        assert!((w.standard_deviation.value - (20.0f64 / 39.0).sqrt()).abs() < 1e-15, "{w:?}");
        assert!(w.standard_deviation.error < 1e-15);
        assert_eq!(w.up_crossing_period.value, 2.0);
        assert_eq!(w.up_crossing_period.error, 0.0);
        assert_eq!((w.minimum, w.maximum), (4.0, 6.0));
        // A signal that never sits at its mean: -1, 1 alternating, one up-crossing in
        // two samples.
        let alternating: Vec<f64> = (0..8).map(|i| if i % 2 == 0 { -1.0 } else { 1.0 }).collect();
        assert_eq!(window(&alternating, 1.0, 2).up_crossing_period.value, 2.0);
        // The smallest window allowed: two blocks of two samples.
        let two = window(&[-1.0, 1.0, -1.0, 1.0], 1.0, 2);
        assert_eq!(two.up_crossing_period.value, 2.0);
    }

    /// A window without a crossing counts one, so its period is the block's length.
    #[test]
    fn a_block_without_a_crossing_has_its_length_as_period() {
        let ramp: Vec<f64> = (0..40).map(|i| if i < 20 { 1.0 } else { -1.0 }).collect();
        let w = window(&ramp, 0.25, 2);
        assert_eq!(w.up_crossing_period.value, 5.0);
    }

    #[test]
    #[should_panic]
    fn one_block_is_refused() {
        window(&[1.0, 2.0, 3.0, 4.0], 1.0, 1);
    }

    #[test]
    #[should_panic]
    fn fewer_than_two_samples_a_block_are_refused() {
        window(&[1.0, 2.0, 3.0], 1.0, 2);
    }
}
