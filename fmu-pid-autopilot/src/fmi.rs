//! The FMI face of the autopilot: its variables through the binding generated from
//! `PidAutopilot.xml` (the `Variables` below hands it the inputs, the outputs of the law
//! and of the heading control system, the parameters and the gains), and its lifecycle
//! (what both autopilots answer the same way: heading-control's `shell_variables!` and
//! `shell_lifecycle!`).
//! The export layer does the FMI state machine and checks types, causality, variability
//! (fixed parameters stay fixed after initialization), finiteness and min/max first.

use fmi2_export::model::Model;

use crate::autopilot::PidAutopilot;
use crate::binding::{CalculatedParameters, HeadingSource, Outputs, Variables};

impl Variables for PidAutopilot {
    heading_control::shell_variables!(crate::autopilot::Pid);

    fn fmi_outputs(&self) -> Outputs {
        let o = self.outputs();
        let system = self.system_outputs();
        Outputs {
            rudder_command: o.rudder_command,
            rudder_demand: o.rudder_demand,
            heading_reference: o.heading_reference,
            heading_reference_rate: o.heading_reference_rate,
            filtered_heading: o.filtered_heading,
            filtered_yaw_rate: o.filtered_yaw_rate,
            heading_error: o.heading_error,
            integral_rudder: o.integral_rudder,
            feed_forward_rudder: o.feed_forward_rudder,
            rudder_limit_reached: o.rudder_limit_reached,
            off_heading_alarm: o.off_heading_alarm,
            heading_sensor_alarm: system.heading_sensor_alarm,
            heading_monitor_alarm: system.heading_monitor_alarm,
            steering_failure_alarm: system.steering_failure_alarm,
            heading_source: HeadingSource::from_item(system.heading_source as i32).expect("the same items"),
        }
    }

    /// The gains: computed in initialization mode from the parameters as they are (a
    /// preview), fixed from fmi2ExitInitializationMode on.
    fn fmi_calculated_parameters(&self) -> CalculatedParameters {
        let gains = self.gains();
        CalculatedParameters {
            proportional_gain: gains.proportional,
            derivative_gain: gains.derivative,
            integral_gain: gains.integral,
        }
    }
}

impl Model for PidAutopilot {
    const MODEL_DESCRIPTION: &'static str = crate::MODEL_DESCRIPTION;

    fn new() -> Self {
        PidAutopilot::new()
    }

    fmi2_export::variables_from!(crate::binding);

    heading_control::shell_lifecycle!();
}

#[cfg(test)]
mod tests;
