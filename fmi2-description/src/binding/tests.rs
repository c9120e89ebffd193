use super::*;

const XML: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="M" guid="{x}">
  <CoSimulation modelIdentifier="M"/>
  <TypeDefinitions>
    <SimpleType name="TurnMode"><Enumeration><Item name="heading" value="1"/><Item name="rateOfTurn" value="2"/></Enumeration></SimpleType>
    <SimpleType name="Source"><Enumeration><Item name="primary" value="1"/><Item name="none" value="4"/></Enumeration></SimpleType>
  </TypeDefinitions>
  <ModelVariables>
    <ScalarVariable name="heading" valueReference="1" causality="input" variability="continuous" description="measured"><Real unit="rad" start="0.5"/></ScalarVariable>
    <ScalarVariable name="headingValid" valueReference="0" causality="input" variability="discrete"><Boolean start="true"/></ScalarVariable>
    <ScalarVariable name="mode" valueReference="3" causality="input" variability="discrete"><Enumeration declaredType="TurnMode" start="2"/></ScalarVariable>
    <ScalarVariable name="rudderCommand" valueReference="2" causality="output" variability="discrete" initial="calculated"><Real/></ScalarVariable>
    <ScalarVariable name="source" valueReference="4" causality="output" variability="discrete" initial="calculated"><Enumeration declaredType="Source"/></ScalarVariable>
    <ScalarVariable name="gain" valueReference="7" causality="calculatedParameter" variability="fixed" initial="calculated"><Real/></ScalarVariable>
    <ScalarVariable name="limit" valueReference="8" causality="parameter" variability="fixed"><Real start="1"/></ScalarVariable>
  </ModelVariables>
</fmiModelDescription>"#;

fn code() -> String {
    rust_binding(&crate::parse(XML).unwrap(), None)
}

#[test]
fn each_causality_is_a_struct_with_its_variables_typed() {
    let code = code();
    assert!(code.contains("pub struct Inputs {\n    /// `heading` [rad]: measured\n    pub heading: f64,\n"), "{code}");
    assert!(code.contains("    pub heading_valid: bool,\n    /// `mode`: \n    pub mode: TurnMode,\n}"), "{code}");
    assert!(code.contains("pub struct Outputs {\n    /// `rudderCommand`: \n    pub rudder_command: f64,\n    /// `source`: \n    pub source: Source,\n}"), "{code}");
    assert!(code.contains("macro_rules! outputs_from_methods {\n    ($model:expr) => {\n        $crate::binding::Outputs {\n            rudder_command: $model.rudder_command(),\n            source: $model.source(),\n        }"), "{code}");
    assert!(code.contains("pub struct CalculatedParameters {\n    /// `gain`: \n    pub gain: f64,\n}"), "{code}");
    // Defaults: the start values, else zero or the first item.
    assert!(code.contains("            heading: 0.5,\n            heading_valid: true,\n            mode: TurnMode::RateOfTurn,\n"), "{code}");
    assert!(code.contains("            rudder_command: 0.0,\n            source: Source::Primary,\n"), "{code}");
    // The parameter stays the generated Parameters' own.
    assert!(!code.contains("pub limit:"), "{code}");
}

#[test]
fn enumerations_are_enums_valued_as_their_items() {
    let code = code();
    assert!(code.contains("#[repr(i32)]\npub enum TurnMode {\n    /// `heading`\n    Heading = 1,\n    /// `rateOfTurn`\n    RateOfTurn = 2,\n}"), "{code}");
    assert!(code.contains("pub const ITEMS: [Self; 2] = [Self::Primary, Self::None];"), "{code}");
    assert!(code.contains("Self::None => \"none\",\n"), "{code}");
    assert_eq!(code.matches("pub enum ").count(), 2, "each type once");
    assert_eq!(variant_name("ballast_6_3m"), "Ballast6_3m");
    assert_eq!(variant_name("full_12_8m"), "Full12_8m");
    assert_eq!(variant_name("deadReckoning"), "DeadReckoning");
    assert_eq!(variant_name("7m"), "V7m");
}

#[test]
fn the_dispatch_reads_every_causality_and_sets_inputs_and_parameters() {
    let code = code();
    // Access by value reference, per struct; enumerations as their item values.
    assert!(code.contains("pub fn input_real(values: &Inputs, value_reference: u32) -> Option<f64> {\n    match value_reference {\n        vr::HEADING => Some(values.heading),\n        _ => None,"), "{code}");
    assert!(code.contains("        vr::SOURCE => Some(values.source.item()),\n"), "{code}");
    assert!(code.contains("vr::MODE => Some(TurnMode::from_item(value).map(|item| values.mode = item).ok_or_else(|| format!(\"{value} is no item of TurnMode\"))),"), "{code}");
    assert!(code.contains("pub fn calculated_real(values: &CalculatedParameters"), "{code}");
    // An input keeps its own rules: finite, within min and max.
    assert!(code.contains("vr::HEADING => Some(fmi2_export::Bounds { min: None, max: None, rule: fmi2_export::Rule { min_exclusive: false, max_exclusive: false, excluded: None }, unit: Some(\"rad\") }.check(value).map(|()| values.heading = value)),"), "{code}");
    assert!(code.contains("vr::HEADING_VALID => {\n            values.heading_valid = value;\n            Some(Ok(()))"), "{code}");
    // Outputs and calculated parameters have no setters.
    assert_eq!(code.matches("pub fn set_").count(), 3 + 3, "inputs and the dispatch: {code}");
    for kind in ["real", "integer", "boolean"] {
        assert!(code.contains(&format!("pub fn get_{kind}<M: Variables>(model: &M")), "{code}");
        assert!(code.contains(&format!("pub fn set_{kind}<M: Variables>(model: &mut M")), "{code}");
    }
    assert!(code.contains(".or_else(|| calculated_real(&model.fmi_calculated_parameters(), value_reference))"), "{code}");
    assert!(code.contains("let mut parameters = model.fmi_parameters().clone();\n    parameters\n        .set_real(value_reference, value)"), "{code}");
    assert!(code.contains("    model.fmi_set_parameters(parameters)\n}"), "{code}");
}

#[test]
fn shared_inputs_are_the_given_struct_with_the_same_access() {
    let code = rust_binding(&crate::parse(XML).unwrap(), Some("heading_control::signals::Inputs"));
    assert!(code.contains("pub use heading_control::signals::Inputs as Inputs;\n"), "{code}");
    assert!(!code.contains("pub struct Inputs"), "{code}");
    assert!(code.contains("pub fn set_input_real(values: &mut Inputs, value_reference: u32, value: f64)"), "{code}");
}
