//! The FMI face that every hull in a [`HullShell`](crate::shell::HullShell) has, written
//! once as two macros for the hull crate's newtype over the shell (the export layer's
//! `Model` and the crate's generated `binding::Variables` are implemented in the hull
//! crate, which owns the newtype):
//!
//! * [`shell_variables!`](crate::shell_variables): inside `impl binding::Variables`,
//!   the input, the outputs (by the methods named after them), the parameters and
//!   their setter; the calculated parameters stay the hull's own;
//! * [`shell_lifecycle!`](crate::shell_lifecycle): inside `impl Model`, initialize,
//!   step, check_step and check_restored of the shell. The shell keeps its own clock in
//!   whole cells, so the master's `time` is not used; before initialization it already
//!   holds its initial state and calculated parameters (`set_parameters` restarts the
//!   state), so every value reads then.

/// The export layer's types the macros name, so that a hull crate needs no path to them.
#[doc(hidden)]
pub use fmi2_export::model::{BaseType, Restored};

/// See the module documentation; `$binding` is the hull crate's binding module and
/// `$hull` its [`HullModel`](crate::shell::HullModel).
#[macro_export]
macro_rules! shell_variables {
    ($hull:ty, $($binding:ident)::+) => {
        fn fmi_inputs(&self) -> &$($binding)::+::Inputs {
            &self.0.inputs
        }

        fn fmi_inputs_mut(&mut self) -> &mut $($binding)::+::Inputs {
            &mut self.0.inputs
        }

        fn fmi_outputs(&self) -> $($binding)::+::Outputs {
            $($binding)::+::outputs_from_methods!(self)
        }

        fn fmi_parameters(&self) -> &<$hull as $crate::shell::HullModel>::Parameters {
            &self.0.parameters
        }

        fn fmi_set_parameters(
            &mut self,
            parameters: <$hull as $crate::shell::HullModel>::Parameters,
        ) -> Result<(), String> {
            self.0.set_parameters(parameters)
        }
    };
}

/// See the module documentation.
#[macro_export]
macro_rules! shell_lifecycle {
    () => {
        fn initialize(&mut self, start_time: f64) -> Result<(), String> {
            self.0.initialize(start_time)
        }

        fn holds_initial_value(&self, _access: $crate::fmi::BaseType, _value_reference: u32) -> bool {
            true
        }

        fn check_restored(&self, restored: $crate::fmi::Restored) -> Result<(), String> {
            self.0.check_restored(restored)
        }

        fn check_step(&self, _time: f64, step_size: f64) -> Result<(), String> {
            self.0.check_step(step_size)
        }

        fn step(&mut self, _time: f64, step_size: f64) -> Result<(), String> {
            self.0.step(step_size)
        }
    };
}
