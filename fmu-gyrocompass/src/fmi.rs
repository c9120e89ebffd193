//! The gyro behind the export layer's [`Model`] trait: its variables through the binding
//! generated from GyroCompass.xml (the `Variables` below hands it the gyro's inputs,
//! outputs and parameters; the generated `Parameters` keeps the XML's rules), and the
//! gyro's lifecycle.

use crate::binding::{CalculatedParameters, Inputs, Outputs, Variables};
use crate::gyro::GyroCompass;
use crate::Parameters;
use fmi2_export::model::{Model, Restored};

impl Variables for GyroCompass {
    fn fmi_inputs(&self) -> &Inputs {
        &self.inputs
    }

    fn fmi_inputs_mut(&mut self) -> &mut Inputs {
        &mut self.inputs
    }

    fn fmi_outputs(&self) -> Outputs {
        self.outputs.clone()
    }

    fn fmi_parameters(&self) -> &Parameters {
        &self.parameters
    }

    fn fmi_set_parameters(&mut self, parameters: Parameters) -> Result<(), String> {
        *self.parameters_mut()? = parameters;
        Ok(())
    }

    fn fmi_calculated_parameters(&self) -> CalculatedParameters {
        CalculatedParameters { update_rate: self.update_rate() }
    }
}

impl Model for GyroCompass {
    const MODEL_DESCRIPTION: &'static str = crate::MODEL_DESCRIPTION;

    fn new() -> Self {
        GyroCompass::new()
    }

    fmi2_export::variables_from!(crate::binding);

    fn initialize(&mut self, start_time: f64) -> Result<(), String> {
        GyroCompass::initialize(self, start_time)
    }

    fn check_restored(&self, restored: Restored) -> Result<(), String> {
        GyroCompass::check_restored(self, restored)
    }

    fn check_step(&self, time: f64, step_size: f64) -> Result<(), String> {
        GyroCompass::check_step(self, time, step_size)
    }

    fn step(&mut self, time: f64, step_size: f64) -> Result<(), String> {
        GyroCompass::step(self, time, step_size)
    }
}

#[cfg(test)]
mod tests;
