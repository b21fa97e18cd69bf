"""Progress callbacks that cancel: ik/fk batches, synth, the first-order part of a study."""
import threading

import numpy as np
import pytest

import hexaglide as hg


def poses(n, seed=1):
    rng = np.random.default_rng(seed)
    return np.column_stack([rng.uniform(-25, 25, (n, 2)), 278.256 + rng.uniform(-10, 10, n),
                            rng.uniform(-2, 2, (n, 3))])


def test_ik_progress_reports_chunks_and_cancels(prototype):
    p = poses(20000)
    seen = []
    full = hg.ik(prototype, p, progress=lambda done, total: seen.append((done, total)))
    assert not full.cancelled
    assert seen == [(4096, 20000), (8192, 20000), (12288, 20000), (16384, 20000), (20000, 20000)]
    stopped = hg.ik(prototype, p, progress=lambda done, total: done < 8192)
    assert stopped.cancelled
    np.testing.assert_array_equal(stopped.q_mm[:8192], full.q_mm[:8192])
    assert np.isnan(stopped.q_mm[8192:]).all() and not stopped.ok[8192:].any()
    assert hg.IkBatch.status_names[stopped.status[-1]] == "not_computed"
    assert len(stopped) == 8192 and len(full) == 20000


def test_fk_progress_cancels_and_rows_not_computed_are_nan(prototype):
    q = hg.ik(prototype, poses(10000)).q_mm
    full = hg.fk(prototype, q)
    stopped = hg.fk(prototype, q, progress=lambda done, total: False)
    assert stopped.cancelled and not full.cancelled
    np.testing.assert_array_equal(stopped.poses_mm_deg[:4096], full.poses_mm_deg[:4096])
    assert np.isnan(stopped.poses_mm_deg[4096:]).all()
    assert hg.FkBatch.status_names[stopped.status[-1]] == "not_computed"
    assert not stopped.converged[4096:].any()


def test_small_batches_do_not_call_progress(prototype):
    calls = []
    hg.ik(prototype, poses(100), progress=lambda *a: calls.append(a))
    assert calls == []


def test_an_exception_in_the_progress_callback_is_raised(prototype):
    def progress(done, total):
        raise KeyError("from the callback")

    with pytest.raises(KeyError, match="from the callback"):
        hg.fk(prototype, hg.ik(prototype, poses(5000)).q_mm, progress=progress)


def test_synth_progress_reports_and_cancels():
    seen = []
    full = hg.synth(stops=400, progress=lambda done, total: seen.append(done))
    assert not full.cancelled
    assert seen[-1] == 400 and len(seen) == 200 and seen == sorted(seen)
    stopped = hg.synth(stops=400, progress=lambda done, total: done < 100)
    assert stopped.cancelled and len(stopped.recording) == 100
    np.testing.assert_array_equal(stopped.recording.q_mm, full.recording.q_mm[:100])
    np.testing.assert_array_equal(stopped.recording.measured_pose_mm_deg, full.recording.measured_pose_mm_deg[:100])
    # Without a callback (or one that continues) the recording is the same.
    assert hg.synth(stops=400).to_csv() == full.to_csv()


def test_study_progress_covers_the_first_order_part_and_can_cancel_it():
    grid = {"x_mm": {"min": -10, "max": 10, "step": 10}, "y_mm": {"min": -10, "max": 10, "step": 10},
            "z_mm": {"min": 278.256, "max": 278.256}}
    calls = []
    full = hg.study(preset="paper-prototype", grid=grid, samples_per_pose=5, tolerances={"bar_length_mm": 0.02},
                    progress=lambda done, total: calls.append((done, total)))
    # The Monte Carlo poses, then the first-order poses, each ending at (9, 9).
    assert calls.count((9, 9)) == 2 and not full.cancelled
    count = [0]

    def stop_in_first_order(done, total):
        count[0] += 1
        return count[0] < len(calls) - 4  # the Monte Carlo part completes; the first order does not

    r = hg.study(preset="paper-prototype", grid=grid, samples_per_pose=5, tolerances={"bar_length_mm": 0.02},
                 progress=stop_in_first_order)
    assert r.cancelled and r.first_order_worst_case_mm_deg is None
    np.testing.assert_array_equal(r.max_abs_deviation_mm_deg, full.max_abs_deviation_mm_deg)


def test_progress_from_a_worker_thread(prototype):
    """A call with a callback in a non-main thread: the callback runs there, with the GIL."""
    results = {}

    def worker():
        names = set()
        r = hg.ik(prototype, poses(9000), progress=lambda d, t: names.add(threading.current_thread().name))
        results["names"], results["cancelled"] = names, r.cancelled

    t = threading.Thread(target=worker, name="batch-worker")
    t.start()
    t.join()
    assert results == {"names": {"batch-worker"}, "cancelled": False}


def interrupted_after(seconds, call):
    """Runs call() in the main thread with a simulated Ctrl-C after `seconds`; (raised, elapsed s).

    With Python's own SIGINT handler for the duration: an earlier test's event loop (the notebook
    tests' nbclient adds an asyncio SIGINT handler, which does not raise) must not decide whether
    Ctrl-C reaches the batch."""
    import _thread
    import signal
    import time

    previous = signal.signal(signal.SIGINT, signal.default_int_handler)
    timer = threading.Timer(seconds, _thread.interrupt_main)
    t0 = time.perf_counter()
    timer.start()
    try:
        call()
        raised = False
    except KeyboardInterrupt:
        raised = True
    finally:
        timer.cancel()
        signal.signal(signal.SIGINT, previous)
    return raised, time.perf_counter() - t0


def test_ctrl_c_stops_long_batches_without_a_callback(prototype):
    p = np.tile(poses(1000), (400, 1))  # 400,000 rows
    full_s = None
    import time
    t0 = time.perf_counter()
    hg.jacobian_x_params(prototype, p[:40000])
    full_s = (time.perf_counter() - t0) * 10  # the whole batch would take about this long
    for call in (lambda: hg.jacobian_x_params(prototype, p), lambda: hg.fk(prototype, hg.ik(prototype, p).q_mm)):
        raised, elapsed = interrupted_after(0.05, call)
        assert raised, "Ctrl-C did not stop the batch"
    raised, elapsed = interrupted_after(0.05, lambda: hg.jacobian_x_params(prototype, p))
    assert raised and elapsed < full_s / 2, (elapsed, full_s)
