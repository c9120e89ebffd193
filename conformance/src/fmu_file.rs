//! The FMUs of this workspace for the tests: the packaged ones of `target/fmu` (FMI 2.0,
//! loaded by `fmi2-host`) and `target/fmu/fmi3` (FMI 3.0, [`LoadedFmu3`]), refused when
//! older than their sources, and NomotoShip linked in.

use crate::fmi3_host::fmi3_archive_of;
pub use crate::fmi3_host::LoadedFmu3;
use fmi2_description::ModelDescription;
pub use fmi2_host::LoadedFmu;
use fmi2_host::Fmi2Api;
use std::path::{Path, PathBuf};
use std::sync::Arc;

/// The workspace root (this crate lives one level below it).
pub fn workspace_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).parent().expect("workspace root").to_path_buf()
}

/// `target/fmu/<model_identifier>.fmu`, if `build-fmu` has made it.
pub fn packaged_fmu(model_identifier: &str) -> Option<PathBuf> {
    let target = std::env::var_os("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| workspace_root().join("target"));
    packaged_in(&target, model_identifier)
}

/// `<target>/fmu/<model_identifier>.fmu`, if it is a file.
fn packaged_in(target: &Path, model_identifier: &str) -> Option<PathBuf> {
    let path = target.join("fmu").join(format!("{model_identifier}.fmu"));
    path.is_file().then_some(path)
}

/// Whether this is a CI run: `CI` set and not empty.
pub fn under_ci() -> bool {
    is_ci(std::env::var_os("CI"))
}

/// Whether the `CI` variable (its value given) means a CI run: set and not empty.
fn is_ci(value: Option<std::ffi::OsString>) -> bool {
    value.is_some_and(|v| !v.is_empty())
}

/// What [`Packaged::fresh`] does with the FMU archive `archive` (its path below
/// `target/fmu`) found at `path` (`None`: not built), `stale` why it is older than its
/// sources (if it is): the path to load; or, when it is missing or stale, `Ok(None)` (a
/// skip, with the line saying why) or, under CI, the failure's message.
fn choice(archive: &str, path: Option<PathBuf>, stale: Option<String>, ci: bool) -> Result<Option<PathBuf>, String> {
    let reason = match (path, stale) {
        (Some(path), None) => return Ok(Some(path)),
        (None, _) => format!("target/fmu/{archive} is not built"),
        (Some(_), Some(reason)) => reason,
    };
    let fix = "run `cargo run --release -p build-fmu` first";
    if ci {
        return Err(format!("{reason}: {fix} (CI is set, so this is a failure, not a skip)"));
    }
    eprintln!("SKIPPED: {reason}: {fix}");
    Ok(None)
}

/// The packaged FMUs of this workspace, loaded (`LoadedFmu::fresh("NomotoShip")`).
pub trait Packaged: Sized {
    /// `target/fmu/<model_identifier>.fmu`, loaded; `None` if it is not built.
    fn packaged(model_identifier: &str) -> Option<Result<Self, String>>;

    /// The packaged FMU, loaded, if it is there and fresh (see [`stale_reason`]). When it
    /// is missing or stale: under CI (`CI` set) a panic, so the test fails instead of
    /// testing nothing or an old build (issue 14); elsewhere `None` after a line saying
    /// why the test is skipped. A file that does not load is always a panic.
    fn fresh(model_identifier: &str) -> Option<Self>;
}

impl Packaged for LoadedFmu {
    fn packaged(model_identifier: &str) -> Option<Result<LoadedFmu, String>> {
        packaged_fmu(model_identifier).map(|p| LoadedFmu::open(&p))
    }

    fn fresh(model_identifier: &str) -> Option<LoadedFmu> {
        let path = packaged_fmu(model_identifier);
        let stale = path.as_deref().and_then(|path| stale_reason(model_identifier, path));
        match choice(&format!("{model_identifier}.fmu"), path, stale, under_ci()) {
            Ok(Some(path)) => Some(LoadedFmu::open(&path).unwrap_or_else(|e| panic!("load {}: {e}", path.display()))),
            Ok(None) => None,
            Err(failure) => panic!("{failure}"),
        }
    }
}

impl Packaged for LoadedFmu3 {
    /// `target/fmu/fmi3/<model_identifier>.fmu` with the variables of
    /// `target/fmu/<model_identifier>.fmu` (build-fmu writes both).
    fn packaged(model_identifier: &str) -> Option<Result<LoadedFmu3, String>> {
        let fmi2 = packaged_fmu(model_identifier)?;
        let fmi3 = fmi3_archive_of(&fmi2);
        fmi3.is_file().then(|| LoadedFmu3::open(&fmi3, &fmi2))
    }

    fn fresh(model_identifier: &str) -> Option<LoadedFmu3> {
        let fmi2 = packaged_fmu(model_identifier);
        let path = fmi2.as_deref().map(fmi3_archive_of).filter(|p| p.is_file());
        let stale = path.as_deref().and_then(|path| stale_reason(model_identifier, path));
        match choice(&format!("fmi3/{model_identifier}.fmu"), path, stale, under_ci()) {
            Ok(Some(path)) => Some(
                LoadedFmu3::open(&path, fmi2.as_deref().expect("beside the FMI 2.0 archive"))
                    .unwrap_or_else(|e| panic!("load {}: {e}", path.display())),
            ),
            Ok(None) => None,
            Err(failure) => panic!("{failure}"),
        }
    }
}

/// The FMU crates of the workspace (model identifier, folder): the folders below the
/// root whose `Cargo.toml` declares a model identifier in its `[package.metadata.fmu]`
/// table (the declaration build-fmu reads too; build-fmu takes the members from
/// `cargo metadata` and refuses two crates with one identifier), sorted by folder.
fn fmu_crates(root: &Path) -> Vec<(String, PathBuf)> {
    let mut folders: Vec<PathBuf> = match std::fs::read_dir(root) {
        Ok(entries) => entries.flatten().map(|entry| entry.path()).collect(),
        Err(_) => Vec::new(),
    };
    folders.sort();
    folders
        .into_iter()
        .filter_map(|folder| {
            let manifest = std::fs::read_to_string(folder.join("Cargo.toml")).ok()?;
            let declared = fmi2_description::build::declared_model_identifier(&manifest).ok().flatten()?;
            Some((declared, folder))
        })
        .collect()
}

/// The model identifiers of the workspace's FMU crates.
pub fn model_identifiers() -> Vec<String> {
    fmu_crates(&workspace_root()).into_iter().map(|(identifier, _)| identifier).collect()
}

/// The folder of the workspace crate that declares `model_identifier`, if one does.
fn crate_of(root: &Path, model_identifier: &str) -> Option<PathBuf> {
    fmu_crates(root).into_iter().find(|(declared, _)| declared == model_identifier).map(|(_, folder)| folder)
}

/// The lines of the `[table]` of a manifest.
fn table<'a>(manifest: &'a str, table: &str) -> Vec<&'a str> {
    let mut inside = false;
    let mut lines = Vec::new();
    for line in manifest.lines().map(str::trim) {
        if line.starts_with('[') {
            inside = line == format!("[{table}]");
        } else if inside && !line.is_empty() && !line.starts_with('#') {
            lines.push(line);
        }
    }
    lines
}

