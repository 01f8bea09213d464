#!/usr/bin/env bash
# The Python package's build and tests. .ci/run runs it after `cargo test --workspace`,
# with SWINGARM_CLI naming the command line that step built; on its own it builds the
# workspace's binaries first (the same features as the wheel's build, so that build
# compiles only the package itself on top).
set -euo pipefail
cd "$(dirname "$0")/.."
export SWINGARM_CI=1
if [ -z "${SWINGARM_CLI:-}" ]; then
  cargo build --workspace --bins
  export SWINGARM_CLI="$PWD/target/debug/swingarm"
fi
# A venv under target/ with pinned build and test tools (maturin from the Python registry).
venv=target/python-venv
if ! python3 -c "import ensurepip, venv" >/dev/null 2>&1; then
  apt-get update -qq; DEBIAN_FRONTEND=noninteractive apt-get install -y -qq python3-venv python3-pip >/dev/null
fi
[ -x "$venv/bin/python" ] || python3 -m venv "$venv"
"$venv/bin/pip" install --quiet --disable-pip-version-check maturin==1.16.0 numpy==2.4.6 \
  pytest==9.2.0 "dask[distributed]==2026.11.0"
# The README's `pip install ./python`, in cargo's dev profile (the workspace's optimised
# packages stay optimised), into the workspace's target/. (After `cargo test` it compiles
# the workspace's libraries once more: tests' dev-dependencies unify other features.)
PATH="$PWD/$venv/bin:$PATH" MATURIN_PEP517_ARGS="--profile dev" "$venv/bin/pip" install --quiet \
  --disable-pip-version-check --no-build-isolation --no-deps --force-reinstall ./python
"$venv/bin/python" -m pytest python/tests -q -p no:cacheprovider
