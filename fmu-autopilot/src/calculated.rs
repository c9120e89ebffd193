//! What initialization works out from the parameters: the gains in use (chosen by
//! autoTune, or the parameters' own), the eq. 29 bound, the section 4 analysis of the
//! paper's loop (eq. 44) those gains close around the nominal ship, and the analysis of
//! the loop as implemented (`implemented_loop`), and with waveFilter on the loop as
//! implemented with the wave filter in it (`wave_loop`), the one that runs in a
//! seaway. These are the calculated parameters of the FMU, fixed from initialization
//! on.

use serde::{Deserialize, Serialize};

use crate::design::auto_tune::{auto_tune, Gains, Request};
use crate::design::implemented_loop::{ImplementedAnalysis, ImplementedLoop};
use crate::design::sampling_bound::{stable_when_sampled, stable_when_sampled_with, warning, warning_with, WAVE_FILTER_DELAY_SAMPLES};
use crate::design::loop_analysis::{max_control_bandwidth, Analysis, LoopModel};
use crate::parameters::Parameters;
use crate::sampled::start_frequency;
use crate::design::wave_loop::{WaveLoop, WaveLoopAnalysis};

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CalculatedParameters {
    /// The gains in use: autoTune's when it is on, else the parameters' at
    /// initialization.
    pub gains: Gains,
    /// (wc)max of eq. 29 for turnRudderLimit and designHeadingChange [rad/s].
    pub max_control_bandwidth: f64,
    /// The section 4 analysis with `gains` around the nominal ship: the paper's eq. 44
    /// loop (observer fed with u, T_E lag), the one autoTune uses.
    pub analysis: Analysis,
    /// The same gains in the loop as implemented (observer fed with the measured
    /// rudder, servo-law actuator a/(s + a), continuous-time).
    pub implemented: ImplementedAnalysis,
    /// With waveFilter on: the same gains in the loop as implemented with the wave
    /// observer (`wave_loop`), for the steering mode's wo and waveFrequency (or, when
    /// it is estimated online, the estimator's starting value); `not_computed` (all 0,
    /// not stable) with waveFilter off.
    pub wave_loop: WaveLoopAnalysis,
    /// Whether `gains` came from autoTune.
    pub auto_tuned: bool,
}

impl CalculatedParameters {
    /// The calculated parameters of `parameters`, or why there are none (a rule
    /// across parameters, or a constraint autoTune cannot meet).
    pub fn new(parameters: &Parameters) -> Result<Self, String> {
        parameters.validate()?;
        let tuning = parameters;
        // The controller's view of the hull: turning rudder u = rudderDirection delta.
        let turning_ship_gain = parameters.direction() * tuning.ship_gain;
        let gains = if tuning.auto_tune {
            if tuning.turn_rudder_limit > parameters.rudder_limit {
                return Err(format!(
                    "autoTune: turnRudderLimit {:.2} deg must not exceed rudderLimit {:.2} deg",
                    tuning.turn_rudder_limit.to_degrees(),
                    parameters.rudder_limit.to_degrees()
                ));
            }
            auto_tune(&Request {
                parameters,
                turning_ship_gain,
                steering_time_constant: parameters.steering_time_constant,
            })?
        } else {
            Gains {
                observer_bandwidth: parameters.observer_bandwidth,
                control_bandwidth: parameters.control_bandwidth,
                control_gain: parameters.control_gain,
                servo_rate_limit: parameters.servo_rate_limit,
                servo_gain: parameters.servo_gain,
            }
        };
        let model = LoopModel {
            ship_gain: turning_ship_gain,
            ship_time_constant: tuning.ship_time_constant,
            steering_time_constant: parameters.steering_time_constant,
            control_bandwidth: gains.control_bandwidth,
            observer_bandwidth: gains.observer_bandwidth,
            control_gain: gains.control_gain,
        };
        let analysis = model.analyse()?;
        // Informational: extreme parameters whose implemented loop cannot be analysed
        // numerically still initialize (see ImplementedAnalysis::not_computed).
        let implemented = ImplementedLoop {
            model,
            servo_rate_limit: gains.servo_rate_limit,
            servo_gain: gains.servo_gain,
        }
        .analyse()
        .ok()
        .filter(|a| {
            [&a.at_rudder_demand, &a.at_heading].iter().all(|m| {
                m.largest_pole_real_part.is_finite() && m.phase_margin.value.is_finite() && m.phase_margin.frequency.is_finite()
            })
        })
        .unwrap_or_else(ImplementedAnalysis::not_computed);
        let wave_loop = if parameters.wave_filter {
            // Informational as the implemented loop's, but autoTune's gains must give a
            // stable wave loop with its margins (`check_wave_loop`).
            let model = wave_loop_model(parameters, &gains);
            let analysis = model.analyse();
            if tuning.auto_tune {
                check_wave_loop(&model, &analysis, tuning)?;
            }
            analysis.unwrap_or_else(|_| WaveLoopAnalysis::not_computed())
        } else {
            WaveLoopAnalysis::not_computed()
        };
        Ok(Self {
            gains,
            max_control_bandwidth: max_control_bandwidth(
                tuning.ship_gain,
                tuning.turn_rudder_limit,
                tuning.design_heading_change,
            ),
            analysis,
            implemented,
            wave_loop,
            auto_tuned: tuning.auto_tune,
        })
    }

