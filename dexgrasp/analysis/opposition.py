"""Pad-to-pad pinch opposition of the thumb with each finger, against the friction cone.

A two-contact pinch of an object of width ``gap`` between the thumb pad and a finger pad is in
force closure (for forces) exactly when the line joining the two contact points lies inside
both contacts' friction cones (Nguyen 1988, "Constructing force-closure grasps", IJRR 7(3)):
the angle between the contact line and each pad's normal must be below ``atan(mu)``. This
analysis asks, for each finger and gap, how well the model can do at best:

    minimise   max(angle(line, n_thumb), angle(line, -n_finger))
    subject to |p_finger - p_thumb| = gap, actuators within limits,

over the thumb's four and the finger's three actuators, where ``p`` is a digit's
``{digit}_tip`` frame origin (the centre of its pad, on the surface) and ``n`` its +x axis (the
pad normal). The other three fingers are either open (every actuator at 0) or curled out of the
way (MCP and PIP cranks at their limits, abduction 0), whichever gives the better collision-
free pinch, as a person tucks the fingers not in the pinch. Solved by bounded least squares
from seeded multi-starts (and the finger's solutions at the gaps before): every start first
without regard to collisions, then the best four solutions whose non-adjacent links penetrate
again from there, with the penetration (python-fcl) as a penalty residual; a solution whose
non- adjacent links still penetrate more than 1 mm is discarded, except that the thumb-finger
distal pair may touch; when every start collides, the best colliding one is reported with its
collisions. The result's ``margin_deg`` = ``atan(mu)`` - worst angle: positive means a pinch of
that width can hold by friction alone at the pads' centres, negative that no posture of this
hand can (an object pinched there is squeezed out).

Why a hand can fail this (:func:`facing_axes`): each pad normal is perpendicular to its own
digit's last flexion axis (the ``{digit}_tip`` frame's +y), so two pads can face each other
exactly only along ``y_thumb x y_finger`` (when the two axes are not parallel). In the built-in
hand the thumb's CMC abduction axis is the thumb's own long axis and its three flexion axes are
parallel and perpendicular to it, so the thumb's flexion axis stays perpendicular to that
palm-fixed axis (about the palm's +z) in every configuration, as the fingers' flexion axes stay
nearly perpendicular to +z too (their abduction tilts them by at most the abduction angle): the
facing axis is then confined near the palm's +z. Pads facing along +z mean a finger pad turned
to the wrist and a thumb pad turned to the fingertips: a thumb curled 230 deg or more (its
three flexion joints summed; 270 deg to face exactly, of the 275 it has), which collides before
its pad reaches a finger's. An oblique abduction axis (``dexgrasp design thumb-mount``) frees
the facing axis.

Frames: palm frame (``dexgrasp/hand/data/dexlink.yaml``); angles reported in degrees.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass
from typing import NamedTuple

import numpy as np
from scipy.optimize import least_squares

from dexgrasp.hand.names import ACTUATOR_NAMES, LONG_FINGERS

__all__ = ["PinchResult", "OppositionResult", "pinch_opposition", "facing_axes",
           "DEFAULT_GAPS_MM"]

DEFAULT_GAPS_MM = (5.0, 20.0, 40.0)
_N_STARTS = 16
_FD_STEP = 1e-6         # finite-difference step in normalised actuator units
_N_REPAIR = 4          # colliding solutions pushed out of collision, best first
_GAP_WEIGHT = 3.0e3       # residual weight of the gap error [1/m], against unit-less angles
_MAX_PENETRATION_M = 1.0e-3
_PEN_WEIGHT = 300.0       # residual per metre of penetration (1 mm ~ 0.3, an angle of 17 deg)


@dataclass(frozen=True)
class PinchResult:
    finger: str
    gap_mm: float
    achieved_gap_mm: float
    thumb_angle_deg: float     # contact line vs the thumb pad normal
    finger_angle_deg: float    # contact line vs the finger pad normal (reversed)
    worst_angle_deg: float
    margin_deg: float          # atan(mu) - worst angle; > 0 holds by friction
    collision_free: bool
    actuators_deg: dict
    collisions: tuple = ()     # (link_a, link_b, depth_mm) when not collision-free
    others: str = "open"       # the other fingers: "open" or "curled"


@dataclass(frozen=True)
class OppositionResult:
    mu: float
    cone_half_angle_deg: float
    seed: int
    pinches: tuple[PinchResult, ...]

    def to_dict(self) -> dict:
        return {"mu": self.mu, "cone_half_angle_deg": round(self.cone_half_angle_deg, 3),
                "seed": self.seed, "pinches": [asdict(p) for p in self.pinches]}


def _rest(kin, finger, others) -> np.ndarray:
    """Actuators [rad] of the digits not in the pinch: open (0) or curled (flexion cranks at
    their upper limits)."""
    a = np.zeros(len(ACTUATOR_NAMES))
    if others == "curled":
        hi = kin.actuator_limits.hi
        for i, n in enumerate(ACTUATOR_NAMES):
            if n.endswith(("_mcp", "_pip")) and not n.startswith(("thumb_", finger + "_")):
                a[i] = hi[i]
    return a


def _angles(pt, nt, pf, nf):
    v = pf - pt
    L = float(np.linalg.norm(v))
    e = v / max(L, 1e-12)
    at = float(np.degrees(np.arccos(np.clip(e @ nt, -1.0, 1.0))))
    af = float(np.degrees(np.arccos(np.clip(-e @ nf, -1.0, 1.0))))
    return L, at, af


class _Candidate(NamedTuple):
    worst: float        # worst angle [deg], plus a penalty for a missed gap
    gap_m: float
    thumb_deg: float
    finger_deg: float
    a: np.ndarray       # actuators [rad]
    hits: tuple         # (link_a, link_b, depth_mm) beyond the allowance
    u: np.ndarray       # normalised actuators of the pinch's digits


def _solve(kin, hc, finger, gap_m, cone_deg, rng, n_starts, others, warm=()):
    """The best pinch (:class:`PinchResult`) and its normalised actuators ``u``."""
    lo, hi = kin.actuator_limits.lo, kin.actuator_limits.hi
    span = hi - lo
    idx = np.array([i for i, n in enumerate(ACTUATOR_NAMES)
                    if n.startswith(("thumb_", finger + "_"))])
    rest = _rest(kin, finger, others)
    allowed = {frozenset(("thumb_distal", f"{finger}_distal"))}

    def poses(U):
        """Link poses of a batch ``U`` (n, k) of normalised actuators, and the actuators."""
        A = np.broadcast_to(rest, (len(U), len(rest))).copy()
        A[:, idx] = lo[idx] + span[idx] * np.clip(U, 0.0, 1.0)
        return kin.forward(kin.actuators_to_joints(A, check=False)), A

    def geo_res(P):
        """The gap and angle residuals (n, 3) of batched poses ``P``."""
        Tt, Tf = P["thumb_tip"], P[f"{finger}_tip"]
        v = Tf[:, :3, 3] - Tt[:, :3, 3]
        L = np.linalg.norm(v, axis=1)
        e = v / np.maximum(L, 1e-12)[:, None]
        return np.stack([(L - gap_m) * _GAP_WEIGHT, 1.0 - np.sum(e * Tt[:, :3, 0], axis=1),
                         1.0 + np.sum(e * Tf[:, :3, 0], axis=1)], axis=1)

    def collisions(P, k=0):
        """Non-adjacent penetrations of batch entry ``k``, the pinch's own pads excepted."""
        return [c for c in hc.check({n: P[n][k] for n in hc.links})
                if frozenset((c.link_a, c.link_b)) not in allowed]

    def res(u, w_pen):
        P, _ = poses(u[None, :])
        out = geo_res(P)[0]
        if w_pen:   # penetration beyond half the allowance, as a penalty residual
            pen = sum(max(0.0, c.depth - _MAX_PENETRATION_M / 2) for c in collisions(P))
            out = np.append(out, w_pen * pen)
        return out

    def geo_jac(u, w_pen):
        """Forward-difference Jacobian of the collision-free residuals, one batched FK."""
        h = np.where(u > 1.0 - 2 * _FD_STEP, -_FD_STEP, _FD_STEP)
        P, _ = poses(u[None, :] + np.vstack([np.zeros(len(u)), np.diag(h)]))
        R = geo_res(P)
        return ((R[1:] - R[0]) / h[:, None]).T

    def judge(u) -> _Candidate:
        P, A = poses(u[None, :])
        Tt, Tf = P["thumb_tip"][0], P[f"{finger}_tip"][0]
        L, at, af = _angles(Tt[:3, 3], Tt[:3, 0], Tf[:3, 3], Tf[:3, 0])
        worst = max(at, af) + 90.0 * abs(L - gap_m) / max(gap_m, 1e-3)  # a missed gap loses
        hits = tuple((c.link_a, c.link_b, round(c.depth * 1e3, 2)) for c in collisions(P)
                     if c.depth > _MAX_PENETRATION_M)
        return _Candidate(worst, L, at, af, A[0], hits, u)

    starts = [np.asarray(w, float) for w in warm] + [rng.random(len(idx))
                                                      for _ in range(n_starts)]
    # every start without regard to collisions (cheap) ...
    cands = [judge(least_squares(res, u0, jac=geo_jac, bounds=(0.0, 1.0), args=(0.0,)).x)
             for u0 in starts]
    # ... then the best few that collide pushed out of collision from there
    for c in sorted((c for c in cands if c.hits), key=lambda c: c.worst)[:_N_REPAIR]:
        cands.append(judge(least_squares(res, c.u, bounds=(0.0, 1.0), args=(_PEN_WEIGHT,)).x))
    free = [c for c in cands if not c.hits]
    b = min(free or cands, key=lambda c: c.worst)
    w = max(b.thumb_deg, b.finger_deg)
    return PinchResult(finger, round(gap_m * 1e3, 3), round(b.gap_m * 1e3, 3),
                       round(b.thumb_deg, 2), round(b.finger_deg, 2), round(w, 2),
                       round(cone_deg - w, 2), not b.hits,
                       {ACTUATOR_NAMES[i]: round(float(np.degrees(b.a[i])), 2) for i in idx},
                       b.hits, others), b.u


