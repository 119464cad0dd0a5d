"""The grasp library: the Feix table, the 33 posture files, validation errors, the CLI."""

from __future__ import annotations

import json
import re
import shutil

import numpy as np
import pytest

from dexgrasp.cli import main
from dexgrasp.errors import InputError, UnknownNameError
from dexgrasp.hand.names import ACTUATOR_NAMES
from dexgrasp.library import (
    FEIX_TABLE,
    LibraryError,
    feix_grasp,
    find_posture,
    load_library,
    load_posture,
)
from dexgrasp.library.feix import CATEGORIES, OPPOSITIONS, THUMB_POSITIONS, vf_digits, vf_links
from dexgrasp.library.jsonschema import (
    SCHEMA_COMMENT,
    actuator_limits_deg,
    posture_json_schema,
    schema_path,
)
from dexgrasp.library.posture import library_dir, validate_file, validate_paths

LIB = library_dir()
FILES = sorted(LIB.glob("*.yaml"))
BASE = LIB / "01_large_diameter.yaml"


# ---- the taxonomy table ------------------------------------------------------------------------
def test_table_has_33_unique_types_with_valid_attributes():
    assert [g.id for g in FEIX_TABLE] == list(range(1, 34))
    assert len({g.name for g in FEIX_TABLE}) == len({g.slug for g in FEIX_TABLE}) == 33
    for g in FEIX_TABLE:
        assert g.category in CATEGORIES and g.opposition in OPPOSITIONS
        assert g.thumb in THUMB_POSITIONS
        assert vf_digits(g.virtual_fingers) <= set("12345")
        assert g.vf1 == ("palm" if g.opposition == "palm" else ("3" if g.id == 23 else "1"))
        assert vf_links(g, 2), g.name
    assert [g.id for g in FEIX_TABLE if g.vf3] == [4, 5, 17]


def test_table_matches_the_object_catalog_names():
    from dexgrasp.objects.catalog import FEIX_GRASPS
    assert {g.id: g.slug for g in FEIX_TABLE} == FEIX_GRASPS


def test_feix_grasp_lookup():
    g = feix_grasp(26)
    assert g is feix_grasp("26") is feix_grasp("Sphere 4 Finger") is feix_grasp("sphere_4_finger")
    assert g is feix_grasp("26_sphere_4_finger")
    assert g.file_stem == "26_sphere_4_finger"
    with pytest.raises(UnknownNameError):
        feix_grasp("Power Grip")


# ---- the library files -------------------------------------------------------------------------
def test_library_has_one_file_per_type_with_the_schema_comment():
    assert [p.stem for p in FILES] == [g.file_stem for g in FEIX_TABLE]
    for p in FILES:
        assert p.read_text().splitlines()[0] == SCHEMA_COMMENT, p.name


@pytest.mark.parametrize("path", FILES, ids=[p.stem for p in FILES])
def test_every_file_validates(path):
    assert validate_file(path) == []


def test_library_loads_in_si_units():
    lim = actuator_limits_deg()
    lo, hi = (np.radians([lim[n][i] for n in ACTUATOR_NAMES]) for i in (0, 1))
    postures = load_library()
    assert [p.feix.id for p in postures] == list(range(1, 34))
    for p in postures:
        T = p.hand_pose_T_object_palm
        assert T.shape == (4, 4) and np.allclose(T[:3, :3] @ T[:3, :3].T, np.eye(3))
        assert np.all(np.abs(T[:3, 3]) < 0.5)           # metres, not millimetres
        assert p.stages[:3] == ("pregrasp", "grasp", "squeeze")
        assert np.all(np.diff(p.times_s) > 0) and p.times_s[0] > 0
        A = p.actuators
        assert A.shape == (len(p.keyframes), 16)
        assert np.all(A >= lo - 1e-9) and np.all(A <= hi + 1e-9)
        assert np.allclose(p.pregrasp_T_object_palm[:3, :3], T[:3, :3])
        assert np.isclose(np.linalg.norm(p.pregrasp_T_object_palm[:3, 3] - T[:3, 3]),
                          np.linalg.norm(p.approach_offset))
        assert any(c.vf == 2 for c in p.expected_contacts)
        assert (p.path.parents[2] / "objects" / p.object).is_dir()


