"""No leaks and flat memory, CI-sized: tests/leaks.sh with 1,000 cycles under valgrind
(10,000 take about 2.5 minutes; run `bash tests/leaks.sh` by hand, figures in
docs/performance.md) and 100,000 cycles for the resident-memory check."""

import pathlib
import shutil
import subprocess

import pytest

ROOT = pathlib.Path(__file__).resolve().parent.parent


@pytest.mark.skipif(shutil.which("valgrind") is None, reason="valgrind is not installed")
def test_instantiate_step_serialize_free_loop_leaks_nothing_and_stays_flat():
    result = subprocess.run(
        ["bash", str(ROOT / "tests" / "leaks.sh"), "1000", "100000"],
        cwd=ROOT, capture_output=True, text=True, timeout=600,
    )
    output = result.stdout + result.stderr
    assert result.returncode == 0, output
    assert "no leak and no memory error" in output, output
    assert "resident memory flat" in output, output
