"""Post-failure ranges K_i (Sec. 5.1) of many arms as Dask tasks: one task per arm, each
`Arm.ranges()` in a worker process, the results gathered by name.

    python examples/dask_ranges.py                  # the bundled arms, 2 local workers
    python examples/dask_ranges.py robots/*.urdf    # description files too
    python examples/dask_ranges.py --scheduler tcp://host:8786 …   # an existing cluster

An arm goes to a worker as its name (bundled) or its path (read there, so the file must be
where the worker runs); `ranges` releases the GIL, so threads of one worker run in
parallel too. The serial loop gives the same results, bit for bit.
"""

import argparse
import os

import swingarm


def ranges_of(arm: str) -> dict:
    """`ranges` of a bundled arm (by name) or a description file (by path)."""
    if arm in swingarm.BUNDLED:
        return swingarm.bundled(arm).ranges()
    return swingarm.load(arm).ranges()


def serial(arms):
    """The same sweep in this process, one arm after the other."""
    return {arm: ranges_of(arm) for arm in arms}


def distributed(arms, client):
    """The sweep as one Dask task per arm on `client`'s cluster."""
    futures = client.map(ranges_of, arms, pure=True)
    return dict(zip(arms, client.gather(futures)))


def local_sweep(arms, workers=2):
    """The sweep on a local cluster of `workers` worker processes (one thread each)."""
    from dask.distributed import Client, LocalCluster

    with LocalCluster(
        n_workers=workers, threads_per_worker=1, processes=True, dashboard_address=None
    ) as cluster, Client(cluster) as client:
        return distributed(arms, client)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("files", nargs="*", help="description files besides the bundled arms")
    parser.add_argument("--scheduler", help="the address of an existing Dask scheduler")
    parser.add_argument("--workers", type=int, default=2, help="local workers (default 2)")
    options = parser.parse_args()
    arms = list(swingarm.BUNDLED) + [os.path.abspath(f) for f in options.files]
    if options.scheduler:
        from dask.distributed import Client

        with Client(options.scheduler) as client:
            results = distributed(arms, client)
    else:
        results = local_sweep(arms, options.workers)
    for arm, report in results.items():
        print(report["robot"])
        for joint in report["joints"]:
            segments = joint["postfailure"]
            shown = "full" if joint["full_range"] else (
                "none" if len(segments) == 0 else
                " ∪ ".join(f"[{lo:.4f}, {hi:.4f}]" for lo, hi in segments)
            )
            print(f"  joint {joint['joint']}: {shown}")


if __name__ == "__main__":
    main()
