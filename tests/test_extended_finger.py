"""The extended-finger rule: #17 Index Finger Extension's index (VF3) must lie straight along
the tool once the grasp settles, so a squeeze that curls it round the handle cannot pass for
the type (`ContactGroup.extended`, `EXTENDED_PIP_MAX_DEG`)."""
from __future__ import annotations

from pathlib import Path

import pytest

from dexgrasp.library.posture import EXTENDED_PIP_MAX_DEG, ContactGroup, validate_file

ROOT = Path(__file__).parents[1]
VARIANT = ROOT / "dexgrasp" / "hand" / "data" / "dexlink_opposed_thumb.yaml"
CURLED = ROOT / "tests" / "data" / "toothbrush_curled_index_2026-12-23" / \
    "17_index_finger_extension__toothbrush.yaml"
INDEX = ("index_proximal", "index_middle", "index_distal")


def test_bent_judges_only_extended_groups_by_their_digits_pip():
    g = ContactGroup(3, INDEX, 1, 1, extended=True)
    straight = {"index_pip": EXTENDED_PIP_MAX_DEG - 0.1, "middle_pip": 89.0}
    curled = {"index_pip": EXTENDED_PIP_MAX_DEG + 0.1, "middle_pip": 0.0}
    assert g.bent(straight) is None               # the other fingers do not count
    why = g.bent(curled)
    assert why is not None and why.startswith("VF3: not extended") and "index PIP" in why
    assert ContactGroup(3, INDEX, 1, 1).bent(curled) is None   # not asked for
    assert g.bent({}) is None                     # no measurement, no verdict


def _edited_17(tmp_path, old, new):
    src = (ROOT / "grasp_library" / "feix" / "17_index_finger_extension.yaml").read_text()
    assert old in src
    f = tmp_path / "17_index_finger_extension.yaml"
    f.write_text(src.replace(old, new))
    return f, next(i for i, ln in enumerate(f.read_text().splitlines()) if new in ln) + 1


def test_17_without_extended_and_an_extended_thumb_are_input_errors(tmp_path):
    vf3 = ("links: [index_proximal, index_middle, index_distal], min: 1, min_digits: 1, "
           "extended: true}")
    f, line = _edited_17(tmp_path, vf3, vf3.replace(", extended: true", ""))
    errs = [str(e) for e in validate_file(f)]
    assert any(e.startswith(f"{f}:{line}: expected_contacts[2]:") and "needs 'extended: true'"
               in e for e in errs), errs
    vf1 = "thumb_distal], min: 1}"
    f, line = _edited_17(tmp_path, vf1, "thumb_distal], min: 1, extended: true}")
    errs = [str(e) for e in validate_file(f)]
    assert any(e.startswith(f"{f}:{line}: expected_contacts[0].links[1]:") and "not a finger's"
               in e for e in errs), errs


def test_the_shipped_17_files_are_valid():
    files = sorted(ROOT.glob("grasp_library/*/17_index_finger_extension*.yaml"))
    assert len(files) >= 5
    for f in files:
        assert validate_file(f) == [], f


@pytest.fixture(scope="module")
def variant():
    from dexgrasp.experiments.kinds.common import kinematics_from_config
    return kinematics_from_config({"hand": {"spec": str(VARIANT)}})


def test_an_index_curled_round_the_handle_does_not_pass_as_an_extension(variant):
    """Negative control, found on 2026-12-23: `dexgrasp plan adapt toothbrush --type 17
    --seed 2 --budget 16` on the opposed thumb tuned a squeeze 40 deg past the grasp onto every
    flexion actuator, the index's PIP crank too (0 -> 40 deg), and that candidate passed every
    other check (drift 3.7 mm, 7.5 deg) with the index curled round the handle. The rule
    fails it on the index's settled PIP, whatever else the host's physics decides."""
    from dexgrasp.grasping.check import check_posture
    from dexgrasp.library.posture import load_posture
    res = check_posture(load_posture(CURLED), kin=variant)
    assert not res.passed
    assert res.settled_actuators_deg["index_pip"] > EXTENDED_PIP_MAX_DEG + 5
    assert any(r.startswith("VF3: not extended (index PIP crank") for r in res.reasons), \
        res.reasons


def test_the_tuner_leaves_an_extended_fingers_pip_alone():
    """`plan tune`'s squeeze closes the flexion actuators of the contact digits that the file
    leaves equal; an extended finger's PIP is not one of them (the curled toothbrush above is
    what it did before), and without `extended` it is again."""
    import yaml

    from dexgrasp.grasping.plan import _closing_dirs
    data = yaml.safe_load((ROOT / "grasp_library" / "feix_opposed_thumb" /
                           "17_index_finger_extension.yaml").read_text())
    dirs = _closing_dirs(data)
    assert "index_pip" not in dirs and dirs.get("index_mcp") == 1.0
    for g in data["expected_contacts"]:
        g.pop("extended", None)
    assert _closing_dirs(data).get("index_pip") == 1.0


def test_22_parallel_extension_needs_its_fingers_extended(tmp_path):
    """#22's VF2 (the four fingers, flat on the object) carries the rule like #17's index."""
    from dexgrasp.library.feix import EXTENDED_VF, feix_grasp
    assert EXTENDED_VF == {17: 3, 22: 2} and feix_grasp(22).to_dict()["extended_vf"] == 2
    src = (ROOT / "grasp_library" / "feix" / "22_parallel_extension.yaml").read_text()
    assert "min_digits: 4, extended: true}" in src
    f = tmp_path / "22_parallel_extension.yaml"
    f.write_text(src.replace("min_digits: 4, extended: true}", "min_digits: 4}"))
    errs = [str(e) for e in validate_file(f)]
    assert len(errs) == 1 and "VF2 is an extended finger" in errs[0], errs


def test_adapting_keeps_an_extended_fingers_pip_where_the_template_has_it(variant, monkeypatch):
    """`plan adapt`'s closing walks each contact digit from pre-shape to grasp until it
    touches; an extended finger reaches by its MCP alone and its PIP keeps the template's
    grasp and squeeze targets. Found on 2026-12-24: #22 from the sticky notes onto the
    smartphone had closed the fingers' PIPs with the MCPs (20-21 deg, past the rule's
    EXTENDED_PIP_MAX_DEG) and failed the type. Control: with the rule's PIP set emptied the
    same adaptation moves them."""
    import yaml

    from dexgrasp.grasping.adapt import adapt_posture
    from dexgrasp.grasping.plan import effective_actuators, last_stage
    tpl = ROOT / "grasp_library" / "daily_opposed_thumb" / \
        "22_parallel_extension__sticky_notes.yaml"
    src = yaml.safe_load(tpl.read_text())
    pips = [f"{f}_pip" for f in ("index", "middle", "ring", "little")]

    def stages(data):
        eff = effective_actuators(data["keyframes"])
        kfs = data["keyframes"]
        return [{k: eff[last_stage(kfs, s)][k] for k in pips} for s in ("grasp", "squeeze")]

    out = adapt_posture(tpl, "smartphone", kin=variant, pad=False)
    for got, want in zip(stages(out), stages(src), strict=True):
        assert got == pytest.approx(want, abs=0.01)
    import dexgrasp.grasping.plan as plan  # a #22 file without `extended` is an input error
    monkeypatch.setattr(plan, "straight_pips", lambda data: set())
    free = adapt_posture(tpl, "smartphone", kin=variant, pad=False)
    moved = [abs(g[k] - w[k]) for g, w in zip(stages(free), stages(src), strict=True) for k in pips]
    assert max(moved) > 1.0, moved
