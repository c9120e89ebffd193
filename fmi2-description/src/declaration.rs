//! The one declaration of an FMU's interface, `model-descriptions/<Id>.xml`, and the
//! FMI 2.0 model description template it expands to.
//!
//! A declaration is an FMI 2.0 `modelDescription.xml` without what can be derived, and
//! with what FMUs share written once, in `model-descriptions/parts/<Part>.xml`:
//!
//! - `<Include part="HeadingControl" firstReal="64" firstInteger="2" firstBoolean="10"/>`
//!   inside `<ModelVariables>` stands for the part's variables, in the part's order. A
//!   part's variables carry no `valueReference`: they get consecutive ones from the
//!   `first...` attribute of their type family (Integer and Enumeration share one, as
//!   they share the FMI 2.0 functions). The part's `UnitDefinitions`, `TypeDefinitions`
//!   and `Rules` join the declaration's; one of the same name must be the same.
//!   `<Override variable="rudderAngle" description="..." start="..."/>` inside the
//!   `Include` gives that variable this FMU's own description or start value.
//!   `only="rudderLimit rudderRateLimit"` includes just those of the part's variables
//!   (in the part's order, numbered from the `first...` attributes as above), so that a
//!   part whose variables stand in several places of the FMUs is included in pieces,
//!   each where it belongs; a part's rule joins with its variable.
//! - `<ModelStructure>` is not written: every output is an `Outputs` entry with
//!   `dependencies=""` (the export layer computes outputs only inside fmi2DoStep and
//!   fmi2ExitInitializationMode, so no output depends directly on an input), and the
//!   `InitialUnknowns` are the outputs and calculated parameters that are not `exact`.
//!
//! The expansion is plain text: each included element is copied as written, so the
//! template reads like the declaration with the parts pasted in.

use std::path::{Path, PathBuf};

use crate::{BaseType, Causality, Initial};

/// The folder of the shared parts, under `model-descriptions/`.
pub const PARTS_FOLDER: &str = "parts";

/// `model-descriptions/parts` under the workspace root `root`.
pub fn parts_path(root: &Path) -> PathBuf {
    root.join("model-descriptions").join(PARTS_FOLDER)
}

/// The FMI 2.0 template of `model_identifier`: its declaration under `root`, expanded
/// with the parts it includes.
pub fn template(root: &Path, model_identifier: &str) -> Result<String, String> {
    let path = crate::build::template_path(root, model_identifier);
    let declaration = std::fs::read_to_string(&path).map_err(|e| format!("cannot read {}: {e}", path.display()))?;
    let parts = parts_path(root);
    expand(&declaration, &|name| {
        let part = parts.join(format!("{name}.xml"));
        std::fs::read_to_string(&part).map_err(|e| format!("cannot read part {name}: {}: {e}", part.display()))
    })
    .map_err(|e| format!("{}: {e}", path.display()))
}

/// The FMI 2.0 template of a declaration; `read_part` gives the text of a part by name.
pub fn expand(declaration: &str, read_part: &dyn Fn(&str) -> Result<String, String>) -> Result<String, String> {
    if declaration.contains("<ModelStructure") {
        return Err("a declaration has no <ModelStructure>: it is derived from the variables".into());
    }
    let mut text = declaration.to_string();
    while let Some(start) = text.find("<Include") {
        let (end, include) = element_at(&text, start, "Include")?;
        let name = attribute(include, "part").ok_or("an <Include> needs part=\"...\"")?;
        let part = read_part(&name)?;
        let (variables, included) = part_variables(&part, include).map_err(|e| format!("part {name}: {e}"))?;
        let line_start = text[..start].rfind('\n').map_or(0, |i| i + 1);
        let indent = text[line_start..start].to_string();
        let replacement = variables.join(&format!("\n{indent}"));
        text.replace_range(start..end, &replacement);
        for (section, tag, key) in
            [("UnitDefinitions", "Unit", "name"), ("TypeDefinitions", "SimpleType", "name"), ("Rules", "Rule", "variable")]
        {
            // A rule joins with its variable (a part included in pieces brings each rule once).
            let wanted = |element: &str| tag != "Rule" || attribute(element, key).is_some_and(|v| included.contains(&v));
            merge_section(&mut text, &part, section, tag, key, &wanted).map_err(|e| format!("part {name}: {e}"))?;
        }
    }
    let structure = model_structure(&text)?;
    let close = text.rfind("</fmiModelDescription>").ok_or("no </fmiModelDescription>")?;
    text.insert_str(close, &structure);
    Ok(text)
}

