//! Rust constants for a build script: one `pub const` value reference per variable,
//! named after the variable (`rudderCommand` -> `RUDDER_COMMAND`), so a renamed or
//! renumbered variable fails to compile instead of drifting.

use crate::{BaseType, Causality, ModelDescription, StartValue, Variability};

/// `rudderCommand` -> `RUDDER_COMMAND`; dots and brackets become underscores.
pub fn constant_name(variable_name: &str) -> String {
    let mut out = String::new();
    let mut previous_lower = false;
    for c in variable_name.chars() {
        if c.is_ascii_uppercase() && previous_lower {
            out.push('_');
        }
        if c.is_ascii_alphanumeric() {
            out.push(c.to_ascii_uppercase());
        } else if !out.ends_with('_') {
            out.push('_');
        }
        previous_lower = c.is_ascii_lowercase() || c.is_ascii_digit();
    }
    out
}

/// The text of a Rust module body: `GUID`, `MODEL_IDENTIFIER` and `pub mod vr`.
pub fn rust_constants(description: &ModelDescription, guid: &str) -> String {
    let mut out = String::new();
    out.push_str("// Generated from the model description by the build script. Do not edit.\n");
    out.push_str(&format!("pub const GUID: &str = {guid:?};\n"));
    out.push_str(&format!(
        "pub const MODEL_IDENTIFIER: &str = {:?};\n",
        description.model_identifier
    ));
    out.push_str("/// Value references, one per variable of the model description.\n");
    out.push_str("pub mod vr {\n");
    for variable in &description.variables {
        out.push_str(&format!(
            "    /// `{}`: {}\n    pub const {}: u32 = {};\n",
            variable.name,
            variable.description.replace('\n', " "),
            constant_name(&variable.name),
            variable.value_reference
        ));
    }
    out.push_str("}\n");
    out
}

/// The field name of a variable: `rudderCommand` -> `rudder_command`.
pub fn field_name(variable_name: &str) -> String {
    constant_name(variable_name).to_ascii_lowercase()
}

fn rust_type(base: BaseType) -> Option<&'static str> {
    match base {
        BaseType::Real => Some("f64"),
        BaseType::Integer | BaseType::Enumeration => Some("i32"),
        BaseType::Boolean => Some("bool"),
        BaseType::String => None,
    }
}

fn literal(start: &StartValue) -> String {
    match start {
        StartValue::Real(x) => format!("{x:?}"),
        StartValue::Integer(i) => format!("{i}"),
        StartValue::Boolean(b) => format!("{b}"),
        StartValue::String(s) => format!("{s:?}"),
    }
}

/// The `Bounds` of a variable as a Rust expression; `path` is how the code names the
/// module of `Bounds` and `Rule` (`""` where they are imported).
pub(crate) fn bounds_literal(v: &crate::Variable, path: &str) -> String {
    let r = v.rule;
    format!(
        "{path}Bounds {{ min: {}, max: {}, rule: {path}Rule {{ min_exclusive: {}, max_exclusive: {}, excluded: {} }}, unit: {} }}",
        option_f64(v.min),
        option_f64(v.max),
        r.min_exclusive,
        r.max_exclusive,
        option_f64(r.excluded),
        v.unit.as_ref().map_or("None".into(), |u| format!("Some({u:?})")),
    )
}

fn option_f64(x: Option<f64>) -> String {
    x.map_or("None".into(), |x| format!("Some({x:?})"))
}

