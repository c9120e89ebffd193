//! The FMUs of this workspace for the tests: the packaged ones of `target/fmu`, loaded
//! by `fmi2-host` and refused when older than their sources, and NomotoShip linked in.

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
    let path = target.join("fmu").join(format!("{model_identifier}.fmu"));
    path.is_file().then_some(path)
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
        let reason = match packaged_fmu(model_identifier) {
            None => format!("target/fmu/{model_identifier}.fmu is not built"),
            Some(path) => match stale_reason(model_identifier, &path) {
                None => return Some(LoadedFmu::open(&path).unwrap_or_else(|e| panic!("load {}: {e}", path.display()))),
                Some(reason) => reason,
            },
        };
        let fix = "run `cargo run --release -p build-fmu` first";
        if std::env::var_os("CI").is_some_and(|v| !v.is_empty()) {
            panic!("{reason}: {fix} (CI is set, so this is a failure, not a skip)");
        }
        eprintln!("SKIPPED: {reason}: {fix}");
        None
    }
}

/// The crate that builds the FMU of `model_identifier`.
fn crate_of(model_identifier: &str) -> Option<&'static str> {
    Some(match model_identifier {
        "NomotoShip" => "fmu-ship",
        "LadrcAutopilot" => "fmu-autopilot",
        "PidAutopilot" => "fmu-pid-autopilot",
        _ => return None,
    })
}

/// The newest modification time of the files under `path` (a file or a folder).
fn newest(path: &Path) -> Option<std::time::SystemTime> {
    let metadata = std::fs::metadata(path).ok()?;
    if metadata.is_file() {
        return metadata.modified().ok();
    }
    std::fs::read_dir(path).ok()?.flatten().filter_map(|entry| newest(&entry.path())).max()
}

/// Why the FMU at `fmu` is older than what it is built from, if it is: the sources of
/// its crate and of the crates it links (fmi2-export, fmi2-sys, fmi2-description,
/// heading-control) and its model description. (Not the release library in target/:
/// `cargo test --workspace` may relink it after build-fmu with other unified features,
/// which would make a fresh FMU look stale.)
pub fn stale_reason(model_identifier: &str, fmu: &Path) -> Option<String> {
    let built = std::fs::metadata(fmu).and_then(|m| m.modified()).ok()?;
    let root = workspace_root();
    let crate_name = crate_of(model_identifier)?;
    let sources = [
        root.join(crate_name).join("src"),
        root.join(crate_name).join("build.rs"),
        root.join(crate_name).join("Cargo.toml"),
        root.join("model-descriptions").join(format!("{model_identifier}.xml")),
        root.join("fmi2-export").join("src"),
        root.join("fmi2-sys").join("src"),
        root.join("fmi2-description").join("src"),
        root.join("heading-control").join("src"),
    ];
    sources.iter().find_map(|source| {
        let changed = newest(source)?;
        (changed > built).then(|| format!("{} is older than {}", fmu.display(), source.display()))
    })
}

/// NomotoShip linked into this process (its exported functions, the same code as the
/// shared library inside NomotoShip.fmu) and its model description (GUID as packaged).
pub fn linked_ship() -> (Fmi2Api, Arc<ModelDescription>) {
    let description = fmi2_export::description_of::<fmu_ship::Ship>().expect("NomotoShip model description");
    (fmi2_host::linked_fmi2_api!(fmu_ship::fmi2_functions), Arc::new(description))
}
