//! The FMI face of the autopilot: value references of `LadrcAutopilot.xml` mapped to
//! the fields of `Autopilot`. The export layer does the FMI state machine and checks
//! types, causality, variability, finiteness and min/max before calling these.

use fmi2_export::model::{Model, Restored};

use heading_control::contract::Contract;

use crate::autopilot::Autopilot;
use crate::calculated::CalculatedParameters;
use crate::vr;

/// The connection contract's variables in LadrcAutopilot.xml.
const CONTRACT: Contract = heading_control::contract_of!(vr);

/// A calculated Real parameter (all 0 before initialization; a margin that does not
/// exist is 0, see the model description). closedLoopBandwidth..largestClosedLoopPoleRealPart
/// are the paper's eq. 44 loop (`CalculatedParameters::analysis`), implemented* the loop as
/// implemented (`CalculatedParameters::implemented`), waveFilter* the loop as implemented
/// with the wave filter (`CalculatedParameters::wave_loop`; all 0 with the filter off).
fn calculated_real(c: Option<&CalculatedParameters>, value_reference: u32) -> Option<f64> {
    let Some(c) = c else {
        return crate::calculated_parameters::REAL.contains(&value_reference).then_some(0.0);
    };
    let w = &c.wave_loop.margins;
    let a = &c.analysis;
    let (iu, iy) = (&c.implemented.at_rudder_demand, &c.implemented.at_heading);
    let value = |m: Option<crate::design::loop_analysis::Margin>| m.map_or(0.0, |m| m.value);
    let frequency = |m: Option<crate::design::loop_analysis::Margin>| m.map_or(0.0, |m| m.frequency);
    Some(match value_reference {
        vr::CLOSED_LOOP_BANDWIDTH => a.bandwidth,
        vr::GAIN_MARGIN => value(a.margins.gain_margin),
        vr::PHASE_CROSSOVER_FREQUENCY => frequency(a.margins.gain_margin),
        vr::LOWER_GAIN_MARGIN => value(a.margins.lower_gain_margin),
        vr::LOWER_PHASE_CROSSOVER_FREQUENCY => frequency(a.margins.lower_gain_margin),
        vr::PHASE_MARGIN => a.margins.phase_margin.value,
        vr::GAIN_CROSSOVER_FREQUENCY => a.margins.phase_margin.frequency,
        vr::LARGEST_CLOSED_LOOP_POLE_REAL_PART => a.margins.largest_pole_real_part,
        vr::MAX_CONTROL_BANDWIDTH => c.max_control_bandwidth,
        vr::TUNED_OBSERVER_BANDWIDTH => c.gains.observer_bandwidth,
        vr::TUNED_CONTROL_BANDWIDTH => c.gains.control_bandwidth,
        vr::TUNED_CONTROL_GAIN => c.gains.control_gain,
        vr::TUNED_SERVO_RATE_LIMIT => c.gains.servo_rate_limit,
        vr::TUNED_SERVO_GAIN => c.gains.servo_gain,
        vr::IMPLEMENTED_PHASE_MARGIN => iu.phase_margin.value,
        vr::IMPLEMENTED_GAIN_CROSSOVER_FREQUENCY => iu.phase_margin.frequency,
        vr::IMPLEMENTED_GAIN_MARGIN => value(iu.gain_margin),
        vr::IMPLEMENTED_LOWER_GAIN_MARGIN => value(iu.lower_gain_margin),
        vr::IMPLEMENTED_SHIP_GAIN_MARGIN => value(iy.gain_margin),
        vr::IMPLEMENTED_LOWER_SHIP_GAIN_MARGIN => value(iy.lower_gain_margin),
        vr::IMPLEMENTED_LARGEST_CLOSED_LOOP_POLE_REAL_PART => iu.largest_pole_real_part,
        vr::WAVE_FILTER_PHASE_MARGIN => w.phase_margin.value,
        vr::WAVE_FILTER_GAIN_CROSSOVER_FREQUENCY => w.phase_margin.frequency,
        vr::WAVE_FILTER_GAIN_MARGIN => value(w.gain_margin),
        vr::WAVE_FILTER_LOWER_GAIN_MARGIN => value(w.lower_gain_margin),
        vr::WAVE_FILTER_LARGEST_CLOSED_LOOP_POLE_REAL_PART => w.largest_pole_real_part,
        vr::WAVE_FILTER_ANALYSIS_FREQUENCY => c.wave_loop.wave_frequency,
        _ => return None,
    })
}

impl Model for Autopilot {
    const MODEL_DESCRIPTION: &'static str = crate::MODEL_DESCRIPTION;

    fn new() -> Self {
        Autopilot::new()
    }