/// The folder of a `path = "..."` in a dependency line, relative to `base`.
fn path_in(line: &str, base: &Path) -> Option<PathBuf> {
    let (_, rest) = line.split_once("path = \"")?;
    Some(base.join(rest.split('"').next()?))
}

/// `crate_folder` and the workspace crates it is built from: its `[dependencies]` and
/// `[build-dependencies]` that are paths (their own or through
/// `[workspace.dependencies]`), and theirs.
fn crates_built_from(root: &Path, crate_folder: &Path) -> Vec<PathBuf> {
    let workspace = std::fs::read_to_string(root.join("Cargo.toml")).unwrap_or_default();
    let by_name: Vec<(&str, PathBuf)> = table(&workspace, "workspace.dependencies")
        .into_iter()
        .filter_map(|line| Some((line.split(['=', '.']).next()?.trim(), path_in(line, root)?)))
        .collect();
    let mut found = vec![crate_folder.canonicalize().unwrap_or_else(|_| crate_folder.to_path_buf())];
    let mut next = 0;
    while next < found.len() {
        let manifest = std::fs::read_to_string(found[next].join("Cargo.toml")).unwrap_or_default();
        for line in [table(&manifest, "dependencies"), table(&manifest, "build-dependencies")].concat() {
            let name = line.split(['=', '.']).next().unwrap_or_default().trim();
            let folder = path_in(line, &found[next])
                .or_else(|| by_name.iter().find(|(n, _)| *n == name).map(|(_, folder)| folder.clone()));
            if let Some(folder) = folder {
                let folder = folder.canonicalize().unwrap_or(folder);
                if !found.contains(&folder) {
                    found.push(folder);
                }
            }
        }
        next += 1;
    }
    found
}

