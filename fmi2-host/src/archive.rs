//! A packaged `.fmu`: its model description and the binary of this machine's platform,
//! unpacked from the zip archive and loaded, as an importer does.

use crate::api::Fmi2Api;
use fmi2_description::ModelDescription;
use std::io::Read;
use std::path::{Path, PathBuf};
use std::sync::Arc;

/// The FMI 2.0 platform folder (`binaries/<folder>/`) of the machine this runs on.
pub fn platform_folder() -> Result<&'static str, String> {
    Ok(match (std::env::consts::OS, std::env::consts::ARCH) {
        ("linux", "x86_64") => "linux64",
        ("linux", "x86") => "linux32",
        ("windows", "x86_64") => "win64",
        ("windows", "x86") => "win32",
        ("macos", "x86_64") | ("macos", "aarch64") => "darwin64",
        (os, arch) => return Err(format!("FMI 2.0 defines no platform folder for {os} on {arch}")),
    })
}

/// The extension FMI 2.0 gives an FMU's shared library on `os` (`std::env::consts::OS`
/// spelling: "windows", "macos", else a Unix).
pub fn library_extension(os: &str) -> &'static str {
    match os {
        "windows" => "dll",
        "macos" => "dylib",
        _ => "so",
    }
}

/// `binaries/<folder>/<modelIdentifier>.<extension>`: where the archive holds the
/// binary of this machine.
pub fn binary_entry(model_identifier: &str) -> Result<String, String> {
    Ok(format!("binaries/{}/{model_identifier}.{}", platform_folder()?, library_extension(std::env::consts::OS)))
}

/// The bytes of the entry `name` of the zip archive at `archive`.
pub fn read_entry(archive: &Path, name: &str) -> Result<Vec<u8>, String> {
    let file = std::fs::File::open(archive).map_err(|e| format!("cannot open {}: {e}", archive.display()))?;
    let mut zip = zip::ZipArchive::new(file).map_err(|e| format!("{} is not a zip archive: {e}", archive.display()))?;
    let mut entry = zip.by_name(name).map_err(|e| format!("{} has no {name}: {e}", archive.display()))?;
    let mut bytes = Vec::new();
    entry.read_to_end(&mut bytes).map_err(|e| format!("cannot unpack {name}: {e}"))?;
    Ok(bytes)
}

/// An FMU loaded from its archive.
pub struct LoadedFmu {
    pub api: Fmi2Api,
    /// The archive's model description (with its GUID).
    pub description: Arc<ModelDescription>,
    pub archive: PathBuf,
}

impl LoadedFmu {
    /// Unpacks `archive` (its model description and the binary of this platform) and
    /// loads the binary. Each call unpacks to a folder of its own, so two loads of the
    /// same FMU are two independent copies of the library, as two importers would have.
    pub fn open(archive: &Path) -> Result<LoadedFmu, String> {
        let xml = String::from_utf8(read_entry(archive, "modelDescription.xml")?)
            .map_err(|_| format!("{}: modelDescription.xml is not UTF-8", archive.display()))?;
        let description = fmi2_description::parse(&xml).map_err(|e| format!("{}: {e}", archive.display()))?;
        let id = description.model_identifier.clone();
        let binary = read_entry(archive, &binary_entry(&id)?)?;
        static COUNTER: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);
        let n = COUNTER.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
        let folder = std::env::temp_dir().join(format!("fmi2-host-{}-{n}", std::process::id()));
        std::fs::create_dir_all(&folder).map_err(|e| format!("cannot create {}: {e}", folder.display()))?;
        let library = folder.join(format!("{id}.{}", library_extension(std::env::consts::OS)));
        let written = std::fs::write(&library, binary).map_err(|e| format!("cannot write {}: {e}", library.display()));
        // SAFETY: loading runs the library's initializers; an FMU's binary is meant to
        // be loaded by an importer.
        let api = written.and_then(|()| unsafe { Fmi2Api::load(&library) });
        // The mapping stays valid after the file is gone (POSIX); Windows keeps the
        // file of a loaded library, and the folder with it.
        let _ = std::fs::remove_dir_all(&folder);
        Ok(LoadedFmu { api: api?, description: Arc::new(description), archive: archive.to_path_buf() })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::io::Write;

