r"""Design search for the thumb's CMC mount and abduction axis, with opposition as objective.

The paper gives the thumb's mechanism (a CMC abduction servo through a planar four-bar, then
three worm-driven flexion joints) but not where its base sits in the palm or which way its
abduction axis points. Those two choices decide whether the thumb pad can face a finger pad,
which is what a pad grasp needs: a two-contact pinch holds by friction only when the contact
line lies inside both friction cones (Nguyen 1988). So the search maximises the pinch margin
``atan(mu) - max(angle(line, n_thumb), angle(line, -n_finger))`` of the best pad-to-pad pinch
(the same quantity as :mod:`dexgrasp.analysis.opposition`, here without link-link collisions
except the thumb against the palm box, so that one design costs about a second).

Parametrisation (palm frame, :class:`ThumbDesign`):

- ``cmc_mm``: the CMC centre (the thumb base frame's origin);
- the thumb's *rest* pose, at the adducted end of the abduction stroke (the servo at its
  minimum, the flexion joints at zero): its long axis ``z`` leans ``rest_radial_deg`` from
  the palm's +z towards +y and ``rest_palmar_deg`` towards +x, and its flexion direction
  (the base frame's +x) is the ulnar direction (-y) orthogonalised to ``z``, rolled by
  ``flex_roll_deg`` about ``z`` towards palmar;
- the abduction axis, fixed in the palm: polar angle ``axis_polar_deg`` from +z and azimuth
  ``axis_azimuth_deg`` from +x about +z.

The mount rotation follows: ``R_mount = Rot(a, -q_lo) R_rest``, with ``q_lo`` the CMC
abduction at the servo minimum, so that abducting by ``q_lo`` gives the rest pose; the axis in
the base frame is ``R_mount^T a`` (what ``thumb.cmc_abd_axis`` in the hand file holds).

Cost (lower is better)::

    J = - sum_f w_f sum_g min(margin_fg, 20 deg)
        + 3e4 * palm penetration of the rest pose [m]
        + 1e4 * max(0, y_max - 50 mm) + 1e4 * max(0, x_max - 34 mm)   (rest pose, with the
                                              link radius: the paper's 88 x 55 mm envelope)

over fingers index, middle, ring (weights 2, 1.5, 1) and gaps 5, 25 and 45 mm; each pinch is
bounded least squares over the thumb's four and the finger's three actuators (the other
fingers curled) from the previous gap's solution and ``n_starts`` seeded starts, with the
thumb's link axis points (radius 8.5 mm) kept out of the palm box by a penalty residual.
``scipy.optimize.differential_evolution`` (seeded, deferred updating, so ``workers`` does not
change the result) searches the eight parameters within :data:`BOUNDS`.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, replace

import numpy as np
from scipy.optimize import differential_evolution, least_squares

from dexgrasp.hand.names import ACTUATOR_NAMES

__all__ = ["ThumbDesign", "BOUNDS", "thumb_mount", "design_spec", "evaluate_design",
           "search_thumb_mount"]

#: search bounds: cmc x, y, z [mm], rest radial, rest palmar, flexion roll, axis polar,
#: axis azimuth [deg]
BOUNDS = ((18.0, 30.0), (20.0, 42.0), (5.0, 45.0), (-10.0, 40.0), (-10.0, 30.0),
          (-90.0, 90.0), (0.0, 180.0), (-180.0, 180.0))
FINGER_WEIGHTS = {"index": 2.0, "middle": 1.5, "ring": 1.0}
GAPS_M = (0.005, 0.025, 0.045)
MARGIN_CAP_DEG = 20.0
LINK_RADIUS_M = 0.0085
REST_Y_MAX_M = 0.050       # palm half-width 38 mm + 12: the paper's 88 mm width
REST_X_MAX_M = 0.034       # palmar face 17 mm + 17: the paper's 55 mm depth
_FD = 1e-6


@dataclass(frozen=True)
class ThumbDesign:
    """See the module docstring; lengths [mm], angles [deg]."""

    cmc_mm: tuple[float, float, float]
    rest_radial_deg: float
    rest_palmar_deg: float
    flex_roll_deg: float
    axis_polar_deg: float
    axis_azimuth_deg: float

    @classmethod
    def from_vector(cls, v) -> ThumbDesign:
        v = [float(x) for x in v]
        return cls(tuple(v[:3]), *v[3:])  # type: ignore[arg-type]

    def vector(self) -> list[float]:
        return [*self.cmc_mm, self.rest_radial_deg, self.rest_palmar_deg, self.flex_roll_deg,
                self.axis_polar_deg, self.axis_azimuth_deg]


def _unit(v) -> np.ndarray:
    v = np.asarray(v, float)
    return v / np.linalg.norm(v)


def _rpy(R) -> tuple[float, float, float]:
    """URDF roll-pitch-yaw [rad] of ``R = Rz Ry Rx``."""
    p = -np.arcsin(np.clip(R[2, 0], -1.0, 1.0))
    return float(np.arctan2(R[2, 1], R[2, 2])), float(p), float(np.arctan2(R[1, 0], R[0, 0]))


def thumb_mount(d: ThumbDesign, q_lo: float):
    """``(xyz [mm], rpy [deg], abduction axis in the base frame)`` of design ``d``; ``q_lo``
    [rad] is the CMC abduction at the servo minimum."""
    from dexgrasp.kinematics.chain import _axis_angle
    b, e, g = np.radians([d.rest_radial_deg, d.rest_palmar_deg, d.flex_roll_deg])
    z = _unit([np.sin(e), np.cos(e) * np.sin(b), np.cos(e) * np.cos(b)])
    u1 = _unit(np.array([0.0, -1.0, 0.0]) - z * (-z[1]))
    u2 = np.cross(z, u1)
    x = np.cos(g) * u1 + np.sin(g) * u2
    R_rest = np.stack([x, np.cross(z, x), z], axis=1)
    th, ph = np.radians([d.axis_polar_deg, d.axis_azimuth_deg])
    a = np.array([np.sin(th) * np.cos(ph), np.sin(th) * np.sin(ph), np.cos(th)])
    R_m = _axis_angle(a, np.array(-q_lo)) @ R_rest
    return tuple(d.cmc_mm), tuple(np.degrees(_rpy(R_m))), R_m.T @ a


def design_spec(spec, d: ThumbDesign, q_lo: float):
    """``spec`` with the thumb mount and CMC abduction axis of design ``d``."""
    from dexgrasp.hand.spec import Mount
    xyz, rpy, a_b = thumb_mount(d, q_lo)
    mounts = dict(spec.mounts)
    mounts["thumb"] = Mount(tuple(v * 1e-3 for v in xyz), tuple(np.radians(rpy)))
    return replace(spec, mounts=mounts, thumb_cmc_abd_axis=tuple(a_b))


class _Problem:
    """The cost of a design, for one base hand (its kinematics built once)."""

    def __init__(self, kin=None, *, n_starts: int = 2, seed: int = 1):
        from dexgrasp.kinematics import HandKinematics
        self.kin = kin or HandKinematics.default()
        self.lo, self.hi = self.kin.actuator_limits.lo, self.kin.actuator_limits.hi
        self.span = self.hi - self.lo
        self.q_lo = float(self.kin.joint_limits.lo[self.kin.joint_index("thumb_cmc_abd")])
        self.n_starts, self.seed = n_starts, seed
        p = self.kin.spec.palm
        x0 = -p.thickness / 2 - p.dorsal_offset
        self.palm = np.array([[x0, x0 + p.thickness], [-p.width / 2, p.width / 2],
                              [0.0, p.length]])
        self.lengths = self.kin.spec.thumb.lengths
        self.cone = float(np.degrees(np.arctan(self._mu())))

    @staticmethod
    def _mu() -> float:
        from dexgrasp.sim.world import WorldConfig
        return WorldConfig().friction

    def box_pen(self, P):
        lo, hi = self.palm[:, 0] - LINK_RADIUS_M, self.palm[:, 1] + LINK_RADIUS_M
        return np.clip(np.minimum(P - lo, hi - P).min(axis=-1), 0.0, None)

    def thumb_points(self, poses):
        pts = []
        L = self.lengths
        for link, Lk, ts in (("thumb_metacarpal", L[0], (0.6, 1.0)),
                             ("thumb_proximal", L[1], (0.0, 0.5, 1.0)),
                             ("thumb_distal", L[2], (0.0, 0.5, 0.9))):
            T = poses[link]
            for t in ts:
                pts.append(T[:, :3, 3] + T[:, :3, 2] * (t * Lk))
        return np.stack(pts, axis=1)

    def pinch(self, chain, finger, gap, rng, warm=()):
        """Best pinch ``(worst angle + penalties, u, thumb angle, finger angle, gap, pen)``."""
        idx = np.array([i for i, n in enumerate(ACTUATOR_NAMES)
                        if n.startswith(("thumb_", finger + "_"))])
        rest = np.zeros(16)
        for i, n in enumerate(ACTUATOR_NAMES):
            if n.endswith(("_mcp", "_pip")) and not n.startswith(("thumb_", finger + "_")):
                rest[i] = self.hi[i]

        def poses(U):
            A = np.broadcast_to(rest, (len(U), 16)).copy()
            A[:, idx] = self.lo[idx] + self.span[idx] * np.clip(U, 0, 1)
            return chain.forward(self.kin.actuators_to_joints(A, check=False))

        def resid(P):
            Tt, Tf = P["thumb_tip"], P[f"{finger}_tip"]
            v = Tf[:, :3, 3] - Tt[:, :3, 3]
            L = np.linalg.norm(v, axis=1)
            e = v / np.maximum(L, 1e-12)[:, None]
            pen = self.box_pen(self.thumb_points(P)).sum(axis=1)
            return np.stack([(L - gap) * 3e3, 1 - np.sum(e * Tt[:, :3, 0], 1),
                             1 + np.sum(e * Tf[:, :3, 0], 1), pen * 300], 1)

        def f(u):
            return resid(poses(u[None]))[0]

        def jac(u):
            h = np.where(u > 1 - 2 * _FD, -_FD, _FD)
            R = resid(poses(u[None] + np.vstack([np.zeros(len(u)), np.diag(h)])))
            return ((R[1:] - R[0]) / h[:, None]).T

        best = None
        for u0 in list(warm) + [rng.random(len(idx)) for _ in range(self.n_starts)]:
            u = least_squares(f, u0, jac=jac, bounds=(0, 1), max_nfev=60).x
            P = poses(u[None])
            Tt, Tf = P["thumb_tip"][0], P[f"{finger}_tip"][0]
            v = Tf[:3, 3] - Tt[:3, 3]
            L = np.linalg.norm(v)
            e = v / L
            at = np.degrees(np.arccos(np.clip(e @ Tt[:3, 0], -1, 1)))
            af = np.degrees(np.arccos(np.clip(-e @ Tf[:3, 0], -1, 1)))
            pen = self.box_pen(self.thumb_points(P)).sum()
            worst = max(at, af) + 90 * abs(L - gap) / gap + pen * 1e4
            if best is None or worst < best[0]:
                best = (worst, u, at, af, L, pen)
        return best

    def cost(self, v, detail: bool = False):
        from dexgrasp.kinematics.chain import HandChain
        d = ThumbDesign.from_vector(v)
        chain = HandChain(design_spec(self.kin.spec, d, self.q_lo))
        rng = np.random.default_rng(self.seed)
        a = np.zeros(16)
        a[ACTUATOR_NAMES.index("thumb_abd")] = self.lo[ACTUATOR_NAMES.index("thumb_abd")]
        P0 = chain.forward(self.kin.actuators_to_joints(a[None], check=False))
        tp = self.thumb_points(P0)
        pen = float(self.box_pen(tp).sum())
        ymax = float(tp[0, :, 1].max() + LINK_RADIUS_M)
        xmax = float(tp[0, :, 0].max() + LINK_RADIUS_M)
        cost, rows = 0.0, []
        for f, w in FINGER_WEIGHTS.items():
            warm = []
            for g in GAPS_M:
                b = self.pinch(chain, f, g, rng, warm)
                warm = [b[1]]
                cost -= w * min(self.cone - b[0], MARGIN_CAP_DEG)
                rows.append({"finger": f, "gap_mm": round(g * 1e3, 1),
                             "margin_deg": round(float(self.cone - max(b[2], b[3])), 2),
                             "achieved_gap_mm": round(float(b[4] * 1e3), 2)})
        cost += 3e4 * pen + 1e4 * max(0.0, ymax - REST_Y_MAX_M) + \
            1e4 * max(0.0, xmax - REST_X_MAX_M)
        if detail:
            return float(cost), {"pinches": rows, "rest_palm_penetration_mm": pen * 1e3,
                                 "rest_y_max_mm": ymax * 1e3, "rest_x_max_mm": xmax * 1e3}
        return float(cost)

    def __call__(self, v):
        try:
            return self.cost(v)
        except (ValueError, np.linalg.LinAlgError):   # a degenerate design
            return 1e3


def evaluate_design(d: ThumbDesign, kin=None, *, n_starts: int = 2, seed: int = 1) -> dict:
    """The cost of design ``d`` and its pinch margins (module docstring)."""
    prob = _Problem(kin, n_starts=n_starts, seed=seed)
    cost, info = prob.cost(d.vector(), detail=True)
    xyz, rpy, a_b = thumb_mount(d, prob.q_lo)
    return {"design": asdict(d), "cost": cost, **info,
            "mount": {"xyz_mm": [round(v, 2) for v in xyz],
                      "rpy_deg": [round(float(v), 3) for v in rpy]},
            "cmc_abd_axis": [round(float(v), 5) for v in a_b]}


def search_thumb_mount(*, seed: int = 4, maxiter: int = 12, popsize: int = 10,
                       workers: int = 1, log=None) -> dict:
    """Differential evolution over :data:`BOUNDS` (module docstring); deterministic for a
    seed. Returns :func:`evaluate_design` of the best design plus the search settings."""
    prob = _Problem()

    def cb(xk, convergence=None):
        if log:
            log(f"best so far {prob(xk):.2f}: {[round(float(v), 2) for v in xk]}")

    r = differential_evolution(prob, BOUNDS, seed=seed, popsize=popsize, maxiter=maxiter,
                               workers=workers, updating="deferred", polish=False, tol=1e-6,
                               callback=cb)
    out = evaluate_design(ThumbDesign.from_vector(r.x))
    out["search"] = {"seed": seed, "maxiter": maxiter, "popsize": popsize,
                     "evaluations": int(r.nfev), "best_cost": float(r.fun)}
    return out
