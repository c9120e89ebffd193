//! The generated binding of a model to its FMI variables: typed `Inputs`, `Outputs` and
//! `CalculatedParameters` structs (one field per variable of that causality, named
//! after it), a Rust enum per Enumeration type, the [`Variables`-trait] a model
//! implements to hand them over, and the get/set dispatch by value reference over the
//! four structs and the generated `Parameters`. A model's `impl Model` then takes its
//! getters and setters from `fmi2_export::variables_from!(crate::binding)` and writes
//! only its lifecycle.
//!
//! [`Variables`-trait]: rust_binding

use crate::codegen::{bounds_literal, constant_name, field_name};
use crate::{BaseType, Causality, ModelDescription, StartValue, Variable};

/// The Rust type of a variable's field: an Enumeration is its declared type's enum.
fn field_type(v: &Variable) -> Option<String> {
    match v.base_type {
        BaseType::Real => Some("f64".into()),
        BaseType::Integer => Some("i32".into()),
        BaseType::Enumeration => v.declared_type.as_deref().map(type_name),
        BaseType::Boolean => Some("bool".into()),
        BaseType::String => None,
    }
}

/// `GyroFault` -> `GyroFault`, `loadingCondition` -> `LoadingCondition`.
pub fn type_name(name: &str) -> String {
    variant_name(name)
}

/// An enumeration item's variant: `rateOfTurn` -> `RateOfTurn`, `ballast_6_3m` ->
/// `Ballast6_3m` (an underscore kept only between two digits).
pub fn variant_name(item: &str) -> String {
    let mut out = String::new();
    for chunk in item.split(|c: char| !c.is_ascii_alphanumeric()).filter(|c| !c.is_empty()) {
        if out.ends_with(|c: char| c.is_ascii_digit()) && chunk.starts_with(|c: char| c.is_ascii_digit()) {
            out.push('_');
        }
        let mut chars = chunk.chars();
        if let Some(first) = chars.next() {
            out.push(first.to_ascii_uppercase());
            out.extend(chars);
        }
    }
    if out.starts_with(|c: char| c.is_ascii_digit()) {
        out.insert(0, 'V');
    }
    out
}

/// The field's default: the start value, else zero, false or the enum's first item.
fn default_value(v: &Variable) -> String {
    match (v.base_type, &v.start) {
        (BaseType::Real, Some(StartValue::Real(x))) => format!("{x:?}"),
        (BaseType::Real, _) => "0.0".into(),
        (BaseType::Integer, Some(StartValue::Integer(i))) => i.to_string(),
        (BaseType::Integer, _) => "0".into(),
        (BaseType::Boolean, Some(StartValue::Boolean(b))) => b.to_string(),
        (BaseType::Boolean, _) => "false".into(),
        (BaseType::Enumeration, start) => {
            let value = match start {
                Some(StartValue::Integer(i)) => Some(*i),
                _ => v.enumeration_items.first().map(|(_, value)| *value),
            };
            let item = v.enumeration_items.iter().find(|(_, i)| Some(*i) == value).or(v.enumeration_items.first());
            let enumeration = field_type(v).unwrap_or_default();
            item.map_or_else(|| "Default::default()".into(), |(name, _)| format!("{enumeration}::{}", variant_name(name)))
        }
        (BaseType::String, _) => "Default::default()".into(),
    }
}

/// The Rust enums of the description's Enumeration types, each once.
fn enums(description: &ModelDescription) -> String {
    let mut seen: Vec<&str> = Vec::new();
    let mut out = String::new();
    for v in description.variables.iter().filter(|v| v.base_type == BaseType::Enumeration) {
        let Some(declared) = v.declared_type.as_deref() else { continue };
        if seen.contains(&declared) {
            continue;
        }
        seen.push(declared);
        let name = type_name(declared);
        let items = &v.enumeration_items;
        out.push_str(&format!("/// The items of the Enumeration type `{declared}`, valued as in the model description.\n"));
        out.push_str("#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, serde::Serialize, serde::Deserialize)]\n");
        out.push_str(&format!("#[allow(non_camel_case_types)]\n#[repr(i32)]\npub enum {name} {{\n"));
        for (item, value) in items {
            out.push_str(&format!("    /// `{item}`\n    {} = {value},\n", variant_name(item)));
        }
        out.push_str("}\n\n");
        out.push_str(&format!("impl {name} {{\n"));
        out.push_str(&format!(
            "    /// Every item, in the order of the model description.\n    pub const ITEMS: [Self; {}] = [{}];\n\n",
            items.len(),
            items.iter().map(|(item, _)| format!("Self::{}", variant_name(item))).collect::<Vec<_>>().join(", ")
        ));
        out.push_str("    /// The item of an FMI value; `None` for a value that is no item.\n");
        out.push_str("    pub fn from_item(value: i32) -> Option<Self> {\n        Self::ITEMS.into_iter().find(|item| item.item() == value)\n    }\n\n");
        out.push_str("    /// The FMI value of the item.\n    pub fn item(self) -> i32 {\n        self as i32\n    }\n\n");
        out.push_str(&format!(
            "    /// The item's name in the model description.\n    pub fn name(self) -> &'static str {{\n        match self {{\n{}        }}\n    }}\n}}\n\n",
            items.iter().map(|(item, _)| format!("            Self::{} => {item:?},\n", variant_name(item))).collect::<String>()
        ));
    }
    out
}

