//! The FMU crates of the workspace, found rather than listed: every member whose
//! `Cargo.toml` has a `[package.metadata.fmu]` table with a `model-identifier` (read by
//! the same function as the crates' build scripts, `fmi2_description::build`). Adding
//! an FMU therefore edits nothing here.

use std::path::{Path, PathBuf};
use std::process::Command;

/// One FMU crate: its package name, the model it exports and where its files are.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct FmuCrate {
    pub crate_name: String,
    pub model_identifier: String,
    /// The crate's folder.
    pub directory: PathBuf,
}

impl FmuCrate {
    /// The HTML fragment that goes into the FMU's `documentation/index.html`.
    pub fn documentation_path(&self) -> PathBuf {
        self.directory.join("documentation.html")
    }
}

/// The members of the workspace at `root`, as `cargo metadata` lists them: (package
/// name, manifest path).
fn workspace_members(root: &Path) -> Result<Vec<(String, PathBuf)>, String> {
    let cargo = std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into());
    let output = Command::new(cargo)
        .args(["metadata", "--no-deps", "--format-version", "1", "--offline"])
        .current_dir(root)
        .output()
        .map_err(|e| format!("cannot run cargo metadata: {e}"))?;
    if !output.status.success() {
        return Err(format!("cargo metadata failed: {}", String::from_utf8_lossy(&output.stderr).trim()));
    }
    let metadata: serde_json::Value = serde_json::from_slice(&output.stdout)
        .map_err(|e| format!("cargo metadata printed no JSON: {e}"))?;
    let packages = metadata["packages"].as_array().ok_or("cargo metadata lists no packages")?;
    packages
        .iter()
        .map(|package| {
            let name = package["name"].as_str().ok_or("a package without a name")?;
            let manifest = package["manifest_path"].as_str().ok_or("a package without a manifest path")?;
            Ok((name.to_string(), PathBuf::from(manifest)))
        })
        .collect()
}

/// The FMU crates among `members`, sorted by model identifier; two crates that declare
/// one identifier are an error.
fn fmu_crates_of(members: Vec<(String, PathBuf)>) -> Result<Vec<FmuCrate>, String> {
    let mut crates = Vec::new();
    for (crate_name, manifest_path) in members {
        let manifest = std::fs::read_to_string(&manifest_path)
            .map_err(|e| format!("cannot read {}: {e}", manifest_path.display()))?;
        let declared = fmi2_description::build::declared_model_identifier(&manifest)
            .map_err(|e| format!("{}: {e}", manifest_path.display()))?;
        if let Some(model_identifier) = declared {
            let directory = manifest_path.parent().ok_or("a manifest without a folder")?.to_path_buf();
            crates.push(FmuCrate { crate_name, model_identifier, directory });
        }
    }
    crates.sort_by(|a, b| a.model_identifier.cmp(&b.model_identifier));
    if let Some(pair) = crates.windows(2).find(|pair| pair[0].model_identifier == pair[1].model_identifier) {
        return Err(format!(
            "crates {} and {} both declare model-identifier {:?}",
            pair[0].crate_name, pair[1].crate_name, pair[0].model_identifier
        ));
    }
    Ok(crates)
}

/// The FMU crates of the workspace at `root`.
pub fn fmu_crates(root: &Path) -> Result<Vec<FmuCrate>, String> {
    let crates = fmu_crates_of(workspace_members(root)?)?;
    if crates.is_empty() {
        return Err(format!(
            "no workspace member of {} declares {}",
            root.display(),
            fmi2_description::build::METADATA_TABLE
        ));
    }
    Ok(crates)
}

/// The crates named in `only` (by model identifier or crate name), all if it is empty;
/// a name that is no FMU crate is an error that lists the FMUs.
pub fn selected<'a>(crates: &'a [FmuCrate], only: &[String]) -> Result<Vec<&'a FmuCrate>, String> {
    let named = |c: &FmuCrate, name: &String| &c.model_identifier == name || &c.crate_name == name;
    if let Some(unknown) = only.iter().find(|name| !crates.iter().any(|c| named(c, name))) {
        let known: Vec<&str> = crates.iter().map(|c| c.model_identifier.as_str()).collect();
        return Err(format!("{unknown} is no FMU of this workspace (FMUs: {})", known.join(", ")));
    }
    Ok(crates.iter().filter(|c| only.is_empty() || only.iter().any(|name| named(c, name))).collect())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn root() -> PathBuf {
        Path::new(env!("CARGO_MANIFEST_DIR")).parent().unwrap().to_path_buf()
    }

    #[test]
    fn the_fmu_crates_are_the_members_that_declare_a_model() {
        let crates = fmu_crates(&root()).unwrap();
        let found: Vec<(&str, &str)> =
            crates.iter().map(|c| (c.crate_name.as_str(), c.model_identifier.as_str())).collect();
        for expected in [("fmu-autopilot", "LadrcAutopilot"), ("fmu-ship", "NomotoShip"), ("fmu-pid-autopilot", "PidAutopilot")] {
            assert!(found.contains(&expected), "{expected:?} not in {found:?}");
        }
        assert!(!found.iter().any(|(name, _)| *name == "build-fmu" || *name == "fmi2-export"), "{found:?}");
        for c in &crates {
            assert!(c.documentation_path().is_file(), "{} has no documentation.html", c.crate_name);
            assert!(fmi2_description::declaration::template(&root(), &c.model_identifier).is_ok());
        }
    }

    #[test]
    fn two_crates_with_one_identifier_are_refused() {
        let folder = std::env::temp_dir().join(format!("build-fmu-workspace-test-{}", std::process::id()));
        std::fs::create_dir_all(&folder).unwrap();
        let manifest = folder.join("Cargo.toml");
        std::fs::write(&manifest, "[package.metadata.fmu]\nmodel-identifier = \"Same\"\n").unwrap();
        let members = vec![("a".to_string(), manifest.clone()), ("b".to_string(), manifest.clone())];
        let error = fmu_crates_of(members).unwrap_err();
        assert!(error.contains("Same") && error.contains(" a ") && error.contains(" b "), "{error}");
        std::fs::write(&manifest, "[package]\nname = \"plain\"\n").unwrap();
        assert!(fmu_crates_of(vec![("plain".to_string(), manifest)]).unwrap().is_empty());
        std::fs::remove_dir_all(&folder).unwrap();
    }

    #[test]
    fn a_build_selects_fmus_by_model_or_crate_name() {
        let crate_of = |name: &str, id: &str| FmuCrate {
            crate_name: name.into(),
            model_identifier: id.into(),
            directory: PathBuf::from(name),
        };
        let crates = [crate_of("fmu-a", "Alpha"), crate_of("fmu-b", "Beta"), crate_of("fmu-c", "Gamma")];
        let names = |only: &[&str]| -> Vec<String> {
            let only: Vec<String> = only.iter().map(|s| s.to_string()).collect();
            selected(&crates, &only).unwrap().iter().map(|c| c.model_identifier.clone()).collect()
        };
        assert_eq!(names(&[]), ["Alpha", "Beta", "Gamma"]);
        assert_eq!(names(&["Beta"]), ["Beta"]);
        assert_eq!(names(&["fmu-c", "Alpha"]), ["Alpha", "Gamma"]);
        let error = selected(&crates, &["Delta".to_string()]).unwrap_err();
        assert_eq!(error, "Delta is no FMU of this workspace (FMUs: Alpha, Beta, Gamma)");
    }
}
