"""plan, register and compensate: typed results whose to_json() is the CLI's JSON; bad input."""
import json

import numpy as np
import pytest

import hexaglide as hg


# ---- plan -----------------------------------------------------------------------------------------

SMALL_PLAN = {"stops": 30, "candidates": 200, "effects": ["backlash"], "seed": 3}


def test_plan_matches_the_cli(cli, tmp_path):
    request = tmp_path / "plan.json"
    request.write_text(json.dumps(dict(SMALL_PLAN, preset="paper-prototype")))
    program = tmp_path / "program.csv"
    r = hg.plan(request_file=request)
    out = cli("plan", "--request", str(request), "--out", str(program), "--json").stdout
    assert json.loads(r.to_json()) == json.loads(out)
    assert r.program_csv() == program.read_text()
    assert r.to_dict() == json.loads(out)


def test_plan_arrays_are_the_program(prototype):
    r = hg.plan(geometry=prototype, **SMALL_PLAN)
    document = r.to_dict()
    n = len(document["program"])
    assert r.measured_stops == 30 and r.reference_stops > 0  # backlash: reference stops at home
    assert n == r.measured_stops + r.reference_stops
    assert r.program_q_mm.shape == (n, 6) and r.program_targets_mm_deg.shape == (n, 6)
    assert r.program_direction.shape == (n, 6) and r.program_t_s.shape == (n,)
    assert int(r.program_reference.sum()) == r.reference_stops
    np.testing.assert_array_equal(r.program_q_mm, [s["q_mm"] for s in document["program"]])
    np.testing.assert_array_equal(r.program_t_s, [s["t_s"] for s in document["program"]])
    # The commanded joints are the nominal IK of the targets.
    np.testing.assert_allclose(hg.ik(prototype, r.program_targets_mm_deg).q_mm, r.program_q_mm, atol=1e-9)
    assert np.all(np.diff(r.program_t_s) > 0)
    assert r.predicted_accuracy_mm > 0 and r.indices["parameters"] == document["indices"]["parameters"]
    assert len(r.parameters) == 60 + 6  # the geometry, then a dead band per leg


def test_plan_with_keywords_defaults_to_sixty_stops_as_the_cli(cli):
    r = hg.plan(candidates=200)
    out = json.loads(cli("plan", "--candidates", "200", "--json").stdout)
    assert r.measured_stops == 60
    assert json.loads(r.to_json()) == out


def test_plan_bad_input_names_the_field():
    with pytest.raises(hg.InvalidInput) as e:
        hg.plan(stops=30, effects=["compliance"])
    assert e.value.pointer == "/effects/0"
    with pytest.raises(hg.InvalidInput) as e:
        hg.plan(stops=30, instrument={"kind": "camera"})
    assert e.value.pointer == "/instrument/kind" and e.value.value == "camera"
    with pytest.raises(hg.InvalidInput) as e:
        hg.plan(stops=30, colour="red")
    assert e.value.pointer == "/colour" and e.value.reason == "unknown field"
    with pytest.raises(hg.InvalidInput) as e:
        hg.plan(stops=30, candidates=200, nonlinear_draws=-1)
    assert e.value.pointer == "/nonlinear_draws"


def test_plan_reads_nonlinear_draws():
    # Without draws the parameters' sigma are the linear prediction's; draws widen them.
    linear = json.loads(hg.plan(stops=30, candidates=200, nonlinear_draws=0).to_json())
    drawn = json.loads(hg.plan(stops=30, candidates=200, nonlinear_draws=20).to_json())
    assert [p["sigma"] for p in linear["parameters"]] != [p["sigma"] for p in drawn["parameters"]]


