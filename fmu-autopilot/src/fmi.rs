//! The FMI face of the autopilot: its variables through the binding generated from
//! `LadrcAutopilot.xml` (the `Variables` below hands it the inputs, the outputs of the
//! law and of the heading control system, the parameters and the calculated ones), and
//! its lifecycle (what both autopilots answer the same way: heading-control's
//! `shell_variables!` and `shell_lifecycle!`). The export layer does the FMI state machine and checks types,
//! causality, variability, finiteness and min/max before calling these.

use fmi2_export::model::Model;

use crate::autopilot::Autopilot;
use crate::binding::{self, HeadingSource, Outputs, Variables};
use crate::design::loop_analysis::Margin;

impl Variables for Autopilot {
    heading_control::shell_variables!(crate::autopilot::Ladrc);

    fn fmi_outputs(&self) -> Outputs {
        let o = self.outputs();
        let system = self.system_outputs();
        Outputs {
            rudder_command: o.rudder_command,
            rudder_demand: o.rudder_demand,
            heading_reference: o.heading_reference,
            heading_reference_rate: o.heading_reference_rate,
            estimated_heading: o.estimated_heading,
            estimated_yaw_rate: o.estimated_yaw_rate,
            estimated_disturbance: o.estimated_disturbance,
            heading_error: o.heading_error,
            rudder_limit_reached: o.rudder_limit_reached,
            off_heading_alarm: o.off_heading_alarm,
            estimated_wave_frequency: o.estimated_wave_frequency,
            estimated_wave_heading: o.estimated_wave_heading,
            estimated_low_frequency_heading: o.estimated_low_frequency_heading,
            rudder_travel: o.rudder_travel,
            rudder_rate_limited: o.rudder_rate_limited,
            heading_sensor_alarm: system.heading_sensor_alarm,
            heading_monitor_alarm: system.heading_monitor_alarm,
            steering_failure_alarm: system.steering_failure_alarm,
            heading_source: HeadingSource::from_item(system.heading_source as i32).expect("the same items"),
        }
    }

    /// All 0 (and false) before initialization; a margin that does not exist is 0, see
    /// the model description. closedLoopBandwidth..largestClosedLoopPoleRealPart are the
    /// paper's eq. 44 loop (`CalculatedParameters::analysis`), implemented* the loop as
    /// implemented (`CalculatedParameters::implemented`), waveFilter* the loop as
    /// implemented with the wave filter (`CalculatedParameters::wave_loop`; all 0 with the
    /// filter off). The loop figures are continuous-time: "stable" only where they hold
    /// at this sample period (see sampling_bound).
    fn fmi_calculated_parameters(&self) -> binding::CalculatedParameters {
        let Some(c) = self.calculated() else { return binding::CalculatedParameters::default() };
        let stable = c.stable_when_sampled(self.parameters().sample_period);
        let (a, w) = (&c.analysis, &c.wave_loop.margins);
        let (iu, iy) = (&c.implemented.at_rudder_demand, &c.implemented.at_heading);
        let value = |m: Option<Margin>| m.map_or(0.0, |m| m.value);
        let frequency = |m: Option<Margin>| m.map_or(0.0, |m| m.frequency);
        binding::CalculatedParameters {
            closed_loop_bandwidth: a.bandwidth,
            gain_margin: value(a.margins.gain_margin),
            phase_crossover_frequency: frequency(a.margins.gain_margin),
            gain_margin_exists: a.margins.gain_margin.is_some(),
            lower_gain_margin: value(a.margins.lower_gain_margin),
            lower_phase_crossover_frequency: frequency(a.margins.lower_gain_margin),
            phase_margin: a.margins.phase_margin.value,
            gain_crossover_frequency: a.margins.phase_margin.frequency,
            closed_loop_stable: stable.paper_loop,
            largest_closed_loop_pole_real_part: a.margins.largest_pole_real_part,
            max_control_bandwidth: c.max_control_bandwidth,
            tuned_observer_bandwidth: c.gains.observer_bandwidth,
            tuned_control_bandwidth: c.gains.control_bandwidth,
            tuned_control_gain: c.gains.control_gain,
            tuned_servo_rate_limit: c.gains.servo_rate_limit,
            tuned_servo_gain: c.gains.servo_gain,
            implemented_phase_margin: iu.phase_margin.value,
            implemented_gain_crossover_frequency: iu.phase_margin.frequency,
            implemented_gain_margin: value(iu.gain_margin),
            implemented_gain_margin_exists: iu.gain_margin.is_some(),
            implemented_lower_gain_margin: value(iu.lower_gain_margin),
            implemented_ship_gain_margin: value(iy.gain_margin),
            implemented_lower_ship_gain_margin: value(iy.lower_gain_margin),
            implemented_closed_loop_stable: stable.implemented_loop,
            implemented_largest_closed_loop_pole_real_part: iu.largest_pole_real_part,
            wave_filter_phase_margin: w.phase_margin.value,
            wave_filter_gain_crossover_frequency: w.phase_margin.frequency,
            wave_filter_gain_margin: value(w.gain_margin),
            wave_filter_lower_gain_margin: value(w.lower_gain_margin),
            wave_filter_closed_loop_stable: stable.wave_loop,
            wave_filter_largest_closed_loop_pole_real_part: w.largest_pole_real_part,
            wave_filter_analysis_frequency: c.wave_loop.wave_frequency,
        }
    }
}

impl Model for Autopilot {
    const MODEL_DESCRIPTION: &'static str = crate::MODEL_DESCRIPTION;

    fn new() -> Self {
        Autopilot::new()
    }

    fmi2_export::variables_from!(crate::binding);

    heading_control::shell_lifecycle!();

    fn initialization_warnings(&self) -> Vec<String> {
        self.calculated().map_or_else(Vec::new, |c| c.sampling_warnings(self.parameters().sample_period))
    }
}

#[cfg(test)]
mod tests;