/// The newest modification time of the files under `path` (a file or a folder).
fn newest(path: &Path) -> Option<std::time::SystemTime> {
    let metadata = std::fs::metadata(path).ok()?;
    if metadata.is_file() {
        return metadata.modified().ok();
    }
    std::fs::read_dir(path).ok()?.flatten().filter_map(|entry| newest(&entry.path())).max()
}

/// What the FMU of `model_identifier`, whose crate is `crate_folder`, is built from:
/// its declaration and the shared parts, the documentation fragment build-fmu packs, and the sources,
/// build script and manifest of its crate and of every workspace crate that crate is
/// built from (`crates_built_from`). (Not the release library in target/: `cargo test
/// --workspace` may relink it after build-fmu with other unified features, which would
/// make a fresh FMU look stale.)
fn sources(root: &Path, crate_folder: &Path, model_identifier: &str) -> Vec<PathBuf> {
    let mut sources = vec![
        fmi2_description::build::template_path(root, model_identifier),
        fmi2_description::declaration::parts_path(root),
        crate_folder.join("documentation.html"),
    ];
    for folder in crates_built_from(root, crate_folder) {
        sources.extend([folder.join("src"), folder.join("build.rs"), folder.join("Cargo.toml")]);
    }
    sources
}

/// Why the FMU at `fmu` is not to be tested as the build of `model_identifier`, if it
/// is not: no crate of the workspace declares that identifier, or the FMU is older
/// than one of its [`sources`].
pub fn stale_reason(model_identifier: &str, fmu: &Path) -> Option<String> {
    let built = std::fs::metadata(fmu).and_then(|m| m.modified()).ok()?;
    let root = workspace_root();
    let Some(crate_folder) = crate_of(&root, model_identifier) else {
        return Some(format!("no crate of the workspace declares model-identifier {model_identifier}"));
    };
    sources(&root, &crate_folder, model_identifier).iter().find_map(|source| {
        let changed = newest(source)?;
        (changed > built).then(|| format!("{} is older than {}", fmu.display(), source.display()))
    })
}

/// NomotoShip linked into this process through FMI 3.0: its `fmi3*` functions and its
/// variables (FMI 2.0 value references, see [`crate::fmi3_host`]).
pub fn linked_ship3() -> (crate::fmi3_host::Fmi3Api, Arc<ModelDescription>) {
    let description = fmi2_export::description_of::<fmu_ship::Ship>().expect("NomotoShip model description");
    (crate::linked_fmi3_api!(fmu_ship::fmi3_functions), Arc::new(description))
}

