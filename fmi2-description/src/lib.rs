//! The FMI 2.0 interface of an FMU, read from its `modelDescription.xml` template, which
//! the FMU's one declaration in `model-descriptions/` expands to ([`declaration`]: the
//! shared parts pasted in, ModelStructure derived). The export layer reads the variable
//! table from the template at instantiation, each FMU crate's build script writes it and
//! turns it into value-reference constants, and `build-fmu` fills in its placeholders.
//!
//! The template carries three placeholders that `build-fmu` replaces when it packages
//! the FMU: `@GUID@`, `@GENERATION_TOOL@` and `@GENERATION_DATE@`. The GUID is a hash of
//! the template text, so the binary and the packaged XML always agree, and any change
//! of the interface gives a new GUID.

mod binding;
pub mod build;
mod codegen;
pub mod declaration;
mod guid;
mod parse;

pub use binding::rust_binding;
pub use codegen::{rust_constants, rust_parameters};
pub use guid::{fnv1a, guid_of_template, FNV_OFFSET_BASIS};
pub use parse::{parse, ParseError};

/// The FMI 2.0 base type of a scalar variable. Enumerations are read and written
/// through the Integer functions, as the standard says.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum BaseType {
    Real,
    Integer,
    Enumeration,
    Boolean,
    String,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Causality {
    Parameter,
    CalculatedParameter,
    Input,
    Output,
    Local,
    Independent,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Variability {
    Constant,
    Fixed,
    Tunable,
    Discrete,
    Continuous,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Initial {
    Exact,
    Approx,
    Calculated,
}

/// A start value, typed like its variable.
#[derive(Debug, Clone, PartialEq)]
pub enum StartValue {
    Real(f64),
    Integer(i32),
    Boolean(bool),
    String(String),
}

/// One `ScalarVariable` of the model description.
#[derive(Debug, Clone, PartialEq)]
pub struct Variable {
    pub name: String,
    pub value_reference: u32,
    pub description: String,
    pub base_type: BaseType,
    pub causality: Causality,
    pub variability: Variability,
    pub initial: Option<Initial>,
    pub start: Option<StartValue>,
    /// Inclusive bounds from the variable's own `min`/`max` attributes, or for an
    /// enumeration the smallest and largest item value.
    pub min: Option<f64>,
    pub max: Option<f64>,
    /// For an enumeration: the allowed item values.
    pub enumeration_items: Vec<(String, i32)>,
    /// The `declaredType` of the type element (an enumeration's SimpleType).
    pub declared_type: Option<String>,
    pub unit: Option<String>,
    pub display_unit: Option<String>,
    /// What the XML attributes cannot say, from
    /// `<VendorAnnotations><Tool name="fmi2-export"><Rules><Rule variable="<name>" .../>`.
    pub rule: Rule,
}

/// A variable's value rules beyond `min`/`max`, from the model description's
/// `VendorAnnotations` (the FMI 2.0 place for a tool's own data; importers ignore it):
/// `<Tool name="fmi2-export"><Rules><Rule variable="rudderLimit" minExclusive="true"/>
/// ...</Rules></Tool>`, attributes `minExclusive`, `maxExclusive`, `excluded`, each
/// optional. (Not in the variable's own `Annotations`, which FMI 2.0 allows too but
/// which the Rust `fmi` crate 0.8 refuses to import.)
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Rule {
    /// `min` itself is not allowed: the value must be > min.
    pub min_exclusive: bool,
    /// `max` itself is not allowed: the value must be < max.
    pub max_exclusive: bool,
    /// One value that is not allowed inside the bounds (rudderDirection 0).
    pub excluded: Option<f64>,
}

/// What a variable's value must keep: finite, its `min`/`max` (inclusive unless its
/// [`Rule`] says otherwise), not its excluded value. Also built by the parameter code
/// that build scripts generate (`rust_parameters`), so the plain-Rust model checks its
/// parameters by the very rules of the XML.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Bounds<'a> {
    pub min: Option<f64>,
    pub max: Option<f64>,
    pub rule: Rule,
    pub unit: Option<&'a str>,
}

impl Bounds<'_> {
    /// `Err` says which rule `number` breaks, in the words of an FMI log line:
    /// "must be > 0 s (min of the model description), got -1".
    pub fn check(&self, number: f64) -> Result<(), String> {
        if !number.is_finite() {
            return Err(format!("must be a finite number, got {number}"));
        }
        let unit = self.unit.map(|u| format!(" {u}")).unwrap_or_default();
        if let Some(min) = self.min {
            let (broken, sign) = if self.rule.min_exclusive { (number <= min, ">") } else { (number < min, ">=") };
            if broken {
                return Err(format!("must be {sign} {min}{unit} (min of the model description), got {number}"));
            }
        }
        if let Some(max) = self.max {
            let (broken, sign) = if self.rule.max_exclusive { (number >= max, "<") } else { (number > max, "<=") };
            if broken {
                return Err(format!("must be {sign} {max}{unit} (max of the model description), got {number}"));
            }
        }
        if self.rule.excluded == Some(number) {
            return Err(format!("must be != {number} (rule of the model description), got {number}"));
        }
        Ok(())
    }
}

