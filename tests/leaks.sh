#!/usr/bin/env bash
# No leaks: NomotoShip's C APIs (FMI 2.0 and FMI 3.0) in an instantiate/step/serialize/free loop under
# valgrind (definite, indirect and possible leaks, and memory errors, fail), then the
# same loop without valgrind printing its resident memory, which must stay flat.
#   bash tests/leaks.sh [cycles under valgrind, default 10000] [cycles for the RSS run, default 1000000]
# (0 cycles skips that part; under CI a missing valgrind fails)
set -euo pipefail
cd "$(dirname "$0")/.."
cycles="${1:-10000}"
rss_cycles="${2:-1000000}"

cargo build --quiet --release -p fmu-conformance --example leak_cycles
binary=target/release/examples/leak_cycles

if [ "$cycles" -gt 0 ]; then
    if command -v valgrind >/dev/null; then
        start=$(date +%s%N)
        valgrind --quiet --leak-check=full --show-leak-kinds=definite,indirect,possible \
            --errors-for-leak-kinds=definite,indirect,possible --error-exitcode=1 \
            "$binary" "$cycles"
        end=$(date +%s%N)
        echo "leaks.sh: valgrind: $cycles cycles, no leak and no memory error, $(( (end - start) / 1000000 )) ms"
    elif [ -n "${CI:-}" ]; then
        echo "leaks.sh: error: valgrind is not installed (CI is set, so this is not skipped)" >&2
        exit 1
    else
        echo "leaks.sh: valgrind is not installed; skipping the valgrind run" >&2
    fi
fi

if [ "$rss_cycles" -gt 0 ]; then
    "$binary" "$rss_cycles" --rss | tee /tmp/leaks-rss.$$
    # Flat: the last tenth is no more than 64 KiB above the second tenth (after warm-up).
    second=$(awk '/resident/ {print $4}' /tmp/leaks-rss.$$ | sed -n 2p)
    last=$(awk '/resident/ {print $4}' /tmp/leaks-rss.$$ | tail -1)
    rm -f /tmp/leaks-rss.$$
    if [ "$((last - second))" -gt 64 ]; then
        echo "leaks.sh: resident memory grew from $second KiB to $last KiB" >&2
        exit 1
    fi
    echo "leaks.sh: resident memory flat ($second KiB -> $last KiB over $rss_cycles cycles)"
fi
