use super::*;

const PART: &str = r#"<Part name="Steering">
  <UnitDefinitions>
    <Unit name="rad"><BaseUnit rad="1"/><DisplayUnit name="deg" factor="57.29577951308232"/></Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <SimpleType name="Mode"><Enumeration><Item name="a" value="1"/><Item name="b" value="2"/></Enumeration></SimpleType>
  </TypeDefinitions>
  <Rules>
    <Rule variable="limit" minExclusive="0"/>
  </Rules>
  <ModelVariables>
    <ScalarVariable name="heading" description="the ship's heading" causality="input" variability="continuous"><Real unit="rad" start="0"/></ScalarVariable>
    <ScalarVariable name="limit" causality="parameter" variability="tunable"><Real unit="rad" start="0.1"/></ScalarVariable>
    <ScalarVariable name="mode" causality="parameter" variability="fixed"><Enumeration declaredType="Mode" start="1"/></ScalarVariable>
    <ScalarVariable name="count" causality="output" variability="discrete" initial="exact"><Integer start="0"/></ScalarVariable>
    <ScalarVariable name="alarm" causality="output" variability="discrete"><Boolean/></ScalarVariable>
  </ModelVariables>
</Part>"#;

fn declaration(include: &str) -> String {
    format!(
        r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="M" guid="@GUID@">
  <CoSimulation modelIdentifier="M"/>
  <UnitDefinitions>
    <Unit name="m"><BaseUnit m="1"/></Unit>
  </UnitDefinitions>
  <TypeDefinitions>
  </TypeDefinitions>
  <Rules>
  </Rules>
  <ModelVariables>
    <ScalarVariable name="gain" valueReference="0" causality="parameter" variability="tunable"><Real start="1"/></ScalarVariable>
    {include}
    <ScalarVariable name="rudder" valueReference="1" causality="output" variability="continuous"><Real unit="rad"/></ScalarVariable>
    <ScalarVariable name="k" valueReference="9" causality="calculatedParameter" variability="fixed"><Real/></ScalarVariable>
  </ModelVariables>
</fmiModelDescription>
"#
    )
}

fn parts(name: &str) -> Result<String, String> {
    match name {
        "Steering" => Ok(PART.to_string()),
        _ => Err(format!("no part {name}")),
    }
}

const INCLUDE: &str = r#"<Include part="Steering" firstReal="10" firstInteger="4" firstBoolean="7"/>"#;

#[test]
fn an_include_is_the_parts_variables_numbered_per_family_in_place() {
    let template = expand(&declaration(INCLUDE), &parts).unwrap();
    let description = crate::parse(&template).unwrap();
    let table: Vec<(&str, u32)> =
        description.variables.iter().map(|v| (v.name.as_str(), v.value_reference)).collect();
    assert_eq!(
        table,
        [("gain", 0), ("heading", 10), ("limit", 11), ("mode", 4), ("count", 5), ("alarm", 7), ("rudder", 1), ("k", 9)]
    );
    assert_eq!(description.variables[1].description, "the ship's heading");
    // Pasted at the include's indentation, one per line.
    assert!(
        template.contains("</ScalarVariable>\n    <ScalarVariable name=\"limit\" valueReference=\"11\""),
        "{template}"
    );
    assert!(template.contains("\n    <ScalarVariable name=\"heading\" valueReference=\"10\""), "{template}");
}

#[test]
fn a_template_is_read_from_the_declaration_and_its_parts_folder() {
    let root = std::env::temp_dir().join(format!("fmi2-description-template-{}", std::process::id()));
    let parts_folder = parts_path(&root);
    std::fs::create_dir_all(&parts_folder).unwrap();
    assert_eq!(parts_folder, root.join("model-descriptions").join("parts"));
    std::fs::write(root.join("model-descriptions").join("M.xml"), declaration(INCLUDE)).unwrap();
    std::fs::write(parts_folder.join("Steering.xml"), PART).unwrap();
    let read = template(&root, "M");
    let missing = template(&root, "N");
    std::fs::remove_dir_all(&root).unwrap();
    assert_eq!(read.unwrap(), expand(&declaration(INCLUDE), &parts).unwrap());
    assert!(missing.unwrap_err().contains("N.xml"));
}