    /// `parameters` with the gains in use, when autoTune chose them.
    pub fn apply(&self, parameters: &Parameters) -> Parameters {
        if !self.auto_tuned {
            return parameters.clone();
        }
        let g = &self.gains;
        Parameters {
            observer_bandwidth: g.observer_bandwidth,
            control_bandwidth: g.control_bandwidth,
            control_gain: g.control_gain,
            servo_rate_limit: g.servo_rate_limit,
            servo_gain: g.servo_gain,
            ..parameters.clone()
        }
    }
}

/// Whether each analysed loop is stable as sampled at a sample period: its
/// continuous-time figures say stable and hold at that period (`sampling_bound`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct SampledStability {
    /// The paper's eq. 44 loop (closedLoopStable).
    pub paper_loop: bool,
    /// The loop as implemented, broken at the rudder demand and at the heading
    /// (implementedClosedLoopStable).
    pub implemented_loop: bool,
    /// The loop with the wave filter, one half sample more delay
    /// (waveFilterClosedLoopStable).
    pub wave_loop: bool,
}

impl CalculatedParameters {
    /// The loops' stability at `sample_period` [s].
    pub fn stable_when_sampled(&self, sample_period: f64) -> SampledStability {
        let h = sample_period;
        let i = &self.implemented;
        SampledStability {
            paper_loop: stable_when_sampled(&self.analysis.margins, h),
            implemented_loop: stable_when_sampled(&i.at_rudder_demand, h) && stable_when_sampled(&i.at_heading, h),
            wave_loop: stable_when_sampled_with(&self.wave_loop.margins, h, WAVE_FILTER_DELAY_SAMPLES),
        }
    }

    /// A warning for each loop whose continuous figures do not hold at `sample_period`.
    pub fn sampling_warnings(&self, sample_period: f64) -> Vec<String> {
        let h = sample_period;
        [
            ("the paper's loop (closedLoopStable)", &self.analysis.margins),
            ("the loop as implemented, broken at the rudder demand (implementedClosedLoopStable)", &self.implemented.at_rudder_demand),
            ("the loop as implemented, broken at the heading (implementedClosedLoopStable)", &self.implemented.at_heading),
        ]
        .into_iter()
        .filter_map(|(which, margins)| warning(which, margins, h))
        .chain(warning_with(
            "the loop with the wave filter (waveFilterClosedLoopStable)",
            &self.wave_loop.margins,
            h,
            WAVE_FILTER_DELAY_SAMPLES,
        ))
        .collect()
    }
}

/// The loop with the wave filter for `gains` around the nominal ship.
pub fn wave_loop_model(parameters: &Parameters, gains: &Gains) -> WaveLoop {
    let tuning = parameters;
    WaveLoop {
        ship_gain: parameters.direction() * tuning.ship_gain,
        ship_time_constant: tuning.ship_time_constant,
        control_bandwidth: gains.control_bandwidth,
        control_gain: gains.control_gain,
        observer_bandwidth: parameters.mode().observer_bandwidth(),
        wave_frequency: start_frequency(parameters),
        servo_rate_limit: gains.servo_rate_limit,
        servo_gain: gains.servo_gain,
    }
}

