"""URDF writer and the PyBullet adapter: names, clean loading, pose agreement, rendering."""

from __future__ import annotations

import subprocess
import sys
import xml.etree.ElementTree as ET

import numpy as np
import pytest

from dexgrasp.errors import OutOfRangeError
from dexgrasp.hand.names import JOINT_NAMES, LINK_NAMES, TIP_NAMES
from dexgrasp.hand.spec import HandSpec
from dexgrasp.hand.urdf import matrix_to_rpy, write_urdf
from dexgrasp.kinematics.chain import rpy_to_matrix
from dexgrasp.kinematics.hand import HandKinematics

#: largest allowed difference between PyBullet's and HandKinematics' link frames [m]
POSE_TOL_M = 1e-5
#: the same on the rotation-matrix entries [-] (1e-5 rad)
ROT_TOL = 1e-5


@pytest.fixture(scope="module")
def spec():
    return HandSpec.default()


@pytest.fixture(scope="module")
def kin(spec):
    return HandKinematics(spec)


@pytest.fixture(scope="module")
def urdf(spec, tmp_path_factory):
    return write_urdf(spec, tmp_path_factory.mktemp("urdf"))


@pytest.fixture()
def client():
    import pybullet as p

    cid = p.connect(p.DIRECT)
    yield cid
    p.disconnect(cid)


def test_rpy_round_trip():
    rng = np.random.default_rng(3)
    for rpy in list(rng.uniform(-3, 3, (50, 3))) + [(0.3, np.pi / 2, 0.2), (0, -np.pi / 2, 1)]:
        R = rpy_to_matrix(rpy)
        np.testing.assert_allclose(rpy_to_matrix(matrix_to_rpy(R)), R, atol=1e-12)


def test_every_link_and_joint_is_named_as_in_names(urdf, kin):
    root = ET.parse(urdf).getroot()
    links = [e.get("name") for e in root.findall("link")]
    assert sorted(links) == sorted(LINK_NAMES + TIP_NAMES)
    joints = {e.get("name"): e for e in root.findall("joint")}
    revolute = [n for n, e in joints.items() if e.get("type") == "revolute"]
    assert sorted(revolute) == sorted(JOINT_NAMES)
    fixed = sorted(e.find("child").get("link") for e in joints.values()
                   if e.get("type") == "fixed")
    assert fixed == sorted(TIP_NAMES)
    for i, name in enumerate(JOINT_NAMES):
        lim = joints[name].find("limit")
        assert float(lim.get("lower")) == pytest.approx(kin.joint_limits.lo[i], abs=1e-11)
        assert float(lim.get("upper")) == pytest.approx(kin.joint_limits.hi[i], abs=1e-11)
        assert float(lim.get("effort")) > 0 and float(lim.get("velocity")) > 0


def test_urdf_folder_is_self_contained(urdf):
    root = ET.parse(urdf).getroot()
    files = [m.get("filename") for m in root.iter("mesh")]
    assert files and all(not f.startswith("/") for f in files)
    for f in files:
        assert (urdf.parent / f).is_file() and (urdf.parent / f).stat().st_size > 0


_LOAD = """
import sys, pybullet as p
from dexgrasp.sim.pybullet_hand import load_hand, set_joint_angles, link_poses
cid = p.connect(p.DIRECT)
hand = load_hand(cid, sys.argv[1])
set_joint_angles(hand, [0.1] * 20)
p.stepSimulation(physicsClientId=cid)
link_poses(hand)
p.disconnect(cid)
print("LOADED")
"""


def test_urdf_loads_in_pybullet_without_warnings(urdf):
    res = subprocess.run([sys.executable, "-c", _LOAD, str(urdf)], capture_output=True,
                         text=True, timeout=60)
    assert res.returncode == 0, res.stderr
    lines = [ln for ln in (res.stdout + res.stderr).splitlines()
             if ln.strip() and not ln.startswith("pybullet build time")]
    assert lines == ["LOADED"], "\n".join(lines)


def _compare(pb, ref, base=None):
    base = np.eye(4) if base is None else base
    worst_p = worst_r = 0.0
    for name in LINK_NAMES + TIP_NAMES:
        T = base @ ref[name]
        worst_p = max(worst_p, float(np.abs(pb[name][:3, 3] - T[:3, 3]).max()))
        worst_r = max(worst_r, float(np.abs(pb[name][:3, :3] - T[:3, :3]).max()))
    return worst_p, worst_r