/// The text of a Rust module body: `pub struct Parameters` with one field per
/// parameter (causality "parameter") of the model description, whose `Default` is the
/// start values, and its access by value reference with the rules of the XML (`min`,
/// `max` and the fmi2-export `Rule` annotation). The code uses `fmi2_export::Bounds`
/// and the `vr` module that [`rust_constants`] writes next to it.
pub fn rust_parameters(description: &ModelDescription) -> String {
    let parameters: Vec<_> = description
        .variables
        .iter()
        .filter(|v| v.causality == Causality::Parameter && rust_type(v.base_type).is_some())
        .collect();
    let mut out = String::new();
    out.push_str("// Generated from the model description by the build script. Do not edit.\n");
    out.push_str("use super::vr;\n\n");
    out.push_str("/// The parameters of the model description, in its units; `Default` is its start values.\n");
    out.push_str("#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]\n");
    out.push_str("pub struct Parameters {\n");
    for v in &parameters {
        let unit = v.unit.as_deref().map(|u| format!(" [{u}]")).unwrap_or_default();
        out.push_str(&format!("    /// `{}`{unit}: {}\n", v.name, v.description.replace('\n', " ")));
        out.push_str(&format!("    pub {}: {},\n", field_name(&v.name), rust_type(v.base_type).unwrap()));
    }
    out.push_str("}\n\n");
    out.push_str("impl Default for Parameters {\n    /// The start values of the model description.\n    fn default() -> Self {\n        Self {\n");
    for v in &parameters {
        // (FMI 2.0 gives every parameter a start value; without one, the type's default.)
        let start = v.start.as_ref().map_or_else(|| "Default::default()".into(), literal);
        out.push_str(&format!("            {}: {start},\n", field_name(&v.name)));
    }
    out.push_str("        }\n    }\n}\n\n");
    out.push_str("/// The parameters that may change after initialization (variability \"tunable\").\n");
    let tunable: Vec<String> = parameters
        .iter()
        .filter(|v| v.variability == Variability::Tunable)
        .map(|v| format!("{:?}", v.name))
        .collect();
    out.push_str(&format!("pub const TUNABLE: [&str; {}] = [{}];\n\n", tunable.len(), tunable.join(", ")));
    out.push_str("impl Parameters {\n");
    for (kind, base) in [("real", "f64"), ("integer", "i32"), ("boolean", "bool")] {
        let of_kind: Vec<_> = parameters.iter().filter(|v| rust_type(v.base_type) == Some(base)).collect();
        out.push_str(&format!("    /// The {kind} parameter behind a value reference.\n"));
        out.push_str(&format!("    pub fn get_{kind}(&self, value_reference: u32) -> Option<{base}> {{\n        match value_reference {{\n"));
        for v in &of_kind {
            out.push_str(&format!("            vr::{} => Some(self.{}),\n", constant_name(&v.name), field_name(&v.name)));
        }
        out.push_str("            _ => None,\n        }\n    }\n\n");
        out.push_str(&format!("    /// Sets the {kind} parameter behind a value reference if the value keeps its rules;\n    /// `None` if the value reference is no {kind} parameter.\n"));
        let value_name = if of_kind.is_empty() { "_value" } else { "value" };
        out.push_str(&format!("    pub fn set_{kind}(&mut self, value_reference: u32, {value_name}: {base}) -> Option<Result<(), String>> {{\n        match value_reference {{\n"));
        for v in &of_kind {
            let number = match base { "bool" => None, "f64" => Some("value"), _ => Some("f64::from(value)") };
            let field = field_name(&v.name);
            match number {
                None => out.push_str(&format!("            vr::{} => {{\n                self.{field} = value;\n                Some(Ok(()))\n            }}\n", constant_name(&v.name))),
                Some(number) => out.push_str(&format!(
                    "            vr::{} => Some(bounds::{}.check({number}).map(|()| self.{field} = value)),\n",
                    constant_name(&v.name), constant_name(&v.name)
                )),
            }
        }
        out.push_str("            _ => None,\n        }\n    }\n\n");
    }
    out.push_str("    /// `Err(\"<name>: <rule>\")` for the first parameter that breaks a rule of the XML.\n");
    out.push_str("    pub fn validate(&self) -> Result<(), String> {\n");
    for v in &parameters {
        let field = field_name(&v.name);
        let number = match v.base_type {
            BaseType::Real => format!("self.{field}"),
            BaseType::Integer | BaseType::Enumeration => format!("f64::from(self.{field})"),
            _ => continue,
        };
        out.push_str(&format!(
            "        bounds::{}.check({number}).map_err(|rule| format!(\"{}: {{rule}}\"))?;\n",
            constant_name(&v.name), v.name
        ));
    }
    out.push_str("        Ok(())\n    }\n\n");
    out.push_str("    /// The names of the parameters whose values differ between `self` and `other`.\n");
    out.push_str("    pub fn changed(&self, other: &Self) -> Vec<&'static str> {\n        let mut names = Vec::new();\n");
    for v in &parameters {
        let field = field_name(&v.name);
        let differ = if v.base_type == BaseType::Real {
            format!("self.{field}.to_bits() != other.{field}.to_bits()")
        } else {
            format!("self.{field} != other.{field}")
        };
        out.push_str(&format!("        if {differ} {{\n            names.push({:?});\n        }}\n", v.name));
    }
    out.push_str("        names\n    }\n}\n\n");
    for (kind, types) in [("real", &[BaseType::Real][..]), ("integer", &[BaseType::Integer, BaseType::Enumeration][..])] {
        out.push_str(&format!(
            "/// The rules of the {kind} parameter behind a value reference, from the XML (`min`, `max`, `Rule`).\npub fn {kind}_bounds(value_reference: u32) -> Option<fmi2_export::Bounds<'static>> {{\n    match value_reference {{\n"
        ));
        for v in parameters.iter().filter(|v| types.contains(&v.base_type)) {
            out.push_str(&format!("        vr::{} => Some(bounds::{}),\n", constant_name(&v.name), constant_name(&v.name)));
        }
        out.push_str("        _ => None,\n    }\n}\n\n");
    }
    out.push_str(concat!(
        "/// The rule of the XML for the Real variable `value_reference`: a parameter's `min`,\n",
        "/// `max` and `Rule`; any other value reference (an input) only has to be finite.\n",
        "pub fn check_real(value_reference: u32, value: f64) -> Result<(), String> {\n",
        "    match real_bounds(value_reference) {\n",
        "        Some(bounds) => bounds.check(value),\n",
        "        None if value.is_finite() => Ok(()),\n",
        "        None => Err(format!(\"must be a finite number, got {value}\")),\n",
        "    }\n",
        "}\n\n",
        "/// The rule of the XML for the Integer or Enumeration parameter `value_reference`.\n",
        "pub fn check_integer(value_reference: u32, value: i32) -> Result<(), String> {\n",
        "    integer_bounds(value_reference).map_or(Ok(()), |bounds| bounds.check(f64::from(value)))\n",
        "}\n\n",
    ));
    out.push_str("/// The rules of each numeric parameter, from the XML.\n#[allow(dead_code)]\nmod bounds {\n    use fmi2_export::{Bounds, Rule};\n");
    for v in &parameters {
        if v.base_type == BaseType::Boolean {
            continue;
        }
        out.push_str(&format!("    pub const {}: Bounds<'static> = {};\n", constant_name(&v.name), bounds_literal(v, "")));
    }
    out.push_str("}\n");
    out
}

