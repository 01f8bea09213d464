#!/usr/bin/env bash
# The Python package's build and tests, as .ci/run will run them once they fit its budget.
set -euo pipefail
cd "$(dirname "$0")/.."
export SWINGARM_CI=1
cargo build -p swingarm-cli
# The Python package (python/, its own workspace and lockfile): its wheel built once by
# maturin (release) into target/python, installed into a venv under target/ with pinned
# test tools; pytest compares it with the command line the tests above built.
venv=target/python-venv
if ! python3 -c "import ensurepip, venv" >/dev/null 2>&1; then
  apt-get update -qq; DEBIAN_FRONTEND=noninteractive apt-get install -y -qq python3-venv python3-pip >/dev/null
fi
[ -x "$venv/bin/python" ] || python3 -m venv "$venv"
"$venv/bin/pip" install --quiet --disable-pip-version-check maturin==1.16.0 numpy==2.4.6 \
  pytest==9.2.0 "dask[distributed]==2026.11.0"
PATH="$PWD/$venv/bin:$PATH" CARGO_TARGET_DIR="$PWD/target/python" "$venv/bin/pip" install --quiet --disable-pip-version-check \
  --no-build-isolation --no-deps --force-reinstall ./python
SWINGARM_CLI="$PWD/target/debug/swingarm" "$venv/bin/python" -m pytest python/tests -q -p no:cacheprovider
