//! The build script of every FMU crate, in one place. An FMU crate declares itself in its
//! `Cargo.toml`:
//!
//! ```toml
//! [package.metadata.fmu]
//! model-identifier = "NomotoShip"
//! ```
//!
//! and its `build.rs` is `fn main() { fmi2_description::build::write_interface(); }`.
//! That expands the declaration `model-descriptions/<model-identifier>.xml` at the
//! workspace root with the parts it includes (see [`crate::declaration`]) into
//! `$OUT_DIR/modelDescription.xml`, the template, checks that its `modelIdentifier` is
//! the declared one, and writes `$OUT_DIR/interface.rs`: `GUID`, `MODEL_IDENTIFIER`,
//! `MODEL_DESCRIPTION` (the template text) and `pub mod vr` (one value-reference
//! constant per variable). `build-fmu` finds the FMU crates by the
//! same table, so adding an FMU edits nothing outside its crate but the workspace members.

use std::path::{Path, PathBuf};

/// The name of the table in an FMU crate's `Cargo.toml`.
pub const METADATA_TABLE: &str = "[package.metadata.fmu]";

/// The `model-identifier` of the `[package.metadata.fmu]` table of a `Cargo.toml` text,
/// `None` if it has no such table. The table's keys are read as `key = "value"` lines;
/// an unquoted or missing identifier in a present table is an error.
pub fn declared_model_identifier(manifest: &str) -> Result<Option<String>, String> {
    let mut in_table = false;
    let mut table_seen = false;
    for line in manifest.lines().map(str::trim) {
        if line.starts_with('[') {
            in_table = line == METADATA_TABLE;
            table_seen |= in_table;
            continue;
        }
        if !in_table {
            continue;
        }
        let Some((key, value)) = line.split_once('=') else { continue };
        if key.trim() != "model-identifier" {
            continue;
        }
        let value = value.trim();
        let identifier = value
            .strip_prefix('"')
            .and_then(|v| v.strip_suffix('"'))
            .filter(|v| !v.is_empty() && v.chars().all(|c| c.is_ascii_alphanumeric() || c == '_'))
            .ok_or_else(|| {
                format!("{METADATA_TABLE} model-identifier must be a quoted C identifier, not {value}")
            })?;
        return Ok(Some(identifier.to_string()));
    }
    if table_seen {
        Err(format!("{METADATA_TABLE} has no model-identifier = \"...\" line"))
    } else {
        Ok(None)
    }
}

/// The `inputs = "path::To::Inputs"` line of the `[package.metadata.fmu]` table: a struct
/// with the inputs' fields that the model keeps (one it shares with other FMUs), used by
/// the generated binding instead of a struct of its own. `None` without that line.
pub fn declared_shared_inputs(manifest: &str) -> Option<String> {
    let mut in_table = false;
    for line in manifest.lines().map(str::trim) {
        if line.starts_with('[') {
            in_table = line == METADATA_TABLE;
            continue;
        }
        let Some((key, value)) = line.split_once('=').filter(|_| in_table) else { continue };
        if key.trim() == "inputs" {
            return value.trim().strip_prefix('"').and_then(|v| v.strip_suffix('"')).map(str::to_string);
        }
    }
    None
}

/// The declaration `model-descriptions/<identifier>.xml` under the workspace root `root`.
pub fn template_path(root: &Path, model_identifier: &str) -> PathBuf {
    root.join("model-descriptions").join(format!("{model_identifier}.xml"))
}

