"""Thread safety: concurrent fk/ik on a shared geometry; the GIL is released during the calls."""
import threading
from concurrent.futures import ThreadPoolExecutor

import numpy as np

import hexaglide as hg


def workspace_joints(prototype, n, seed):
    rng = np.random.default_rng(seed)
    poses = np.column_stack([rng.uniform(-25, 25, (n, 2)), 278.256 + rng.uniform(-10, 10, n),
                             rng.uniform(-2, 2, (n, 3))])
    return hg.ik(prototype, poses).q_mm


def test_concurrent_fk_on_one_geometry_matches_serial(prototype):
    batches = [workspace_joints(prototype, 3000, seed) for seed in range(8)]
    serial = [hg.fk(prototype, q).poses_mm_deg for q in batches]
    with ThreadPoolExecutor(max_workers=4) as pool:
        concurrent = list(pool.map(lambda q: hg.fk(prototype, q).poses_mm_deg, batches))
    for a, b in zip(serial, concurrent):
        np.testing.assert_array_equal(a, b)


def test_concurrent_ik_fk_and_studies_do_not_interfere(prototype):
    q = workspace_joints(prototype, 2000, 1)
    expected_fk = hg.fk(prototype, q).poses_mm_deg
    expected_study = hg.paper_study("bar_length", samples_per_pose=10, threads=1).max_abs_deviation_mm_deg
    errors = []

    def fk_worker():
        for _ in range(3):
            if not np.array_equal(hg.fk(prototype, q).poses_mm_deg, expected_fk):
                errors.append("fk differs")

    def study_worker():
        r = hg.paper_study("bar_length", samples_per_pose=10, threads=1)
        if not np.array_equal(r.max_abs_deviation_mm_deg, expected_study):
            errors.append("study differs")

    threads = [threading.Thread(target=fk_worker) for _ in range(3)] + [threading.Thread(target=study_worker)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert errors == []


def test_the_gil_is_released_during_fk(prototype):
    # While one thread runs a long fk batch in C++, this thread keeps running Python. Were the
    # GIL held for the whole call, the loop below could only run before and after it.
    q = np.tile(workspace_joints(prototype, 1000, 2), (200, 1))  # 200,000 solves
    started = threading.Event()

    def work():
        started.set()
        hg.fk(prototype, q)

    worker = threading.Thread(target=work)
    worker.start()
    started.wait()
    spins = 0
    while worker.is_alive():
        spins += 1
        worker.join(0.001)
    assert spins > 20, f"only {spins} iterations ran beside fk"


def test_concurrent_commissioning_and_motion_calls_match_serial(prototype):
    """plan, compensate, move and the maps from several threads at once give the serial results."""
    grid = {"x_mm": {"min": -20, "max": 20, "step": 5}, "y_mm": {"min": -20, "max": 20, "step": 5},
            "z_mm": {"min": 278.256, "max": 278.256}}
    model = hg.synth("backlash", [2], 0.02, stops=200, seed=3)
    diagnosis = hg.diagnose(model.recording)
    poses = np.column_stack([np.linspace(-20, 20, 50), np.zeros(50), np.full(50, 280.0), np.zeros((50, 3))])
    calls = {
        "plan": lambda: hg.plan(stops=20, candidates=100, seed=2).to_json(),
        "compensate": lambda: hg.compensate(diagnosis, poses_mm_deg=poses, formats="csv").to_json(),
        "move": lambda: hg.move(goal_mm_deg=[15, -10, 285, 0, 1, 0], steps=200).to_json(),
        "map": lambda: hg.conditioning_map(grid=grid, threads=1).to_json(),
        "deviation": lambda: hg.deviation_map(grid=grid, steps=10, threads=1).to_json(),
    }
    serial = {name: call() for name, call in calls.items()}
    with ThreadPoolExecutor(max_workers=5) as pool:
        futures = [(name, pool.submit(call)) for name, call in list(calls.items()) * 2]
        for name, future in futures:
            assert future.result() == serial[name], name


def test_the_gil_is_released_during_a_map(prototype):
    grid = {"x_mm": {"min": -30, "max": 30, "step": 1}, "y_mm": {"min": -30, "max": 30, "step": 1},
            "z_mm": {"min": 278.256, "max": 278.256}}
    started = threading.Event()

    def work():
        started.set()
        hg.deviation_map(grid=grid, steps=20, blends=["linear"], threads=1)

    worker = threading.Thread(target=work)
    worker.start()
    started.wait()
    spins = 0
    while worker.is_alive():
        spins += 1
        worker.join(0.001)
    assert spins > 20, f"only {spins} iterations ran beside the map"
