"""The interface table in each FMU crate's README.md, generated from the model
description packaged in target/fmu/<modelIdentifier>.fmu (the declaration
model-descriptions/<modelIdentifier>.xml expanded with the parts it includes), so no
README can drift from the interface (tests/test_docs.py checks that they are current).
The FMU crates are found as build-fmu finds them: the workspace members whose Cargo.toml
has a [package.metadata.fmu] table.

    cargo run --release -p build-fmu             # first, after a change of model-descriptions/
    python3 tools/interface_tables.py            # print the tables
    python3 tools/interface_tables.py --write    # rewrite them in the crates' READMEs
"""

import math
import pathlib
import re
import sys
import tomllib
import xml.etree.ElementTree as ET
import zipfile

ROOT = pathlib.Path(__file__).resolve().parent.parent


def fmu_crates():
    """{modelIdentifier: crate folder} of the workspace's FMU crates."""
    workspace = tomllib.loads((ROOT / "Cargo.toml").read_text())["workspace"]
    crates = {}
    for member in workspace["members"]:
        for folder in sorted(ROOT.glob(member)):
            manifest = tomllib.loads((folder / "Cargo.toml").read_text())
            fmu = manifest.get("package", {}).get("metadata", {}).get("fmu")
            if fmu is not None:
                crates[fmu["model-identifier"]] = folder
    return dict(sorted(crates.items()))


MODELS = tuple(fmu_crates())
ORDER = {"input": 0, "output": 1, "parameter": 2, "calculatedParameter": 3}


def _start(value, unit, display):
    if value is None:
        return ""
    if display in ("deg", "deg/s") and float(value) != 0:
        return f"{value} ({float(value) * 180 / math.pi:.4g} {display})"
    return value


def _rules(root):
    """{variable name: attributes} of the fmi2-export Rules in VendorAnnotations."""
    return {rule.get("variable"): rule.attrib
            for rule in root.findall("VendorAnnotations/Tool[@name='fmi2-export']/Rules/Rule")}


def _range(typed, rule):
    """The allowed values: [min, max], ( or ) where the fmi2-export rule excludes a
    bound, and "not x" for an excluded value."""
    low, high = typed.get("min"), typed.get("max")
    if low is None and high is None:
        return ""
    text = ("(" if rule.get("minExclusive") == "true" else "[") + (low if low is not None else "-inf") + ", "
    text += (high if high is not None else "inf") + (")" if rule.get("maxExclusive") == "true" else "]")
    if "excluded" in rule:
        text += f", not {rule['excluded']}"
    return text


def model_description(model):
    """The root element of the FMI 2.0 model description packaged in the model's FMU."""
    fmu = ROOT / "target" / "fmu" / f"{model}.fmu"
    if not fmu.is_file():
        sys.exit(f"{fmu} is missing: build the FMUs first (cargo run --release -p build-fmu)")
    with zipfile.ZipFile(fmu) as archive:
        return ET.fromstring(archive.read("modelDescription.xml"))


def table(model):
    root = model_description(model)
    rules = _rules(root)
    rows = []
    for variable in root.iter("ScalarVariable"):
        typed = next(iter(variable))
        kind = typed.tag if typed.tag != "Enumeration" else "Enumeration"
        unit = typed.get("unit", "")
        display = typed.get("displayUnit", "")
        causality = variable.get("causality", "local")
        variability = variable.get("variability", "continuous")
        rows.append((ORDER.get(causality, 9), int(variable.get("valueReference")), [
            f"`{variable.get('name')}`",
            causality if causality != "parameter" else f"parameter ({variability})",
            kind,
            unit + (f" ({display})" if display else ""),
            _start(typed.get("start"), unit, display),
            _range(typed, rules.get(variable.get("name"), {})),
            variable.get("description", "").replace("|", "\\|"),
        ]))
    rows.sort(key=lambda r: (r[0],))
    lines = ["| name | causality | type | unit (display) | start | range | description |", "|---|---|---|---|---|---|---|"]
    lines += ["| " + " | ".join(cells) + " |" for _, _, cells in rows]
    return "\n".join(lines)


def marked(model):
    return f"<!-- interface:{model} -->\n{table(model)}\n<!-- /interface:{model} -->"


def rewrite(text, models=MODELS):
    for model in models:
        pattern = re.compile(rf"<!-- interface:{model} -->.*?<!-- /interface:{model} -->", re.S)
        text = pattern.sub(lambda _m: marked(model), text)
    return text


if __name__ == "__main__":
    if "--write" in sys.argv:
        for model, folder in fmu_crates().items():
            readme = folder / "README.md"
            readme.write_text(rewrite(readme.read_text(), [model]))
    else:
        for model in MODELS:
            print(f"## {model}\n\n{table(model)}\n")