    fn get_real(&self, value_reference: u32) -> Option<f64> {
        if let Some(input) = CONTRACT.get_real(value_reference, &self.inputs) {
            return Some(input);
        }
        let o = self.outputs();
        Some(match value_reference {
            vr::RUDDER_COMMAND => o.rudder_command,
            vr::RUDDER_DEMAND => o.rudder_demand,
            vr::HEADING_REFERENCE => o.heading_reference,
            vr::HEADING_REFERENCE_RATE => o.heading_reference_rate,
            vr::ESTIMATED_HEADING => o.estimated_heading,
            vr::ESTIMATED_YAW_RATE => o.estimated_yaw_rate,
            vr::ESTIMATED_DISTURBANCE => o.estimated_disturbance,
            vr::HEADING_ERROR => o.heading_error,
            vr::ESTIMATED_WAVE_FREQUENCY => o.estimated_wave_frequency,
            vr::ESTIMATED_WAVE_HEADING => o.estimated_wave_heading,
            vr::ESTIMATED_LOW_FREQUENCY_HEADING => o.estimated_low_frequency_heading,
            vr::RUDDER_TRAVEL => o.rudder_travel,
            other => {
                return self.parameters().get_real(other).or_else(|| calculated_real(self.calculated(), other))
            }
        })
    }

    fn get_integer(&self, value_reference: u32) -> Option<i32> {
        CONTRACT
            .get_integer(value_reference, &self.system_outputs())
            .or_else(|| self.parameters().get_integer(value_reference))
    }

    /// Parameters are set through `set_parameters`, which keeps the rules across
    /// parameters (autoTune's held gains, its rudder limit) for the FMI path as for Rust.
    fn set_integer(&mut self, value_reference: u32, value: i32) -> Result<(), String> {
        let mut p = self.parameters().clone();
        p.set_integer(value_reference, value)
            .unwrap_or_else(|| Err(format!("value reference {value_reference} is not a settable Integer")))?;
        self.set_parameters(p)
    }

    fn get_boolean(&self, value_reference: u32) -> Option<bool> {
        if let Some(value) = CONTRACT.get_boolean(value_reference, &self.inputs, &self.system_outputs()) {
            return Some(value);
        }
        let o = self.outputs();
        // The loop figures are continuous-time: "stable" only where they hold at this
        // sample period (see sampling_bound).
        let stable = self.calculated().map(|c| c.stable_when_sampled(self.parameters().sample_period));
        match value_reference {
            vr::RUDDER_LIMIT_REACHED => Some(o.rudder_limit_reached),
            vr::OFF_HEADING_ALARM => Some(o.off_heading_alarm),
            vr::RUDDER_RATE_LIMITED => Some(o.rudder_rate_limited),
            vr::CLOSED_LOOP_STABLE => Some(stable.is_some_and(|s| s.paper_loop)),
            vr::IMPLEMENTED_CLOSED_LOOP_STABLE => Some(stable.is_some_and(|s| s.implemented_loop)),
            vr::WAVE_FILTER_CLOSED_LOOP_STABLE => Some(stable.is_some_and(|s| s.wave_loop)),
            vr::GAIN_MARGIN_EXISTS => Some(self.calculated().is_some_and(|c| c.analysis.margins.gain_margin.is_some())),
            vr::IMPLEMENTED_GAIN_MARGIN_EXISTS => {
                Some(self.calculated().is_some_and(|c| c.implemented.at_rudder_demand.gain_margin.is_some()))
            }
            other => self.parameters().get_boolean(other),
        }
    }

    fn set_boolean(&mut self, value_reference: u32, value: bool) -> Result<(), String> {
        if CONTRACT.set_boolean(value_reference, &mut self.inputs, value) {
            return Ok(());
        }
        let mut p = self.parameters().clone();
        p.set_boolean(value_reference, value)
            .unwrap_or_else(|| Err(format!("value reference {value_reference} is not a settable Boolean")))?;
        self.set_parameters(p)
    }

    fn set_real(&mut self, value_reference: u32, value: f64) -> Result<(), String> {
        if CONTRACT.set_real(value_reference, &mut self.inputs, value) {
            return Ok(());
        }
        let mut p = self.parameters().clone();
        p.set_real(value_reference, value)
            .unwrap_or_else(|| Err(format!("value reference {value_reference} is not a settable Real")))?;
        self.set_parameters(p)
    }

    fn initialize(&mut self, start_time: f64) -> Result<(), String> {
        Autopilot::initialize(self, start_time)
    }

    fn initialization_warnings(&self) -> Vec<String> {
        self.calculated().map_or_else(Vec::new, |c| c.sampling_warnings(self.parameters().sample_period))
    }

    fn check_restored(&self, restored: Restored) -> Result<(), String> {
        Autopilot::check_restored(self, restored)
    }

    fn check_step(&self, time: f64, step_size: f64) -> Result<(), String> {
        Autopilot::check_step(self, time, step_size)
    }

    fn step(&mut self, time: f64, step_size: f64) -> Result<(), String> {
        Autopilot::step(self, time, step_size)
    }
}

#[cfg(test)]
mod tests;