def test_find_posture_and_unnamed_actuators_keep_their_value():
    p = find_posture("Large Diameter")
    assert p is not None and p.feix.id == 1 and find_posture(1).path == p.path
    i = ACTUATOR_NAMES.index("thumb_abd")
    # thumb_abd is set in the pregrasp keyframe only: later keyframes keep it
    assert len({float(k.actuators[i]) for k in p.keyframes}) == 1
    assert p.keyframes[0].actuators[i] != 0


def test_committed_schema_is_not_stale():
    assert json.loads(schema_path().read_text()) == posture_json_schema(), \
        "run: dexgrasp library schema -o grasp_library/schema/posture.schema.json"


def test_schema_describes_actuator_ranges_and_stages():
    s = posture_json_schema()
    assert s["$schema"].endswith("2020-12/schema") and s["additionalProperties"] is False
    kf = s["properties"]["keyframes"]["items"]["properties"]
    assert kf["stage"]["enum"] == ["pregrasp", "grasp", "squeeze", "lift", "release"]
    act = kf["actuators_deg"]
    assert act["additionalProperties"] is False and list(act["properties"]) == list(ACTUATOR_NAMES)
    assert act["properties"]["thumb_abd"]["minimum"] == -60
    assert act["properties"]["index_pip"]["maximum"] == pytest.approx(89.02)


# ---- negative controls ---------------------------------------------------------------------------
def _copy(tmp_path, edit, name=None):
    """A copy of 01_large_diameter.yaml (same file name unless ``name``) with ``edit`` applied
    to its text; returns the path and the text's lines."""
    text = edit(BASE.read_text())
    path = tmp_path / (name or BASE.name)
    path.write_text(text)
    return path, text.splitlines()


def _line(lines, pattern):
    return next(i + 1 for i, s in enumerate(lines) if re.search(pattern, s))


def _one(path):
    errors = validate_file(path)
    assert len(errors) == 1, [str(e) for e in errors]
    assert errors[0].file == str(path)
    return errors[0]


def test_unknown_keys_at_any_level(tmp_path):
    path, lines = _copy(tmp_path, lambda t: t.replace("approach:\n", "approach:\n  speed_mm_s: 3\n")
                        + "colour: red\n")
    errors = validate_file(path)
    assert [(e.field, e.line) for e in errors] == [
        ("approach.speed_mm_s", _line(lines, "speed_mm_s")), ("colour", _line(lines, "^colour"))]
    assert all("unknown field" in e.message for e in errors)


def test_unknown_actuator(tmp_path):
    path, lines = _copy(tmp_path, lambda t: t.replace("stage: grasp, duration_s: 1.0, "
                                                      "actuators_deg: {", "stage: grasp, duration_s"
                                                      ": 1.0, actuators_deg: {index_mpc: 10, "))
    e = _one(path)
    assert e.field == "keyframes[1].actuators_deg.index_mpc"
    assert e.line == _line(lines, "index_mpc") and "unknown actuator 'index_mpc'" in e.message
    assert "index_mcp" in e.message


def test_out_of_range_value_names_the_range(tmp_path):
    path, lines = _copy(tmp_path, lambda t: re.sub(r"thumb_abd: [-\d.]+", "thumb_abd: 75", t,
                                                   count=1))
    e = _one(path)
    assert e.field == "keyframes[0].actuators_deg.thumb_abd"
    assert e.line == _line(lines, "thumb_abd: 75")
    assert "75 deg is outside the valid range [-60, 60] deg" in e.message


def test_stage_order_and_zero_duration(tmp_path):
    def edit(t):
        t = t.replace("stage: grasp, duration_s: 1.0", "stage: TMP, duration_s: 0")
        t = t.replace("stage: squeeze,", "stage: grasp,")
        return t.replace("stage: TMP,", "stage: squeeze,")
    path, lines = _copy(tmp_path, edit)
    errors = validate_file(path)
    got = {(e.field, e.line) for e in errors}
    assert got == {("keyframes[1].duration_s", _line(lines, "stage: squeeze")),
                   ("keyframes[2].stage", _line(lines, "stage: grasp"))}
    msgs = " | ".join(e.message for e in errors)
    assert "must be > 0" in msgs and "stage 'grasp' after 'squeeze'" in msgs


