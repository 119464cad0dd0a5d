"""Link geometry, masses and inertials against the spec and the paper's figures."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from dexgrasp.errors import SpecError
from dexgrasp.hand import geometry
from dexgrasp.hand.names import FINGERS, LINK_NAMES, LONG_FINGERS, digit_links
from dexgrasp.hand.spec import HandSpec

#: the paper's figures [paper Sec. Hand Mechanism]: 190 x 88 x 55 mm, 320 g
PAPER_DIMS_M = {"length": 0.190, "width": 0.088, "depth": 0.055}
PAPER_MASS_KG = 0.320
REL_TOL = 0.05


@pytest.fixture(scope="module")
def spec():
    return HandSpec.default()


@pytest.fixture(scope="module")
def meshes(spec):
    return geometry.link_collision_meshes(spec)


def test_every_link_but_the_knuckles_has_a_closed_convex_mesh(spec, meshes):
    expected = [n for n in LINK_NAMES if not n.endswith("_knuckle")]
    assert list(meshes) == expected
    assert list(geometry.link_visual_meshes(spec)) == expected
    for name, mesh in meshes.items():
        assert mesh.is_watertight, name
        assert mesh.is_volume, name
        assert mesh.volume == pytest.approx(mesh.convex_hull.volume, rel=1e-9), name


def test_palm_mesh_spans_the_spec_box(spec, meshes):
    p = spec.palm
    lo, hi = meshes["palm"].bounds
    x0 = -p.thickness / 2 - p.dorsal_offset
    np.testing.assert_allclose(lo, [x0, -p.width / 2, 0.0], atol=1e-6)
    np.testing.assert_allclose(hi, [x0 + p.thickness, p.width / 2, p.length], atol=1e-6)


@pytest.mark.parametrize("finger", FINGERS)
def test_phalanges_run_from_joint_to_joint(spec, meshes, finger):
    dims = spec.digit(finger)
    for link, length in zip(digit_links(finger)[1:], dims.lengths, strict=True):
        lo, hi = meshes[link].bounds
        np.testing.assert_allclose(lo, [-dims.thickness / 2, -dims.width / 2, 0.0], atol=1e-6)
        np.testing.assert_allclose(hi, [dims.thickness / 2, dims.width / 2, length], atol=1e-6)


def test_hand_dimensions_match_the_paper(spec):
    dims = geometry.hand_dimensions(spec)
    assert set(dims) == {"length", "width", "depth"}
    for key, target in PAPER_DIMS_M.items():
        assert dims[key] == pytest.approx(target, rel=REL_TOL), key


def test_a_fist_is_shorter_than_the_open_hand(spec):
    from dexgrasp.kinematics.hand import HandKinematics

    kin = HandKinematics(spec)
    a = kin.actuator_vector({f"{f}_{j}": 60.0 for f in LONG_FINGERS for j in ("mcp", "pip")})
    fist = geometry.hand_dimensions(spec, kin.actuators_to_joints(a))
    assert fist["length"] < geometry.hand_dimensions(spec)["length"] - 0.02


def test_total_mass_matches_the_paper(spec):
    masses = geometry.link_masses(spec)
    assert list(masses) == list(LINK_NAMES)
    assert sum(masses.values()) == pytest.approx(PAPER_MASS_KG, rel=REL_TOL)


def test_link_masses_are_parts_plus_printed_structure(spec, meshes):
    masses = geometry.link_masses(spec)
    m = spec.masses
    fill = m["pla_density_g_cm3"] * m["effective_fill"]
    for f in LONG_FINGERS:   # 'finger_proximal' parts go to each of the four fingers
        parts = m["n20_motor_g"] + m["worm_gear_g"]
        printed = meshes[f"{f}_proximal"].volume * 1e6 * fill
        assert masses[f"{f}_proximal"] == pytest.approx((parts + printed) * 1e-3, rel=1e-12)
        assert masses[f"{f}_middle"] == pytest.approx(
            meshes[f"{f}_middle"].volume * 1e6 * fill * 1e-3, rel=1e-12)
    for f in FINGERS:
        assert masses[f"{f}_knuckle"] == geometry.KNUCKLE_MASS


def test_unknown_link_parts_key_is_a_spec_error(spec):
    bad = dataclasses.replace(spec, link_parts={"wrist": {"servo_g": 1}})
    with pytest.raises(SpecError, match="wrist"):
        geometry.link_masses(bad)


def test_inertials_are_physical(spec, meshes):
    inertials = geometry.link_inertials(spec)
    masses = geometry.link_masses(spec)
    assert list(inertials) == list(LINK_NAMES)
    for name, (mass, com, inertia) in inertials.items():
        assert mass == pytest.approx(masses[name], rel=1e-12)
        assert com.shape == (3,) and inertia.shape == (3, 3)
        np.testing.assert_allclose(inertia, inertia.T, atol=1e-20)
        ev = np.linalg.eigvalsh(inertia)
        assert ev.min() > 0, name
        assert ev[0] + ev[1] >= ev[2] * (1 - 1e-9), name       # triangle inequality
        if name in meshes:
            lo, hi = meshes[name].bounds
            assert np.all(com > lo) and np.all(com < hi), name


def test_inertia_scales_with_mass_like_a_solid_box(spec, meshes):
    # golden check: the palm's inertia is close to that of a solid box of its size
    mass, _, inertia = geometry.link_inertials(spec)["palm"]
    p = spec.palm
    a, b, c = p.thickness, p.width, p.length
    box = mass / 12 * np.array([b * b + c * c, a * a + c * c, a * a + b * b])
    np.testing.assert_allclose(np.diag(inertia), box, rtol=0.03)
