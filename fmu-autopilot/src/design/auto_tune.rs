//! autoTune: the parameter configuration rules of section 5, as code.
//!
//! 1. k1 = the wanted rudder rate, k2 = 1/k1 (rule 1; with k1 k2 = 1 the servo law
//!    of eq. 33 is a 1 s lag in its linear range).
//! 2. b0 = K/T of the nominal ship (rule 2).
//! 3. wc from the wanted convergence time: the heading converges like e^{-t/T1} with
//!    T1 = 2/wc (section 3.2), 98 % in 4 T1 = 8/wc, so wc = 8/convergenceTime, kept at
//!    or below (wc)max of eq. 29 for turnRudderLimit and designHeadingChange (rule 3).
//! 4. wo: the largest wo >= wc (rule 3: "raise wo from wc") for which the linear loop of
//!    section 4 (`loop_analysis`) is stable, its closed-loop -3 dB bandwidth stays below
//!    waveBandEdge (rule 5), its gain margin is at least minimumGainMargin both ways
//!    (upper margin >= m, lower margin <= 1/m) and its phase margin at least
//!    minimumPhaseMargin.
//!
//! The wo search: a log grid of 2 % steps from wc to 100 rad/s (the largest wo the
//! model description admits); the largest grid point that meets every constraint is
//! then pushed up by bisection towards the next grid point, which does not. A feasible
//! stretch of wo narrower than one grid step above the largest feasible grid point can
//! be missed; nothing else.

use serde::{Deserialize, Serialize};

use crate::design::loop_analysis::{max_control_bandwidth, Analysis, LoopMargins, LoopModel};
use crate::parameters::Parameters;

/// The largest observer bandwidth searched [rad/s] (the max of observerBandwidth).
pub const MAX_OBSERVER_BANDWIDTH: f64 = 100.0;

/// The gains autoTune chooses.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Gains {
    pub observer_bandwidth: f64,
    pub control_bandwidth: f64,
    pub control_gain: f64,
    pub servo_rate_limit: f64,
    pub servo_gain: f64,
}

/// What autoTune works with: the tuning parameters, the ship gain as the controller
/// sees it (rudderDirection K) and the steering machine time constant.
#[derive(Debug, Clone, Copy)]
pub struct Request<'a> {
    pub parameters: &'a Parameters,
    pub turning_ship_gain: f64,
    pub steering_time_constant: f64,
}

impl Request<'_> {
    fn loop_model(&self, control_bandwidth: f64, observer_bandwidth: f64) -> LoopModel {
        LoopModel {
            ship_gain: self.turning_ship_gain,
            ship_time_constant: self.parameters.ship_time_constant,
            steering_time_constant: self.steering_time_constant,
            control_bandwidth,
            observer_bandwidth,
            control_gain: self.turning_ship_gain / self.parameters.ship_time_constant,
        }
    }

    /// The constraints of rule 4 that `analysis` breaks, in words.
    pub fn failed_constraints(&self, analysis: &Analysis) -> Vec<String> {
        let t = self.parameters;
        let mut failed = Vec::new();
        if !analysis.margins.stable {
            failed.push(instability(&analysis.margins));
        }
        if analysis.bandwidth >= t.wave_band_edge {
            failed.push(format!(
                "closed-loop bandwidth {:.4} rad/s >= waveBandEdge {} rad/s",
                analysis.bandwidth, t.wave_band_edge
            ));
        }
        failed.extend(failed_margins(&analysis.margins, t));
        failed
    }

    /// The analysis at (wc, wo) if it meets every constraint, else what failed.
    fn try_observer_bandwidth(&self, wc: f64, wo: f64) -> Result<Analysis, Vec<String>> {
        let analysis = self.loop_model(wc, wo).analyse().map_err(|e| vec![e])?;
        let failed = self.failed_constraints(&analysis);
        if failed.is_empty() {
            Ok(analysis)
        } else {
            Err(failed)
        }
    }
}

