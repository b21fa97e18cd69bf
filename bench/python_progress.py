#!/usr/bin/env python3
"""What the progress callbacks of the Python binding cost: the same calls with and without one.

Run once (a measurement, not a test) with the venv that has hexaglide installed:
    build/python-venv/bin/python bench/python_progress.py [--repeats 3]
Prints a Markdown table for docs/performance.md (best of the repeats, wall time).
"""
import argparse
import time

import numpy as np

import hexaglide as hg


def best_of(call, repeats):
    best = float("inf")
    for _ in range(repeats):
        t0 = time.perf_counter()
        call()
        best = min(best, time.perf_counter() - t0)
    return best


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=3)
    args = parser.parse_args()
    g = hg.Geometry.preset("paper-prototype")
    rng = np.random.default_rng(1)
    n = 100_000
    poses = np.column_stack([rng.uniform(-25, 25, (n, 2)), 278.256 + rng.uniform(-10, 10, n),
                             rng.uniform(-2, 2, (n, 3))])
    q = hg.ik(g, poses).q_mm
    calls = [
        ("`ik`, 100,000 poses", lambda p: hg.ik(g, poses, progress=p)),
        ("`fk`, 100,000 joint vectors", lambda p: hg.fk(g, q, progress=p)),
        ("`synth`, 2,000 stops", lambda p: hg.synth(stops=2000, progress=p)),
        ("`paper_study('combined')` incl. first order, threads=1",
         lambda p: hg.paper_study("combined", threads=1, progress=p)),
    ]
    print("| call | without progress | with `progress=lambda d, t: None` | calls made |")
    print("| --- | --- | --- | --- |")
    for name, call in calls:
        count = [0]

        def progress(done, total):
            count[0] += 1

        without = best_of(lambda: call(None), args.repeats)
        with_ = best_of(lambda: call(progress), args.repeats)
        print(f"| {name} | {without * 1e3:.1f} ms | {with_ * 1e3:.1f} ms | {count[0] // args.repeats} |")


if __name__ == "__main__":
    main()
