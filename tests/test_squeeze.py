"""dexgrasp.grasping.squeeze: the squeeze re-solved along the contact normals (kinematic),
and with ``grip_n`` the pushes balanced and held by torque limits derived by virtual work
through the contact points' Jacobians (``plan squeeze --grip-n``)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import yaml
from hypothesis import given, settings
from hypothesis import strategies as st

from dexgrasp.cli import main
from dexgrasp.grasping.plan import effective_actuators, last_stage
from dexgrasp.grasping.squeeze import (
    _bounded_step,
    balance_forces,
    digit_capacity_n,
    normal_squeeze,
)
from dexgrasp.hand.names import ACTUATOR_NAMES
from dexgrasp.hand.spec import HandSpec
from dexgrasp.kinematics.hand import HandKinematics
from dexgrasp.library.jsonschema import actuator_stall_torque_nm

ROOT = Path(__file__).resolve().parents[1]
SPEC = ROOT / "dexgrasp" / "hand" / "data" / "dexlink_opposed_thumb.yaml"
# the opposed-thumb #6 Prismatic 4 Finger: a thumb and four fingertips on a 15 mm cylinder,
# every pad 1.0-1.1 mm off it at the grasp keyframe (so 5 mm takes in all five digits)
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
    assert "plan squeeze --depth-mm 3 --max-gap-mm 5" in " ".join(f.read_text().split())
    assert f.read_text().splitlines()[0] == PRISM.read_text().splitlines()[0]  # schema comment
    f.write_text(yaml.safe_dump(_away(yaml.safe_load(f.read_text())), sort_keys=False))
    rc = main(["plan", "squeeze", "--spec", str(SPEC), str(f)])
    out, err = capsys.readouterr()
    assert rc == 2
    assert "no contact digit within" in err and len(err.strip().splitlines()) == 1
    assert "Traceback" not in err


# ---- balanced squeeze (--grip-n) ------------------------------------------------------

def _unit(v):
    v = np.asarray(v, float)
    return v / np.linalg.norm(v)


@settings(max_examples=60, deadline=None)
@given(st.lists(st.tuples(st.floats(-1, 1), st.floats(-1, 1), st.floats(-1, 1)),
                min_size=1, max_size=4),
       st.floats(0.5, 50.0), st.floats(0.005, 0.05))
def test_antipodal_pairs_balance_exactly(dirs, grip, radius):
    """Contacts in antipodal pairs on a sphere (each pushing inwards, through its centre) can
    cancel: the balance leaves no net force or torque, the forces sum to the grip, and each
    is at least its minimum share."""
    pts, nrm = [], []
    for d in dirs:
        u = np.asarray(d, float)
        if np.linalg.norm(u) < 1e-3:
            u = np.array([1.0, 0.0, 0.0])
        u = _unit(u)
        pts += [radius * u, -radius * u]
        nrm += [-u, u]
    bal = balance_forces(pts, nrm, grip, min_share=0.5)
    assert sum(bal.forces_n) == pytest.approx(grip, rel=1e-3)
    assert bal.net_force_n < 1e-3 * grip
    assert bal.net_torque_nm < 1e-3 * grip * radius
    assert min(bal.forces_n) >= 0.5 * grip / len(pts) - 1e-9


def test_two_unequal_levers_get_equal_forces_and_a_lone_push_is_reported():
    """Two opposed pads: equal forces whatever the hand would have pushed. Three pads on one
    side and nothing opposite cannot cancel: the balance says so (net force = the grip)
    instead of hiding it; a palm opposite them (passive) takes the push and it cancels."""
    bal = balance_forces([[0, 0, 0.01], [0, 0, -0.01]], [[0, 0, -1], [0, 0, 1]], 8.0)
    assert bal.forces_n == pytest.approx((4.0, 4.0), abs=1e-6)
    same = [[0.01 * k, 0, 0] for k in range(3)]
    lone = balance_forces(same, [[0, 0, 1]] * 3, 6.0)
    assert lone.net_force_n == pytest.approx(6.0, rel=1e-3)
    palm = balance_forces(same, [[0, 0, 1]] * 3, 6.0,
                          passive=[([0.01, 0, 0.02], [0, 0, -1])])
    assert palm.net_force_n < 1e-3 and palm.passive_n[0] == pytest.approx(6.0, rel=1e-3)
    with pytest.raises(ValueError, match="grip_n > 0"):
        balance_forces(same, [[0, 0, 1]] * 3, 0.0)


def _contact_point_palm(kin, A_deg, link, p_link_mm):
    A = np.radians([A_deg[n] for n in ACTUATOR_NAMES])   # a central step may pass a limit
    T = kin.forward(kin.actuators_to_joints(A, check=False))[link]
    return T[:3, :3] @ (np.asarray(p_link_mm) * 1e-3) + T[:3, 3]


def _lever_fd(kin, g_deg, name, row, n, h_deg=0.05):
    """``dp/da . n`` [m/rad] of ``row``'s contact point for actuator ``name`` at the angles
    ``g_deg``: a central difference of the full forward kinematics (step ``h_deg``)."""
    up, dn = dict(g_deg), dict(g_deg)
    up[name] += h_deg
    dn[name] -= h_deg
    return float((_contact_point_palm(kin, up, row.link, row.point_link_mm)
                  - _contact_point_palm(kin, dn, row.link, row.point_link_mm)) @ n) \
        / np.radians(2 * h_deg)


def test_limits_are_the_virtual_work_of_each_share(kin):
    """Each DC actuator's limit is |f (dp/da . n)| (within its floor and its stall), checked
    against a central difference of the full forward kinematics (not the solver's forward
    difference), and no limit passes the channel's stall torque; servos get none."""
    data = yaml.safe_load(PRISM.read_text())
    new, rows = normal_squeeze(data, kin, depth_mm=2.0, max_gap_mm=5.0, grip_n=10.0,
                               floor_nm=0.02)
    kf = new["keyframes"][last_stage(new["keyframes"], "squeeze")]
    limits = kf["torque_limits_nm"]
    stall = actuator_stall_torque_nm()
    assert sum(r.force_n for r in rows) == pytest.approx(10.0, abs=0.01)
    assert not any(n.endswith("_abd") for n in limits)
    g = effective_actuators(data["keyframes"])[last_stage(data["keyframes"], "grasp")]
    checked = 0
    for r in rows:
        n = np.asarray(r.normal_palm)
        for name, lim in r.limits_nm.items():
            assert limits[name] == lim and 0.02 <= lim <= stall[name]
            lever = _lever_fd(kin, g, name, r, n)
            want = abs(r.force_n * lever)
            if 0.03 < want < 0.95 * stall[name]:      # away from the floor and the cap
                assert lim == pytest.approx(want, rel=0.02, abs=0.002), (name, lever)
                checked += 1
    assert checked >= 3


