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

/// Values of a numeric parameter that break the rules of its model description
/// (`min`, `max`, `Rule`): NaN, just outside each bound (the bound itself where it is
/// exclusive), and the excluded value; for an Integer only those it can hold.
pub fn breaking_values(variable: &fmi2_description::Variable) -> Vec<f64> {
    let bounds = variable.bounds();
    let mut values = Vec::new();
    if variable.base_type == BaseType::Real {
        values.push(f64::NAN);
    }
    let step = |bound: f64| if variable.base_type == BaseType::Real { bound.abs().max(1.0) * 1e-3 } else { 1.0 };
    if let Some(min) = bounds.min {
        values.push(if bounds.rule.min_exclusive { min } else { min - step(min) });
    }
    if let Some(max) = bounds.max {
        values.push(if bounds.rule.max_exclusive { max } else { max + step(max) });
    }
    values.extend(bounds.rule.excluded);
    values.retain(|&x| variable.base_type == BaseType::Real || (x >= f64::from(i32::MIN) && x <= f64::from(i32::MAX)));
    values
}

/// Every numeric parameter's start value keeps its rules, and the model's own setter
/// refuses each value that breaks them (`breaking_values`) with the rule's own words
/// (`Variable::check_number`, which the generated `Parameters` use) and changes nothing
/// of the model: the rules of the XML are the model's rules, on the Rust path as on the
/// FMI path. (Inputs are the layer's to check: their rules are the bounds and
/// finiteness, which it checks before any setter, see [`Model`].)
pub fn check_parameter_rules<M: Model>() {
    let description = description::<M>();
    for variable in description.variables.iter().filter(|v| v.causality == Causality::Parameter) {
        let start = match start_of(&variable.start) {
            Some(Value::Real(x)) => x,
            Some(Value::Integer(i)) => f64::from(i),
            _ => continue,
        };
        variable.check_number(start).unwrap_or_else(|e| panic!("{}: the start value {start} {e}", variable.name));
    }
    let numeric = description
        .variables
        .iter()
        .filter(|v| v.causality == Causality::Parameter && v.access_type() != BaseType::Boolean);
    for variable in numeric {
        let access = variable.access_type();
        for bad in breaking_values(variable) {
            let mut model = with_start_values::<M>();
            let before = serde_json::to_string(&model).expect("serialize the model");
            let value = if access == BaseType::Real { Value::Real(bad) } else { Value::Integer(bad as i32) };
            let rule = variable.check_number(bad).expect_err("a breaking value breaks the rule");
            match set_one(&mut model, variable.value_reference, value) {
                Ok(()) => panic!("{}: the model accepts {value:?}, which breaks its rule", variable.name),
                Err(error) => assert_eq!(error, rule, "{}: refusing {value:?}", variable.name),
            }
            let after = serde_json::to_string(&model).expect("serialize the model");
            assert!(before == after, "{}: refusing {value:?} changed the model from {before} to {after}", variable.name);
        }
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

/// A model driven through its [`Model`] interface as an importer drives it, for the
/// tests that show each parameter matters: settings applied by value reference,
/// initialized at 0, then stepped by `step_size` with inputs set before each step.
/// Every call that should succeed panics with its value reference when it does not.
pub struct Harness<M: Model> {
    pub model: M,
    /// The communication point the next step starts from [s].
    pub time: f64,
    pub step_size: f64,
}

impl<M: Model> Harness<M> {
    /// `M::new()`, the Booleans, Integers and Reals set in that order, initialized at 0.
    pub fn initialized(reals: &[(u32, f64)], integers: &[(u32, i32)], booleans: &[(u32, bool)], step_size: f64) -> Self {
        let mut model = M::new();
        for &(r, v) in booleans {
            model.set_boolean(r, v).unwrap_or_else(|e| panic!("set Boolean {r} = {v}: {e}"));
        }
        for &(r, v) in integers {
            model.set_integer(r, v).unwrap_or_else(|e| panic!("set Integer {r} = {v}: {e}"));
        }
        for &(r, v) in reals {
            model.set_real(r, v).unwrap_or_else(|e| panic!("set Real {r} = {v}: {e}"));
        }
        model.initialize(0.0).unwrap_or_else(|e| panic!("initialize: {e}"));
        Self { model, time: 0.0, step_size }
    }

    /// Sets the Real `inputs`, then one step of `step_size`.
    pub fn step_with(&mut self, inputs: &[(u32, f64)]) {
        for &(r, v) in inputs {
            self.model.set_real(r, v).unwrap_or_else(|e| panic!("set Real {r} = {v}: {e}"));
        }
        self.model
            .step(self.time, self.step_size)
            .unwrap_or_else(|e| panic!("step at {} s by {} s: {e}", self.time, self.step_size));
        self.time += self.step_size;
    }

    /// The Real behind `value_reference`.
    pub fn real(&self, value_reference: u32) -> f64 {
        self.model.get_real(value_reference).unwrap_or_else(|| panic!("no Real {value_reference}"))
    }

    /// The Boolean behind `value_reference`.
    pub fn boolean(&self, value_reference: u32) -> bool {
        self.model.get_boolean(value_reference).unwrap_or_else(|| panic!("no Boolean {value_reference}"))
    }
}

/// All of the above.
pub fn check_model<M: Model>(step_size: f64) {
    check_every_variable_is_answered::<M>();
    check_start_values_read_back::<M>();
    check_parameter_rules::<M>();
    check_steps_and_serializes::<M>(step_size, 100);
}
