"""Collision-free approaches (`dexgrasp plan approach`): the kinematic sweep of the palm's
approach and the pregrasp edits that clear it (python-fcl; no physics rollout here)."""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import numpy as np
import pytest
import yaml

from dexgrasp.grasping.approach import (
    DEFAULT_MARGIN_MM,
    FLEXION,
    PALM_MARGIN_MM,
    _open,
    _pregrasp_deg,
    _sweep,
    _Sweeper,
    clear_approach,
    object_envelope_mm,
    sweep_approach,
)
from dexgrasp.grasping.check import _hand_collision, _object_mesh, object_collision_parts
from dexgrasp.grasping.plan import _default_kin, _rpy_matrix, effective_actuators
from dexgrasp.hand.names import ACTUATOR_NAMES
from dexgrasp.library.posture import actuator_limits_deg, library_dir, load_posture

LIB = library_dir()
# #9 as it stood until 2026-12-18 (its library file has since been re-made without the shove):
# the curled middle finger runs into the coin
PINCH = Path(__file__).parent / "data" / "palmar_pinch_2026-12-18" / "09_palmar_pinch.yaml"
LARGE = LIB / "01_large_diameter.yaml"    # its palm lands 0.6 mm from the cylinder


def _data(path):
    return yaml.safe_load(path.read_text())


def _palm_inside(mm: float = 5.0) -> dict:
    """#1 with the grasp pose moved ``mm`` palmar (palm frame +x), into the cylinder."""
    data = _data(LARGE)
    hp = data["hand_pose"]
    hp["position_mm"] = [round(float(v), 2) for v in np.asarray(hp["position_mm"], float)
                         + _rpy_matrix(hp["rpy_deg"]) @ np.array([mm, 0.0, 0.0])]
    return data


def test_an_open_hand_far_back_is_clear():
    """Positive control: all digits open, the palm retreated 200 mm and kept there."""
    data = _data(PINCH)
    data["keyframes"][0]["actuators_deg"] = {}
    data["hand_pose"]["position_mm"] = list(
        np.asarray(data["hand_pose"]["position_mm"], float)
        + _rpy_matrix(data["hand_pose"]["rpy_deg"]) @ np.array([-200.0, 0.0, 0.0]))
    sw = sweep_approach(data)
    assert sw.hits() == [] and sw.min_mm > 100.0
    new, fix = clear_approach(data)
    assert fix.opened == {} and fix.retreat_mm == 0.0 and fix.blocked == ()
    assert new == data                    # nothing to clear: the file is unchanged


def test_a_digit_that_runs_into_the_object_is_opened_just_enough():
    """#9 as shipped: the curled middle finger penetrates the coin on the way in. The cleared
    file keeps every link the margin away, opens only the middle finger, by the largest scale
    that clears (a step more closed is too close), and keeps the grasp and squeeze targets."""
    data = _data(PINCH)
    before = sweep_approach(data)
    assert before.links["middle_middle"][0] < 0.0 and "middle_middle" in before.hits()
    new, fix = clear_approach(data)
    assert set(fix.opened) == {"middle"} and 0.0 < fix.opened["middle"] < 1.0
    assert fix.blocked == () and fix.after.min_mm >= DEFAULT_MARGIN_MM
    assert sweep_approach(new).hits() == []                   # the written file, re-swept
    old_eff, new_eff = effective_actuators(data["keyframes"]), effective_actuators(
        new["keyframes"])
    for old, now in zip(old_eff[1:], new_eff[1:], strict=True):
        assert now == pytest.approx(old)                      # grasp and squeeze unchanged
    changed = {n for n in old_eff[0] if old_eff[0][n] != new_eff[0][n]}
    assert changed == set(FLEXION["middle"])
    # maximal: closing the middle finger 2 % further makes it too close again
    kin = _default_kin()
    sw = _Sweeper(data, kin, _hand_collision(kin.spec), 21)
    lim = actuator_limits_deg()
    closer = _open(_pregrasp_deg(data), "middle", fix.opened["middle"] + 0.02, lim)
    assert _sweep(sw, closer).links["middle_middle"][0] < DEFAULT_MARGIN_MM
    assert "Approach cleared by `dexgrasp plan approach`" in new["notes"]


