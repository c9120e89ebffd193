//! The FMI 3.0 archive of an FMU crate, `target/fmu/fmi3/<modelIdentifier>.fmu`: the
//! FMI 3.0 model description written from the FMI 2.0 template (`fmi3-description`)
//! with the FMI 2.0 GUID as instantiation token, the same shared library as the FMI
//! 2.0 archive (it exports both APIs) under the FMI 3.0 platform folders, the
//! documentation, and for a hull or an autopilot the steering terminal.

use crate::compile::Platform;
use crate::{documentation, package, timestamp};
use std::path::{Path, PathBuf};

/// The FMI 3.0 platform folder (`<arch>-<os>`) of a platform we build for.
pub fn platform_folder(platform: &Platform) -> Result<String, String> {
    let arch = match platform.target {
        Some(triple) => triple.split('-').next().unwrap_or("").to_string(),
        None => std::env::consts::ARCH.to_string(),
    };
    let os = match platform.os {
        "windows" => "windows",
        "macos" => "darwin",
        _ => "linux",
    };
    match arch.as_str() {
        "x86_64" | "aarch64" | "x86" => Ok(format!("{arch}-{os}")),
        other => Err(format!("no FMI 3.0 platform folder for the architecture {other}")),
    }
}

/// `binaries/<arch-os>/<modelIdentifier>.<extension>`.
pub fn archive_entry(platform: &Platform, model_identifier: &str) -> Result<String, String> {
    Ok(format!("binaries/{}/{model_identifier}.{}", platform_folder(platform)?, platform.library_extension()))
}

/// The packaged FMI 3.0 model description: written from `fmi2_template`, with the
/// GUID of that template, the tool and the date filled in.
pub fn model_description(fmi2_template: &str) -> Result<String, String> {
    let xml = fmi3_description::model_description(fmi2_template)?;
    let guid = fmi2_description::guid_of_template(fmi2_template);
    let tool = format!("build-fmu {} (Rust)", env!("CARGO_PKG_VERSION"));
    Ok(xml
        .replace("@GUID@", &guid)
        .replace("@GENERATION_TOOL@", &tool)
        .replace("@GENERATION_DATE@", &timestamp::generation_date()))
}

/// The documentation page of the FMI 3.0 archive: the FMI 2.0 page with the FMI 3.0
/// value references in the table and the version named.
fn documentation_page(fmi2_template: &str, notes: &str, folders: &[&str]) -> Result<String, String> {
    let mut description = fmi2_description::parse(fmi2_template).map_err(|e| e.to_string())?;
    description.guid = fmi2_description::guid_of_template(fmi2_template);
    for variable in &mut description.variables {
        variable.value_reference = fmi3_description::vr::fmi3_value_reference(variable.base_type, variable.value_reference)?;
    }
    let html = documentation::index_html(&description, notes, folders);
    let mapping = format!(
        "<p>FMI 3.0 value references are unique across types: those of the FMI 2.0 archive of the same FMU for Real, {} + the FMI 2.0 value reference for Integer and Enumeration (Enumerations are read and written as Int64), {} + it for Boolean; the independent variable <code>time</code> is {}.</p>\n",
        fmi3_description::vr::INTEGER_BASE,
        fmi3_description::vr::BOOLEAN_BASE,
        fmi3_description::vr::TIME
    );
    Ok(html
        .replacen("FMI 2.0 Co-Simulation, model identifier", "FMI 3.0 Co-Simulation, model identifier", 1)
        .replacen(", GUID <code>", ", instantiation token <code>", 1)
        .replacen("</h1>", &format!("</h1>\n{mapping}"), 1))
}

/// Writes `out_dir/fmi3/<modelIdentifier>.fmu` and returns its path.
pub fn write_fmu(
    out_dir: &Path,
    fmi2_template: &str,
    notes: &str,
    model_identifier: &str,
    libraries: &[(Platform, PathBuf)],
) -> Result<PathBuf, String> {
    let folder = out_dir.join("fmi3");
    std::fs::create_dir_all(&folder).map_err(|e| format!("cannot create {}: {e}", folder.display()))?;
    let fmu_path = folder.join(format!("{model_identifier}.fmu"));
    let mut entries: Vec<(String, Vec<u8>)> = vec![("modelDescription.xml".into(), model_description(fmi2_template)?.into_bytes())];
    let mut folders = Vec::new();
    for (platform, library) in libraries {
        let binary = std::fs::read(library).map_err(|e| format!("cannot read {}: {e}", library.display()))?;
        entries.push((archive_entry(platform, model_identifier)?, binary));
        folders.push(platform_folder(platform)?);
    }
    let folder_names: Vec<&str> = folders.iter().map(String::as_str).collect();
    entries.push(("documentation/index.html".into(), documentation_page(fmi2_template, notes, &folder_names)?.into_bytes()));
    let description = fmi2_description::parse(fmi2_template).map_err(|e| e.to_string())?;
    if let Some(terminals) = fmi3_description::terminals_and_icons(&description) {
        entries.push(("terminalsAndIcons/terminalsAndIcons.xml".into(), terminals.into_bytes()));
    }
    package::write_archive(&entries, &fmu_path)?;
    Ok(fmu_path)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn platform_folders_are_those_of_fmi_3() {
        let win = Platform { folder: "win64", target: Some("x86_64-pc-windows-gnu"), os: "windows" };
        assert_eq!(platform_folder(&win).unwrap(), "x86_64-windows");
        assert_eq!(archive_entry(&win, "Ship").unwrap(), "binaries/x86_64-windows/Ship.dll");
        let mac = Platform { folder: "darwin64", target: Some("aarch64-apple-darwin"), os: "macos" };
        assert_eq!(platform_folder(&mac).unwrap(), "aarch64-darwin");
        let here = Platform { folder: "linux64", target: None, os: "linux" };
        assert_eq!(platform_folder(&here).unwrap(), format!("{}-linux", std::env::consts::ARCH));
    }

    /// The instantiation token is the GUID of the FMI 2.0 template, which both APIs of
    /// the binary compare with; no placeholder is left.
    #[test]
    fn the_token_is_the_fmi2_guid() {
        let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).parent().unwrap();
        let template = &fmi2_description::declaration::template(root, "NomotoShip").unwrap();
        let xml = model_description(template).unwrap();
        let guid = fmi2_description::guid_of_template(template);
        assert!(xml.contains(&format!("instantiationToken=\"{guid}\"")));
        assert!(!xml.contains('@'));
        let page = documentation_page(template, "<p>notes</p>", &["x86_64-linux"]).unwrap();
        assert!(page.contains("FMI 3.0 Co-Simulation") && page.contains("<code>time</code> is 90000"), "{page}");
    }
}
