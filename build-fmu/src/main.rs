//! `cargo run --release -p build-fmu`: compiles every FMU crate of the workspace as a
//! shared library, packages `target/fmu/<modelIdentifier>.fmu` (model description with
//! GUID, tool and date filled in, binary under the FMI platform folder, HTML
//! documentation), then loads the binary from the archive and runs it once; any
//! failure exits non-zero with a message that says what went wrong.

mod check;
mod compile;
mod documentation;
mod package;
mod timestamp;

use std::path::{Path, PathBuf};
use std::process::ExitCode;

/// The FMU crates of the workspace and the model each one exports.
pub const FMUS: [(&str, &str); 2] = [("fmu-ship", "NomotoShip"), ("fmu-autopilot", "LadrcAutopilot")];

fn workspace_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).parent().expect("workspace root").to_path_buf()
}

fn run() -> Result<(), String> {
    let root = workspace_root();
    let out_dir = root.join("target").join("fmu");
    std::fs::create_dir_all(&out_dir).map_err(|e| format!("cannot create {}: {e}", out_dir.display()))?;
    let only: Vec<String> = std::env::args().skip(1).collect();
    for (crate_name, model_identifier) in FMUS {
        if !only.is_empty() && !only.iter().any(|o| o == model_identifier || o == crate_name) {
            continue;
        }
        let library = compile::build_shared_library(&root, crate_name)?;
        let template_path = root.join("model-descriptions").join(format!("{model_identifier}.xml"));
        let template = std::fs::read_to_string(&template_path)
            .map_err(|e| format!("cannot read {}: {e}", template_path.display()))?;
        let fmu_path = out_dir.join(format!("{model_identifier}.fmu"));
        let xml = package::write_fmu(&template, model_identifier, &library, &fmu_path)?;
        check::check_fmu(&fmu_path, &xml, model_identifier)?;
        println!("build-fmu: {} ok", fmu_path.display());
    }
    Ok(())
}

fn main() -> ExitCode {
    match run() {
        Ok(()) => ExitCode::SUCCESS,
        Err(message) => {
            eprintln!("build-fmu: error: {message}");
            ExitCode::FAILURE
        }
    }
}
