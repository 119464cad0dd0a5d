"""Analytic grasp quality: Ferrari-Canny epsilon (L1, L-infinity), wrench-space volume.

Pure numpy/scipy (Qhull via :class:`scipy.spatial.ConvexHull`, HiGHS via ``linprog``).

* Contact ``i`` at ``p_i`` [m], *inward* normal ``n_i`` (into the object: the direction the
  finger pushes; normalised here). The Coulomb cone ``mu`` is linearised by ``m`` edges
  ``f_ij = n_i + mu (cos t_j u_i + sin t_j v_i)``, ``t_j = 2 pi j / m``, **not** normalised:
  every primitive force has unit normal component (Ferrari & Canny). ``(u_i, v_i, n_i)`` is
  right-handed; ``u_i`` is the given tangent, or else the world axis least aligned with
  ``n_i``, projected onto the tangent plane.
* Wrench ``w = [f, (p - c) x f / rho]`` about the reference point ``c`` [m] (centre of mass).
  Torque scale ``rho`` [m]: default the largest contact distance ``max_i |p_i - c|``; pass the
  object's radius about ``c`` for GraspIt!'s convention. Wrenches are per unit normal force
  (dimensionless) and epsilon is invariant to scaling all positions and ``rho`` together.
* L1 space ``conv(U_ij w_ij)`` (sum of normal forces <= 1); L-infinity space
  ``sum_i conv({0} U {w_i1..w_im})`` (each normal force in [0, 1]).
* ``epsilon``: radius of the largest origin-centred ball inside the space = min over hull
  facets ``a.x + b <= 0`` (``|a| = 1``) of ``-b``. **Clipped to 0**, never negative, when the
  origin is not strictly inside (the signed value is quoted in ``GraspQuality.reason``).
  Degenerate input (< 7 distinct wrenches, rank < 6, NaN/inf, zero normals, no contacts)
  gives 0 and a reason, never an exception; only misuse (bad shapes, ``mu < 0``, ``m < 3``)
  raises ValueError.
* Qhull on these sets (each contact's edges form a coplanar ring) can merge facets wrongly:
  every hull is validated (points inside all facets, closed boundary) and retried with other
  options ("Qt Qx Q12 Q14", then "QJ"); the nearest facet plane is refitted to its input
  points, so epsilon is reproducible to ~1e-11 under rotations of the grasp.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass
from typing import NamedTuple

import numpy as np
from scipy.cluster.hierarchy import fcluster, linkage
from scipy.optimize import linprog
from scipy.spatial import ConvexHull, QhullError

__all__ = ["FORCE_CLOSURE_TOL", "RANK_RTOL", "LINF_EXACT_MAX_POINTS", "LINF_DIRECTIONS",
           "LINF_STARTS", "LINF_SEED", "GraspQuality", "MergedContacts", "primitive_wrenches",
           "ferrari_canny_l1", "ferrari_canny_linf", "gws_volume", "force_closure",
           "grasp_quality", "contacts_from_points"]

FORCE_CLOSURE_TOL = 1e-6       # force closure iff epsilon_l1 > this [per unit normal force]
RANK_RTOL = 1e-9               # singular values below RANK_RTOL * largest count as zero
LINF_EXACT_MAX_POINTS = 512    # "auto": exact L-inf hull iff prod_i |S_i| <= this
LINF_DIRECTIONS = 4096         # "walk": seeded random unit directions ...
LINF_STARTS = 8                # ... of which the best start a facet walk each
LINF_SEED = 0
_WALK_STEPS = 50
_HULL_TOL = 1e-6     # containment slack of a valid hull (QJ joggles by up to ~1e-8)
_CLOSURE_TOL = 1e-7  # |sum of area-weighted facet normals| / total area of a valid hull
_PLANE_TOL = 1e-6    # points this close to a facet plane define it (refit)
_DEDUP_DECIMALS = 12


def _prepare(p, n, mu, c, rho, m, tangents, normal_forces):
    """``(W (k*m, 6), rho [m], k, reason)``; k counts contacts with positive normal force."""
    if mu < 0:
        raise ValueError(f"friction coefficient must be >= 0, got {mu}")
    if int(m) != m or m < 3:
        raise ValueError(f"need m >= 3 friction-cone edges, got {m}")
    p, n = np.atleast_2d(np.asarray(p, float)), np.atleast_2d(np.asarray(n, float))
    c = np.asarray(c, float).reshape(3)
    t = None if tangents is None else np.atleast_2d(np.asarray(tangents, float))
    fz = None if normal_forces is None else np.asarray(normal_forces, float).reshape(-1)
    if (p.shape != n.shape or p.shape[1:] != (3,) or (t is not None and t.shape != p.shape)
            or (fz is not None and len(fz) != len(p))):
        raise ValueError("p, n (and tangents) must be (n, 3), normal_forces (n,)")
    none = np.zeros((0, 6))
    if not all(np.all(np.isfinite(a)) for a in [p, n, c, mu, t, fz, rho] if a is not None):
        return none, math.nan, len(p), "non-finite input (NaN or inf)"
    if fz is not None:
        p, n, t, fz = p[fz > 0], n[fz > 0], None if t is None else t[fz > 0], fz[fz > 0]
    norms = np.linalg.norm(n, axis=1)
    if len(p) == 0 or np.any(norms < 1e-12):
        return none, math.nan, len(p), "no contacts" if len(p) == 0 else "zero-length normal"
    n, r = n / norms[:, None], p - c
    rho = float(np.max(np.linalg.norm(r, axis=1))) if rho is None else float(rho)
    if rho <= 1e-12:
        return none, rho, len(p), f"torque scale rho = {rho:.3g} m is not positive"
    t = np.eye(3)[np.argmin(np.abs(n), axis=1)] if t is None else t
    u = t - np.sum(t * n, axis=1, keepdims=True) * n
    if np.any(np.linalg.norm(u, axis=1) < 1e-9):
        return none, rho, len(p), "tangent parallel to its contact normal"
    u /= np.linalg.norm(u, axis=1, keepdims=True)
    th = 2 * np.pi * np.arange(int(m))[:, None] / int(m)
    f = n[:, None] + mu * (np.cos(th) * u[:, None] + np.sin(th) * np.cross(n, u)[:, None])
    f = f if fz is None else f * fz[:, None, None]
    return np.concatenate([f, np.cross(r[:, None], f) / rho], axis=2).reshape(-1, 6), rho, \
        len(p), None


def primitive_wrenches(p, n, mu, c, rho=None, m=8, *, tangents=None, normal_forces=None):
    """Friction-cone edge wrenches ``[f, (p - c) x f / rho]``: ``(n*m, 6)`` float.

    ``p`` (n, 3) float [m] contact points; ``n`` (n, 3) inward normals (any length > 0);
    ``mu`` friction coefficient; ``c`` (3,) float [m] reference point; ``rho`` torque scale
    [m] (default ``max |p_i - c|``); ``m`` cone edges (>= 3); ``tangents`` optional (n, 3)
    first tangent per contact (fixes the pyramid's orientation); ``normal_forces`` optional
    (n,) normal-force magnitudes that scale each contact's wrenches (weighted variants;
    contacts with force <= 0 are dropped). Row ``i*m + j`` is contact ``i``, edge ``j``.
    Raises ValueError on degenerate input (the quality functions return 0 instead).
    """
    w, _, _, reason = _prepare(p, n, mu, c, rho, m, tangents, normal_forces)
    if reason:
        raise ValueError(reason)
    return w


def _unique(w):
    return np.unique(np.round(w, _DEDUP_DECIMALS), axis=0)


def _rank_reason(w):
    """None if the points ``(k, 6)`` span a 6-D affine hull, else why not."""
    if len(w) < 7:
        return f"only {len(w)} distinct wrenches; a 6-D hull needs at least 7"
    s = np.linalg.svd(w - w.mean(axis=0), compute_uv=False)
    if s[-1] <= RANK_RTOL * max(s[0], 1e-300):
        return (f"wrenches span only {int(np.sum(s > RANK_RTOL * s[0]))} of 6 dimensions "
                "(some wrench direction cannot be resisted)")
    return None


def _valid(w, hull, closed):
    """Qhull's merges can go wrong on these degenerate sets. Require every point inside every
    facet and (``closed``) a closed boundary: area-weighted facet normals sum to 0 (divergence
    theorem). The volume (triangulated facets' cones from the vertex centroid) or None."""
    eq, x0 = hull.equations, w[hull.vertices].mean(axis=0)
    if float(np.max(w @ eq[:, :-1].T + eq[:, -1])) > _HULL_TOL * (1 + float(np.abs(w).max())):
        return None
    if not closed:
        return math.nan
    cones = np.abs(np.linalg.det(w[hull.simplices] - x0)) / math.factorial(6)
    area = 6 * cones / np.maximum(-(eq[:, :-1] @ x0 + eq[:, -1]), 1e-300)
    closure = np.linalg.norm(area @ eq[:, :-1]) / max(float(area.sum()), 1e-300)
    return float(cones.sum()) if closure <= _CLOSURE_TOL else None


def _hull(w, closed=True):
    """``(ConvexHull or None, volume, reason)`` of the points ``(k, 6)``, validated, else
    retried (Q12/Q14: each contact's cone edges form a coplanar ring in 6-D; QJ: joggle)."""
    reason = _rank_reason(w)
    if reason:
        return None, 0.0, reason
    for opts in ("Qt Qx Q12 Q14", "QJ", "Qt Q12"):
        try:
            hull = ConvexHull(w, qhull_options=opts)
        except (QhullError, ValueError) as err:
            reason = f"Qhull failed: {str(err).strip().splitlines()[0]}"
            continue
        vol = _valid(w, hull, closed)
        if vol is not None:
            return hull, vol, None
        reason = f"Qhull ({opts}) returned an invalid hull"
    return None, 0.0, reason


def _facet_distance(w, a, d, tol):
    """Distance of the facet plane ``a.x = d`` refitted (SVD) to the input points within
    ``tol`` of it: exact to rounding even when the hull was joggled (QJ) or merged."""
    on = w[np.abs(w @ a - d) <= tol]
    if len(on) < 6:
        return d
    centre = on.mean(axis=0)
    sv, vt = np.linalg.svd(on - centre)[1:]
    a2 = vt[-1] * (1.0 if vt[-1] @ a > 0 else -1.0)
    d2 = float(a2 @ centre)
    ok = sv[4] > tol and sv[-1] < 1e-3 * tol and np.max(w @ a2) <= d2 + 1e-3 * tol
    return d2 if ok and abs(d2 - d) <= tol else d


def _epsilon(w):
    """``(epsilon >= 0, hull volume, reason)`` of the hull of the points ``(k, 6)``."""
    w = _unique(w)
    hull, vol, reason = _hull(w)
    if hull is None:
        return 0.0, 0.0, reason
    dist = -hull.equations[:, -1]
    tol = _PLANE_TOL * (1.0 + float(np.abs(w).max()))
    near = np.flatnonzero(dist <= dist.min() + tol)
    signed = min(_facet_distance(w, hull.equations[i, :-1], dist[i], tol) for i in near)
    if signed <= 0:
        return 0.0, vol, f"origin not strictly inside the wrench hull (facet distance {signed:.3g})"
    return signed, vol, None


def _walk(per, zero_force, n_directions, seed, n_starts):
    """Min over unit ``d`` of ``h(d) = sum_i max_j d.x_ij``, the support function of the
    Minkowski sum of the point sets ``per`` (k, q, 6): seeded random directions, then from the
    ``n_starts`` best a facet walk: LP ``max t`` s.t. ``t d`` in the sum; its equality duals are
    the normal ``a`` of the facet the ray leaves through; ``d <- a`` while ``h(a)`` drops."""
    k = per.shape[0]
    wl = (per[:, 1:] if zero_force else per).reshape(-1, 6)  # the LP needs no zero vertex
    d0 = np.random.default_rng(seed).normal(size=(n_directions, 6))
    d0 /= np.linalg.norm(d0, axis=1, keepdims=True)

    def h(d):
        return np.einsum("fk,cjk->fcj", d, per).max(axis=2).sum(axis=1)

    dots = np.einsum("fk,cjk->fcj", d0, per)
    h0, cell = dots.max(axis=2).sum(axis=1), dots.argmax(axis=2)  # cell: linear piece of h
    order = np.argsort(h0)
    starts = order[np.sort(np.unique(cell[order], axis=0, return_index=True)[1])][:n_starts]
    best, q = float(h0.min()), len(wl) // k
    cost = np.r_[-1.0, np.zeros(len(wl))]
    groups = np.hstack([np.zeros((k, 1)), np.kron(np.eye(k), np.ones((1, q)))])
    bounds = [(None, None)] + [(0, None)] * len(wl)
    for s in starts:                 # the best directions, one per linear piece of h
        d, hd = d0[s], h0[s]
        for _ in range(_WALK_STEPS):
            a_eq = np.hstack([d[:, None], -wl.T])
            if zero_force:       # sum_j lambda_ij <= 1 per contact
                res = linprog(cost, groups, np.ones(k), a_eq, np.zeros(6), bounds, "highs")
            else:                # == 1: every contact pushes with unit normal force
                res = linprog(cost, A_eq=np.vstack([a_eq, groups]), b_eq=np.r_[np.zeros(6),
                              np.ones(k)], bounds=bounds, method="highs")
            a = None if res.status != 0 else np.asarray(res.eqlin.marginals[:6], float)
            if a is None or not np.linalg.norm(a) > 0:
                break
            a = a / np.linalg.norm(a) * (1.0 if a @ d >= 0 else -1.0)
            ha = float(h(a[None])[0])
            best = min(best, ha)
            if ha >= hd - 1e-15:
                break
            d, hd = a, ha
    return best


def _linf(w, k, m, zero_force=True, method="auto", seed=LINF_SEED):
    """``(epsilon, exact, reason)`` of the L-inf space; ``w`` is (k*m, 6)."""
    if method not in ("auto", "exact", "walk"):
        raise ValueError(f"method must be 'auto', 'exact' or 'walk', got {method!r}")
    per = w.reshape(k, m, 6)
    per = np.concatenate([np.zeros((k, 1, 6)), per], axis=1) if zero_force else per
    sets = [_unique(si) for si in per]
    if method == "exact" or (method == "auto" and
                             math.prod(len(si) for si in sets) <= LINF_EXACT_MAX_POINTS):
        s = np.zeros((1, 6))
        for si in sets:          # Minkowski sum, pruned to its hull vertices (stays exact)
            s = _unique((s[:, None] + si[None]).reshape(-1, 6))
            hull = _hull(s, closed=False)[0]
            s = s if hull is None else s[hull.vertices]
        eps, _, reason = _epsilon(s)
        return eps, True, reason
    best = _walk(per, zero_force, LINF_DIRECTIONS, seed, LINF_STARTS)
    if best <= 0:
        return 0.0, False, f"origin not inside the L-inf wrench space (support {best:.3g})"
    return best, False, None


def ferrari_canny_l1(p, n, mu, c, rho=None, m=8, *, tangents=None, normal_forces=None):
    """L1 Ferrari-Canny epsilon (float >= 0, per unit normal force); arguments as
    :func:`primitive_wrenches`. 0 when degenerate or not force closure."""
    w, _, _, reason = _prepare(p, n, mu, c, rho, m, tangents, normal_forces)
    return 0.0 if reason else _epsilon(w)[0]


def gws_volume(p, n, mu, c, rho=None, m=8, *, tangents=None, normal_forces=None):
    """6-D volume of the L1 wrench hull (float, dimensionless); 0 when degenerate."""
    w, _, _, reason = _prepare(p, n, mu, c, rho, m, tangents, normal_forces)
    return 0.0 if reason else _epsilon(w)[1]


def ferrari_canny_linf(p, n, mu, c, rho=None, m=8, *, tangents=None, normal_forces=None,
                       zero_force=True, method="auto", seed=LINF_SEED):
    """L-infinity Ferrari-Canny epsilon (float >= 0): each contact's normal force <= 1.

    The space is the Minkowski sum over contacts of ``S_i = {0, w_i1..w_im}`` (default
    ``zero_force``: each normal force anywhere in [0, 1]; then ``eps_l1 <= eps_linf <=
    n eps_l1``) or of ``{w_i1..w_im}`` (``zero_force=False``: Ferrari & Canny's literal one
    edge per contact, i.e. every contact pushes with unit normal force). ``method="exact"``:
    Qhull of the sum, built contact by contact and pruned to hull vertices (cost grows like
    ``prod |S_i|``: ~1 s at 700). ``"walk"`` (approximation): minimum of the support function
    over :data:`LINF_DIRECTIONS` random unit directions (``seed``), refined by facet walks of
    ray-shooting LPs from the :data:`LINF_STARTS` best. Each value it reports is the distance
    of a supporting hyperplane, so the result is an upper bound, exact once a walk reaches the
    nearest facet (as in every test against "exact"). ``"auto"``: exact iff ``prod |S_i| <=
    LINF_EXACT_MAX_POINTS``, else walk.
    """
    w, _, k, reason = _prepare(p, n, mu, c, rho, m, tangents, normal_forces)
    if reason or (zero_force and _epsilon(w)[0] <= 0):  # same interior test as L1
        return 0.0
    return _linf(w, k, int(m), zero_force, method, seed)[0]


def force_closure(p, n, mu, c, rho=None, m=8, *, tangents=None, normal_forces=None):
    """True iff the L1 epsilon exceeds :data:`FORCE_CLOSURE_TOL`."""
    return ferrari_canny_l1(p, n, mu, c, rho, m, tangents=tangents,
                            normal_forces=normal_forces) > FORCE_CLOSURE_TOL


@dataclass(frozen=True)
class GraspQuality:
    """Quality of one grasp: epsilons and volume per unit normal force, ``rho`` [m]."""

    epsilon_l1: float
    epsilon_linf: float
    volume_l1: float
    force_closure: bool
    n_contacts: int
    rho: float
    reason: str | None = None      # why the values are 0 (degenerate / not force closure)
    linf_exact: bool = True        # False: epsilon_linf is the facet-walk approximation

    def to_dict(self) -> dict:
        """JSON-ready dict (non-finite floats become None)."""
        return {k: None if isinstance(v, float) and not math.isfinite(v) else v
                for k, v in asdict(self).items()}


def grasp_quality(p, n, mu, c, rho=None, m=8, *, tangents=None, normal_forces=None,
                  linf=True, seed=LINF_SEED) -> GraspQuality:
    """All metrics for one grasp (arguments as :func:`primitive_wrenches`; L-inf ``"auto"``,
    skipped with ``linf=False``: ``epsilon_linf`` NaN). Never raises on degenerate geometry:
    values 0 and a ``reason``."""
    w, rho_used, k, reason = _prepare(p, n, mu, c, rho, m, tangents, normal_forces)
    if reason:
        return GraspQuality(0.0, 0.0, 0.0, False, k, rho_used, reason)
    eps1, vol, reason = _epsilon(w)
    if not linf:
        epsinf, exact = math.nan, False
    else:  # the zero-force L-inf space has the origin inside iff the L1 hull does
        epsinf, exact = _linf(w, k, int(m), seed=seed)[:2] if eps1 > 0 else (0.0, True)
    return GraspQuality(eps1, epsinf, vol, eps1 > FORCE_CLOSURE_TOL, k, rho_used, reason,
                        exact)


class MergedContacts(NamedTuple):
    """``points`` (k, 3) [m], unit inward ``normals`` (k, 3), ``forces`` (k,) [N] summed per
    contact (None if none given), ``counts`` (k,) int raw points merged into each."""

    points: np.ndarray
    normals: np.ndarray
    forces: np.ndarray | None
    counts: np.ndarray


def contacts_from_points(points, normals, dedupe_radius_m=1e-3, *, forces=None,
                         max_normal_angle_deg=30.0) -> MergedContacts:
    """Merge near-duplicate contacts (PyBullet reports several points per contact patch).

    ``points`` (k, 3) [m], ``normals`` (k, 3) inward, optional ``forces`` (k,) [N]. Complete-
    linkage clustering: any two points merged into one contact lie within ``dedupe_radius_m``
    [m] with normals within ``max_normal_angle_deg``. Each contact keeps the mean position and
    renormalised mean normal (force-weighted when all forces are > 0: centre of pressure).
    Rows with non-finite values or zero normals are dropped; order of first occurrence.
    """
    p, nr = np.asarray(points, float).reshape(-1, 3), np.asarray(normals, float).reshape(-1, 3)
    f = None if forces is None else np.asarray(forces, float).reshape(-1)
    if len(nr) != len(p) or (f is not None and len(f) != len(p)):
        raise ValueError("points, normals and forces must have the same length")
    norms = np.linalg.norm(nr, axis=1)
    ok = np.all(np.isfinite(p), axis=1) & np.isfinite(norms) & (norms > 1e-12)
    ok &= True if f is None else np.isfinite(f)
    p, nr, f = p[ok], nr[ok] / norms[ok, None], None if f is None else f[ok]
    if len(p) <= 1:
        return MergedContacts(p, nr, f, np.ones(len(p), int))
    dist = np.linalg.norm(p[:, None] - p[None], axis=2) / max(dedupe_radius_m, 1e-300)
    ang = np.degrees(np.arccos(np.clip(nr @ nr.T, -1, 1))) / max(max_normal_angle_deg, 1e-9)
    d = np.maximum(dist, ang)[np.triu_indices(len(p), 1)]
    labels = fcluster(linkage(d, "complete"), 1.0, "distance")
    _, first = np.unique(labels, return_index=True)
    wt = f if f is not None and np.all(f > 0) else np.ones(len(p))
    sel = [labels == lab for lab in labels[np.sort(first)]]
    nn = np.array([np.average(nr[s], axis=0, weights=wt[s]) for s in sel])
    return MergedContacts(np.array([np.average(p[s], axis=0, weights=wt[s]) for s in sel]),
                          nn / np.linalg.norm(nn, axis=1, keepdims=True),
                          None if f is None else np.array([f[s].sum() for s in sel]),
                          np.array([int(s.sum()) for s in sel]))
