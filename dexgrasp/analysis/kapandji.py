"""The Kapandji opposition test, done kinematically on the model.

Kapandji (1986), "Clinical test of apposition and counter-apposition of the thumb", Ann. Chir.
Main 5(1):67-73: the thumb tip touches, in order, 1 the radial (lateral) side of the index's
second (middle) phalanx, 2 the radial side of its third (distal) phalanx, 3-6 the tips of the
index, middle, ring and little fingers, then slides proximally along the palmar side of the
little finger: 7 its DIP crease, 8 its PIP crease, 9 its base (proximal digital) crease, and
10 the distal palmar crease. The score is the highest location reached with every lower one
reached.

Model. Each location is a point on a link's collision surface (link frame) with the outward
normal there, found by casting a ray from inside the link (:data:`TARGETS`). The thumb's pad
point is the ``thumb_tip`` frame origin (on the pad surface). For each location the whole
16-actuator space (within limits; the couplings follow through ``actuators_to_joints``) is
searched for the configuration minimising ``|pad - target|^2 + W * sum(penetration^2)`` over
every non-adjacent link pair (FCL signed distances; analytic witness-point gradients):
bounded L-BFGS-B from seeded multi-starts (the previous location's solution first, as the
thumb slides from one location to the next, then mid-range, then random). A location is
*reached* when the pad-target distance is <= ``tol_mm`` (default 5 mm) and no non-adjacent
pair -- including the contact pair thumb_distal vs the target link -- penetrates more than
:data:`MAX_PENETRATION_M` (1 mm, about the facet error of the meshes). Deterministic for a seed.

Locations 9 and 10 in this model: the little finger's MCP sits 15 mm inside the palm box, so its
base crease is placed where the proximal phalanx leaves the palm (+4 mm); the distal palmar
crease is on the palm's palmar face midway between the ring and little MCPs, 10 mm proximal.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from scipy.optimize import minimize

from dexgrasp.hand.names import ACTUATOR_NAMES, LONG_FINGERS

__all__ = ["KapandjiTarget", "LocationResult", "KapandjiResult", "TARGETS", "kapandji_targets",
           "kapandji_test", "MAX_PENETRATION_M", "DEFAULT_TOL_MM", "PENALTY_WEIGHT"]

#: reach tolerance between the thumb pad point and the target point [mm]
DEFAULT_TOL_MM = 5.0
#: largest penetration accepted between any two non-adjacent links, contact pair included [m]
MAX_PENETRATION_M = 1.0e-3
#: weight of the squared penetration [mm^2] against the squared pad-target distance [mm^2]
PENALTY_WEIGHT = 100.0
#: crease targets sit this far proximal of the joint axis, where the palmar face is flat [m]
CREASE_OFFSET_M = 4.0e-3
#: distal palmar crease: this far proximal of the mean ring/little MCP height [m]
PALMAR_CREASE_OFFSET_M = 10.0e-3

_N_STARTS = 5
_FD_STEP = 1e-6          # finite-difference step in normalised actuator units
_CUTOFF_M = 0.0          # broad-phase margin: only overlapping bounding boxes can penetrate
_IDLE_WEIGHT = 0.1       # [mm^2] per unit of normalised travel of an uninvolved digit
#: solving order: the pads first (pulp-to-pulp is the easiest start), the index's radial side
#: warm-started from the index pad, then along the little finger to the palm
_ORDER = (3, 2, 1, 4, 5, 6, 7, 8, 9, 10)


@dataclass(frozen=True)
class KapandjiTarget:
    """A Kapandji location: ``point`` [m] on ``link``'s surface and unit outward ``normal``,
    both in the link frame."""

    index: int
    name: str
    link: str
    point: np.ndarray
    normal: np.ndarray


# (index, name, link, ray origin in the link frame [m] = f(spec), ray direction)
def _z_mcp_exit(spec):
    return spec.palm.length - spec.mounts["little"].xyz[2] + CREASE_OFFSET_M


def _palm_crease(spec):
    r, li = spec.mounts["ring"].xyz, spec.mounts["little"].xyz
    return (-spec.palm.dorsal_offset, 0.5 * (r[1] + li[1]),
            0.5 * (r[2] + li[2]) - PALMAR_CREASE_OFFSET_M)


_RADIAL, _PALMAR = (0.0, 1.0, 0.0), (1.0, 0.0, 0.0)
TARGETS = (
    (1, "index middle phalanx, radial side", "index_middle",
     lambda s: (0.0, 0.0, s.finger.lengths[1] / 2), _RADIAL),
    (2, "index distal phalanx, radial side", "index_distal",
     lambda s: (0.0, 0.0, 0.4 * s.finger.lengths[2]), _RADIAL),
    *((i, f"{f} tip (pad)", f"{f}_distal",
       lambda s: (0.0, 0.0, s.finger.lengths[2] - s.finger.pad_depth), _PALMAR)
      for i, f in ((3, "index"), (4, "middle"), (5, "ring"), (6, "little"))),
    (7, "little DIP crease", "little_middle",
     lambda s: (0.0, 0.0, s.finger.lengths[1] - CREASE_OFFSET_M), _PALMAR),
    (8, "little PIP crease", "little_proximal",
     lambda s: (0.0, 0.0, s.finger.lengths[0] - CREASE_OFFSET_M), _PALMAR),
    (9, "little base crease", "little_proximal", lambda s: (0.0, 0.0, _z_mcp_exit(s)), _PALMAR),
    (10, "distal palmar crease", "palm", _palm_crease, _PALMAR),
)


def _ray_exit(mesh, origin, direction):
    """Exit point and face normal of the ray ``origin + t d`` from inside a convex ``mesh``."""
    n = np.asarray(mesh.face_normals)
    d_face = np.einsum("ij,ij->i", n, np.asarray(mesh.triangles)[:, 0])
    nv = n @ direction
    with np.errstate(divide="ignore", invalid="ignore"):
        t = np.where(nv > 1e-12, (d_face - n @ origin) / nv, np.inf)
    k = int(np.argmin(t))
    if not np.isfinite(t[k]) or t[k] < 0:
        raise ValueError("the target ray origin is not inside the link body")
    return origin + t[k] * direction, n[k] / np.linalg.norm(n[k])


def kapandji_targets(spec, meshes) -> tuple[KapandjiTarget, ...]:
    """The ten locations on ``meshes`` (``{link: convex trimesh}`` in link frames [m])."""
    out = []
    for i, name, link, origin, direction in TARGETS:
        d = np.asarray(direction, dtype=float)
        p, n = _ray_exit(meshes[link], np.asarray(origin(spec), dtype=float), d)
        out.append(KapandjiTarget(i, name, link, p, n))
    return tuple(out)


@dataclass(frozen=True)
class LocationResult:
    """One location's configuration (the first start that reached it, else the closest one):
    pad-target ``distance_mm``, whether it is ``reached``, the ``actuators_deg``, and the
    non-adjacent ``self_collision`` pairs ``[(link_a, link_b, depth [m])]`` at it
    (``contact_depth_mm``: thumb_distal vs the target link)."""

    index: int
    name: str
    link: str
    distance_mm: float
    reached: bool
    actuators_deg: dict[str, float]
    self_collision: tuple = ()
    max_penetration_mm: float = 0.0
    contact_depth_mm: float = 0.0


@dataclass(frozen=True)
class KapandjiResult:
    score: int
    tolerance_mm: float
    seed: int
    locations: tuple[LocationResult, ...] = field(default_factory=tuple)

    def to_dict(self) -> dict:
        """JSON-ready summary: ``{score, tolerance_mm, locations: [{index, name,
        distance_mm, reached}]}``."""
        return {"score": self.score, "tolerance_mm": self.tolerance_mm,
                "locations": [{"index": r.index, "name": r.name,
                               "distance_mm": round(r.distance_mm, 3), "reached": r.reached}
                              for r in self.locations]}


class _Problem:
    """Objective of one location in normalised actuator units ``u`` in [0, 1]^16."""

    def __init__(self, kin, hc, target: KapandjiTarget):
        self.kin, self.hc, self.t = kin, hc, target
        self.lo, self.span = kin.actuator_limits.lo, kin.actuator_limits.hi - \
            kin.actuator_limits.lo
        self.u_open = _u_open(kin)
        finger = _finger(target)
        #: the digits not involved (neither thumb nor the target's finger) pay a tiny cost
        #: for leaving the open pose, so they only move when that clears a collision
        self.idle = np.array([not a.startswith(("thumb_", finger + "_"))
                              for a in ACTUATOR_NAMES], dtype=float) * _IDLE_WEIGHT

    def poses(self, u):
        a = self.lo + self.span * np.clip(u, 0.0, 1.0)
        return self.kin.forward(self.kin.actuators_to_joints(a, check=False))

    def pad_and_target(self, P):
        Tt = P[self.t.link]
        tgt = np.einsum("...ij,j->...i", Tt[..., :3, :3], self.t.point) + Tt[..., :3, 3]
        return P["thumb_tip"][..., :3, 3], tgt

    def __call__(self, u):
        u = np.clip(u, 0.0, 1.0)
        h = np.where(u > 1.0 - 2 * _FD_STEP, -_FD_STEP, _FD_STEP)   # step inwards at a bound
        P = self.poses(u[None, :] + np.vstack([np.zeros(16), np.diag(h)]))
        pad, tgt = self.pad_and_target(P)
        e = (pad - tgt) * 1e3                              # [mm]
        d2 = np.sum(e ** 2, axis=-1)
        du = u - self.u_open
        f = d2[0] + float(self.idle @ du ** 2)
        g = (d2[1:] - d2[0]) / h + 2.0 * self.idle * du
        base = {n: P[n][0] for n in self.hc.links}
        for pd in self.hc.pair_distances(base, cutoff=_CUTOFF_M):
            if pd.distance >= 0.0:
                continue
            pen = -pd.distance * 1e3                      # [mm]
            f += PENALTY_WEIGHT * pen ** 2
            dsd = self._point_motion(P, pd.link_b, pd.point_b) - \
                self._point_motion(P, pd.link_a, pd.point_a)
            g += -2.0 * PENALTY_WEIGHT * pen * (dsd @ pd.direction) * 1e3 / h
        return f, g

    @staticmethod
    def _point_motion(P, link, p):
        """Displacements (16, 3) [m] of the body-fixed point ``p`` under the perturbations."""
        T = P[link]
        local = np.linalg.solve(T[0], np.append(p, 1.0))
        return T[1:, :3, :] @ local - p


def _evaluate(prob: _Problem, u, tol_m):
    P = prob.poses(u)
    pad, tgt = prob.pad_and_target(P)
    dist = float(np.linalg.norm(pad - tgt))
    hits = prob.hc.check({n: P[n] for n in prob.hc.links})
    worst = max((c.depth for c in hits), default=0.0)
    contact = max((c.depth for c in hits if {c.link_a, c.link_b} ==
                   {"thumb_distal", prob.t.link}), default=0.0)
    reached = dist <= tol_m and worst <= MAX_PENETRATION_M
    return dist, reached, tuple(hits), worst, contact


def _u_open(kin) -> np.ndarray:
    """The open pose (every actuator at 0) in normalised units."""
    lo, hi = kin.actuator_limits.lo, kin.actuator_limits.hi
    return np.clip(-lo / (hi - lo), 0.0, 1.0)


def _finger(target: KapandjiTarget) -> str:
    return target.link.split("_")[0]


def _digit(finger: str) -> list[int]:
    return [i for i, a in enumerate(ACTUATOR_NAMES) if a.startswith(finger + "_")]


def _starts(rng, target: KapandjiTarget, n: int, u_open, warm=None) -> np.ndarray:
    """``n`` seeded start points (normalised): the moving digits (thumb and the target's
    finger) mid-range, then random in their ranges, the other digits open. ``warm``: the
    previous location's ``(finger, u)``, tried first with that finger's posture moved to this
    location's finger (the test slides the thumb from one location to the next)."""
    finger = _finger(target)
    moving = np.array([a.startswith(("thumb_", finger + "_")) for a in ACTUATOR_NAMES])
    u = np.tile(u_open, (n, 1))
    u[0, moving] = 0.5
    u[1:, moving] = rng.random((n - 1, int(moving.sum())))
    if warm is not None:
        prev, w = warm[0], np.array(warm[1], dtype=float)
        if prev != finger and finger in LONG_FINGERS and prev in LONG_FINGERS:
            w[_digit(finger)], w[_digit(prev)] = w[_digit(prev)], u_open[_digit(prev)]
        u = np.vstack([w, u[:-1]])
    return u