def test_a_palm_inside_the_object_is_blocked_unless_the_pose_may_retreat():
    assert sweep_approach(_data(LARGE)).links["palm"][0] == pytest.approx(0.6, abs=0.1)
    data = _palm_inside(5.0)
    assert sweep_approach(data).links["palm"][0] < -4.0
    _, fix = clear_approach(data)
    assert "palm" in fix.blocked and fix.retreat_mm == 0.0
    new, fix = clear_approach(data, retreat=True)
    assert fix.blocked == () and fix.after.links["palm"][0] >= PALM_MARGIN_MM
    # the smallest retreat: 0.1 mm less and the palm is closer than its margin again
    assert 4.0 < fix.retreat_mm < 6.0
    kin = _default_kin()
    sw = _Sweeper(data, kin, _hand_collision(kin.spec), 21)
    short = _sweep(sw, _pregrasp_deg(data), (fix.retreat_mm - 0.1) * 1e-3)
    assert short.links["palm"][0] < PALM_MARGIN_MM
    # the grasp pose moved back along the approach direction (palm frame), by the retreat
    shift = np.subtract(new["hand_pose"]["position_mm"], data["hand_pose"]["position_mm"])
    R = _rpy_matrix(data["hand_pose"]["rpy_deg"])
    off = np.asarray(data["approach"]["offset_mm"], float)
    assert R.T @ shift == pytest.approx(off / np.linalg.norm(off) * fix.retreat_mm, abs=0.02)
    assert new["hand_pose"]["rpy_deg"] == data["hand_pose"]["rpy_deg"]


def test_cli_reports_writes_and_exits_by_what_is_left(tmp_path, capsys):
    from dexgrasp.cli import main
    pinch, palmar = tmp_path / PINCH.name, tmp_path / LARGE.name
    shutil.copy(PINCH, pinch)
    from dexgrasp.grasping.plan import dump_posture_text
    palmar.write_text(dump_posture_text(_palm_inside(5.0)))
    capsys.readouterr()
    assert main(["plan", "approach", str(pinch), str(palmar), "--json"]) == 1  # palm blocked
    rows = json.loads(capsys.readouterr().out)
    assert [r["blocked"] for r in rows] == [[], ["palm"]]
    assert pinch.read_text() == PINCH.read_text()             # no --write: untouched
    assert main(["plan", "approach", str(pinch), "--write"]) == 0
    out = capsys.readouterr().out
    assert "opened middle x" in out and "(written)" in out
    assert load_posture(pinch).keyframes[0].actuators is not None   # still a valid file
    assert pinch.read_text().splitlines()[:3] == PINCH.read_text().splitlines()[:3]
    assert sweep_approach(_data(pinch)).hits() == []
    (tmp_path / "bad").mkdir()
    bad = tmp_path / "bad" / PINCH.name
    bad.write_text(PINCH.read_text().replace("coin_us_quarter", "no_such_object"))
    assert main(["plan", "approach", str(bad)]) == 2
    assert "no_such_object" in capsys.readouterr().err


def _pybullet_gap_mm(name: str, gap_mm: float) -> float:
    """PyBullet's closest distance [mm] from object ``name`` (contact properties as the check
    sets them) to a 10 mm box placed ``gap_mm`` beyond the object's +x extent (a box keeps
    its margin inside, so it adds none)."""
    import pybullet as p

    from dexgrasp.objects.catalog import object_urdf
    from dexgrasp.sim.world import World
    w = World()
    try:
        body = p.loadURDF(str(object_urdf(name)), [0, 0, 0], physicsClientId=w.cid)
        w.set_contact_properties(body, [-1])
        x = float(_object_mesh(name).bounds[1][0]) + gap_mm * 1e-3 + 0.005
        col = p.createCollisionShape(p.GEOM_BOX, halfExtents=[0.005] * 3, physicsClientId=w.cid)
        probe = p.createMultiBody(0, col, basePosition=[x, 0, 0], physicsClientId=w.cid)
        return 1e3 * min(c[8] for c in p.getClosestPoints(body, probe, 0.05,
                                                          physicsClientId=w.cid))
    finally:
        w.close()


@pytest.mark.parametrize("name", ["prim_cylinder_large", "spray_can"])
def test_object_envelope_is_what_pybullet_adds(name):
    """The envelope (measured with sphere probes) agrees with an independent box probe: a
    one-part cylinder touches at its surface plus the world's 0.1 mm margin; the spray can's
    two parts make a Bullet compound whose parts keep Bullet's 1 mm, 0.9 mm more."""
    from dexgrasp.sim.world import WorldConfig
    env = object_envelope_mm(name)
    assert env == (0.9 if len(object_collision_parts(name)) > 1 else 0.0)
    seen = 3.0 - _pybullet_gap_mm(name, 3.0)     # how much earlier PyBullet touches [mm]
    assert seen == pytest.approx(1e3 * WorldConfig().collision_margin_m + env, abs=0.05)


def test_sweep_counts_the_envelope():
    """The sweep's distance is python-fcl's less the envelope: the same palm pose reads 0.9 mm
    closer to the two-part spray can than python-fcl measures."""
    data = _data(LIB.parent / "daily" / "01_large_diameter__spray_can.yaml")
    sw = _Sweeper(data, _default_kin(), _hand_collision(_default_kin().spec), 2)
    fk = sw.kin.forward_actuators(np.radians([_pregrasp_deg(data)[n] for n in ACTUATOR_NAMES]))
    raw = 1e3 * sw.hc.clearance("palm", fk["palm"], sw.mesh, sw._object_in_palm(1.0, 0.0))
    assert sw.links(_pregrasp_deg(data), ["palm"])["palm"][0] == pytest.approx(raw - 0.9)
