//! What initialization works out from the parameters: the gains in use (chosen by
//! autoTune, or the parameters' own), the eq. 29 bound, the section 4 analysis of the
//! paper's loop (eq. 44) those gains close around the nominal ship, and the analysis of
//! the loop as implemented (`implemented_loop`), and with waveFilter on the loop as
//! implemented with the wave filter in it (`wave_loop`), the one that runs in a
//! seaway. These are the calculated parameters of the FMU, fixed from initialization
//! on.

use serde::{Deserialize, Serialize};

use crate::design::auto_tune::{auto_tune, failed_margins, instability, Gains, Request};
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
        failed.push(instability(m));
    } else {
        failed.extend(failed_margins(m, tuning));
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
mod tests;
