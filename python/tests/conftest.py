"""Shared fixtures of the Python package's tests: the package itself, the command line to
compare with, the repository's robots. Under SWINGARM_CI (which .ci/run sets after
installing what the tests need) a missing piece fails the tests instead of skipping them."""

import json
import os
import pathlib
import subprocess

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
ROBOTS = ROOT / "robots"
CI = bool(os.environ.get("SWINGARM_CI"))


def missing(what: str, how: str):
    """Fails under SWINGARM_CI, else skips with one line saying what and how to get it."""
    message = f"{what} is missing ({how})"
    if CI:
        pytest.fail(message + " and SWINGARM_CI is set", pytrace=False)
    pytest.skip(message)


def cli_path():
    """The command line binary: $SWINGARM_CLI, else target/{release,debug}/swingarm."""
    given = os.environ.get("SWINGARM_CLI")
    candidates = [pathlib.Path(given)] if given else [
        ROOT / "target" / "release" / "swingarm",
        ROOT / "target" / "debug" / "swingarm",
    ]
    for path in candidates:
        if path.is_file():
            return path
    return None


@pytest.fixture(scope="session")
def cli():
    """Runs the command line: `cli(args…)` gives its JSON, `cli.fails(args…)` its error."""
    path = cli_path()
    if path is None:
        missing("the swingarm command line", "cargo build -p swingarm-cli, or set SWINGARM_CLI")

    class Cli:
        def __call__(self, *args):
            done = subprocess.run([path, *map(str, args), "--json"], capture_output=True, text=True)
            assert done.returncode == 0, done.stderr
            return json.loads(done.stdout)

        def text(self, *args):
            done = subprocess.run([path, *map(str, args)], capture_output=True, text=True)
            assert done.returncode == 0, done.stderr
            return done.stdout

        def fails(self, *args):
            done = subprocess.run([path, *map(str, args)], capture_output=True, text=True)
            assert done.returncode != 0, done.stdout
            return done.stderr.strip().removeprefix("error: ")

    return Cli()


@pytest.fixture(scope="session")
def swingarm():
    """The installed package."""
    try:
        import swingarm as package
    except ImportError as e:
        missing(f"the swingarm package ({e})", "pip install ./python")
    return package


def plain(value):
    """A report with numpy arrays as lists, to compare with the command line's JSON."""
    import numpy as np

    if isinstance(value, np.ndarray):
        return value.tolist()
    if isinstance(value, dict):
        return {k: plain(v) for k, v in value.items()}
    if isinstance(value, list):
        return [plain(v) for v in value]
    return value


def q_text(q):
    """A configuration as the command line's --q (exact: repr round-trips)."""
    return ",".join(repr(float(x)) for x in q)
