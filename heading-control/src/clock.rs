//! The sample clock of a sampled-data controller stepped by an FMI master.
//!
//! Samples fall at t_k = startTime + k samplePeriod (k = 0, 1, ...; an integer counter,
//! so no time drift accumulates). A step from `time` by `step_size` is due every sample
//! not yet taken with t_k < time + step_size - [`TOLERANCE`] samplePeriod: with
//! step_size = samplePeriod that is exactly one sample, at the start of the step.
//! Trajectories are therefore the same for any communication step sizes that see the
//! same inputs at the sample instants.
//!
//! The tolerance absorbs the drift of a master that accumulates its communication
//! points (t += h, as FMPy-based loops do): with h = 0.1 s that drift passes 1e-9 h
//! after 741 s and reaches 6.7e-7 s in 24 hours; a smaller tolerance would then take
//! two samples in one step and none in the next. Both autopilots run on this clock.

use serde::{Deserialize, Serialize};

/// The most samples one doStep takes: 1e8 samples of 0.1 s are 116 days. A longer step
/// is refused as a bad argument, so one call never takes unbounded work.
pub const MAX_SAMPLES_PER_STEP: u64 = 100_000_000;

/// How early, in sample periods, a communication point may fall and still count as
/// reaching a sample instant (1e-4: 10 us at 0.1 s).
pub const TOLERANCE: f64 = 1e-4;

/// Start time, sample period and the index of the next sample to take.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SampleClock {
    start_time: f64,
    sample_period: f64,
    next_sample: u64,
}

impl SampleClock {
    /// A clock whose first sample (k = 0) is at `start_time`. `Err` unless the start time
    /// is finite and the period finite and > 0.
    pub fn new(start_time: f64, sample_period: f64) -> Result<Self, String> {
        if !start_time.is_finite() {
            return Err(format!("start time must be finite, got {start_time}"));
        }
        if !(sample_period.is_finite() && sample_period > 0.0) {
            return Err(format!(
                "sample period must be > 0 and finite, got {sample_period}"
            ));
        }
        Ok(Self {
            start_time,
            sample_period,
            next_sample: 0,
        })
    }

    pub fn sample_period(&self) -> f64 {
        self.sample_period
    }

    /// Index k of the next sample to take (= the number of samples taken).
    pub fn next_sample(&self) -> u64 {
        self.next_sample
    }

    /// t_k.
    pub fn sample_time(&self, k: u64) -> f64 {
        self.start_time + k as f64 * self.sample_period
    }

    /// The time of the next sample.
    pub fn next_sample_time(&self) -> f64 {
        self.sample_time(self.next_sample)
    }

    /// How many samples fall in [time, time + step_size): counted in closed form (and
    /// corrected for rounding); `Err` for a non-finite or negative step and beyond
    /// [`MAX_SAMPLES_PER_STEP`].
    pub fn samples_due(&self, time: f64, step_size: f64) -> Result<u64, String> {
        if !(time.is_finite() && step_size.is_finite() && step_size >= 0.0) {
            return Err(format!("invalid step from {time} by {step_size}"));
        }
        let end = time + step_size - TOLERANCE * self.sample_period;
        let first = self.next_sample;
        let estimate = self.closed_form_index(end);
        if !estimate.is_finite() || estimate - first as f64 > MAX_SAMPLES_PER_STEP as f64 {
            return Err(format!(
                "more than {MAX_SAMPLES_PER_STEP} samples of {} s in one call: use shorter communication steps",
                self.sample_period
            ));
        }
        let mut next = self.back_to_the_first_due((estimate.max(0.0) as u64).max(first), first, end);
        while self.sample_time(next) < end {
            next += 1;
        }
        Ok(next - first)
    }

    /// The index of the first sample at or after `end`, in closed form: exact but for
    /// the rounding of (end - startTime) / samplePeriod, which `samples_due` corrects.
    fn closed_form_index(&self, end: f64) -> f64 {
        ((end - self.start_time) / self.sample_period).ceil()
    }

    /// `next` moved back, not below `first`, while the sample before it is not due by
    /// `end` (the closed form rounded up too far); the forward walk after it in
    /// `samples_due` corrects any index it leaves too low.
    fn back_to_the_first_due(&self, mut next: u64, first: u64, end: f64) -> u64 {
        while next > first && self.sample_time(next - 1) >= end {
            next -= 1;
        }
        next
    }

    /// Counts one sample as taken.
    pub fn advance(&mut self) {
        self.next_sample += 1;
    }

