//! The checks every FMU crate runs on its [`Model`] against its own model description,
//! written once: an FMU crate's test calls them instead of copying them. Each function
//! panics with the variable's name on the first thing that is wrong.
//!
//! ```ignore
//! #[test]
//! fn the_model_keeps_its_model_description() {
//!     fmi2_export::testing::check_model::<MyShip>(0.1);
//! }
//! ```

use fmi2_description::{BaseType, Causality, ModelDescription, StartValue};

use crate::model::Model;
use crate::values::{apply_start_values, get_one, set_one, Value};

/// The model description of `M`, parsed.
pub fn description<M: Model>() -> ModelDescription {
    crate::description_of::<M>().unwrap_or_else(|e| panic!("the model description of the model: {e}"))
}

/// `M::new()` with every start value of its model description applied through the
/// setters, as the layer instantiates it.
pub fn with_start_values<M: Model>() -> M {
    let mut model = M::new();
    apply_start_values(&mut model, &description::<M>()).unwrap_or_else(|e| panic!("{e}"));
    model
}

fn start_of(start: &Option<StartValue>) -> Option<Value> {
    match start {
        Some(StartValue::Real(x)) => Some(Value::Real(*x)),
        Some(StartValue::Integer(i)) => Some(Value::Integer(*i)),
        Some(StartValue::Boolean(b)) => Some(Value::Boolean(*b)),
        _ => None,
    }
}

fn same(a: Value, b: Value) -> bool {
    match (a, b) {
        (Value::Real(x), Value::Real(y)) => x.to_bits() == y.to_bits(),
        (a, b) => a == b,
    }
}

/// Every variable of the model description is answered by the getter of its type,
/// and the first value reference past the largest of each type is not.
pub fn check_every_variable_is_answered<M: Model>() {
    let description = description::<M>();
    let model = with_start_values::<M>();
    for access in [BaseType::Real, BaseType::Integer, BaseType::Boolean] {
        let mut largest = None;
        for variable in description.variables.iter().filter(|v| v.access_type() == access) {
            assert!(
                get_one(&model, variable.value_reference, access).is_some(),
                "{}: the model does not answer value reference {} ({access:?})",
                variable.name,
                variable.value_reference
            );
            largest = largest.max(Some(variable.value_reference));
        }
        let past = largest.map_or(0, |r| r + 1);
        assert!(
            get_one(&model, past, access).is_none(),
            "the model answers {access:?} value reference {past}, which its model description does not declare"
        );
    }
}

/// Every parameter and input reads back its start value, bit for bit, before
/// initialization: the model's own defaults cannot differ from the XML.
pub fn check_start_values_read_back<M: Model>() {
    let model = with_start_values::<M>();
    let fresh = M::new();
    for variable in &description::<M>().variables {
        if !matches!(variable.causality, Causality::Parameter | Causality::Input) {
            continue;
        }
        let Some(start) = start_of(&variable.start) else { continue };
        let access = variable.access_type();
        let read = get_one(&model, variable.value_reference, access);
        assert!(read.is_some_and(|v| same(v, start)), "{}: start {start:?}, reads back {read:?}", variable.name);
        let default = get_one(&fresh, variable.value_reference, access);
        assert!(
            default.is_some_and(|v| same(v, start)),
            "{}: the model's own default {default:?} differs from the start value {start:?} of the XML",
            variable.name
        );
    }
}

/// Initialized at the start values and stepped `steps` times by `step_size`, every Real
/// the model reports stays finite, and a serialized copy (the FMU state's encoding)
/// reads back every variable bit for bit.
pub fn check_steps_and_serializes<M: Model>(step_size: f64, steps: usize) {
    let description = description::<M>();
    let mut model = with_start_values::<M>();
    model.initialize(0.0).unwrap_or_else(|e| panic!("initialize at the start values: {e}"));
    let mut time = 0.0;
    for _ in 0..steps {
        model.check_step(time, step_size).unwrap_or_else(|e| panic!("check_step({time}, {step_size}): {e}"));
        model.step(time, step_size).unwrap_or_else(|e| panic!("step({time}, {step_size}): {e}"));
        time += step_size;
    }
    for variable in &description.variables {
        if let Some(Value::Real(x)) = get_one(&model, variable.value_reference, variable.access_type()) {
            assert!(x.is_finite(), "{} is {x} after {steps} steps", variable.name);
        }
    }
    let json = serde_json::to_string(&model).expect("serialize the model");
    let copy: M = serde_json::from_str(&json).expect("deserialize the model");
    for variable in &description.variables {
        let access = variable.access_type();
        let (a, b) = (get_one(&model, variable.value_reference, access), get_one(&copy, variable.value_reference, access));
        assert!(
            matches!((a, b), (Some(a), Some(b)) if same(a, b)),
            "{}: {a:?} before serialization, {b:?} after",
            variable.name
        );
    }
}

/// `M::new()` already holds every start value of the model description, bit for bit,
/// and applying them through the setters, as the layer does, succeeds and changes
/// nothing.
pub fn check_start_values_apply_unchanged<M: Model + PartialEq + std::fmt::Debug>() {
    let fresh = M::new();
    let mut applied = fresh.clone();
    for variable in &description::<M>().variables {
        let Some(start) = start_of(&variable.start) else { continue };
        let read = get_one(&fresh, variable.value_reference, variable.access_type());
        assert!(read.is_some_and(|v| same(v, start)), "{}: start {start:?}, the model has {read:?}", variable.name);
        set_one(&mut applied, variable.value_reference, start).unwrap_or_else(|e| panic!("{}: {e}", variable.name));
    }
    assert_eq!(applied, fresh);
}

/// Exactly the parameters and inputs of the model description can be set (each to the
/// value it reads, on a fresh model).
pub fn check_settable_variables<M: Model>() {
    for variable in &description::<M>().variables {
        let mut model = M::new();
        let settable = matches!(variable.causality, Causality::Parameter | Causality::Input);
        let value = get_one(&model, variable.value_reference, variable.access_type())
            .unwrap_or_else(|| panic!("{}: not answered", variable.name));
        let result = set_one(&mut model, variable.value_reference, value);
        assert_eq!(result.is_ok(), settable, "{}: {result:?}", variable.name);
    }
}

/// What [`Model::holds_initial_value`] claims of each of `models` (not initialized):
/// every variable it claims for already reads what initialization at `start_time`
/// gives it.
pub fn check_initial_values_before_initialization<M: Model>(models: impl IntoIterator<Item = M>, start_time: f64) {
    let description = description::<M>();
    for before in models {
        let mut after = before.clone();
        after.initialize(start_time).unwrap_or_else(|e| panic!("initialize: {e}"));
        for variable in &description.variables {
            let (reference, access) = (variable.value_reference, variable.access_type());
            if !before.holds_initial_value(access, reference) {
                continue;
            }
            let (a, b) = (get_one(&before, reference, access), get_one(&after, reference, access));
            assert!(
                matches!((a, b), (Some(a), Some(b)) if same(a, b)),
                "{}: {a:?} before initialization, {b:?} after",
                variable.name
            );
        }
    }
}

/// All of the above.
pub fn check_model<M: Model>(step_size: f64) {
    check_every_variable_is_answered::<M>();
    check_start_values_read_back::<M>();
    check_steps_and_serializes::<M>(step_size, 100);
}
