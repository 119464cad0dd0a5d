"""Property tests of the mechanism kinematics and the whole-hand map."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays

from dexgrasp.errors import OutOfRangeError, UnknownNameError
from dexgrasp.kinematics import (
    ACTUATOR_NAMES,
    JOINT_NAMES,
    HandKinematics,
    OffManifoldError,
    SphericalFourBar,
)

KIN = HandKinematics.default()
LO, HI = KIN.actuator_limits.lo, KIN.actuator_limits.hi
unit = st.floats(0.0, 1.0, allow_nan=False)
batch = arrays(np.float64, st.tuples(st.integers(1, 8), st.just(16)), elements=unit)


def _scale(u):
    return LO + (HI - LO) * u


@settings(max_examples=200, deadline=None)
@given(batch)
def test_round_trip_actuators_joints_actuators(u):
    a = _scale(u)
    q = KIN.actuators_to_joints(a)
    assert q.shape == a.shape[:-1] + (20,)
    assert np.all(np.isfinite(q))
    np.testing.assert_allclose(KIN.joints_to_actuators(q), a, atol=1e-9, rtol=0)


@settings(max_examples=200, deadline=None)
@given(batch)
def test_closure_residuals_vanish_over_the_whole_range(u):
    a = _scale(u)
    q = KIN.actuators_to_joints(a)
    i = [KIN.actuator_index(f"{f}_pip") for f in ("index", "middle", "ring", "little")]
    assert np.max(KIN.pip_linkage.residual(a[:, i])) < 1e-12  # [m]
    m = [KIN.actuator_index(f"{f}_mcp") for f in ("index", "middle", "ring", "little")]
    abd = q[:, [KIN.joint_index(f"{f}_mcp_abd") for f in ("index", "middle", "ring", "little")]]
    flex = q[:, [KIN.joint_index(f"{f}_mcp_flex") for f in ("index", "middle", "ring", "little")]]
    assert np.max(np.abs(KIN.mcp_linkage.residual(a[:, m], flex, abd))) < 1e-12
    s = [KIN.actuator_index(f"{f}_abd") for f in ("index", "middle", "ring", "little")]
    assert np.max(KIN.abd_linkage.residual(a[:, s])) < 1e-12
    assert np.max(KIN.thumb_abd_linkage.residual(a[:, KIN.actuator_index("thumb_abd")])) < 1e-12


@settings(max_examples=60, deadline=None)
@given(arrays(np.float64, (16,), elements=st.floats(0.02, 0.98)))
def test_transmission_matches_finite_differences(u):
    a = _scale(u)
    J = KIN.transmission(a)
    h = 1e-6
    fd = np.stack([(KIN.actuators_to_joints(a + h * e, check=False)
                    - KIN.actuators_to_joints(a - h * e, check=False)) / (2 * h)
                   for e in np.eye(16)], axis=-1)
    np.testing.assert_allclose(J, fd, atol=1e-6)


def test_shapes_broadcast_over_leading_dimensions():
    a = KIN.sample_actuators(24, seed=3).reshape(2, 3, 4, 16)
    q = KIN.actuators_to_joints(a)
    assert q.shape == (2, 3, 4, 20)
    np.testing.assert_allclose(q.reshape(-1, 20), KIN.actuators_to_joints(a.reshape(-1, 16)))
    assert KIN.transmission(a).shape == (2, 3, 4, 20, 16)
    poses = KIN.forward(q)
    assert poses["index_tip"].shape == (2, 3, 4, 4, 4)


def test_names_are_the_public_contract():
    assert len(ACTUATOR_NAMES) == 16 and len(JOINT_NAMES) == 20
    for f in ("index", "middle", "ring", "little"):
        for j in ("mcp_abd", "mcp_flex", "pip", "dip"):
            assert f"{f}_{j}" in JOINT_NAMES
        for a in ("abd", "mcp", "pip"):
            assert f"{f}_{a}" in ACTUATOR_NAMES
    for j in ("thumb_cmc_abd", "thumb_cmc_flex", "thumb_mcp", "thumb_ip"):
        assert j in JOINT_NAMES
    for a in ("thumb_abd", "thumb_cmc", "thumb_mcp", "thumb_ip"):
        assert a in ACTUATOR_NAMES


def test_open_pose_is_zero_and_flexion_is_positive():
    q0 = KIN.actuators_to_joints(np.zeros(16))
    np.testing.assert_allclose(q0, 0.0, atol=1e-12)
    q1 = KIN.actuators_to_joints(HI)
    for f in ("index", "middle", "ring", "little"):
        for j in ("mcp_flex", "pip", "dip"):
            assert q1[KIN.joint_index(f"{f}_{j}")] > np.radians(45)


def test_spherical_mechanism_paper_properties():
    """About 60 deg of flexion over the stroke; flexion nearly independent of abduction."""
    sf = KIN.mcp_linkage
    a = np.linspace(0, sf.stroke, 121)
    theta = sf.flexion(a, np.zeros_like(a))
    assert np.all(np.diff(theta) > 0)
    assert abs(np.degrees(theta[-1]) - 60.0) <= 5.0
    lo = KIN.joint_limits.lo[KIN.joint_index("index_mcp_abd")]
    hi = KIN.joint_limits.hi[KIN.joint_index("index_mcp_abd")]
    A, P = np.meshgrid(a, np.linspace(lo, hi, 41), indexing="ij")
    change = np.degrees(np.abs(sf.flexion(A, P) - theta[:, None]))
    assert change.max() < 5.0  # [deg] over the whole abduction range (measured: ~3.6)
    # torque characteristic: the output gains mechanical advantage towards full flexion
    ratio, _ = sf.ratios(a, np.zeros_like(a))
    assert ratio[-1] < ratio[0]


def test_spherical_general_form_reduces_to_corrected_paper_equation():
    """With the paper's vectors (sign of OA_z flipped) our solver is the corrected Eq. (12).

    Paper frame p: OA = (-cos a sin psi, -cos a cos psi, +sin a) about the motor axis z_p,
    OB = R_x(-t) (0, -1, 0) at phi = 0. The rotation M: x_p -> -y, y_p -> -z, z_p -> x maps it
    onto our convention (motor axis +x, flexion about +y, pin B at rest along +z); then our crank
    angle is -psi, our cone half-angle is 90 deg - alpha and our flexion is t. At phi = 0 the
    corrected constraint cos(psi) cos(t) + tan(alpha) sin(t) = 1 gives
    t = atan2(tan alpha, cos psi) - arccos(1 / hypot(cos psi, tan alpha)).
    """
    alpha = np.radians(40.9)  # tan(alpha) = sin(60 deg): the toggle sits at 60 deg flexion
    sf = SphericalFourBar((1.0, 0.0, 0.0), np.pi / 2 - alpha, 0.0, (0.0, 0.0, 1.0),
                          np.radians(55))
    assert sf.coupler_arc == pytest.approx(alpha)  # the paper's "fixed spatial angle"
    psi = np.radians(np.linspace(0, 55, 23))
    t_paper = np.arctan2(np.tan(alpha), np.cos(psi)) - np.arccos(
        1.0 / np.hypot(np.cos(psi), np.tan(alpha)))
    np.testing.assert_allclose(sf.flexion(-psi, np.zeros_like(psi)), t_paper, atol=1e-12)


def test_printed_spherical_constraint_admits_no_positive_flexion():
    """The sign problem the issue names: Eq. (11) as printed, alpha > 0, phi = 0."""
    alpha = np.radians(np.linspace(1, 80, 40))[:, None, None]
    psi = np.radians(np.linspace(-180, 180, 73))[None, :, None]
    t = np.radians(np.linspace(0.5, 90, 90))[None, None, :]
    lhs = np.cos(psi) * np.cos(t) - np.tan(alpha) * np.sin(t)
    assert np.all(lhs < 1.0)


def test_crossed_fourbar_paper_ranges_and_human_like_coupling():
    cf = KIN.pip_linkage
    a = np.linspace(0, cf.stroke, 101)
    pip, dip = np.degrees(cf.forward(a))
    assert abs(pip[-1] - 90) <= 5 and abs(dip[-1] - 50) <= 5
    assert np.all(np.diff(pip) > 0) and np.all(np.diff(dip) > 0)
    # DIP follows PIP nearly linearly (the fitted synergy), within 2 deg everywhere
    assert np.max(np.abs(dip - pip * dip[-1] / pip[-1])) < 2.0


def test_off_manifold_dip_is_refused_or_projected():
    a = KIN.sample_actuators(1, seed=1)[0]
    q = KIN.actuators_to_joints(a)
    j = KIN.joint_index("middle_dip")
    q_bad = q.copy()
    q_bad[j] += np.radians(5)
    with pytest.raises(OffManifoldError, match="middle_dip"):
        KIN.joints_to_actuators(q_bad)
    np.testing.assert_allclose(KIN.joints_to_actuators(q_bad, project=True), a, atol=1e-9)


def test_out_of_range_errors_name_actuator_value_and_range():
    a = np.zeros(16)
    a[KIN.actuator_index("ring_pip")] = np.radians(120)
    with pytest.raises(OutOfRangeError) as exc:
        KIN.actuators_to_joints(a)
    msg = str(exc.value)
    assert "ring_pip" in msg and "120.000" in msg and "[0.000, 89.020]" in msg
    q = np.zeros(20)
    q[KIN.joint_index("thumb_ip")] = np.radians(-10)
    with pytest.raises(OutOfRangeError, match="joint 'thumb_ip'"):
        KIN.joints_to_actuators(q)
    with pytest.raises(UnknownNameError, match="pinky_pip"):
        KIN.actuator_vector({"pinky_pip": 3})


def test_chain_fk_tips_in_palm_frame_open_pose():
    poses = KIN.forward(np.zeros(20))
    spec = KIN.spec
    L = sum(spec.finger.lengths)
    for f in ("index", "middle", "ring", "little"):
        m = spec.mounts[f].xyz
        tip = poses[f"{f}_tip"][:3, 3]
        # open pose: the tip pad sits straight up the finger, on its palmar side
        np.testing.assert_allclose(tip, [m[0] + spec.finger.thickness / 2, m[1],
                                         m[2] + L - spec.finger.pad_depth], atol=1e-12)
    for T in poses.values():
        R = T[:3, :3]
        np.testing.assert_allclose(R @ R.T, np.eye(3), atol=1e-12)
        assert np.linalg.det(R) == pytest.approx(1.0)


@settings(max_examples=50, deadline=None)
@given(batch)
def test_batched_fk_is_each_row_fk_to_the_bit(u):
    """HandChain.forward turns all 20 joints in one vectorised step: a batch's poses are each
    row's own poses exactly (no rounding may differ, or a planner's search path would), and
    each link's pose is its parent's times the joint's origin and rotation (the URDF
    convention, Rodrigues about the joint axis in the child frame)."""
    from dexgrasp.kinematics.chain import _axis_angle
    q = KIN.actuators_to_joints(_scale(u))
    P = KIN.forward(q)
    for i in range(len(q)):
        Pi = KIN.forward(q[i])
        for name, T in Pi.items():
            assert np.array_equal(P[name][i], T), name
        for j, col in zip(KIN.chain.joints, KIN.chain._index, strict=True):
            local = j.origin.copy()
            local[:3, :3] = j.origin[:3, :3] @ _axis_angle(j.axis, q[i, col])
            assert np.array_equal(Pi[j.child], Pi[j.parent] @ local), j.name


@settings(max_examples=200, deadline=None)
@given(arrays(np.float64, st.integers(1, 40), elements=st.one_of(
    st.floats(-10.0, 10.0), st.sampled_from([0.0, -0.0, np.pi, -np.pi, 3.0 * np.pi,
                                             np.nextafter(np.pi, 0.0), np.nan]))))
def test_wrap_is_the_remainder_formula_to_the_bit(x):
    """``wrap`` skips the remainder for arrays already in range: the result must be
    ``(x + pi) % 2pi - pi`` bit for bit (NaN where it is NaN), in range and out, so no
    linkage output, and no planner result built on them, moves; a scalar too."""
    from dexgrasp.kinematics._common import wrap
    ref = (x + np.pi) % (2.0 * np.pi) - np.pi
    got = wrap(x)
    assert np.array_equal(got, ref, equal_nan=True)
    assert np.array_equal(np.signbit(got), np.signbit(ref))
    inside = np.clip(np.nan_to_num(x), -3.0, 3.0)     # the fast path
    assert np.array_equal(wrap(inside), (inside + np.pi) % (2.0 * np.pi) - np.pi)
    assert wrap(float(inside[0])) == (float(inside[0]) + np.pi) % (2.0 * np.pi) - np.pi
