//! Writing the `.fmu` archive: the filled-in model description, the binary under its
//! FMI platform folder, and the documentation.

use crate::{documentation, timestamp};
use std::io::Write;
use std::path::Path;
use zip::write::SimpleFileOptions;

/// The FMI 2.0 platform folder of the machine we build on.
pub fn platform_folder() -> Result<&'static str, String> {
    match (std::env::consts::OS, std::env::consts::ARCH) {
        ("linux", "x86_64") => Ok("linux64"),
        ("linux", "x86") => Ok("linux32"),
        ("windows", "x86_64") => Ok("win64"),
        ("windows", "x86") => Ok("win32"),
        ("macos", "x86_64") | ("macos", "aarch64") => Ok("darwin64"),
        (os, arch) => Err(format!("FMI 2.0 defines no platform folder for {os} on {arch}")),
    }
}

/// The shared-library extension FMI 2.0 expects on this platform.
pub fn library_extension() -> &'static str {
    match std::env::consts::OS {
        "windows" => "dll",
        "macos" => "dylib",
        _ => "so",
    }
}

/// The packaged model description: the template with GUID, tool and date filled in.
pub fn fill_template(template: &str) -> Result<String, String> {
    for placeholder in ["@GUID@", "@GENERATION_TOOL@", "@GENERATION_DATE@"] {
        if template.matches(placeholder).count() != 1 {
            return Err(format!("the model description must contain {placeholder} exactly once"));
        }
    }
    let guid = fmi2_description::guid_of_template(template);
    let tool = format!("build-fmu {} (Rust)", env!("CARGO_PKG_VERSION"));
    Ok(template
        .replace("@GUID@", &guid)
        .replace("@GENERATION_TOOL@", &tool)
        .replace("@GENERATION_DATE@", &timestamp::generation_date()))
}

/// Writes the archive; returns the packaged model description.
pub fn write_fmu(
    template: &str,
    notes: &str,
    model_identifier: &str,
    library: &Path,
    fmu_path: &Path,
) -> Result<String, String> {
    let xml = fill_template(template)?;
    let description = fmi2_description::parse(&xml).map_err(|e| e.to_string())?;
    if description.model_identifier != model_identifier {
        return Err(format!(
            "modelIdentifier is '{}' in the model description, expected '{model_identifier}'",
            description.model_identifier
        ));
    }
    let binary = std::fs::read(library).map_err(|e| format!("cannot read {}: {e}", library.display()))?;
    let html = documentation::index_html(&description, notes);
    let binary_entry = format!("binaries/{}/{model_identifier}.{}", platform_folder()?, library_extension());

    let file = std::fs::File::create(fmu_path).map_err(|e| format!("cannot create {}: {e}", fmu_path.display()))?;
    let mut archive = zip::ZipWriter::new(file);
    let options = SimpleFileOptions::default().compression_method(zip::CompressionMethod::Deflated);
    let entries: [(&str, &[u8]); 3] = [
        ("modelDescription.xml", xml.as_bytes()),
        (&binary_entry, &binary),
        ("documentation/index.html", html.as_bytes()),
    ];
    for (name, bytes) in entries {
        archive
            .start_file(name, options)
            .and_then(|_| archive.write_all(bytes).map_err(zip::result::ZipError::Io))
            .map_err(|e| format!("cannot write {name} into {}: {e}", fmu_path.display()))?;
    }
    archive.finish().map_err(|e| format!("cannot finish {}: {e}", fmu_path.display()))?;
    Ok(xml)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fills_every_placeholder_and_keeps_the_guid_of_the_template() {
        let template = r#"<m guid="@GUID@" generationTool="@GENERATION_TOOL@" generationDateAndTime="@GENERATION_DATE@"/>"#;
        let xml = fill_template(template).unwrap();
        assert!(!xml.contains('@'));
        assert!(xml.contains(&fmi2_description::guid_of_template(template)));
        assert!(fill_template("<m/>").unwrap_err().contains("@GUID@"));
    }
}
