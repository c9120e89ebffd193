//! The FMI 3.0 `modelDescription.xml` of an FMU, written from its FMI 2.0 template:
//! the same variables with the same names, types, units, bounds and start values, FMI
//! 3.0 typed elements, value references from [`crate::vr`], the independent variable
//! `time`, and the model structure by value reference.

use crate::template::{self, attribute, Attributes, Template, Unknown};
use crate::vr::{self, Table};
use crate::xml::{empty, end, start};
use fmi2_description::{BaseType, ModelDescription, Variable};

/// Capabilities of the FMI 3.0 Co-Simulation interface that the FMI 2.0 description
/// has no word for, and which the FMI 3.0 export layer does not have.
const NOT_PROVIDED: [&str; 7] = [
    "providesAdjointDerivatives",
    "providesPerElementDependencies",
    "providesIntermediateUpdate",
    "mightReturnEarlyFromDoStep",
    "canReturnEarlyAfterIntermediateUpdate",
    "hasEventMode",
    "providesEvaluateDiscreteStates",
];

/// FMI 2.0 CoSimulation attributes and their FMI 3.0 names; the others
/// (canInterpolateInputs, canRunAsynchronuously, canNotUseMemoryManagementFunctions)
/// have no FMI 3.0 counterpart.
const CO_SIMULATION: [(&str, &str); 6] = [
    ("needsExecutionTool", "needsExecutionTool"),
    ("canBeInstantiatedOnlyOncePerProcess", "canBeInstantiatedOnlyOncePerProcess"),
    ("canGetAndSetFMUstate", "canGetAndSetFMUState"),
    ("canSerializeFMUstate", "canSerializeFMUState"),
    ("providesDirectionalDerivative", "providesDirectionalDerivatives"),
    ("canHandleVariableCommunicationStepSize", "canHandleVariableCommunicationStepSize"),
];

/// The FMI 3.0 model description of the FMI 2.0 template `template_text`, itself a
/// template: `@GUID@` (the instantiation token), `@GENERATION_TOOL@` and
/// `@GENERATION_DATE@` stay where the FMI 2.0 template has them.
pub fn model_description(template_text: &str) -> Result<String, String> {
    let description = fmi2_description::parse(template_text).map_err(|e| e.to_string())?;
    let template = template::read(template_text)?;
    if template.type_elements.len() != description.variables.len() {
        return Err("every ScalarVariable needs exactly one type element".into());
    }
    Table::of(&description)?;
    let id = &description.model_identifier;
    let mut out = String::from("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    out.push_str(&format!(
        "<!-- {id}: the FMI 3.0 interface, written by fmi3-description from the FMI 2.0 template\n     \
         expanded from model-descriptions/{id}.xml, the one declaration. Value references: FMI 2.0 Real vr -> vr,\n     \
         Integer and Enumeration vr -> {} + vr, Boolean vr -> {} + vr, time -> {}. -->\n",
        vr::INTEGER_BASE,
        vr::BOOLEAN_BASE,
        vr::TIME
    ));
    out.push_str(&header(&template.header));
    out.push_str(&co_simulation(&template, id));
    out.push_str(&units(&template));
    out.push_str(&types(&template));
    out.push_str(&log_categories(&template));
    if let Some(experiment) = &template.default_experiment {
        out.push_str("\n");
        out.push_str(&empty(2, "DefaultExperiment", pairs(experiment)));
    }
    out.push_str("\n  <ModelVariables>\n");
    let time_unit = template.units.iter().any(|u| attribute(&u.attributes, "name") == Some("s"));
    let mut time = vec![("name", vr::TIME_NAME), ("causality", "independent"), ("variability", "continuous")];
    let time_reference = vr::TIME.to_string();
    time.insert(1, ("valueReference", &time_reference));
    time.push(("description", "Simulation time"));
    if time_unit {
        time.push(("unit", "s"));
    }
    out.push_str(&empty(4, "Float64", time));
    for (variable, type_element) in description.variables.iter().zip(&template.type_elements) {
        out.push_str(&variable_element(variable, type_element)?);
    }
    out.push_str("  </ModelVariables>\n\n");
    out.push_str(&model_structure(&template, &description)?);
    out.push_str("</fmiModelDescription>\n");
    Ok(out)
}

fn pairs(attributes: &Attributes) -> impl Iterator<Item = (&str, &str)> {
    attributes.iter().map(|(k, v)| (k.as_str(), v.as_str()))
}

fn header(attributes: &Attributes) -> String {
    let mut list: Vec<(&str, &str)> = vec![("fmiVersion", "3.0")];
    for (key, value) in pairs(attributes) {
        match key {
            "fmiVersion" | "numberOfEventIndicators" => {}
            "guid" => list.push(("instantiationToken", value)),
            _ => list.push((key, value)),
        }
    }
    start(0, "fmiModelDescription", list).replace(" fmiVersion", "\n  fmiVersion").replace("\" ", "\"\n  ")
}

fn co_simulation(template: &Template, model_identifier: &str) -> String {
    let mut list: Vec<(&str, &str)> = vec![("modelIdentifier", model_identifier)];
    for (fmi2, fmi3) in CO_SIMULATION {
        if let Some(value) = attribute(&template.co_simulation, fmi2) {
            list.push((fmi3, value));
        }
    }
    list.push(("maxOutputDerivativeOrder", "0"));
    list.extend(NOT_PROVIDED.iter().map(|name| (*name, "false")));
    format!("\n{}", empty(2, "CoSimulation", list).replace("\" ", "\"\n    "))
}

