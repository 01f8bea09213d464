#!/usr/bin/env bash
# The generated C of the K-1207i on the peer bench, beside the generated Rust in the same run:
# a copy of the harness (the folder given, default ../shared/peer-bench beside the checkout)
# in target/peer-bench-c/harness with one implementation more, "swingarm_c":
# generated/c/k1207i.c compiled by gcc with the C peers' flags (-O3, -march=native for the
# times, -march=x86-64-v3 for the instructions) behind bench/c/sa_c_wrap.c. "swingarm" stays
# the generated Rust, its joint-2 variants bound to the flat per-joint entry points as the
# C's are (the change the harness's README allows once those exist). Every implementation
# is timed interleaved round by round in the same processes; the table printed at the end
# gives the C's and the Rust's ratios to the best peer.
#
#   bench/peer_c.sh [HARNESS]        results in target/peer-bench-c/results/
set -euo pipefail
cd "$(dirname "$0")/.."
project=$(pwd)
harness=$(cd "${1:-../shared/peer-bench}" && pwd)
out=$project/target/peer-bench-c
copy=$out/harness
rm -rf "$copy"
mkdir -p "$out"
cp -r "$harness" "$copy"
chmod -R u+w "$copy"
fail() {
    echo "peer_c.sh: the harness's $1 is not the one this script knows; cannot bind the C" >&2
    exit 1
}
# Cargo locks optional: a harness without one resolves the peers' dependencies afresh.
sed -i 's|^  cat "$H/$2/Cargo.lock" > "$C/$1/Cargo.lock"$|  [ ! -f "$H/$2/Cargo.lock" ] \|\| cat "$H/$2/Cargo.lock" > "$C/$1/Cargo.lock"|' \
    "$copy/build.sh"
# The C objects join the C peers' objects, which every bench binary links.
sed -i 's|^  objs+=("$B/sf_wrap.o" "$B/cas_wrap.o" "$B/sympy_wrap.o")$|&\
  gcc $F -c "$PROJECT/generated/c/k1207i.c" -o "$B/sac_k1207i.o"\
  gcc $F -I"$PROJECT/generated/c" -c "$PROJECT/bench/c/sa_c_wrap.c" -o "$B/sac_wrap.o"\
  objs+=("$B/sac_k1207i.o" "$B/sac_wrap.o")|' "$copy/build.sh"
grep -q 'sac_wrap.o' "$copy/build.sh" || fail build.sh
sed -i 's|^DECL(sa)$|DECL(sa) DECL(sac)|; s|^          REG(sa, "swingarm"),$|&\n          REG(sac, "swingarm_c"),|' \
    "$copy/cpp/bench.cpp"
grep -q 'REG(sac, "swingarm_c")' "$copy/cpp/bench.cpp" || fail cpp/bench.cpp
sed -i 's|^    swingarm) fn=sa_$variant; rust=1;;|    swingarm_c) fn=sac_$variant;;\n&|' "$copy/callgrind.sh"
grep -q 'swingarm_c) fn=sac_' "$copy/callgrind.sh" || fail callgrind.sh
binding=$copy/rust_swingarm/src/lib.rs
grep -q '^// ---- Joint-2 binding' "$binding" || fail rust_swingarm/src/lib.rs
sed -i '/^\/\/ ---- Joint-2 binding/,$d; s/^use swingarm::{Config, Swing};$//' "$binding"
cat >> "$binding" <<'RUST'
// ---- Joint-2 binding: the flat per-joint entry points (bench/peer_c.sh).
#[no_mangle]
pub unsafe extern "C" fn sa_j2_tgh(q: *const f64, t: *mut f64, g: *mut f64, h: *mut f64) {
    let _ = K1207i::hessian_joint_2_into(qin(q), arr::<1>(t), arr::<7>(g), arr::<49>(h));
}
#[no_mangle]
pub unsafe extern "C" fn sa_j2_tg(q: *const f64, t: *mut f64, g: *mut f64, _h: *mut f64) {
    let _ = K1207i::gradient_joint_2_into(qin(q), arr::<1>(t), arr::<7>(g));
}
#[no_mangle]
pub unsafe extern "C" fn sa_j2_t(q: *const f64, t: *mut f64, _g: *mut f64, _h: *mut f64) {
    let _ = K1207i::value_joint_2_into(qin(q), arr::<1>(t));
}
RUST
# run.sh's own summary stops where valgrind cannot decode the v3 Rust build; the table
# below is made from the raw results either way.
OUT=$out "$copy/run.sh" "$project" >"$out/run.log" 2>&1
OUT=$out python3 "$project/bench/c/table.py"
