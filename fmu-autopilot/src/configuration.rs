//! What initialization works out from the parameters: the gains in use (chosen by
//! autoTune, or the parameters' own), the eq. 29 bound, the section 4 analysis of the
//! paper's loop (eq. 44) those gains close around the nominal ship, and the analysis of
//! the loop as implemented (`implemented_loop`). These are the calculated parameters
//! of the FMU, fixed from initialization on.

use serde::{Deserialize, Serialize};

use crate::auto_tune::{auto_tune, Gains, Request};
use crate::implemented_loop::{ImplementedAnalysis, ImplementedLoop};
use crate::loop_analysis::{max_control_bandwidth, Analysis, LoopModel};
use crate::parameters::Parameters;
use crate::tuning_parameters::TuningParameters;

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Configuration {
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
    /// Whether `gains` came from autoTune.
    pub auto_tuned: bool,
}

impl Configuration {
    /// The configuration of `parameters` and `tuning`, or why there is none (a rule
    /// across parameters, or a constraint autoTune cannot meet).
    pub fn new(parameters: &Parameters, tuning: &TuningParameters) -> Result<Self, String> {
        tuning.validate()?;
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
                tuning,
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
        Ok(Self {
            gains,
            max_control_bandwidth: max_control_bandwidth(
                tuning.ship_gain,
                tuning.turn_rudder_limit,
                tuning.design_heading_change,
            ),
            analysis,
            implemented,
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

/// The parameters autoTune sets, by model-description name.
pub const TUNED_PARAMETERS: [&str; 5] = [
    "observerBandwidth",
    "controlBandwidth",
    "controlGain",
    "servoRateLimit",
    "servoGain",
];