fn units(template: &Template) -> String {
    if template.units.is_empty() {
        return String::new();
    }
    let mut out = String::from("\n  <UnitDefinitions>\n");
    for unit in &template.units {
        out.push_str(&start(4, "Unit", pairs(&unit.attributes)));
        if let Some(base) = &unit.base_unit {
            out.push_str(&empty(6, "BaseUnit", pairs(base)));
        }
        for display in &unit.display_units {
            out.push_str(&empty(6, "DisplayUnit", pairs(display)));
        }
        out.push_str(&end(4, "Unit"));
    }
    out.push_str("  </UnitDefinitions>\n");
    out
}

fn types(template: &Template) -> String {
    if template.enumeration_types.is_empty() {
        return String::new();
    }
    let mut out = String::from("\n  <TypeDefinitions>\n");
    for enumeration in &template.enumeration_types {
        out.push_str(&start(4, "EnumerationType", pairs(&enumeration.attributes)));
        for item in &enumeration.items {
            out.push_str(&empty(6, "Item", pairs(item)));
        }
        out.push_str(&end(4, "EnumerationType"));
    }
    out.push_str("  </TypeDefinitions>\n");
    out
}

/// The categories of the template, their descriptions naming the FMI 3.0 statuses.
fn log_categories(template: &Template) -> String {
    let mut out = String::from("\n  <LogCategories>\n");
    for category in &template.log_categories {
        let renamed: Vec<(String, String)> =
            category.iter().map(|(k, v)| (k.clone(), v.replace("fmi2", "fmi3"))).collect();
        out.push_str(&empty(4, "Category", pairs(&renamed)));
    }
    out.push_str("  </LogCategories>\n");
    out
}

/// One variable: the common attributes from the parsed description, the type
/// attributes (unit, displayUnit, min, max, start, declaredType) as the template writes
/// them, so every number keeps its exact text.
fn variable_element(variable: &Variable, type_element: &Attributes) -> Result<String, String> {
    let value_reference = vr::fmi3_value_reference(variable.base_type, variable.value_reference)?.to_string();
    let element = match variable.base_type {
        BaseType::Real => "Float64",
        BaseType::Integer => "Int32",
        BaseType::Enumeration => "Enumeration",
        BaseType::Boolean => "Boolean",
        BaseType::String => return Err(format!("'{}' is a String variable", variable.name)),
    };
    let mut list: Vec<(&str, &str)> = vec![
        ("name", &variable.name),
        ("valueReference", &value_reference),
        ("causality", variable.causality.name()),
        ("variability", variable.variability.name()),
    ];
    let initial = variable.initial.map(|i| match i {
        fmi2_description::Initial::Exact => "exact",
        fmi2_description::Initial::Approx => "approx",
        fmi2_description::Initial::Calculated => "calculated",
    });
    if let Some(initial) = initial {
        list.push(("initial", initial));
    }
    if !variable.description.is_empty() {
        list.push(("description", &variable.description));
    }
    for key in ["declaredType", "quantity", "unit", "displayUnit", "min", "max", "nominal", "start"] {
        if let Some(value) = attribute(type_element, key) {
            list.push((key, value));
        }
    }
    Ok(empty(4, element, list))
}

fn model_structure(template: &Template, description: &ModelDescription) -> Result<String, String> {
    let reference = |index: usize| -> Result<u32, String> {
        let variable = index
            .checked_sub(1)
            .and_then(|i| description.variables.get(i))
            .ok_or_else(|| format!("ModelStructure index {index} is no ScalarVariable"))?;
        vr::fmi3_value_reference(variable.base_type, variable.value_reference)
    };
    let unknown = |name: &str, unknown: &Unknown| -> Result<String, String> {
        let value_reference = reference(unknown.index)?.to_string();
        let dependencies = match &unknown.dependencies {
            None => None,
            Some(list) => Some(list.iter().map(|&i| reference(i).map(|r| r.to_string())).collect::<Result<Vec<_>, _>>()?.join(" ")),
        };
        let kinds = unknown.dependencies_kind.as_ref().map(|k| k.join(" "));
        let mut list: Vec<(&str, &str)> = vec![("valueReference", &value_reference)];
        if let Some(d) = &dependencies {
            list.push(("dependencies", d));
        }
        if let Some(k) = &kinds {
            list.push(("dependenciesKind", k));
        }
        Ok(empty(4, name, list))
    };
    let mut outputs = template.outputs.clone();
    outputs.sort_by_key(|u| u.index);
    let mut initial_unknowns = template.initial_unknowns.clone();
    initial_unknowns.sort_by_key(|u| u.index);
    let mut out = String::from("  <ModelStructure>\n");
    for output in &outputs {
        out.push_str(&unknown("Output", output)?);
    }
    for initial in &initial_unknowns {
        out.push_str(&unknown("InitialUnknown", initial)?);
    }
    out.push_str("  </ModelStructure>\n");
    Ok(out)
}


#[cfg(test)]
mod tests;
