"""The distributed sweep of `examples/dask_ranges.py` on a local cluster of two worker
processes gives exactly what the serial loop gives."""

import importlib.util
import pathlib

import pytest
from conftest import ROBOTS, missing, plain

EXAMPLE = pathlib.Path(__file__).resolve().parents[1] / "examples" / "dask_ranges.py"


def example():
    spec = importlib.util.spec_from_file_location("dask_ranges", EXAMPLE)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_local_cluster_equals_the_serial_loop(swingarm):
    try:
        import dask.distributed  # noqa: F401
    except ImportError:
        missing("dask.distributed", "pip install 'dask[distributed]'")
    sweep = example()
    arms = ["Planar3R", "K1207i", "UR5", str(ROBOTS / "planar3r.toml")]
    distributed = sweep.local_sweep(arms, workers=2)
    serial = sweep.serial(arms)
    assert list(distributed) == arms
    for arm in arms:
        assert plain(distributed[arm]) == plain(serial[arm]), arm
    assert plain(distributed["Planar3R"]) == plain(distributed[str(ROBOTS / "planar3r.toml")])