/// The `name` of the annotation `Tool` element whose `Rule` this crate reads.
pub const RULE_TOOL: &str = "fmi2-export";

impl BaseType {
    /// The element name of the model description.
    pub fn name(self) -> &'static str {
        match self {
            BaseType::Real => "Real",
            BaseType::Integer => "Integer",
            BaseType::Enumeration => "Enumeration",
            BaseType::Boolean => "Boolean",
            BaseType::String => "String",
        }
    }

    /// The type in the names of the FMI functions that reach it (`fmi2GetInteger`
    /// for an Enumeration).
    pub fn access_name(self) -> &'static str {
        match self {
            BaseType::Enumeration => "Integer",
            other => other.name(),
        }
    }
}

impl Causality {
    /// The attribute value of the model description.
    pub fn name(self) -> &'static str {
        match self {
            Causality::Parameter => "parameter",
            Causality::CalculatedParameter => "calculatedParameter",
            Causality::Input => "input",
            Causality::Output => "output",
            Causality::Local => "local",
            Causality::Independent => "independent",
        }
    }
}

impl Variability {
    /// The attribute value of the model description.
    pub fn name(self) -> &'static str {
        match self {
            Variability::Constant => "constant",
            Variability::Fixed => "fixed",
            Variability::Tunable => "tunable",
            Variability::Discrete => "discrete",
            Variability::Continuous => "continuous",
        }
    }
}

impl Variable {
    /// The variable's bounds and rule, for [`Bounds::check`].
    pub fn bounds(&self) -> Bounds<'_> {
        Bounds { min: self.min, max: self.max, rule: self.rule, unit: self.unit.as_deref() }
    }

    /// [`Bounds::check`] with the variable's bounds.
    pub fn check_number(&self, number: f64) -> Result<(), String> {
        self.bounds().check(number)
    }

    /// The type family of the FMI get/set functions that reach this variable.
    pub fn access_type(&self) -> BaseType {
        match self.base_type {
            BaseType::Enumeration => BaseType::Integer,
            other => other,
        }
    }
}

/// What the export layer and `build-fmu` need to know of a model description.
#[derive(Debug, Clone)]
pub struct ModelDescription {
    pub model_name: String,
    pub model_identifier: String,
    pub guid: String,
    pub description: String,
    pub log_categories: Vec<String>,
    pub variables: Vec<Variable>,
    pub default_stop_time: Option<f64>,
    /// (access type, value reference, index into `variables`), sorted.
    pub reference_index: Vec<(u8, u32, usize)>,
}

fn access_rank(access: BaseType) -> u8 {
    match access {
        BaseType::Real => 0,
        BaseType::Integer | BaseType::Enumeration => 1,
        BaseType::Boolean => 2,
        BaseType::String => 3,
    }
}

