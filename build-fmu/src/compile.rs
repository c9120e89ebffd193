//! Compiling an FMU crate as a release-mode shared library, for the machine we build on
//! and, where its Rust target and linker are installed, for the other FMI platforms
//! that can be cross-compiled from here.

use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};

/// One FMI 2.0 platform of the archive: its `binaries/` folder and how to build for it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Platform {
    /// The FMI 2.0 platform folder: `linux64`, `win64`, ...
    pub folder: &'static str,
    /// The Rust target to cross-compile for; `None` for the machine we build on.
    pub target: Option<&'static str>,
    /// `windows`, `macos` or `linux`: decides the library's file name.
    pub os: &'static str,
}

/// What a platform that can be cross-compiled from here needs.
struct CrossPlatform {
    platform: Platform,
    /// The linker cargo uses for the target unless `CARGO_TARGET_<TRIPLE>_LINKER` says otherwise.
    linker: &'static str,
    /// The commands that install the target and the linker (on Debian/Ubuntu).
    install: [&'static str; 2],
}

const CROSS_PLATFORMS: [CrossPlatform; 1] = [CrossPlatform {
    platform: Platform { folder: "win64", target: Some("x86_64-pc-windows-gnu"), os: "windows" },
    linker: "x86_64-w64-mingw32-gcc",
    install: ["rustup target add x86_64-pc-windows-gnu", "apt-get install gcc-mingw-w64-x86-64"],
}];

/// Platforms FMI 2.0 names that no toolchain here can build, and why.
const UNBUILDABLE: [(&str, &str); 1] = [(
    "darwin64",
    "darwin64 cannot be built here: linking for macOS needs Apple's SDK; run `cargo run --release -p build-fmu` on a Mac (see docs/building.md)",
)];

/// The platform of the machine we build on.
pub fn host_platform() -> Result<Platform, String> {
    let folder = fmi2_host::platform_folder()?;
    let os = match std::env::consts::OS {
        "windows" => "windows",
        "macos" => "macos",
        _ => "linux",
    };
    Ok(Platform { folder, target: None, os })
}

impl Platform {
    /// File name of the crate's cdylib as cargo writes it.
    pub fn library_file_name(&self, crate_name: &str) -> String {
        let stem = crate_name.replace('-', "_");
        match self.os {
            "windows" => format!("{stem}.dll"),
            "macos" => format!("lib{stem}.dylib"),
            _ => format!("lib{stem}.so"),
        }
    }

    /// The shared-library extension FMI 2.0 expects on this platform.
    pub fn library_extension(&self) -> &'static str {
        fmi2_host::library_extension(self.os)
    }

    /// `binaries/<folder>/<modelIdentifier>.<extension>` inside the archive.
    pub fn archive_entry(&self, model_identifier: &str) -> String {
        format!("binaries/{}/{model_identifier}.{}", self.folder, self.library_extension())
    }
}

fn rustc() -> String {
    std::env::var("RUSTC").unwrap_or_else(|_| "rustc".to_string())
}

/// Whether the Rust standard library of `target` is installed.
fn has_rust_target(root: &Path, target: &str) -> bool {
    let output = Command::new(rustc())
        .current_dir(root)
        .args(["--print", "target-libdir", "--target", target])
        .stderr(Stdio::null())
        .output();
    let Ok(output) = output else { return false };
    if !output.status.success() {
        return false;
    }
    let libdir = PathBuf::from(String::from_utf8_lossy(&output.stdout).trim());
    std::fs::read_dir(&libdir)
        .map(|entries| entries.flatten().any(|e| e.file_name().to_string_lossy().starts_with("libstd-")))
        .unwrap_or(false)
}

fn linker_variable(target: &str) -> String {
    format!("CARGO_TARGET_{}_LINKER", target.to_uppercase().replace('-', "_"))
}

/// Whether the linker cargo would use for `target` runs.
fn has_linker(target: &str, default: &str) -> bool {
    let linker = std::env::var(linker_variable(target)).unwrap_or_else(|_| default.to_string());
    Command::new(linker)
        .arg("--version")
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .status()
        .is_ok_and(|s| s.success())
}