def test_feix_name_must_match_the_file_name_and_table(tmp_path):
    path, lines = _copy(tmp_path, lambda t: t.replace("name: Large Diameter",
                                                      "name: Small Diameter"))
    e = _one(path)
    assert (e.field, e.line) == ("feix.name", _line(lines, "^feix:"))
    assert "'Large Diameter'" in e.message
    path = tmp_path / "02_small_diameter.yaml"
    shutil.copy(BASE, path)
    fields = [e.field for e in validate_file(path)]
    assert fields == ["feix.id", "feix.name"] or fields == ["feix.id"]


def test_taxonomy_attributes_must_equal_the_table(tmp_path):
    path, _ = _copy(tmp_path, lambda t: t.replace("thumb: abducted", "thumb: adducted"))
    e = _one(path)
    assert e.field == "feix.thumb" and "'abducted'" in e.message


def test_unknown_object(tmp_path):
    path, lines = _copy(tmp_path, lambda t: t.replace("object: prim_cylinder_large",
                                                      "object: prim_cylinder_larg"))
    e = _one(path)
    assert (e.field, e.line) == ("object", _line(lines, "^object:"))
    assert "unknown object 'prim_cylinder_larg'" in e.message and "prim_cylinder_large" in \
        e.message


def test_unknown_link_and_min_above_links(tmp_path):
    def edit(t):
        t = t.replace("{vf: 1, links: [palm,", "{vf: 1, links: [palm_pad,", 1)
        return re.sub(r"(\{vf: 2, links: \[[^\]]*\], min: )\d+", r"\g<1>99", t)
    path, lines = _copy(tmp_path, edit)
    errors = validate_file(path)
    assert [(e.field, e.line) for e in errors] == [
        ("expected_contacts[0].links[0]", _line(lines, "palm_pad")),
        ("expected_contacts[1].min", _line(lines, "min: 99"))]
    assert "unknown link 'palm_pad'" in errors[0].message
    assert "exceeds the number of links" in errors[1].message


def test_link_outside_its_virtual_finger(tmp_path):
    path, _ = _copy(tmp_path, lambda t: t.replace("{vf: 1, links: [palm,",
                                                  "{vf: 1, links: [palm, index_distal,", 1))
    e = _one(path)
    assert e.field == "expected_contacts[0].links[1]" and "not part of VF1" in e.message


def test_all_errors_of_a_file_are_reported_together(tmp_path):
    def edit(t):
        t = t.replace("object: prim_cylinder_large", "object: no_such_object")
        t = re.sub(r"thumb_abd: [-\d.]+", "thumb_abd: -61", t, count=1)
        return t.replace("duration_s: 0.5\n", "duration_s: 0.5\n  colour: red\n", 1)
    path, lines = _copy(tmp_path, edit)
    errors = validate_file(path)
    assert [e.field for e in errors] == ["object", "approach.colour",
                                         "keyframes[0].actuators_deg.thumb_abd"]
    assert [e.line for e in errors] == sorted(e.line for e in errors)
    with pytest.raises(LibraryError) as info:
        load_posture(path)
    assert isinstance(info.value, InputError) and len(info.value.errors) == 3
    assert str(info.value).splitlines()[0].startswith(f"{path}:{_line(lines, '^object:')}: "
                                                      f"object: ")


def test_wrong_types_and_yaml_syntax(tmp_path):
    path, _ = _copy(tmp_path, lambda t: re.sub(r"position_mm: \[[^\]]*\]",
                                               "position_mm: [1, two]", t))
    fields = {e.field for e in validate_file(path)}
    assert fields == {"hand_pose.position_mm", "hand_pose.position_mm[1]"}
    path, _ = _copy(tmp_path, lambda t: t + "notes2: [unclosed\n")
    errors = validate_file(path)
    assert len(errors) == 1 and "YAML syntax error" in errors[0].message and errors[0].line


