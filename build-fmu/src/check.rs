//! The check of a packaged FMU: unpack it and load the binary of the machine we build
//! on from the archive (`fmi2_host::LoadedFmu`), instantiate with the packaged GUID,
//! read every start value back in initialization mode, initialize, step, read every
//! variable, terminate, free. Any deviation, and any line the FMU logs, fails the build.
//! A cross-compiled Windows binary cannot be loaded here: it is checked to be an x86-64
//! DLL that exports every FMI 2.0 Co-Simulation function (tests/run.sh runs it under Wine).

use crate::compile::Platform;
use fmi2_description::{BaseType, StartValue};
use fmi2_host::{expect_ok, LoadedFmu, Slave, SYMBOLS};
use std::path::Path;

/// Checks the archive's binary of every platform in `platforms`: the one of this
/// machine by running it, a Windows one by its export table.
pub fn check_fmu(fmu_path: &Path, model_identifier: &str, platforms: &[Platform]) -> Result<(), String> {
    let host = crate::compile::host_platform()?;
    for platform in platforms.iter().filter(|p| **p != host) {
        let entry_name = platform.archive_entry(model_identifier);
        let bytes = fmi2_host::read_entry(fmu_path, &entry_name)?;
        if platform.os == "windows" {
            let exports = crate::pe::dll_exports_x86_64(&bytes).map_err(|e| format!("{entry_name}: {e}"))?;
            if let Some(missing) = SYMBOLS.iter().find(|s| !exports.iter().any(|e| e == *s)) {
                return Err(format!("{entry_name} does not export {missing}"));
            }
        }
    }
    let fmu = LoadedFmu::open(fmu_path)?;
    if fmu.api.version() != "2.0" {
        return Err("fmi2GetVersion is not \"2.0\"".into());
    }
    let mut slave = Slave::try_new(&fmu.api, &fmu.description, "build-fmu-check", false)
        .map_err(|e| format!("{model_identifier}: {e}"))?;
    let result = exercise(&mut slave);
    let lines: Vec<String> = slave.free().iter().map(ToString::to_string).collect();
    result.map_err(|e| format!("{model_identifier}: {e}; the FMU logged: {lines:?}"))?;
    if !lines.is_empty() {
        return Err(format!("{model_identifier} logged during a clean run: {lines:?}"));
    }
    Ok(())
}

/// What a read of the variable `name` gave (`what`: the function), against its start
/// value if it has one: each start value read back in initialization mode shows the
/// packaged XML and the binary agree.
fn start_value<T: PartialEq + std::fmt::Display>(
    got: Result<T, fmi2_host::ffi::fmi2Status>,
    start: Option<T>,
    what: &str,
    name: &str,
) -> Result<(), String> {
    let x = got.map_err(|status| format!("{what} of '{name}' returned {status:?}"))?;
    match start {
        Some(s) if x != s => Err(format!("'{name}' reads {x}, its start value is {s}")),
        _ => Ok(()),
    }
}

fn exercise(slave: &mut Slave) -> Result<(), String> {
    let description = slave.description.clone();
    expect_ok(slave.setup_experiment(0.0, None), "fmi2SetupExperiment")?;
    expect_ok(slave.enter_initialization_mode(), "fmi2EnterInitializationMode")?;
    for v in &description.variables {
        let (vr, name) = (v.value_reference, v.name.as_str());
        match (v.access_type(), &v.start) {
            (BaseType::Real, start) => {
                let start = if let Some(StartValue::Real(s)) = start { Some(*s) } else { None };
                start_value(slave.get_real(vr), start, "fmi2GetReal", name)?;
            }
            (BaseType::Integer, start) => {
                let start = if let Some(StartValue::Integer(s)) = start { Some(*s) } else { None };
                start_value(slave.get_integer(vr), start, "fmi2GetInteger", name)?;
            }
            (BaseType::Boolean, start) => {
                let start = if let Some(StartValue::Boolean(s)) = start { Some(*s) } else { None };
                start_value(slave.get_boolean(vr).map(|b| b != 0), start, "fmi2GetBoolean", name)?;
            }
            _ => {}
        }
    }
    expect_ok(slave.exit_initialization_mode(), "fmi2ExitInitializationMode")?;
    for k in 0..100 {
        expect_ok(slave.step(0.1), &format!("fmi2DoStep {k}"))?;
    }
    for v in description.variables.iter().filter(|v| v.access_type() == BaseType::Real) {
        let x = slave.get_real(v.value_reference).map_err(|s| format!("fmi2GetReal of '{}' returned {s:?}", v.name))?;
        if !x.is_finite() {
            return Err(format!("'{}' is {x} after 10 s", v.name));
        }
    }
    expect_ok(slave.terminate(), "fmi2Terminate")
}

#[cfg(test)]
mod tests {
    use super::{check_fmu, start_value};
    use fmi2_description::StartValue;
    use fmi2_host::ffi::fmi2Status::fmi2Error;
    use std::io::Write;
    use std::path::{Path, PathBuf};

    /// The packaged FMUs of target/fmu (tests/run.sh runs build-fmu before the tests);
    /// none there: a failure under CI (`CI` set), a skip elsewhere.
    fn packaged_fmus() -> Vec<PathBuf> {
        let folder = crate::workspace_root().join("target").join("fmu");
        let mut fmus: Vec<PathBuf> = std::fs::read_dir(&folder)
            .map(|entries| entries.flatten().map(|e| e.path()).filter(|p| p.extension().is_some_and(|e| e == "fmu")).collect())
            .unwrap_or_default();
        fmus.sort();
        if fmus.is_empty() {
            let reason = format!("no FMU in {}: run `cargo run --release -p build-fmu` first", folder.display());
            assert!(std::env::var_os("CI").is_none_or(|v| v.is_empty()), "{reason} (CI is set, so this is a failure)");
            eprintln!("SKIPPED: {reason}");
        }
        fmus
    }

