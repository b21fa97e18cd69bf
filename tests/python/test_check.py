"""check: candidates against an accuracy budget; the CLI's JSON and Markdown, pass/fail, bad budgets."""
import json

import pytest

import hexaglide as hg


@pytest.fixture(scope="module")
def small_budget(root):
    """The example budget of the prototype on a coarser grid with fewer samples (seconds, not minutes)."""
    budget = json.loads((root / "examples" / "check" / "prototype-budget.json").read_text())
    grid = budget["workspace"]["grid"]
    grid["x_mm"]["step"] = grid["y_mm"]["step"] = 15
    budget["monte_carlo"]["samples_per_pose"] = 200
    budget["limits"] = [l for l in budget["limits"] if "quantile" not in l]
    return budget


def test_check_matches_the_cli(cli, small_budget, tmp_path, root):
    path = tmp_path / "budget.json"
    path.write_text(json.dumps(small_budget))
    candidate = root / "examples" / "tilted-axes.geometry.json"
    r = hg.check(path, [str(candidate), "paper-prototype"])  # the CLI's order: files, then presets
    out = cli("check", "--budget", str(path), "--preset", "paper-prototype", "--geometry", str(candidate), "--json",
              check=False)
    assert out.returncode == (0 if r.passed else 1)
    cli_doc = json.loads(out.stdout)
    assert json.loads(r.to_json()) == cli_doc
    markdown = cli("check", "--budget", str(path), "--preset", "paper-prototype", "--markdown", check=False).stdout
    assert hg.check(small_budget, "paper-prototype").markdown() == markdown


def test_a_tight_budget_fails_and_says_by_how_much(small_budget):
    tight = json.loads(json.dumps(small_budget))
    for limit in tight["limits"]:
        if limit["quantity"] == "monte_carlo_horizontal_max":
            limit["max_mm"] = 0.1
    ok = hg.check(small_budget)
    bad = hg.check(tight)
    assert ok.passed and not bad.passed
    (candidate,) = bad.candidates
    broken = [l for l in candidate["limits"] if not l["passed"]]
    assert [l["quantity"] for l in broken] == ["monte_carlo_horizontal_max"]
    assert broken[0]["margin"] == pytest.approx(0.1 - broken[0]["measured"]) and broken[0]["margin"] < -1
    xml = bad.junit_xml()
    assert "<failure" in xml and xml.count("<testcase") == len(candidate["limits"])


def test_check_cancels():
    calls = []

    def progress(index, count, fraction, stage):
        calls.append((index, count, stage))
        return False

    budget = {"tolerances": {"bar_length_mm": 0.2},
              "workspace": {"grid": {"x_mm": {"min": -30, "max": 30, "step": 5}, "y_mm": {"min": -30, "max": 30, "step": 5},
                                     "z_mm": {"min": 0, "max": 0}}},
              "workspace_origin": "home",
              "limits": [{"name": "h", "quantity": "monte_carlo_horizontal_max", "max_mm": 3}]}
    r = hg.check(budget, ["paper-prototype", "paper-prototype"], progress=progress)
    assert r.cancelled and calls and calls[0][:2] == (0, 2)
    assert len(r.candidates) == 1


def test_check_bad_budget_names_the_field(small_budget):
    bad = json.loads(json.dumps(small_budget))
    bad["limits"][0]["max_mm"] = -1
    with pytest.raises(hg.InvalidInput) as e:
        hg.check(bad)
    assert e.value.pointer == "/limits/0/max_mm"
    with pytest.raises(hg.InvalidInput) as e:
        hg.check(dict(small_budget, limits=[{"name": "p", "quantity": "predicted_accuracy", "max_mm": 0.05}]))
    assert e.value.pointer.startswith("/limits/0")


def test_predicted_accuracy_from_a_model_matches_the_cli(cli, small_budget, tmp_path, root):
    model = tmp_path / "model.json"
    recording = root / "examples" / "recordings" / "recording-a.csv"
    cli("diagnose", "--recording", str(recording), "--save-model", str(model))
    budget = dict(small_budget, limits=[{"name": "calibrated", "quantity": "predicted_accuracy", "max_mm": 0.05},
                                        {"name": "reach", "quantity": "unreachable_poses", "max_poses": 0}])
    path = tmp_path / "budget.json"
    path.write_text(json.dumps(budget))
    out = cli("check", "--budget", str(path), "--preset", "paper-prototype", "--model", str(model), "--json",
              check=False)
    r = hg.check(path, "paper-prototype", model=str(model))
    assert json.loads(r.to_json()) == json.loads(out.stdout)
    measured = r.candidates[0]["limits"][0]["measured"]
    assert measured == pytest.approx(hg.diagnose(recording).predicted_accuracy_mm)
