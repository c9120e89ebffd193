//! A small reader for the parts of an FMI 2.0 model description that the export layer
//! enforces: variables with their types, causality, variability, start and bounds,
//! enumeration types, log categories and the default experiment.

use crate::{BaseType, Causality, Initial, ModelDescription, Rule, StartValue, Variability, Variable, RULE_TOOL};
use quick_xml::events::{BytesStart, Event};
use quick_xml::Reader;
use std::collections::HashMap;
use std::fmt;

#[derive(Debug, Clone, PartialEq)]
pub struct ParseError(pub String);

impl fmt::Display for ParseError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "model description: {}", self.0)
    }
}

impl std::error::Error for ParseError {}

fn err<T>(message: impl Into<String>) -> Result<T, ParseError> {
    Err(ParseError(message.into()))
}

fn attributes(element: &BytesStart) -> Result<HashMap<String, String>, ParseError> {
    let mut map = HashMap::new();
    for attribute in element.attributes() {
        let attribute = attribute.map_err(|e| ParseError(format!("bad attribute: {e}")))?;
        let key = String::from_utf8_lossy(attribute.key.as_ref()).into_owned();
        let value = attribute
            .unescape_value()
            .map_err(|e| ParseError(format!("bad attribute value: {e}")))?
            .into_owned();
        map.insert(key, value);
    }
    Ok(map)
}

fn parse_f64(text: &str, what: &str) -> Result<f64, ParseError> {
    text.trim()
        .parse::<f64>()
        .map_err(|_| ParseError(format!("{what}: '{text}' is not a number")))
}

fn parse_i32(text: &str, what: &str) -> Result<i32, ParseError> {
    text.trim()
        .parse::<i32>()
        .map_err(|_| ParseError(format!("{what}: '{text}' is not an integer")))
}

fn causality(text: Option<&String>) -> Result<Causality, ParseError> {
    Ok(match text.map(String::as_str).unwrap_or("local") {
        "parameter" => Causality::Parameter,
        "calculatedParameter" => Causality::CalculatedParameter,
        "input" => Causality::Input,
        "output" => Causality::Output,
        "local" => Causality::Local,
        "independent" => Causality::Independent,
        other => return err(format!("unknown causality '{other}'")),
    })
}

fn variability(text: Option<&String>) -> Result<Variability, ParseError> {
    Ok(match text.map(String::as_str).unwrap_or("continuous") {
        "constant" => Variability::Constant,
        "fixed" => Variability::Fixed,
        "tunable" => Variability::Tunable,
        "discrete" => Variability::Discrete,
        "continuous" => Variability::Continuous,
        other => return err(format!("unknown variability '{other}'")),
    })
}

fn initial(text: Option<&String>) -> Result<Option<Initial>, ParseError> {
    Ok(match text.map(String::as_str) {
        None => None,
        Some("exact") => Some(Initial::Exact),
        Some("approx") => Some(Initial::Approx),
        Some("calculated") => Some(Initial::Calculated),
        Some(other) => return err(format!("unknown initial '{other}'")),
    })
}

struct Pending {
    attributes: HashMap<String, String>,
}