impl ModelDescription {
    pub fn variable(&self, value_reference: u32, access: BaseType) -> Option<&Variable> {
        let key = (access_rank(access), value_reference);
        let at = self.reference_index.binary_search_by_key(&key, |&(rank, vr, _)| (rank, vr)).ok()?;
        self.variables.get(self.reference_index[at].2)
    }

    /// Sorts the lookup table of [`ModelDescription::variable`]; call after changing
    /// `variables`.
    pub fn index_references(&mut self) {
        self.reference_index = self
            .variables
            .iter()
            .enumerate()
            .map(|(i, v)| (access_rank(v.access_type()), v.value_reference, i))
            .collect();
        self.reference_index.sort_unstable();
    }

    pub fn by_name(&self, name: &str) -> Option<&Variable> {
        self.variables.iter().find(|v| v.name == name)
    }
}

#[cfg(test)]
mod tests {
    //! The names and the lookup table (issue 14: cargo-mutants found them untested in
    //! this crate; the strings are the FMI 2.0 standard's, section 2.2.7).
    use super::*;

    #[test]
    fn names_are_the_attribute_values_of_the_standard() {
        let types = [
            (BaseType::Real, "Real", "Integer"),
            (BaseType::Integer, "Integer", "Integer"),
            (BaseType::Enumeration, "Enumeration", "Integer"),
            (BaseType::Boolean, "Boolean", "Boolean"),
            (BaseType::String, "String", "String"),
        ];
        for (t, name, _) in types {
            assert_eq!(t.name(), name);
        }
        assert_eq!(BaseType::Real.access_name(), "Real");
        for (t, _, access) in types.into_iter().skip(1) {
            assert_eq!(t.access_name(), access, "{t:?}");
        }
        let causalities = [
            (Causality::Parameter, "parameter"),
            (Causality::CalculatedParameter, "calculatedParameter"),
            (Causality::Input, "input"),
            (Causality::Output, "output"),
            (Causality::Local, "local"),
            (Causality::Independent, "independent"),
        ];
        for (c, name) in causalities {
            assert_eq!(c.name(), name);
        }
        let variabilities = [
            (Variability::Constant, "constant"),
            (Variability::Fixed, "fixed"),
            (Variability::Tunable, "tunable"),
            (Variability::Discrete, "discrete"),
            (Variability::Continuous, "continuous"),
        ];
        for (v, name) in variabilities {
            assert_eq!(v.name(), name);
        }
    }

    /// One value reference shared by a Real, an Integer, an Enumeration (read as
    /// Integer: another reference), a Boolean and a String: each type family finds its own.
    #[test]
    fn each_type_family_has_its_own_value_references() {
        let xml = r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="M" guid="{x}">
  <CoSimulation modelIdentifier="M"/>
  <TypeDefinitions>
    <SimpleType name="E"><Enumeration><Item name="a" value="1"/></Enumeration></SimpleType>
  </TypeDefinitions>
  <ModelVariables>
    <ScalarVariable name="s" valueReference="7" causality="parameter" variability="fixed"><String start="x"/></ScalarVariable>
    <ScalarVariable name="b" valueReference="7" causality="parameter" variability="fixed"><Boolean start="true"/></ScalarVariable>
    <ScalarVariable name="e" valueReference="8" causality="parameter" variability="fixed"><Enumeration declaredType="E" start="1"/></ScalarVariable>
    <ScalarVariable name="i" valueReference="7" causality="parameter" variability="fixed"><Integer start="1"/></ScalarVariable>
    <ScalarVariable name="r" valueReference="7" causality="parameter" variability="fixed"><Real start="1"/></ScalarVariable>
  </ModelVariables>
</fmiModelDescription>"#;
        let md = parse(xml).unwrap();
        let name = |vr, t| md.variable(vr, t).map(|v| v.name.as_str());
        assert_eq!(name(7, BaseType::Real), Some("r"));
        assert_eq!(name(7, BaseType::Integer), Some("i"));
        assert_eq!(name(8, BaseType::Integer), Some("e"));
        assert_eq!(name(8, BaseType::Enumeration), Some("e"));
        assert_eq!(name(7, BaseType::Boolean), Some("b"));
        assert_eq!(name(7, BaseType::String), Some("s"));
        assert_eq!(name(8, BaseType::Real), None);
        assert_eq!(name(9, BaseType::Integer), None);
        assert_eq!(md.by_name("e").unwrap().access_type(), BaseType::Integer);
        assert_eq!(md.by_name("r").unwrap().access_type(), BaseType::Real);
        assert_eq!(md.by_name("nothing").map(|v| v.value_reference), None);
        let base = |n: &str| md.by_name(n).unwrap().base_type;
        assert_eq!(
            [base("r"), base("i"), base("e"), base("b"), base("s")],
            [BaseType::Real, BaseType::Integer, BaseType::Enumeration, BaseType::Boolean, BaseType::String]
        );
        assert_eq!((md.model_name.as_str(), md.guid.as_str()), ("M", "{x}"));
    }