/// The `<ModelStructure>` of a template without one (see the module documentation).
fn model_structure(template: &str) -> Result<String, String> {
    let description = crate::parse(template).map_err(|e| e.to_string())?;
    let indexed = || description.variables.iter().enumerate().map(|(i, v)| (i + 1, v));
    let outputs: Vec<usize> = indexed().filter(|(_, v)| v.causality == Causality::Output).map(|(i, _)| i).collect();
    let initial_unknowns: Vec<usize> = indexed()
        .filter(|(_, v)| {
            matches!(v.causality, Causality::Output | Causality::CalculatedParameter) && v.initial != Some(Initial::Exact)
        })
        .map(|(i, _)| i)
        .collect();
    let mut out = String::from(
        "  <!-- Derived from the variables: outputs are computed only at fmi2DoStep and\n       \
         fmi2ExitInitializationMode, so none depends directly on an input. -->\n  <ModelStructure>\n",
    );
    if !outputs.is_empty() {
        out.push_str("    <Outputs>\n");
        for index in outputs {
            out.push_str(&format!("      <Unknown index=\"{index}\" dependencies=\"\"/>\n"));
        }
        out.push_str("    </Outputs>\n");
    }
    if !initial_unknowns.is_empty() {
        out.push_str("    <InitialUnknowns>\n");
        for index in initial_unknowns {
            out.push_str(&format!("      <Unknown index=\"{index}\"/>\n"));
        }
        out.push_str("    </InitialUnknowns>\n");
    }
    out.push_str("  </ModelStructure>\n");
    Ok(out)
}

/// The `ScalarVariable` elements of a part that the include takes, each with its value
/// reference and the include's overrides, and their names.
fn part_variables(part: &str, include: &str) -> Result<(Vec<String>, Vec<String>), String> {
    let section = section(part, "ModelVariables").ok_or("no <ModelVariables>")?;
    let only: Option<Vec<String>> = attribute(include, "only").map(|list| list.split_whitespace().map(str::to_string).collect());
    let overrides: Vec<Override> = elements(include, "Override")?
        .into_iter()
        .map(|element| {
            let variable = attribute(element, "variable").ok_or("an <Override> needs variable=\"...\"")?;
            let description = attribute(element, "description");
            let start = attribute(element, "start");
            if description.is_none() && start.is_none() {
                return Err(format!("<Override variable=\"{variable}\"> sets neither description nor start"));
            }
            Ok(Override { variable, description, start })
        })
        .collect::<Result<_, String>>()?;
    let keys = ["firstReal", "firstInteger", "firstBoolean", "firstString"];
    let mut next: Vec<Option<u32>> = keys
        .iter()
        .map(|key| {
            attribute(include, key)
                .map(|v| v.parse::<u32>().map_err(|_| format!("{key}=\"{v}\" is no value reference")))
                .transpose()
        })
        .collect::<Result<_, String>>()?;
    let mut variables = Vec::new();
    let mut names = Vec::new();
    let mut used = vec![false; overrides.len()];
    for element in elements(section, "ScalarVariable")? {
        let name = attribute(element, "name").ok_or("a ScalarVariable without name")?;
        if only.as_ref().is_some_and(|only| !only.contains(&name)) {
            continue;
        }
        if element.contains("valueReference=") {
            return Err(format!("{name}: a part's variable gets its valueReference from the <Include>"));
        }
        let family = match base_type(element).ok_or_else(|| format!("{name}: no type element"))? {
            BaseType::Real => 0,
            BaseType::Integer | BaseType::Enumeration => 1,
            BaseType::Boolean => 2,
            BaseType::String => 3,
        };
        let reference = next[family].ok_or_else(|| format!("{name}: the <Include> gives no {}", keys[family]))?;
        next[family] = Some(reference + 1);
        let mut element = element.replacen(&format!("name=\"{name}\""), &format!("name=\"{name}\" valueReference=\"{reference}\""), 1);
        if let Some(i) = overrides.iter().position(|o| o.variable == name) {
            if let Some(description) = &overrides[i].description {
                element = with_attribute(&element, "description", &escape(description))?;
            }
            if let Some(start) = &overrides[i].start {
                // The start value sits on the type element, the first child.
                let child = element.find('>').and_then(|i| element[i..].find('<').map(|j| i + j));
                let child = child.ok_or_else(|| format!("{name}: no type element"))?;
                let typed = with_attribute(&element[child..], "start", &escape(start))?;
                element = format!("{}{typed}", &element[..child]);
            }
            used[i] = true;
        }
        variables.push(element);
        names.push(name);
    }
    if let Some(missing) = only.iter().flatten().find(|wanted| !names.contains(wanted)) {
        return Err(format!("only=\"...\" names {missing}, which the part does not declare"));
    }
    if let Some(i) = used.iter().position(|used| !used) {
        return Err(format!("<Override variable=\"{}\">: the included variables have no such variable", overrides[i].variable));
    }
    Ok((variables, names))
}

