"""`dexgrasp compare RUN_A RUN_B`: two stored runs matched trial by trial (nothing re-run)."""

from __future__ import annotations

import json

import pytest

from dexgrasp.cli import main
from dexgrasp.errors import InputError
from dexgrasp.report.compare import compare_runs, format_comparison


def _run(path, trials, *, experiment="grasp_set", spec=None, protocol="dexgrasp"):
    """A run directory as the runner leaves it: manifest.json and trials.jsonl."""
    path.mkdir()
    cfg = {"experiment": experiment, "name": path.name, "hand": {"spec": spec},
           "params": {"protocol": protocol}}
    (path / "manifest.json").write_text(json.dumps(
        {"format": 1, "experiment": experiment, "name": path.name, "config": cfg,
         "git_commit": "0123456789abcdef", "trial_ids": [t[0] for t in trials]}))
    with open(path / "trials.jsonl", "w") as f:
        for tid, passed, drift in trials:
            f.write(json.dumps({"trial_id": tid, "status": "ok", "passed": passed,
                                "reason": None if passed else f"{tid} slipped",
                                "metrics": {"drift_mm": drift, "epsilon": 0.1}}) + "\n")
    return path


@pytest.fixture
def runs(tmp_path):
    a = _run(tmp_path / "a", [("01", True, 1.0), ("02", True, 2.0), ("03", False, 500.0),
                              ("04", False, 400.0), ("05", True, 1.5)])
    b = _run(tmp_path / "b", [("01", True, 1.5), ("02", False, 300.0), ("03", True, 3.0),
                              ("04", False, 450.0)], spec="other.yaml")
    return a, b


def test_trials_are_matched_by_id_and_sorted_by_how_they_moved(runs):
    cmp = compare_runs(*runs)
    by = {t["trial_id"]: t for t in cmp["trials"]}
    assert [t["trial_id"] for t in cmp["trials"]] == ["01", "02", "03", "04", "05"]
    assert [by[i]["change"] for i in ("01", "02", "03", "04", "05")] == \
        ["both", "only_a", "only_b", "neither", "missing"]
    assert cmp["counts"] == {"both": 1, "only_a": 1, "only_b": 1, "neither": 1, "missing": 1}
    assert by["02"]["drift_mm"] == {"a": 2.0, "b": 300.0, "delta": 298.0}
    assert by["05"]["b"] == "missing" and by["05"]["drift_mm"]["delta"] is None
    assert by["02"]["reason_b"] == "02 slipped"
    assert (cmp["a"]["passed"], cmp["b"]["passed"]) == (3, 2)
    assert cmp["config_differences"] == ["name", "hand.spec"]


def test_a_run_compared_with_itself_has_no_change(runs):
    cmp = compare_runs(runs[0], runs[0])
    assert cmp["counts"]["only_a"] == cmp["counts"]["only_b"] == cmp["counts"]["missing"] == 0
    assert all(t["drift_mm"]["delta"] == 0 for t in cmp["trials"])
    assert cmp["config_differences"] == []


def test_cli_table_json_and_regression_exit(runs, capsys):
    a, b = map(str, runs)
    assert main(["compare", a, b, "--only-changes"]) == 0
    out = capsys.readouterr().out
    assert "only in A 1" in out and "02" in out and "(lost in B)" in out
    assert "\n01 " not in out            # passes in both: left out by --only-changes
    assert main(["compare", a, b, "--markdown"]) == 0
    md = capsys.readouterr().out
    assert "| 02 | pass | fail (lost in B) | 2.0 -> 300.0 |" in md and "| 01 | pass | pass |" in md
    assert main(["compare", a, b, "--json", "--metric", "drift_mm"]) == 0
    assert json.loads(capsys.readouterr().out)["metrics"] == ["drift_mm"]
    # 02 passed in A and fails in B, 05 is missing in B: both are regressions
    assert main(["compare", a, b, "--fail-on-regression"]) == 1
    assert "02, 05" in capsys.readouterr().err
    assert main(["compare", a, a, "--fail-on-regression"]) == 0


