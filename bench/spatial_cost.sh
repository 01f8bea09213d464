#!/usr/bin/env bash
# Cost of the spatial post-failure workspaces (issue 22, `swingarm workspace --voxel H`,
# every joint, every mode) against the voxel size and against the joint count: CPU
# seconds (user + system, all threads) and peak memory of the release CLI, one run each.
# CPU time, unlike the wall clock, hardly depends on what else the machine runs.
#
#   bench/spatial_cost.sh [VOXEL…]     (default 0.16 0.08 0.04: the K-1207i at each,
#                                       then every bundled spatial arm at the first)
#   SWINGARM=path/to/swingarm bench/spatial_cost.sh …   (another build of the CLI)
set -euo pipefail
cd "$(dirname "$0")/.."
if [ ! -x /usr/bin/time ]; then
    echo "error: GNU time is not installed at /usr/bin/time (Debian: apt-get install time)" >&2
    exit 1
fi
voxels=("$@")
if [ ${#voxels[@]} -eq 0 ]; then
    voxels=(0.16 0.08 0.04)
fi
if [ -z "${SWINGARM:-}" ]; then
    cargo build --quiet --release -p swingarm-cli
    SWINGARM=target/release/swingarm
fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
run() { # robot voxel
    /usr/bin/time -f '%U %S %M %e' -o "$work/time" \
        "$SWINGARM" workspace "robots/$1.toml" --voxel "$2" >/dev/null 2>&1
    read -r user system kilobytes wall <"$work/time"
    awk -v r="$1" -v h="$2" -v u="$user" -v s="$system" -v k="$kilobytes" -v w="$wall" \
        'BEGIN { printf "%-8s %8s %10.1f %10.1f %10.1f\n", r, h, u + s, w, k / 1024 }'
}
printf '%-8s %8s %10s %10s %10s\n' robot "voxel m" "CPU s" "wall s" "peak MB"
for h in "${voxels[@]}"; do
    run k1207i "$h"
done
echo "# joint count, at ${voxels[0]} m"
for robot in ur5 panda xarm7; do
    run "$robot" "${voxels[0]}"
done