def pinch_opposition(kin, *, gaps_mm=DEFAULT_GAPS_MM, mu: float | None = None, seed: int = 0,
                     fingers=LONG_FINGERS, n_starts: int = _N_STARTS) -> OppositionResult:
    """The best pad-to-pad pinch of the thumb with each of ``fingers`` at each gap (module
    docstring). ``mu`` defaults to the world configuration's friction. Deterministic for a
    seed."""
    from dexgrasp.collision import HandCollision
    if mu is None:
        from dexgrasp.sim.world import WorldConfig
        mu = WorldConfig().friction
    cone = float(np.degrees(np.arctan(mu)))
    hand = repr((kin.spec.path, kin.spec.raw.data))
    hc = None
    out = []
    for fi, f in enumerate(fingers):
        key = (hand, f, fi, tuple(float(g) for g in gaps_mm), seed, n_starts, float(mu))
        if key not in _PINCH_CACHE:
            if hc is None:
                hc = HandCollision(kin.spec)
            _PINCH_CACHE[key] = _finger_pinches(kin, hc, f, fi, gaps_mm, cone, seed, n_starts)
        out += _PINCH_CACHE[key]
    return OppositionResult(float(mu), cone, seed, tuple(out))


# A finger's pinches depend only on the hand, the gaps, the seed and the friction cone, and
# take seconds to solve; planners ask for the same ones again (`plan pad` over a library).
_PINCH_CACHE: dict[tuple, list[PinchResult]] = {}