# ---- the CLI ---------------------------------------------------------------------------------
def test_cli_validate_exit_codes(tmp_path, capsys):
    assert main(["library", "validate"]) == 0
    assert capsys.readouterr().out.splitlines()[-1] == "33 files, 0 errors"
    bad, lines = _copy(tmp_path, lambda t: t.replace("object: prim_cylinder_large",
                                                     "object: nope") + "colour: red\n")
    assert main(["library", "validate", str(bad), str(BASE)]) == 2
    out = capsys.readouterr().out.splitlines()
    assert out[0].startswith(f"{bad}:{_line(lines, '^object:')}: object: unknown object")
    assert out[1].startswith(f"{bad}:{_line(lines, '^colour')}: colour: unknown field")
    assert out[-1] == "2 files, 2 errors"
    assert main(["library", "validate", str(tmp_path / "missing.yaml")]) == 2
    assert validate_paths([tmp_path / "missing.yaml"])[0].message == "no such file or directory"


def test_cli_validate_self_collision_names_the_keyframe_line(capsys, tmp_path):
    """``--self-collision``: opposed #9 as shipped until 2026-12-21 (before `plan pregrasp`):
    its pregrasp (line 14) and grasp (line 15) command the index into the middle finger
    (python-fcl); #1 commands nothing into itself; without the flag the same files are valid.
    A schema error is reported as before, not checked further."""
    root = library_dir().parent
    spec = str(root.parent / "dexgrasp/hand/data/dexlink_opposed_thumb.yaml")
    shipped = root / "feix_opposed_thumb" / "09_palmar_pinch.yaml"
    pinch = tmp_path / shipped.name
    pinch.write_text(shipped.read_text().replace("index_abd: -27.4,", "index_abd: -60.0,", 1))
    wrap = root / "feix_opposed_thumb" / "01_large_diameter.yaml"
    assert main(["library", "validate", str(pinch), str(wrap)]) == 0
    capsys.readouterr()
    assert main(["library", "validate", "--self-collision", "--spec", spec, str(pinch),
                 str(wrap)]) == 2
    out = capsys.readouterr().out.splitlines()
    assert out[0].startswith(f"{pinch}:14: keyframes[0].actuators_deg: the pregrasp keyframe "
                             f"commands index_proximal into middle_proximal by 0.67 mm")
    assert out[1].startswith(f"{pinch}:15: keyframes[1].actuators_deg: the grasp keyframe")
    assert out[-1] == "2 files, 2 errors"
    assert main(["library", "validate", "--self-collision", "--spec", spec, str(wrap)]) == 0