def test_without_a_grip_the_file_keeps_its_limits(kin):
    data = yaml.safe_load(PRISM.read_text())
    si = last_stage(data["keyframes"], "squeeze")
    data["keyframes"][si]["torque_limits_nm"] = {"index_mcp": 0.1}
    new, rows = normal_squeeze(data, kin, depth_mm=2.0, max_gap_mm=5.0)
    assert new["keyframes"][si]["torque_limits_nm"] == {"index_mcp": 0.1}
    assert all(r.force_n is None for r in rows)
    new, _ = normal_squeeze(data, kin, depth_mm=2.0, max_gap_mm=5.0, grip_n=5.0)
    assert set(new["keyframes"][si]["torque_limits_nm"]) > {"index_mcp", "thumb_cmc"}


def test_contacts_found_at_measured_angles_move_the_grasp_targets_there(kin):
    """``at_deg`` (what a rollout measured at its squeeze): the taking-part digits' grasp
    targets become those angles and the squeeze steps start from them; the digits that take
    no part keep their targets."""
    data = yaml.safe_load(PRISM.read_text())
    gi = last_stage(data["keyframes"], "grasp")
    g = effective_actuators(data["keyframes"])[gi]
    at = {n: v - (3.0 if n.endswith(("_mcp", "_pip")) else 0.0) for n, v in g.items()}
    new, rows = normal_squeeze(data, kin, depth_mm=1.0, max_gap_mm=8.0, at_deg=at)
    moved = {k for r in rows for k in r.steps_deg}
    gk = new["keyframes"][gi]["actuators_deg"]
    sq = new["keyframes"][last_stage(new["keyframes"], "squeeze")]["actuators_deg"]
    for r in rows:
        for name, step in r.steps_deg.items():
            assert gk[name] == pytest.approx(at[name], abs=0.01)
            assert sq[name] == pytest.approx(at[name] + step, abs=0.011)
    for name in set(data["keyframes"][gi]["actuators_deg"]) - moved:
        assert gk[name] == data["keyframes"][gi]["actuators_deg"][name]


def test_cli_grip_writes_valid_limits_from_a_rollout(tmp_path, capsys):
    """End to end: `plan squeeze --grip-n --from-rollout --write` runs the posture, finds the
    contacts where the digits stalled, writes limits the validator accepts and says so in
    the notes; a bad grip is a usage error (exit 2)."""
    f = tmp_path / PRISM.name
    f.write_text(PRISM.read_text())
    rc = main(["plan", "squeeze", "--spec", str(SPEC), "--depth-mm", "4", "--grip-n", "20",
               "--from-rollout", "--write", str(f)])
    out, err = capsys.readouterr()
    assert rc == 0, err
    assert "(written)" in out and " N" in out
    data = yaml.safe_load(f.read_text())
    kf = data["keyframes"][last_stage(data["keyframes"], "squeeze")]
    assert kf["torque_limits_nm"]
    assert "--grip-n 20" in " ".join(data["notes"].split())
    assert main(["library", "validate", str(f)]) == 0
    capsys.readouterr()
    assert main(["plan", "squeeze", "--grip-n", "-1", str(f)]) == 2
    _, err = capsys.readouterr()
    assert "--grip-n" in err and "Traceback" not in err


