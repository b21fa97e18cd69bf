#!/usr/bin/env python3
"""Scale test (issue 16): 200 jobs through two API replicas and three workers sharing one
PostgreSQL job store, one worker killed with SIGKILL mid-job, the database restarted mid-run and
another worker killed while it runs a shard of a Pareto sweep (a replacement is started). Every
job must finish exactly once with the result the embedded SQLite server gives for it (apart from
an optimization's wall time).

Started by tests/scale/run.sh, which owns the PostgreSQL server (PG_URI, PG_RESTART) and passes
the hexaglide binary. Everything listens on 127.0.0.1; only the processes started here are
stopped, by their PID."""
import json
import os
import signal
import subprocess
import sys
import tempfile
import time
import urllib.error
import urllib.request

HEXAGLIDE = sys.argv[1]
PG_URI = os.environ["PG_URI"]
PG_RESTART = os.environ["PG_RESTART"]  # a shell command that restarts the database
PSQL = os.environ.get("PSQL", "psql")
TOKENS = ["scale-token-alice-0123456789", "scale-token-bobby-0123456789"]
JOBS = 200
started = []  # (name, Popen) of every process this test started


def log(*args):
    print("scale:", *args, flush=True)


def start(name, args, env_extra=None):
    """Starts a hexaglide process; for a server, returns its port from the 'listening on' line."""
    out = open(os.path.join(WORK, name + ".log"), "w+")
    env = dict(os.environ)
    env.pop("HEXAGLIDE_API_TOKEN", None)
    env.update(env_extra or {})
    p = subprocess.Popen([HEXAGLIDE] + args, stdout=subprocess.PIPE, stderr=out, env=env, text=True)
    started.append((name, p))
    line = p.stdout.readline()
    if "serve" in args[0]:
        if "http://127.0.0.1:" not in line:
            raise SystemExit(f"scale: {name} did not start: {line!r}")
        port = int(line.split("http://127.0.0.1:")[1].split("/")[0])
        return p, port
    if "claiming jobs" not in line:
        raise SystemExit(f"scale: {name} did not start: {line!r}")
    return p, None


def stop(name, p, sig=signal.SIGTERM):
    if p.poll() is None:
        os.kill(p.pid, sig)
        try:
            p.wait(timeout=30)
        except subprocess.TimeoutExpired:
            os.kill(p.pid, signal.SIGKILL)
            p.wait()


def request(port, method, path, body=None, token=None, timeout=60):
    """One HTTP request; retries while the connection is refused or the server answers 5xx
    (an API replica whose database is restarting)."""
    data = json.dumps(body).encode() if body is not None else None
    deadline = time.time() + 90
    while True:
        req = urllib.request.Request(f"http://127.0.0.1:{port}{path}", data=data, method=method)
        if data is not None:
            req.add_header("Content-Type", "application/json")
        if token:
            req.add_header("Authorization", "Bearer " + token)
        try:
            with urllib.request.urlopen(req, timeout=timeout) as r:
                return r.status, json.loads(r.read() or b"null")
        except urllib.error.HTTPError as e:
            payload = e.read()
            if e.code >= 500 and method == "GET" and time.time() < deadline:
                time.sleep(0.3)
                continue
            return e.code, json.loads(payload or b"null")
        except (urllib.error.URLError, ConnectionError, TimeoutError):
            if method != "GET" or time.time() > deadline:
                raise
            time.sleep(0.3)


def sql(query):
    return subprocess.run([PSQL, PG_URI, "-At", "-c", query], check=True, capture_output=True, text=True).stdout


def grid(half_mm, step_mm):
    return {"grid": {"x_mm": {"min": -half_mm, "max": half_mm, "step": step_mm},
                     "y_mm": {"min": -half_mm, "max": half_mm, "step": step_mm},
                     "z_mm": {"min": 278.256, "max": 278.256}}}


def optimization(i):
    """A small optimization whose Pareto sweep the workers split into one shard per radius."""
    return {"preset": "paper-prototype",
            "workspace": {"grid": {"x_mm": {"min": -30, "max": 30, "step": 15},
                                   "y_mm": {"min": -30, "max": 30, "step": 15}, "z_mm": {"min": 0, "max": 0}}},
            "constraints": {"footprint": {"max_radius_mm": 120}},
            "search": {"starts": 1, "seed": 100 + i, "max_evaluations": 300, "threads": 1},
            "study": {"samples_per_pose": 10},
            "pareto": {"footprint_radii_mm": [100, 150, 180], "max_evaluations_per_point": 300}}


