"""Bad input raises hexaglide.InvalidInput with the core's pointer, value and reason."""
import numpy as np
import pytest

import hexaglide as hg


def raised(call, *args, **kwargs) -> hg.InvalidInput:
    with pytest.raises(hg.InvalidInput) as info:
        call(*args, **kwargs)
    return info.value


def test_invalid_input_is_a_value_error_with_fields():
    assert issubclass(hg.InvalidInput, ValueError)
    e = raised(hg.Geometry.preset, "no-such-machine")
    assert e.pointer == "/preset" and e.value == "no-such-machine" and e.reason
    assert "/preset" in str(e)


def test_geometry_json_errors_name_the_field(prototype):
    document = prototype.to_dict()
    document["legs"][2]["bar_length_mm"] = -1.0
    e = raised(hg.Geometry.from_json, document)
    assert e.pointer == "/legs/2/bar_length_mm" and e.value == "-1"
    e = raised(hg.Geometry.from_json, "{not json")
    assert e.pointer == "" and "JSON" in e.reason
    e = raised(hg.Geometry.from_parameters, prototype, bar_length_mm=[236.5] * 5 + [0.0])
    assert e.pointer == "/legs/5/bar_length_mm"
    e = raised(hg.Geometry.from_parameters, prototype, bar_length_mm=[1.0, 2.0])
    assert e.pointer == "bar_length_mm"


def test_array_shapes_and_non_finite_entries(prototype):
    e = raised(hg.ik, prototype, np.zeros((3, 5)))
    assert e.pointer == "poses_mm_deg" and e.value == "shape (3, 5)"
    poses = np.tile(prototype.home_mm_deg, (4, 1))
    poses[2, 4] = np.nan
    e = raised(hg.ik, prototype, poses)
    assert e.pointer == "poses_mm_deg/2/4" and e.reason == "must be a finite number"
    e = raised(hg.fk, prototype, [[0, 0, 0, np.inf, 0, 0]])
    assert e.pointer == "joints_mm/0/3"
    e = raised(hg.fk, prototype, "zeros")
    assert e.pointer == "joints_mm"
    e = raised(hg.fk, prototype, np.zeros(6), max_iterations=0)
    assert e.pointer == "/max_iterations" and e.value == "0"
    e = raised(hg.fk, prototype, np.zeros(6), max_iterations=2.5)
    assert e.pointer == "/max_iterations"


def test_study_request_errors(prototype):
    grid = {"x_mm": {"min": 0, "max": 0}, "y_mm": {"min": 0, "max": 0}, "z_mm": {"min": 278.256, "max": 278.256}}
    e = raised(hg.study, geometry=prototype, tolerances={"bar_length_mm": -0.2}, grid=grid)
    assert e.pointer == "/tolerances/bar_length_mm"
    e = raised(hg.study, geometry=prototype, tolerances={"bar_lenght_mm": 0.2}, grid=grid)
    assert "bar_lenght_mm" in e.pointer
    e = raised(hg.study, geometry=prototype, tolerances={"bar_length_mm": 0.2}, grid=grid, samples_per_pose=0)
    assert e.pointer == "/samples_per_pose"
    e = raised(hg.study, geometry=prototype, tolerances={"bar_length_mm": 0.2},
               poses_mm_deg=[[0, 0, 278.256, 0, 0, 0], [300, 0, 278.256, 0, 0, 0]])
    assert e.pointer == "/workspace/poses/1"
    e = raised(hg.paper_study, "bar_lengths")
    assert e.pointer == "source" and e.value == "bar_lengths"
    e = raised(hg.paper_study, "bar_length", z_reference="first")
    assert e.pointer == "/z_reference"


def test_optimize_diagnose_and_synth_errors(root):
    e = raised(hg.optimize, search={"starts": 0})
    assert e.pointer.startswith("/search/starts")
    e = raised(hg.optimize, {"search": {"start": 2}})
    assert "/search" in e.pointer
    bad_csv = "q1_mm,q2_mm,q3_mm,q4_mm,q5_mm,q6_mm,x_mm,y_mm,z_mm\n0,0,0,0,0,0,0,0,abc\n"
    e = raised(hg.Recording.from_csv, bad_csv)
    assert e.pointer == "line 2, column z_mm"
    recording = hg.read_recording(root / "examples" / "recordings" / "recording-a.csv")
    e = raised(hg.diagnose, recording, heldout_fraction=2.0)
    assert e.pointer == "/heldout_fraction"
    e = raised(hg.synth, "backlash", legs=[7], size=0.02, stops=100)
    assert e.pointer == "/effects/0/legs/0" and e.value == "7"
    e = raised(hg.synth, "no_such_effect", legs=[1], size=0.02, stops=100)
    assert e.pointer == "/effects/0/effect"
    e = raised(hg.synth, stops=0)
    assert e.pointer == "/stops"
