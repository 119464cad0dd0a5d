"""Analytic grasp quality (dexgrasp.metrics): golden values, invariances, degenerate input.

Golden values are derived by hand in the docstrings and cross-checked by an independent
brute-force facet enumeration (no Qhull) and ray-shooting LPs (``scipy.optimize.linprog``).
"""

from __future__ import annotations

import itertools
import json
import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.optimize import linprog
from scipy.spatial.transform import Rotation

from dexgrasp.metrics import (
    FORCE_CLOSURE_TOL,
    GraspQuality,
    contacts_from_points,
    ferrari_canny_l1,
    ferrari_canny_linf,
    force_closure,
    grasp_quality,
    gws_volume,
    primitive_wrenches,
)

E = np.eye(3)
C0 = np.zeros(3)
R_SPHERE = 0.03
SEEDS = st.integers(0, 2**32 - 1)
FAST = settings(max_examples=25, deadline=None)


def six_axis_grasp(r=R_SPHERE):
    """Contacts at +-x, +-y, +-z of a sphere of radius r, inward normals, axis-aligned
    tangents (first tangent of the contact on axis k is e_{k+1})."""
    p = np.vstack([r * E, -r * E])
    t = np.vstack([np.roll(E, -1, axis=0)] * 2)
    return p, -p / r, t


def cube_grasp(a=0.05, b=0.025):
    """12 frictionless contacts, two per face of a cube of half-size a, offset +-b from the
    face centre: faces +-x offset along y, +-y along z, +-z along x."""
    p, n = [], []
    for k, l in ((0, 1), (1, 2), (2, 0)):
        for s in (1, -1):
            for sg in (1, -1):
                q = np.zeros(3)
                q[k], q[l] = s * a, sg * b
                p.append(q)
                n.append(-s * E[k])
    return np.array(p), np.array(n)


def random_grasp(seed, k=None):
    """k contacts on a 4 cm sphere, normals tilted off the inward radius, random tangents."""
    rng = np.random.default_rng(seed)
    k = int(rng.integers(4, 9)) if k is None else k
    q = rng.normal(size=(k, 3))
    q /= np.linalg.norm(q, axis=1, keepdims=True)
    return 0.04 * q, -q + 0.3 * rng.normal(size=(k, 3)), rng.normal(size=(k, 3))


def brute_force_epsilon(w, tol=1e-9):
    """Independent exact L1 epsilon (no Qhull): every facet of the hull of the points w lies
    in a hyperplane a.x = 1 through 6 linearly independent points with a.w <= 1 for all w;
    its distance from the origin is 1/|a|. Returns the minimum over all such planes."""
    w = np.unique(np.round(w, 12), axis=0)
    combos = np.array(list(itertools.combinations(range(len(w)), 6)))
    x = w[combos]
    ok = np.abs(np.linalg.det(x)) > 1e-12
    a = np.linalg.solve(x[ok], np.ones((int(ok.sum()), 6, 1)))[..., 0]
    valid = np.all(w @ a.T <= 1 + tol, axis=0)
    return float(np.min(1 / np.linalg.norm(a[valid], axis=1)))


