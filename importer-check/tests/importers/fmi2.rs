//! An FMI 2.0 archive, `target/fmu/<model>.fmu`, imported by rust-fmi.

use super::{fmu_dir, ok, Component};
use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common, InstanceCS};
use fmi::traits::{FmiImport, FmiInstance};

pub struct Fmi2Component {
    name: &'static str,
    instance: InstanceCS,
    import: Fmi2Import,
}

impl Fmi2Component {
    pub fn new(model: &str, name: &'static str) -> Self {
        let path = fmu_dir().join(format!("{model}.fmu"));
        assert!(path.is_file(), "{} is missing: run `cargo run --release -p build-fmu` first", path.display());
        let import: Fmi2Import = fmi::import::from_path(&path).expect("rust-fmi imports the FMU");
        let instance = import.instantiate_cs(name, false, false).expect("rust-fmi instantiates it");
        Self { name, instance, import }
    }

    pub fn vr(&self, variable: &str) -> u32 {
        self.import
            .model_description()
            .model_variable_by_name(variable)
            .unwrap_or_else(|_| panic!("{} has no variable '{variable}'", self.name))
            .value_reference
    }

    pub fn instance(&mut self) -> &mut InstanceCS {
        &mut self.instance
    }
}

impl Component for Fmi2Component {
    fn name(&self) -> &'static str {
        self.name
    }

    fn is_boolean(&self, variable: &str) -> bool {
        let v = self.import.model_description().model_variable_by_name(variable).expect("known variable");
        matches!(v.elem, fmi::schema::fmi2::ScalarVariableElement::Boolean(_))
    }

    fn get_real(&mut self, variable: &str) -> f64 {
        let vr = self.vr(variable);
        let mut value = [f64::NAN];
        ok(self.instance.get_real(&[vr], &mut value), &format!("{}.get_real({variable})", self.name));
        value[0]
    }

    fn set_real(&mut self, variable: &str, value: f64) {
        let vr = self.vr(variable);
        ok(self.instance.set_real(&[vr], &[value]), &format!("{}.set_real({variable})", self.name));
    }

    fn set_integer(&mut self, variable: &str, value: i32) {
        let vr = self.vr(variable);
        ok(self.instance.set_integer(&[vr], &[value]), &format!("{}.set_integer({variable})", self.name));
    }

    fn get_boolean(&mut self, variable: &str) -> bool {
        let vr = self.vr(variable);
        let mut value = [0];
        ok(self.instance.get_boolean(&[vr], &mut value), &format!("{}.get_boolean({variable})", self.name));
        value[0] != 0
    }

    fn set_boolean(&mut self, variable: &str, value: bool) {
        let vr = self.vr(variable);
        ok(self.instance.set_boolean(&[vr], &[i32::from(value)]), &format!("{}.set_boolean({variable})", self.name));
    }

    fn enter_initialization_mode(&mut self, stop: f64) {
        ok(FmiInstance::enter_initialization_mode(&mut self.instance, None, 0.0, Some(stop)), "enter init");
    }

    fn exit_initialization_mode(&mut self) {
        ok(FmiInstance::exit_initialization_mode(&mut self.instance), "exit init");
    }

    fn do_step(&mut self, time: f64, step: f64) {
        ok(self.instance.do_step(time, step, true), &format!("{}.do_step({time})", self.name));
    }

    fn terminate(&mut self) {
        ok(FmiInstance::terminate(&mut self.instance), "terminate");
    }
}
