#!/usr/bin/env bash
# The Windows binaries of the packaged FMUs (FMI 2.0 and FMI 3.0), run under Wine;
# called by tests/run.sh.
#
#   bash tests/win64.sh install   # the Rust target, the mingw-w64 linker and Wine, when missing
#   bash tests/win64.sh check     # after build-fmu --platform win64 and a release build
#
# `check` cross-compiles the conformance crate's platform_check program for Windows and
# runs it under Wine against the Windows DLLs unpacked from the FMI 2.0 archives
# target/fmu/*.fmu (binaries/win64) and the FMI 3.0 archives target/fmu/fmi3/*.fmu
# (binaries/x86_64-windows), and natively against the Linux ones: through both C APIs,
# the state-machine and bad-argument checks of every FMU, the closed loop of Fig. 8
# (full load, calm and Hs = 7 m, 600 s; the FMI 3.0 loop bit for bit the FMI 2.0 one),
# the trajectories of both platforms within 1e-9 rad, and FMU states serialized on each
# platform restored on the other, continuing the same trajectory.
#
# `install` exits 0 when everything is there (installing what is missing with rustup
# and apt-get), and 2 when it cannot install (not root, no apt-get) outside CI, so that
# tests/run.sh says it skipped win64. Under CI (CI set) it never skips: a missing
# dependency it cannot install is an error.
set -euo pipefail
cd "$(dirname "$0")/.."

TARGET=x86_64-pc-windows-gnu
MINGW_GCC=x86_64-w64-mingw32-gcc

wine_command() {
    command -v wine64 && return 0
    # Debian's wine64 package installs the loader here; the `wine` wrapper is optional.
    [ -x /usr/lib/wine/wine64 ] && echo /usr/lib/wine/wine64 && return 0
    return 1
}

have_target() {
    local libdir
    libdir=$(rustc --print target-libdir --target "$TARGET" 2>/dev/null) || return 1
    compgen -G "$libdir/libstd-*.rlib" >/dev/null
}

cannot_install() {
    if [ -n "${CI:-}" ]; then
        echo "tests/win64.sh: error: $1 is missing and cannot be installed here (CI is set, so this is not skipped)" >&2
        exit 1
    fi
    echo "tests/win64.sh: SKIPPED the win64 check: $1 is missing and cannot be installed here (not root or no apt-get)"
    exit 2
}

install() {
    if ! have_target; then
        command -v rustup >/dev/null || cannot_install "the Rust target $TARGET (no rustup)"
        echo "tests/win64.sh: rustup target add $TARGET"
        rustup target add "$TARGET"
    fi
    local packages=()
    command -v "$MINGW_GCC" >/dev/null || packages+=(gcc-mingw-w64-x86-64)
    wine_command >/dev/null || packages+=(wine64)
    if [ ${#packages[@]} -gt 0 ]; then
        if [ "$(id -u)" != 0 ] || ! command -v apt-get >/dev/null; then
            cannot_install "${packages[*]}"
        fi
        echo "tests/win64.sh: apt-get install ${packages[*]}"
        apt-get update -qq
        DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${packages[@]}" >/dev/null
    fi
}

check() {
    local wine out exe native
    wine=$(wine_command) || { echo "tests/win64.sh: error: no wine64; run tests/win64.sh install" >&2; exit 1; }
    local target_dir=${CARGO_TARGET_DIR:-target}
    # Absolute, so that WINEPREFIX below is right for a relative or absolute target dir.
    case $target_dir in /*) ;; *) target_dir=$PWD/$target_dir ;; esac
    out=$target_dir/platform-check
    rm -rf "$out"
    cargo build --release -p fmu-conformance --bin platform_check
    cargo build --release --target "$TARGET" -p fmu-conformance --bin platform_check
    native=$target_dir/release/platform_check
    exe=$target_dir/$TARGET/release/platform_check.exe
    # Test-only: Wine 8 has no bcryptprimitives.dll (Windows 10's ProcessPrng, which
    # Rust's std imports); the shim sits next to the test program, never in an FMU.
    "$MINGW_GCC" -O2 -shared -o "$(dirname "$exe")/bcryptprimitives.dll" tests/wine/bcryptprimitives.c -ladvapi32
    export WINEPREFIX=${WINEPREFIX:-$target_dir/wine-prefix} WINEDEBUG=${WINEDEBUG:--all}
    local fmus=$target_dir/fmu
    "$native" record "$fmus" "$out/linux64"
    "$wine" "$exe" record "$fmus" "$out/win64"
    "$wine" "$exe" resume "$fmus" "$out/linux64" "$out/win64-from-linux64"
    "$native" resume "$fmus" "$out/win64" "$out/linux64-from-win64"
    "$native" compare "$out/linux64" "$out/win64" "$out/win64-from-linux64" "$out/linux64-from-win64"
    echo "tests/win64.sh: win64 ok"
}

case "${1:-}" in
    install) install ;;
    check) check ;;
    *) echo "usage: bash tests/win64.sh install|check" >&2; exit 64 ;;
esac
