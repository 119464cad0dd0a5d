"""Wrap-grasp synthesis (dexgrasp.grasping.wrap, `dexgrasp plan wrap`): the auto-grasp's
contacts measured independently, its stopping rule, a negative control, and the CLI."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
import yaml
from click.testing import CliRunner

from dexgrasp.cli import cli
from dexgrasp.grasping.plan import effective_actuators, last_stage
from dexgrasp.grasping.wrap import DIGIT_CHAINS, PEN_TOL_MM, synthesize_wrap_grasp
from dexgrasp.hand.names import ACTUATOR_NAMES
from dexgrasp.kinematics import HandKinematics
from dexgrasp.library.posture import actuator_limits_deg, hand_pose_matrix, load_posture

SPHERE = Path(__file__).parents[1] / "grasp_library" / "feix" / "11_power_sphere.yaml"


@pytest.fixture(scope="module")
def kin():
    return HandKinematics.default()


@pytest.fixture(scope="module")
def planned(kin):
    data = yaml.safe_load(SPHERE.read_text())
    own = effective_actuators(data["keyframes"])[1]["thumb_abd"]
    return data, *synthesize_wrap_grasp(data, kin, offsets_mm=(0.0,), thumb_abd_deg=(own,))


def _mesh(name):
    import trimesh

    from dexgrasp.grasping.check import object_collision_parts
    return trimesh.util.concatenate(list(object_collision_parts(name)))


def test_the_contacts_it_reports_touch_the_object_when_measured_independently(kin, planned):
    """Power sphere on the built-in hand, one placement: every reported contact link is
    within the touch distance (0.5 mm) of the object by HandCollision.clearance (a different
    code path from the planner's), no link of the hand is deeper than the step tolerance, the
    palm sits on the object at its margin, and the file the planner writes validates."""
    from dexgrasp.grasping.check import _hand_collision
    data, new, fit = planned
    assert fit.groups == 2 and fit.groups_met >= 1, fit
    assert "palm" in fit.contact_links and len(fit.contact_links) >= 4
    hc = _hand_collision(kin.spec)
    mesh = _mesh(new["object"])
    T_op = hand_pose_matrix(new["hand_pose"])
    kfs = new["keyframes"]
    eff = effective_actuators(kfs)
    gi, si = last_stage(kfs, "grasp"), last_stage(kfs, "squeeze")
    P = kin.forward_actuators(np.radians([eff[gi][n] for n in ACTUATOR_NAMES]))
    gaps = {ln: hc.clearance(ln, T_op @ P[ln], mesh) * 1e3 for ln in hc.links}
    for ln in fit.contact_links:
        # the palm is placed at its 0.5 mm approach margin and counted as touching there
        assert gaps[ln] <= (1.05 if ln == "palm" else 0.5) + 0.05, (ln, gaps[ln])
    assert min(gaps.values()) >= -(PEN_TOL_MM + 0.05), gaps
    lim = actuator_limits_deg()
    for d in ("thumb", "index", "middle", "ring", "little"):
        for act, _ in DIGIT_CHAINS[d]:
            assert eff[0][act] <= eff[gi][act] <= eff[si][act] <= lim[act][1] + 1e-9, act


def test_written_posture_validates(tmp_path, planned):
    from dexgrasp.grasping.plan import dump_posture_text
    _, new, _ = planned
    f = tmp_path / SPHERE.name
    f.write_text(dump_posture_text(new, ["# planned"]))
    post = load_posture(f)
    assert post.object == "prim_sphere_70"


def test_auto_grasp_out_of_reach_closes_every_digit_to_its_limit_or_the_hand(kin):
    """Negative control: with the object 1 m away nothing touches it, and every flexion
    actuator closes until its limit or until its digit would run into the hand."""
    from dexgrasp.grasping.check import _hand_collision
    from dexgrasp.grasping.wrap import _auto_grasp, _Object
    hc = _hand_collision(kin.spec)
    obj = _Object("prim_sphere_70", hc)
    T = np.eye(4)
    T[:3, 3] = [1.0, 0.0, 0.0]
    lim = actuator_limits_deg()
    start = {n: 0.0 for n in ACTUATOR_NAMES}
    digits = tuple(DIGIT_CHAINS)
    pairs = [p for p in hc.pairs if any(ln.split("_")[0] in digits for ln in p)]

    def self_pairs(P):
        return hc.check({n: P[n] for n in hc.links}, pairs=pairs, min_depth=PEN_TOL_MM * 1e-3)

    a, P, dist = _auto_grasp(kin, obj, T, start, digits, lim, 0.5e-3, 4.0, self_pairs)
    assert min(dist.values()) > 0.5
    for d in digits:
        acts = [act for act, _ in DIGIT_CHAINS[d]]
        at_limit = all(a[act] >= lim[act][1] - 1e-6 for act in acts)
        nxt = dict(a)
        for act in acts:
            nxt[act] = min(lim[act][1], a[act] + 4.0)
        P2 = kin.forward_actuators(np.radians([nxt[k] for k in ACTUATOR_NAMES]))
        blocked = any(d in (c.link_a.split("_")[0], c.link_b.split("_")[0])
                      for c in self_pairs(P2))
        assert at_limit or blocked, (d, {k: a[k] for k in acts})


def test_a_link_on_the_object_stops_its_actuator_and_the_proximal_ones(kin, planned):
    """GraspIt!'s rule: in the planned grasp, a digit whose middle or distal phalanx touches
    has stopped its MCP too (below its limit), so the digit did not push through."""
    _, new, fit = planned
    eff = effective_actuators(new["keyframes"])[last_stage(new["keyframes"], "grasp")]
    lim = actuator_limits_deg()
    for d in ("index", "middle", "ring", "little"):
        if f"{d}_distal" in fit.contact_links or f"{d}_middle" in fit.contact_links:
            assert eff[f"{d}_mcp"] < lim[f"{d}_mcp"][1] - 1e-6 or \
                eff[f"{d}_pip"] < lim[f"{d}_pip"][1] - 1e-6, d


def test_cli_wrap_json_write_and_bad_offsets(tmp_path):
    f = tmp_path / SPHERE.name
    f.write_text(SPHERE.read_text())
    r = CliRunner().invoke(cli, ["plan", "wrap", str(f), "--offsets-mm", "0", "--json",
                                 "--write"])
    assert r.exit_code == 0, r.output
    (row,) = json.loads(r.output)
    assert row["file"] == str(f) and row["groups"] == 2 and row["groups_met"] >= 1
    assert row["placements"] == 6                       # one placement, six thumb abductions
    assert "plan wrap" in yaml.safe_load(f.read_text())["notes"]
    load_posture(f)
    from dexgrasp.cli import main
    assert main(["plan", "wrap", str(f), "--offsets-mm", "a,b"]) == 2


def test_turning_the_palm_about_its_normal_keeps_the_object_where_the_palm_faces_it():
    """_turned: a turn about the palm normal through c leaves c's distance from the palm
    plane and from the palm origin as they were, keeps the normal, and two turns add."""
    from dexgrasp.grasping.wrap import _turned
    rng = np.random.default_rng(0)
    T = hand_pose_matrix({"position_mm": [-50.0, 10.0, -70.0], "rpy_deg": [10.0, -20.0, 30.0]})
    c = rng.normal(size=3) * 0.01
    T1 = _turned(T, c, 25.0)
    for Tx in (T, T1):
        assert np.allclose(Tx[:3, :3].T @ Tx[:3, :3], np.eye(3), atol=1e-12)
    local = lambda Tx: np.linalg.solve(Tx, np.append(c, 1.0))[:3]   # noqa: E731
    assert local(T1)[0] == pytest.approx(local(T)[0], abs=1e-12)
    assert np.linalg.norm(local(T1)) == pytest.approx(np.linalg.norm(local(T)), abs=1e-12)
    assert np.allclose(T1[:3, 0], T[:3, 0], atol=1e-12)
    assert np.allclose(_turned(T1, c, 15.0), _turned(T, c, 40.0), atol=1e-12)
    assert np.allclose(_turned(T, c, 0.0), T)
