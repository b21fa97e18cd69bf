"""move, spiral and the workspace maps: arrays, to_json() equal to the CLI's JSON, bad input, cancel."""
import json

import numpy as np
import pytest

import hexaglide as hg


def without_wall(document):
    return {k: v for k, v in document.items() if k != "wall_ms"}


def cli_json(cli, kind, request, tmp_path, check=True):
    path = tmp_path / f"{kind}.json"
    path.write_text(json.dumps(request))
    return without_wall(json.loads(cli(kind, "--request", str(path), "--json", check=check).stdout))


MOVE = {"preset": "paper-prototype", "goal": {"position_mm": [20, 10, 285], "rotation_deg": [0, 1, 2]},
        "blend": "smoothstep", "steps": 40}


def test_move_matches_the_cli(cli, tmp_path):
    r = hg.move(MOVE)
    assert r.ok and r.status == "ok" and r.reason is None
    assert json.loads(r.to_json()) == cli_json(cli, "motion", MOVE, tmp_path)


def test_move_arrays_are_the_samples(prototype):
    r = hg.move(geometry=prototype, goal_mm_deg=[20, 10, 285, 0, 1, 2], blend="smoothstep", steps=40)
    document = r.to_dict()
    assert r.q_mm.shape == (41, 6) and r.poses_mm_deg.shape == (41, 6) and r.deviation_mm.shape == (41, 3)
    np.testing.assert_array_equal(r.time_fraction, [s["time_fraction"] for s in document["samples"]])
    np.testing.assert_array_equal(r.q_mm, [s["q_mm"] for s in document["samples"]])
    np.testing.assert_array_equal(r.deviation_mm, [s["deviation_mm"] for s in document["samples"]])
    np.testing.assert_array_equal(r.fk_iterations, [s["fk_iterations"] for s in document["samples"]])
    # Joint space: the FK of the blended joints is the path; start at home, end at the goal.
    np.testing.assert_allclose(hg.fk(prototype, r.q_mm).poses_mm_deg, r.poses_mm_deg, atol=1e-6)
    np.testing.assert_allclose(r.poses_mm_deg[-1], [20, 10, 285, 0, 1, 2], atol=1e-6)
    np.testing.assert_allclose(r.poses_mm_deg[0], prototype.home_mm_deg, atol=1e-9)
    d = r.deviation
    assert d["max_mm"] == pytest.approx(np.linalg.norm(r.deviation_mm, axis=1).max())
    assert d["max_mm"] > 0  # a joint-space move bows away from the straight line


def test_task_space_line_stays_on_the_segment(prototype):
    r = hg.move(goal_mm_deg=[20, 10, 285], space="task", steps=10)
    assert r.ok
    assert np.abs(r.deviation_mm).max() < 1e-9
    np.testing.assert_allclose(hg.ik(prototype, r.poses_mm_deg).q_mm, r.q_mm, atol=1e-9)


def test_failed_move_is_a_value(cli, tmp_path):
    request = {"preset": "paper-prototype", "goal": {"position_mm": [400, 0, 278]}}
    r = hg.move(request)
    assert not r.ok and r.status == "goal_unreachable" and "leg" in r.reason
    assert r.deviation is None
    assert json.loads(r.to_json()) == cli_json(cli, "motion", request, tmp_path, check=False)


def test_move_bad_input_names_the_field():
    with pytest.raises(hg.InvalidInput) as e:
        hg.move(goal_mm_deg=[0, 0, 280], steps=0)
    assert e.value.pointer == "/steps"
    with pytest.raises(hg.InvalidInput) as e:
        hg.move(goal_mm_deg=[0, 0, 280], space="task", blend="equal_velocity")
    assert e.value.pointer == "/blend"
    with pytest.raises(hg.InvalidInput) as e:
        hg.move({"preset": "paper-prototype"})
    assert e.value.pointer == "/goal"
    with pytest.raises(hg.InvalidInput) as e:
        hg.move(goal_mm_deg=[0, 0])
    assert e.value.pointer == "goal_mm_deg"


SPIRAL = {"preset": "paper-prototype", "step_mm": 1.5, "max_radius_mm": 4.5, "direction": "cw",
          "yaw_deg": 10, "steps_per_leg": 8}


def test_spiral_matches_the_cli(cli, tmp_path):
    r = hg.spiral(SPIRAL)
    assert r.ok and r.failed_leg == -1
    assert json.loads(r.to_json()) == cli_json(cli, "spiral", SPIRAL, tmp_path)


def test_spiral_arrays():
    r = hg.spiral(step_mm=1.5, max_radius_mm=4.5, steps_per_leg=8)
    rings = 3
    assert r.corners_mm.shape == (4 * rings + 2, 3)
    legs = 4 * rings + 1
    assert r.leg_max_deviation_mm.shape == (legs,)
    s = r.samples
    assert s["q_mm"].shape == (legs * 9, 6) and s["poses_mm_deg"].shape == (legs * 9, 6)
    np.testing.assert_array_equal(np.bincount(s["leg"]), [9] * legs)
    # Each leg ends at its corner.
    ends = s["poses_mm_deg"][8::9, :3]
    np.testing.assert_allclose(ends, r.corners_mm[1:], atol=1e-6)
    assert r.worst["max_mm"] == pytest.approx(r.leg_max_deviation_mm.max())
    assert r.worst_leg == int(np.argmax(r.leg_max_deviation_mm))