def test_pybullet_link_frames_agree_with_forward_kinematics(urdf, kin, client):
    from dexgrasp.sim.pybullet_hand import link_poses, load_hand, set_joint_angles

    hand = load_hand(client, urdf)
    assert set(hand.link_index) == set(LINK_NAMES + TIP_NAMES)
    assert hand.link_index["palm"] == -1
    configs = np.vstack([kin.open_pose(), kin.actuator_limits.hi, kin.sample_actuators(8, 11)])
    for a in configs:
        q = kin.actuators_to_joints(a)
        set_joint_angles(hand, q)
        worst_p, worst_r = _compare(link_poses(hand), kin.forward(q))
        assert worst_p < POSE_TOL_M and worst_r < ROT_TOL


def test_base_pose_moves_every_link_frame(urdf, kin, client):
    from dexgrasp.sim.pybullet_hand import link_poses, load_hand, set_joint_angles

    base = np.eye(4)
    base[:3, :3] = rpy_to_matrix((0.4, -0.3, 1.2))
    base[:3, 3] = (0.1, -0.2, 0.5)
    hand = load_hand(client, urdf, base_pose=base)
    q = kin.actuators_to_joints(kin.sample_actuators(1, 5)[0])
    set_joint_angles(hand, q)
    worst_p, worst_r = _compare(link_poses(hand), kin.forward(q), base)
    assert worst_p < POSE_TOL_M and worst_r < ROT_TOL


def test_set_joint_angles_rejects_a_wrong_shape(urdf, client):
    from dexgrasp.sim.pybullet_hand import load_hand, set_joint_angles

    with pytest.raises(ValueError, match="20"):
        set_joint_angles(load_hand(client, urdf), np.zeros(16))


def test_render_writes_a_picture_of_the_hand(spec, tmp_path):
    import matplotlib.image

    from dexgrasp.sim.render import BACKGROUND_RGB, render_hand

    out = render_hand(spec, {"index_mcp": 60.0, "thumb_cmc": 40.0}, "iso",
                      tmp_path / "hand.png", width=160, height=120)
    assert out.is_file() and out.stat().st_size > 0
    img = matplotlib.image.imread(out)
    assert img.shape[:2] == (120, 160)
    rgb = np.round(img[..., :3] * 255).astype(int)
    hand = np.any(rgb != np.array(BACKGROUND_RGB), axis=-1)
    assert 0.05 < hand.mean() < 0.9
    assert len(np.unique(rgb[hand] // 32, axis=0)) > 5   # several digit colours


def test_render_checks_its_inputs(spec, tmp_path):
    from dexgrasp.sim.render import render_hand

    with pytest.raises(OutOfRangeError, match="index_mcp"):
        render_hand(spec, {"index_mcp": 500.0}, "front", tmp_path / "x.png")
    with pytest.raises(ValueError, match="unknown view"):
        render_hand(spec, {}, "below", tmp_path / "x.png")
    assert not (tmp_path / "x.png").exists()


def test_simulation_urdf_is_written_once_per_content(tmp_path, monkeypatch):
    """The URDF PyBullet loads lives in one content-keyed folder under $DEXGRASP_CACHE that
    every process reuses (no folder left behind per process), and a changed spec gets its own."""
    import copy

    from dexgrasp.kinematics import HandKinematics
    from dexgrasp.sim import rollout
    monkeypatch.setenv("DEXGRASP_CACHE", str(tmp_path))
    monkeypatch.setattr(rollout, "_URDF_CACHE", {})
    spec = HandKinematics.default().spec
    first = rollout._cached_urdf(spec)
    assert first.exists() and first.parent.parent == tmp_path / "urdf"
    rollout._URDF_CACHE.clear()                     # as a new process would
    assert rollout._cached_urdf(spec) == first
    assert [p.name for p in (tmp_path / "urdf").iterdir()] == [first.parent.name]
    other = copy.copy(spec)
    object.__setattr__(other, "path", "elsewhere.yaml")
    assert rollout._cached_urdf(other).parent != first.parent