/// The platforms to build: the machine's own, then every cross platform that is
/// installed. A cross platform that is not installed is skipped with one line saying
/// how to add it, unless `required` names it: then, as for any required platform that
/// cannot be built, the result is an error.
pub fn platforms_to_build(root: &Path, required: &[String]) -> Result<Vec<Platform>, String> {
    let host = host_platform()?;
    let mut platforms = vec![host];
    for cross in CROSS_PLATFORMS.iter().filter(|c| c.platform.folder != host.folder) {
        let target = cross.platform.target.expect("a cross platform has a Rust target");
        let mut missing = Vec::new();
        if !has_rust_target(root, target) {
            missing.push(format!("the Rust target {target}"));
        }
        if !has_linker(target, cross.linker) {
            missing.push(format!("the linker {}", cross.linker));
        }
        if missing.is_empty() {
            platforms.push(cross.platform);
            continue;
        }
        let what = format!(
            "{} not built ({} not installed); add it with `{}` and `{}`",
            cross.platform.folder,
            missing.join(" and "),
            cross.install[0],
            cross.install[1]
        );
        if required.iter().any(|r| r == cross.platform.folder) {
            return Err(format!("--platform {}: {what}", cross.platform.folder));
        }
        println!("build-fmu: {what}");
    }
    for name in required {
        if platforms.iter().any(|p| p.folder == name) {
            continue;
        }
        if let Some((_, why)) = UNBUILDABLE.iter().find(|(folder, _)| folder == name) {
            return Err(format!("--platform {name}: {why}"));
        }
        let known: Vec<&str> = std::iter::once(host.folder).chain(CROSS_PLATFORMS.iter().map(|c| c.platform.folder)).collect();
        return Err(format!("--platform {name}: not a platform build-fmu builds here (it builds {})", known.join(", ")));
    }
    Ok(platforms)
}

/// `cargo build --release --lib -p <crate> [--target <triple>]`; returns the library.
pub fn build_shared_library(root: &Path, crate_name: &str, platform: &Platform) -> Result<PathBuf, String> {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".to_string());
    println!("build-fmu: compiling {crate_name} for {} (release)", platform.folder);
    let mut command = Command::new(&cargo);
    command.current_dir(root).args(["build", "--release", "--lib", "-p", crate_name]);
    if let Some(target) = platform.target {
        command.args(["--target", target]);
    }
    let status = command.status().map_err(|e| format!("cannot run {cargo}: {e}"))?;
    if !status.success() {
        return Err(format!("cargo build of {crate_name} for {} failed ({status})", platform.folder));
    }
    let target_dir = std::env::var_os("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| root.join("target"));
    let release = match platform.target {
        Some(target) => target_dir.join(target).join("release"),
        None => target_dir.join("release"),
    };
    let library = release.join(platform.library_file_name(crate_name));
    if !library.is_file() {
        return Err(format!("cargo built {crate_name} but {} is missing", library.display()));
    }
    Ok(library)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Where each platform's binary goes in the archive and what cargo names it.
    #[test]
    fn each_platform_names_its_binary_as_fmi_and_cargo_do() {
        let win64 = CROSS_PLATFORMS[0].platform;
        assert_eq!(win64.archive_entry("NomotoShip"), "binaries/win64/NomotoShip.dll");
        assert_eq!(win64.library_file_name("fmu-ship"), "fmu_ship.dll");
        let linux = Platform { folder: "linux64", target: None, os: "linux" };
        assert_eq!(linux.archive_entry("NomotoShip"), "binaries/linux64/NomotoShip.so");
        assert_eq!(linux.library_file_name("fmu-ship"), "libfmu_ship.so");
        let mac = Platform { folder: "darwin64", target: None, os: "macos" };
        assert_eq!(mac.archive_entry("NomotoShip"), "binaries/darwin64/NomotoShip.dylib");
        assert_eq!(mac.library_file_name("fmu-ship"), "libfmu_ship.dylib");
    }
}
