//! `fmi2_export::testing`, the checks every FMU crate runs, on the layer's test model:
//! they pass where the model keeps its description and fail where it does not.

mod common;

use common::Counter;
use fmi2_export::testing;

#[test]
fn a_model_that_answers_every_variable_and_steps_passes() {
    testing::check_every_variable_is_answered::<Counter>();
    testing::check_steps_and_serializes::<Counter>(0.1, 10);
    let model = testing::with_start_values::<Counter>();
    assert_eq!((model.u, model.gain, model.offset, model.mode), (1.0, 2.0, 0.5, 2));
}

/// The test model's `new()` leaves every field 0 (the layer applies the start values),
/// so its own defaults are not the XML's: the first one checked is the input u.
#[test]
#[should_panic(expected = "u: the model's own default Some(Real(0.0)) differs from the start value Real(1.0)")]
fn a_model_whose_defaults_are_not_the_start_values_fails() {
    testing::check_start_values_read_back::<Counter>();
}

/// A model of an Integer parameter (1..9), a Boolean parameter and a Real output, with
/// one fault chosen by `FAULT`: 0 none, 1 a wrong Integer default, 2 a wrong Boolean
/// default, 3 an Integer it does not answer, 4 an Integer it answers but does not
/// declare, 5 a NaN output after a step, 6 an Integer outside its bounds accepted, 7
/// one refused but kept, 8 an Integer start and 9 a Real start outside the rules, 10 an
/// output it lets be set, 11 an output it claims to hold before initialization although
/// initialization changes it, 12 a refusal in other words than its rule's. It steps only
/// from the time it has reached, so a checker that gets the time wrong fails too.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
struct Faulty<const FAULT: u8> {
    count: i32,
    enabled: bool,
    level: f64,
    time: f64,
    rate: f64,
}

/// The test model's description with these start values of `count` and `rate`.
macro_rules! faulty_description {
    ($count:literal, $rate:literal) => {
        concat!(
            r#"<fmiModelDescription fmiVersion="2.0" modelName="Faulty" guid="@GUID@">
  <CoSimulation modelIdentifier="Faulty"/>
  <LogCategories><Category name="logStatusError"/><Category name="logStatusWarning"/><Category name="logCalls"/></LogCategories>
  <ModelVariables>
    <ScalarVariable name="count" valueReference="0" causality="parameter" variability="fixed"><Integer start=""#,
            $count,
            r#"" min="1" max="9"/></ScalarVariable>
    <ScalarVariable name="enabled" valueReference="0" causality="parameter" variability="fixed"><Boolean start="true"/></ScalarVariable>
    <ScalarVariable name="level" valueReference="0" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <ScalarVariable name="rate" valueReference="1" causality="parameter" variability="fixed"><Real start=""#,
            $rate,
            r#"" min="0"/></ScalarVariable>
  </ModelVariables>
  <ModelStructure><Outputs><Unknown index="3"/></Outputs></ModelStructure>
</fmiModelDescription>"#
        )
    };
}

impl<const FAULT: u8> Faulty<FAULT> {
    /// The rule of the model description for `name`, as a generated `Parameters` keeps it.
    fn rule(name: &str, value: f64) -> Result<(), String> {
        let description = testing::description::<Self>();
        description.variables.iter().find(|v| v.name == name).expect("a variable of the test model").check_number(value)
    }
}

