#!/usr/bin/env bash
# The test command of README.md: builds and checks the FMUs, runs the Rust tests, then
# the FMPy test suite in a local virtual environment (.venv, created on first use).
set -euo pipefail
cd "$(dirname "$0")/.."

cargo run --release -p build-fmu
cargo test --workspace --release

if [ ! -x .venv/bin/python ]; then
    python3 -m venv .venv
fi
.venv/bin/python -m pip install --quiet --disable-pip-version-check -r tests/requirements.txt
.venv/bin/python -m pytest tests "$@"