#[test]
fn the_parts_units_types_and_rules_join_the_declarations() {
    let template = expand(&declaration(INCLUDE), &parts).unwrap();
    let units = section(&template, "UnitDefinitions").unwrap();
    assert!(units.contains("<Unit name=\"m\">") && units.contains("<Unit name=\"rad\">"), "{units}");
    assert!(section(&template, "TypeDefinitions").unwrap().contains("<SimpleType name=\"Mode\">"));
    assert!(template.contains("  <Rules>\n    <Rule variable=\"limit\" minExclusive=\"0\"/>\n  </Rules>"), "{template}");
    // A unit the declaration has already, written the same, is kept once.
    let with_rad = declaration(INCLUDE).replace(
        "<Unit name=\"m\"><BaseUnit m=\"1\"/></Unit>",
        "<Unit name=\"rad\"><BaseUnit rad=\"1\"/>\n      <DisplayUnit name=\"deg\" factor=\"57.29577951308232\"/></Unit>",
    );
    let template = expand(&with_rad, &parts).unwrap();
    assert_eq!(template.matches("<Unit name=\"rad\">").count(), 1, "{template}");
}

#[test]
fn a_unit_of_the_same_name_written_otherwise_is_an_error() {
    let clash = declaration(INCLUDE)
        .replace("<Unit name=\"m\"><BaseUnit m=\"1\"/></Unit>", "<Unit name=\"rad\"><BaseUnit rad=\"2\"/></Unit>");
    let error = expand(&clash, &parts).unwrap_err();
    assert!(error.contains("Steering") && error.contains("name=\"rad\"") && error.contains("differs"), "{error}");
    let no_rules = declaration(INCLUDE).replace("  <Rules>\n  </Rules>\n", "");
    let error = expand(&no_rules, &parts).unwrap_err();
    assert!(error.contains("<Rules>"), "{error}");
}

#[test]
fn an_override_gives_the_variable_this_fmus_description() {
    let include = r#"<Include part="Steering" firstReal="10" firstInteger="4" firstBoolean="7">
      <Override variable="heading" description="heading &amp; more"/>
      <Override variable="limit" description="the limit" start="0.25"/>
    </Include>"#;
    let description = crate::parse(&expand(&declaration(include), &parts).unwrap()).unwrap();
    assert_eq!(description.variables[1].description, "heading & more");
    assert_eq!(description.variables[1].start, Some(crate::StartValue::Real(0.0)));
    assert_eq!(description.variables[2].description, "the limit");
    assert_eq!(description.variables[2].start, Some(crate::StartValue::Real(0.25)));
    let empty = include.replace(" description=\"the limit\" start=\"0.25\"", "");
    let error = expand(&declaration(&empty), &parts).unwrap_err();
    assert!(error.contains("neither"), "{error}");
    let unknown = include.replace("variable=\"limit\"", "variable=\"limits\"");
    let error = expand(&declaration(&unknown), &parts).unwrap_err();
    assert!(error.contains("limits") && error.contains("no such variable"), "{error}");
}

#[test]
fn the_model_structure_is_derived_from_causality_and_initial() {
    let template = expand(&declaration(INCLUDE), &parts).unwrap();
    let structure = section(&template, "ModelStructure").unwrap();
    // Outputs: count (5th), alarm (6th), rudder (7th); initial unknowns: alarm, rudder
    // (count is exact) and the calculated parameter k (8th).
    let outputs = section(structure, "Outputs").unwrap();
    let initial = section(structure, "InitialUnknowns").unwrap();
    let indices = |text: &str| -> Vec<String> {
        elements(text, "Unknown").unwrap().into_iter().map(|e| attribute(e, "index").unwrap()).collect()
    };
    assert_eq!(indices(outputs), ["5", "6", "7"]);
    assert_eq!(indices(initial), ["6", "7", "8"]);
    assert_eq!(outputs.matches("dependencies=\"\"").count(), 3);
    assert!(template.trim_end().ends_with("</ModelStructure>\n</fmiModelDescription>"), "{template}");
}

#[test]
fn what_can_be_derived_is_not_written() {
    let written = declaration(INCLUDE).replace("</ModelVariables>", "</ModelVariables>\n  <ModelStructure/>");
    assert!(expand(&written, &parts).unwrap_err().contains("ModelStructure"));
    let numbered = PART.replace("name=\"limit\"", "name=\"limit\" valueReference=\"3\"");
    let error = expand(&declaration(INCLUDE), &|_| Ok(numbered.clone())).unwrap_err();
    assert!(error.contains("limit") && error.contains("valueReference"), "{error}");
    let no_boolean = INCLUDE.replace(" firstBoolean=\"7\"", "");
    let error = expand(&declaration(&no_boolean), &parts).unwrap_err();
    assert!(error.contains("alarm") && error.contains("firstBoolean"), "{error}");
    let error = expand(&declaration(&INCLUDE.replace("Steering", "Other")), &parts).unwrap_err();
    assert!(error.contains("no part Other"), "{error}");
}

#[test]
fn value_references_that_collide_after_the_include_are_refused() {
    let colliding = INCLUDE.replace("firstReal=\"10\"", "firstReal=\"0\"");
    assert!(expand(&declaration(&colliding), &parts).is_err());
}