#[cfg(test)]
mod tests {
    use super::constant_name;

    #[test]
    fn names_become_screaming_snake_case() {
        assert_eq!(constant_name("rudderCommand"), "RUDDER_COMMAND");
        assert_eq!(constant_name("heading"), "HEADING");
        assert_eq!(constant_name("waveHeadingGain"), "WAVE_HEADING_GAIN");
        assert_eq!(constant_name("a.b[1]"), "A_B_1_");
        assert_eq!(constant_name("k2Gain"), "K2_GAIN");
    }

    const PARAMETERS: &str = r#"<fmiModelDescription fmiVersion="2.0" modelName="P" guid="@GUID@">
  <CoSimulation modelIdentifier="P"/>
  <TypeDefinitions><SimpleType name="Mode"><Enumeration><Item name="a" value="1"/><Item name="b" value="2"/></Enumeration></SimpleType></TypeDefinitions>
  <VendorAnnotations><Tool name="fmi2-export"><Rules><Rule variable="gainValue" minExclusive="true"/><Rule variable="direction" excluded="0"/></Rules></Tool></VendorAnnotations>
  <ModelVariables>
    <ScalarVariable name="gainValue" valueReference="0" causality="parameter" variability="tunable" description="the gain"><Real unit="1/s" start="0.25" min="0" max="2"/></ScalarVariable>
    <ScalarVariable name="direction" valueReference="0" causality="parameter" variability="fixed"><Integer start="-1" min="-1" max="1"/></ScalarVariable>
    <ScalarVariable name="mode" valueReference="1" causality="parameter" variability="fixed"><Enumeration declaredType="Mode" start="2"/></ScalarVariable>
    <ScalarVariable name="filterOn" valueReference="0" causality="parameter" variability="fixed"><Boolean start="true"/></ScalarVariable>
    <ScalarVariable name="output" valueReference="1" causality="output" variability="continuous" initial="exact"><Real start="0"/></ScalarVariable>
  </ModelVariables>
</fmiModelDescription>"#;