def is_optimization(i):
    return i % 50 == 17


def comparable(result):
    """A result without its wall time (an optimization's wall_s), the one field runs may differ in."""
    if isinstance(result, dict):
        result = {k: v for k, v in result.items() if k != "wall_s"}
    return result


def job_requests():
    """200 requests: studies of several sizes (a few long ones, a worker is killed in one of
    them), candidate evaluations that the workers split into shards, and optimizations whose
    Pareto sweeps they split into one shard per radius."""
    jobs = []
    for i in range(JOBS):
        if is_optimization(i):
            jobs.append(("optimizations", optimization(i)))
        elif i % 40 < 3:  # long: ~1-2 s on one thread
            jobs.append(("studies", {"preset": "paper-prototype", "tolerances": {"bar_length_mm": 0.2},
                                     "workspace": grid(30, 2), "samples_per_pose": 400, "seed": 1000 + i,
                                     "threads": 1}))
        elif i % 8 == 5:
            candidates = [{"preset": "paper-prototype"} if k % 2 == 0 else
                          {"name": f"c{k}", "preset": "paper-prototype"} for k in range(5)]
            jobs.append(("evaluations", {"candidates": candidates,
                                         "tolerances": {"bar_length_mm": 0.1, "axis_position_mm": 0.05 + 0.01 * (i % 3)},
                                         "workspace": grid(10, 10), "samples_per_pose": 30 + i % 7,
                                         "seed": 2000 + i, "threads": 1}))
        else:
            jobs.append(("studies", {"preset": "paper-prototype",
                                     "tolerances": {"bar_length_mm": 0.1 + 0.01 * (i % 5), "axis_position_mm": 0.05},
                                     "workspace": grid(20, 10 if i % 2 else 20), "samples_per_pose": 20 + i % 30,
                                     "seed": i, "threads": 1}))
    return jobs


def submit_all(ports, jobs, tokens):
    located = []
    for i, (kind, body) in enumerate(jobs):
        port, token = ports[i % len(ports)], tokens[i % len(tokens)]
        status, answer = request(port, "POST", f"/api/v1/{kind}", body, token)
        if status != 202:
            raise SystemExit(f"scale: job {i} refused: {status} {answer}")
        located.append(answer["location"])
    return located


def wait_all(ports, located, tokens, timeout_s=240):
    results = [None] * len(located)
    deadline = time.time() + timeout_s
    pending = set(range(len(located)))
    while pending and time.time() < deadline:
        for i in sorted(pending):
            status, job = request(ports[(i + 1) % len(ports)], "GET", located[i], token=tokens[i % len(tokens)])
            if status == 200 and job["state"] not in ("queued", "running"):
                results[i] = job
                pending.discard(i)
            elif status == 200:
                break  # oldest first: come back later
        if pending:
            time.sleep(0.5)
    if pending:
        raise SystemExit(f"scale: {len(pending)} jobs unfinished after {timeout_s} s, e.g. {located[min(pending)]}")
    return results


