#!/usr/bin/env bash
# Mutation testing (issue 14) with cargo-mutants 27 over the crates of the FMUs:
# fmi2-description, fmi2-sys, fmi2-export, fmi2-host, ship-waves, fmu-ship, fmu-kvlcc2,
# fmu-autopilot, fmu-pid-autopilot, heading-control (.cargo/mutants.toml: what is examined
# and the equivalent mutants excluded, each with its reason). Results in
# target/mutants/<crate>[-<k>of<n>]/.
#
#   cargo install --locked cargo-mutants --version '^27'   # once
#   bash tools/mutants.sh                          # every crate, whole (hours: ~3,500 mutants)
#   bash tools/mutants.sh fmu-ship 3/8             # one crate, shard 3 of 8 (0-based k/n)
#   bash tools/mutants.sh fmi2-host - -f fmi2-host/src/log.rs   # extra cargo-mutants args
#
# MUTANTS_JOBS (default 1) mutants built at once; CARGO_BUILD_JOBS (default 1) per build.
# Each crate is tested with its own tests (-p); the FMPy suite is not run per mutant.
# Exit status: 0 when every viable mutant was caught, 2 when some survived (cargo-mutants'
# own codes otherwise).
set -uo pipefail
cd "$(dirname "$0")/.."

if ! cargo mutants --version >/dev/null 2>&1; then
    echo "tools/mutants.sh: cargo-mutants is missing: cargo install --locked cargo-mutants --version '^27'" >&2
    exit 1
fi
export CARGO_BUILD_JOBS="${CARGO_BUILD_JOBS:-1}"
jobs="${MUTANTS_JOBS:-1}"
crates=(fmi2-description fmi2-sys fmi2-export fmi2-host ship-waves fmu-ship fmu-kvlcc2 fmu-autopilot fmu-pid-autopilot heading-control)
if [ $# -ge 1 ]; then
    crates=("$1")
fi
shard="${2:--}"
shift $(( $# >= 2 ? 2 : $# ))

status=0
for crate in "${crates[@]}"; do
    out="target/mutants/$crate"
    shard_args=()
    if [ "$shard" != "-" ]; then
        shard_args=(--shard "$shard")
        out="$out-${shard/\//of}"
    fi
    mkdir -p "$out"
    start=$(date +%s)
    cargo mutants --package "$crate" --jobs "$jobs" --output "$out" "${shard_args[@]}" "$@"
    code=$?
    end=$(date +%s)
    echo "tools/mutants.sh: $crate ${shard}: exit $code in $(( end - start )) s; see $out/mutants.out/{caught,missed,unviable,timeout}.txt"
    if [ "$code" -ne 0 ] && [ "$status" -eq 0 ]; then
        status=$code
    fi
done
exit "$status"