def test_predict_plan_reproduces_the_plan_and_a_random_program_is_worse(prototype):
    r = hg.plan(**SMALL_PLAN)
    own = hg.predict_plan(r.program_targets_mm_deg, reference=r.program_reference, **SMALL_PLAN)
    assert own.predicted_accuracy_mm == pytest.approx(r.predicted_accuracy_mm, rel=1e-9)
    assert own.indices == pytest.approx(r.indices, rel=1e-9)
    assert own.identifiable_geometric == r.identifiable_geometric
    assert [p["sigma"] for p in own.parameters] == pytest.approx([p["sigma"] for p in r.parameters], rel=1e-9)
    # As many random reachable stops in the same box (same reference stops) predict a worse calibration.
    rng = np.random.default_rng(5)
    home = prototype.home_mm_deg
    targets = r.program_targets_mm_deg.copy()
    measured = ~r.program_reference
    k = int(measured.sum())
    targets[measured] = home + np.column_stack([rng.uniform(-30, 30, (k, 2)), rng.uniform(-40, 40, k),
                                                rng.uniform(-3, 3, (k, 3))])
    assert hg.ik(prototype, targets).ok.all()
    random = hg.predict_plan(targets, reference=r.program_reference, **SMALL_PLAN)
    assert random.predicted_accuracy_mm > r.predicted_accuracy_mm
    assert random.indices["log_det_information"] < r.indices["log_det_information"]
    with pytest.raises(hg.InvalidInput) as e:
        hg.predict_plan(np.vstack([targets, [[0, 0, 900, 0, 0, 0]]]), **SMALL_PLAN)
    assert e.value.pointer == f"targets_mm_deg/{len(targets)}"


# ---- register -------------------------------------------------------------------------------------

def rotation(rx, ry, rz):
    """R = Rz(rz)·Ry(ry)·Rx(rx), angles in rad (the convention of the library)."""
    cx, sx, cy, sy, cz, sz = np.cos(rx), np.sin(rx), np.cos(ry), np.sin(ry), np.cos(rz), np.sin(rz)
    Rx = np.array([[1, 0, 0], [0, cx, -sx], [0, sx, cx]])
    Ry = np.array([[cy, 0, sy], [0, 1, 0], [-sy, 0, cy]])
    Rz = np.array([[cz, -sz, 0], [sz, cz, 0], [0, 0, 1]])
    return Rz @ Ry @ Rx


TRACKER_POSITION_MM = np.array([1200.0, -900.0, 150.0])
TRACKER_ROTATION_DEG = np.array([0.5, -0.3, 30.0])
REFLECTORS_P_MM = np.array([[50.0, 0.0, 10.0], [-30.0, 40.0, 10.0], [-20.0, -45.0, 12.0]])


@pytest.fixture(scope="module")
def tracker_csv(tmp_path_factory, prototype):
    """A tracker recording of the nominal machine: three reflectors seen from a known tracker frame."""
    rng = np.random.default_rng(7)
    n = 40
    poses = np.column_stack([rng.uniform(-25, 25, (n, 2)), 278.256 + rng.uniform(-30, 30, n),
                             rng.uniform(-2.5, 2.5, (n, 3))])
    q = hg.ik(prototype, poses).q_mm
    assert np.isfinite(q).all()
    actual = hg.fk(prototype, q).poses_mm_deg
    R_BT = rotation(*np.radians(TRACKER_ROTATION_DEG))
    lines = ["# frame: tracker",
             "t_s,q1_mm,q2_mm,q3_mm,q4_mm,q5_mm,q6_mm," +
             ",".join(f"reflector{k}_{c}_mm" for k in (1, 2, 3) for c in "xyz")]
    for k in range(n):
        R_BP = rotation(*np.radians(actual[k, 3:]))
        cells = [repr(10.0 * k)] + [repr(v) for v in q[k]]
        for r_P in REFLECTORS_P_MM:
            p_B = actual[k, :3] + R_BP @ r_P
            m_T = R_BT.T @ (p_B - TRACKER_POSITION_MM) + rng.normal(0, 0.002, 3)
            cells += [repr(v) for v in m_T]
        lines.append(",".join(cells))
    path = tmp_path_factory.mktemp("tracker") / "tracker.csv"
    path.write_text("\n".join(lines) + "\n")
    return path


def test_register_matches_the_cli_and_finds_the_tracker(cli, tracker_csv, tmp_path):
    out_csv = tmp_path / "base.csv"
    r = hg.register(tracker_csv, reflector_guess_P_mm=[[0, 0, 10]] * 3)
    out = cli("register", "--tracker", str(tracker_csv), "--out", str(out_csv), "--reflector-guess-mm", "0,0,10",
              "--json").stdout
    assert json.loads(r.to_json()) == json.loads(out)
    assert r.recording.to_csv(f"base-frame recording registered from {tracker_csv}") == out_csv.read_text()
    assert r.converged and r.measurements == 40 * 3
    # The fitted tracker frame is the simulated one within 4 of its sigmas (fitted jointly with the
    # geometry, its height is weakly identified: sigma about 1.9 mm).
    X, sigma = r.tracker_to_base_mm_deg, r.tracker_to_base_sigma
    assert X.shape == (6,) and sigma.shape == (6,) and np.all(sigma > 0)
    assert np.all(np.abs(X - np.r_[TRACKER_POSITION_MM, TRACKER_ROTATION_DEG]) <= 4 * sigma)
    assert r.reflectors_P_mm.shape == (3, 3) and r.reflectors_sigma_mm.shape == (3, 3)
    assert r.geometry_delta.shape == (60,)
    assert len(r.recording) == 40 and r.rejected == []