    /// A zip archive at a fresh path of its own holding `entries`.
    fn archive_with(name: &str, entries: &[(&str, &[u8])]) -> PathBuf {
        let folder = std::env::temp_dir().join(format!("fmi2-host-test-{}-{name}", std::process::id()));
        std::fs::create_dir_all(&folder).unwrap();
        let path = folder.join(format!("{name}.fmu"));
        let mut zip = zip::ZipWriter::new(std::fs::File::create(&path).unwrap());
        for (entry, bytes) in entries {
            zip.start_file(*entry, zip::write::SimpleFileOptions::default()).unwrap();
            zip.write_all(bytes).unwrap();
        }
        zip.finish().unwrap();
        path
    }

    const XML: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Empty" guid="{1}">
  <CoSimulation modelIdentifier="Empty"/>
  <ModelVariables/>
</fmiModelDescription>"#;

    #[test]
    #[cfg(all(target_os = "linux", target_arch = "x86_64"))]
    fn this_machine_is_linux64_with_so_binaries() {
        assert_eq!(platform_folder(), Ok("linux64"));
        assert_eq!(binary_entry("NomotoShip"), Ok("binaries/linux64/NomotoShip.so".to_string()));
    }

    #[test]
    fn each_os_has_the_extension_of_the_standard() {
        assert_eq!(library_extension("windows"), "dll");
        assert_eq!(library_extension("macos"), "dylib");
        assert_eq!(library_extension("linux"), "so");
    }

    #[test]
    fn an_entry_is_read_back_and_what_is_missing_is_named() {
        let path = archive_with("entries", &[("a.txt", b"alpha"), ("b/c.bin", &[0, 1, 2])]);
        assert_eq!(read_entry(&path, "a.txt").unwrap(), b"alpha");
        assert_eq!(read_entry(&path, "b/c.bin").unwrap(), [0, 1, 2]);
        assert!(read_entry(&path, "d.txt").unwrap_err().contains("has no d.txt"));
        let not_zip = path.with_extension("txt");
        std::fs::write(&not_zip, "plain text").unwrap();
        assert!(read_entry(&not_zip, "a.txt").unwrap_err().contains("is not a zip archive"));
        assert!(read_entry(&path.with_extension("none"), "a.txt").unwrap_err().starts_with("cannot open"));
    }

    /// Each missing or broken part of an archive is an error that names it (the success
    /// path: build-fmu's check and the conformance tests, on the packaged FMUs).
    #[test]
    fn an_archive_without_a_loadable_binary_is_refused_naming_what_is_wrong() {
        let error = |path: PathBuf| LoadedFmu::open(&path).err().expect("refused");
        assert!(error(archive_with("nothing", &[])).contains("has no modelDescription.xml"));
        assert!(error(archive_with("latin1", &[("modelDescription.xml", &[0xe9])])).contains("is not UTF-8"));
        assert!(error(archive_with("bad-xml", &[("modelDescription.xml", b"<fmiModelDescription")])).contains("bad-xml.fmu: "));
        let no_binary = error(archive_with("no-binary", &[("modelDescription.xml", XML.as_bytes())]));
        assert!(no_binary.contains(&format!("has no {}", binary_entry("Empty").unwrap())), "{no_binary}");
        let entry = binary_entry("Empty").unwrap();
        let garbage = error(archive_with("garbage", &[("modelDescription.xml", XML.as_bytes()), (&entry, b"not a library")]));
        assert!(garbage.starts_with("cannot load "), "{garbage}");
    }
}