/// Reads a model description (or its template) from XML text.
pub fn parse(xml: &str) -> Result<ModelDescription, ParseError> {
    let mut reader = Reader::from_str(xml);
    reader.config_mut().trim_text(true);

    let mut description = ModelDescription {
        model_name: String::new(),
        model_identifier: String::new(),
        guid: String::new(),
        description: String::new(),
        log_categories: Vec::new(),
        variables: Vec::new(),
        default_stop_time: None,
        reference_index: Vec::new(),
    };
    let mut enumerations: HashMap<String, Vec<(String, i32)>> = HashMap::new();
    let mut current_type: Option<String> = None;
    let mut current_variable: Option<Pending> = None;
    let mut typed_children: Vec<(BaseType, HashMap<String, String>)> = Vec::new();
    let mut rules: Vec<(String, Rule)> = Vec::new();
    let mut in_vendor_annotations = false;
    let mut in_rule_tool = false;

    loop {
        let event = reader
            .read_event()
            .map_err(|e| ParseError(format!("XML error at byte {}: {e}", reader.buffer_position())))?;
        let (element, is_empty) = match &event {
            Event::Start(e) => (Some(e.clone()), false),
            Event::Empty(e) => (Some(e.clone()), true),
            Event::End(e) => {
                match e.name().as_ref() {
                    b"ScalarVariable" => {
                        let pending = current_variable
                            .take()
                            .ok_or_else(|| ParseError("unbalanced ScalarVariable".into()))?;
                        let variable = build_variable(pending, &typed_children, &enumerations)?;
                        typed_children.clear();
                        description.variables.push(variable);
                    }
                    b"SimpleType" => current_type = None,
                    b"Tool" => in_rule_tool = false,
                    b"VendorAnnotations" => in_vendor_annotations = false,
                    _ => {}
                }
                continue;
            }
            Event::Eof => break,
            _ => continue,
        };
        let element = element.expect("start or empty element");
        let attrs = attributes(&element)?;
        match element.name().as_ref() {
            b"fmiModelDescription" => {
                description.model_name = attrs.get("modelName").cloned().unwrap_or_default();
                description.guid = attrs.get("guid").cloned().unwrap_or_default();
                description.description = attrs.get("description").cloned().unwrap_or_default();
            }
            b"CoSimulation" => {
                description.model_identifier =
                    attrs.get("modelIdentifier").cloned().unwrap_or_default();
            }
            b"Category" => {
                if let Some(name) = attrs.get("name") {
                    description.log_categories.push(name.clone());
                }
            }
            b"DefaultExperiment" => {
                if let Some(stop) = attrs.get("stopTime") {
                    description.default_stop_time = Some(parse_f64(stop, "stopTime")?);
                }
            }
            b"SimpleType" => {
                let name = attrs
                    .get("name")
                    .cloned()
                    .ok_or_else(|| ParseError("SimpleType without name".into()))?;
                enumerations.entry(name.clone()).or_default();
                current_type = Some(name);
                if is_empty {
                    current_type = None;
                }
            }
            b"Item" => {
                let type_name = current_type
                    .clone()
                    .ok_or_else(|| ParseError("Item outside SimpleType".into()))?;
                let name = attrs.get("name").cloned().unwrap_or_default();
                let value = parse_i32(attrs.get("value").map(String::as_str).unwrap_or(""), "Item value")?;
                enumerations.entry(type_name).or_default().push((name, value));
            }
            b"ScalarVariable" => {
                if current_variable.is_some() {
                    return err("nested ScalarVariable");
                }
                current_variable = Some(Pending { attributes: attrs });
                if is_empty {
                    return err("ScalarVariable without a type element");
                }
            }
            tag @ (b"Real" | b"Integer" | b"Boolean" | b"String" | b"Enumeration")
                if current_variable.is_some() =>
            {
                let base = match tag {
                    b"Real" => BaseType::Real,
                    b"Integer" => BaseType::Integer,
                    b"Boolean" => BaseType::Boolean,
                    b"String" => BaseType::String,
                    _ => BaseType::Enumeration,
                };
                typed_children.push((base, attrs));
            }
            b"VendorAnnotations" => in_vendor_annotations = !is_empty,
            b"Tool" if in_vendor_annotations => {
                in_rule_tool = !is_empty && attrs.get("name").map(String::as_str) == Some(RULE_TOOL);
            }
            b"Rule" if in_rule_tool => {
                let name = attrs.get("variable").cloned().ok_or_else(|| ParseError("Rule without variable".into()))?;
                rules.push((name, parse_rule(&attrs)?));
            }
            _ => {}
        }
    }

    if description.model_identifier.is_empty() {
        return err("no CoSimulation element with a modelIdentifier");
    }
    check_unique_references(&description.variables)?;
    for (name, rule) in rules {
        let variable = description
            .variables
            .iter_mut()
            .find(|v| v.name == name)
            .ok_or_else(|| ParseError(format!("Rule for '{name}', which is no variable")))?;
        if variable.rule != Rule::default() {
            return err(format!("two Rules for '{name}'"));
        }
        variable.rule = rule;
    }
    description.index_references();
    Ok(description)
}

/// `<Rule variable=".." minExclusive=".." maxExclusive=".." excluded=".."/>` of the
/// fmi2-export tool in `VendorAnnotations`.
fn parse_rule(attrs: &HashMap<String, String>) -> Result<Rule, ParseError> {
    let flag = |key: &str| match attrs.get(key).map(|v| v.trim()) {
        None | Some("false") => Ok(false),
        Some("true") => Ok(true),
        Some(other) => err(format!("Rule {key}=\"{other}\" is not true or false")),
    };
    if let Some(key) = attrs.keys().find(|k| !matches!(k.as_str(), "variable" | "minExclusive" | "maxExclusive" | "excluded")) {
        return err(format!("Rule has an unknown attribute {key}"));
    }
    Ok(Rule {
        min_exclusive: flag("minExclusive")?,
        max_exclusive: flag("maxExclusive")?,
        excluded: attrs.get("excluded").map(|t| parse_f64(t, "Rule excluded")).transpose()?,
    })
}

