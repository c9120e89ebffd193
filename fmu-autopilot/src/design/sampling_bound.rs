//! When the continuous-time loop figures (`loop_analysis`, `implemented_loop`) still
//! describe the sampled autopilot, and when the sample period is too long for them.
//!
//! The sampled controller adds delay to the loop the analyses describe: the zero-order
//! hold of the rudder command, h/2 on average, and one more sample h that a host's
//! coupling may add (the command computed at t_k from the heading at t_k reaches the
//! ship one communication step later when the ship is stepped first or in parallel):
//! tau = 1.5 h, which lags the phase of the loop by w tau at frequency w and leaves the
//! gain unchanged. The continuous figures hold while that lag, at the highest gain
//! crossover, stays below the smallest phase margin: 1.5 h w_c < PM, i.e.
//! h < PM / (1.5 w_c). It is conservative (the smallest margin against the highest
//! crossover) and only a bound: past it the figures say nothing, which is what
//! `closedLoopStable` then reports (false), with a warning.
//!
//! The loop with the wave filter (`wave_loop`) has half a sample more: the heading
//! measured at a sample enters the measurement low-pass for the next one, held over
//! the period (h/2 on average), so tau = 2 h there (`WAVE_FILTER_DELAY_SAMPLES`).
//!
//! For the paper's gains (wc = 0.04, wo = 0.3 rad/s) around the full-load ship the
//! bound is 3.5 s for the eq. 44 loop (PM 33 deg at 0.11 rad/s) and 5.0 s for the loop
//! as implemented (PM 45 deg at 0.11 rad/s broken at the heading), 6.1 s for the loop
//! with the wave filter (normal mode, w0 0.6 rad/s: PM 76 deg at 0.109 rad/s, 2 h of
//! delay); the default sample period is 0.1 s.

use crate::design::loop_analysis::LoopMargins;

/// The delay the sampled controller adds to the continuous loop, in sample periods:
/// ZOH h/2 plus one sample h.
pub const DELAY_SAMPLES: f64 = 1.5;

/// The same with the wave filter: its measurement low-pass adds a held sample, h/2.
pub const WAVE_FILTER_DELAY_SAMPLES: f64 = 2.0;

/// The highest gain crossover of `margins` (0 when there is none).
fn highest_crossover(margins: &LoopMargins) -> f64 {
    margins
        .gain_crossovers
        .iter()
        .copied()
        .fold(margins.phase_margin.frequency, f64::max)
}

/// The longest sample period for which the continuous figures of `margins` hold when
/// the sampling delays the loop by `delay_samples` sample periods (infinite when the
/// loop has no gain crossover to lag; 0 when it is not stable).
pub fn largest_sample_period_with(margins: &LoopMargins, delay_samples: f64) -> f64 {
    if !margins.stable {
        return 0.0;
    }
    let highest_crossover = highest_crossover(margins);
    if highest_crossover > 0.0 {
        margins.phase_margin.value.max(0.0) / (delay_samples * highest_crossover)
    } else {
        f64::INFINITY
    }
}

/// `largest_sample_period_with` the delay of the 3-state loops, 1.5 samples.
pub fn largest_sample_period(margins: &LoopMargins) -> f64 {
    largest_sample_period_with(margins, DELAY_SAMPLES)
}

/// Whether the loop of `margins` is stable and its continuous figures hold at
/// `sample_period` with a delay of `delay_samples` sample periods.
pub fn stable_when_sampled_with(margins: &LoopMargins, sample_period: f64, delay_samples: f64) -> bool {
    margins.stable && sample_period < largest_sample_period_with(margins, delay_samples)
}

/// `stable_when_sampled_with` the delay of the 3-state loops, 1.5 samples.
pub fn stable_when_sampled(margins: &LoopMargins, sample_period: f64) -> bool {
    stable_when_sampled_with(margins, sample_period, DELAY_SAMPLES)
}

/// The warning for a stable continuous loop whose figures do not hold at
/// `sample_period` with a delay of `delay_samples` sample periods, `None` otherwise.
/// `which` names the loop.
pub fn warning_with(which: &str, margins: &LoopMargins, sample_period: f64, delay_samples: f64) -> Option<String> {
    if !margins.stable || stable_when_sampled_with(margins, sample_period, delay_samples) {
        return None;
    }
    let tau = delay_samples * sample_period;
    let w = highest_crossover(margins);
    Some(format!(
        "samplePeriod {sample_period} s is too long for the continuous analysis of {which}: the hold and the \
         sampling delay ({delay_samples} samplePeriod = {tau} s) lag the phase by {:.0} deg at the gain crossover \
         {w:.4} rad/s, more than the phase margin of {:.0} deg, so it reports the loop as not stable \
         (the figures hold for samplePeriod < {:.3} s)",
        (w * tau).to_degrees(),
        margins.phase_margin.value.to_degrees(),
        largest_sample_period_with(margins, delay_samples)
    ))
}

