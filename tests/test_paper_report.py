"""docs/paper/REPORT.md is what tools/paper_report.py writes now, from the FMUs as built,
and every figure it shows is committed beside it."""

import importlib.util
import pathlib
import re

ROOT = pathlib.Path(__file__).resolve().parent.parent
COMMITTED = ROOT / "docs" / "paper"


def load_script():
    spec = importlib.util.spec_from_file_location("paper_report", ROOT / "tools" / "paper_report.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_committed_report_matches_the_script(tmp_path, ship_fmu, autopilot_fmu):
    report = load_script().write_report(tmp_path)
    fresh = report.read_text()
    committed = (COMMITTED / "REPORT.md").read_text()
    assert fresh == committed, (
        "docs/paper/REPORT.md is stale: run `.venv/bin/python tools/paper_report.py --out docs/paper`")
    for image in re.findall(r"!\[[^]]*\]\(([^)]+)\)", fresh):
        assert (tmp_path / image).is_file() and (COMMITTED / image).is_file(), image
    for link in re.findall(r"\]\((\.\./[^)]+)\)", fresh):
        assert (COMMITTED / link).resolve().is_file(), link