def _finger_pinches(kin, hc, f, fi, gaps_mm, cone, seed, n_starts) -> list[PinchResult]:
    out = []
    warm: dict[str, list] = {"open": [], "curled": []}   # solutions of the other gaps
    for gi, g in enumerate(gaps_mm):
        tries = []
        for k, others in enumerate(("open", "curled")):
            pr, u = _solve(kin, hc, f, float(g) * 1e-3, cone,
                           np.random.default_rng([seed, fi, gi, k]), n_starts, others,
                           warm[others])
            warm[others].append(u)
            tries.append(pr)
        # collision-free first, then the larger margin
        out.append(max(tries, key=lambda t: (t.collision_free, t.margin_deg)))
    return out


def facing_axes(kin, *, fingers=LONG_FINGERS, n_samples: int = 2000,
                seed: int = 0) -> dict[str, dict[str, float]]:
    """Per finger, how far from the palm's +z the axis along which its pad and the thumb's
    can face each other exactly (``unit(y_thumb_tip x y_finger_tip)``, module docstring) gets
    over ``n_samples`` uniform actuator samples (seeded): ``{finger: {median_deg, p95_deg,
    max_deg}}``, the angle folded to 0-90 deg (the axis has no sign). Positions are ignored:
    this says which directions a pinch can be along at all, :func:`pinch_opposition` whether
    one closes there."""
    A = kin.sample_actuators(n_samples, seed)
    P = kin.forward(kin.actuators_to_joints(A, check=False))
    yt = P["thumb_tip"][:, :3, 1]
    out = {}
    for f in fingers:
        e = np.cross(yt, P[f"{f}_tip"][:, :3, 1])
        n = np.linalg.norm(e, axis=1)
        keep = n > 1e-6
        ang = np.degrees(np.arccos(np.clip(np.abs(e[keep, 2]) / n[keep], 0.0, 1.0)))
        out[f] = {"median_deg": round(float(np.median(ang)), 1),
                  "p95_deg": round(float(np.percentile(ang, 95)), 1),
                  "max_deg": round(float(ang.max()), 1)}
    return out
