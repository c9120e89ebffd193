//! What an FMU crate provides to the export layer: its model, behind one trait.
//!
//! The layer owns everything FMI: the state machine, the variable table read from the
//! model description, type/causality/variability/range checks, start values, logging,
//! FMU state and its serialization. A model only maps value references to its own
//! fields, says which values its physics forbids, and steps.

pub use fmi2_description::BaseType;
use serde::{de::DeserializeOwned, Serialize};

/// Where the FMI state of a deserialized FMU state puts its model.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Restored {
    /// Instantiated or initialization mode: the model is not initialized.
    BeforeInitialization,
    /// Step complete or terminated: initialized at `start_time`, now at communication
    /// point `time`. `drift` is how far `time` is from `start_time` plus the sum of the
    /// step sizes the model was stepped by: the rounding of the master's communication
    /// points, accumulated (see [`crate::time_tolerance`]). A model that counts its own
    /// time compares the time it counted since `start_time` with `(time - start_time) -
    /// drift`; one that samples the master's time, with `time`.
    Initialized { start_time: f64, time: f64, drift: f64 },
    /// The error state, which a failure can reach from any state.
    InError,
}

/// A model that the export layer can expose as an FMI 2.0 Co-Simulation FMU.
///
/// Before any `set_*` reaches the model, the layer has checked that the value
/// reference exists with that type, that the variable may be set in the current state,
/// that a Real is finite and that every value lies within the `min`/`max` of the model
/// description. An `Err(rule)` from a setter is reported to the user as
/// "`<variable>`: `<rule>`" and the instance keeps its previous values (the layer rolls
/// the whole call back).
pub trait Model: Clone + Send + Serialize + DeserializeOwned + 'static {
    /// The model description template (`include_str!` of `model-descriptions/<id>.xml`).
    const MODEL_DESCRIPTION: &'static str;

    /// A fresh model. The layer then applies every start value of the model
    /// description through the setters, so the defaults live in the XML only.
    fn new() -> Self;

    /// The value of a Real variable, `None` if `vr` is not one of the model's.
    fn get_real(&self, vr: u32) -> Option<f64>;
    /// The value of an Integer or Enumeration variable.
    fn get_integer(&self, _vr: u32) -> Option<i32> {
        None
    }
    /// The value of a Boolean variable.
    fn get_boolean(&self, _vr: u32) -> Option<bool> {
        None
    }

    /// Sets a Real parameter or input. `Err` carries the rule that the value breaks.
    fn set_real(&mut self, vr: u32, value: f64) -> Result<(), String>;
    /// Sets an Integer or Enumeration parameter or input.
    fn set_integer(&mut self, _vr: u32, _value: i32) -> Result<(), String> {
        Err("this model has no settable Integer variables".into())
    }
    /// Sets a Boolean parameter or input.
    fn set_boolean(&mut self, _vr: u32, _value: bool) -> Result<(), String> {
        Err("this model has no settable Boolean variables".into())
    }

    /// Called by fmi2ExitInitializationMode: check rules that involve several
    /// parameters, compute calculated parameters and initial outputs, start the states.
    fn initialize(&mut self, start_time: f64) -> Result<(), String>;

    /// Whether the value of the output or calculated parameter `value_reference` (of
    /// type `access`) that the model holds before [`Model::initialize`] already is the
    /// value initialization gives. Asked in initialization mode only while `initialize`
    /// fails (the parameters break a rule across several of them): the layer then reads
    /// such a variable from the model as it is, and refuses the others with the rule.
    /// Parameters and inputs always read back as set. The default: none.
    fn holds_initial_value(&self, _access: BaseType, _value_reference: u32) -> bool {
        false
    }

    /// Warnings about the model as initialized (a figure that does not hold for the
    /// parameters, say), each logged in category logStatusWarning by a successful
    /// fmi2ExitInitializationMode. The default: none.
    fn initialization_warnings(&self) -> Vec<String> {
        Vec::new()
    }

    /// Whether a model read from a serialized FMU state is one that the normal path
    /// can produce: the rules its setters, `initialize` and `step` keep, run again
    /// (the checksum of a serialized state is no secret, so its content may have been
    /// edited and re-sealed). `restored` says where the FMI state of that FMU state
    /// puts the model. The layer has already checked the FMI state, the experiment,
    /// the time, the min/max of every parameter and input and that every Real is
    /// finite. An `Err(rule)` refuses fmi2DeSerializeFMUstate (fmi2Error and a log
    /// line with the rule; the instance is left as it was).
    fn check_restored(&self, restored: Restored) -> Result<(), String>;

    /// Whether the model takes a step of `step_size` from `time` at all, asked before
    /// [`Model::step`]. An `Err` refuses the call as a bad argument (fmi2Error, the
    /// instance keeps its state and stays usable), e.g. a step that would take
    /// unbounded work. The default takes every step.
    fn check_step(&self, _time: f64, _step_size: f64) -> Result<(), String> {
        Ok(())
    }

    /// Advance the model from `time` by `step_size` (> 0) with the inputs as set.
    /// An `Err` is a failure of the computation, not of the caller: the instance goes
    /// to the FMI error state.
    fn step(&mut self, time: f64, step_size: f64) -> Result<(), String>;
}

