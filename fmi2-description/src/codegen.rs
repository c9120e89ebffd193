//! Rust constants for a build script: one `pub const` value reference per variable,
//! named after the variable (`rudderCommand` -> `RUDDER_COMMAND`), so a renamed or
//! renumbered variable fails to compile instead of drifting.

use crate::ModelDescription;

/// `rudderCommand` -> `RUDDER_COMMAND`; dots and brackets become underscores.
pub fn constant_name(variable_name: &str) -> String {
    let mut out = String::new();
    let mut previous_lower = false;
    for c in variable_name.chars() {
        if c.is_ascii_uppercase() && previous_lower {
            out.push('_');
        }
        if c.is_ascii_alphanumeric() {
            out.push(c.to_ascii_uppercase());
        } else if !out.ends_with('_') {
            out.push('_');
        }
        previous_lower = c.is_ascii_lowercase() || c.is_ascii_digit();
    }
    out
}

/// The text of a Rust module body: `GUID`, `MODEL_IDENTIFIER` and `pub mod vr`.
pub fn rust_constants(description: &ModelDescription, guid: &str) -> String {
    let mut out = String::new();
    out.push_str("// Generated from the model description by the build script. Do not edit.\n");
    out.push_str(&format!("pub const GUID: &str = {guid:?};\n"));
    out.push_str(&format!(
        "pub const MODEL_IDENTIFIER: &str = {:?};\n",
        description.model_identifier
    ));
    out.push_str("/// Value references, one per variable of the model description.\n");
    out.push_str("pub mod vr {\n");
    for variable in &description.variables {
        out.push_str(&format!(
            "    /// `{}`: {}\n    pub const {}: u32 = {};\n",
            variable.name,
            variable.description.replace('\n', " "),
            constant_name(&variable.name),
            variable.value_reference
        ));
    }
    out.push_str("}\n");
    out
}

#[cfg(test)]
mod tests {
    use super::constant_name;

    #[test]
    fn names_become_screaming_snake_case() {
        assert_eq!(constant_name("rudderCommand"), "RUDDER_COMMAND");
        assert_eq!(constant_name("heading"), "HEADING");
        assert_eq!(constant_name("waveHeadingGain"), "WAVE_HEADING_GAIN");
        assert_eq!(constant_name("a.b[1]"), "A_B_1_");
        assert_eq!(constant_name("k2Gain"), "K2_GAIN");
    }
}
