#!/usr/bin/env bash
# The Python package's build and tests, run by .ci/run after `cargo test --workspace`
# (which builds the command line the tests compare with); on its own it builds that first.
set -euo pipefail
cd "$(dirname "$0")/.."
export SWINGARM_CI=1
cargo build -p swingarm-cli
# A venv under target/ with pinned build and test tools (maturin from the Python registry).
venv=target/python-venv
if ! python3 -c "import ensurepip, venv" >/dev/null 2>&1; then
  apt-get update -qq; DEBIAN_FRONTEND=noninteractive apt-get install -y -qq python3-venv python3-pip >/dev/null
fi
[ -x "$venv/bin/python" ] || python3 -m venv "$venv"
"$venv/bin/pip" install --quiet --disable-pip-version-check maturin==1.16.0 numpy==2.4.6 \
  pytest==9.2.0 "dask[distributed]==2026.11.0"
# The README's `pip install ./python`, in cargo's dev profile (the workspace's optimised
# packages stay optimised): the package is a member of the workspace, so the wheel's build
# reuses what `cargo test` built in target/ and compiles little more than PyO3 and itself.
PATH="$PWD/$venv/bin:$PATH" MATURIN_PEP517_ARGS="--profile dev" "$venv/bin/pip" install --quiet \
  --disable-pip-version-check --no-build-isolation --no-deps --force-reinstall ./python
SWINGARM_CLI="$PWD/target/debug/swingarm" "$venv/bin/python" -m pytest python/tests -q -p no:cacheprovider
