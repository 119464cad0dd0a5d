"""The thumb design search (dexgrasp.design.thumb_mount) and the opposed-thumb hand file."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from dexgrasp.analysis.opposition import pinch_opposition
from dexgrasp.design.thumb_mount import BOUNDS, ThumbDesign, design_spec, thumb_mount
from dexgrasp.hand import geometry
from dexgrasp.hand.spec import HandSpec
from dexgrasp.kinematics import HandKinematics
from dexgrasp.kinematics.chain import HandChain

VARIANT = Path(__file__).parents[1] / "dexgrasp" / "hand" / "data" / \
    "dexlink_opposed_thumb.yaml"
#: the shipped design: `dexgrasp design thumb-mount --seed 4`'s best, CMC x moved 28.6 -> 27.0
#: mm (the hand file's mounts.source says why)
SHIPPED = ThumbDesign((27.0, 28.2, 33.5), 6.5, -0.7, 0.5, 127.2, 128.6)


@pytest.fixture(scope="module")
def kin():
    return HandKinematics.default()


@pytest.fixture(scope="module")
def variant():
    return HandKinematics(HandSpec.load(VARIANT))


def _q_lo(kin):
    return float(kin.joint_limits.lo[kin.joint_index("thumb_cmc_abd")])


def _random_designs(n, seed):
    rng = np.random.default_rng(seed)
    lo, hi = np.array(BOUNDS).T
    return [ThumbDesign.from_vector(lo + (hi - lo) * rng.random(8)) for _ in range(n)]


def test_rest_pose_and_fixed_axis_round_trip(kin):
    """At the servo minimum the thumb's base frame is the design's rest frame; the abduction
    axis stays fixed in the palm at every abduction."""
    q_lo = _q_lo(kin)
    j = kin.joint_index("thumb_cmc_abd")
    for d in _random_designs(5, seed=3):
        chain = HandChain(design_spec(kin.spec, d, q_lo))
        b, e = np.radians([d.rest_radial_deg, d.rest_palmar_deg])
        z_rest = np.array([np.sin(e), np.cos(e) * np.sin(b), np.cos(e) * np.cos(b)])
        th, ph = np.radians([d.axis_polar_deg, d.axis_azimuth_deg])
        a = np.array([np.sin(th) * np.cos(ph), np.sin(th) * np.sin(ph), np.cos(th)])
        _, _, a_b = thumb_mount(d, q_lo)
        for qa in (q_lo, 0.0, 0.4):
            q = np.zeros(20)
            q[j] = qa
            T = chain.forward(q)["thumb_metacarpal"]
            np.testing.assert_allclose(T[:3, 3], np.array(d.cmc_mm) * 1e-3, atol=1e-12)
            np.testing.assert_allclose(T[:3, :3] @ a_b, a, atol=1e-9)   # axis fixed in palm
            if qa == q_lo:
                np.testing.assert_allclose(T[:3, 2], z_rest, atol=1e-9)
                assert abs(T[:3, 0] @ z_rest) < 1e-9     # flexion direction across the axis


def test_the_variant_file_holds_the_shipped_design(kin):
    """Golden with its derivation: the hand file's thumb mount and axis are
    ``thumb_mount(SHIPPED)`` (rounded as written: 0.01 mm, 0.001 deg, 1e-5)."""
    xyz, rpy, a_b = thumb_mount(SHIPPED, _q_lo(kin))
    spec = HandSpec.load(VARIANT)
    m = spec.mounts["thumb"]
    np.testing.assert_allclose(np.array(m.xyz) * 1e3, xyz, atol=0.006)
    np.testing.assert_allclose(np.degrees(m.rpy), rpy, atol=0.0006)
    np.testing.assert_allclose(spec.thumb_cmc_abd_axis, a_b / np.linalg.norm(a_b), atol=2e-5)
    for f in ("index", "middle", "ring", "little"):    # nothing else differs
        assert spec.mounts[f] == kin.spec.mounts[f]
    assert spec.actuators == kin.spec.actuators


def test_the_variant_is_flat_and_paper_sized_at_rest():
    spec = HandSpec.load(VARIANT)
    dims = geometry.hand_dimensions(spec)
    for key, target in {"length": 0.190, "width": 0.088, "depth": 0.055}.items():
        assert dims[key] == pytest.approx(target, rel=0.05), key
    from dexgrasp.collision.self_collision import HandCollision
    hc = HandCollision(spec)
    P = HandChain(spec).forward(geometry.flat_joints(spec))
    assert hc.check({n: P[n] for n in hc.links}, min_depth=1e-3) == []


def test_the_variant_thumb_opposes_the_index_where_the_built_in_cannot(kin, variant):
    """fcl-checked best pad-to-pad pinch of a 20 mm object: the opposed thumb holds inside
    the friction cone with a wide margin, the built-in thumb at its edge."""
    kw = {"gaps_mm": (20.0,), "fingers": ("index",), "n_starts": 3, "seed": 0}
    (old,) = pinch_opposition(kin, **kw).pinches
    (new,) = pinch_opposition(variant, **kw).pinches
    assert new.collision_free
    assert new.margin_deg > 15.0
    assert new.margin_deg > old.margin_deg + 10.0
