//! An FMI 3.0 archive, `target/fmu/fmi3/<model>.fmu`, imported by rust-fmi (feature
//! `fmi3`).
//!
//! rust-fmi 0.8's FMI 3.0 schema refuses what it does not know, and it does not know the
//! `unit` and `displayUnit` of a Float64 variable (FMI 3.0 section 2.4.7.4 defines them):
//! it refuses our descriptions. So the archive is unpacked here, as rust-fmi would, and
//! rust-fmi is given its description with those two attributes taken out of the Float64
//! variables ([`without_units`]); the files it loads, binary and token, are the archive's.
//!
//! rust-fmi 0.8 reads no `<Enumeration>` variable (its FMI 3.0 schema has none and
//! skips the element), so the value references of the Enumerations are read here from
//! the archive's modelDescription.xml; they are set with fmi3SetInt64, as FMI 3.0
//! says. Logging follows FMI 3.0: an instance made with `loggingOn = false` must not
//! log at all, so each is made so and then given the error and warning categories with
//! fmi3SetDebugLogging (not `logCalls`: a line per call).

use super::{fmu_dir, ok, Component};
use fmi::fmi3::import::Fmi3Import;
use fmi::fmi3::instance::InstanceCS;
use fmi::fmi3::schema::VariableType;
use fmi::fmi3::{CoSimulation, Common, Fmi3Model, GetSet};
use fmi::traits::{FmiImport, FmiInstance};

pub const CATEGORIES: [&str; 2] = ["logStatusError", "logStatusWarning"];

pub struct Fmi3Component {
    name: &'static str,
    instance: InstanceCS,
    import: Fmi3Import,
    /// (name, value reference) of each Enumeration variable.
    enumerations: Vec<(String, u32)>,
}

/// The value of attribute `name` in the text of one XML element.
fn attribute(element: &str, name: &str) -> Option<String> {
    let key = format!(" {name}=\"");
    let start = element.find(&key)? + key.len();
    Some(element[start..start + element[start..].find('"')?].to_string())
}

/// The description without the `unit` and `displayUnit` attributes of its Float64
/// variables, which rust-fmi 0.8 refuses.
fn without_units(xml: &str) -> String {
    let mut out = String::with_capacity(xml.len());
    for line in xml.split_inclusive('\n') {
        if !line.trim_start().starts_with("<Float64 ") {
            out.push_str(line);
            continue;
        }
        let mut rest = line;
        while let Some(at) = [" unit=\"", " displayUnit=\""].iter().filter_map(|key| rest.find(key)).min() {
            out.push_str(&rest[..at]);
            let value = at + rest[at..].find('"').expect("an attribute value") + 1;
            rest = &rest[value + rest[value..].find('"').expect("a closing quote") + 1..];
        }
        out.push_str(rest);
    }
    out
}

/// (name, value reference) of every `<Enumeration` variable of a model description.
fn enumeration_variables(xml: &str) -> Vec<(String, u32)> {
    let variables = &xml[xml.find("<ModelVariables>").unwrap_or(xml.len())..];
    variables
        .split("<Enumeration ")
        .skip(1)
        .map(|element| {
            let element = format!(" {}", &element[..element.find('>').unwrap_or(element.len())]);
            let name = attribute(&element, "name").expect("an Enumeration variable has a name");
            let vr = attribute(&element, "valueReference").and_then(|v| v.parse().ok()).expect("and a value reference");
            (name, vr)
        })
        .collect()
}

impl Fmi3Component {
    pub fn new(model: &str, name: &'static str) -> Self {
        let path = fmu_dir().join("fmi3").join(format!("{model}.fmu"));
        assert!(path.is_file(), "{} is missing: run `cargo run --release -p build-fmu` first", path.display());
        let dir = tempfile::Builder::new().prefix("fmi-rs").tempdir().expect("a temporary folder");
        let file = std::fs::File::open(&path).expect("the archive opens");
        zip::ZipArchive::new(file).and_then(|mut zip| zip.extract(dir.path())).expect("the archive unpacks");
        let xml = std::fs::read_to_string(dir.path().join("modelDescription.xml")).expect("the description");
        let import = Fmi3Import::new(dir, &without_units(&xml)).expect("rust-fmi imports the FMI 3.0 FMU");
        let enumerations = enumeration_variables(&xml);
        let mut instance = import.instantiate_cs(name, false, false, false, false, &[]).expect("rust-fmi instantiates it");
        ok(Common::set_debug_logging(&mut instance, true, &CATEGORIES), "fmi3SetDebugLogging");
        Self { name, instance, import, enumerations }
    }

