"""Collision-free pregrasps (`dexgrasp plan pregrasp`): the first keyframe, where the rollout
teleports the hand, keeps every non-adjacent pair of hand links apart (python-fcl; no physics)."""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import pytest
import yaml

from dexgrasp.experiments.kinds.common import kinematics_from_config
from dexgrasp.grasping.approach import _pregrasp_deg
from dexgrasp.grasping.check import _hand_collision
from dexgrasp.grasping.plan import dump_posture_text, effective_actuators
from dexgrasp.grasping.pregrasp import (
    DEFAULT_CLEARANCE_MM,
    DIGIT_ACTUATORS,
    _Approach,
    _limits_deg,
    _Pairs,
    _toward_open,
    clear_pregrasp,
    pregrasp_pairs,
)
from dexgrasp.hand.names import ACTUATOR_NAMES
from dexgrasp.library.posture import library_dir, load_posture

ROOT = library_dir().parent
OPP_SPEC = "dexgrasp/hand/data/dexlink_opposed_thumb.yaml"
OPP = ROOT / "feix_opposed_thumb"
CROSSED_TRIPOD = Path(__file__).parent / "data" / "tripod_crossed_2026-12-20" / "14_tripod.yaml"
LIBRARIES = [(ROOT / "feix", None), (ROOT / "daily", None), (OPP, OPP_SPEC),
             (ROOT / "daily_opposed_thumb", OPP_SPEC)]


@pytest.fixture(scope="module")
def opp():
    kin = kinematics_from_config({"hand": {"spec": OPP_SPEC}})
    return kin, _hand_collision(kin.spec)


def _with_pregrasp(path: Path, **deg) -> dict:
    data = yaml.safe_load(path.read_text())
    data["keyframes"][0]["actuators_deg"].update(deg)
    return data


def _pinch(**deg) -> dict:
    """Opposed #9 Palmar Pinch with the pregrasp its `plan pad` wrote until 2026-12-21: the
    index turned 60 deg ulnar and flexed 92.91 deg, 0.67 mm into the straight middle finger
    (`library validate --self-collision` listed it)."""
    return _with_pregrasp(OPP / "09_palmar_pinch.yaml", index_abd=-60.0, index_mcp=92.91, **deg)


def test_a_pregrasp_inside_itself_is_cleared_and_the_later_targets_kept(opp):
    kin, hc = opp
    data = _pinch()
    before = pregrasp_pairs(data, kin=kin, hc=hc)
    assert [(a, b) for a, b, d in before if d < 0] == [("index_proximal", "middle_proximal")]
    out, fix = clear_pregrasp(data, kin=kin, hc=hc)
    assert fix.before == tuple(before) and fix.blocked == ()
    assert pregrasp_pairs(out, kin=kin, hc=hc) == []
    # only the index moved, and only in the first keyframe: every later stage's effective
    # targets are the file's own
    assert set(fix.changed_deg) <= set(DIGIT_ACTUATORS["index"])
    assert effective_actuators(out["keyframes"])[1:] == effective_actuators(data["keyframes"])[1:]
    assert "Pregrasp cleared by `dexgrasp plan pregrasp`" in out["notes"]


def test_the_opening_is_as_small_as_the_clearance_allows(opp):
    """The bisection stops at the boundary: the closest pair of the moved index sits within a
    few tenths of a millimetre of the clearance (0.01 deg of file rounding towards open, 2^-12
    of the scale), so opening less would not clear."""
    kin, hc = opp
    out, fix = clear_pregrasp(_pinch(), kin=kin, hc=hc)
    pairs = [p for p in hc.pairs if "index" in (p[0].split("_")[0], p[1].split("_")[0])]
    d = _Pairs(kin, hc).distances(_pregrasp_deg(out), pairs)
    assert DEFAULT_CLEARANCE_MM <= min(d.values()) < DEFAULT_CLEARANCE_MM + 0.3


def test_three_fingers_crossed_are_cleared_together(opp):
    """Opposed #14 Tripod as shipped until 2026-12-21 (kept in tests/data; the library's has
    since been re-planned uncrossed): index and middle both turned ulnar and curled, the middle
    0.7 mm into the straight ring finger. Straightening the middle out of the ring alone puts
    it into the index, so the pair-by-pair moves cannot clear it; the common straightening
    does."""
    kin, hc = opp
    data = yaml.safe_load(CROSSED_TRIPOD.read_text())
    assert any(d < 0 for *_, d in pregrasp_pairs(data, kin=kin, hc=hc))
    out, fix = clear_pregrasp(data, kin=kin, hc=hc)
    assert fix.blocked == () and pregrasp_pairs(out, kin=kin, hc=hc) == []
    assert {d for d in fix.moved} <= {"index", "middle", "ring"}
    assert effective_actuators(out["keyframes"])[1:] == effective_actuators(data["keyframes"])[1:]


