//! `cargo run --release -p build-fmu [-- --platform win64] [FMU ...]`: compiles every
//! FMU crate of the workspace (every member with a `[package.metadata.fmu]` table, see
//! `workspace`) as a shared library for this machine's platform and for
//! every platform it can cross-compile to here (win64, when the Rust target
//! x86_64-pc-windows-gnu and the mingw-w64 linker are installed; otherwise it says so in
//! one line and goes on), packages `target/fmu/<modelIdentifier>.fmu` (model
//! description with GUID, tool and date filled in, one binary under each FMI platform
//! folder, HTML documentation), then loads this machine's binary from the archive and
//! runs it once; any failure exits non-zero with a message that says what went wrong.
//! Beside each FMI 2.0 archive it writes the FMI 3.0 one of the same FMU,
//! `target/fmu/fmi3/<modelIdentifier>.fmu`, from the same binary (`fmi3`), and checks it
//! (`fmi3_check`).
//! `--platform NAME` (repeatable) makes a platform that cannot be built an error. Then
//! it writes the system files of the heading control system in the paper's scenario
//! (NomotoShip, two GyroCompass instances and LadrcAutopilot; PidAutopilot and
//! Kvlcc2Ship are packaged beside them but are not part of that system):
//! `HeadingControl.ssp` (SSP 1.0) and the OSP folder `HeadingControl/` (crate `system-files`).

mod check;
mod compile;
mod documentation;
mod fmi3;
mod fmi3_check;
mod package;
mod pe;
mod timestamp;
mod workspace;

use std::path::{Path, PathBuf};
use std::process::ExitCode;

fn workspace_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).parent().expect("workspace root").to_path_buf()
}

/// The command line: FMU names or crate names to build (all if none), and the
/// platforms that must be in the build.
struct Arguments {
    only: Vec<String>,
    required_platforms: Vec<String>,
}

impl Arguments {
    fn parse(mut arguments: impl Iterator<Item = String>) -> Result<Arguments, String> {
        let mut parsed = Arguments { only: Vec::new(), required_platforms: Vec::new() };
        while let Some(argument) = arguments.next() {
            if argument == "--platform" {
                let name = arguments.next().ok_or("--platform needs a platform folder name, such as win64")?;
                parsed.required_platforms.push(name);
            } else if let Some(name) = argument.strip_prefix("--platform=") {
                parsed.required_platforms.push(name.to_string());
            } else if argument.starts_with('-') {
                return Err(format!("unknown option {argument} (options: --platform NAME)"));
            } else {
                parsed.only.push(argument);
            }
        }
        Ok(parsed)
    }
}

fn run() -> Result<(), String> {
    let root = workspace_root();
    let out_dir = root.join("target").join("fmu");
    std::fs::create_dir_all(&out_dir).map_err(|e| format!("cannot create {}: {e}", out_dir.display()))?;
    let arguments = Arguments::parse(std::env::args().skip(1))?;
    let platforms = compile::platforms_to_build(&root, &arguments.required_platforms)?;
    let only = &arguments.only;
    let fmu_crates = workspace::fmu_crates(&root)?;
    for fmu_crate in workspace::selected(&fmu_crates, only)? {
        let (crate_name, model_identifier) = (fmu_crate.crate_name.as_str(), fmu_crate.model_identifier.as_str());
        let libraries = platforms
            .iter()
            .map(|platform| Ok((*platform, compile::build_shared_library(&root, crate_name, platform)?)))
            .collect::<Result<Vec<_>, String>>()?;
        let template = fmi2_description::declaration::template(&root, model_identifier)?;
        let fmu_path = out_dir.join(format!("{model_identifier}.fmu"));
        let notes_path = fmu_crate.documentation_path();
        let notes = std::fs::read_to_string(&notes_path)
            .map_err(|e| format!("cannot read {}: {e}", notes_path.display()))?;
        package::write_fmu(&template, &notes, model_identifier, &libraries, &fmu_path)?;
        check::check_fmu(&fmu_path, model_identifier, &platforms)?;
        let folders: Vec<&str> = platforms.iter().map(|p| p.folder).collect();
        println!("build-fmu: {} ok ({})", fmu_path.display(), folders.join(", "));
        let fmi3_path = fmi3::write_fmu(&out_dir, &template, &notes, model_identifier, &libraries)?;
        fmi3_check::check_fmu(&fmi3_path, model_identifier, &platforms)?;
        println!("build-fmu: {} ok (FMI 3.0)", fmi3_path.display());
    }
    let tool = format!("build-fmu {} (Rust)", env!("CARGO_PKG_VERSION"));
    for written in system_files::write_system_files(&out_dir, &tool)? {
        println!("build-fmu: {} ok", written.display());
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