def _solve(kin, hc, target, rng, tol_m, n_starts, warm=None):
    prob = _Problem(kin, hc, target)
    best = None
    for u0 in _starts(rng, target, n_starts, prob.u_open, warm):
        r = minimize(prob, u0, jac=True, method="L-BFGS-B", bounds=[(0.0, 1.0)] * 16,
                     options={"maxiter": 200, "ftol": 1e-8, "gtol": 1e-5})
        u = np.clip(r.x, 0.0, 1.0)
        dist, reached, hits, worst, contact = _evaluate(prob, u, tol_m)
        # reached first, then the closest; an unreached one pays for its extra penetration
        key = (not reached, dist + 10.0 * max(0.0, worst - MAX_PENETRATION_M))
        if best is None or key < best[0]:
            best = (key, u, dist, reached, hits, worst, contact)
        if reached:              # the first reached configuration ends the search
            break
    _, u, dist, reached, hits, worst, contact = best
    a = prob.lo + prob.span * u
    return LocationResult(
        target.index, target.name, target.link, dist * 1e3, bool(reached),
        {n: float(np.degrees(v)) for n, v in zip(ACTUATOR_NAMES, a, strict=True)},
        hits, worst * 1e3, contact * 1e3), u


def kapandji_test(kin, *, seed: int = 0, tol_mm: float = DEFAULT_TOL_MM, locations=None,
                  n_starts: int = _N_STARTS, collision=None) -> KapandjiResult:
    """Run the Kapandji test on ``kin`` (a :class:`~dexgrasp.kinematics.HandKinematics`).

    ``tol_mm``: reach tolerance pad-target [mm]. ``locations``: subset of 1..10 to evaluate
    (default all; the score then counts only evaluated ones in order). ``collision``: a
    prebuilt :class:`~dexgrasp.collision.HandCollision` for ``kin.spec``.
    """
    from dexgrasp.collision import HandCollision

    hc = HandCollision(kin.spec) if collision is None else collision
    targets = kapandji_targets(kin.spec, hc.meshes)
    wanted = set(range(1, 11) if locations is None else locations)
    results, warm = {}, {}
    for i in _ORDER:
        t = targets[i - 1]
        if i in wanted:
            rng = np.random.default_rng([seed, i])
            start = warm.get(2 if i == 1 else 3 if i in (2, 4) else i - 1)
            results[i], u = _solve(kin, hc, t, rng, tol_mm * 1e-3, n_starts, start)
            warm[i] = (_finger(t), u)
    results = [results[i] for i in sorted(results)]
    score = 0
    for r in results:
        if not r.reached:
            break
        score = r.index
    return KapandjiResult(score, float(tol_mm), seed, tuple(results))