/// The Rust text of `interface.rs` for the template written at `path`, whose declared
/// identifier is `model_identifier`.
pub fn interface_code(
    path: &Path,
    template: &str,
    model_identifier: &str,
    shared_inputs: Option<&str>,
) -> Result<String, String> {
    let description = crate::parse(template).map_err(|e| format!("{}: {e}", path.display()))?;
    if description.model_identifier != model_identifier {
        return Err(format!(
            "{}: modelIdentifier is {:?}, but the crate declares {model_identifier:?} in {METADATA_TABLE}",
            path.display(),
            description.model_identifier
        ));
    }
    let guid = crate::guid_of_template(template);
    let mut code = crate::rust_constants(&description, &guid);
    code.push_str("/// The parameters of the model description as a typed struct (see\n/// `fmi2_description::rust_parameters`); a model that keeps its own uses none of it.\n#[allow(dead_code)]\npub mod parameters {\n");
    code.push_str(&crate::rust_parameters(&description));
    code.push_str("}\n");
    code.push_str("/// The model's FMI variables as typed structs and enums, and the get/set dispatch by\n/// value reference over them (see `fmi2_description::rust_binding`).\n#[allow(dead_code)]\npub mod binding {\n");
    code.push_str(&crate::rust_binding(&description, shared_inputs));
    code.push_str("}\n");
    code.push_str(&format!(
        "/// The model description template, `{}`.\npub const MODEL_DESCRIPTION: &str = include_str!({:?});\n",
        path.file_name().unwrap_or_default().to_string_lossy(),
        path.display().to_string()
    ));
    Ok(code)
}