/// `warning_with` the delay of the 3-state loops, 1.5 samples.
pub fn warning(which: &str, margins: &LoopMargins, sample_period: f64) -> Option<String> {
    warning_with(which, margins, sample_period, DELAY_SAMPLES)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::calculated::CalculatedParameters;
    use crate::Parameters;

    fn calculated() -> CalculatedParameters {
        CalculatedParameters::new(&Parameters::default()).unwrap()
    }

    /// A stable loop without a gain crossover has nothing to lag: no bound, whatever
    /// its (empty) phase margin says; an unstable one none at all.
    #[test]
    fn a_loop_without_a_crossover_has_no_bound() {
        let mut margins = calculated().analysis.margins;
        margins.gain_crossovers.clear();
        margins.phase_margin = crate::design::loop_analysis::Margin { value: 0.0, frequency: 0.0 };
        assert_eq!(largest_sample_period_with(&margins, DELAY_SAMPLES), f64::INFINITY);
        assert!(stable_when_sampled(&margins, 60.0));
        margins.stable = false;
        assert_eq!(largest_sample_period_with(&margins, DELAY_SAMPLES), 0.0);
    }

    /// The bound for the paper's gains: PM / (1.5 w_c) of each loop.
    #[test]
    fn the_bound_is_the_phase_margin_over_the_delay_lag_at_crossover() {
        let c = calculated();
        let paper = &c.analysis.margins;
        let expected = paper.phase_margin.value
            / (1.5 * paper.gain_crossovers.iter().copied().fold(0.0, f64::max));
        assert_eq!(largest_sample_period(paper), expected);
        assert!((3.0..4.0).contains(&expected), "{expected}");
        for margins in [
            paper,
            &c.implemented.at_rudder_demand,
            &c.implemented.at_heading,
        ] {
            assert!(stable_when_sampled(margins, 0.1));
            assert!(warning("the loop", margins, 0.1).is_none());
            for long in [30.0, 60.0] {
                assert!(!stable_when_sampled(margins, long), "{long}");
                let text = warning("the loop", margins, long).unwrap();
                assert!(
                    text.contains(&format!("samplePeriod {long} s is too long")),
                    "{text}"
                );
            }
        }
        let implemented: Vec<f64> = [&c.implemented.at_rudder_demand, &c.implemented.at_heading]
            .map(largest_sample_period)
            .into();
        println!("largest sample periods: paper {expected} s, implemented {implemented:?} s");
        let bound = largest_sample_period(paper);
        assert!(stable_when_sampled(paper, bound * 0.99) && !stable_when_sampled(paper, bound));
    }

    /// The wave loop's bound has the filter's extra half sample: PM / (2 w_c).
    #[test]
    fn the_wave_loop_bound_counts_two_samples_of_delay() {
        let c = calculated();
        let wave = &c.wave_loop.margins;
        let bound = largest_sample_period_with(wave, WAVE_FILTER_DELAY_SAMPLES);
        assert_eq!(bound, wave.phase_margin.value / (2.0 * wave.phase_margin.frequency));
        assert!((5.5..7.0).contains(&bound), "{bound}");
        assert!(bound < largest_sample_period(wave));
        assert!(stable_when_sampled_with(wave, bound * 0.99, WAVE_FILTER_DELAY_SAMPLES));
        assert!(!stable_when_sampled_with(wave, bound, WAVE_FILTER_DELAY_SAMPLES));
        let text = warning_with("the wave loop", wave, 10.0, WAVE_FILTER_DELAY_SAMPLES).unwrap();
        assert!(text.contains("(2 samplePeriod = 20 s)"), "{text}");
        assert!(warning_with("the wave loop", wave, 0.1, WAVE_FILTER_DELAY_SAMPLES).is_none());
    }

    #[test]
    fn an_unstable_loop_has_no_sample_period_and_no_warning() {
        let mut margins = calculated().analysis.margins;
        margins.stable = false;
        assert_eq!(largest_sample_period(&margins), 0.0);
        assert!(!stable_when_sampled(&margins, 1e-3));
        assert!(warning("the loop", &margins, 30.0).is_none());
    }
}