def test_the_tuners_balanced_candidate(kin):
    """`plan tune`'s balanced-squeeze candidate is `plan squeeze --grip-n --min-share 1` from
    the measured angles: equal shares, limits on the squeeze keyframe, grasp targets at the
    angles; a palm shift that takes every digit out of reach keeps the squeeze instead of
    failing the search."""
    from dexgrasp.grasping.plan import Candidate, apply_candidate
    data = yaml.safe_load(PRISM.read_text())
    gi = last_stage(data["keyframes"], "grasp")
    g = effective_actuators(data["keyframes"])[gi]
    at = tuple((n, float(v)) for n, v in g.items())
    out = apply_candidate(data, Candidate(grip_n=10.0, grip_at=at), kin)
    sq = out["keyframes"][last_stage(out["keyframes"], "squeeze")]
    assert sq["torque_limits_nm"]
    assert "balanced at 10 N" in Candidate(grip_n=10.0, grip_at=at).label()
    far = apply_candidate(data, Candidate(offset_mm=(-100.0, 0.0, 0.0), grip_n=10.0,
                                          grip_at=at), kin)
    si = last_stage(data["keyframes"], "squeeze")
    assert far["keyframes"][last_stage(far["keyframes"], "squeeze")] == data["keyframes"][si]


def test_a_digits_capacity_is_its_weakest_actuators_stall_over_its_lever():
    """By virtual work a normal force f loads each actuator with f |J_a . n|: the digit can
    push at most min(stall_a / |J_a . n|). An actuator that does not move the point along
    the normal (lever under 0.1 mm/rad) does not bound it; with none that does, nothing does.
    Derivation of the golden value: 0.2 N m / 0.02 m = 10 N, 0.05 N m / 0.01 m = 5 N."""
    stall = {"a": 0.2, "b": 0.05, "c": 1e-6}
    assert digit_capacity_n([0.02, -0.01, 1e-5], ["a", "b", "c"], stall) == pytest.approx(5.0)
    assert digit_capacity_n([0.0, 0.0, 0.0], ["a", "b", "c"], stall) == float("inf")


@settings(max_examples=60, deadline=None)
@given(st.lists(st.floats(0.5, 20.0), min_size=2, max_size=5), st.floats(0.0, 1.0),
       st.floats(0.05, 1.5))
def test_balanced_forces_stay_within_the_capacities(caps, share, frac):
    """Forces never exceed what each contact can push, sum to the grip whenever the
    capacities reach it together, and a grip beyond their sum is refused, naming them."""
    k = len(caps)
    ang = np.linspace(0.0, 2 * np.pi, k, endpoint=False)
    pts = [[0.01 * np.cos(a), 0.01 * np.sin(a), 0.0] for a in ang]
    nrm = [[-np.cos(a), -np.sin(a), 0.0] for a in ang]
    grip = frac * sum(caps)
    if frac > 1.0 + 1e-9:
        with pytest.raises(ValueError, match="more than the contacts can push"):
            balance_forces(pts, nrm, grip, min_share=share, max_n=caps)
        return
    bal = balance_forces(pts, nrm, grip, min_share=share, max_n=caps)
    assert all(f <= c + 1e-6 for f, c in zip(bal.forces_n, caps, strict=True))
    assert sum(bal.forces_n) == pytest.approx(grip, rel=2e-3)


def test_each_digits_capacity_matches_its_levers_by_central_difference(kin):
    """``capacity_n`` of every digit of the #6 squeeze equals min(stall_a / |dp/da . n|) over
    its actuators (the servos' stall included), the levers taken by a central difference of
    the full forward kinematics; no balanced force is above it; and a grip beyond what the
    five digits push together is an error (exit 2 from the CLI), not a plan."""
    from dexgrasp.actuation.motor_layer import MotorLayer
    from dexgrasp.grasping.thumb import _FLEXION, THUMB_ACTS
    stall = dict(zip(ACTUATOR_NAMES, MotorLayer(kin.spec).stall_torque(), strict=True))
    data = yaml.safe_load(PRISM.read_text())
    _, rows = normal_squeeze(data, kin, max_gap_mm=5.0, grip_n=8.0)
    g = effective_actuators(data["keyframes"])[last_stage(data["keyframes"], "grasp")]
    for r in rows:
        assert r.force_n <= r.capacity_n + 1e-3
        n = np.asarray(r.normal_palm)
        caps = []
        for name in (THUMB_ACTS if r.digit == "thumb" else _FLEXION[r.digit]):
            lever = _lever_fd(kin, g, name, r, n)
            if abs(lever) > 2e-4:
                caps.append(stall[name] / abs(lever))
        assert r.capacity_n == pytest.approx(min(caps), rel=0.03), r.digit
    total = sum(r.capacity_n for r in rows)
    with pytest.raises(ValueError, match="more than the contacts can push"):
        normal_squeeze(data, kin, max_gap_mm=5.0, grip_n=total + 1.0)
    assert main(["plan", "squeeze", "--spec", str(SPEC), "--max-gap-mm", "5", "--grip-n",
                 f"{total + 1.0:.1f}", str(PRISM)]) == 2
