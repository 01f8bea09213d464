#!/usr/bin/env bash
# The generated C of the K-1207i on the peer bench, beside the generated Rust: two copies of
# the harness (the folder given, default ../shared/peer-bench beside the checkout), run one
# after the other on the same machine:
#   target/peer-bench-c/rust : the harness ("swingarm" is generated/src/k1207i.rs), its joint-2
#                              variants bound to the flat per-joint entry points;
#   target/peer-bench-c/c    : "swingarm" is generated/c/k1207i.c, compiled by gcc with the C
#                              peers' flags (-O3, -march=native for the times,
#                              -march=x86-64-v3 for the instructions) behind
#                              bench/c/sa_c_wrap.c, instead of the Rust.
# Each run's table compares its swingarm with the same peers, so the two tables' ratios are
# the Rust's and the C's lead over the peers.
#
#   bench/peer_c.sh [HARNESS]        tables in target/peer-bench-c/{rust,c}/results/table.txt
set -euo pipefail
cd "$(dirname "$0")/.."
project=$(pwd)
harness=$(cd "${1:-../shared/peer-bench}" && pwd)
root=$project/target/peer-bench-c
# A copy of the harness in $1/harness, writable, its Cargo locks optional (a harness
# without one resolves the peers' dependencies afresh).
copy() {
    rm -rf "$1/harness"
    mkdir -p "$1"
    cp -r "$harness" "$1/harness"
    chmod -R u+w "$1/harness"
    sed -i 's|^  cat "$H/$2/Cargo.lock" > "$C/$1/Cargo.lock"$|  [ ! -f "$H/$2/Cargo.lock" ] \|\| cat "$H/$2/Cargo.lock" > "$C/$1/Cargo.lock"|' \
        "$1/harness/build.sh"
}
copy "$root/rust"
copy "$root/c"
# The Rust's joint-2 variants through the flat per-joint entry points, as the C's are and as
# the harness's README says the binding is to be changed once they exist (its "Joint-2
# binding"; symbols and layout unchanged).
binding=$root/rust/harness/rust_swingarm/src/lib.rs
grep -q '^// ---- Joint-2 binding' "$binding" || {
    echo "peer_c.sh: the harness's Rust binding has no Joint-2 section" >&2
    exit 1
}
sed -i '/^\/\/ ---- Joint-2 binding/,$d' "$binding"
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
build=$root/c/harness/build.sh
# The Rust staticlib of the project is not built; the C objects join the C peers' objects
# (which every bench binary links, the callgrind ones too).
sed -i 's/for n in sf wf swingarm; do/for n in sf wf; do/' "$build"
sed -i 's|^  objs+=("$B/sf_wrap.o" "$B/cas_wrap.o" "$B/sympy_wrap.o")$|&\
  gcc $F -c "$PROJECT/generated/c/k1207i.c" -o "$B/sa_k1207i.o"\
  gcc $F -I"$PROJECT/generated/c" -c "$PROJECT/bench/c/sa_c_wrap.c" -o "$B/sa_c_wrap.o"\
  objs+=("$B/sa_k1207i.o" "$B/sa_c_wrap.o")|' "$build"
if ! grep -q 'sa_c_wrap.o' "$build" || ! grep -q 'for n in sf wf; do' "$build"; then
    echo "peer_c.sh: the harness's build.sh is not the one this script knows; cannot bind the C" >&2
    exit 1
fi
# run.sh's summary of the Rust stops where valgrind cannot decode the v3 Rust build; the
# compact table is printed from the raw results either way.
for language in rust c; do
    echo "== swingarm as $language"
    OUT=$root/$language "$root/$language/harness/run.sh" "$project" >"$root/$language.log" 2>&1
    OUT=$root/$language python3 "$root/$language/harness/table.py"
done
