#!/usr/bin/env bash
# The generated C of the K-1207i on the peer bench, beside the generated Rust: two copies of
# the harness (the folder given, default ../shared/peer-bench beside the checkout), run one
# after the other on the same machine:
#   target/peer-bench-c/rust : the harness as it is ("swingarm" is generated/src/k1207i.rs);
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
for language in rust c; do
    echo "== swingarm as $language"
    OUT=$root/$language "$root/$language/harness/run.sh" "$project" |
        sed -n '/^swingarm vs best peer/,$p'
done
