//! Off-heading alarm (IMO A.342(IX) / MSC.64(67) Annex 3; PAPER-NOTES section 7):
//! raised when the heading has deviated from the desired heading by more than a limit
//! continuously for longer than a delay, cleared as soon as it is back within the limit.

use serde::{Deserialize, Serialize};

/// The alarm's memory: since which sample the heading has been off.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct OffHeadingAlarm {
    /// Index of the first sample of the present run of samples beyond the limit.
    off_since: Option<u64>,
}

impl OffHeadingAlarm {
    /// Updates with the deviation (smallest signed angle heading - phi_d) seen at sample
    /// `sample`, and returns whether the alarm is raised. Durations are counted in whole
    /// sample periods, so the alarm comes at the first sample strictly more than `delay`
    /// after the first sample beyond the limit (with a rounding allowance of 1e-9 periods).
    pub fn update(
        &mut self,
        sample: u64,
        sample_period: f64,
        deviation: f64,
        limit: f64,
        delay: f64,
    ) -> bool {
        if deviation.abs() <= limit {
            self.off_since = None;
            return false;
        }
        let since = *self.off_since.get_or_insert(sample);
        let duration = (sample - since) as f64 * sample_period;
        duration > delay + 1e-9 * sample_period
    }

    /// As `update`, but during a commanded turn (`turning`) the alarm is suppressed and
    /// its delay starts afresh: the heading lags the desired one by the turn's own
    /// dynamics for as long as the turn lasts, and is judged as before afterwards.
    pub fn update_outside_turns(
        &mut self,
        sample: u64,
        sample_period: f64,
        deviation: f64,
        limit: f64,
        delay: f64,
        turning: bool,
    ) -> bool {
        if turning {
            self.off_since = None;
            return false;
        }
        self.update(sample, sample_period, deviation, limit, delay)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn raised_after_the_delay_and_cleared_when_back() {
        let mut alarm = OffHeadingAlarm::default();
        let (ts, limit, delay) = (0.1, 0.2, 2.0);
        // On heading for 10 samples, off from sample 10 on.
        for k in 0..10 {
            assert!(!alarm.update(k, ts, 0.1, limit, delay));
        }
        let mut first_alarm = None;
        for k in 10..100 {
            if alarm.update(k, ts, -0.3, limit, delay) && first_alarm.is_none() {
                first_alarm = Some(k);
            }
        }
        // Off at sample 10 (t = 1.0 s); more than 2 s later is sample 31 (t = 3.1 s).
        assert_eq!(first_alarm, Some(31));
        assert!(
            !alarm.update(100, ts, 0.19, limit, delay),
            "cleared when back"
        );
        assert!(
            !alarm.update(101, ts, 0.3, limit, delay),
            "the delay starts again"
        );
    }

    #[test]
    fn a_commanded_turn_suppresses_the_alarm_and_its_delay_starts_after_it() {
        let mut alarm = OffHeadingAlarm::default();
        for k in 0..100 {
            assert!(!alarm.update_outside_turns(k, 0.1, 1.0, 0.2, 2.0, true), "k = {k}");
        }
        // The turn is over: raised 2 s after it, not at once.
        let first = (100..200).find(|&k| alarm.update_outside_turns(k, 0.1, 1.0, 0.2, 2.0, false));
        assert_eq!(first, Some(121));
    }

    #[test]
    fn a_short_excursion_does_not_alarm() {
        let mut alarm = OffHeadingAlarm::default();
        for k in 0..1000 {
            // 15 samples off, 1 sample back, repeatedly: never 20 samples in a row.
            let deviation = if k % 16 == 15 { 0.0 } else { 1.0 };
            assert!(!alarm.update(k, 0.1, deviation, 0.2, 2.0), "k = {k}");
        }
    }

    #[test]
    fn zero_delay_alarms_at_the_second_sample_off() {
        let mut alarm = OffHeadingAlarm::default();
        assert!(!alarm.update(5, 0.1, 1.0, 0.2, 0.0));
        assert!(alarm.update(6, 0.1, 1.0, 0.2, 0.0));
    }

    /// Off heading for `samples` samples in a row (the first at sample 0), then the
    /// alarm as it stands.
    fn alarm_after(samples: u64, sample_period: f64, delay: f64) -> bool {
        let mut alarm = OffHeadingAlarm::default();
        (0..samples).map(|k| alarm.update(k, sample_period, 1.0, 0.2, delay)).last().unwrap_or(false)
    }

    #[test]
    fn the_delay_must_be_exceeded_by_more_than_a_billionth_of_a_sample() {
        // 21 samples off: 20 sample periods of 0.1 s, 2.0 s exactly in floating point.
        assert_eq!(20.0 * 0.1, 2.0);
        assert!(!alarm_after(21, 0.1, 2.0), "2 s off is not more than the 2 s delay");
        assert!(alarm_after(22, 0.1, 2.0));
        // A delay short of 2 s by half a billionth of a sample: not yet exceeded (the
        // tolerance), by five billionths: exceeded.
        assert!(!alarm_after(21, 0.1, 2.0 - 0.5e-9 * 0.1));
        assert!(alarm_after(21, 0.1, 2.0 - 5e-9 * 0.1));
        // Short by exactly the tolerance: 2 s off equals the delay plus the tolerance,
        // which is not more than it.
        let delay = 2.0 - 1e-9 * 0.1;
        assert_eq!(delay + 1e-9 * 0.1, 2.0);
        assert!(!alarm_after(21, 0.1, delay));
        // The tolerance is in sample periods: at 10 s samples, 5e-9 periods is 5e-8 s.
        assert!(alarm_after(3, 10.0, 20.0 - 5e-8));
        assert!(!alarm_after(3, 10.0, 20.0 - 0.5e-8));
    }
}