fn build_variable(
    pending: Pending,
    typed_children: &[(BaseType, HashMap<String, String>)],
    enumerations: &HashMap<String, Vec<(String, i32)>>,
) -> Result<Variable, ParseError> {
    let attrs = pending.attributes;
    let name = attrs
        .get("name")
        .cloned()
        .ok_or_else(|| ParseError("ScalarVariable without name".into()))?;
    let value_reference = attrs
        .get("valueReference")
        .ok_or_else(|| ParseError(format!("{name}: no valueReference")))?
        .trim()
        .parse::<u32>()
        .map_err(|_| ParseError(format!("{name}: valueReference is not an unsigned integer")))?;
    let [(base_type, type_attrs)] = typed_children else {
        return err(format!("{name}: expected exactly one type element"));
    };
    let base_type = *base_type;
    let what = |field: &str| format!("{name}: {field}");
    let start = match type_attrs.get("start") {
        None => None,
        Some(text) => Some(match base_type {
            BaseType::Real => StartValue::Real(parse_f64(text, &what("start"))?),
            BaseType::Integer | BaseType::Enumeration => {
                StartValue::Integer(parse_i32(text, &what("start"))?)
            }
            BaseType::Boolean => StartValue::Boolean(match text.trim() {
                "true" | "1" => true,
                "false" | "0" => false,
                other => return err(format!("{name}: start '{other}' is not a Boolean")),
            }),
            BaseType::String => StartValue::String(text.clone()),
        }),
    };
    let mut min = type_attrs.get("min").map(|t| parse_f64(t, &what("min"))).transpose()?;
    let mut max = type_attrs.get("max").map(|t| parse_f64(t, &what("max"))).transpose()?;
    let mut enumeration_items = Vec::new();
    let declared_type = type_attrs.get("declaredType").cloned();
    if base_type == BaseType::Enumeration {
        let type_name = declared_type
            .as_ref()
            .ok_or_else(|| ParseError(format!("{name}: enumeration without declaredType")))?;
        enumeration_items = enumerations
            .get(type_name)
            .cloned()
            .ok_or_else(|| ParseError(format!("{name}: unknown type '{type_name}'")))?;
        let lowest = enumeration_items.iter().map(|(_, v)| *v).min();
        let highest = enumeration_items.iter().map(|(_, v)| *v).max();
        min = min.or(lowest.map(f64::from));
        max = max.or(highest.map(f64::from));
    }
    Ok(Variable {
        description: attrs.get("description").cloned().unwrap_or_default(),
        causality: causality(attrs.get("causality"))?,
        variability: variability(attrs.get("variability"))?,
        initial: initial(attrs.get("initial"))?,
        name,
        value_reference,
        base_type,
        start,
        min,
        max,
        enumeration_items,
        declared_type,
        unit: type_attrs.get("unit").cloned(),
        display_unit: type_attrs.get("displayUnit").cloned(),
        rule: Rule::default(),
    })
}

