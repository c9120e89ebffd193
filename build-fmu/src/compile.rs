//! Compiling an FMU crate as a release-mode shared library with the running toolchain.

use std::path::{Path, PathBuf};
use std::process::Command;

/// File name of a cdylib on the platform we build for.
pub fn library_file_name(crate_name: &str) -> String {
    let stem = crate_name.replace('-', "_");
    if cfg!(target_os = "windows") {
        format!("{stem}.dll")
    } else if cfg!(target_os = "macos") {
        format!("lib{stem}.dylib")
    } else {
        format!("lib{stem}.so")
    }
}

/// `cargo build --release -p <crate> --lib`; returns the path of the library.
pub fn build_shared_library(root: &Path, crate_name: &str) -> Result<PathBuf, String> {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".to_string());
    println!("build-fmu: compiling {crate_name} (release)");
    let status = Command::new(&cargo)
        .current_dir(root)
        .args(["build", "--release", "--lib", "-p", crate_name])
        .status()
        .map_err(|e| format!("cannot run {cargo}: {e}"))?;
    if !status.success() {
        return Err(format!("cargo build of {crate_name} failed ({status})"));
    }
    let target_dir = std::env::var_os("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| root.join("target"));
    let library = target_dir.join("release").join(library_file_name(crate_name));
    if !library.is_file() {
        return Err(format!("cargo built {crate_name} but {} is missing", library.display()));
    }
    Ok(library)
}