    fn model_identifier(fmu: &Path) -> String {
        fmu.file_stem().unwrap().to_string_lossy().into_owned()
    }

    /// A copy of the archive `fmu` in a folder of its own whose modelDescription.xml has
    /// `edit` applied.
    fn edited(fmu: &Path, tag: &str, edit: impl Fn(&str) -> String) -> PathBuf {
        let folder = std::env::temp_dir().join(format!("build-fmu-check-{}-{tag}", std::process::id()));
        std::fs::create_dir_all(&folder).unwrap();
        let copy = folder.join(fmu.file_name().unwrap());
        let mut source = zip::ZipArchive::new(std::fs::File::open(fmu).unwrap()).unwrap();
        let mut target = zip::ZipWriter::new(std::fs::File::create(&copy).unwrap());
        for k in 0..source.len() {
            let mut entry = source.by_index(k).unwrap();
            let mut bytes = Vec::new();
            std::io::Read::read_to_end(&mut entry, &mut bytes).unwrap();
            if entry.name() == "modelDescription.xml" {
                bytes = edit(std::str::from_utf8(&bytes).unwrap()).into_bytes();
            }
            let stored = zip::write::SimpleFileOptions::default().compression_method(zip::CompressionMethod::Stored);
            target.start_file(entry.name(), stored).unwrap();
            target.write_all(&bytes).unwrap();
        }
        target.finish().unwrap();
        copy
    }

    /// `xml` with the start attribute of the variable `name` set to `start`.
    fn with_start(xml: &str, name: &str, start: &str) -> String {
        let at = xml.find(&format!("name=\"{name}\"")).unwrap();
        let value = at + xml[at..].find("start=\"").unwrap() + "start=\"".len();
        let end = value + xml[value..].find('"').unwrap();
        format!("{}{start}{}", &xml[..value], &xml[end..])
    }

    #[test]
    fn every_packaged_fmu_passes_the_check() {
        let host = crate::compile::host_platform().unwrap();
        for fmu in packaged_fmus() {
            assert_eq!(check_fmu(&fmu, &model_identifier(&fmu), &[host]), Ok(()), "{}", fmu.display());
        }
    }

    /// A String variable in the XML (which the FMUs have none of) is neither read nor
    /// checked: only Reals are read after the steps.
    #[test]
    fn a_string_variable_is_not_read() {
        let host = crate::compile::host_platform().unwrap();
        for fmu in packaged_fmus() {
            let id = model_identifier(&fmu);
            let label = r#"<ScalarVariable name="label" valueReference="999999" causality="parameter" variability="fixed"><String start="x"/></ScalarVariable>
  </ModelVariables>"#;
            let copy = edited(&fmu, &format!("{id}-string"), |xml| xml.replacen("</ModelVariables>", label, 1));
            assert_eq!(check_fmu(&copy, &id, &[host]), Ok(()), "{id}");
        }
    }

    /// A Real, an Integer and a Boolean start value of each packaged FMU changed in its
    /// XML (the binary keeps its own): the check names the variable.
    #[test]
    fn a_start_value_the_binary_does_not_have_fails_the_check() {
        let host = crate::compile::host_platform().unwrap();
        for fmu in packaged_fmus() {
            let id = model_identifier(&fmu);
            let xml = String::from_utf8(fmi2_host::read_entry(&fmu, "modelDescription.xml").unwrap()).unwrap();
            let description = fmi2_description::parse(&xml).unwrap();
            let mut kinds = [false; 3];
            for v in &description.variables {
                let (kind, other) = match &v.start {
                    Some(StartValue::Real(x)) => (0, format!("{}", x + 1.0)),
                    Some(StartValue::Integer(i)) => (1, format!("{}", i + 1)),
                    Some(StartValue::Boolean(b)) => (2, format!("{}", !b)),
                    _ => continue,
                };
                if std::mem::replace(&mut kinds[kind], true) {
                    continue;
                }
                let copy = edited(&fmu, &format!("{id}-{kind}"), |xml| with_start(xml, &v.name, &other));
                let error = check_fmu(&copy, &id, &[host]).unwrap_err();
                assert!(error.contains(&format!("'{}' reads ", v.name)), "{id} {}: {error}", v.name);
            }
            assert!(kinds[0] && kinds[1], "{id} has a Real and an Integer start value: {kinds:?}");
        }
    }

    #[test]
    fn a_start_value_must_be_read_back_exactly() {
        assert_eq!(start_value(Ok(0.5), Some(0.5), "fmi2GetReal", "gain"), Ok(()));
        assert_eq!(start_value(Ok(7), None, "fmi2GetInteger", "mode"), Ok(()), "no start value: any value");
        assert_eq!(
            start_value(Ok(0.25), Some(0.5), "fmi2GetReal", "gain"),
            Err("'gain' reads 0.25, its start value is 0.5".to_string())
        );
        assert_eq!(
            start_value(Err::<bool, _>(fmi2Error), Some(true), "fmi2GetBoolean", "on"),
            Err("fmi2GetBoolean of 'on' returned fmi2Error".to_string())
        );
    }
}
