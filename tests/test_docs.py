"""The README and docs/ show what the code produces now: the interface tables are
generated from model-descriptions/, and the Fig. 8 metrics from a fresh co-simulation."""

import pathlib
import sys

ROOT = pathlib.Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "tools"))

import fig8  # noqa: E402
import interface_tables  # noqa: E402


def test_readme_interface_tables_are_generated_from_the_model_descriptions():
    readme = (ROOT / "README.md").read_text()
    assert interface_tables.rewrite(readme) == readme, "run: python3 tools/interface_tables.py --write"
    for model in interface_tables.MODELS:
        assert interface_tables.marked(model) in readme


def test_fig8_metrics_in_readme_and_docs_are_current(ship_fmu, autopilot_fmu):
    table = fig8.metrics_table(fig8.run_all(ship_fmu, autopilot_fmu))
    assert (ROOT / "docs" / "fig8-metrics.md").read_text() == table, "run: .venv/bin/python tools/fig8.py --docs"
    readme = (ROOT / "README.md").read_text()
    assert fig8.with_metrics(readme, table) == readme, "run: .venv/bin/python tools/fig8.py --docs"
