"""Put your own hull into the heading-control system file: a copy of
target/fmu/HeadingControl.ssp (written by build-fmu) with NomotoShip replaced by a hull
FMU of yours, and parameter values for the hull and for LadrcAutopilot.

    from shipcosim.ssp import with_hull
    with_hull("target/fmu/HeadingControl.ssp", "MyHull.fmu", "MyHullControl.ssp",
              hull_parameters={"initialHeading": 0.5},
              autopilot_parameters=autopilot_parameters(fit, gear=gear))  # shipcosim.identify

The hull must have the connectors of the contract (docs/own-hull.md): input
``rudderCommand`` and outputs ``heading`` and ``rudderAngle`` (other names: pass
``hull_names``). The result keeps the system's connections, its DefaultExperiment and
the OSP step annotation, so libcosim (libcosimpy ``CosimExecution.from_ssp_file``) runs
it as it is; fmpy.ssp.simulate_ssp needs the parameter values passed to it (it ignores
an SSD's parameter bindings).
"""

from __future__ import annotations

import tempfile
import xml.etree.ElementTree as ET
import zipfile
from pathlib import Path

from fmpy import read_model_description

NS = {
    "ssd": "http://ssp-standard.org/SSP1/SystemStructureDescription",
    "ssc": "http://ssp-standard.org/SSP1/SystemStructureCommon",
    "ssv": "http://ssp-standard.org/SSP1/SystemStructureParameterValues",
    "osp": "http://opensimulationplatform.com/SSP/OSPAnnotations",
}
for _prefix, _uri in NS.items():  # libcosim reads the prefixes literally: keep them
    ET.register_namespace(_prefix, _uri)

_TYPE = {"Real": "Real", "Integer": "Integer", "Enumeration": "Integer", "Boolean": "Boolean", "String": "String"}


def _q(tag):
    prefix, name = tag.split(":")
    return f"{{{NS[prefix]}}}{name}"


def _value_text(kind, value):
    if kind == "Boolean":
        return "true" if value else "false"
    if kind == "Integer":
        return str(int(value))
    if kind == "Real":
        return repr(float(value))
    return str(value)


def _set_parameters(component, description, values):
    """Connectors (kind parameter) and one inline ParameterSet for ``values``."""
    variables = {v.name: v for v in description.modelVariables}
    connectors = component.find("ssd:Connectors", NS)
    present = {c.get("name") for c in connectors}
    for old in component.findall("ssd:ParameterBindings", NS):
        component.remove(old)
    if not values:
        return
    bindings = ET.SubElement(component, _q("ssd:ParameterBindings"))
    binding = ET.SubElement(bindings, _q("ssd:ParameterBinding"))
    parameter_values = ET.SubElement(binding, _q("ssd:ParameterValues"))
    parameter_set = ET.SubElement(parameter_values, _q("ssv:ParameterSet"), version="1.0", name="parameters")
    parameters = ET.SubElement(parameter_set, _q("ssv:Parameters"))
    for name, value in values.items():
        if name not in variables:
            raise KeyError(f"{description.modelName} has no variable '{name}'")
        v = variables[name]
        kind = _TYPE[v.type]
        if v.causality == "parameter" and name not in present:
            connector = ET.SubElement(connectors, _q("ssd:Connector"), name=name, kind="parameter")
            ET.SubElement(connector, _q(f"ssc:{kind}"))
        parameter = ET.SubElement(parameters, _q("ssv:Parameter"), name=name)
        ET.SubElement(parameter, _q(f"ssv:{kind}"), value=_value_text(kind, value))


def with_hull(system_ssp, hull_fmu, out_ssp, hull_parameters=None, autopilot_parameters=None,
              hull_names=("rudderCommand", "heading", "rudderAngle"), ship="ship", autopilot="autopilot"):
    """Writes ``out_ssp``: ``system_ssp`` with its ``ship`` component's FMU replaced
    by ``hull_fmu`` (connectors renamed to ``hull_names``: command input, heading and
    rudder angle outputs), the hull's parameters set to ``hull_parameters`` and the
    autopilot's to its system values updated by ``autopilot_parameters``."""
    hull_fmu, out_ssp = Path(hull_fmu), Path(out_ssp)
    hull = read_model_description(str(hull_fmu), validate=False)
    with zipfile.ZipFile(system_ssp) as z:
        root = ET.fromstring(z.read("SystemStructure.ssd"))
        components = {c.get("name"): c for c in root.iterfind("ssd:System/ssd:Elements/ssd:Component", NS)}
        ship_component, autopilot_component = components[ship], components[autopilot]
        autopilot_source = autopilot_component.get("source")
        autopilot_bytes = z.read(autopilot_source)
    causality = {v.name: v.causality for v in hull.modelVariables}
    command, heading, rudder = hull_names
    for name, wanted in ((command, "input"), (heading, "output"), (rudder, "output")):
        if causality.get(name) != wanted:
            raise ValueError(f"{hull_fmu.name}: '{name}' must be an {wanted} (it is {causality.get(name)})")

    # The hull component: new source, the three connectors, its own parameters.
    source = f"resources/{hull_fmu.name}"
    ship_component.set("source", source)
    connectors = ship_component.find("ssd:Connectors", NS)
    for c in list(connectors):
        connectors.remove(c)
    for name in (heading, rudder, command):
        connector = ET.SubElement(connectors, _q("ssd:Connector"), name=name, kind=causality[name])
        ET.SubElement(connector, _q("ssc:Real"), unit="rad")
    _set_parameters(ship_component, hull, dict(hull_parameters or {}))
    renamed = {"rudderCommand": command, "heading": heading, "rudderAngle": rudder}
    for connection in root.iterfind("ssd:System/ssd:Connections/ssd:Connection", NS):
        for end in ("start", "end"):
            if connection.get(f"{end}Element") == ship:
                connection.set(f"{end}Connector", renamed[connection.get(f"{end}Connector")])

    # The autopilot: its system values, updated.
    with tempfile.TemporaryDirectory() as tmp:
        autopilot_path = Path(tmp) / "autopilot.fmu"
        autopilot_path.write_bytes(autopilot_bytes)
        autopilot_description = read_model_description(str(autopilot_path), validate=False)
    values = {}
    for p in autopilot_component.iterfind(".//ssv:ParameterSet/ssv:Parameters/ssv:Parameter", NS):
        (typed,) = list(p)
        text = typed.get("value")
        values[p.get("name")] = float(text) if typed.tag == _q("ssv:Real") else text
    for name, value in (autopilot_parameters or {}).items():
        values[name] = value
    _set_parameters(autopilot_component, autopilot_description, values)

    out_ssp.parent.mkdir(parents=True, exist_ok=True)
    with zipfile.ZipFile(out_ssp, "w") as out:
        out.writestr("SystemStructure.ssd", ET.tostring(root, xml_declaration=True, encoding="UTF-8"),
                     compress_type=zipfile.ZIP_DEFLATED)
        out.writestr(autopilot_source, autopilot_bytes)
        out.write(hull_fmu, source)
    return out_ssp