    /// For a clock read from a serialized FMU state: `Err` with the broken rule unless
    /// `new` could have made it (a finite start, a period > 0) with `sample_period`,
    /// started at the experiment's `start_time` and, at the communication point `time`
    /// when there is one, has taken exactly the samples a step to `time` takes (within
    /// `rounding` [s], what the host's and the clock's sums of step sizes may differ by).
    pub fn check_restored(&self, sample_period: f64, start_time: f64, time: Option<f64>, rounding: f64) -> Result<(), String> {
        Self::new(self.start_time, self.sample_period)?;
        if self.sample_period != sample_period {
            return Err(format!(
                "the sample clock runs at {} s, samplePeriod is {sample_period} s (fixed after initialization)",
                self.sample_period
            ));
        }
        if self.start_time != start_time {
            return Err(format!(
                "the sample clock started at {} s, the experiment at {start_time} s",
                self.start_time
            ));
        }
        let Some(time) = time else { return Ok(()) };
        let due = time - TOLERANCE * self.sample_period;
        let last_taken_before = self.next_sample == 0 || self.sample_time(self.next_sample - 1) < due + rounding;
        if self.next_sample_time() >= due - rounding && last_taken_before {
            Ok(())
        } else {
            Err(format!(
                "the sample clock ({} samples of {} s from {} s) is not at the communication point {time} s",
                self.next_sample, self.sample_period, self.start_time
            ))
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_step_of_one_period_takes_one_sample_at_its_start() {
        let mut clock = SampleClock::new(0.0, 0.1).unwrap();
        let mut t = 0.0;
        // 864,000 steps: 24 hours of a master that accumulates its time.
        for k in 0..864_000u64 {
            assert_eq!(clock.samples_due(t, 0.1).unwrap(), 1, "k = {k}");
            assert_eq!(clock.next_sample(), k);
            clock.advance();
            // Communication points that drift by accumulation, as a master's do.
            t += 0.1;
        }
    }

    #[test]
    fn steps_of_any_size_take_the_same_samples() {
        for &(start, h, step) in &[
            (0.0, 0.1, 0.05),
            (3.0, 0.1, 0.5),
            (-2.0, 0.25, 1.0 / 3.0),
            (0.0, 0.1, 7.0),
        ] {
            let mut clock = SampleClock::new(start, h).unwrap();
            let mut t = start;
            let mut taken = Vec::new();
            while t < start + 20.0 - 1e-9 {
                for _ in 0..clock.samples_due(t, step).unwrap() {
                    taken.push(clock.next_sample_time());
                    clock.advance();
                }
                t += step;
            }
            let due = ((t - start) / h - TOLERANCE).ceil() as u64;
            assert_eq!(taken.len() as u64, due, "{start} {h} {step}");
            for (k, time) in taken.iter().enumerate() {
                assert!((time - (start + k as f64 * h)).abs() < 1e-9);
            }
        }
    }

    #[test]
    fn a_zero_step_takes_nothing_and_bad_steps_are_refused() {
        let clock = SampleClock::new(0.0, 0.1).unwrap();
        assert_eq!(clock.samples_due(0.0, 0.0).unwrap(), 0);
        assert!(clock.samples_due(0.0, -1.0).is_err());
        assert!(clock.samples_due(f64::NAN, 0.1).is_err());
        assert!(clock
            .samples_due(0.0, 1e12)
            .unwrap_err()
            .contains("more than"));
        assert!(SampleClock::new(0.0, 0.0).is_err());
        assert!(SampleClock::new(f64::INFINITY, 0.1).is_err());
    }

    #[test]
    fn a_restored_clock_is_checked_against_its_rules_and_the_communication_point() {
        let mut clock = SampleClock::new(2.0, 0.1).unwrap();
        assert_eq!(clock.check_restored(0.1, 2.0, None, 0.0), Ok(()));
        assert_eq!(clock.check_restored(0.1, 2.0, Some(2.0), 1e-15), Ok(()));
        for _ in 0..5 {
            clock.advance();
        }
        // Five samples taken: the communication point is 2.5 s (to rounding).
        let at = |time: f64| clock.check_restored(0.1, 2.0, Some(time), 2e-15);
        assert_eq!(at(2.5), Ok(()));
        assert_eq!(at(2.5 - 0.5e-4 * 0.1), Ok(()), "within the tolerance: sample 5 not due yet");
        assert!(at(2.4).unwrap_err().contains("not at the communication point 2.4 s"));
        assert!(at(2.6).unwrap_err().contains("not at the communication point 2.6 s"));
        // Sample 4 (2.4 s) is taken by a step to just past 2.4 s plus the tolerance.
        assert!(at(2.4 + 0.5e-4 * 0.1).is_err(), "sample 4 would not have been taken");
        assert_eq!(at(2.4 + 2e-4 * 0.1), Ok(()));
        let error = clock.check_restored(0.2, 2.0, None, 0.0).unwrap_err();
        assert!(error.contains("runs at 0.1 s, samplePeriod is 0.2 s"), "{error}");
        let error = clock.check_restored(0.1, 0.0, None, 0.0).unwrap_err();
        assert!(error.contains("started at 2 s, the experiment at 0 s"), "{error}");
        let broken = SampleClock { sample_period: -0.1, ..clock.clone() };
        assert!(broken.check_restored(-0.1, 2.0, None, 0.0).unwrap_err().contains("sample period must be > 0"));
    }

    /// The samples due by their definition: those not yet taken with
    /// t_k < time + step - TOLERANCE h, counted one by one.
    fn counted(clock: &SampleClock, time: f64, step: f64) -> u64 {
        let end = time + step - TOLERANCE * clock.sample_period();
        (clock.next_sample()..).take_while(|&k| clock.sample_time(k) < end).count() as u64
    }

    #[test]
    fn samples_due_is_the_count_by_definition_at_and_around_every_instant() {
        let mut checked = 0;
        for (start, h) in [(0.0, 0.1), (3.0, 0.1), (-2.0, 0.25), (0.1, 1.0 / 3.0), (1e5, 0.01), (7.7, 0.3)] {
            let mut clock = SampleClock::new(start, h).unwrap();
            assert_eq!(clock.sample_period(), h);
            for taken in [0_u64, 1, 7, 150] {
                while clock.next_sample() < taken {
                    clock.advance();
                }
                let time = clock.next_sample_time();
                for k in 0..40_u64 {
                    // Steps that end on, and one to three doubles either side of, the
                    // point where sample `taken + k` becomes due.
                    let exact = clock.sample_time(taken + k) + TOLERANCE * h - time;
                    let mut below = exact;
                    let mut above = exact;
                    for _ in 0..3 {
                        below = below.next_down();
                        above = above.next_up();
                        for step in [below, exact, above] {
                            if step >= 0.0 {
                                assert_eq!(clock.samples_due(time, step).unwrap(), counted(&clock, time, step), "{start} {h} {taken} {step}");
                                checked += 1;
                            }
                        }
                    }
                }
            }
        }
        assert!(checked > 2000, "{checked}");
    }

    #[test]
    fn the_closed_form_index_is_exact_to_one_sample() {
        for (start, h) in [(0.0, 0.1), (-2.0, 0.25), (1e5, 0.01)] {
            let clock = SampleClock::new(start, h).unwrap();
            for k in [0_u64, 1, 10, 12_345, 10_000_000] {
                for end in [clock.sample_time(k), clock.sample_time(k) + 0.5 * h] {
                    let index = clock.closed_form_index(end);
                    let exact = (0..).find(|&j| clock.sample_time(j) >= end).unwrap_or(0) as f64;
                    assert!((index - exact).abs() <= 1.0, "{start} {h} {k}: {index} vs {exact}");
                }
            }
        }
    }

    #[test]
    fn a_restored_clock_is_checked_within_the_rounding_it_is_given() {
        let mut clock = SampleClock::new(2.0, 0.1).unwrap();
        for _ in 0..5 {
            clock.advance();
        }
        let h = 0.1;
        // The communication point at which sample 4 (2.4 s) is exactly on the edge of
        // being due: time - TOLERANCE h == t_4. A step to it does not take sample 4,
        // so five samples are one too many there, unless rounding allows for it.
        let mut edge = clock.sample_time(4) + TOLERANCE * h;
        while edge - TOLERANCE * h < clock.sample_time(4) {
            edge = edge.next_up();
        }
        while (edge.next_down() - TOLERANCE * h) >= clock.sample_time(4) {
            edge = edge.next_down();
        }
        let due_at_edge = edge - TOLERANCE * h;
        if due_at_edge == clock.sample_time(4) {
            assert!(clock.check_restored(h, 2.0, Some(edge), 0.0).is_err(), "sample 4 is not due at the edge");
        }
        let rounding = 1e-9;
        // Within the rounding either side of the edges: accepted; beyond it: refused.
        assert_eq!(clock.check_restored(h, 2.0, Some(2.4 + TOLERANCE * h + 0.5 * rounding), rounding), Ok(()));
        assert_eq!(clock.check_restored(h, 2.0, Some(2.4 + TOLERANCE * h - 0.5 * rounding), rounding), Ok(()));
        assert!(clock.check_restored(h, 2.0, Some(2.4 + TOLERANCE * h - 2.0 * rounding), rounding).is_err());
        assert_eq!(clock.check_restored(h, 2.0, Some(2.5 + TOLERANCE * h + 0.5 * rounding), rounding), Ok(()));
        assert!(clock.check_restored(h, 2.0, Some(2.5 + TOLERANCE * h + 2.0 * rounding), rounding).is_err());
    }

    #[test]
    fn a_step_of_the_most_samples_is_taken_and_one_more_refused() {
        let max = MAX_SAMPLES_PER_STEP as f64;
        let mut clock = SampleClock::new(0.0, 1.0).unwrap();
        assert_eq!(clock.samples_due(0.0, max).unwrap(), MAX_SAMPLES_PER_STEP);
        assert!(clock.samples_due(0.0, max + 1.0).unwrap_err().contains("more than"));
        // Counted from the next sample, not from the start.
        for _ in 0..5 {
            clock.advance();
        }
        assert_eq!(clock.samples_due(5.0, max).unwrap(), MAX_SAMPLES_PER_STEP);
        assert!(clock.samples_due(5.0, max + 1.0).is_err());
    }
}
