#!/usr/bin/env bash
# Compile cost of a general spatial chain (axes alternating between z and y, rpy offsets
# with no quarter turn; `swingarm_bench::chain`) for 2 to 12 joints: wall time and peak
# memory of `swingarm compile` (the release CLI), one run each, written to a temporary
# folder. Run it on an idle machine and compare rows within one run.
#
#   bench/compile_cost.sh [FIRST [LAST]]     (default 2 12; needs GNU time)
#   SWINGARM=path/to/swingarm bench/compile_cost.sh   (another build of the CLI)
set -euo pipefail
cd "$(dirname "$0")/.."
if [ ! -x /usr/bin/time ]; then
    echo "error: GNU time is not installed at /usr/bin/time (Debian: apt-get install time)" >&2
    exit 1
fi
first=${1:-2}
last=${2:-12}
cargo build --quiet --release -p swingarm-bench --bin chain
if [ -z "${SWINGARM:-}" ]; then
    cargo build --quiet --release -p swingarm-cli
    SWINGARM=target/release/swingarm
fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
printf '%-7s %10s %14s %12s\n' joints "time (s)" "peak (MB)" "lines out"
for n in $(seq "$first" "$last"); do
    target/release/chain "$n" >"$work/chain$n.urdf"
    /usr/bin/time -f '%e %M' -o "$work/time" \
        "$SWINGARM" compile "$work/chain$n.urdf" -o "$work/chain$n.rs" >/dev/null 2>&1
    read -r seconds kilobytes <"$work/time"
    megabytes=$(awk -v k="$kilobytes" 'BEGIN { printf "%.1f", k / 1024 }')
    printf '%-7s %10s %14s %12s\n' "$n" "$seconds" "$megabytes" "$(wc -l <"$work/chain$n.rs")"
done
