"""dexgrasp.grasping.squeeze: the squeeze re-solved along the contact normals (kinematic)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import yaml

from dexgrasp.cli import main
from dexgrasp.grasping.plan import effective_actuators, last_stage
from dexgrasp.grasping.squeeze import _bounded_step, normal_squeeze
from dexgrasp.hand.names import ACTUATOR_NAMES
from dexgrasp.hand.spec import HandSpec
from dexgrasp.kinematics.hand import HandKinematics

ROOT = Path(__file__).resolve().parents[1]
SPEC = ROOT / "dexgrasp" / "hand" / "data" / "dexlink_opposed_thumb.yaml"
# the opposed-thumb #6 Prismatic 4 Finger: a thumb and four fingertips on a 15 mm cylinder,
# every pad 0.9-4.1 mm off it at the grasp keyframe (so 5 mm takes in all five digits)
PRISM = ROOT / "grasp_library" / "feix_opposed_thumb" / "06_prismatic_4_finger.yaml"


@pytest.fixture(scope="module")
def kin():
    return HandKinematics.from_spec(HandSpec.load(SPEC))


def _palm_point(kin, data, stage, link, p_link_mm):
    eff = effective_actuators(data["keyframes"])[last_stage(data["keyframes"], stage)]
    P = kin.forward_actuators(np.radians([eff[n] for n in ACTUATOR_NAMES]))
    T = P[link]
    return T[:3, :3] @ (np.asarray(p_link_mm) * 1e-3) + T[:3, 3]


def test_each_contact_point_moves_the_depth_along_the_inward_normal(kin):
    """Through the full forward kinematics (not the linearisation the solve uses), the grasp
    -> squeeze targets move each unclipped digit's contact point 0.5 mm along the object's
    inward normal, within 0.05 mm, and less than 0.05 mm across it."""
    data = yaml.safe_load(PRISM.read_text())
    new, rows = normal_squeeze(data, kin, depth_mm=0.5, max_gap_mm=5.0)
    assert {r.digit for r in rows} == {"thumb", "index", "middle", "ring", "little"}
    checked = 0
    for r in rows:
        assert r.link.startswith(r.digit)
        assert np.isclose(np.linalg.norm(r.normal_palm), 1.0, atol=1e-3)
        if r.clipped:
            continue
        before = _palm_point(kin, new, "grasp", r.link, r.point_link_mm)
        after = _palm_point(kin, new, "squeeze", r.link, r.point_link_mm)
        move = (after - before) * 1e3
        n = np.asarray(r.normal_palm)
        along = float(move @ n)
        across = float(np.linalg.norm(move - along * n))
        assert along == pytest.approx(0.5, abs=0.05), r
        assert across < 0.05, r
        assert r.direction_err_deg < 6.0      # an abducted finger flexes out of the normal
        checked += 1
    assert checked >= 3


def test_only_the_squeeze_keyframe_and_the_contact_digits_change(kin):
    data = yaml.safe_load(PRISM.read_text())
    new, rows = normal_squeeze(data, kin, depth_mm=2.0, max_gap_mm=5.0)
    si = last_stage(data["keyframes"], "squeeze")
    for i, (a, b) in enumerate(zip(data["keyframes"], new["keyframes"], strict=True)):
        if i != si:
            assert a == b
    moved = {k for r in rows for k in r.steps_deg}
    old = effective_actuators(data["keyframes"])[si]
    now = effective_actuators(new["keyframes"])[si]
    for n in ACTUATOR_NAMES:
        if n not in moved:
            assert now[n] == old[n], n
    # the thumb's abduction servo takes part (what moves an opposed thumb's pad into it)
    assert "thumb_abd" in moved
    assert "plan squeeze --depth-mm 2" in new["notes"]


def test_the_bounded_step_stays_within_the_limits_and_beats_clipping():
    """A step the unbounded solve drives past a limit: the bounded one keeps every actuator
    within its range and comes at least as near the target as clipping the unbounded step."""
    rng = np.random.default_rng(3)
    names = ("a", "b")
    for _ in range(50):
        J = rng.normal(size=(3, 2)) * 0.05
        target = rng.normal(size=3) * 1e-3
        start = [float(rng.uniform(0, 10)), float(rng.uniform(0, 10))]
        lim = {"a": (0.0, 12.0), "b": (0.0, 12.0)}
        step, clipped = _bounded_step(J, target, names, start, lim)
        deg = np.degrees(step) + start
        assert np.all(deg >= -1e-9) and np.all(deg <= 12.0 + 1e-9)
        free = np.linalg.pinv(J) @ target
        lo = np.radians([0.0 - s for s in start])
        hi = np.radians([12.0 - s for s in start])
        naive = np.clip(free, lo, hi)
        assert np.linalg.norm(J @ step - target) <= np.linalg.norm(J @ naive - target) + 1e-12
        assert bool(clipped) == bool(np.any((free < lo) | (free > hi)))


def _away(data):
    """The posture with the palm 100 mm back along its normal: no digit near the object."""
    from dexgrasp.library.posture import hand_pose_mapping, hand_pose_matrix
    T = hand_pose_matrix(data["hand_pose"])
    T[:3, 3] -= T[:3, 0] * 0.1
    data["hand_pose"] = hand_pose_mapping(T)
    return data


def test_a_hand_away_from_the_object_has_nothing_to_squeeze(kin):
    """Negative control: with the palm 100 mm back no digit is near the cylinder, so there is
    no normal to squeeze along (an error, not a silent no-op)."""
    data = _away(yaml.safe_load(PRISM.read_text()))
    with pytest.raises(ValueError, match="no contact digit within"):
        normal_squeeze(data, kin, depth_mm=2.0)


def test_a_grasp_keyframe_deep_inside_the_object_is_not_a_contact(kin):
    """The opposed #32 Ventral's grasp keyframe drives the thumb 13 mm and the index 36 mm
    into the stick (its targets lie past the contact; the physics stalls them): no digit is at
    a contact there, so there is no normal to squeeze along."""
    data = yaml.safe_load((PRISM.parent / "32_ventral.yaml").read_text())
    with pytest.raises(ValueError, match="outside or inside"):
        normal_squeeze(data, kin, depth_mm=2.0)


def test_cli_writes_the_squeeze_and_exits_2_for_a_hand_away_from_it(tmp_path, capsys):
    f = tmp_path / PRISM.name
    f.write_text(PRISM.read_text())
    rc = main(["plan", "squeeze", "--spec", str(SPEC), "--depth-mm", "3", "--max-gap-mm", "5",
               "--write", str(f)])
    out, err = capsys.readouterr()
    assert rc == 0, err
    assert "(written)" in out and "mm along the normal" in out
    assert "plan squeeze --depth-mm 3" in f.read_text()
    assert f.read_text().splitlines()[0] == PRISM.read_text().splitlines()[0]  # schema comment
    f.write_text(yaml.safe_dump(_away(yaml.safe_load(f.read_text())), sort_keys=False))
    rc = main(["plan", "squeeze", "--spec", str(SPEC), str(f)])
    out, err = capsys.readouterr()
    assert rc == 2
    assert "no contact digit within" in err and len(err.strip().splitlines()) == 1
    assert "Traceback" not in err
