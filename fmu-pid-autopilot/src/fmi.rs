//! The FMI face of the autopilot: its variables through the binding generated from
//! `PidAutopilot.xml` (the `Variables` below hands it the inputs, the outputs of the law
//! and of the heading control system, the parameters and the gains), and its lifecycle.
//! The export layer does the FMI state machine and checks types, causality, variability
//! (fixed parameters stay fixed after initialization), finiteness and min/max first.

use fmi2_export::model::Model;

use crate::autopilot::PidAutopilot;
use crate::binding::{CalculatedParameters, HeadingSource, Inputs, Outputs, Variables};
use crate::parameters::Parameters;

impl Variables for PidAutopilot {
    fn fmi_inputs(&self) -> &Inputs {
        &self.inputs
    }

    fn fmi_inputs_mut(&mut self) -> &mut Inputs {
        &mut self.inputs
    }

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

    fn fmi_parameters(&self) -> &Parameters {
        self.parameters()
    }

    fn fmi_set_parameters(&mut self, parameters: Parameters) -> Result<(), String> {
        *self.parameters_mut() = parameters;
        Ok(())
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

    fn initialize(&mut self, start_time: f64) -> Result<(), String> {
        PidAutopilot::initialize(self, start_time)
    }

    fn check_step(&self, time: f64, step_size: f64) -> Result<(), String> {
        PidAutopilot::check_step(self, time, step_size)
    }

    fn step(&mut self, time: f64, step_size: f64) -> Result<(), String> {
        PidAutopilot::step(self, time, step_size)
    }

    fn check_restored(&self, restored: fmi2_export::Restored) -> Result<(), String> {
        PidAutopilot::check_restored(self, restored)
    }
}

#[cfg(test)]
mod tests;