    #[test]
    fn the_parameter_struct_is_the_parameters_of_the_description() {
        let code = super::rust_parameters(&crate::parse(PARAMETERS).unwrap());
        let has = |line: &str| assert!(code.contains(line), "missing {line:?} in\n{code}");
        // One typed field per parameter, none for the output.
        for line in ["pub gain_value: f64,", "pub direction: i32,", "pub mode: i32,", "pub filter_on: bool,"] {
            has(line);
        }
        assert!(!code.contains("pub output:"), "{code}");
        has("/// `gainValue` [1/s]: the gain");
        // Default = the start values.
        for line in ["gain_value: 0.25,", "direction: -1,", "mode: 2,", "filter_on: true,"] {
            has(line);
        }
        has(r#"pub const TUNABLE: [&str; 1] = ["gainValue"];"#);
        // Access by value reference in each type's namespace, with the XML's rules.
        has("vr::GAIN_VALUE => Some(self.gain_value),");
        has("vr::DIRECTION => Some(self.direction),");
        has("vr::FILTER_ON => Some(self.filter_on),");
        has("vr::GAIN_VALUE => Some(bounds::GAIN_VALUE.check(value).map(|()| self.gain_value = value)),");
        has("vr::DIRECTION => Some(bounds::DIRECTION.check(f64::from(value)).map(|()| self.direction = value)),");
        has("self.filter_on = value;");
        has(r#"bounds::GAIN_VALUE.check(self.gain_value).map_err(|rule| format!("gainValue: {rule}"))?;"#);
        has(r#"bounds::MODE.check(f64::from(self.mode)).map_err(|rule| format!("mode: {rule}"))?;"#);
        has("if self.gain_value.to_bits() != other.gain_value.to_bits() {");
        has("if self.filter_on != other.filter_on {");
        has("pub const GAIN_VALUE: Bounds<'static> = Bounds { min: Some(0.0), max: Some(2.0), rule: Rule { min_exclusive: true, max_exclusive: false, excluded: None }, unit: Some(\"1/s\") };");
        has("pub const DIRECTION: Bounds<'static> = Bounds { min: Some(-1.0), max: Some(1.0), rule: Rule { min_exclusive: false, max_exclusive: false, excluded: Some(0.0) }, unit: None };");
        has("pub const MODE: Bounds<'static> = Bounds { min: Some(1.0), max: Some(2.0),");
        assert!(!code.contains("pub const FILTER_ON: Bounds"), "a Boolean has no bounds");
        // real_bounds and integer_bounds: the Real in one, the Integer and Enumeration in the other.
        let real = &code[code.find("pub fn real_bounds").unwrap()..code.find("pub fn integer_bounds").unwrap()];
        assert!(real.contains("vr::GAIN_VALUE => Some(bounds::GAIN_VALUE)") && !real.contains("DIRECTION"), "{real}");
        let integer = &code[code.find("pub fn integer_bounds").unwrap()..code.find("mod bounds").unwrap()];
        assert!(integer.contains("vr::DIRECTION => Some(bounds::DIRECTION)") && integer.contains("vr::MODE => Some(bounds::MODE)"));
        assert!(!integer.contains("GAIN_VALUE"), "{integer}");
        has("pub fn check_real(value_reference: u32, value: f64) -> Result<(), String> {");
        has("None if value.is_finite() => Ok(()),");
        has("pub fn check_integer(value_reference: u32, value: i32) -> Result<(), String> {");
    }

    #[test]
    fn field_names_are_snake_case() {
        assert_eq!(super::field_name("rudderRateLimit"), "rudder_rate_limit");
        assert_eq!(super::field_name("k2Gain"), "k2_gain");
    }
}