/// autoTune designs on the paper's loop (it runs in calm water); with waveFilter on its
/// gains must also give a stable wave loop with at least minimumPhaseMargin and
/// minimumGainMargin both ways, else autoTune fails naming the constraint (it does not
/// search for other gains).
fn check_wave_loop(model: &WaveLoop, analysis: &Result<WaveLoopAnalysis, String>, tuning: &Parameters) -> Result<(), String> {
    let a = analysis.as_ref().map_err(|e| format!("autoTune: {e}"))?;
    let m = &a.margins;
    let mut failed = Vec::new();
    if !m.stable {
        failed.push(format!(
            "the closed loop is unstable (a pole at real part {:.3e} 1/s)",
            m.largest_pole_real_part
        ));
    } else {
        if m.phase_margin.value < tuning.minimum_phase_margin {
            failed.push(format!(
                "phase margin {:.2} deg < minimumPhaseMargin {:.2} deg",
                m.phase_margin.value.to_degrees(),
                tuning.minimum_phase_margin.to_degrees()
            ));
        }
        if let Some(g) = m.gain_margin.filter(|g| g.value < tuning.minimum_gain_margin) {
            failed.push(format!("gain margin {:.3} < minimumGainMargin {}", g.value, tuning.minimum_gain_margin));
        }
        if let Some(g) = m.lower_gain_margin.filter(|g| g.value * tuning.minimum_gain_margin > 1.0) {
            failed.push(format!(
                "lower gain margin {:.3} > 1/minimumGainMargin {:.3}",
                g.value,
                1.0 / tuning.minimum_gain_margin
            ));
        }
    }
    if failed.is_empty() {
        Ok(())
    } else {
        Err(format!(
            "autoTune: the gains it designed on the paper's loop do not keep the loop with the wave filter \
             (waveFilter on, wave frequency {} rad/s, wave observer LF bandwidth {} rad/s) within the constraints: {}",
            model.wave_frequency,
            model.observer_bandwidth,
            failed.join("; ")
        ))
    }
}


#[cfg(test)]
mod tests {
    use super::*;
    use crate::parameters::SteeringMode;
    use crate::sampled::wave_frequency::INITIAL_FREQUENCY;

    fn tuned(ship: (f64, f64), convergence_time: f64) -> Parameters {
        Parameters {
            ship_gain: ship.0,
            ship_time_constant: ship.1,
            auto_tune: true,
            convergence_time,
            ..Parameters::default()
        }
    }

    /// Full load, the paper's gains: the wave loop's figures for the steering mode and
    /// waveFrequency (or the estimator's starting value), none with the filter off.
    #[test]
    fn the_wave_loop_is_analysed_for_the_mode_and_frequency_in_use() {
        let c = CalculatedParameters::new(&Parameters::default()).unwrap();
        assert_eq!(c.wave_loop.wave_frequency, INITIAL_FREQUENCY);
        let expected = wave_loop_model(&Parameters::default(), &c.gains).analyse().unwrap();
        assert_eq!(c.wave_loop, expected);
        assert_eq!(expected.wave_frequency, INITIAL_FREQUENCY);
        let precise = Parameters { steering_mode: SteeringMode::Precise as i32, wave_frequency: 0.475, ..Parameters::default() };
        let p = CalculatedParameters::new(&precise).unwrap();
        assert_eq!(p.wave_loop.wave_frequency, 0.475);
        assert_ne!(p.wave_loop.margins.phase_margin, c.wave_loop.margins.phase_margin);
        // rudderDirection -1 with a hull K < 0 is the same loop.
        let mirrored = CalculatedParameters::new(
            &Parameters { rudder_direction: -1, ship_gain: -0.0702, ..Parameters::default() },
        )
        .unwrap();
        assert_eq!(mirrored.wave_loop, c.wave_loop);
        let off = CalculatedParameters::new(&Parameters { wave_filter: false, ..Parameters::default() }).unwrap();
        assert_eq!(off.wave_loop, WaveLoopAnalysis::not_computed());
    }

    /// With autoTune, the parameters in use are the given ones with autoTune's five
    /// gains in place of theirs; without, the given ones.
    #[test]
    fn the_tuned_gains_replace_exactly_the_five_gains() {
        let given = tuned((0.0702, 377.0), 100.0);
        let c = CalculatedParameters::new(&given).unwrap();
        let g = &c.gains;
        let in_use = c.apply(&given);
        assert_eq!(
            [in_use.observer_bandwidth, in_use.control_bandwidth, in_use.control_gain, in_use.servo_rate_limit, in_use.servo_gain],
            [g.observer_bandwidth, g.control_bandwidth, g.control_gain, g.servo_rate_limit, g.servo_gain]
        );
        for (gain, given) in [
            (g.observer_bandwidth, given.observer_bandwidth),
            (g.control_bandwidth, given.control_bandwidth),
            (g.control_gain, given.control_gain),
            (g.servo_rate_limit, given.servo_rate_limit),
            (g.servo_gain, given.servo_gain),
        ] {
            assert_ne!(gain, given, "autoTune chose another value than the default");
        }
        let back = Parameters { observer_bandwidth: given.observer_bandwidth, control_bandwidth: given.control_bandwidth, control_gain: given.control_gain, servo_rate_limit: given.servo_rate_limit, servo_gain: given.servo_gain, ..in_use };
        assert_eq!(back, given);
        let plain = CalculatedParameters::new(&Parameters::default()).unwrap();
        assert_eq!(plain.apply(&Parameters::default()), Parameters::default());
    }