def main():
    failures = []

    def check(ok, what):
        if not ok:
            failures.append(what)
            log("FAIL:", what)

    jobs = job_requests()
    t0 = time.time()

    # 1. The reference: the embedded SQLite server, one process.
    _, lite = start("sqlite-serve", ["serve", "--port", "0", "--data-dir", os.path.join(WORK, "lite"),
                                     "--job-workers", "2", "--max-queued-jobs", "1000"])
    lite_loc = submit_all([lite], jobs, [None])
    reference = wait_all([lite], lite_loc, [None])
    check(all(r["state"] == "succeeded" for r in reference), "every SQLite job succeeded")
    log(f"SQLite reference: {JOBS} jobs in {time.time() - t0:.1f} s")

    # 2. Two API replicas without workers and three workers on PostgreSQL.
    token_file = os.path.join(WORK, "tokens")
    with open(token_file, "w") as f:
        f.write("\n".join(TOKENS) + "\n")
    apis = []
    for k in range(2):
        _, port = start(f"api{k}", ["serve", "--port", "0", "--no-worker", "--job-store", PG_URI,
                                    "--token-file", token_file, "--max-queued-jobs", "1000",
                                    "--data-dir", os.path.join(WORK, f"api{k}")])
        apis.append(port)
    workers = {}
    for k in range(3):
        p, _ = start(f"worker{k}", ["worker", "--job-store", PG_URI, "--name", f"scale-w{k}", "--lease-s", "2",
                                    "--shard-candidates", "2"])
        workers[f"scale-w{k}"] = p
    t1 = time.time()
    located = submit_all(apis, jobs, TOKENS)
    ids = [loc.rsplit("/", 1)[1] for loc in located]
    long_ids = {ids[i] for i in range(JOBS) if i % 40 < 3 and not is_optimization(i)}
    log(f"PostgreSQL: {JOBS} jobs submitted through 2 APIs in {time.time() - t1:.1f} s")

    # 3. SIGKILL one worker while it runs a long job.
    killed_job = None
    deadline = time.time() + 60
    while killed_job is None and time.time() < deadline:
        for line in sql("SELECT id, lease_owner FROM jobs WHERE state = 'running' AND lease_owner IS NOT NULL").split():
            job_id, owner = line.split("|")
            if job_id in long_ids and owner in workers:
                time.sleep(0.3)  # well inside the job
                os.kill(workers[owner].pid, signal.SIGKILL)
                workers[owner].wait()
                killed_job, killed_worker = job_id, owner
                break
        time.sleep(0.05)
    check(killed_job is not None, "a worker was caught running a long job and killed")
    if killed_job:
        log(f"killed {killed_worker} (SIGKILL) while it ran job {killed_job}")

    # 4. Restart the database while the others work.
    time.sleep(1.0)
    running_before = sql("SELECT count(*) FROM jobs WHERE state = 'running'").strip()
    subprocess.run(["bash", "-c", PG_RESTART], check=True)
    log(f"database restarted ({running_before} jobs were running)")

    # 5. Cancellation through one API reaches the worker running the job (submitted via the other).
    long_body = {"preset": "paper-prototype", "tolerances": {"bar_length_mm": 0.2}, "workspace": grid(30, 1),
                 "samples_per_pose": 2000, "seed": 9, "threads": 1}
    status, answer = request(apis[0], "POST", "/api/v1/studies", long_body, TOKENS[0])
    check(status == 202, "the job to cancel was accepted")
    cancel_loc = answer["location"]

    # 6. SIGKILL another worker while it runs a Pareto point (a shard of an optimization), and
    #    start a replacement: the shard's lease runs out and another worker finishes it.
    killed_shard = None
    replacements = 0
    deadline = time.time() + 180
    while killed_shard is None and time.time() < deadline:
        for line in sql("SELECT id, lease_owner FROM jobs WHERE state = 'running' AND lease_owner IS NOT NULL "
                        "AND kind = 'optimization-shards'").split():
            shard_id, owner = line.split("|")
            if owner not in workers or workers[owner].poll() is not None:
                continue
            os.kill(workers[owner].pid, signal.SIGKILL)
            workers[owner].wait()
            name = f"scale-w{3 + replacements}"
            p, _ = start(f"worker{3 + replacements}", ["worker", "--job-store", PG_URI, "--name", name,
                                                       "--lease-s", "2", "--shard-candidates", "2"])
            workers[name] = p
            replacements += 1
            # Killed mid-shard only if the shard is still held by it (a short shard may have ended).
            if sql(f"SELECT lease_owner FROM jobs WHERE id = '{shard_id}' AND state = 'running'").strip() == owner:
                killed_shard = shard_id
                log(f"killed {owner} (SIGKILL) while it ran Pareto shard {shard_id}; started {name}")
            else:
                log(f"killed {owner}, but its Pareto shard {shard_id} had ended; started {name}, trying again")
            break
        time.sleep(0.02)
    check(killed_shard is not None, "a worker was caught running a Pareto shard and killed")

    results = wait_all(apis, located, TOKENS)
    log(f"PostgreSQL: all {JOBS} jobs finished {time.time() - t1:.1f} s after the first submission")
    for i, (job, ref) in enumerate(zip(results, reference)):
        check(job["state"] == "succeeded", f"job {i} succeeded (is {job['state']}: {job.get('error')})")
        check(comparable(job.get("result")) == comparable(ref.get("result")),
              f"job {i} ({jobs[i][0]}) has the SQLite result")
    counts = sql("SELECT count(*), count(DISTINCT id), sum(CASE WHEN state = 'succeeded' THEN 1 ELSE 0 END) "
                 "FROM jobs WHERE parent_id IS NULL").strip().split("|")
    check(int(counts[0]) == JOBS + 1 and counts[0] == counts[1], f"no lost or duplicated job rows ({counts})")
    check(int(counts[2]) == JOBS, f"exactly {JOBS} jobs succeeded ({counts[2]})")
    shards = sql("SELECT count(*), sum(CASE WHEN state = 'succeeded' THEN 1 ELSE 0 END) FROM jobs "
                 "WHERE parent_id IS NOT NULL").strip().split("|")
    check(int(shards[0]) > 0 and shards[0] == shards[1], f"evaluations ran as shards, all succeeded ({shards})")
    optimizations = sum(1 for i in range(JOBS) if is_optimization(i))
    pareto = sql("SELECT count(*), sum(CASE WHEN state = 'succeeded' THEN 1 ELSE 0 END) FROM jobs "
                 "WHERE kind = 'optimization-shards'").strip().split("|")
    check(int(pareto[0]) == optimizations * 4 and pareto[0] == pareto[1],
          f"each optimization ran as its main search and 3 Pareto shards, all succeeded ({pareto})")
    for i in range(JOBS):
        if is_optimization(i):
            sweep = results[i]["result"]["pareto"]
            check(len(sweep) == 3 and any(p["evaluations"] > 0 for p in sweep), f"job {i} has its 3 Pareto points")
    if killed_shard:
        row = sql(f"SELECT state, attempts FROM jobs WHERE id = '{killed_shard}'").strip().split("|")
        check(row[0] == "succeeded" and int(row[1]) >= 2,
              f"the killed worker's Pareto shard was claimed again and finished ({row})")
    if killed_job:
        row = sql(f"SELECT state, attempts, updated_at FROM jobs WHERE id = '{killed_job}'").strip().split("|")
        check(row[0] == "succeeded" and int(row[1]) >= 2,
              f"the killed worker's job was claimed again and finished ({row})")

    # Cancellation: wait until a worker runs it, cancel through the other API.
    cancel_id = cancel_loc.rsplit("/", 1)[1]
    deadline = time.time() + 60
    while time.time() < deadline and sql(f"SELECT state FROM jobs WHERE id = '{cancel_id}'").strip() != "running":
        time.sleep(0.1)
    status, answer = request(apis[1], "DELETE", cancel_loc, token=TOKENS[0])
    check(status == 202 and answer.get("state") == "cancelling", f"DELETE through the other API: {status} {answer}")
    deadline = time.time() + 30
    state = ""
    while time.time() < deadline:
        status, job = request(apis[0], "GET", cancel_loc, token=TOKENS[0])
        state = job.get("state", "")
        if state not in ("queued", "running"):
            break
        time.sleep(0.2)
    check(state == "cancelled", f"the worker running it stopped it (state {state})")

    # Job lists stay per caller across replicas (access control, issue 11).
    for k, token in enumerate(TOKENS):
        status, listing = request(apis[1 - k % 2], "GET", "/api/v1/studies", token=token)
        own = {ids[i] for i in range(JOBS) if i % 2 == k} | ({cancel_id} if k == 0 else set())
        listed = {j["id"] for j in listing["jobs"]}
        check(status == 200 and listed and listed <= own, f"caller {k} lists only its own jobs")
    status, _ = request(apis[0], "GET", located[1], token=TOKENS[0])  # job 1 belongs to the second caller
    check(status == 404, f"another caller's job is not found ({status})")

    log(f"done in {time.time() - t0:.1f} s; {len(failures)} failures")
    return 1 if failures else 0


if __name__ == "__main__":
    WORK = tempfile.mkdtemp(prefix="hexaglide-scale-")
    rc = 1
    try:
        rc = main()
    finally:
        for name, p in reversed(started):
            stop(name, p)
        if rc != 0:
            for name, _ in started:
                with open(os.path.join(WORK, name + ".log")) as f:
                    tail = f.read()[-1500:]
                if tail.strip():
                    print(f"--- {name} stderr (tail)\n{tail}", file=sys.stderr)
        subprocess.run(["rm", "-rf", WORK])
    sys.exit(rc)
