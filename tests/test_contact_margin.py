"""Bullet's margin on the hand's links, and the contact meshes that compensate it.

PyBullet's URDF loader pads every multibody link's convex hull by 1 mm (Bullet's URDF default
margin), so with the true meshes two phalanges touch in PyBullet 2 mm before python-fcl says
they do. :func:`dexgrasp.hand.geometry.link_contact_meshes` shrinks each hull sphere by the
margin, so that mesh plus margin is the true body; ``WorldConfig.link_margin_inset_m`` loads
the hand that way (the ``exact`` protocol)."""

from __future__ import annotations

import numpy as np
import pybullet as p
import pytest
import trimesh
from click.testing import CliRunner

from dexgrasp.cli import cli
from dexgrasp.collision.self_collision import HandCollision
from dexgrasp.grasping.adapt import support
from dexgrasp.grasping.protocol import get_protocol
from dexgrasp.hand.geometry import PHALANX_EDGE_RADIUS, link_collision_meshes, link_contact_meshes
from dexgrasp.kinematics import HandKinematics
from dexgrasp.sim.rollout import Rollout
from dexgrasp.sim.world import WorldConfig

MARGIN_M = 1e-3   # Bullet's URDF default collision margin (gUrdfDefaultCollisionMargin)


@pytest.fixture(scope="module")
def kin():
    return HandKinematics.default()


def _support(mesh, u):
    return np.array([support(mesh, d) for d in u])


def test_contact_mesh_plus_the_margin_is_the_true_body(kin):
    """Support functions add under a Minkowski sum: h_true(u) = h_inset(u) + margin in every
    direction u, to the icosphere's tessellation (subdivision 3: 0.3 % of a 4 mm radius)."""
    true = link_collision_meshes(kin.spec)
    inset = link_contact_meshes(kin.spec, MARGIN_M)
    u = np.random.default_rng(0).normal(size=(2000, 3))
    u /= np.linalg.norm(u, axis=1, keepdims=True)
    for link in true:
        gap = _support(true[link], u) - _support(inset[link], u)
        want = 0.0 if link == "palm" else MARGIN_M   # the palm's margin is the world's
        assert np.abs(gap - want).max() < 3e-5, link
    assert link_contact_meshes(kin.spec, 0.0) is not None
    with pytest.raises(ValueError, match="outside"):
        link_contact_meshes(kin.spec, PHALANX_EDGE_RADIUS)


def _pair_gaps(kin, inset_m, n=12):
    """python-fcl distance less PyBullet's closest distance [m] for non-adjacent phalanx
    pairs within 6 mm, over ``n`` seeded random configurations."""
    hc = HandCollision(kin.spec)
    rng = np.random.default_rng(1)
    lo, hi = kin.actuator_limits.lo, kin.actuator_limits.hi
    out = []
    with Rollout(kin, world_config=WorldConfig(link_margin_inset_m=inset_m)) as r:
        idx = r.hand.link_index
        for _ in range(n):
            a = lo + rng.random(16) * (hi - lo)
            r.set_pose(a)
            P = kin.forward(kin.actuators_to_joints(a))
            for d in hc.pair_distances({k: P[k] for k in hc.links}, cutoff=6e-3):
                if "palm" in (d.link_a, d.link_b) or d.distance <= 0:
                    continue
                pc = p.getClosestPoints(r.hand.body_id, r.hand.body_id, 0.02, idx[d.link_a],
                                        idx[d.link_b], physicsClientId=r.cid)
                if pc:
                    out.append(d.distance - min(c[8] for c in pc))
    return np.array(out)


def test_pybullet_sees_the_python_fcl_gap_between_phalanges_with_the_inset(kin):
    gaps = _pair_gaps(kin, MARGIN_M)
    assert len(gaps) > 50
    assert np.abs(gaps).max() < 0.3e-3 and abs(gaps.mean()) < 0.05e-3


def test_without_the_inset_phalanges_touch_two_millimetres_early(kin):
    """The negative control: the true meshes in PyBullet, each padded by 1 mm."""
    gaps = _pair_gaps(kin, 0.0)
    assert len(gaps) > 50
    assert 1.7e-3 < gaps.min() and gaps.max() < 2.3e-3


def test_exact_protocol_loads_the_inset_hand_and_the_default_does_not():
    assert dict(get_protocol("exact").world_overrides) == {"link_margin_inset_m": MARGIN_M}
    assert WorldConfig().link_margin_inset_m == 0.0
    assert not get_protocol("dexgrasp").world_overrides


def test_cli_export_writes_inset_collision_meshes_on_request(tmp_path):
    for margin, sub in ((0.0, "true"), (1.0, "inset")):
        res = CliRunner().invoke(cli, ["hand", "export", "-o", str(tmp_path / sub),
                                        "--contact-margin-mm", str(margin)])
        assert res.exit_code == 0, res.output
    vis = trimesh.load(tmp_path / "true/meshes/index_middle.stl")
    col = trimesh.load(tmp_path / "true/meshes/index_middle_collision.stl")
    ins = trimesh.load(tmp_path / "inset/meshes/index_middle_collision.stl")
    assert np.allclose(vis.bounds, col.bounds)
    assert np.allclose(vis.bounds[0] + MARGIN_M, ins.bounds[0], atol=1e-5)
    assert np.allclose(vis.bounds[1] - [MARGIN_M, MARGIN_M, MARGIN_M], ins.bounds[1],
                       atol=1e-5)
    res = CliRunner().invoke(cli, ["hand", "export", "-o", str(tmp_path / "x"),
                                    "--contact-margin-mm", "-1"])
    assert res.exit_code == 2 and "Traceback" not in res.output


def test_an_inset_the_rounding_cannot_take_is_an_input_error():
    from dexgrasp.errors import InputError
    assert WorldConfig().with_overrides({"link_margin_inset_m": 1e-3}).link_margin_inset_m \
        == MARGIN_M
    with pytest.raises(InputError, match="link_margin_inset_m"):
        WorldConfig().with_overrides({"link_margin_inset_m": PHALANX_EDGE_RADIUS})