/// What an `<Override>` changes of one of the part's variables.
struct Override {
    variable: String,
    description: Option<String>,
    start: Option<String>,
}

/// The part's `<tag>` elements of `section` that `keep` keeps join the template's; one
/// whose `key` attribute the template has already must be the same text.
fn merge_section(
    template: &mut String,
    part: &str,
    section_name: &str,
    tag: &str,
    key: &str,
    keep: &dyn Fn(&str) -> bool,
) -> Result<(), String> {
    let Some(part_section) = section(part, section_name) else { return Ok(()) };
    let wanted: Vec<&str> = elements(part_section, tag)?.into_iter().filter(|element| keep(element)).collect();
    if wanted.is_empty() {
        return Ok(());
    }
    let have: Vec<String> = section(template, section_name)
        .ok_or_else(|| format!("the declaration needs a <{section_name}> for the part's"))
        .and_then(|s| Ok(elements(s, tag)?.into_iter().map(str::to_string).collect()))?;
    let mut added = Vec::new();
    for element in wanted {
        let name = attribute(element, key).ok_or_else(|| format!("a <{tag}> without {key}"))?;
        match have.iter().find(|h| attribute(h, key).as_deref() == Some(name.as_str())) {
            Some(existing) if squeeze(existing) == squeeze(element) => {}
            Some(_) => return Err(format!("<{tag} {key}=\"{name}\"> differs from the declaration's")),
            None => added.push(element),
        }
    }
    // Each on its own line, one level inside the section's closing tag.
    let close = find_tag(template, &format!("/{section_name}"), 0).expect("the section was found");
    let line_start = template[..close].rfind('\n').map_or(0, |i| i + 1);
    let indent = template[line_start..close].to_string();
    let (at, indent) = if indent.trim().is_empty() { (line_start, indent) } else { (close, String::new()) };
    let lines: String = added.iter().map(|element| format!("{indent}  {element}\n")).collect();
    template.insert_str(at, &lines);
    Ok(())
}

/// The text between `<name ...>` and `</name>`, the first such section.
fn section<'a>(text: &'a str, name: &str) -> Option<&'a str> {
    let open = find_tag(text, name, 0)?;
    let body = open + text[open..].find('>')? + 1;
    let close = text[body..].find(&format!("</{name}>"))? + body;
    Some(&text[body..close])
}

