#!/usr/bin/env bash
# The test command of README.md: builds and checks the FMUs, runs the Rust tests, then
# the FMPy test suite in a local virtual environment (.venv, created on first use).
set -euo pipefail
cd "$(dirname "$0")/.."

# win64 binaries in every FMU, checked under Wine below: install the Rust target, the
# mingw-w64 linker and Wine when missing (exit status 2: cannot, outside CI; skipped).
win64_status=0
bash tests/win64.sh install || win64_status=$?
case $win64_status in
    0) cargo run --release -p build-fmu -- --platform win64 ;;
    2) cargo run --release -p build-fmu ;;
    *) exit "$win64_status" ;;
esac

# importer-check (a test-only crate) builds the Rust `fmi` crate, whose fmi-sys build
# runs bindgen and needs libclang. The build above does not; install it only here, and
# only when missing.
have_libclang() {
    [ -n "${LIBCLANG_PATH:-}" ] && return 0
    if command -v dpkg >/dev/null; then
        # The library alone is not enough: bindgen also needs clang's own headers.
        dpkg -s libclang-dev >/dev/null 2>&1
    else
        # (no grep -q: with pipefail, ldconfig's SIGPIPE would count as not found)
        ldconfig -p 2>/dev/null | grep -E 'libclang(\.so|-[0-9][0-9.]*\.so)' >/dev/null
    fi
}
if ! have_libclang; then
    echo "tests/run.sh: installing libclang-dev (needed by the Rust fmi crate's bindgen)"
    apt-get update -qq
    DEBIAN_FRONTEND=noninteractive apt-get install -y -qq libclang-dev
fi
# tests/test_no_leaks.py runs the FMU under valgrind (under CI a missing valgrind is a
# failure, not a skip): install it here, only when missing, as libclang-dev above.
if ! command -v valgrind >/dev/null; then
    echo "tests/run.sh: installing valgrind (needed by tests/test_no_leaks.py)"
    apt-get update -qq
    DEBIAN_FRONTEND=noninteractive apt-get install -y -qq valgrind
fi
# Also writes target/importer-check/rust-fmi-*.csv and rust-fmi3-*.csv, read by
# tests/test_importers.py.
cargo test --workspace --release

if [ "$win64_status" = 0 ]; then
    bash tests/win64.sh check
fi

if [ ! -x .venv/bin/python ]; then
    python3 -m venv .venv
fi
.venv/bin/python -m pip install --quiet --disable-pip-version-check -r tests/requirements.txt
.venv/bin/python -m pytest tests "$@"