    /// Each loop's sampled stability is its own sampling bound; the loop as implemented
    /// needs both break points within theirs, so between the two bounds it is not
    /// stable although one of them is.
    #[test]
    fn the_loops_are_stable_when_sampled_within_their_own_bounds() {
        use crate::design::sampling_bound::{largest_sample_period, largest_sample_period_with};
        let c = CalculatedParameters::new(&Parameters::default()).unwrap();
        let [demand, heading] = [&c.implemented.at_rudder_demand, &c.implemented.at_heading].map(largest_sample_period);
        let (low, high) = (demand.min(heading), demand.max(heading));
        assert!(low < 0.95 * high, "the break points' bounds {demand} and {heading} s");
        let between = 0.5 * (low + high);
        assert!(!c.stable_when_sampled(between).implemented_loop);
        assert!(c.stable_when_sampled(0.99 * low).implemented_loop);
        assert!(!c.stable_when_sampled(high).implemented_loop);
        let paper = largest_sample_period(&c.analysis.margins);
        let wave = largest_sample_period_with(&c.wave_loop.margins, WAVE_FILTER_DELAY_SAMPLES);
        for h in [0.99 * paper, paper, 0.99 * wave, wave] {
            let stability = c.stable_when_sampled(h);
            assert_eq!(stability.paper_loop, h < paper, "{h}");
            assert_eq!(stability.wave_loop, h < wave, "{h}");
        }
    }

    /// autoTune designs on the paper's loop; its gains keep the wave loop within the
    /// constraints for the nine loading conditions (as nominal ships), in every mode,
    /// at the starting and at a low wave frequency: with the filter on it tunes
    /// whatever it tunes with the filter off, to the same gains.
    #[test]
    fn auto_tune_gains_keep_the_wave_loop_within_the_constraints() {
        const LOADING: [(f64, f64); 9] = [
            (0.1385, 166.191),
            (0.1663, 202.6424),
            (0.412, 525.1182),
            (0.4359, 616.5128),
            (0.2285, 343.1596),
            (0.1567, 248.712),
            (0.1258, 215.5702),
            (0.1033, 185.6271),
            (0.0702, 141.6738),
        ];
        let mut tuned_count = 0;
        for ship in LOADING {
            for convergence_time in [100.0, 200.0, 400.0] {
                let tuning = tuned(ship, convergence_time);
                let off = CalculatedParameters::new(&Parameters { wave_filter: false, ..tuning.clone() });
                for mode in [SteeringMode::Economy, SteeringMode::Normal, SteeringMode::Precise] {
                    for wave_frequency in [0.0, 0.3] {
                        let parameters = Parameters { steering_mode: mode as i32, wave_frequency, ..tuning.clone() };
                        let on = CalculatedParameters::new(&parameters);
                        match (&off, &on) {
                            (Ok(off), Ok(on)) => {
                                assert_eq!(off.gains, on.gains);
                                let m = &on.wave_loop.margins;
                                assert!(m.stable && m.phase_margin.value >= tuning.minimum_phase_margin);
                                tuned_count += 1;
                            }
                            (Err(a), Err(b)) => assert_eq!(a, b),
                            _ => panic!("{ship:?} {convergence_time} {mode:?}: {off:?} vs {on:?}"),
                        }
                    }
                }
            }
        }
        assert!(tuned_count >= 6 * 9, "{tuned_count}");
    }

    /// The wave loop check names the loop and the constraint it breaks.
    #[test]
    fn a_wave_loop_outside_the_constraints_fails_auto_tune_naming_it() {
        let c = CalculatedParameters::new(&Parameters::default()).unwrap();
        let model = wave_loop_model(&Parameters::default(), &c.gains);
        let pm = c.wave_loop.margins.phase_margin.value;
        let strict = Parameters { minimum_phase_margin: pm + 0.01, ..Parameters::default() };
        let error = check_wave_loop(&model, &Ok(c.wave_loop.clone()), &strict).unwrap_err();
        assert!(error.starts_with("autoTune: ") && error.contains("wave filter") && error.contains("minimumPhaseMargin"), "{error}");
        let loose = Parameters { minimum_phase_margin: pm - 0.01, ..Parameters::default() };
        check_wave_loop(&model, &Ok(c.wave_loop.clone()), &loose).unwrap();
        // The ship 4 x the gain b0 expects: unstable.
        let unstable = WaveLoop { ship_gain: 4.0 * model.ship_gain, control_gain: model.ship_gain / model.ship_time_constant, ..model };
        let error = check_wave_loop(&unstable, &unstable.analyse(), &loose).unwrap_err();
        assert!(error.contains("unstable"), "{error}");
        let error = check_wave_loop(&model, &Err("wave loop analysis: x".into()), &loose).unwrap_err();
        assert!(error.starts_with("autoTune: wave loop analysis"), "{error}");
    }
}