def test_bad_input_is_one_line_and_exit_2(runs, tmp_path, capsys):
    a, _ = runs
    other = _run(tmp_path / "c", [("01", True, 1.0)], experiment="fingertip_force")
    with pytest.raises(InputError, match="cannot compare a grasp_set run"):
        compare_runs(a, other)
    assert main(["compare", str(a), str(tmp_path / "nowhere")]) == 2
    err = capsys.readouterr().err
    assert err.startswith("error: ") and "not a run directory" in err
    assert len(err.strip().splitlines()) == 1


def test_daily_runs_of_two_hands_match_by_object(tmp_path, capsys):
    """`--by object`: a daily library's ``NN_type__OBJECT`` trials pair by object even where the
    two hands grasp it by different types; by id they would not pair at all."""
    a = _run(tmp_path / "a", [("11_power_sphere__apple", True, 9.5),
                              ("03_medium_wrap__hammer", False, 500.0),
                              ("09_palmar_pinch__die", False, 520.0)])
    b = _run(tmp_path / "b", [("26_sphere_4_finger__apple", False, 523.0),
                              ("02_small_diameter__hammer", True, 1.0),
                              ("09_palmar_pinch__die", True, 0.7)])
    by_id = compare_runs(a, b)
    assert by_id["counts"]["missing"] == 4 and by_id["by"] == "trial"
    cmp = compare_runs(a, b, by="object")
    rows = {t["trial_id"]: t for t in cmp["trials"]}
    assert list(rows) == ["apple", "hammer", "die"]
    assert [rows[o]["change"] for o in rows] == ["only_a", "only_b", "only_b"]
    assert rows["hammer"]["trial_a"] == "03_medium_wrap__hammer"
    assert rows["hammer"]["drift_mm"]["delta"] == pytest.approx(-499.0)
    assert main(["compare", str(a), str(b), "--by", "object"]) == 0
    out = capsys.readouterr().out
    assert "apple (#11 -> #26)" in out and "die  " in out and "die (#" not in out
    assert main(["compare", str(a), str(b), "--by", "objects"]) == 2


def test_matching_by_object_takes_the_best_of_an_objects_trials(tmp_path):
    """An object grasped by two types in one run is represented by its pass (then its least
    drift), whichever order the trials ran in; matching by trial still refuses a shared key."""
    a = _run(tmp_path / "a", [("13_precision_sphere__apple", False, 500.0),
                              ("11_power_sphere__apple", True, 9.5)])
    b = _run(tmp_path / "b", [("13_precision_sphere__apple", False, 500.0),
                              ("26_sphere_4_finger__apple", False, 12.0)])
    cmp = compare_runs(a, b, by="object")
    (row,) = cmp["trials"]
    assert row["trial_a"] == "11_power_sphere__apple" and row["a"] == "pass"
    assert row["trial_b"] == "26_sphere_4_finger__apple" and row["b"] == "fail"
    assert (row["n_a"], row["n_b"]) == (2, 2) and row["change"] == "only_a"
    assert "apple (#11 of 2 -> #26 of 2)" in format_comparison(cmp)


def test_a_comparison_says_when_the_runs_were_on_different_machines(runs, capsys):
    """Manifests that record versions and the CPU: a differing numpy version or SIMD set is
    named (text and JSON); a run compared with itself names nothing."""
    a, b = runs
    for path, numpy_v, simd in ((a, "2.4.6", ["AVX2", "AVX512F"]), (b, "2.4.6", ["AVX2"])):
        m = json.loads((path / "manifest.json").read_text())
        m.update(versions={"numpy": numpy_v, "pybullet": "3.2.7"}, python="3.11.7",
                 cpu={"model": "EPYC", "numpy_simd": simd})
        (path / "manifest.json").write_text(json.dumps(m))
    assert compare_runs(a, b)["environment_differences"] == ["cpu.numpy_simd"]
    assert compare_runs(a, a)["environment_differences"] == []
    assert main(["compare", str(a), str(b)]) == 0
    assert "machines differ in: cpu.numpy_simd" in capsys.readouterr().out
    assert main(["compare", str(a), str(a)]) == 0
    assert "machines differ" not in capsys.readouterr().out