    /// The value reference and type of a variable; `None` for the type of an Enumeration.
    pub fn variable(&self, variable: &str) -> (u32, Option<VariableType>) {
        if let Some(v) = self.import.model_description().model_variables.find_by_name(variable) {
            return (v.value_reference(), Some(v.data_type()));
        }
        let (_, vr) = self
            .enumerations
            .iter()
            .find(|(name, _)| name == variable)
            .unwrap_or_else(|| panic!("{} has no variable '{variable}'", self.name));
        (*vr, None)
    }

    pub fn instance(&mut self) -> &mut InstanceCS {
        &mut self.instance
    }
}

impl Component for Fmi3Component {
    fn name(&self) -> &'static str {
        self.name
    }

    fn is_boolean(&self, variable: &str) -> bool {
        self.variable(variable).1 == Some(VariableType::FmiBoolean)
    }

    fn get_real(&mut self, variable: &str) -> f64 {
        let (vr, _) = self.variable(variable);
        let mut value = [f64::NAN];
        ok(self.instance.get_float64(&[vr], &mut value), &format!("{}.get_float64({variable})", self.name));
        value[0]
    }

    fn set_real(&mut self, variable: &str, value: f64) {
        let (vr, _) = self.variable(variable);
        ok(self.instance.set_float64(&[vr], &[value]), &format!("{}.set_float64({variable})", self.name));
    }

    fn set_integer(&mut self, variable: &str, value: i32) {
        match self.variable(variable) {
            (vr, None) => ok(self.instance.set_int64(&[vr], &[i64::from(value)]), &format!("{}.set_int64({variable})", self.name)),
            (vr, Some(VariableType::FmiInt32)) => {
                ok(self.instance.set_int32(&[vr], &[value]), &format!("{}.set_int32({variable})", self.name))
            }
            (_, Some(other)) => panic!("{}.{variable} is a {other:?}, not an integer", self.name),
        }
    }

    fn get_boolean(&mut self, variable: &str) -> bool {
        let (vr, _) = self.variable(variable);
        let mut value = [false];
        ok(self.instance.get_boolean(&[vr], &mut value), &format!("{}.get_boolean({variable})", self.name));
        value[0]
    }

    fn set_boolean(&mut self, variable: &str, value: bool) {
        let (vr, _) = self.variable(variable);
        ok(self.instance.set_boolean(&[vr], &[value]), &format!("{}.set_boolean({variable})", self.name));
    }

    fn enter_initialization_mode(&mut self, stop: f64) {
        ok(FmiInstance::enter_initialization_mode(&mut self.instance, None, 0.0, Some(stop)), "enter init");
    }

    fn exit_initialization_mode(&mut self) {
        ok(FmiInstance::exit_initialization_mode(&mut self.instance), "exit init");
    }

    fn do_step(&mut self, time: f64, step: f64) {
        let (mut event, mut terminate, mut early, mut last) = (true, true, true, f64::NAN);
        let what = format!("{}.do_step({time})", self.name);
        ok(self.instance.do_step(time, step, true, &mut event, &mut terminate, &mut early, &mut last), &what);
        assert!(!event && !terminate && !early, "{what}: event {event}, terminate {terminate}, early return {early}");
        assert_eq!(last, time + step, "{what}: lastSuccessfulTime");
    }

    fn terminate(&mut self) {
        ok(FmiInstance::terminate(&mut self.instance), "terminate");
    }
}

#[cfg(test)]
mod tests {
    #[test]
    fn enumeration_variables_are_read_from_the_description() {
        let xml = r#"<fmiModelDescription><TypeDefinitions><EnumerationType name="E"/></TypeDefinitions><ModelVariables>
            <Float64 name="x" valueReference="1"/>
            <Enumeration name="mode" valueReference="10001" causality="parameter" declaredType="E" start="9"/>
            <Enumeration name="sea" declaredType="E" valueReference="10002"/></ModelVariables></fmiModelDescription>"#;
        assert_eq!(super::enumeration_variables(xml), [("mode".to_string(), 10001), ("sea".to_string(), 10002)]);
    }

    #[test]
    fn only_the_units_of_float64_variables_are_taken_out() {
        let xml = "<Unit name=\"rad\">\n  <Float64 name=\"x\" valueReference=\"1\" unit=\"rad\" displayUnit=\"deg\" min=\"0\"/>\n  <Int32 name=\"n\" unit=\"s\"/>\n";
        assert_eq!(
            super::without_units(xml),
            "<Unit name=\"rad\">\n  <Float64 name=\"x\" valueReference=\"1\" min=\"0\"/>\n  <Int32 name=\"n\" unit=\"s\"/>\n"
        );
    }
}
