#!/usr/bin/env python3
"""Throughput of one large candidate evaluation on a shared PostgreSQL job store with 1 and 2
workers of one thread each (issue 16). Started by bench/scale_bench.sh (which owns PostgreSQL).

usage: scale_bench.py HEXAGLIDE PG_URI PSQL [--candidates 2000] [--samples 500] [--shard 50]
       [--workers 1,2]
Prints one line per worker count, a Markdown table (docs/performance.md's columns) with the cores
and load average, and a JSON summary. Loopback only; stops what it started."""
import argparse
import json
import os
import signal
import subprocess
import tempfile
import time
import urllib.request

ap = argparse.ArgumentParser()
ap.add_argument("hexaglide")
ap.add_argument("pg_uri")
ap.add_argument("psql")
ap.add_argument("--candidates", type=int, default=2000)
ap.add_argument("--samples", type=int, default=500)
ap.add_argument("--shard", type=int, default=50)
ap.add_argument("--workers", default="1,2")
args = ap.parse_args()
work = tempfile.mkdtemp(prefix="hexaglide-scale-bench-")
procs = []


def start(cmd):
    p = subprocess.Popen([args.hexaglide] + cmd, stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True)
    procs.append(p)
    return p, p.stdout.readline()


def http(port, method, path, body=None):
    data = json.dumps(body).encode() if body is not None else None
    req = urllib.request.Request(f"http://127.0.0.1:{port}{path}", data=data, method=method)
    if data:
        req.add_header("Content-Type", "application/json")
    with urllib.request.urlopen(req, timeout=120) as r:
        return json.loads(r.read())


def sql(q):
    return subprocess.run([args.psql, args.pg_uri, "-At", "-c", q], check=True, capture_output=True, text=True).stdout


try:
    api, line = start(["serve", "--port", "0", "--no-worker", "--job-store", args.pg_uri, "--data-dir", work])
    port = int(line.split("http://127.0.0.1:")[1].split("/")[0])
    geometry = http(port, "GET", "/api/v1/presets/paper-prototype")
    geometry = geometry.get("geometry", geometry)
    candidates = []
    for k in range(args.candidates):  # bar lengths spread over +-1 %: 2,000 different geometries
        g = json.loads(json.dumps(geometry))
        for leg in g["legs"]:
            leg["bar_length_mm"] *= 0.99 + 0.02 * k / max(1, args.candidates - 1)
        candidates.append({"name": f"c{k}", "geometry": g})
    body = {"candidates": candidates, "tolerances": {"bar_length_mm": 0.1, "axis_position_mm": 0.05},
            "workspace": {"grid": {"x_mm": {"min": -20, "max": 20, "step": 20},
                                   "y_mm": {"min": -20, "max": 20, "step": 20},
                                   "z_mm": {"min": 278.256, "max": 278.256}}},
            "samples_per_pose": args.samples, "seed": 16, "threads": 1}
    summary = {"candidates": args.candidates, "poses": 9, "samples_per_pose": args.samples,
               "shard_candidates": args.shard, "cores": os.cpu_count(),
               "load_average_before": list(os.getloadavg()), "runs": []}
    results = {}
    for n in [int(x) for x in args.workers.split(",")]:
        sql("DELETE FROM jobs")
        workers = [start(["worker", "--job-store", args.pg_uri, "--threads", "1", "--name", f"bench-w{k}",
                          "--shard-candidates", str(args.shard)])[0] for k in range(n)]
        t0 = time.time()
        loc = http(port, "POST", "/api/v1/evaluations", body)["location"]
        while True:
            state = sql(f"SELECT state FROM jobs WHERE id = '{loc.rsplit('/', 1)[1]}'").strip()
            if state not in ("queued", "running"):
                break
            time.sleep(0.1)
        seconds = time.time() - t0
        # CPU seconds the workers got (user + system): on a loaded machine far less than the wall time.
        tick = os.sysconf("SC_CLK_TCK")
        cpu = []
        for w in workers:
            fields = open(f"/proc/{w.pid}/stat").read().rsplit(")", 1)[1].split()
            cpu.append((int(fields[11]) + int(fields[12])) / tick)
        status = http(port, "GET", loc)
        results[n] = status.get("result")
        shards_done = []
        for w in workers:
            os.kill(w.pid, signal.SIGTERM)
            w.wait()
            procs.remove(w)
            tail = w.stdout.read()
            shards_done.append(int(tail.split("(")[1].split()[0]) if "jobs finished" in tail else None)
        run = {"workers": n, "state": state, "seconds": round(seconds, 2),
               "candidates_per_s": round(args.candidates / seconds, 1),
               "worker_cpu_s": [round(c, 1) for c in cpu],
               "cpu_ms_per_candidate": round(1000 * sum(cpu) / args.candidates, 1),
               "cores_used": round(sum(cpu) / seconds, 2),
               "jobs_finished_per_worker": shards_done}
        summary["runs"].append(run)
        print(f"{n} worker(s): {state} in {seconds:.1f} s, {run['candidates_per_s']} candidates/s, "
              f"workers' CPU {run['worker_cpu_s']} s ({run['cores_used']} cores used), "
              f"jobs finished per worker {shards_done}", flush=True)
    runs = summary["runs"]
    summary["load_average_after"] = list(os.getloadavg())
    if len(runs) >= 2:
        summary["speedup"] = round(runs[0]["seconds"] / runs[-1]["seconds"], 2)
        summary["identical_results"] = all(results[r["workers"]] == results[runs[0]["workers"]] for r in runs)
    print(f"\n{summary['cores']} cores; load average (1, 5, 15 min) before "
          f"{', '.join(f'{x:.2f}' for x in summary['load_average_before'])}, after "
          f"{', '.join(f'{x:.2f}' for x in summary['load_average_after'])}")
    print("| workers | wall time | candidates/s | workers' CPU | cores the workers got | jobs per worker | result |")
    print("| --- | --- | --- | --- | --- | --- | --- |")
    for r in runs:
        same = "—" if r is runs[0] else (
            f"identical to the {runs[0]['workers']}-worker result" if results[r["workers"]] == results[runs[0]["workers"]]
            else "DIFFERS from the first result")
        print(f"| {r['workers']} | {r['seconds']:.1f} s | {r['candidates_per_s']} | "
              f"{' + '.join(f'{c:.1f} s' for c in r['worker_cpu_s'])} | {r['cores_used']} | "
              f"{', '.join(str(j) for j in r['jobs_finished_per_worker'])} | {same} |")
    if "speedup" in summary:
        print(f"speed-up {runs[0]['workers']} -> {runs[-1]['workers']} workers: {summary['speedup']}")
    print(json.dumps(summary))
finally:
    for p in procs:
        if p.poll() is None:
            os.kill(p.pid, signal.SIGTERM)
            p.wait()
    subprocess.run(["rm", "-rf", work])