def test_register_text_and_no_geometry(tracker_csv):
    r = hg.register(tracker_csv.read_text(), fit_geometry=False, loss="cauchy")
    assert not np.any(r.geometry_delta)
    assert r.converged
    # Without the geometry the tracker frame and reflectors are tight: tens of micrometres at 1.5 m.
    X, sigma = r.tracker_to_base_mm_deg, r.tracker_to_base_sigma
    assert np.all(np.abs(X - np.r_[TRACKER_POSITION_MM, TRACKER_ROTATION_DEG]) <= 4 * sigma)
    assert sigma[2] < 0.05 and sigma[5] < 0.002
    np.testing.assert_allclose(r.reflectors_P_mm, REFLECTORS_P_MM, atol=0.03)


def test_register_bad_input_names_the_field(tracker_csv):
    with pytest.raises(hg.InvalidInput) as e:
        hg.register(tracker_csv, reject_sigma=-1)
    assert e.value.pointer == "/reject_sigma"
    with pytest.raises(hg.InvalidInput) as e:
        hg.register(tracker_csv, loss="l1")
    assert e.value.pointer == "/loss" and e.value.value == "l1"
    with pytest.raises(hg.InvalidInput) as e:
        hg.register("q1_mm,q2_mm\n1,2\n")
    assert e.value.pointer.startswith("line")


# ---- compensate -----------------------------------------------------------------------------------

@pytest.fixture(scope="module")
def model_file(cli, root, tmp_path_factory):
    """The calibrated model of example recording a (`hexaglide diagnose --save-model`)."""
    path = tmp_path_factory.mktemp("model") / "model.json"
    cli("diagnose", "--recording", str(root / "examples" / "recordings" / "recording-a.csv"), "--save-model", str(path))
    return path


def poses_csv(poses, path):
    header = "x_mm,y_mm,z_mm,rx_deg,ry_deg,rz_deg"
    path.write_text(header + "\n" + "\n".join(",".join(repr(v) for v in row) for row in poses.tolist()) + "\n")
    return path


POSES = np.array([[0, 0, 278.256, 0, 0, 0], [10, -5, 290, 1, 0, -2], [-20, 15, 260, 0, 2, 1],
                  [500, 0, 278, 0, 0, 0]], dtype=float)


def test_compensate_matches_the_cli(cli, model_file, tmp_path):
    path = poses_csv(POSES, tmp_path / "poses.csv")
    out_dir = tmp_path / "exports"
    out = cli("compensate", "--model", str(model_file), "--poses", str(path), "--direction", "-1",
              "--temperature-rise-K", "2.5", "--export", "all", "--out-dir", str(out_dir), "--rows", "101",
              "--json").stdout
    r = hg.compensate(model_file, poses_mm_deg=POSES, direction_of_travel=-1, temperature_rise_K=2.5,
                      formats="all", rows=101)
    assert json.loads(r.to_json()) == json.loads(out)
    files = r.files
    assert set(files) == {p.name for p in out_dir.iterdir()}
    for name, text in files.items():
        assert (out_dir / name).read_text() == text, name
    csv = cli("compensate", "--model", str(model_file), "--poses", str(path), "--direction", "-1",
              "--temperature-rise-K", "2.5").stdout
    assert r.commands_csv() == csv