#[test]
fn a_declaration_without_includes_gets_its_model_structure_only() {
    let plain = declaration("");
    let template = expand(&plain, &parts).unwrap();
    let (before, structure) = template.split_at(template.find("  <!-- Derived").unwrap());
    assert_eq!(before, &plain[..plain.rfind("</fmiModelDescription>").unwrap()]);
    assert!(structure.contains("<Unknown index=\"2\" dependencies=\"\"/>"), "{structure}");
}

/// A part included in pieces: each piece where it stands, numbered from its own first
/// value references, in the part's order; the rule joins with its variable once.
#[test]
fn a_part_is_included_in_pieces_with_only() {
    let pieces = concat!(
        r#"<Include part="Steering" only="heading mode" firstReal="20" firstInteger="30"/>"#,
        "\n    ",
        r#"<Include part="Steering" only="alarm limit" firstReal="40" firstBoolean="50"><Override variable="limit" start="0.2"/></Include>"#,
    );
    let template = expand(&declaration(pieces), &parts).unwrap();
    let description = crate::parse(&template).unwrap();
    let table: Vec<(&str, u32)> =
        description.variables.iter().map(|v| (v.name.as_str(), v.value_reference)).collect();
    assert_eq!(table, [("gain", 0), ("heading", 20), ("mode", 30), ("limit", 40), ("alarm", 50), ("rudder", 1), ("k", 9)]);
    assert!(template.contains("<ScalarVariable name=\"limit\" valueReference=\"40\" causality=\"parameter\" variability=\"tunable\"><Real unit=\"rad\" start=\"0.2\"/>"), "{template}");
    assert_eq!(template.matches("<Rule variable=\"limit\"").count(), 1, "{template}");
    assert_eq!(template.matches("<Unit name=\"rad\">").count(), 1, "{template}");
    // A piece without the rule's variable brings no rule.
    let without = expand(&declaration(r#"<Include part="Steering" only="heading" firstReal="20"/>"#), &parts).unwrap();
    assert!(!without.contains("<Rule variable=\"limit\""), "{without}");
}

#[test]
fn only_names_variables_of_the_part_and_overrides_stay_inside_the_piece() {
    let unknown = expand(&declaration(r#"<Include part="Steering" only="heading speed" firstReal="20"/>"#), &parts);
    assert_eq!(unknown.unwrap_err(), "part Steering: only=\"...\" names speed, which the part does not declare");
    let outside = expand(
        &declaration(r#"<Include part="Steering" only="heading" firstReal="20"><Override variable="limit" start="1"/></Include>"#),
        &parts,
    );
    assert!(outside.unwrap_err().contains("<Override variable=\"limit\">: the included variables have no such variable"));
}

/// The start value lands on the type element also when it stands on its own line, as in
/// the project's parts.
#[test]
fn an_override_sets_the_start_of_a_type_element_on_its_own_line() {
    let part = PART.replace(
        r#"variability="tunable"><Real unit="rad" start="0.1"/>"#,
        "variability=\"tunable\">\n      <Real unit=\"rad\" start=\"0.1\"/>\n    ",
    );
    let read = |name: &str| if name == "Steering" { Ok(part.clone()) } else { Err(format!("no part {name}")) };
    let include = r#"<Include part="Steering" only="limit" firstReal="10"><Override variable="limit" start="0.25"/></Include>"#;
    let template = expand(&declaration(include), &read).unwrap();
    assert!(
        template.contains("variability=\"tunable\">\n      <Real unit=\"rad\" start=\"0.25\"/>\n    </ScalarVariable>"),
        "{template}"
    );
}

#[test]
fn a_section_is_the_text_between_its_tags() {
    assert_eq!(section("<a><b x=\"1\">inner</b><b>next</b></a>", "b"), Some("inner"));
    assert_eq!(section("<bc>no</bc><b>yes</b>", "b"), Some("yes"));
    assert_eq!(section("<b>open", "b"), None);
}

#[test]
fn an_attribute_is_found_by_its_whole_name() {
    let element = r#"<V xname="a" name="b &amp; c" other="d"/>"#;
    assert_eq!(attribute(element, "name").as_deref(), Some("b & c"));
    assert_eq!(attribute(element, "other").as_deref(), Some("d"));
    assert_eq!(attribute(element, "ame"), None);
    assert_eq!(attribute(r#"<V a="1"><W name="x"/></V>"#, "name"), None, "only the start tag's");
    assert_eq!(base_type(r#"<ScalarVariable name="x">\n  <Integer start="1"/></ScalarVariable>"#), Some(BaseType::Integer));
}
