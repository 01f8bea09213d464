#!/usr/bin/env bash
# Instructions of one controller step, counted by callgrind, at the steps worth measuring
# of each bundled scenario: per phase, the first step and the three with the most calls of
# the arm (`control_step --worst`, the counts `tests/control_work.rs` bounds). Each step is
# a copy of the controller paused at that tick, stepped once inside
# `swingarm_bench::control::step_*`; callgrind collects only inside that function and
# dumps after each call, so every dump is one step. Deterministic: the same binary gives
# the same counts, whatever the machine's load.
#
#   bench/control_instructions.sh [SCENARIO…]    (default: all three; needs valgrind)
set -euo pipefail
cd "$(dirname "$0")/.."
if ! command -v valgrind >/dev/null; then
    echo "error: valgrind is not installed (Debian: apt-get install valgrind)" >&2
    exit 1
fi
cargo build --quiet --release -p swingarm-bench --bin control_step
bin=target/release/control_step
scenarios=("$@")
if [ ${#scenarios[@]} -eq 0 ]; then
    scenarios=(planar-fig5 planar-line k1207i-joint2)
fi
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
printf '%-14s %8s %-12s %6s %12s\n' scenario tick phase calls instructions
worst=0
for s in "${scenarios[@]}"; do
    case "$s" in
        k1207i-*) step='swingarm_bench::control::step_k1207i' ;;
        *) step='swingarm_bench::control::step_planar3r' ;;
    esac
    mapfile -t picked < <("$bin" --worst "$s")
    ticks=()
    for line in "${picked[@]}"; do
        ticks+=("${line%% *}")
    done
    rm -f "$out"/cg.*
    valgrind --tool=callgrind --callgrind-out-file="$out/cg" --collect-atstart=no \
        --toggle-collect="$step" --dump-after="$step" "$bin" "$s" "${ticks[@]}" >/dev/null 2>&1
    for i in "${!picked[@]}"; do
        read -r tick phase calls <<<"${picked[$i]}"
        n=$(sed -n 's/^summary: *\([0-9]*\)/\1/p' "$out/cg.$((i + 1))")
        printf '%-14s %8d %-12s %6d %12d\n' "$s" "$tick" "$phase" "$calls" "$n"
        if [ "$n" -gt "$worst" ]; then
            worst=$n
            where="$s tick $tick ($phase)"
        fi
    done
done
echo "worst step: $worst instructions, $where"