def test_compensate_arrays(model_file, prototype):
    r = hg.compensate(model_file, poses_mm_deg=POSES, formats=["csv"], rows=51)
    assert r.q_mm.shape == (4, 6) and r.nominal_q_mm.shape == (4, 6) and r.direction.shape == (4, 6)
    np.testing.assert_array_equal(r.ok, [True, True, True, False])
    assert r.errors[3] and r.errors[0] is None
    np.testing.assert_allclose(r.nominal_q_mm[:3], hg.ik(prototype, POSES[:3]).q_mm, atol=1e-9)
    # The model corrects by micrometres to a fraction of a millimetre, not by nothing.
    correction = np.abs(r.q_mm[:3] - r.nominal_q_mm[:3])
    assert correction.max() > 1e-4 and correction.max() < 2.0
    np.testing.assert_allclose(r.targets_mm_deg, POSES, atol=1e-9)
    assert r.table_nominal_mm.shape == (6, 51)
    assert r.table_forward_trim_mm.shape == (6, 51) and r.table_reverse_trim_mm.shape == (6, 51)
    assert np.all(np.diff(r.table_nominal_mm, axis=1) > 0)
    assert r.table_interpolation_error_mm.shape == (6,)
    assert isinstance(r.calibrated_geometry, hg.Geometry)
    assert list(r.files) and list(r.files)[0].endswith(".csv")
    # Without formats, to_json has no export (as the CLI without --export).
    assert "export" not in hg.compensate(model_file, poses_mm_deg=POSES[:1]).to_dict()


def test_compensate_from_a_diagnosis_object_equals_from_its_saved_model(model_file, root):
    d = hg.diagnose(root / "examples" / "recordings" / "recording-a.csv")
    a = hg.compensate(d, poses_mm_deg=POSES[:3])
    b = hg.compensate(json.loads(model_file.read_text()), poses_mm_deg=POSES[:3])
    np.testing.assert_array_equal(a.q_mm, b.q_mm)


def test_compensate_bad_input_names_the_field(model_file):
    with pytest.raises(hg.InvalidInput) as e:
        hg.compensate(model_file, formats=["punch_cards"])
    assert e.value.pointer == "/formats/0" and e.value.value == "punch_cards"
    with pytest.raises(hg.InvalidInput) as e:
        hg.compensate(model_file, formats="csv", rows=1000)
    assert e.value.pointer == "/rows"
    with pytest.raises(hg.InvalidInput) as e:
        hg.compensate(model_file, poses_mm_deg=POSES, direction_of_travel=0)
    assert e.value.pointer == "/context/direction_of_travel"
    with pytest.raises(hg.InvalidInput) as e:
        hg.compensate(model_file, poses_mm_deg=[[0, 0, np.nan, 0, 0, 0]])
    assert e.value.pointer == "poses_mm_deg/0/2"
    with pytest.raises(hg.InvalidInput) as e:
        hg.compensate({"geometry_delta": "x"}, formats="csv")
    assert e.value.pointer.startswith("/calibrated_model")


def test_export_formats_are_listed():
    names = [f["name"] for f in hg.export_formats()]
    assert names[:2] == ["linuxcnc_type0", "linuxcnc_type1"] and "plc_thermal" in names


def test_compensated_commands_bring_the_simulated_machine_to_its_targets(prototype):
    """Closed loop from Python: synth a machine, diagnose its recording, compensate, run both command sets."""
    s = hg.synth("backlash", [2, 5], 0.03, stops=400, seed=11)
    d = hg.diagnose(s.recording)
    machine = s.machine()
    assert isinstance(machine.geometry, hg.Geometry)
    rng = np.random.default_rng(12)
    n = 80
    targets = prototype.home_mm_deg + np.column_stack([rng.uniform(-20, 20, (n, 2)), rng.uniform(-30, 30, n),
                                                       rng.uniform(-2, 2, (n, 3))])
    nominal = hg.ik(prototype, targets).q_mm
    compensation = hg.compensate(d, poses_mm_deg=targets)
    assert compensation.ok.all()

    def rms_error_mm(commands):
        measured = machine.run(commands, seed=2).measured_pose_mm_deg
        return float(np.sqrt(np.mean((measured[:, :3] - targets[:, :3]) ** 2)))

    before, after = rms_error_mm(nominal), rms_error_mm(compensation.q_mm)
    assert after < before / 5, (before, after)
    assert after < 0.02, after  # the instrument noise is 0.005 mm per coordinate
    with pytest.raises(hg.InvalidInput) as e:
        machine.run([[0, 0, 0, 0, 0, np.inf]])
    assert e.value.pointer == "motor_commands_mm/0/5"
    with pytest.raises(hg.InvalidInput) as e:
        hg.synth("compliance", [1], 1e-4, stops=100).machine()
    assert e.value.pointer == "/effects/0/effect"