/// A struct of the variables of one causality and its `Default`, or `provided`, the
/// path of a struct with these fields written elsewhere (one that FMUs share); then the
/// typed access by value reference, `<prefix>_<kind>(&struct, vr)`, and with `settable`
/// the setters `set_<prefix>_<kind>(&mut struct, vr, value)`.
fn variable_struct(name: &str, doc: &str, variables: &[&Variable], settable: bool, provided: Option<&str>, prefix: &str) -> String {
    let mut out = String::new();
    match provided {
        Some(path) => out.push_str(&format!("/// {doc} (a struct shared with other FMUs)\npub use {path} as {name};\n\n")),
        None => {
            out.push_str(&format!("/// {doc}\n#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]\npub struct {name} {{\n"));
            for v in variables {
                let unit = v.unit.as_deref().map(|u| format!(" [{u}]")).unwrap_or_default();
                out.push_str(&format!("    /// `{}`{unit}: {}\n", v.name, v.description.replace('\n', " ")));
                out.push_str(&format!("    pub {}: {},\n", field_name(&v.name), field_type(v).unwrap()));
            }
            out.push_str("}\n\n");
            out.push_str(&format!("impl Default for {name} {{\n    fn default() -> Self {{\n        Self {{\n"));
            for v in variables {
                out.push_str(&format!("            {}: {},\n", field_name(&v.name), default_value(v)));
            }
            out.push_str("        }\n    }\n}\n\n");
        }
    }
    for (kind, rust, bases) in [
        ("real", "f64", &[BaseType::Real][..]),
        ("integer", "i32", &[BaseType::Integer, BaseType::Enumeration][..]),
        ("boolean", "bool", &[BaseType::Boolean][..]),
    ] {
        let of_kind: Vec<&&Variable> = variables.iter().filter(|v| bases.contains(&v.base_type)).collect();
        let (variable, values) = if of_kind.is_empty() { ("_values", "_value") } else { ("values", "value") };
        out.push_str(&format!("/// The {kind} variable of `{name}` behind a value reference, `None` if it is none of these.\n"));
        out.push_str(&format!("pub fn {prefix}_{kind}({variable}: &{name}, value_reference: u32) -> Option<{rust}> {{\n    match value_reference {{\n"));
        for v in &of_kind {
            let read = if v.base_type == BaseType::Enumeration { ".item()" } else { "" };
            out.push_str(&format!("        vr::{} => Some(values.{}{read}),\n", constant_name(&v.name), field_name(&v.name)));
        }
        out.push_str("        _ => None,\n    }\n}\n\n");
        if !settable {
            continue;
        }
        out.push_str(&format!(
            "/// Sets the {kind} variable of `{name}` behind a value reference: `None` if it is none of\n/// these, `Some(Err)` for a value that is no item of its Enumeration.\n"
        ));
        out.push_str(&format!(
            "pub fn set_{prefix}_{kind}({variable}: &mut {name}, value_reference: u32, {values}: {rust}) -> Option<Result<(), String>> {{\n    match value_reference {{\n"
        ));
        for v in &of_kind {
            let field = field_name(&v.name);
            if v.base_type == BaseType::Enumeration {
                let enumeration = field_type(v).unwrap();
                out.push_str(&format!(
                    "        vr::{} => Some({enumeration}::from_item(value).map(|item| values.{field} = item).ok_or_else(|| format!(\"{{value}} is no item of {}\"))),\n",
                    constant_name(&v.name),
                    v.declared_type.as_deref().unwrap_or_default()
                ));
            } else if v.base_type == BaseType::Boolean {
                out.push_str(&format!("        vr::{} => {{\n            values.{field} = value;\n            Some(Ok(()))\n        }}\n", constant_name(&v.name)));
            } else {
                // The input's own rules (finite, min and max), as for a parameter.
                let number = if v.base_type == BaseType::Real { "value" } else { "f64::from(value)" };
                out.push_str(&format!(
                    "        vr::{} => Some({}.check({number}).map(|()| values.{field} = value)),\n",
                    constant_name(&v.name),
                    bounds_literal(v, "fmi2_export::")
                ));
            }
        }
        out.push_str("        _ => None,\n    }\n}\n\n");
    }
    out
}