def test_spiral_bad_input_names_the_field():
    with pytest.raises(hg.InvalidInput) as e:
        hg.spiral(step_mm=2, max_radius_mm=1)
    assert e.value.pointer == "/max_radius_mm"
    with pytest.raises(hg.InvalidInput) as e:
        hg.spiral(step_mm=1, max_radius_mm=2, start_direction="up")
    assert e.value.pointer == "/start_direction"


GRID = {"x_mm": {"min": -20, "max": 20, "step": 10}, "y_mm": {"min": -10, "max": 10, "step": 10},
        "z_mm": {"min": 278.256, "max": 278.256}}


def test_deviation_map_matches_the_cli(cli, tmp_path):
    request = {"preset": "paper-prototype", "kind": "deviation", "workspace": {"grid": GRID}, "steps": 20,
               "blends": ["linear", "equal_velocity"], "threads": 2}
    r = hg.deviation_map(request)
    assert r.status == "ok" and r.blends == ["linear", "equal_velocity"]
    assert json.loads(r.to_json()) == cli_json(cli, "map", request, tmp_path)


def test_deviation_map_arrays_agree_with_single_moves(prototype):
    r = hg.deviation_map(grid=GRID, steps=20, blends=["linear", "smoothstep"], threads=1)
    assert r.grid_shape == (5, 3, 1)
    max_mm = r.field("max_mm")
    assert max_mm.shape == (2, 15) and r.field("vector_mm").shape == (2, 15, 3) and r.ok.all()
    assert hg.as_grid(r, max_mm).shape == (2, 1, 3, 5)
    k = 13  # x = 10, y = 10
    np.testing.assert_allclose(r.goals_mm_deg[k, :3], [10, 10, 278.256])
    single = hg.move(goal_mm_deg=r.goals_mm_deg[k], steps=20, blend="linear")
    assert max_mm[0, k] == pytest.approx(single.deviation["max_mm"], rel=1e-12)
    assert r.summaries["linear"]["max_mm"] == pytest.approx(np.nanmax(max_mm[0]))
    with pytest.raises(hg.InvalidInput):
        r.field("colour")


def test_conditioning_map_matches_the_cli_and_conditioning(cli, tmp_path, prototype):
    request = {"preset": "paper-prototype", "kind": "conditioning", "workspace": {"grid": GRID}}
    r = hg.conditioning_map(request)
    assert json.loads(r.to_json()) == cli_json(cli, "map", request, tmp_path)
    fields = r.fields
    assert fields["condition_number"].shape == (15,) and r.reachable.all() and r.reachable_points == 15
    np.testing.assert_allclose(fields["condition_number"],
                               hg.conditioning(prototype, r.poses_mm_deg)["condition_number"], rtol=1e-9)
    assert r.global_conditioning_index == pytest.approx(np.mean(1 / fields["condition_number"]))
    assert r.statistics["manipulability"]["max"] == pytest.approx(fields["manipulability"].max())


def test_maps_over_a_pose_list_and_unreachable_points(prototype):
    poses = np.array([[0, 0, 278.256, 0, 0, 0], [600, 0, 278.256, 0, 0, 0]])
    r = hg.conditioning_map(poses_mm_deg=poses)
    np.testing.assert_array_equal(r.reachable, [True, False])
    assert np.isnan(r.fields["condition_number"][1])
    d = hg.deviation_map(poses_mm_deg=poses, blends=["linear"], steps=5)
    np.testing.assert_array_equal(d.ok, [[True, False]])


def test_maps_cancel_and_report_progress():
    seen = []

    def progress(done, total):
        seen.append((done, total))
        return done < 32

    big = {"x_mm": {"min": -30, "max": 30, "step": 2}, "y_mm": {"min": -30, "max": 30, "step": 2},
           "z_mm": {"min": 278.256, "max": 278.256}}
    r = hg.conditioning_map(grid=big, threads=1, progress=progress)
    assert r.cancelled and r.status == "cancelled"
    assert seen and seen[-1][0] < 31 * 31 and all(t == 31 * 31 for _, t in seen)
    d = hg.deviation_map(grid=big, blends=["linear"], steps=10, threads=2, progress=lambda done, total: False)
    assert d.cancelled and d.status == "cancelled"
    complete = hg.conditioning_map(grid=GRID, progress=lambda done, total: None)
    assert not complete.cancelled


def test_map_progress_exception_is_raised():
    def progress(done, total):
        raise RuntimeError("stop here")

    with pytest.raises(RuntimeError, match="stop here"):
        hg.conditioning_map(grid=GRID, threads=2, progress=progress)


def test_map_bad_input_names_the_field():
    with pytest.raises(hg.InvalidInput) as e:
        hg.deviation_map(grid=GRID, blends=[])
    assert e.value.pointer == "/blends"
    with pytest.raises(hg.InvalidInput) as e:
        hg.conditioning_map(grid=GRID, threads=-1)
    assert e.value.pointer == "/threads"
    with pytest.raises(hg.InvalidInput) as e:
        hg.conditioning_map()
    assert e.value.pointer == "/workspace"