/// The error of a setter for a value reference that is no parameter or input of the
/// model: `known`, one it answers (an output or calculated parameter), else unknown.
pub fn not_settable(value_reference: u32, known: bool) -> String {
    if known {
        "is an output or calculated parameter and cannot be set".into()
    } else {
        format!("unknown value reference {value_reference}")
    }
}

/// The getters and setters of an `impl Model` from the generated binding of the model
/// description (`fmi2_description::rust_binding`), whose `Variables` the model
/// implements: `fmi2_export::variables_from!(crate::binding);` inside the impl. The
/// model's FMI face is then its lifecycle only.
#[macro_export]
macro_rules! variables_from {
    ($($binding:ident)::+) => {
        fn get_real(&self, value_reference: u32) -> Option<f64> {
            $($binding)::+::get_real(self, value_reference)
        }
        fn get_integer(&self, value_reference: u32) -> Option<i32> {
            $($binding)::+::get_integer(self, value_reference)
        }
        fn get_boolean(&self, value_reference: u32) -> Option<bool> {
            $($binding)::+::get_boolean(self, value_reference)
        }
        fn set_real(&mut self, value_reference: u32, value: f64) -> Result<(), String> {
            $($binding)::+::set_real(self, value_reference, value)
        }
        fn set_integer(&mut self, value_reference: u32, value: i32) -> Result<(), String> {
            $($binding)::+::set_integer(self, value_reference, value)
        }
        fn set_boolean(&mut self, value_reference: u32, value: bool) -> Result<(), String> {
            $($binding)::+::set_boolean(self, value_reference, value)
        }
    };
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde::Deserialize;

    /// A model of Reals only, which takes every default of the trait.
    #[derive(Clone, Serialize, Deserialize)]
    struct RealsOnly;

    impl Model for RealsOnly {
        const MODEL_DESCRIPTION: &'static str = "";
        fn new() -> Self {
            RealsOnly
        }
        fn get_real(&self, _vr: u32) -> Option<f64> {
            Some(1.0)
        }
        fn set_real(&mut self, _vr: u32, _value: f64) -> Result<(), String> {
            Ok(())
        }
        fn initialize(&mut self, _start_time: f64) -> Result<(), String> {
            Ok(())
        }
        fn check_restored(&self, _restored: Restored) -> Result<(), String> {
            Ok(())
        }
        fn step(&mut self, _time: f64, _step_size: f64) -> Result<(), String> {
            Ok(())
        }
    }

    /// The defaults answer for a model without Integers or Booleans: none to read (the
    /// layer then says the model does not provide the variable), none to set (the
    /// rule says so), no initial value held before initialization, no warning, and
    /// every step taken.
    #[test]
    fn the_defaults_are_a_model_without_integers_booleans_or_warnings() {
        let mut model = RealsOnly::new();
        for vr in [0, 1, 7] {
            assert_eq!(model.get_integer(vr), None);
            assert_eq!(model.get_boolean(vr), None);
            assert_eq!(model.set_integer(vr, 1), Err("this model has no settable Integer variables".into()));
            assert_eq!(model.set_boolean(vr, true), Err("this model has no settable Boolean variables".into()));
            for access in [BaseType::Real, BaseType::Integer, BaseType::Boolean] {
                assert!(!model.holds_initial_value(access, vr));
            }
        }
        assert!(model.initialization_warnings().is_empty());
        assert_eq!(model.check_step(0.0, 1e9), Ok(()));
    }

    #[test]
    fn not_settable_says_why() {
        assert_eq!(not_settable(7, true), "is an output or calculated parameter and cannot be set");
        assert_eq!(not_settable(7, false), "unknown value reference 7");
    }
}