impl<const FAULT: u8> fmi2_export::Model for Faulty<FAULT> {
    const MODEL_DESCRIPTION: &'static str = match FAULT {
        8 => faulty_description!("12", "0.5"),
        9 => faulty_description!("3", "-0.5"),
        _ => faulty_description!("3", "0.5"),
    };
    fn new() -> Self {
        Faulty { count: if FAULT == 1 { 0 } else { 3 }, enabled: FAULT != 2, level: 0.0, time: 0.0, rate: 0.5 }
    }
    fn get_real(&self, vr: u32) -> Option<f64> {
        match vr {
            0 => Some(self.level),
            1 => Some(self.rate),
            _ => None,
        }
    }
    fn get_integer(&self, vr: u32) -> Option<i32> {
        match (vr, FAULT) {
            (0, 3) => None,
            (0, _) | (1, 4) => Some(self.count),
            _ => None,
        }
    }
    fn get_boolean(&self, vr: u32) -> Option<bool> {
        (vr == 0).then_some(self.enabled)
    }
    fn set_real(&mut self, vr: u32, value: f64) -> Result<(), String> {
        match vr {
            1 => Self::rule("rate", value).map(|()| self.rate = value),
            0 if FAULT == 10 => Ok(()),
            _ => Err(format!("no settable Real {vr}")),
        }
    }
    fn set_integer(&mut self, _vr: u32, value: i32) -> Result<(), String> {
        let rule = Self::rule("count", f64::from(value));
        if FAULT == 7 || rule.is_ok() || FAULT == 6 {
            self.count = value;
        }
        match (rule, FAULT) {
            (Ok(()), _) | (Err(_), 6) => Ok(()),
            (Err(_), 12) => Err("not that".to_string()),
            (Err(rule), _) => Err(rule),
        }
    }
    fn set_boolean(&mut self, _vr: u32, value: bool) -> Result<(), String> {
        self.enabled = value;
        Ok(())
    }
    fn initialize(&mut self, start_time: f64) -> Result<(), String> {
        self.time = start_time;
        if FAULT == 11 {
            self.level = 1.0;
        }
        Ok(())
    }
    fn holds_initial_value(&self, _access: fmi2_description::BaseType, _value_reference: u32) -> bool {
        FAULT == 11
    }
    fn check_restored(&self, _restored: fmi2_export::Restored) -> Result<(), String> {
        Ok(())
    }
    fn step(&mut self, time: f64, step_size: f64) -> Result<(), String> {
        if (time - self.time).abs() > 1e-9 {
            return Err(format!("asked to step from {time}, at {}", self.time));
        }
        self.time += step_size;
        self.level = if FAULT == 5 { f64::NAN } else { self.level + f64::from(self.count) * step_size };
        Ok(())
    }
}

#[test]
fn a_model_without_faults_passes_every_check() {
    testing::check_model::<Faulty<0>>(0.1);
}

#[test]
#[should_panic(expected = "count: the model's own default Some(Integer(0)) differs from the start value Integer(3)")]
fn a_wrong_integer_default_fails() {
    testing::check_model::<Faulty<1>>(0.1);
}

#[test]
#[should_panic(expected = "enabled: the model's own default Some(Boolean(false)) differs from the start value Boolean(true)")]
fn a_wrong_boolean_default_fails() {
    testing::check_start_values_read_back::<Faulty<2>>();
}

#[test]
#[should_panic(expected = "count: the model does not answer value reference 0 (Integer)")]
fn an_unanswered_variable_fails() {
    testing::check_model::<Faulty<3>>(0.1);
}

#[test]
#[should_panic(expected = "the model answers Integer value reference 1, which its model description does not declare")]
fn an_undeclared_answer_fails() {
    testing::check_every_variable_is_answered::<Faulty<4>>();
}

#[test]
#[should_panic(expected = "level is NaN after 100 steps")]
fn a_non_finite_output_fails() {
    testing::check_model::<Faulty<5>>(0.1);
}

#[test]
#[should_panic(expected = "count: the model accepts Integer(0), which breaks its rule")]
fn a_value_outside_the_bounds_accepted_fails() {
    testing::check_model::<Faulty<6>>(0.1);
}

#[test]
#[should_panic(expected = r#"count: refusing Integer(0) changed the model from {"count":3,"#)]
fn a_refused_value_that_is_kept_fails() {
    testing::check_parameter_rules::<Faulty<7>>();
}

/// A refusal must name the broken rule in the model description's words, which the
/// generated `Parameters` give.
#[test]
#[should_panic(expected = "count: refusing Integer(0)\n  left: \"not that\"\n right: \"must be >= 1 (min of the model description), got 0\"")]
fn a_refusal_in_other_words_than_the_rule_fails() {
    testing::check_parameter_rules::<Faulty<12>>();
}

#[test]
fn the_harness_sets_initializes_and_steps_from_the_time_reached() {
    let mut run = testing::Harness::<Faulty<0>>::initialized(&[(1, 0.25)], &[(0, 7)], &[(0, false)], 0.1);
    assert!(!run.boolean(0));
    run.model.enabled = true;
    assert!(run.boolean(0));
    assert_eq!(run.real(1), 0.25);
    run.step_with(&[]);
    run.step_with(&[]);
    assert_eq!((run.model.count, run.time), (7, 0.2));
    assert!((run.real(0) - 2.0 * 7.0 * 0.1).abs() < 1e-15, "{}", run.real(0));
}

