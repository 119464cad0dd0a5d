"""Seating the thumb on the object (``plan thumb --seat``) and re-staging a posture where its
grasp settles (``plan settle``, ``CheckResult.settled_hand_pose``)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import yaml
from click.testing import CliRunner

from dexgrasp.cli import cli
from dexgrasp.grasping.check import _rot_deg
from dexgrasp.grasping.plan import effective_actuators, last_stage
from dexgrasp.grasping.thumb import THUMB_ACTS, seat_thumb
from dexgrasp.kinematics.chain import transform
from dexgrasp.library.posture import hand_pose_mapping, hand_pose_matrix

ROOT = Path(__file__).parents[1]
VARIANT = ROOT / "dexgrasp" / "hand" / "data" / "dexlink_opposed_thumb.yaml"
# the opposed-thumb #29 Stick as `plan thumb --retarget-from` ported it (before the seat):
# its thumb pad 37 mm from where the built-in thumb had it, off the stick
STICK = ROOT / "tests" / "data" / "stick_retargeted_2026-12-18" / "29_stick.yaml"


@pytest.fixture(scope="module")
def variant():
    from dexgrasp.experiments.kinds.common import kinematics_from_config
    return kinematics_from_config({"hand": {"spec": str(VARIANT)}})


def test_hand_pose_mapping_round_trips_a_transform():
    """settled_hand_pose's conversion (hand_pose_mapping): position [mm] and URDF rpy [deg] of
    a pose give back the same pose through the loader's hand_pose_matrix (seeded poses, pitch
    kept off +-90)."""
    rng = np.random.default_rng(3)
    for _ in range(50):
        p = rng.uniform(-0.2, 0.2, 3)
        rpy = rng.uniform([-np.pi, -1.4, -np.pi], [np.pi, 1.4, np.pi])
        T = transform(p, rpy)
        T2 = hand_pose_matrix(hand_pose_mapping(T))
        assert np.allclose(T2[:3, 3], T[:3, 3], atol=1e-5)      # file keeps 0.01 mm
        assert _rot_deg(T[:3, :3], T2[:3, :3]) < 0.02           # and 0.01 deg


def test_seat_puts_the_thumb_pad_on_the_stick_and_keeps_the_fingers(variant):
    """From a thumb 37 mm off the stick: the seated pad ends within 0.5 mm of the 1 mm
    standoff, facing the stick (< 45 deg), no thumb link in the stick or the hand; fingers,
    palm pose and object unchanged; the pregrasp opens and the squeeze closes the thumb."""
    data = yaml.safe_load(STICK.read_text())
    new, fit = seat_thumb(data, variant, n_starts=8)
    assert abs(fit.distance_mm - 1.0) < 0.5, fit
    assert fit.normal_deg < 45.0 and fit.penetration_mm <= 0.5, fit
    assert new["hand_pose"] == data["hand_pose"] and new["object"] == data["object"]
    e0, e1 = effective_actuators(data["keyframes"]), effective_actuators(new["keyframes"])
    for a, b in zip(e0, e1, strict=True):
        assert {k: v for k, v in a.items() if k not in THUMB_ACTS} == \
               {k: v for k, v in b.items() if k not in THUMB_ACTS}
    kfs = new["keyframes"]
    gi, si = last_stage(kfs, "grasp"), last_stage(kfs, "squeeze")
    for a in THUMB_ACTS[1:]:
        assert e1[0][a] <= e1[gi][a] <= e1[si][a]
    assert e1[gi]["thumb_cmc"] == pytest.approx(fit.actuators_deg["thumb_cmc"])


def test_cli_thumb_wants_exactly_one_mode():
    for extra in ([], ["--seat", "--retarget-from", str(VARIANT)]):
        r = CliRunner().invoke(cli, ["plan", "thumb", str(STICK), *extra])
        assert r.exit_code == 2 and "exactly one of" in r.output


def test_settle_has_nowhere_to_restage_an_open_hand(tmp_path):
    """Negative control: an open hand holds nothing at the settle, so there is no settled
    grasp to stage at; the posture is kept (round 0) and the file is not rewritten."""
    from dexgrasp.cli import main
    data = yaml.safe_load((ROOT / "grasp_library" / "feix" / "01_large_diameter.yaml")
                          .read_text())
    for kf in data["keyframes"]:
        kf["actuators_deg"] = {k: 0 for k in kf["actuators_deg"]}
    f = tmp_path / "01_large_diameter.yaml"
    f.write_text(yaml.safe_dump(data, sort_keys=False))
    before = f.read_text()
    r = CliRunner().invoke(cli, ["plan", "settle", str(f), "--rounds", "2", "--json",
                                 "--write"])
    assert r.exit_code == 0, r.output
    import json
    (row,) = json.loads(r.output)
    assert row["best_round"] == 0 and len(row["rounds"]) == 1
    assert row["rounds"][0]["passed"] is False
    assert f.read_text() == before
    assert main(["plan", "settle", str(tmp_path / "missing.yaml")]) == 2


def test_settle_restages_a_pinch_the_sphere_moved_in_and_keeps_the_steadier_pass(variant):
    """The opposed-thumb #33 as `plan pad` planned it on the 20 mm sphere (before `plan
    settle`, tests/data): it passes, but the sphere moves 7.4 mm in the hand when the fixture
    lets go. Staged where it settled (one round), it passes again with the sphere moving less
    than half as far, so that round is kept; its hand pose is round 0's settled pose."""
    from dexgrasp.grasping.settle import settle_posture
    f = ROOT / "tests" / "data" / "inferior_pincer_planned_2026-12-18" / "33_inferior_pincer.yaml"
    data = yaml.safe_load(f.read_text())
    res = settle_posture(data, kin=variant, rounds=1)
    r0, r1 = res.rounds
    assert r0.passed and r1.passed, (r0.reasons, r1.reasons)
    assert r1.release_shift_mm < 0.5 * r0.release_shift_mm, (r0, r1)
    assert res.best == 1 and res.data["hand_pose"] == r1.hand_pose
    assert res.data["keyframes"][1:] == data["keyframes"][1:]     # grasp and squeeze kept
    assert res.moved_mm > 1.0
