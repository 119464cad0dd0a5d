"""The generic experiment runner, through the CLI, with the physics-free ``selftest`` kind."""

from __future__ import annotations

import json
import sys
from pathlib import Path

import pytest

from dexgrasp.cli import main
from dexgrasp.errors import InputError
from dexgrasp.experiments import (
    ExperimentKind,
    experiment_json_schema,
    get_kind,
    load_config,
    load_hand_spec,
    register,
    trial_seed,
    write_json_schema,
)
from dexgrasp.experiments import selftest as st
from dexgrasp.experiments.schema import ExperimentConfigError, parse_set

SELFTEST = """\
experiment: selftest
name: smoke
seed: 3
params:
  n: 6
  fail_ids: [1]
  raise_ids: [2]
"""

INTERRUPT_AT: int | None = None


def _interrupting_trial(config, trial, seed, trial_dir):
    if trial.params["index"] == INTERRUPT_AT:
        raise KeyboardInterrupt  # what Ctrl-C raises in the running trial
    return st.run_trial(config, trial, seed, trial_dir)


register(ExperimentKind("test_interrupt", st.PARAMS, st.make_trials, _interrupting_trial,
                        st.summarize))


def run(capsys, *argv):
    rc = main([str(a) for a in argv])
    out, err = capsys.readouterr()
    return rc, out, err


def records(run_dir: Path) -> list[dict]:
    return [json.loads(line) for line in (run_dir / "trials.jsonl").read_text().splitlines()]


@pytest.fixture
def exp(tmp_path):
    p = tmp_path / "smoke.yaml"
    p.write_text(SELFTEST)
    return p