/// The whole build script of an FMU crate (see the module documentation). Panics with
/// the reason, which is how a build script fails.
pub fn write_interface() {
    let crate_dir = PathBuf::from(std::env::var("CARGO_MANIFEST_DIR").expect("CARGO_MANIFEST_DIR"));
    let manifest_path = crate_dir.join("Cargo.toml");
    let manifest = std::fs::read_to_string(&manifest_path)
        .unwrap_or_else(|e| panic!("cannot read {}: {e}", manifest_path.display()));
    let model_identifier = declared_model_identifier(&manifest)
        .unwrap_or_else(|e| panic!("{}: {e}", manifest_path.display()))
        .unwrap_or_else(|| panic!("{}: an FMU crate needs a {METADATA_TABLE} table", manifest_path.display()));
    let root = crate_dir.parent().expect("an FMU crate sits in the workspace root");
    println!("cargo:rerun-if-changed={}", template_path(root, &model_identifier).display());
    println!("cargo:rerun-if-changed={}", crate::declaration::parts_path(root).display());
    println!("cargo:rerun-if-changed={}", manifest_path.display());
    let template = crate::declaration::template(root, &model_identifier).unwrap_or_else(|e| panic!("{e}"));
    let out_dir = PathBuf::from(std::env::var("OUT_DIR").expect("OUT_DIR"));
    let path = out_dir.join("modelDescription.xml");
    std::fs::write(&path, &template).unwrap_or_else(|e| panic!("cannot write {}: {e}", path.display()));
    let shared_inputs = declared_shared_inputs(&manifest);
    let code = interface_code(&path, &template, &model_identifier, shared_inputs.as_deref()).unwrap_or_else(|e| panic!("{e}"));
    let out = out_dir.join("interface.rs");
    std::fs::write(&out, code).unwrap_or_else(|e| panic!("cannot write {}: {e}", out.display()));
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_model_identifier_is_read_from_its_table_only() {
        let manifest = "[package]\nname = \"x\"\nmodel-identifier = \"Wrong\"\n\n[package.metadata.fmu]\n# the FMU\nmodel-identifier = \"NomotoShip\"\n\n[dependencies]\nmodel-identifier = \"AlsoWrong\"\n";
        assert_eq!(declared_model_identifier(manifest).unwrap().as_deref(), Some("NomotoShip"));
        assert_eq!(declared_model_identifier("[package]\nname = \"x\"\n").unwrap(), None);
        assert_eq!(declared_shared_inputs(manifest), None);
        let shared = "[package]\ninputs = \"no\"\n[package.metadata.fmu]\nmodel-identifier = \"A\"\ninputs = \"hc::signals::Inputs\"\n";
        assert_eq!(declared_shared_inputs(shared).as_deref(), Some("hc::signals::Inputs"));
    }

    #[test]
    fn a_table_without_a_valid_identifier_is_an_error() {
        for bad in ["model-identifier = NomotoShip", "model-identifier = \"\"", "model-identifier = \"a-b\"", "other = \"X\""] {
            let manifest = format!("[package.metadata.fmu]\n{bad}\n[dependencies]\n");
            let error = declared_model_identifier(&manifest).unwrap_err();
            assert!(error.contains("model-identifier"), "{bad}: {error}");
        }
    }

    #[test]
    fn the_interface_names_the_template_and_refuses_another_identifier() {
        let template = r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="M" guid="@GUID@">
  <CoSimulation modelIdentifier="M"/>
  <ModelVariables>
    <ScalarVariable name="speedOverGround" valueReference="7" causality="output" variability="continuous" initial="exact"><Real start="0"/></ScalarVariable>
  </ModelVariables>
  <ModelStructure><Outputs><Unknown index="1"/></Outputs></ModelStructure>
</fmiModelDescription>"#;
        let path = Path::new("/w/model-descriptions/M.xml");
        let code = interface_code(path, template, "M", None).unwrap();
        assert!(code.contains("pub const SPEED_OVER_GROUND: u32 = 7;"), "{code}");
        assert!(code.contains("include_str!(\"/w/model-descriptions/M.xml\")"), "{code}");
        assert!(code.contains(&format!("pub const GUID: &str = {:?};", crate::guid_of_template(template))));
        let error = interface_code(path, template, "N", None).unwrap_err();
        assert!(error.contains("\"M\"") && error.contains("\"N\""), "{error}");
    }

    #[test]
    fn write_interface_writes_the_interface_of_the_declared_model() {
        // A workspace of one FMU crate in a temporary folder, as cargo presents it to a
        // build script: CARGO_MANIFEST_DIR, OUT_DIR.
        let root = std::env::temp_dir().join(format!("fmi2-description-build-test-{}", std::process::id()));
        let (crate_dir, out_dir) = (root.join("fmu-m"), root.join("out"));
        std::fs::create_dir_all(&crate_dir).unwrap();
        std::fs::create_dir_all(&out_dir).unwrap();
        std::fs::create_dir_all(root.join("model-descriptions")).unwrap();
        std::fs::write(crate_dir.join("Cargo.toml"), "[package]\nname = \"fmu-m\"\n\n[package.metadata.fmu]\nmodel-identifier = \"M\"\n").unwrap();
        let template = r#"<fmiModelDescription fmiVersion="2.0" modelName="M" guid="@GUID@"><CoSimulation modelIdentifier="M"/><ModelVariables><ScalarVariable name="x" valueReference="3" causality="parameter" variability="fixed"><Real start="1"/></ScalarVariable></ModelVariables></fmiModelDescription>"#;
        assert_eq!(template_path(&root, "M"), root.join("model-descriptions").join("M.xml"));
        std::fs::write(template_path(&root, "M"), template).unwrap();
        std::env::set_var("CARGO_MANIFEST_DIR", &crate_dir);
        std::env::set_var("OUT_DIR", &out_dir);
        write_interface();
        let code = std::fs::read_to_string(out_dir.join("interface.rs")).unwrap();
        assert!(code.contains("pub const X: u32 = 3;") && code.contains("pub struct Parameters"), "{code}");
        assert!(code.contains("pub const MODEL_IDENTIFIER: &str = \"M\";"), "{code}");
        // The template is the declaration expanded: here its derived ModelStructure.
        let written = std::fs::read_to_string(out_dir.join("modelDescription.xml")).unwrap();
        assert!(written.starts_with(template.trim_end_matches("</fmiModelDescription>")), "{written}");
        assert!(written.contains("<ModelStructure>") && code.contains("modelDescription.xml"), "{written}");
        std::fs::remove_dir_all(&root).unwrap();
    }
}