/// The text of the `binding` module body (see the module documentation). It uses the
/// `vr` and `parameters` modules written beside it. `shared_inputs`: the path of a
/// struct with the inputs' fields that the model keeps instead of a generated one.
pub fn rust_binding(description: &ModelDescription, shared_inputs: Option<&str>) -> String {
    let of = |causality: Causality| -> Vec<&Variable> {
        description.variables.iter().filter(|v| v.causality == causality && field_type(v).is_some()).collect()
    };
    let mut out = String::new();
    out.push_str("// Generated from the model description by the build script. Do not edit.\n");
    out.push_str("use super::vr;\nuse super::parameters::Parameters;\n\n");
    out.push_str(&enums(description));
    out.push_str(&variable_struct(
        "Inputs",
        "The inputs of the model description; `Default` is their start values.",
        &of(Causality::Input),
        true,
        shared_inputs,
        "input",
    ));
    out.push_str(&variable_struct("Outputs", "The outputs of the model description.", &of(Causality::Output), false, None, "output"));
    out.push_str("/// The `Outputs` of a model with a method per output named after it (`model.heading()`).\n");
    out.push_str("#[allow(unused_macros)]\nmacro_rules! outputs_from_methods {\n    ($model:expr) => {\n        $crate::binding::Outputs {\n");
    for v in of(Causality::Output) {
        out.push_str(&format!("            {0}: $model.{0}(),\n", field_name(&v.name)));
    }
    out.push_str("        }\n    };\n}\n#[allow(unused_imports)]\npub(crate) use outputs_from_methods;\n\n");
    out.push_str(&variable_struct(
        "CalculatedParameters",
        "The calculated parameters of the model description.",
        &of(Causality::CalculatedParameter),
        false,
        None,
        "calculated",
    ));
    out.push_str(concat!(
        "/// What a model hands the generated dispatch: its inputs, outputs, parameters and\n",
        "/// calculated parameters as the structs of its model description.\n",
        "pub trait Variables {\n",
        "    fn fmi_inputs(&self) -> &Inputs;\n",
        "    fn fmi_inputs_mut(&mut self) -> &mut Inputs;\n",
        "    /// The outputs now (before initialization: what the model holds).\n",
        "    fn fmi_outputs(&self) -> Outputs;\n",
        "    fn fmi_parameters(&self) -> &Parameters;\n",
        "    /// Takes `parameters`, the model's own with one value set (which keeps the rules\n",
        "    /// of the model description), or refuses them with the rule they break, keeping\n",
        "    /// its own: the place for rules across parameters.\n",
        "    fn fmi_set_parameters(&mut self, parameters: Parameters) -> Result<(), String>;\n",
        "    /// The calculated parameters now; the default: all zero.\n",
        "    fn fmi_calculated_parameters(&self) -> CalculatedParameters {\n",
        "        CalculatedParameters::default()\n",
        "    }\n",
        "}\n\n",
    ));
    for (kind, rust) in [("real", "f64"), ("integer", "i32"), ("boolean", "bool")] {
        out.push_str(&format!(
            concat!(
                "/// The {kind} variable behind a value reference, of whichever causality.\n",
                "pub fn get_{kind}<M: Variables>(model: &M, value_reference: u32) -> Option<{rust}> {{\n",
                "    input_{kind}(model.fmi_inputs(), value_reference)\n",
                "        .or_else(|| model.fmi_parameters().get_{kind}(value_reference))\n",
                "        .or_else(|| output_{kind}(&model.fmi_outputs(), value_reference))\n",
                "        .or_else(|| calculated_{kind}(&model.fmi_calculated_parameters(), value_reference))\n",
                "}}\n\n",
                "/// Sets the {kind} input or parameter behind a value reference; a parameter keeps\n",
                "/// the rules of the model description. `Err(rule)` leaves the model as it was.\n",
                "pub fn set_{kind}<M: Variables>(model: &mut M, value_reference: u32, value: {rust}) -> Result<(), String> {{\n",
                "    if let Some(set) = set_input_{kind}(model.fmi_inputs_mut(), value_reference, value) {{\n",
                "        return set;\n",
                "    }}\n",
                "    let known = get_{kind}(model, value_reference).is_some();\n",
                "    let mut parameters = model.fmi_parameters().clone();\n",
                "    parameters\n",
                "        .set_{kind}(value_reference, value)\n",
                "        .unwrap_or_else(|| Err(fmi2_export::model::not_settable(value_reference, known)))?;\n",
                "    model.fmi_set_parameters(parameters)\n",
                "}}\n\n",
            ),
            kind = kind,
            rust = rust
        ));
    }
    out
}

#[cfg(test)]
mod tests;
