use super::*;

fn root() -> &'static std::path::Path {
    std::path::Path::new(env!("CARGO_MANIFEST_DIR")).parent().unwrap()
}

fn template(id: &str) -> String {
    fmi2_description::declaration::template(root(), id).unwrap()
}

/// Every FMU's FMI 2.0 template, expanded from its declaration in model-descriptions/.
fn every_template() -> Vec<(String, String)> {
    let folder = root().join("model-descriptions");
    let mut ids: Vec<String> = std::fs::read_dir(folder)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|x| x == "xml"))
        .map(|p| p.file_stem().unwrap().to_string_lossy().into_owned())
        .collect();
    ids.sort();
    ids.into_iter().map(|id| (id.clone(), template(&id))).collect()
}

/// The header, the CoSimulation capabilities and the placeholders.
#[test]
fn the_header_says_fmi_3_with_the_placeholders_of_the_template() {
    let xml = model_description(&template("NomotoShip")).unwrap();
    assert!(xml.contains("fmiVersion=\"3.0\""), "{xml}");
    assert!(xml.contains("instantiationToken=\"@GUID@\""));
    assert!(xml.contains("generationTool=\"@GENERATION_TOOL@\"") && xml.contains("generationDateAndTime=\"@GENERATION_DATE@\""));
    assert!(!xml.contains("guid=") && !xml.contains("numberOfEventIndicators") && !xml.contains("ScalarVariable"));
    for attribute in [
        "modelIdentifier=\"NomotoShip\"",
        "canGetAndSetFMUState=\"true\"",
        "canSerializeFMUState=\"true\"",
        "canHandleVariableCommunicationStepSize=\"true\"",
        "providesDirectionalDerivatives=\"false\"",
        "hasEventMode=\"false\"",
    ] {
        assert!(xml.contains(attribute), "{attribute}");
    }
    assert!(xml.contains("Calls that return fmi3Error or fmi3Fatal"));
}

/// Typed elements, value references in the blocks of `vr`, start values as written.
#[test]
fn variables_are_typed_with_unique_value_references() {
    let xml = model_description(&template("NomotoShip")).unwrap();
    let line = |name: &str| {
        xml.lines().find(|l| l.contains(&format!("name=\"{name}\" "))).unwrap_or_else(|| panic!("{name}")).trim().to_string()
    };
    assert!(line("time").starts_with("<Float64 name=\"time\" valueReference=\"90000\" causality=\"independent\""));
    let heading = line("heading");
    assert!(heading.starts_with("<Float64 name=\"heading\" valueReference=\"1\" causality=\"output\""), "{heading}");
    assert!(heading.contains("unit=\"rad\" displayUnit=\"deg\"/>"), "{heading}");
    let loading = line("loadingCondition");
    assert!(loading.starts_with("<Enumeration name=\"loadingCondition\" valueReference=\"10001\""), "{loading}");
    assert!(loading.contains("declaredType=\"LoadingCondition\" start=\"9\""), "{loading}");
    assert!(line("waveSeed").starts_with("<Int32 name=\"waveSeed\" valueReference=\"10000\""));
    assert!(line("rudderLimit").contains("start=\"0.6108652381980153\"/>"));
    assert!(xml.contains("<EnumerationType name=\"LoadingCondition\""));
    assert!(xml.contains("<DisplayUnit name=\"deg\" factor=\"57.29577951308232\"/>"));
}

/// Outputs and initial unknowns by value reference, in the order of the variables.
#[test]
fn the_model_structure_is_by_value_reference() {
    let xml = model_description(&template("NomotoShip")).unwrap();
    let structure = &xml[xml.find("<ModelStructure>").unwrap()..];
    assert!(structure.contains("<Output valueReference=\"1\" dependencies=\"\"/>"), "{structure}");
    assert!(structure.contains("<InitialUnknown valueReference=\"40\"/>"), "{structure}");
    let first_initial = structure.find("<InitialUnknown").unwrap();
    assert!(structure.rfind("<Output").unwrap() < first_initial);
}

/// Every template of the workspace converts, each value reference once, each
/// variable of the template once, and the result is well-formed.
#[test]
fn every_template_converts() {
    for (path, template) in every_template() {
        let xml = model_description(&template).unwrap_or_else(|e| panic!("{path}: {e}"));
        let description = fmi2_description::parse(&template).unwrap();
        let mut references: Vec<&str> = xml
            .lines()
            .filter(|l| l.contains(" name=\"") && l.contains(" valueReference=\""))
            .map(|l| l.split("valueReference=\"").nth(1).unwrap().split('"').next().unwrap())
            .collect();
        assert_eq!(references.len(), description.variables.len() + 1, "{path}");
        references.sort();
        references.dedup();
        assert_eq!(references.len(), description.variables.len() + 1, "{path}: a value reference twice");
        let mut reader = quick_xml::Reader::from_str(&xml);
        loop {
            match reader.read_event() {
                Ok(quick_xml::events::Event::Eof) => break,
                Ok(_) => {}
                Err(e) => panic!("{path}: {e}"),
            }
        }
    }
}