/// NomotoShip linked into this process (its exported functions, the same code as the
/// shared library inside NomotoShip.fmu) and its model description (GUID as packaged).
pub fn linked_ship() -> (Fmi2Api, Arc<ModelDescription>) {
    let description = fmi2_export::description_of::<fmu_ship::Ship>().expect("NomotoShip model description");
    (fmi2_host::linked_fmi2_api!(fmu_ship::fmi2_functions), Arc::new(description))
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::time::{Duration, SystemTime};

    fn root() -> PathBuf {
        workspace_root().canonicalize().unwrap()
    }

    fn names(folders: &[PathBuf]) -> Vec<String> {
        let mut names: Vec<String> =
            folders.iter().map(|f| f.file_name().unwrap().to_string_lossy().into_owned()).collect();
        names.sort();
        names
    }

    /// Every FMU crate is found by the identifier it declares, not from a list.
    #[test]
    fn each_fmu_is_found_in_the_crate_that_declares_it() {
        for (identifier, folder) in [
            ("NomotoShip", "fmu-ship"),
            ("Kvlcc2Ship", "fmu-kvlcc2"),
            ("LadrcAutopilot", "fmu-autopilot"),
            ("PidAutopilot", "fmu-pid-autopilot"),
        ] {
            assert_eq!(crate_of(&root(), identifier), Some(root().join(folder)), "{identifier}");
        }
        assert_eq!(crate_of(&root(), "NoSuchModel"), None);
        // Every crate the workspace has, in the order of its folder (a new FMU crate
        // joins by itself, so the test names only those it knows).
        let found = model_identifiers();
        let folders: Vec<_> = found.iter().map(|id| crate_of(&root(), id).expect("found by its identifier")).collect();
        assert!(folders.windows(2).all(|w| w[0] < w[1]), "by folder: {found:?}");
        for known in ["LadrcAutopilot", "Kvlcc2Ship", "PidAutopilot", "NomotoShip"] {
            assert!(found.iter().any(|id| id == known), "{known} in {found:?}");
        }
    }

    /// The crates an FMU is built from, through the workspace's path dependencies and
    /// theirs, build dependencies included; nothing it does not link.
    #[test]
    fn an_fmu_is_built_from_its_crate_and_the_crates_it_links() {
        let built_from = |folder: &str| names(&crates_built_from(&root(), &root().join(folder)));
        let shared = ["fmi2-description", "fmi2-export", "fmi2-sys", "fmi3-description", "fmi3-export", "fmi3-sys", "heading-control"];
        let with = |own: &[&str]| {
            let mut all: Vec<String> = shared.iter().chain(own).map(|s| s.to_string()).collect();
            all.sort();
            all
        };
        assert_eq!(built_from("fmu-ship"), with(&["fmu-ship", "ship-waves"]));
        assert_eq!(built_from("fmu-kvlcc2"), with(&["fmu-kvlcc2", "ship-waves"]));
        assert_eq!(built_from("fmu-autopilot"), with(&["fmu-autopilot"]));
        // A crate's own `path = ".."` dependencies count as well.
        assert!(built_from("conformance").contains(&"fmu-ship".to_string()));
        // An FMU's sources: its description and documentation, and each crate's.
        let kvlcc2 = sources(&root(), &root().join("fmu-kvlcc2"), "Kvlcc2Ship");
        for source in ["model-descriptions/Kvlcc2Ship.xml", "model-descriptions/parts", "fmu-kvlcc2/documentation.html", "ship-waves/src", "fmi2-sys/Cargo.toml"] {
            assert!(kvlcc2.contains(&root().join(source)), "{source} not among {kvlcc2:?}");
        }
    }

    #[test]
    fn a_manifest_table_is_its_lines_up_to_the_next() {
        let manifest = "[package]\nname = \"x\"\n\n[dependencies]\n# a comment\na.workspace = true\nb = { path = \"../b\" }\n[dev-dependencies]\nc = \"1\"\n";
        assert_eq!(table(manifest, "dependencies"), ["a.workspace = true", "b = { path = \"../b\" }"]);
        assert_eq!(table(manifest, "dev-dependencies"), ["c = \"1\""]);
        assert_eq!(path_in("b = { path = \"../b\" }", Path::new("/w/x")), Some(PathBuf::from("/w/x/../b")));
        assert_eq!(path_in("c = \"1\"", Path::new("/w")), None);
    }

    #[test]
    fn an_fmu_is_found_in_the_fmu_folder_of_the_target() {
        let target = std::env::temp_dir().join(format!("fmu-file-target-{}", std::process::id()));
        std::fs::create_dir_all(target.join("fmu")).unwrap();
        std::fs::write(target.join("fmu/Alpha.fmu"), b"zip").unwrap();
        assert_eq!(packaged_in(&target, "Alpha"), Some(target.join("fmu/Alpha.fmu")));
        assert_eq!(packaged_in(&target, "Beta"), None);
        std::fs::remove_dir_all(&target).unwrap();
        assert_eq!(packaged_fmu("NoSuchModel"), None);
    }

    /// A fresh FMU is loaded; a missing or stale one is skipped, or under CI a failure
    /// naming why; CI set to nothing is not CI.
    #[test]
    fn a_missing_or_stale_fmu_is_a_skip_or_under_ci_a_failure() {
        let path = PathBuf::from("/t/fmu/Alpha.fmu");
        let stale = || Some("it is older than x".to_string());
        for ci in [false, true] {
            assert_eq!(choice("Alpha.fmu", Some(path.clone()), None, ci), Ok(Some(path.clone())));
        }
        assert_eq!(choice("Alpha.fmu", None, None, false), Ok(None));
        assert_eq!(choice("Alpha.fmu", Some(path.clone()), stale(), false), Ok(None));
        let missing = choice("Alpha.fmu", None, None, true).unwrap_err();
        assert!(missing.starts_with("target/fmu/Alpha.fmu is not built: run `cargo run") && missing.contains("CI is set"), "{missing}");
        let old = choice("Alpha.fmu", Some(path), stale(), true).unwrap_err();
        assert!(old.starts_with("it is older than x: run") && old.contains("CI is set"), "{old}");
        assert!(is_ci(Some("true".into())) && is_ci(Some("1".into())));
        assert!(!is_ci(Some("".into())) && !is_ci(None));
    }

    /// The newest file of a folder tree, however deep.
    #[test]
    fn the_newest_file_of_a_tree_is_found() {
        let dir = std::env::temp_dir().join(format!("fmu-file-newest-{}", std::process::id()));
        std::fs::create_dir_all(dir.join("a/b")).unwrap();
        let at = |path: &Path, seconds: u64| {
            let file = std::fs::File::create(path).unwrap();
            file.set_modified(SystemTime::UNIX_EPOCH + Duration::from_secs(seconds)).unwrap();
        };
        at(&dir.join("x"), 1_000);
        at(&dir.join("a/y"), 3_000);
        at(&dir.join("a/b/z"), 2_000);
        assert_eq!(newest(&dir), Some(SystemTime::UNIX_EPOCH + Duration::from_secs(3_000)));
        assert_eq!(newest(&dir.join("a/b")), Some(SystemTime::UNIX_EPOCH + Duration::from_secs(2_000)));
        assert_eq!(newest(&dir.join("missing")), None);
        std::fs::remove_dir_all(&dir).unwrap();
    }

    /// An FMU file newer than every source is fresh; one from 1970 is older than its
    /// sources; an identifier no crate declares is never fresh.
    #[test]
    fn an_fmu_is_stale_when_a_source_is_newer_or_no_crate_declares_it() {
        let fmu = std::env::temp_dir().join(format!("fmu-file-stale-{}.fmu", std::process::id()));
        let file = std::fs::File::create(&fmu).unwrap();
        file.set_modified(SystemTime::now() + Duration::from_secs(3600)).unwrap();
        assert_eq!(stale_reason("Kvlcc2Ship", &fmu), None);
        // Built in the same instant as its newest source: fresh.
        let root = root();
        let newest_source = sources(&root, &root.join("fmu-kvlcc2"), "Kvlcc2Ship")
            .iter()
            .filter_map(|source| newest(source))
            .max()
            .unwrap();
        file.set_modified(newest_source).unwrap();
        assert_eq!(stale_reason("Kvlcc2Ship", &fmu), None);
        file.set_modified(SystemTime::UNIX_EPOCH + Duration::from_secs(1)).unwrap();
        let reason = stale_reason("Kvlcc2Ship", &fmu).unwrap();
        assert!(reason.contains("is older than") && reason.contains(&fmu.display().to_string()), "{reason}");
        let reason = stale_reason("NoSuchModel", &fmu).unwrap();
        assert!(reason.contains("declares model-identifier NoSuchModel"), "{reason}");
        std::fs::remove_file(&fmu).unwrap();
        assert_eq!(stale_reason("Kvlcc2Ship", &fmu), None, "no file: nothing to call stale");
    }
}