#[test]
#[should_panic(expected = "set Integer 0 = 0: must be >= 1 (min of the model description), got 0")]
fn the_harness_names_a_setting_the_model_refuses() {
    testing::Harness::<Faulty<0>>::initialized(&[], &[(0, 0)], &[], 0.1);
}

/// The values `check_parameter_rules` tries, for each kind of rule.
#[test]
fn the_breaking_values_break_each_rule_and_only_those() {
    let description = fmi2_description::parse(
        r#"<fmiModelDescription fmiVersion="2.0" modelName="Rules" guid="x">
  <CoSimulation modelIdentifier="Rules"/>
  <VendorAnnotations><Tool name="fmi2-export"><Rules>
    <Rule variable="open" minExclusive="true" maxExclusive="true"/>
    <Rule variable="direction" excluded="0"/>
  </Rules></Tool></VendorAnnotations>
  <ModelVariables>
    <ScalarVariable name="closed" valueReference="0" causality="parameter" variability="fixed"><Real start="1" min="0.5" max="2000"/></ScalarVariable>
    <ScalarVariable name="open" valueReference="1" causality="parameter" variability="fixed"><Real start="1" min="0" max="3"/></ScalarVariable>
    <ScalarVariable name="free" valueReference="2" causality="parameter" variability="fixed"><Real start="1"/></ScalarVariable>
    <ScalarVariable name="direction" valueReference="0" causality="parameter" variability="fixed"><Integer start="1" min="-1" max="1"/></ScalarVariable>
    <ScalarVariable name="count" valueReference="1" causality="parameter" variability="fixed"><Integer start="1" min="-2147483648"/></ScalarVariable>
  </ModelVariables>
  <ModelStructure/>
</fmiModelDescription>"#,
    )
    .unwrap();
    let values = |name: &str| {
        let v = description.variables.iter().find(|v| v.name == name).unwrap();
        let values = testing::breaking_values(v);
        for &x in &values {
            assert!(v.check_number(x).is_err(), "{name}: {x} keeps the rules");
        }
        values
    };
    let closed = values("closed");
    assert!(closed[0].is_nan());
    // Just outside each inclusive bound, by a thousandth of the bound (at least 1e-3).
    assert_eq!(closed[1..], [0.5 - 1e-3, 2000.0 + 2.0]);
    assert_eq!(values("open")[1..], [0.0, 3.0]);
    assert_eq!(values("free").len(), 1);
    // An Integer: one past each bound, the excluded value, no NaN.
    assert_eq!(values("direction"), [-2.0, 2.0, 0.0]);
    // A bound at the end of the Integer range has no value past it.
    assert!(values("count").is_empty());
}

#[test]
#[should_panic(expected = "count: the start value 12 must be <= 9")]
fn an_integer_start_outside_the_rules_fails() {
    testing::check_parameter_rules::<Faulty<8>>();
}

#[test]
#[should_panic(expected = "rate: the start value -0.5 must be >= 0")]
fn a_real_start_outside_the_rules_fails() {
    testing::check_parameter_rules::<Faulty<9>>();
}

#[test]
fn a_model_without_faults_passes_the_start_settable_and_initial_value_checks() {
    testing::check_start_values_apply_unchanged::<Faulty<0>>();
    testing::check_settable_variables::<Faulty<0>>();
    testing::check_initial_values_before_initialization([Faulty::<0>::new_model()], 0.0);
}

#[test]
#[should_panic(expected = "count: start Integer(3), the model has Some(Integer(0))")]
fn a_default_that_is_not_the_start_fails_the_apply_check() {
    testing::check_start_values_apply_unchanged::<Faulty<1>>();
}

#[test]
#[should_panic(expected = "level: Ok(())")]
fn a_settable_output_fails() {
    testing::check_settable_variables::<Faulty<10>>();
}

#[test]
#[should_panic(expected = "level: Some(Real(0.0)) before initialization, Some(Real(1.0)) after")]
fn a_claimed_initial_value_that_initialization_changes_fails() {
    testing::check_initial_values_before_initialization([Faulty::<11>::new_model()], 0.0);
}

impl<const FAULT: u8> Faulty<FAULT> {
    fn new_model() -> Self {
        <Self as fmi2_export::Model>::new()
    }
}
