#!/usr/bin/env bash
# Instructions per evaluation of the K-1207i's swing angles, counted by callgrind:
# for each variant, the instructions inside `swingarm_bench::evaluate` over 2000 calls
# minus those over 1000 calls, divided by 1000 (one-time costs, such as building the
# reference, cancel). Deterministic: the same binary gives the same counts.
#
#   bench/instructions.sh [VARIANT…]      (default: every variant; needs valgrind)
#   CPU=x86-64-v3 bench/instructions.sh …  (built with -C target-cpu=CPU in its own
#                                           target folder; default: the baseline x86-64)
set -euo pipefail
cd "$(dirname "$0")/.."
if ! command -v valgrind >/dev/null; then
    echo "error: valgrind is not installed (Debian: apt-get install valgrind)" >&2
    exit 1
fi
if [ -n "${CPU:-}" ]; then
    dir=target/cpu-$CPU
    RUSTFLAGS="-C target-cpu=$CPU" cargo build --quiet --release -p swingarm-bench \
        --bin instructions --target-dir "$dir"
    bin=$dir/release/instructions
else
    cargo build --quiet --release -p swingarm-bench --bin instructions
    bin=${CARGO_TARGET_DIR:-target}/release/instructions
fi
count() {
    valgrind --tool=callgrind --callgrind-out-file=/dev/null \
        --toggle-collect='swingarm_bench::evaluate' "$bin" "$1" "$2" 2>&1 |
        sed -n 's/.*Collected : *\([0-9]*\).*/\1/p'
}
variants=("$@")
if [ ${#variants[@]} -eq 0 ]; then
    mapfile -t variants < <("$bin" --list)
fi
printf '%-28s %12s\n' variant instructions
for v in "${variants[@]}"; do
    a=$(count "$v" 1000)
    b=$(count "$v" 2000)
    printf '%-28s %12d\n' "$v" $(((b - a) / 1000))
done
