#!/usr/bin/env python3
"""Start-up and batch costs, as ratios measured in one run (docs/performance.md).

  PYTHONPATH=build/python python3 tools/bench_startup.py [OLD_LKSIM]

Medians of N process runs of each command for build/bin/lksim (and, when
given, an older binary to compare with); lksim.run from Python against the
CLI's own run; lksim.sweep throughput on a Dask LocalCluster of 1 and 2
workers.
"""
import logging
import os
import statistics
import subprocess
import sys
import tempfile
import time

NEW = os.path.join(os.path.dirname(__file__), "..", "build", "bin", "lksim")
OLD = sys.argv[1] if len(sys.argv) > 1 else None
N = 31


def wall(cmd, n=N):
    times = []
    for _ in range(n):
        t0 = time.perf_counter()
        subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        times.append(time.perf_counter() - t0)
    return statistics.median(times)


def main():
    tmp = tempfile.mkdtemp()
    summary = os.path.join(tmp, "s.json")
    cases = [("--version", ["--version"]), ("list", ["list"]),
             ("run paper_case1_straight --summary FILE", ["run", "paper_case1_straight", "--summary", summary])]
    for name, args in cases:
        new = wall([NEW] + args)
        line = "%-42s new %7.1f ms" % (name, 1000 * new)
        if OLD:
            old = wall([OLD] + args)
            line += "   old %7.1f ms   ratio %.1fx" % (1000 * old, old / new)
        print(line, flush=True)

    import lksim
    lksim.run("paper_case1_straight")  # warm: the first call loads the embedded assets
    py = []
    for _ in range(N):
        t0 = time.perf_counter()
        lksim.run("paper_case1_straight")
        py.append(time.perf_counter() - t0)
    cli_run = wall([NEW, "run", "paper_case1_straight", "--summary", summary])
    print("lksim.run(paper_case1_straight) %.1f ms; the CLI process %.1f ms: ratio %.2f" % (
        1000 * statistics.median(py), 1000 * cli_run, statistics.median(py) / cli_run), flush=True)

    import distributed
    vary = {"vehicle.speed_kmh": [10 + i for i in range(80)], "road.friction": [0.5, 0.9]}
    for workers in (1, 2):
        with distributed.LocalCluster(n_workers=workers, threads_per_worker=1, processes=True, dashboard_address=None,
                                      silence_logs=logging.ERROR) as cluster, distributed.Client(cluster) as client:
            lksim.sweep("paper_case1_straight", vary={"vehicle.speed_kmh": [20]}, client=client)  # warm the workers
            t0 = time.perf_counter()
            rows = lksim.sweep("paper_case1_straight", vary=vary, client=client)
            dt = time.perf_counter() - t0
        print("sweep on a LocalCluster of %d worker(s): %d variants in %.2f s = %.1f variants/s" % (
            workers, len(rows), dt, len(rows) / dt), flush=True)


if __name__ == "__main__":
    main()