def test_the_cleared_pregrasp_does_not_open_into_the_approach(opp):
    """Opposed #2 Small Diameter's pregrasp until 2026-12-21 curled the thumb 4 mm into the
    palm (CMC at its 95 deg limit) behind the cylinder. Opening the thumb would sweep it through
    the cylinder as the palm comes in (python-fcl sweep: 20-30 mm clear before, -19 mm after
    opening its flexion), so the repair turns it on its abduction instead and keeps its
    approach at least as clear as the margin."""
    from dexgrasp.grasping.approach import DEFAULT_MARGIN_MM, sweep_approach
    kin, hc = opp
    data = _with_pregrasp(OPP / "02_small_diameter.yaml", thumb_abd=-48.0, thumb_cmc=95.0,
                          thumb_ip=44.79)
    assert pregrasp_pairs(data, kin=kin, hc=hc)[0][:2] == ("palm", "thumb_proximal")
    assert sweep_approach(data, kin=kin, hc=hc).hits() == []
    out, fix = clear_pregrasp(data, kin=kin, hc=hc)
    assert fix.blocked == () and pregrasp_pairs(out, kin=kin, hc=hc) == []
    sweep = sweep_approach(out, kin=kin, hc=hc)
    assert min(d for ln, (d, _) in sweep.links.items() if ln.startswith("thumb")) \
        >= DEFAULT_MARGIN_MM
    # the negative control: the thumb's flexion opened just enough to leave the palm (scale
    # 0.6, what the repair chose before it checked the approach) runs into the cylinder, and
    # the guard says so
    pre = _pregrasp_deg(data)
    opened = _toward_open(pre, ("thumb",), "open", 0.6, _limits_deg(kin))
    assert _Pairs(kin, hc).distances(opened, [("palm", "thumb_proximal")])[
        ("palm", "thumb_proximal")] >= DEFAULT_CLEARANCE_MM
    assert not _Approach(data, kin, hc, pre).ok(opened, ("thumb",))
    assert _Approach(data, kin, hc, pre).ok(_pregrasp_deg(out), ("thumb",))


def test_a_clear_pregrasp_comes_back_unchanged(opp):
    kin, hc = opp
    data = yaml.safe_load((OPP / "01_large_diameter.yaml").read_text())
    out, fix = clear_pregrasp(data, kin=kin, hc=hc)
    assert out == data and fix.before == () and fix.moved == {}


def test_the_flat_hand_keeps_the_default_clearance():
    """What makes the repair always possible: every digit straight (all actuators 0) is clear
    of every other by more than the default clearance, on both shipped hands."""
    for spec in (None, OPP_SPEC):
        kin = kinematics_from_config({"hand": {"spec": spec}})
        d = _Pairs(kin, _hand_collision(kin.spec)).distances(dict.fromkeys(ACTUATOR_NAMES, 0.0))
        assert min(d.values()) > DEFAULT_CLEARANCE_MM


@pytest.mark.parametrize("lib,spec", LIBRARIES, ids=lambda v: getattr(v, "name", str(v)))
def test_no_library_pregrasp_puts_the_hand_inside_itself(lib, spec):
    """Every shipped posture starts its rollout with the hand's links apart (python-fcl)."""
    kin = kinematics_from_config({"hand": {"spec": spec}})
    hc = _hand_collision(kin.spec)
    bad = {}
    for f in sorted(lib.glob("*.yaml")):
        hits = [p for p in pregrasp_pairs(yaml.safe_load(f.read_text()), kin=kin, hc=hc,
                                          clearance_mm=0.0)]
        if hits:
            bad[f.name] = hits
    assert bad == {}


def test_cli_reports_writes_and_exits(tmp_path, capsys):
    from dexgrasp.cli import main
    pinch = tmp_path / "09_palmar_pinch.yaml"
    pinch.write_text(dump_posture_text(_pinch()))
    text = pinch.read_text()
    capsys.readouterr()
    assert main(["plan", "pregrasp", "--spec", OPP_SPEC, str(pinch), "--json"]) == 0
    row, = json.loads(capsys.readouterr().out)
    assert row["before"][0][:2] == ["index_proximal", "middle_proximal"]
    assert row["blocked"] == [] and "index_abd" in row["changed_deg"]
    assert pinch.read_text() == text                        # no --write: untouched
    assert main(["plan", "pregrasp", "--spec", OPP_SPEC, str(pinch), "--write"]) == 0
    assert "(written)" in capsys.readouterr().out
    load_posture(pinch)                                     # still a valid file
    assert main(["plan", "pregrasp", "--spec", OPP_SPEC, str(pinch)]) == 0
    assert "pregrasp clear" in capsys.readouterr().out
    bad = tmp_path / "bad" / "09_palmar_pinch.yaml"
    bad.parent.mkdir()
    shutil.copy(pinch, bad)
    bad.write_text(bad.read_text().replace("index_abd", "index_abduction", 1))
    assert main(["plan", "pregrasp", str(bad)]) == 2
    assert "index_abduction" in capsys.readouterr().err


def test_planners_clear_the_pregrasp_they_write(tmp_path, capsys, opp):
    """The writer every re-solving planner shares (`plan pad`, `thumb`, `wrap`, `approach`)
    clears the pregrasp of what it writes: `plan pad` on opposed #9 wrote the colliding index
    above until 2026-12-21. A stand-in planner returns that posture here."""
    from dexgrasp.cli_plan import _resolve_files
    kin, hc = opp
    pinch = tmp_path / "09_palmar_pinch.yaml"
    shutil.copy(OPP / "09_palmar_pinch.yaml", pinch)
    rows = _resolve_files([str(pinch)], OPP_SPEC, True, True,
                          lambda data, dst, hc: (_pinch(), None), lambda fit: {},
                          lambda fit: "")
    assert rows[0]["pregrasp"]["before"][0][:2] == ["index_proximal", "middle_proximal"]
    written = yaml.safe_load(pinch.read_text())
    assert pregrasp_pairs(written, kin=kin, hc=hc, clearance_mm=0.0) == []
    assert effective_actuators(written["keyframes"])[1:] == \
        effective_actuators(_pinch()["keyframes"])[1:]