/// An unstable loop in words (`margins.stable` false).
pub fn instability(margins: &LoopMargins) -> String {
    format!("the closed loop is unstable (a pole at real part {:.3e} 1/s)", margins.largest_pole_real_part)
}

/// The margin constraints of rule 4 that `margins` break, in words: the upper gain
/// margin at least minimumGainMargin, the lower at most 1/minimumGainMargin, the phase
/// margin at least minimumPhaseMargin. The paper's loop here, the wave loop's in
/// `calculated`.
pub fn failed_margins(margins: &LoopMargins, t: &Parameters) -> Vec<String> {
    let mut failed = Vec::new();
    if let Some(m) = margins.gain_margin.filter(|m| m.value < t.minimum_gain_margin) {
        failed.push(format!("gain margin {:.3} < minimumGainMargin {}", m.value, t.minimum_gain_margin));
    }
    if let Some(m) = margins.lower_gain_margin.filter(|m| m.value * t.minimum_gain_margin > 1.0) {
        failed.push(format!(
            "lower gain margin {:.3} > 1/minimumGainMargin {:.3}",
            m.value,
            1.0 / t.minimum_gain_margin
        ));
    }
    if margins.phase_margin.value < t.minimum_phase_margin {
        failed.push(format!(
            "phase margin {:.2} deg < minimumPhaseMargin {:.2} deg",
            margins.phase_margin.value.to_degrees(),
            t.minimum_phase_margin.to_degrees()
        ));
    }
    failed
}

/// The control bandwidth of rule 3: 8/convergenceTime, at most (wc)max of eq. 29.
pub fn control_bandwidth(request: &Request) -> f64 {
    let t = request.parameters;
    let wanted = 8.0 / t.convergence_time;
    wanted.min(max_control_bandwidth(
        request.turning_ship_gain,
        t.turn_rudder_limit,
        t.design_heading_change,
    ))
}

/// The gains of section 5 for `request`, or which rule cannot be met.
pub fn auto_tune(request: &Request) -> Result<Gains, String> {
    let t = request.parameters;
    if request.turning_ship_gain.is_nan() || request.turning_ship_gain <= 0.0 {
        return Err(format!(
            "autoTune: shipGain times rudderDirection must be > 0 (b0 = K/T > 0), got {}",
            request.turning_ship_gain
        ));
    }
    let wc = control_bandwidth(request);
    let control_gain = request.turning_ship_gain / t.ship_time_constant;
    let steps = ((MAX_OBSERVER_BANDWIDTH / wc).ln() / 1.02f64.ln())
        .ceil()
        .max(1.0) as usize;
    let grid: Vec<f64> = (0..=steps)
        .map(|k| (wc * 1.02f64.powi(k as i32)).min(MAX_OBSERVER_BANDWIDTH))
        .collect();
    let Some(best) = grid
        .iter()
        .rposition(|&wo| request.try_observer_bandwidth(wc, wo).is_ok())
    else {
        let at_wc = request.try_observer_bandwidth(wc, wc).unwrap_err();
        return Err(format!(
            "autoTune: no observerBandwidth from controlBandwidth {wc:.4} rad/s (wc = 8/convergenceTime, \
             at most (wc)max of eq. 29) up to {MAX_OBSERVER_BANDWIDTH} rad/s meets the constraints; \
             at wo = wc: {}",
            at_wc.join("; ")
        ));
    };
    let mut observer_bandwidth = grid[best];
    if let Some(&infeasible) = grid.get(best + 1) {
        let (mut lo, mut hi) = (observer_bandwidth, infeasible);
        for _ in 0..60 {
            let mid = 0.5 * (lo + hi);
            if request.try_observer_bandwidth(wc, mid).is_ok() {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        observer_bandwidth = lo;
    }
    Ok(Gains {
        observer_bandwidth,
        control_bandwidth: wc,
        control_gain,
        servo_rate_limit: t.wanted_rudder_rate,
        servo_gain: 1.0 / t.wanted_rudder_rate,
    })
}