    /// The attributes of fmiModelDescription are read; an Item after its SimpleType has
    /// closed is refused; a ParseError says where it comes from.
    #[test]
    fn header_attributes_simple_type_scope_and_error_text() {
        let header = r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Named" guid="{abc}" description="what it is">
  <CoSimulation modelIdentifier="N"/>
  <TypeDefinitions>
    <SimpleType name="E"><Enumeration><Item name="a" value="1"/></Enumeration></SimpleType>
    ITEM
  </TypeDefinitions>
  <ModelVariables>
    <ScalarVariable name="r" valueReference="1" causality="output" variability="continuous"><Real/></ScalarVariable>
  </ModelVariables>
</fmiModelDescription>"#;
        let md = parse(&header.replace("ITEM", "")).unwrap();
        assert_eq!(md.model_name, "Named");
        assert_eq!(md.guid, "{abc}");
        assert_eq!(md.description, "what it is");
        let stray = parse(&header.replace("ITEM", r#"<Item name="b" value="2"/>"#)).unwrap_err();
        assert!(stray.0.contains("Item outside SimpleType"), "{stray}");
        assert_eq!(ParseError("broken".into()).to_string(), "model description: broken");
    }

    #[test]
    fn rust_constants_name_every_variable() {
        let xml = r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="M" guid="{x}">
  <CoSimulation modelIdentifier="Ship"/>
  <ModelVariables>
    <ScalarVariable name="rudderCommand" valueReference="3" causality="input" variability="continuous" description="two
lines"><Real start="0"/></ScalarVariable>
    <ScalarVariable name="waveSeed" valueReference="0" causality="parameter" variability="fixed"><Integer start="1"/></ScalarVariable>
    <ScalarVariable name="gain" valueReference="7" causality="calculatedParameter" variability="fixed" initial="calculated"><Real/></ScalarVariable>
    <ScalarVariable name="stable" valueReference="2" causality="calculatedParameter" variability="fixed" initial="calculated"><Boolean/></ScalarVariable>
    <ScalarVariable name="margin" valueReference="4" causality="calculatedParameter" variability="fixed" initial="calculated"><Real/></ScalarVariable>
  </ModelVariables>
</fmiModelDescription>"#;
        let code = rust_constants(&parse(xml).unwrap(), "{g}");
        assert!(code.contains("pub const GUID: &str = \"{g}\";\n"), "{code}");
        assert!(code.contains("pub const MODEL_IDENTIFIER: &str = \"Ship\";\n"), "{code}");
        assert!(code.contains("pub mod vr {\n"), "{code}");
        assert!(code.contains("    /// `rudderCommand`: two lines\n    pub const RUDDER_COMMAND: u32 = 3;\n"), "{code}");
        assert!(code.contains("    pub const WAVE_SEED: u32 = 0;\n"), "{code}");
        assert!(code.ends_with("}\n"));
    }
}
