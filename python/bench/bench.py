"""Throughput of `swingarm.arms.K1207i.swing(q, gradient=True)` (θ̂ and ∇ of 10⁶
configurations, on the generated code) against the same loop in Rust, and against the
route a Python user would otherwise take: Pinocchio's generalized gravity and its
derivatives per configuration, from Python. Ratios within one run; not part of CI.

    pip install ./python pin                       # pin: Pinocchio from the Python registry
    python python/bench/bench.py [--count 1000000] [--pin-count 100000]

The Rust loop is `python/bench/rust-loop` (built here with cargo, release). Pinocchio
reads `robots/k1207i.urdf` (the paper's gravity along +x).
"""

import argparse
import json
import os
import pathlib
import re
import subprocess
import time

import numpy as np

import swingarm

ROOT = pathlib.Path(__file__).resolve().parents[2]


def best(f, repeat=5):
    """The shortest of `repeat` runs of `f` (s)."""
    times = []
    for _ in range(repeat):
        start = time.perf_counter()
        f()
        times.append(time.perf_counter() - start)
    return min(times)


def rust_loop(count):
    """ns per configuration of the Rust loop."""
    manifest = ROOT / "python" / "bench" / "rust-loop" / "Cargo.toml"
    env = dict(os.environ, CARGO_TARGET_DIR=str(ROOT / "target" / "python-bench"))
    done = subprocess.run(
        ["cargo", "run", "--quiet", "--release", "--manifest-path", str(manifest), "--", str(count)],
        capture_output=True, text=True, env=env, check=True,
    )
    figures = json.loads(done.stdout)
    return figures["ns_per_configuration"], figures["ns_per_configuration_fresh_outputs"]


def pinocchio(count):
    """ns per configuration of Pinocchio's gravity and its derivatives, from Python."""
    import pinocchio as pin

    # The paper gives no inertias, and URDF readers other than swingarm's want one per
    # inertial element: zero ones change neither gravity nor its derivatives.
    text = (ROOT / "robots" / "k1207i.urdf").read_text()
    zero = '<inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/>'
    text = re.sub(r"(<mass [^>]*/>)", r"\1" + zero, text)
    model = pin.buildModelFromXML(text)
    assert model.nq == 7, model.nq
    model.gravity.linear = np.array([-9.8, 0.0, 0.0])  # the paper's "up" is +x
    data = model.createData()
    rng = np.random.default_rng(11)
    qs = rng.uniform(-np.pi, np.pi, size=(count, model.nq))

    def loop():
        for q in qs:
            pin.computeGeneralizedGravity(model, data, q)
            pin.computeGeneralizedGravityDerivatives(model, data, q)

    return best(loop, repeat=3) * 1e9 / count, pin.__version__


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--count", type=int, default=1_000_000)
    parser.add_argument("--pin-count", type=int, default=100_000)
    options = parser.parse_args()
    arm = swingarm.arms.K1207i
    rng = np.random.default_rng(7)
    q = rng.uniform(-np.pi, np.pi, size=(options.count, arm.dof))
    figures = {}
    figures["python_batch"] = best(lambda: arm.swing(q, gradient=True)) * 1e9 / options.count
    chunks = np.array_split(q, max(1, options.count // 1000))
    figures["python_chunks_of_1000"] = best(lambda: [arm.swing(c, gradient=True) for c in chunks]) * 1e9 / options.count
    singles = q[:10_000]
    figures["python_one_per_call"] = best(lambda: [arm.swing(r, gradient=True) for r in singles], repeat=3) * 1e9 / len(singles)
    figures["rust_loop"], figures["rust_loop_fresh_outputs"] = rust_loop(options.count)
    try:
        figures["pinocchio_per_configuration"], version = pinocchio(options.pin_count)
        figures["pinocchio_version"] = version
    except ImportError:
        print("pinocchio is not installed (pip install pin): its figure is left out")
    rust = figures["rust_loop"]
    print(f"K-1207i, θ̂ and ∇ (gradients_into), {options.count} configurations; ns per configuration:")
    for name, value in figures.items():
        if isinstance(value, float):
            print(f"  {name:32} {value:10.1f}   ({value / rust:.2f}× the Rust loop)")
    if "pinocchio_per_configuration" in figures:
        ratio = figures["pinocchio_per_configuration"] / figures["python_batch"]
        print(f"  Pinocchio {figures['pinocchio_version']} per configuration from Python takes {ratio:.0f}× a batched swingarm configuration")


if __name__ == "__main__":
    main()