/// Position of the next `<name` followed by a space, `>` or `/`, from `from` on.
fn find_tag(text: &str, name: &str, mut from: usize) -> Option<usize> {
    let pattern = format!("<{name}");
    loop {
        let at = text[from..].find(&pattern)? + from;
        let next = text[at + pattern.len()..].chars().next();
        if matches!(next, Some(' ' | '\n' | '\t' | '\r' | '>' | '/')) {
            return Some(at);
        }
        from = at + pattern.len();
    }
}

/// The element `<tag .../>` or `<tag ...>...</tag>` starting at `start`: its end and text.
fn element_at<'a>(text: &'a str, start: usize, tag: &str) -> Result<(usize, &'a str), String> {
    let head_end = start + text[start..].find('>').ok_or_else(|| format!("unclosed <{tag}"))? + 1;
    let end = if text[..head_end].ends_with("/>") {
        head_end
    } else {
        let close = format!("</{tag}>");
        head_end + text[head_end..].find(&close).ok_or_else(|| format!("no {close}"))? + close.len()
    };
    Ok((end, &text[start..end]))
}

/// Every `<tag>` element in `text`, in order (elements of one tag do not nest here).
fn elements<'a>(text: &'a str, tag: &str) -> Result<Vec<&'a str>, String> {
    let mut found = Vec::new();
    let mut from = 0;
    while let Some(start) = find_tag(text, tag, from) {
        let (end, element) = element_at(text, start, tag)?;
        found.push(element);
        from = end;
    }
    Ok(found)
}

/// The value of attribute `name` of the element's start tag, unescaped.
fn attribute(element: &str, name: &str) -> Option<String> {
    let head = &element[..element.find('>').unwrap_or(element.len())];
    let mut from = 0;
    loop {
        let at = head[from..].find(&format!("{name}=\""))? + from;
        let before = head[..at].chars().last();
        if matches!(before, Some(' ' | '\n' | '\t' | '\r')) {
            let value_start = at + name.len() + 2;
            let value_end = head[value_start..].find('"')? + value_start;
            return Some(unescape(&head[value_start..value_end]));
        }
        from = at + name.len();
    }
}

/// The element with attribute `name` of its start tag set to `value` (already escaped).
fn with_attribute(element: &str, name: &str, value: &str) -> Result<String, String> {
    let head_end = element.find('>').unwrap_or(element.len());
    let pattern = format!(" {name}=\"");
    match element[..head_end].find(&pattern) {
        Some(at) => {
            let value_start = at + pattern.len();
            let value_end = element[value_start..].find('"').ok_or("unclosed attribute")? + value_start;
            Ok(format!("{}{value}{}", &element[..value_start], &element[value_end..]))
        }
        None => {
            let tag_end = element.find(|c: char| c.is_whitespace()).ok_or("an element without attributes")?;
            Ok(format!("{}{pattern}{value}\"{}", &element[..tag_end], &element[tag_end..]))
        }
    }
}

/// The base type of a `ScalarVariable` element: its first type child.
fn base_type(element: &str) -> Option<BaseType> {
    let body = &element[element.find('>')?..];
    [
        ("Real", BaseType::Real),
        ("Integer", BaseType::Integer),
        ("Enumeration", BaseType::Enumeration),
        ("Boolean", BaseType::Boolean),
        ("String", BaseType::String),
    ]
    .into_iter()
    .filter_map(|(tag, base)| find_tag(body, tag, 0).map(|at| (at, base)))
    .min_by_key(|(at, _)| *at)
    .map(|(_, base)| base)
}

/// The text with runs of white space made one space, and none between two tags.
fn squeeze(text: &str) -> String {
    text.split_whitespace().collect::<Vec<_>>().join(" ").replace("> <", "><")
}

fn unescape(text: &str) -> String {
    text.replace("&quot;", "\"").replace("&lt;", "<").replace("&gt;", ">").replace("&apos;", "'").replace("&amp;", "&")
}

fn escape(text: &str) -> String {
    text.replace('&', "&amp;").replace('"', "&quot;").replace('<', "&lt;").replace('>', "&gt;")
}

#[cfg(test)]
mod tests;