fn check_unique_references(variables: &[Variable]) -> Result<(), ParseError> {
    for (i, a) in variables.iter().enumerate() {
        for b in &variables[i + 1..] {
            if a.name == b.name {
                return err(format!("variable name '{}' appears twice", a.name));
            }
            if a.value_reference == b.value_reference && a.access_type() == b.access_type() {
                return err(format!(
                    "'{}' and '{}' share value reference {} of one type",
                    a.name, b.name, a.value_reference
                ));
            }
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    const SAMPLE: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Sample" guid="@GUID@">
  <CoSimulation modelIdentifier="Sample"/>
  <LogCategories><Category name="logStatusError"/></LogCategories>
  <TypeDefinitions>
    <SimpleType name="Mode"><Enumeration><Item name="off" value="0"/><Item name="on" value="3"/></Enumeration></SimpleType>
  </TypeDefinitions>
  <DefaultExperiment startTime="0" stopTime="600"/>
  <ModelVariables>
    <ScalarVariable name="gain" valueReference="1" causality="parameter" variability="tunable" description="a &amp; b">
      <Real start="2.5" min="0" unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="mode" valueReference="1" causality="parameter" variability="fixed">
      <Enumeration declaredType="Mode" start="3"/>
    </ScalarVariable>
    <ScalarVariable name="flag" valueReference="2" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
  </ModelVariables>
</fmiModelDescription>"#;

    #[test]
    fn reads_variables_types_and_bounds() {
        let md = parse(SAMPLE).unwrap();
        assert_eq!(md.model_identifier, "Sample");
        assert_eq!(md.log_categories, vec!["logStatusError".to_string()]);
        assert_eq!(md.default_stop_time, Some(600.0));
        let gain = md.by_name("gain").unwrap();
        assert_eq!(gain.start, Some(StartValue::Real(2.5)));
        assert_eq!(gain.min, Some(0.0));
        assert_eq!(gain.max, None);
        assert_eq!(gain.description, "a & b");
        let mode = md.variable(1, BaseType::Integer).unwrap();
        assert_eq!(mode.name, "mode");
        assert_eq!((mode.min, mode.max), (Some(0.0), Some(3.0)));
        assert_eq!(mode.enumeration_items.len(), 2);
        let flag = md.by_name("flag").unwrap();
        assert_eq!(flag.initial, Some(Initial::Calculated));
        assert_eq!(flag.causality, Causality::Output);
    }

    #[test]
    fn refuses_duplicate_references_of_one_type() {
        let broken = SAMPLE.replace(r#"name="flag" valueReference="2""#, r#"name="flag" valueReference="1""#)
            .replace("<Boolean/>", r#"<Real/>"#);
        let error = parse(&broken).unwrap_err();
        assert!(error.0.contains("share value reference 1"), "{error}");
    }

    #[test]
    fn reads_the_rules_of_its_own_tool_only() {
        let annotated = SAMPLE
            .replace(r#"<Real start="2.5" min="0" unit="s"/>"#, r#"<Real start="2.5" min="0" max="9" unit="s"/>"#)
            .replace(
                "<ModelVariables>",
                r#"<VendorAnnotations>
    <Tool name="other"><Rules><Rule variable="mode" excluded="1"/></Rules></Tool>
    <Tool name="fmi2-export"><Rules><Rule variable="gain" minExclusive="true" excluded="4"/></Rules></Tool>
  </VendorAnnotations>
  <ModelVariables>"#,
            );
        let md = parse(&annotated).unwrap();
        let gain = md.by_name("gain").unwrap();
        assert_eq!(gain.rule, Rule { min_exclusive: true, max_exclusive: false, excluded: Some(4.0) });
        assert_eq!(md.by_name("mode").unwrap().rule, Rule::default(), "another tool's rule is not read");
        assert!(gain.check_number(0.0).unwrap_err().starts_with("must be > 0 s (min"));
        assert!(gain.check_number(9.5).unwrap_err().starts_with("must be <= 9 s (max"));
        assert!(gain.check_number(4.0).unwrap_err().contains("must be != 4"));
        assert!(gain.check_number(f64::INFINITY).unwrap_err().contains("finite"));
        gain.check_number(1e-300).unwrap();
        gain.check_number(9.0).unwrap();
        gain.check_number(1.0).unwrap();
        let upper = annotated.replace(r#"minExclusive="true" excluded="4""#, r#"maxExclusive="true""#);
        let gain = parse(&upper).unwrap().by_name("gain").unwrap().clone();
        assert!(gain.check_number(9.0).unwrap_err().starts_with("must be < 9 s (max"));
        gain.check_number(0.0).unwrap();
        for (bad, why) in [
            (r#"minExclusive="yes""#, "not true or false"),
            (r#"strict="true""#, "unknown attribute strict"),
        ] {
            let broken = annotated.replace(r#"minExclusive="true""#, bad);
            assert!(parse(&broken).unwrap_err().0.contains(why), "{bad}");
        }
        // A Rule counts only inside VendorAnnotations and our Tool: not in a variable's
        // own Annotations, nor in a Tool that follows ours.
        let scoped = annotated
            .replace(
                r#"<Tool name="fmi2-export"><Rules><Rule variable="gain" minExclusive="true" excluded="4"/></Rules></Tool>"#,
                r#"<Tool name="fmi2-export"><Rules><Rule variable="gain" excluded="4"/></Rules></Tool><Rule variable="mode" excluded="1"/><Tool name="later"><Rules><Rule variable="mode" excluded="2"/></Rules></Tool>"#,
            )
            .replace(
                r#"<Enumeration declaredType="Mode" start="3"/>"#,
                r#"<Enumeration declaredType="Mode" start="3"/><Annotations><Tool name="fmi2-export"><Rules><Rule variable="flag" excluded="1"/></Rules></Tool></Annotations>"#,
            );
        let md = parse(&scoped).unwrap();
        assert_eq!(md.by_name("gain").unwrap().rule.excluded, Some(4.0));
        assert_eq!(md.by_name("mode").unwrap().rule, Rule::default());
        assert_eq!(md.by_name("flag").unwrap().rule, Rule::default());
        let unknown = annotated.replace(r#"variable="gain""#, r#"variable="gian""#);
        assert!(parse(&unknown).unwrap_err().0.contains("'gian', which is no variable"));
        let twice = annotated.replace(
            r#"<Rule variable="gain" minExclusive="true" excluded="4"/>"#,
            r#"<Rule variable="gain" minExclusive="true"/><Rule variable="gain" excluded="4"/>"#,
        );
        assert!(parse(&twice).unwrap_err().0.contains("two Rules for 'gain'"));
    }

    #[test]
    fn refuses_a_bad_start_value() {
        let broken = SAMPLE.replace(r#"start="2.5""#, r#"start="fast""#);
        assert!(parse(&broken).unwrap_err().0.contains("gain: start"));
    }
}