def ray_distance(w, d, per_contact=None):
    """LP: largest t with t*d in the L1 hull conv(w) (or, given per_contact (k, m, 6), in the
    zero-force L-inf space sum_i conv({0} U w_i))."""
    pts = w if per_contact is None else per_contact.reshape(-1, 6)
    k = 1 if per_contact is None else len(per_contact)
    groups = np.kron(np.eye(k), np.ones((1, len(pts) // k)))
    res = linprog(np.r_[-1.0, np.zeros(len(pts))], np.hstack([np.zeros((k, 1)), groups]),
                  np.ones(k), np.hstack([d[:, None], -pts.T]), np.zeros(6),
                  [(None, None)] + [(0, None)] * len(pts), "highs")
    assert res.status == 0
    return -res.fun


def support(w, d):
    return float(np.max(w @ d))


def test_primitive_wrenches_convention():
    """Edges have unit normal component and tangential part of length mu; torque is
    (p - c) x f / rho; rows are contact-major."""
    p, n, t = random_grasp(3, k=5)
    c, mu, m, rho = np.array([0.001, -0.002, 0.003]), 0.4, 8, 0.05
    w = primitive_wrenches(p, n, mu, c, rho, m, tangents=t)
    assert w.shape == (5 * m, 6)
    nu = np.repeat(n / np.linalg.norm(n, axis=1, keepdims=True), m, axis=0)
    f = w[:, :3]
    np.testing.assert_allclose(np.sum(f * nu, axis=1), 1.0, atol=1e-12)
    np.testing.assert_allclose(np.linalg.norm(f - nu, axis=1), mu, atol=1e-12)
    np.testing.assert_allclose(w[:, 3:], np.cross(np.repeat(p - c, m, axis=0), f) / rho,
                               atol=1e-12)
    # default rho is the largest contact distance from c
    w_default = primitive_wrenches(p, n, mu, c, None, m, tangents=t)
    np.testing.assert_allclose(w_default[:, 3:] * np.max(np.linalg.norm(p - c, axis=1)),
                               w[:, 3:] * rho, atol=1e-12)


def test_antipodal_frictionless_is_not_force_closure():
    """Two frictionless antipodal contacts give two wrenches [-+e_z, 0]: no 6-D hull."""
    p, n, _ = six_axis_grasp()
    q = grasp_quality(p[[2, 5]], n[[2, 5]], 0.0, C0)
    assert q.epsilon_l1 == 0.0 and q.epsilon_linf == 0.0 and q.volume_l1 == 0.0
    assert not q.force_closure and "distinct wrenches" in q.reason


def test_antipodal_frictional_cannot_resist_axial_torque():
    """Point contacts with friction on the z axis: (p - c) is parallel to z, so every torque
    (p - c) x f is perpendicular to z. The wrench set has rank 5 (no torque about the
    contact axis) and epsilon = 0 for any mu (soft-finger torsion is not modelled)."""
    p, n, _ = six_axis_grasp()
    w = primitive_wrenches(p[[2, 5]], n[[2, 5]], 0.8, C0)
    np.testing.assert_allclose(w[:, 5], 0.0, atol=1e-15)
    q = grasp_quality(p[[2, 5]], n[[2, 5]], 0.8, C0)
    assert q.epsilon_l1 == 0.0 and not q.force_closure and "5 of 6" in q.reason
    assert not force_closure(p[[2, 5]], n[[2, 5]], 0.8, C0)


@pytest.mark.parametrize("mu", [0.2, 0.5])
def test_six_axis_grasp_golden_m8(mu):
    """+-x, +-y, +-z with m = 8 axis-aligned edges, c = 0, rho = r.

    Contact on axis k: w = [-s e_k + mu t, e_k x mu t] with t a tangent edge. In the pure-torque
    direction d = (0, 0, 0, 1, 1, 1)/sqrt(3) the best edge (at 45 deg, t = (e_l + e_m)/sqrt 2)
    gives d.w = mu * 2 / sqrt(6) = mu sqrt(2/3), so epsilon_l1 <= mu sqrt(2/3); the hull attains
    it (checked: ray-shooting LP along d and the support function over random directions).
    L-inf: for d = pure torque e_z the four contacts on x and y each give mu, those on z give
    0, so epsilon_linf <= 4 mu, which the facet walk finds (mu <= 0.5: torque-limited)."""
    p, n, t = six_axis_grasp()
    q = grasp_quality(p, n, mu, C0, m=8, tangents=t)
    golden = mu * math.sqrt(2 / 3)
    assert q.epsilon_l1 == pytest.approx(golden, rel=1e-9)
    assert q.force_closure and q.reason is None and q.n_contacts == 6
    assert q.rho == pytest.approx(R_SPHERE)
    w = primitive_wrenches(p, n, mu, C0, m=8, tangents=t)
    d = np.r_[0, 0, 0, 1, 1, 1] / math.sqrt(3)
    assert ray_distance(w, d) == pytest.approx(golden, rel=1e-9)
    dirs = np.random.default_rng(0).normal(size=(20000, 6))
    dirs /= np.linalg.norm(dirs, axis=1, keepdims=True)
    assert np.min(np.max(w @ dirs.T, axis=0)) >= golden - 1e-12
    assert q.epsilon_linf == pytest.approx(4 * mu, rel=1e-9)
    assert not q.linf_exact


def test_six_axis_grasp_golden_m4_brute_force():
    """Same grasp with m = 4 axis-aligned edges: every wrench has exactly one nonzero torque
    component (+-mu), so h(d) = mu/sqrt(3) for d = (0, 0, 0, 1, 1, 1)/sqrt(3): epsilon <=
    mu/sqrt(3). Exact equality by brute-force facet enumeration of the 24 wrenches."""
    p, n, t = six_axis_grasp()
    mu = 0.5
    w = primitive_wrenches(p, n, mu, C0, m=4, tangents=t)
    eps = ferrari_canny_l1(p, n, mu, C0, m=4, tangents=t)
    assert eps == pytest.approx(mu / math.sqrt(3), rel=1e-9)
    assert brute_force_epsilon(w) == pytest.approx(eps, rel=1e-9)
    # L-inf: each contact's best edge in that direction gives mu/sqrt(3): 6 mu/sqrt(3)
    linf = ferrari_canny_linf(p, n, mu, C0, m=4, tangents=t)
    assert linf == pytest.approx(2 * math.sqrt(3) * mu, rel=1e-9)


def test_cube_frictionless_golden():
    """12 frictionless contacts on a cube (half-size a, offsets b, rho = a, beta = b/a).

    A contact on face +-x at (+-a, +-b, 0) has w = [-+e_x, (0, 0, +-beta)]: the wrenches live
    in three orthogonal planes (F_x, T_z), (F_y, T_x), (F_z, T_y), four each, at (+-1, +-beta).
    The L1 hull is the free sum of three rectangles [-1, 1] x [-beta, beta] (inradius beta for
    beta < 1), whose inradius is 1/sqrt(sum 1/r_k^2) = beta/sqrt(3). The L-inf space is the
    product of three rhombi [-g1, g1] + [-g2, g2], g = (1, +-beta), vertices (+-2, 0), (0,
    +-2 beta), with inradius 2 beta/sqrt(1 + beta^2). beta = 1/2: 0.288675..., 0.894427..."""
    a, b = 0.05, 0.025
    p, n = cube_grasp(a, b)
    beta = b / a
    q = grasp_quality(p, n, 0.0, C0, rho=a)
    assert q.epsilon_l1 == pytest.approx(beta / math.sqrt(3), rel=1e-9)
    w = primitive_wrenches(p, n, 0.0, C0, rho=a)
    assert brute_force_epsilon(w) == pytest.approx(beta / math.sqrt(3), rel=1e-9)
    d = np.r_[0, 0, 0, 1, 1, 1] / math.sqrt(3)      # nearest-facet direction: pure torque
    assert ray_distance(w, d) == pytest.approx(beta / math.sqrt(3), rel=1e-9)
    assert support(w, d) == pytest.approx(beta / math.sqrt(3), rel=1e-12)
    linf_golden = 2 * beta / math.sqrt(1 + beta**2)
    assert q.epsilon_linf == pytest.approx(linf_golden, rel=1e-9)
    exact = ferrari_canny_linf(p, n, 0.0, C0, rho=a, method="exact")
    assert exact == pytest.approx(linf_golden, rel=1e-9)
    # Ferrari & Canny's literal sum (every contact at unit force) is a single point here
    assert ferrari_canny_linf(p, n, 0.0, C0, rho=a, zero_force=False) == 0.0
    # default rho = sqrt(a^2 + b^2) rescales the torques: beta = b / sqrt(a^2 + b^2)
    beta_d = b / math.hypot(a, b)
    assert ferrari_canny_l1(p, n, 0.0, C0) == pytest.approx(beta_d / math.sqrt(3), rel=1e-9)


def test_cube_face_centres_frictionless_is_degenerate():
    """6 frictionless contacts at the cube's face centres: p || n, so all torques vanish
    (rank 3) and epsilon = 0 even with rho = a (needs offsets, see the golden test above)."""
    a = 0.05
    p = np.vstack([a * E, -a * E])
    q = grasp_quality(p, -p / a, 0.0, C0, rho=a)
    assert q.epsilon_l1 == 0.0 and q.volume_l1 == 0.0 and not q.force_closure
    assert "distinct wrenches" in q.reason or "of 6 dimensions" in q.reason


def strictly_positive_combination(w):
    """LP: max s with sum lambda_i w_i = 0, sum lambda_i = 1, lambda_i >= s. With rank 6,
    the origin is strictly inside conv(w) iff s > 0 (independent of Qhull); -inf when the
    origin is not in conv(w) at all."""
    k = len(w)
    a_ub = np.hstack([np.ones((k, 1)), -np.eye(k)])            # s - lambda_i <= 0
    a_eq = np.vstack([np.hstack([np.zeros((6, 1)), w.T]), np.r_[0.0, np.ones(k)]])
    res = linprog(np.r_[-1.0, np.zeros(k)], a_ub, np.zeros(k), a_eq, np.r_[np.zeros(6), 1.0],
                  [(None, None)] + [(0, None)] * k, "highs")
    return -res.fun if res.status == 0 else -math.inf     # infeasible: 0 not in conv(w)


@pytest.mark.parametrize("seed", [0, 2, 5, 11, 3, 18])
def test_l1_matches_independent_checks_on_random_grasps(seed):
    """5 random contacts, m = 3 (15 wrenches): Qhull epsilon equals the brute-force facet
    enumeration when force closure; seeds 3 and 18 are not, which the LP confirms."""
    p, n, t = random_grasp(seed, k=5)
    w = primitive_wrenches(p, n, 0.7, C0, m=3, tangents=t)
    eps = ferrari_canny_l1(p, n, 0.7, C0, m=3, tangents=t)
    if seed in (3, 18):
        assert eps == 0.0 and strictly_positive_combination(w) <= 1e-9
        assert "not strictly inside" in grasp_quality(p, n, 0.7, C0, m=3, tangents=t).reason
    else:
        assert eps > 0.05 and strictly_positive_combination(w) > 1e-6
        assert brute_force_epsilon(w) == pytest.approx(eps, rel=1e-9)


@FAST
@given(SEEDS, st.floats(-1.0, 1.0), st.floats(-1.0, 1.0), st.floats(-1.0, 1.0))
def test_rotation_and_translation_invariance(seed, tx, ty, tz):
    """Rotating contacts, normals, tangents and c by R and translating all positions by T maps
    the wrench set by the 6-D orthogonal map blockdiag(R, R): epsilon and volume unchanged."""
    p, n, t = six_axis_grasp()
    rot = Rotation.random(random_state=seed).as_matrix()
    shift = 0.1 * np.array([tx, ty, tz])
    q0 = grasp_quality(p, n, 0.5, C0, tangents=t, linf=False)
    q1 = grasp_quality(p @ rot.T + shift, n @ rot.T, 0.5, shift, tangents=t @ rot.T, linf=False)
    assert q1.epsilon_l1 == pytest.approx(q0.epsilon_l1, rel=1e-9)
    assert q1.volume_l1 == pytest.approx(q0.volume_l1, rel=1e-9)
    assert q1.rho == pytest.approx(q0.rho, rel=1e-12) and math.isnan(q1.epsilon_linf)


@FAST
@given(SEEDS, SEEDS)
def test_rotation_invariance_random_grasps(seed, rot_seed):
    p, n, t = random_grasp(seed)
    rot = Rotation.random(random_state=rot_seed).as_matrix()
    q0 = grasp_quality(p, n, 0.5, C0, tangents=t, linf=False)
    q1 = grasp_quality(p @ rot.T, n @ rot.T, 0.5, C0, tangents=t @ rot.T, linf=False)
    assert q1.epsilon_l1 == pytest.approx(q0.epsilon_l1, rel=1e-9, abs=1e-12)
    assert q1.volume_l1 == pytest.approx(q0.volume_l1, rel=1e-9)


@FAST
@given(SEEDS, st.floats(0.01, 100.0), st.booleans())
def test_scaling_positions_and_rho_leaves_epsilon_unchanged(seed, scale, default_rho):
    """(s p - s c) x f / (s rho) = (p - c) x f / rho: wrenches, hence epsilon, unchanged
    (the default rho, max |p_i - c|, scales by s by itself)."""
    p, n, t = random_grasp(seed)
    c = np.array([0.002, 0.0, -0.001])
    rho = None if default_rho else 0.05
    e0 = ferrari_canny_l1(p, n, 0.5, c, rho, tangents=t)
    e1 = ferrari_canny_l1(scale * p, n, 0.5, scale * c, None if rho is None else scale * rho,
                          tangents=t)
    assert e1 == pytest.approx(e0, rel=1e-9, abs=1e-12)


@FAST
@given(SEEDS)
def test_adding_a_contact_never_decreases_l1_epsilon(seed):
    """The hull of a superset contains the hull: the inscribed ball can only grow (rho fixed:
    the default rho may grow with the new contact and shrink the torques)."""
    p, n, t = random_grasp(seed, k=5)
    pe, ne, te = random_grasp(seed + 1, k=1)
    e0 = ferrari_canny_l1(p, n, 0.5, C0, 0.04, tangents=t)
    e1 = ferrari_canny_l1(np.vstack([p, pe]), np.vstack([n, ne]), 0.5, C0, 0.04,
                          tangents=np.vstack([t, te]))
    assert e1 >= e0 - 1e-12


@FAST
@given(SEEDS, st.floats(0.0, 1.0), st.floats(0.0, 1.0))
def test_increasing_mu_never_decreases_epsilon(seed, mu_a, mu_b):
    """For mu1 < mu2: n + mu1 t_j = (1 - mu1/mu2) n + (mu1/mu2)(n + mu2 t_j), and n is the mean
    of the mu2 edges (symmetric edges), so every mu1 wrench lies in the mu2 hull."""
    mu1, mu2 = sorted((mu_a, mu_b))
    p, n, t = random_grasp(seed)
    e1 = ferrari_canny_l1(p, n, mu1, C0, tangents=t)
    e2 = ferrari_canny_l1(p, n, mu2, C0, tangents=t)
    assert e2 >= e1 - 1e-12


@pytest.mark.parametrize("seed,m", [(0, 3), (5, 3), (8, 3), (1, 3)])
def test_linf_walk_matches_exact_and_bounds(seed, m):
    """The facet walk (upper bound) agrees with the exact Minkowski hull; and with zero force
    allowed, conv(U W_i) is inside sum_i conv({0} U W_i), itself inside n * conv(U W_i):
    eps_l1 <= eps_linf <= n eps_l1."""
    p, n, t = random_grasp(seed, k=4)
    mu = 0.8
    e1 = ferrari_canny_l1(p, n, mu, C0, m=m, tangents=t)
    exact = ferrari_canny_linf(p, n, mu, C0, m=m, tangents=t, method="exact")
    walk = ferrari_canny_linf(p, n, mu, C0, m=m, tangents=t, method="walk")
    assert walk == pytest.approx(exact, rel=1e-7, abs=1e-12)
    assert e1 - 1e-12 <= exact <= 4 * e1 + 1e-12
    if e1 > 0:
        lit = ferrari_canny_linf(p, n, mu, C0, m=m, tangents=t, zero_force=False,
                                 method="exact")
        assert lit <= exact + 1e-9      # unit forces only: a subset of the [0, 1] space


@FAST
@given(SEEDS)
def test_linf_between_l1_bounds(seed):
    p, n, t = random_grasp(seed)
    q = grasp_quality(p, n, 0.5, C0, tangents=t)
    assert q.epsilon_l1 - 1e-12 <= q.epsilon_linf <= q.n_contacts * q.epsilon_l1 + 1e-12
    assert q.force_closure == (q.epsilon_l1 > FORCE_CLOSURE_TOL)


def test_normal_force_weights():
    """Equal weights s scale every wrench, hence epsilon, by s; weight 0 removes a contact."""
    p, n, t = six_axis_grasp()
    e = ferrari_canny_l1(p, n, 0.5, C0, tangents=t)
    assert ferrari_canny_l1(p, n, 0.5, C0, tangents=t, normal_forces=np.full(6, 2.5)) == \
        pytest.approx(2.5 * e, rel=1e-9)
    p7, n7, t7 = np.vstack([p, [[0.0, 0.03, 0.0]]]), np.vstack([n, [[0, -1.0, 0]]]), \
        np.vstack([t, [[1.0, 0, 0]]])
    q = grasp_quality(p7, n7, 0.5, C0, tangents=t7, normal_forces=[1, 1, 1, 1, 1, 1, 0])
    assert q.n_contacts == 6 and q.epsilon_l1 == pytest.approx(e, rel=1e-9)


@pytest.mark.parametrize("p,n,why", [
    ([[0, 0, 0.03]], [[0, 0, -1.0]], "of 6 dimensions"),                  # one contact
    ([[0, 0, 0.01], [0, 0, 0.02], [0, 0, -0.03]],                        # collinear
     [[0, 0, -1.0], [0, 0, -1.0], [0, 0, 1.0]], "of 6 dimensions"),
    ([[0, 0, 0.03], [np.nan, 0, 0], [0, 0.03, 0]], np.eye(3), "non-finite"),
    (np.zeros((0, 3)), np.zeros((0, 3)), "no contacts"),
    ([[0, 0, 0.03], [0, 0, -0.03]], [[0, 0, 0], [0, 0, 1.0]], "zero-length"),
    (np.zeros((4, 3)), np.vstack([E, -E[:1]]), "rho"),                   # all at c
])
def test_degenerate_inputs_return_zero_with_reason(p, n, why):
    q = grasp_quality(p, n, 0.5, C0)
    assert (q.epsilon_l1, q.epsilon_linf, q.volume_l1, q.force_closure) == (0, 0, 0, False)
    assert why in q.reason
    assert ferrari_canny_l1(p, n, 0.5, C0) == 0.0 and gws_volume(p, n, 0.5, C0) == 0.0
    assert ferrari_canny_linf(p, n, 0.5, C0) == 0.0 and not force_closure(p, n, 0.5, C0)
    json.dumps(q.to_dict(), allow_nan=False)


def test_misuse_raises():
    p, n, _ = six_axis_grasp()
    with pytest.raises(ValueError):
        grasp_quality(p, n, -0.1, C0)
    with pytest.raises(ValueError):
        grasp_quality(p, n, 0.5, C0, m=2)
    with pytest.raises(ValueError):
        grasp_quality(p, n[:3], 0.5, C0)
    with pytest.raises(ValueError, match="non-finite"):
        primitive_wrenches(p, n * np.nan, 0.5, C0)
    with pytest.raises(ValueError, match="method"):
        ferrari_canny_linf(p, n, 0.5, C0, method="bogus")
    assert grasp_quality(p, n, math.nan, C0).reason.startswith("non-finite")


def test_grasp_quality_record():
    p, n, t = six_axis_grasp()
    q = grasp_quality(p, n, 0.5, C0, tangents=t)
    assert isinstance(q, GraspQuality)
    with pytest.raises(AttributeError):
        q.epsilon_l1 = 1.0  # frozen
    d = q.to_dict()
    assert set(d) == {"epsilon_l1", "epsilon_linf", "volume_l1", "force_closure",
                      "n_contacts", "rho", "reason", "linf_exact"}
    assert json.loads(json.dumps(d, allow_nan=False))["epsilon_l1"] == q.epsilon_l1


def test_contacts_from_points_merges_patches():
    """Two patches of 3 points (0.2 mm apart) merge; a point 5 mm away stays separate; a point
    on top of patch A with the opposite normal (the other side of a thin wall) stays
    separate; NaN rows are dropped. Positions are force-weighted means, forces summed."""
    pa = np.array([[0.0, 0, 0], [2e-4, 0, 0], [0, 2e-4, 0]])
    pb = pa + [0.02, 0, 0]
    pts = np.vstack([pa, pb, [[0.005, 0, 0], [1e-4, 0, 0], [np.nan, 0, 0]]])
    nrm = np.vstack([np.tile([0, 0, 1.0], (6, 1)), [[0, 0, 1.0], [0, 0, -1.0], [0, 0, 1.0]]])
    nrm[1] = [0, 0.05, 1.0]                                    # slightly tilted, same patch
    f = np.array([1.0, 1, 2, 1, 1, 1, 1, 1, 1])
    out = contacts_from_points(pts, nrm, 1e-3, forces=f)
    assert len(out.points) == 4 and out.counts.tolist() == [3, 3, 1, 1]
    np.testing.assert_allclose(out.points[0], (pa * f[:3, None]).sum(0) / 4.0, atol=1e-15)
    np.testing.assert_allclose(out.points[1], pb.mean(axis=0), atol=1e-15)
    np.testing.assert_allclose(np.linalg.norm(out.normals, axis=1), 1.0)
    np.testing.assert_allclose(out.normals[3], [0, 0, -1.0])
    assert out.forces.tolist() == [4.0, 3.0, 1.0, 1.0]
    plain = contacts_from_points(pts, nrm)
    assert plain.forces is None and len(plain.points) == 4
    empty = contacts_from_points(np.zeros((0, 3)), np.zeros((0, 3)))
    assert empty.points.shape == (0, 3)