def test_schema_errors_are_all_collected_with_file_line_field(capsys, tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("experiment: selftest\nnmae: x\nseed: -1\nhand:\n  supply_voltage: abc\n"
                   "world: {gravity: 1}\ntrials: 0\nparams:\n  n: 2.5\n  fail_ids: [a]\n"
                   "  extra: 1\n")
    rc, out, err = run(capsys, "run", "experiment", bad, "--out", tmp_path / "r")
    assert rc == 2 and out == ""
    lines = err.strip().splitlines()
    expected = [f"{bad}:2: nmae: unknown field", f"{bad}:3: seed: must be >= 0",
                f"{bad}:5: hand.supply_voltage: expected a number",
                f"{bad}:6: world.gravity: unknown field", f"{bad}:7: trials: must be >= 1",
                f"{bad}:9: params.n: expected an integer",
                f"{bad}:10: params.fail_ids[0]: expected an integer",
                f"{bad}:11: params.extra: unknown field"]
    assert len(lines) == len(expected)
    for line, want in zip(lines, expected, strict=True):
        assert line.startswith(f"error: {want}"), (line, want)
    assert not (tmp_path / "r").exists()


def test_unknown_kind_and_missing_experiment(capsys, tmp_path):
    p = tmp_path / "k.yaml"
    p.write_text("name: x\nexperiment: nosuch\n")
    rc, _, err = run(capsys, "run", "experiment", p)
    assert rc == 2 and f"{p}:2: experiment: unknown experiment kind 'nosuch'" in err
    assert "selftest" in err
    p.write_text("name: x\n")
    rc, _, err = run(capsys, "run", "experiment", p)
    assert rc == 2 and f"{p}:1: experiment: missing required field" in err
    with pytest.raises(InputError, match="selftest"):
        get_kind("nosuch")


def test_set_overrides_before_validation(capsys, exp, tmp_path):
    assert parse_set("a.b=6") == (("a", "b"), 6)
    assert parse_set("x=[1, 2]")[1] == [1, 2] and parse_set("x=true")[1] is True
    assert parse_set("x=hello")[1] == "hello" and parse_set("x=1.5")[1] == 1.5
    # YAML 1.2 floats (PyYAML alone reads an exponent without a dot as a string)
    assert parse_set("x=1e-12")[1] == 1e-12 and parse_set("x=-5E3")[1] == -5000.0
    assert parse_set("x=e5")[1] == "e5" and parse_set("x=1e")[1] == "1e"
    cfg = load_config(exp, ["params.n=3", "params.fail_ids=[0, 2]", "description=two words",
                            "world.overrides.friction=0.8"])
    assert cfg["params"] == {"n": 3, "fail_ids": [0, 2], "raise_ids": [2], "sleep_s": 0.0}
    assert cfg["description"] == "two words" and cfg["world"]["overrides"] == {"friction": 0.8}
    with pytest.raises(ExperimentConfigError) as ei:
        load_config(exp, ["params.bogus=1", "params.n=-4", "hand.nope.deep=1"])
    msgs = [str(e) for e in ei.value.errors]
    assert any(m.startswith("--set: params.bogus: unknown field") and "params.bogus=1" in m
               for m in msgs)
    assert any(m.startswith("--set: params.n: must be >= 0") for m in msgs)
    assert any(m.startswith("--set: hand.nope: unknown field") for m in msgs)
    rc, _, err = run(capsys, "run", "experiment", exp, "--set", "params.nope=1")
    assert rc == 2 and "error: --set: params.nope: unknown field" in err
    rc, out, _ = run(capsys, "run", "experiment", exp, "-o", tmp_path / "r", "-j", 1,
                     "--set", "params.n=2", "--json")
    assert rc == 0 and json.loads(out)["trials"] == 2


def test_manifest_trials_and_error_trial(capsys, exp, tmp_path):
    rd = tmp_path / "run"
    rc, out, _ = run(capsys, "run", "experiment", exp, "--out", rd, "--workers", 1, "--json")
    assert rc == 0
    summary = json.loads(out)
    assert summary == json.loads((rd / "summary.json").read_text())
    assert (summary["experiment"], summary["name"], summary["trials"], summary["passed"]) == \
        ("selftest", "smoke", 6, 4)
    assert summary["errors"] == 1 and summary["complete"] is True
    m = json.loads((rd / "manifest.json").read_text())
    assert m["config"]["hand"] == {"spec": "builtin", "supply_voltage": 12.0, "overrides": {}}
    assert m["config"]["params"]["n"] == 6 and m["seed"] == 3 and m["config"]["seed"] == 3
    assert set(m["versions"]) >= {"dexgrasp", "numpy", "scipy", "pybullet", "trimesh",
                                  "python-fcl", "click", "pyyaml"}
    assert m["versions"]["numpy"] and m["cli"]["workers"] == 1 and m["cli"]["json"] is True
    assert {"python", "platform", "cpu", "git_commit", "start_time"} <= set(m)
    assert set(m["cpu"]) == {"model", "numpy_simd"}     # the machine, for cross-machine diffs
    assert m["trial_ids"] == [f"t{i:03d}" for i in range(6)]
    recs = records(rd)
    assert [r["trial_id"] for r in recs] == m["trial_ids"]
    by = {r["trial_id"]: r for r in recs}
    assert by["t002"]["status"] == "error" and by["t002"]["passed"] is False
    assert by["t002"]["reason"] == "RuntimeError: selftest trial 2 raised on purpose"
    assert by["t001"]["status"] == "ok" and by["t001"]["passed"] is False and by["t001"]["reason"]
    for r in recs:
        assert r["seed"] == trial_seed(3, r["trial_id"]) and r["wall_time_s"] >= 0
    md = (rd / "report.md").read_text()
    assert "| t002 | error | no |" in md and "![Trial values](plots/values.png)" in md
    assert m["git_commit"] is None or m["git_commit"] in md
    assert "- **cpu**: " in md
    page = (rd / "report.html").read_text()
    assert "data:image/png;base64," in page and "plots/values.png" not in page


def test_determinism_seed_and_workers(capsys, exp, tmp_path):
    def metrics(rd):
        return {r["trial_id"]: {k: v for k, v in r.items() if k != "wall_time_s"}
                for r in records(rd)}
    for name, workers in (("a", 1), ("b", 1), ("c", 2)):
        assert run(capsys, "run", "experiment", exp, "-o", tmp_path / name, "-j", workers)[0] == 0
    assert metrics(tmp_path / "a") == metrics(tmp_path / "b") == metrics(tmp_path / "c")
    assert run(capsys, "run", "experiment", exp, "-o", tmp_path / "d", "-j", 1, "--seed", 4)[0] \
        == 0
    va = metrics(tmp_path / "a")["t000"]["metrics"]["value"]
    assert metrics(tmp_path / "d")["t000"]["metrics"]["value"] != va
    assert trial_seed(0, "t000") == trial_seed(0, "t000") != trial_seed(1, "t000")
    assert trial_seed(0, "t000") == 3115148443102945773  # stable across processes and versions


def test_repeats_expand_trials(capsys, exp, tmp_path):
    rc, out, _ = run(capsys, "run", "experiment", exp, "-o", tmp_path / "r", "-j", 1,
                     "--set", "trials=2", "--set", "params.n=2", "--json")
    assert rc == 0 and json.loads(out)["trials"] == 4
    assert [r["trial_id"] for r in records(tmp_path / "r")] == \
        ["t000-r0", "t000-r1", "t001-r0", "t001-r1"]


@pytest.mark.parametrize("workers", [1, 2])
def test_interrupt_then_resume_without_duplicates(capsys, monkeypatch, tmp_path, workers):
    exp = tmp_path / "i.yaml"
    exp.write_text("experiment: test_interrupt\nparams: {n: 8}\n")
    rd = tmp_path / "run"
    monkeypatch.setattr(sys.modules[__name__], "INTERRUPT_AT", 5)
    rc, _, err = run(capsys, "run", "experiment", exp, "-o", rd, "-j", workers)
    assert rc == 130 and "--resume" in err
    before = (rd / "trials.jsonl").read_text()
    ids = [r["trial_id"] for r in records(rd)]
    assert "t005" not in ids and len(ids) == len(set(ids))
    if workers == 1:
        assert ids == [f"t{i:03d}" for i in range(5)]
    summary = json.loads((rd / "summary.json").read_text())
    assert summary["complete"] is False and summary["trials"] == len(ids)
    assert "INCOMPLETE" in (rd / "report.md").read_text()
    rc, _, err = run(capsys, "run", "experiment", exp, "-o", rd, "-j", workers)
    assert rc == 2 and "--resume" in err  # an existing run is never appended to silently
    monkeypatch.setattr(sys.modules[__name__], "INTERRUPT_AT", None)
    rc, out, _ = run(capsys, "run", "experiment", exp, "-o", rd, "-j", workers, "--resume",
                     "--json")
    assert rc == 0 and json.loads(out)["complete"] is True
    text = (rd / "trials.jsonl").read_text()
    assert text.startswith(before)
    ids = [r["trial_id"] for r in records(rd)]
    assert sorted(ids) == [f"t{i:03d}" for i in range(8)]


def test_resume_after_torn_write_and_config_mismatch(capsys, exp, tmp_path):
    rd = tmp_path / "run"
    assert run(capsys, "run", "experiment", exp, "-o", rd, "-j", 1)[0] == 0
    full = records(rd)
    lines = (rd / "trials.jsonl").read_text().splitlines(keepends=True)
    (rd / "trials.jsonl").write_text("".join(lines[:2]) + lines[2][:15])  # killed mid-write
    rc, _, err = run(capsys, "run", "experiment", exp, "-o", rd, "--resume", "--set",
                     "params.n=7")
    assert rc == 2 and "config differs" in err and "params.n" in err
    rc, _, _ = run(capsys, "run", "experiment", exp, "-o", rd, "-j", 1, "--resume")
    assert rc == 0
    again = records(rd)
    assert [r["trial_id"] for r in again] == [r["trial_id"] for r in full]
    strip = [{k: v for k, v in r.items() if k != "wall_time_s"} for r in again]
    assert strip == [{k: v for k, v in r.items() if k != "wall_time_s"} for r in full]
    rc, _, err = run(capsys, "run", "experiment", exp, "--resume")
    assert rc == 2 and "--out" in err


def test_report_regenerates_identical_summary(capsys, exp, tmp_path):
    rd = tmp_path / "run"
    assert run(capsys, "run", "experiment", exp, "-o", rd, "-j", 2)[0] == 0
    first = (rd / "summary.json").read_text()
    for name in ("summary.json", "report.md", "report.html", "plots/values.png"):
        (rd / name).unlink()
    rc, out, _ = run(capsys, "report", rd, "--json")
    assert rc == 0 and (rd / "summary.json").read_text() == first
    assert json.loads(out) == json.loads(first)
    assert (rd / "report.md").exists() and (rd / "plots/values.png").stat().st_size > 1000
    assert run(capsys, "report", tmp_path / "nothing")[0] == 2


def test_default_out_dir_and_text_output(capsys, exp, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    rc, out, _ = run(capsys, "run", "experiment", exp, "-j", 1, "--set", "params.n=1")
    assert rc == 0 and "1/1 run" in out
    (rd,) = (tmp_path / "runs").iterdir()
    assert rd.name.startswith("smoke-") and rd.name.endswith("Z")


def test_hand_overrides_and_world_schema(tmp_path):
    p = tmp_path / "h.yaml"
    p.write_text("experiment: selftest\nhand:\n  overrides:\n    finger.nope_mm: 1\n"
                 "    palm.width_mm: 70.0\n")
    with pytest.raises(ExperimentConfigError) as ei:
        load_config(p)
    assert str(ei.value).startswith(f"{p}:4: hand.overrides.finger.nope_mm: no field")
    cfg = load_config(p, ["hand.overrides={finger.proximal_mm: 52.0}"])
    assert load_hand_spec(cfg).finger.lengths[0] == pytest.approx(0.052)
    with pytest.raises(ExperimentConfigError, match="--set: hand.overrides.palm.width_mm: hand "
                                                    "spec rejects the value: must be > 0"):
        load_config(p, ["hand.overrides={palm.width_mm: -1}"])
    register(ExperimentKind("test_world", st.PARAMS, st.make_trials, st.run_trial, st.summarize,
                            world_schema={"friction": (float, 0.5, "coefficient [-]", 0.0)}),
             replace=True)
    p.write_text("experiment: test_world\nworld:\n  overrides:\n    friction: -1\n"
                 "    gravity: 0\n")
    with pytest.raises(ExperimentConfigError) as ei:
        load_config(p)
    assert [str(e) for e in ei.value.errors] == [
        f"{p}:4: world.overrides.friction: must be >= 0.0, got -1",
        f"{p}:5: world.overrides.gravity: unknown field; expected one of: friction"]


def test_json_schema_for_editors(tmp_path):
    schema = experiment_json_schema()
    assert schema["additionalProperties"] is False and "selftest" in \
        schema["properties"]["experiment"]["enum"]
    sel = next(a for a in schema["allOf"]
               if a["if"]["properties"]["experiment"]["const"] == "selftest")
    params = sel["then"]["properties"]["params"]["properties"]
    assert params["n"]["default"] == 4 and params["fail_ids"]["items"]["type"] == "integer"
    p = write_json_schema(tmp_path / "experiment.schema.json")
    assert json.loads(p.read_text()) == schema


def test_an_unknown_grasp_protocol_is_an_input_error_before_any_trial(capsys, tmp_path):
    """A grasp_set config naming no protocol of ``PROTOCOLS`` stops with exit 2 and the
    file:line: field, instead of running every trial into the same error."""
    p = tmp_path / "g.yaml"
    p.write_text("experiment: grasp_set\nparams:\n  library: grasp_library/feix\n"
                 "  protocol: dexgrasp_v2\n")
    rc, out, err = run(capsys, "run", "experiment", p, "--out", tmp_path / "r")
    assert rc == 2 and out == ""
    assert f"{p}:4: params.protocol: must be one of 'dexgrasp'" in err and "guarded" in err
    assert not (tmp_path / "r").exists()


def test_a_grasp_set_naming_a_missing_posture_file_is_an_input_error(capsys, tmp_path):
    """A typo in ``params.files`` stops the run before any trial with one line naming the
    field and the file (exit 2), rather than 'running' one error trial per listed file."""
    exp = Path(__file__).resolve().parents[1] / "experiments" / "feix_taxonomy.yaml"
    rc, _, err = run(capsys, "run", "experiment", exp, "-o", tmp_path / "r", "--set",
                     "params.files=[grasp_library/feix/01_large_diameter.yaml, nope.yaml]")
    assert rc == 2 and "params.files: no such posture file" in err and "nope.yaml" in err
    assert "01_large_diameter" not in err
    assert not (tmp_path / "r" / "trials.jsonl").exists()
    rc, _, err = run(capsys, "run", "experiment", exp, "-o", tmp_path / "r", "--set",
                     f"params.library={tmp_path / 'empty'}")
    assert rc == 2 and "params.library: no posture files" in err