def test_cli_list_and_show_json(capsys):
    assert main(["library", "list", "--json"]) == 0
    rows = json.loads(capsys.readouterr().out)
    assert len(rows) == 33 and rows[0]["name"] == "Large Diameter"
    assert set(rows[0]) == {"id", "name", "category", "opposition", "thumb", "object", "file"}
    assert rows[19]["file"] == "grasp_library/feix/20_writing_tripod.yaml"
    assert main(["library", "show", "tripod", "--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    assert d["feix"]["id"] == 14 and d["object"]
    assert np.array(d["hand_pose_T_object_palm"]).shape == (4, 4)
    assert [k["stage"] for k in d["keyframes"]][:3] == ["pregrasp", "grasp", "squeeze"]
    assert len(d["keyframes"][0]["actuators_rad"]) == 16
    assert set(d["keyframes"][0]["actuators_deg"]) == set(ACTUATOR_NAMES)
    assert {"vf", "links", "min", "min_digits", "region", "extended"} == \
        set(d["expected_contacts"][0])
    assert main(["library", "show", "14"]) == 0
    assert "#14 Tripod" in capsys.readouterr().out
    assert main(["library", "list"]) == 0
    assert len(capsys.readouterr().out.splitlines()) == 34


def test_cli_show_unknown_grasp_exits_2(capsys):
    assert main(["library", "show", "Power Grip"]) == 2
    assert "unknown Feix grasp 'Power Grip'" in capsys.readouterr().err


def test_cli_schema_writes_the_schema(tmp_path, capsys):
    out = tmp_path / "s.json"
    assert main(["library", "schema", "-o", str(out)]) == 0
    assert capsys.readouterr().out.strip() == str(out)
    assert json.loads(out.read_text()) == posture_json_schema()
    assert main(["library", "schema"]) == 0
    assert json.loads(capsys.readouterr().out)["title"] == "dexgrasp grasp-library posture"


# ---- the opposed-thumb variant's library -----------------------------------------------------
OPPOSED = LIB.parent / "feix_opposed_thumb"
OPPOSED_FILES = sorted(OPPOSED.glob("*.yaml"))


def test_opposed_thumb_library_holds_feix_types_that_validate():
    """grasp_library/feix_opposed_thumb: files named and attributed like their grasp_library/
    feix counterparts (same type and expected contacts, and the same object unless the notes
    say why not: "The object is the ..., not the built-in library's ..."), valid by the same
    schema; most keep the object, so the two experiments compare type by type (five do not:
    #12 and #13 on a larger disc and sphere, which four fingertips side by side can reach,
    #24, #26 and #27 on other spheres)."""
    import yaml
    assert OPPOSED_FILES
    same_object = 0
    for p in OPPOSED_FILES:
        assert validate_file(p) == [], p.name
        mine, base = yaml.safe_load(p.read_text()), yaml.safe_load((LIB / p.name).read_text())
        for key in ("feix", "expected_contacts"):
            assert mine[key] == base[key], (p.name, key)
        if mine["object"] == base["object"]:
            same_object += 1
        else:
            notes = " ".join(mine["notes"].split())
            assert "not the built-in library's" in notes, (p.name, mine["object"])
        assert p.read_text().splitlines()[0] == SCHEMA_COMMENT, p.name
    assert same_object >= 28


def test_opposed_thumb_library_covers_the_whole_taxonomy():
    """Every Feix type has its posture for the opposed-thumb variant, under the same file name
    as in grasp_library/feix, so feix_opposed_thumb compares with feix_taxonomy type by type."""
    assert [p.name for p in OPPOSED_FILES] == [p.name for p in sorted(LIB.glob("*.yaml"))]
    assert len(OPPOSED_FILES) == 33


def test_opposed_thumb_experiment_names_its_hand_and_library():
    from pathlib import Path

    from dexgrasp.experiments.schema import load_config
    root = Path(__file__).parents[1]
    cfg = load_config(root / "experiments" / "feix_opposed_thumb.yaml")
    assert Path(cfg["hand"]["spec"]).resolve() == (
        root / "dexgrasp" / "hand" / "data" / "dexlink_opposed_thumb.yaml").resolve()
    assert (root / cfg["params"]["library"]).resolve() == OPPOSED.resolve()


def test_grasp_set_trials_run_on_the_experiments_hand_and_world(monkeypatch, tmp_path):
    """A grasp_set trial checks its posture with the experiment's hand (hand.spec), world
    overrides and supply voltage, not the built-in defaults: the opposed-thumb experiment
    would otherwise judge its postures with a thumb they were not written for."""
    from pathlib import Path

    import dexgrasp.grasping.check as check
    from dexgrasp.experiments import TrialSpec
    from dexgrasp.experiments.kinds import grasp_set
    from dexgrasp.experiments.schema import load_config
    root = Path(__file__).parents[1]
    cfg = load_config(root / "experiments" / "feix_opposed_thumb.yaml")
    cfg["world"] = {"overrides": {"friction": 0.4}}
    cfg["hand"]["supply_voltage"] = 7.4
    seen = {}

    class Stop(Exception):
        pass

    def fake(posture, protocol, **kw):
        seen.update(kw)
        raise Stop
    monkeypatch.setattr(check, "check_posture", fake)
    trial = TrialSpec(trial_id="07", params={"file": str(OPPOSED / "07_prismatic_3_finger.yaml")})
    with pytest.raises(Stop):
        grasp_set.run_trial(cfg, trial, 0, tmp_path)
    assert Path(seen["kin"].spec.path).name == "dexlink_opposed_thumb.yaml"
    assert seen["world_config"].friction == pytest.approx(0.4)
    assert seen["supply_voltage"] == 7.4


def test_failure_modes_sort_misses_by_the_first_check_they_fail():
    """The grasp_set summary's ``failure_modes``: each failed trial under the first mode it
    meets, in protocol order (a passing trial has none; an approach that presses outranks
    the loss that follows it; a grasp that holds on the wrong links is 'wrong contacts')."""
    from dexgrasp.experiments.kinds.grasp_set import _failure_modes, failure_mode

    def rec(tid, passed=False, reasons=(), contacts=None, status="ok"):
        return {"trial_id": tid, "status": status, "passed": passed,
                "reason": "; ".join(reasons) or None,
                "metrics": {"reasons": list(reasons), "contact_links": contacts or {}}}

    held = {"thumb_distal": 3.0, "index_distal": 2.0}
    recs = [rec("a", passed=True, contacts=held),
            rec("b", reasons=["approach presses the object with 9.0 N > 1 N (palm)",
                              "VF1: 0 of ['palm'] touch"]),
            rec("c", reasons=["VF1: 0 of ['thumb_distal'] touch", "disturbance +x: object "
                              "o flung away"]),
            rec("d", reasons=["disturbance -y: drift 1.8 mm, rot 22.0 deg"], contacts=held),
            rec("e", reasons=["VF2: 1 of ['index_distal'] touch"], contacts=held),
            rec("f", reasons=["penetration 2.94 mm > 1 mm"], contacts=held),
            rec("g", status="error"),
            rec("h", reasons=["rollout: physics blow-up"]),
            rec("i", reasons=["disturbance +x: object o flung away", "lost at rest: with no "
                              "push the object also moves 503.4 mm, 29.9 deg in 1.5 s"],
                contacts=held),
            rec("j", reasons=["moved while closing: the closing hand moved the free object "
                              "19.2 mm, 20.6 deg from its pose before the grasp (limits 50 mm, "
                              "15 deg), so every push is judged from there",
                              "disturbance +x: drift 19.3 mm, rot 20.7 deg"], contacts=held)]
    modes = [failure_mode(r) for r in recs]
    assert modes == [None, "approach presses", "no contact once settled",
                     "slips under disturbance", "wrong contacts", "penetration", "error",
                     "rollout failed", "lost at rest", "moved while closing"]
    out = _failure_modes(recs)
    assert list(out) == ["error", "approach presses", "rollout failed",
                         "no contact once settled", "penetration", "lost at rest",
                         "moved while closing", "slips under disturbance", "wrong contacts"]
    assert out["wrong contacts"] == "1: e" and "a" not in " ".join(out.values())


def test_robustness_summary_counts_files_that_pass_every_repeat():
    """With palm-shifted repeats the grasp_set summary says how many files pass at their own
    pose (repeat 0), how many shifted repeats pass and which files pass them all; an error
    trial is a miss; without repeats there is no such block."""
    from dexgrasp.experiments.kinds.grasp_set import _robustness, summarize

    def rec(tid, rep, passed, status="ok"):
        return {"trial_id": f"{tid}-r{rep}", "repeat": rep, "status": status, "passed": passed,
                "reason": None, "metrics": {"reasons": [], "category": "power"}}
    recs = [rec("01_a", 0, True), rec("01_a", 1, True), rec("01_a", 2, True),
            rec("02_b", 0, True), rec("02_b", 1, False), rec("02_b", 2, True),
            rec("03_c", 0, False), rec("03_c", 1, True), rec("03_c", 2, True),
            rec("04_d", 0, True), rec("04_d", 1, True), rec("04_d", 2, False, status="error")]
    out = _robustness(recs)
    assert out == {"files": 4, "nominal_passed": 3, "shifted_repeats_passed": "6/8",
                   "every_repeat_passed": 1, "every_repeat_files": ["01_a"],
                   "fragile_files": ["02_b", "04_d"]}
    single = [{"trial_id": "01_a", "status": "ok", "passed": True, "reason": None,
               "metrics": {"reasons": [], "category": "power"}}]
    assert _robustness(single) is None
    assert "robustness" not in summarize({"params": {"protocol": "dexgrasp"}}, single)
    assert summarize({"params": {"protocol": "guarded"}}, recs)["robustness"] == out


def test_every_experiment_file_loads():
    """Each experiments/*.yaml passes the experiment schema (the robustness experiments ask
    for repeats and palm noise through it)."""
    from pathlib import Path

    from dexgrasp.experiments.schema import load_config
    root = Path(__file__).parents[1]
    files = sorted((root / "experiments").glob("*.yaml"))
    assert len(files) >= 10
    for f in files:
        cfg = load_config(f)
        assert cfg["name"] == f.stem, f
    rob = load_config(root / "experiments" / "feix_robustness.yaml")
    assert rob["trials"] == 3 and rob["params"]["pose_noise_mm"] > 0
    assert rob["params"]["protocol"] == "guarded"



def test_the_summary_lists_passes_by_their_weakest_contact_thinnest_first():
    """``pass_contact_margin_n``: the passes (not the failures, not trials without the
    metric) with their ``contact_margin_n``, thinnest first."""
    from dexgrasp.experiments.kinds.grasp_set import summarize

    def rec(tid, passed, margin):
        m = {"category": "power", "feix_type": tid, "object": "o", "epsilon": 0.1}
        if margin is not None:
            m["contact_margin_n"] = margin
        return {"trial_id": tid, "status": "ok", "passed": passed,
                "reason": None if passed else "VF2: none", "metrics": m}

    out = summarize({"params": {"protocol": "dexgrasp"}},
                    [rec("01", True, 2.5), rec("02", True, 0.014), rec("03", False, 0.0),
                     rec("04", True, None), rec("05", True, 0.3)])
    assert list(out["pass_contact_margin_n"].items()) == [("02", 0.014), ("05", 0.3),
                                                          ("01", 2.5)]

def test_validate_searches_a_folder_with_its_subfolders(capsys, tmp_path):
    """`dexgrasp library validate grasp_library` checks every posture under it (feix, daily,
    feix_opposed_thumb), not only files at the top level (which has none)."""
    from dexgrasp.cli import main
    from dexgrasp.library.posture import posture_files
    top = LIB.parent
    files, errors = posture_files([top])
    assert errors == [] and {f.parent.name for f in files} >= {"feix", "daily"}
    assert len(files) == sum(len(list(d.glob("*.yaml"))) for d in top.iterdir() if d.is_dir())
    nested = tmp_path / "a" / "b"
    nested.mkdir(parents=True)
    (nested / "01_large_diameter.yaml").write_text("feix: {id: 1}\n")
    assert main(["library", "validate", str(tmp_path)]) == 2
    assert "01_large_diameter.yaml" in capsys.readouterr().out


def test_index_finger_extension_keeps_its_index_out_of_the_light_tool_wrap():
    """#17 Index Finger Extension was derived (in both libraries) from #5 Light Tool's posture
    on the same handle; what makes it the other type is its index: extended (PIP crank at 0,
    so PIP and DIP straight) at grasp and squeeze, where #5 curls it around the handle, and
    expected on the handle as its own virtual finger (VF3), not as part of the wrap (VF2)."""
    for lib in (LIB, LIB.parent / "feix_opposed_thumb"):
        ext = load_posture(lib / "17_index_finger_extension.yaml")
        tool = load_posture(lib / "05_light_tool.yaml")
        pip = ACTUATOR_NAMES.index("index_pip")
        for kf_ext, kf_tool in zip(ext.keyframes[1:], tool.keyframes[1:], strict=True):
            assert kf_ext.actuators[pip] == 0.0
            assert kf_tool.actuators[pip] > np.radians(80.0)
        groups = {g.vf: set(g.links) for g in ext.expected_contacts}
        assert groups[3] == {"index_proximal", "index_middle", "index_distal"}
        assert not any(link.startswith("index_") for link in groups[2])
