"""assemble: joint and instrument traces joined into a recording, the CLI's report; bad input."""
import json

import numpy as np
import pytest

import hexaglide as hg


# The halsampler pins `hexaglide synth --traces` writes.
PINS = ["q1_mm", "q2_mm", "q3_mm", "q4_mm", "q5_mm", "q6_mm", "load_N"]


@pytest.fixture(scope="module")
def traces(cli, tmp_path_factory):
    """Raw traces of a synthetic machine (`hexaglide synth --traces`): 62 stops, joints at 100 Hz."""
    d = tmp_path_factory.mktemp("traces")
    cli("synth", "--stops", "62", "--seed", "4", "--joint-rate-hz", "100", "--out", str(d / "direct.csv"),
        "--traces", str(d / "run"))
    return d


def test_assemble_matches_the_cli(cli, traces, tmp_path):
    joints, measurements = traces / "run.joints.hal", traces / "run.measurements.csv"
    covariates = traces / "run.temperature.csv"
    out, report = tmp_path / "recording.csv", tmp_path / "report.json"
    args = ["recording", "assemble", "--joints", str(joints), "--measurements", str(measurements),
            "--columns", ",".join(PINS), "--period-s", "0.01", "--out", str(out), "--report", str(report)]
    if covariates.exists():
        args += ["--covariates", str(covariates)]
    cli(*args)
    a = hg.assemble(joints, measurements, columns=PINS, period_s=0.01, covariates=covariates if covariates.exists() else None)
    assert a.to_json() + "\n" == report.read_text()
    assert a.to_dict() == json.loads(report.read_text())
    cli_recording = hg.read_recording(out)
    np.testing.assert_array_equal(a.recording.q_mm, cli_recording.q_mm)
    np.testing.assert_array_equal(a.recording.measured_pose_mm_deg, cli_recording.measured_pose_mm_deg)
    assert len(a.stops) == 62 and a.accepted.shape == (62,) and a.accepted.sum() == a.report["stops_accepted"]
    assert a.to_csv().startswith("#")
    # The assembled stops are the commanded ones of the direct recording.
    direct = hg.read_recording(traces / "direct.csv")
    np.testing.assert_allclose(a.recording.q_mm, direct.q_mm, atol=1e-3)


def test_assemble_from_text_and_options(traces):
    a = hg.assemble((traces / "run.joints.hal").read_text(), (traces / "run.measurements.csv").read_text(),
                    columns=PINS, period_s=0.01, clock="offset_and_drift", min_samples=3)
    assert len(a.recording) == 62


def test_assemble_bad_input_names_the_field(traces):
    joints, measurements = traces / "run.joints.hal", traces / "run.measurements.csv"
    with pytest.raises(hg.InvalidInput) as e:
        hg.assemble(joints, measurements, columns=PINS, period_s=0.01, min_dwell_s=-1)
    assert e.value.pointer == "/options/min_dwell_s"
    with pytest.raises(hg.InvalidInput) as e:
        hg.assemble("t_s,q1_mm\n0,1\n", measurements)
    assert e.value.pointer.startswith("/joints")
