"""Re-solving a posture for another hand: thumb retargeting and pad-grasp synthesis.

A posture commands the thumb's four actuators (``thumb_abd``, ``thumb_cmc``, ``thumb_mcp``,
``thumb_ip``). What those commands *mean* depends on the hand description: change the thumb's
mount or its CMC axis and the same numbers put the pad somewhere else. Three kinematic tools
re-solve a posture (pure kinematics, python-fcl for collisions; the result is a raw posture
mapping in file units that validates like any library file and is then judged in simulation):

- :func:`retarget_thumb` keeps what the posture did with the thumb: for every keyframe it
  solves the four actuators of the destination hand so that the thumb pad (the ``thumb_tip``
  frame: origin on the pad surface, +x the pad normal, +z along the distal phalanx) and the
  MCP joint land where the source hand put them, in the palm frame. Bounded least squares from
  the previous keyframe's solution, the source values and seeded starts, then the best
  colliding solutions pushed out of the palm and fingers with the fcl penetration as a penalty
  (pairs the source keyframe itself presses together, as a squeeze does, are let be).
  Residual weights: 1 per 5 mm of pad position, 1 per 20 mm of MCP position, 1 per unit of
  ``1 - cos`` of the pad normal and of the distal direction.
- :func:`synthesize_pad_grasp` plans a pad grasp afresh: the contact digits' actuators and the
  object's position in the palm frame together (its orientation relative to the palm kept, so
  the grasp keeps its type), every contact pad ``standoff_mm`` outside the object's collision
  surface with its normal towards the nearest surface point, every hand link out of the
  object and the moved digits out of each other (fcl penalty). The search starts from the
  hand's best pad-to-pad pinches at the object's size (:mod:`dexgrasp.analysis.opposition`;
  the thumb and one finger solved first, then one more finger at a time, the fingers out of
  the grasp open or curled as that pinch has them), from the posture and from seeded random
  starts; the best collision-free solutions whose pads do not squeeze against each other are
  solved again with the opposition gap (:func:`_opposition`) in the residual, and among the
  collision-free solutions the pick also weighs the gap, so pads that all push the object the
  same way lose to pads that squeeze it. The pregrasp opens the contact digits' flexion, more
  (x1.8, x2.6) and along other approach directions until the approach and the closing sweep
  clear the object; the squeeze closes past the grasp. A digit whose expected contact is
  its fingertip (a ``region: tip`` group) is planned on its tip dome instead of its pad: the
  dome 1 mm off the object, the point where it faces the object at least
  ``TIP_PLAN_ELEVATION_DEG`` up the dome, and its squeeze and opening along the least-squares
  flexion that moves the dome straight into the object (:func:`_tip_closing`).

- :func:`seat_thumb` closes the thumb alone onto the object where the rest of the posture
  holds it (palm pose, object and fingers kept): its pad ``standoff_mm`` outside the surface,
  facing it, no thumb link in the object or the hand; the thumb of a stick, lateral or wrap
  grasp, which the other two cannot give.

Frames: palm frame for hand quantities, object frame for the object (``hand_pose`` gives the
palm in the object frame); actuator values in degrees in files, radians inside.
"""

from __future__ import annotations

import copy
from typing import NamedTuple

import numpy as np
from scipy.optimize import least_squares

from dexgrasp.hand.names import ACTUATOR_NAMES

__all__ = ["THUMB_ACTS", "retarget_thumb", "ThumbFit", "PadFit", "synthesize_pad_grasp",
           "SeatFit", "seat_thumb"]

THUMB_ACTS = ("thumb_abd", "thumb_cmc", "thumb_mcp", "thumb_ip")
_IDX = np.array([ACTUATOR_NAMES.index(n) for n in THUMB_ACTS])
_THUMB_LINKS = ("thumb_metacarpal", "thumb_proximal", "thumb_distal")
_FD = 1e-6
_PEN_W = 300.0           # residual per metre of penetration beyond the allowance
_ALLOW_M = 0.5e-3        # penetration let through (PyBullet margins; the validator allows 1 mm)
#: [deg] how far up its tip dome a fingertip contact must at least be planned (``region:
#: tip`` groups): the fingertip region starts at ``TIP_REGION_ELEVATION_DEG`` (30 deg); 15 deg
#: spare keep a contact that shifts a little on the dome in it
TIP_PLAN_ELEVATION_DEG = 45.0
_N_STARTS = 6
#: [m] a side grasp's clearance for every hand link that is not one of its contacts, from
#: the object and between the moved digits: PyBullet's digits are multibody links with a 1 mm
#: collision margin each, so two digits 2 mm apart by python-fcl already touch there
#: (grasp_library/JOURNAL.md, "Margins, and what PyBullet adds"); a card held flat against the
#: index's side lies within a millimetre of every index phalanx, and a pad grasp's allowance
#: (penetration up to 0.5 mm) let the planned lateral pinch press the card with its proximal
#: phalanx (202 N) and the index into the curled middle finger before it closed
SIDE_CLEAR_M = 2.0e-3
_SIDE_PEN_W = 10 * _PEN_W
_N_REPAIR = 3
#: [mm] beyond the standoff: the pads of a colliding pad-grasp solution this near the surface
#: are worth solving again with the heavier penalty when no solution is collision-free
_NEAR_MM = 1.5
#: [m] penetration beyond _ALLOW_M (summed over links) that a solution may keep when none is
#: collision-free: 0.5 + 0.25 mm stays inside the validator's 1 mm
_PEN_TOL_M = 0.25e-3


class ThumbFit(NamedTuple):
    """One keyframe's solution: actuators [deg], pad position error [mm], pad normal error
    [deg], worst remaining penetration of a thumb link [mm]."""

    actuators_deg: dict
    pos_err_mm: float
    normal_err_deg: float
    penetration_mm: float


def _norm_bounds(kin):
    lo, hi = kin.actuator_limits.lo[_IDX], kin.actuator_limits.hi[_IDX]
    return lo, hi - lo


def _thumb_pairs(hc, extra_allowed=()):
    allowed = {frozenset(p) for p in extra_allowed}
    return [(a, b) for a, b in hc.pairs if (a in _THUMB_LINKS) != (b in _THUMB_LINKS)
            and frozenset((a, b)) not in allowed]


class _Solver:
    """Bounded least squares over the thumb's four normalised actuators, the rest fixed."""

    def __init__(self, kin, hc, base_rad, targets, *, skip=()):
        self.kin, self.hc = kin, hc
        self.base = np.asarray(base_rad, float)
        self.lo, self.span = _norm_bounds(kin)
        self.targets = targets      # callable(P) -> residual rows (n, k)
        self.pairs = _thumb_pairs(hc, skip)

    def actuators(self, U):
        A = np.broadcast_to(self.base, (len(U), 16)).copy()
        A[:, _IDX] = self.lo + self.span * np.clip(U, 0.0, 1.0)
        return A

    def poses(self, U):
        return self.kin.forward(self.kin.actuators_to_joints(self.actuators(U), check=False))

    def penetration(self, P, k=0) -> float:
        poses = {n: P[n][k] for n in self.hc.links}
        return sum(max(0.0, c.depth - _ALLOW_M) for c in self.hc.check(poses, pairs=self.pairs))

    def _res(self, u, w_pen):
        P = self.poses(u[None, :])
        r = self.targets(P)[0]
        if w_pen:
            r = np.append(r, w_pen * self.penetration(P))
        return r

    def _jac(self, u, w_pen):
        h = np.where(u > 1.0 - 2 * _FD, -_FD, _FD)
        P = self.poses(u[None, :] + np.vstack([np.zeros(len(u)), np.diag(h)]))
        R = self.targets(P)
        return ((R[1:] - R[0]) / h[:, None]).T

    def solve(self, starts):
        cands = []
        for u0 in starts:
            u = least_squares(self._res, np.clip(u0, 0, 1), jac=self._jac, bounds=(0.0, 1.0),
                              args=(0.0,), max_nfev=200).x
            cands.append(self._judge(u))
        for c in sorted((c for c in cands if c[1] > 0), key=lambda c: c[0])[:_N_REPAIR]:
            u = least_squares(self._res, c[2], bounds=(0.0, 1.0), args=(_PEN_W,),
                              max_nfev=100).x
            cands.append(self._judge(u))
        free = [c for c in cands if c[1] <= 0]
        if free:                                    # the best collision-free one, else the
            return min(free, key=lambda c: c[0])    # least penetrating
        return min(cands, key=lambda c: (c[1], c[0]))

    def _judge(self, u):
        P = self.poses(u[None, :])
        cost = float(np.sum(self.targets(P)[0] ** 2))
        return cost, self.penetration(P), u

    def degrees(self, u) -> dict:
        a = self.lo + self.span * np.clip(u, 0, 1)
        return {n: round(float(np.degrees(v)), 2) for n, v in zip(THUMB_ACTS, a, strict=True)}

    def normalised(self, a_deg: dict) -> np.ndarray:
        a = np.radians([a_deg[n] for n in THUMB_ACTS])
        return np.clip((a - self.lo) / self.span, 0.0, 1.0)


def _pad_rows(P, p, n, z, p_mcp):
    """Residuals (k, 10) of batched poses ``P`` against a thumb pad point ``p``, pad normal
    ``n``, distal direction ``z`` and MCP point ``p_mcp`` (weights: module docstring)."""
    Tt, Tp = P["thumb_tip"], P["thumb_proximal"]
    return np.concatenate([(Tt[:, :3, 3] - p) / 5e-3, (Tp[:, :3, 3] - p_mcp) / 20e-3,
                           (1.0 - Tt[:, :3, 0] @ n)[:, None],
                           (1.0 - Tt[:, :3, 2] @ z)[:, None]], axis=1)


def _fit(sol, P_or_none, p, n):
    P = sol.poses(P_or_none[None, :])
    Tt = P["thumb_tip"][0]
    err = float(np.linalg.norm(Tt[:3, 3] - p) * 1e3)
    ang = float(np.degrees(np.arccos(np.clip(Tt[:3, 0] @ n, -1.0, 1.0))))
    return err, ang, float(sol.penetration(P) * 1e3)


def retarget_thumb(data: dict, src_kin, dst_kin, hc=None, *, seed: int = 0):
    """``data`` (raw posture mapping, file units) with its thumb commands re-solved for
    ``dst_kin`` so that the thumb pad, its normal, the distal direction and the MCP joint land
    where ``src_kin`` put them (module docstring). Returns ``(new data, [ThumbFit per
    keyframe])``; every keyframe then names all four thumb actuators."""
    from dexgrasp.grasping.check import _hand_collision
    from dexgrasp.grasping.plan import effective_actuators
    hc = hc or _hand_collision(dst_kin.spec)
    src_hc = _hand_collision(src_kin.spec)
    rng = np.random.default_rng(seed)
    out = copy.deepcopy(data)
    fits, prev = [], None
    for kf, eff in zip(out["keyframes"], effective_actuators(data["keyframes"]), strict=True):
        a_src = np.radians([eff[n] for n in ACTUATOR_NAMES])
        P0 = src_kin.forward_actuators(a_src)
        Tt, Tp = P0["thumb_tip"], P0["thumb_proximal"]
        p, n, z, pm = Tt[:3, 3], Tt[:3, 0], Tt[:3, 2], Tp[:3, 3]
        # a thumb link the source keyframe already presses into a finger (a squeeze command
        # drives past contact) may do so here too
        skip = [(c.link_a, c.link_b) for c in src_hc.check(
            {k: P0[k] for k in src_hc.links}, pairs=_thumb_pairs(src_hc)) if c.depth > _ALLOW_M]
        sol = _Solver(dst_kin, hc, a_src,
                      lambda P, p=p, n=n, z=z, pm=pm: _pad_rows(P, p, n, z, pm), skip=skip)
        starts = ([prev] if prev is not None else []) + [sol.normalised(eff)] + \
            [rng.random(4) for _ in range(_N_STARTS)]
        _, _, u = sol.solve(starts)
        prev = u
        deg = sol.degrees(u)
        kf["actuators_deg"] = {**{k: v for k, v in kf["actuators_deg"].items()
                                  if k not in THUMB_ACTS}, **deg}
        fits.append(ThumbFit(deg, *_fit(sol, u, p, n)))
    return out, fits


# ---- pad grasp synthesis ---------------------------------------------------------------------
_DIGIT_ACTS = {"thumb": THUMB_ACTS,
               **{f: (f"{f}_abd", f"{f}_mcp", f"{f}_pip")
                  for f in ("index", "middle", "ring", "little")}}
_FLEXION = {"thumb": THUMB_ACTS[1:],
            **{f: (f"{f}_mcp", f"{f}_pip") for f in ("index", "middle", "ring", "little")}}
_POS_SCALE_M = 0.05      # the object's position enters the search in units of 5 cm
_NORMAL_W = 3.0          # residual weight of (1 - cos) of a pad normal, against 2 mm of distance
#: residual weight of a fingertip contact's shortfall below ``TIP_PLAN_ELEVATION_DEG`` (in
#: sine of the elevation; 0.1 below weighs as 2 mm of distance)
_TIP_W = 10.0
#: weight of the opposition gap (_opposition), against 2 mm of pad distance, in the cost that
#: picks among the solutions and in the residual of the opposition refinement: the best
#: collision-free solutions whose gap exceeds _GAP_OK are solved again with the gap in the
#: residual, so a hand that can oppose its pads is pulled to where they squeeze against each
#: other (where it cannot, the pull drives links into collision and the refinement is
#: dropped). Of the opposed-thumb pad postures planned with the gap in the pick only (weight
#: 3, until 2026-12-18), the four that passed had gaps of 0-0.11 and six of the nine that
#: failed had 0.19-0.65 and lost the object at release
_OPPOSE_W = 10.0
_GAP_OK = 0.05
_N_OPPOSE = 4


def _opposition(U) -> float:
    """Distance from the origin to the convex hull of the unit contact normals ``U`` (k x 3):
    0 when some non-negative push along them sums to zero (the pads squeeze against each
    other), up to 1 when they all point the same way (they push the object off together)."""
    from scipy.optimize import nnls
    U = np.asarray(U, float).reshape(-1, 3)
    if len(U) < 2:
        return 1.0
    big = 30.0
    lam, _ = nnls(np.vstack([U.T, np.full((1, len(U)), big)]), np.r_[0.0, 0.0, 0.0, big])
    return float(np.linalg.norm(U.T @ (lam / lam.sum())))   # weights summing to 1 exactly


class PadFit(NamedTuple):
    """A synthesised pad grasp: per contact digit the pad's distance to the object surface
    [mm] and the angle between the pad normal and the direction to the nearest surface point
    [deg]; the worst hand-object and hand-hand penetration [mm]; the opposition gap of the
    directions from the pads to the surface (:func:`_opposition`: 0 when pushes along them can
    cancel, up to 1 when they all push the object the same way)."""

    digits: tuple
    distance_mm: tuple
    normal_deg: tuple
    penetration_mm: float
    opposition_gap: float = 1.0


def _face_planes(meshes) -> list:
    """Per convex mesh: its outward unit face normals and a point on each face (degenerate
    faces, which have no normal, left out)."""
    out = []
    for m in meshes:
        fn = np.asarray(m.face_normals)
        ok = np.linalg.norm(fn, axis=1) > 0.5
        out.append((fn[ok], np.asarray(m.triangles[:, 0])[ok]))
    return out


def _surface_distance(p_obj, objs, faces, probe):
    """(signed distance [m], unit direction from ``p_obj`` to the nearest surface point) of a
    point to the union of convex parts ``objs`` (FCL objects at the identity, with
    ``faces`` = :func:`_face_planes` of their meshes); ``probe`` is a tiny FCL sphere.

    Inside a part the distance is the nearest face plane's (exact for a convex polytope: the
    largest ball about an interior point touches the boundary on its nearest face plane) and
    computed here rather than by FCL's signed distance, whose EPA aborts the whole process on
    some point-in-polytope queries (libccd "origin is outside of the polytope"). Outside,
    plain GJK distance and its nearest point; within the probe's radius of the surface, 0."""
    import fcl
    p_obj = np.asarray(p_obj, float)
    probe.setTranslation(p_obj)
    best = (np.inf, None)
    for o, (fn, fp) in zip(objs, faces, strict=True):
        h = np.einsum("ij,ij->i", fn, p_obj - fp)       # signed distances to the face planes
        k = int(np.argmax(h))
        if h[k] <= 0.0:                                   # inside this part
            if h[k] < best[0]:
                best = (float(h[k]), fn[k])
            continue
        res = fcl.DistanceResult()
        dist = float(fcl.distance(probe, o, fcl.DistanceRequest(enable_nearest_points=True),
                                  res))
        if dist <= 0.0:     # within the probe's radius of the surface (or, for a part FCL
            d0 = min(float(h[k]), 0.0)   # holds as a mesh, inside it): on the surface
            if d0 < best[0]:
                best = (d0, -fn[k])
        elif dist < best[0]:
            v = np.asarray(res.nearest_points[1]) - p_obj
            n = float(np.linalg.norm(v))
            best = (dist, v / n if n > 1e-9 else None)
    return best


def _pinch_starts(kin, obj: str, digits, base, idx, lo, span, standoff_mm, seed) -> list:
    """Starts from the hand's best pad-to-pad pinches (:func:`dexgrasp.analysis.opposition.
    pinch_opposition`) as wide as the object's middle bounding-box extent plus twice the
    standoff (and as its least, for a thin object, which a pinch may hold across): for
    each contact finger, its own pinch's thumb with every contact finger at its own pinch, the
    other fingers as that pinch has them (open or curled) and the object's origin halfway
    between that thumb pad and that finger pad: ``[(x, others, finger), ...]``. A random
    start seldom finds the opposed pinch (its basin is narrow); these put the search in it."""
    from dexgrasp.analysis.opposition import pinch_opposition
    from dexgrasp.objects.catalog import load_catalog
    fingers = tuple(d for d in digits if d != "thumb")
    ext = sorted(load_catalog()[obj].extents_m)
    sizes = [ext[1]] if ext[0] > 0.8 * ext[1] else [ext[0], ext[1]]   # a thin object: both
    out = []
    for size in sizes:
        gap = size * 1e3 + 2.0 * standoff_mm
        pinch = {pr.finger: pr for pr in pinch_opposition(kin, gaps_mm=(gap,), seed=seed,
                                                           fingers=fingers, n_starts=8).pinches}
        out += _pinch_seeds(kin, pinch, fingers, digits, base, idx, lo, span)
    return out


def _pinch_seeds(kin, pinch, fingers, digits, base, idx, lo, span) -> list:
    out = []
    for lead in fingers:
        others = pinch[lead].others
        A = _others_base(kin, base, digits, others)
        for f in fingers:
            for n in _DIGIT_ACTS[f]:
                if ACTUATOR_NAMES.index(n) in idx:     # a held actuator keeps its angle
                    A[ACTUATOR_NAMES.index(n)] = np.radians(pinch[f].actuators_deg[n])
        for n in THUMB_ACTS:
            A[ACTUATOR_NAMES.index(n)] = np.radians(pinch[lead].actuators_deg[n])
        P = kin.forward(kin.actuators_to_joints(A, check=False))
        mid = 0.5 * (P["thumb_tip"][:3, 3] + P[f"{lead}_tip"][:3, 3])
        out.append((np.concatenate([np.clip((A[idx] - lo) / span, 0, 1),
                                    mid / _POS_SCALE_M]), others, lead))
    return out


def _others_base(kin, base, digits, others: str) -> np.ndarray:
    """``base`` [rad] with the fingers not in ``digits`` as the posture has them
    (``"posture"``), open (every actuator 0) or curled (MCP and PIP at their upper limits,
    abduction 0), as :mod:`dexgrasp.analysis.opposition` poses them."""
    A = np.array(base, float)
    if others == "posture":
        return A
    for i, n in enumerate(ACTUATOR_NAMES):
        d = n.split("_")[0]
        if d in digits or d == "thumb":
            continue
        A[i] = kin.actuator_limits.hi[i] if others == "curled" and n.endswith(
            ("_mcp", "_pip")) else 0.0
    return A


def _setup(data, kin, hc, seed):
    """What the planners below share: the hand's collision model (``hc`` or built), the
    actuator limits [deg], a generator seeded with ``seed``, every keyframe's full actuator map
    [deg], the indices of the last grasp and squeeze keyframes, and ``T_object_palm``."""
    from dexgrasp.grasping.check import _hand_collision
    from dexgrasp.grasping.plan import effective_actuators, last_stage
    from dexgrasp.library.posture import actuator_limits_deg, hand_pose_matrix
    kfs = data["keyframes"]
    return (hc or _hand_collision(kin.spec), actuator_limits_deg(),
            np.random.default_rng(seed), effective_actuators(kfs),
            last_stage(kfs, "grasp"), last_stage(kfs, "squeeze"),
            hand_pose_matrix(data["hand_pose"]))


def _write_stages(out: dict, grasp: dict, flex, gi: int, si: int, open_deg: float,
                  squeeze_deg: float, lim: dict, extra: dict | None = None,
                  closing: dict | None = None, opening: dict | None = None) -> None:
    """Write the solved grasp actuators ``grasp`` [deg] into every keyframe of ``out``: the
    ``flex`` ones opened by ``open_deg`` before the grasp keyframe ``gi`` and closed by
    ``squeeze_deg`` from the squeeze keyframe ``si`` on (each within ``lim``; ``closing``:
    per actuator, the share of those angles it moves, 1 when not named; ``opening``: the
    same for the pregrasp opening alone, ``closing`` when not given); ``extra`` [deg] as
    it is into every keyframe."""
    closing = closing or {}
    opening = closing if opening is None else opening
    for i, kf in enumerate(out["keyframes"]):
        vals = {}
        for n, v in grasp.items():
            if n in flex and i < gi:
                v = v - open_deg * opening.get(n, 1.0)
            elif n in flex and i >= si:
                v = v + squeeze_deg * closing.get(n, 1.0)
            vals[n] = round(float(np.clip(v, *lim[n])), 2)
        vals.update(extra or {})
        kf["actuators_deg"] = {**{k: v for k, v in kf["actuators_deg"].items()
                                  if k not in vals}, **vals}


def _point_jacobian(kin, A, link: str, p_link, cols):
    """A point fixed in ``link`` (``p_link`` [m], link frame) at actuator angles ``A`` [rad]:
    its palm-frame position, the forward-difference Jacobian (3, len(cols)) [m/rad] of that
    position in the actuators ``cols`` (step 1e-4 rad) and the link's rotation at ``A``."""
    def at(Av):
        T = kin.forward(kin.actuators_to_joints(Av, check=False))[link]
        return T[:3, :3] @ p_link + T[:3, 3], T[:3, :3]
    p0, R = at(A)
    J = np.zeros((3, len(cols)))
    for k, i in enumerate(cols):
        Ah = A.copy()
        Ah[i] += 1e-4
        J[:, k] = (at(Ah)[0] - p0) / 1e-4
    return p0, J, R


def _shares(names, v) -> dict:
    """``{actuator: share}`` of a closing direction ``v`` over ``names``, the largest +-1
    (3 decimals); empty for a zero direction."""
    m = np.max(np.abs(v))
    return {} if m <= 0 else {n: round(float(x), 3) for n, x in
                              zip(names, v / m, strict=True)}


def _tip_closing(kin, A, tip_digits, dome, tm, digits, R_po) -> dict:
    """Per flexion actuator of each fingertip digit, the share of the squeeze (and of the
    pregrasp opening, reversed) it moves so that the digit's tip dome moves as straight into
    the object as its flexion can, along the direction to its nearest point (least squares,
    from the finite-difference Jacobian of the dome's centre; the largest share 1). Flexing
    every joint alike, as for a pad, sweeps a fingertip along the object or curls it off it.
    The abduction is left out: a tip that meets the object across its digit's flexion plane
    (the thumb's, in this hand's tip pinch) then holds still while the other tip presses the
    object onto it; squeezing with the thumb's abduction servo as well lost the 20 mm sphere
    in every tip pinch tried (`grasp_library/JOURNAL.md`, "A ninth pass")."""
    out = {}
    dirs = {d: u for d, (_, u, _, _) in zip(digits, tm, strict=True)}
    for d in tip_digits:
        u = dirs.get(d)
        if u is None:
            continue
        c, _ = dome[d]
        names = _FLEXION[d]
        _, J, _ = _point_jacobian(kin, A, f"{d}_distal", c,
                                  [ACTUATOR_NAMES.index(n) for n in names])
        out.update(_shares(names, np.linalg.pinv(J) @ (R_po @ u)))
    return out


#: the faces a ``sides`` contact may name, as the outward normal in the link frame (phalanges:
#: +x palmar, +y radial for the four fingers; for the thumb's links +x is the pad side and
#: radial/ulnar name the link's +-y)
SIDE_FACES = {"palmar": (1.0, 0.0, 0.0), "dorsal": (-1.0, 0.0, 0.0),
              "radial": (0.0, 1.0, 0.0), "ulnar": (0.0, -1.0, 0.0)}


def side_site(spec, link: str, face: str) -> tuple[np.ndarray, np.ndarray]:
    """The contact point (3,) [m] and outward normal (3,) of the middle of ``face`` (a key of
    :data:`SIDE_FACES`) of phalanx ``link``, in that link's frame: on the flat of the face
    (a rounded box, ``hand.geometry``), halfway along the segment (the straight part of a
    distal phalanx: between its rounded base edge and its dome's centre). Raises ValueError
    for a link without a phalanx or an unknown face."""
    from dexgrasp.hand.names import digit_links
    digit = link.split("_")[0]
    chain = digit_links(digit) if digit in _DIGIT_ACTS else ()
    if link not in chain[1:]:
        raise ValueError(f"side contact '{link}': not a phalanx (one of "
                         f"{', '.join(ln for d in _DIGIT_ACTS for ln in digit_links(d)[1:])})")
    if face not in SIDE_FACES:
        raise ValueError(f"side contact '{link}:{face}': face must be one of "
                         f"{', '.join(SIDE_FACES)}")
    from dexgrasp.hand.geometry import PHALANX_EDGE_RADIUS
    k = chain.index(link) - 1
    d = spec.digit(digit)
    if k == 2:   # the distal phalanx is flat from its rounded base edge to its dome's centre
        r = min(PHALANX_EDGE_RADIUS, d.thickness / 2, d.width / 2)
        z = 0.5 * (r + d.lengths[2] - min(d.thickness, d.width) / 2)
    else:
        z = 0.5 * d.lengths[k]
    n = np.array(SIDE_FACES[face])
    half = np.array([d.thickness / 2, d.width / 2, 0.0])
    return n * half + np.array([0.0, 0.0, z]), n


def _contact_frames(P, d, site, sides):
    """Batched contact point (n, 3) [m] and outward normal (n, 3) of digit ``d`` in the palm
    frame: the middle of its side face (``site``) or its pad (``{d}_tip``: origin, +x)."""
    if d in site:
        pt, nrm = site[d]
        T = P[sides[d][0]]
        return (np.einsum("nij,j->ni", T[:, :3, :3], pt) + T[:, :3, 3],
                np.einsum("nij,j->ni", T[:, :3, :3], nrm))
    T = P[f"{d}_tip"]
    return T[:, :3, 3], T[:, :3, 0]


def _thin_axis(ext) -> int | None:
    """Index of a thin object's thin axis (its least extent, under half its middle one: a
    card, a plate) in its extents ``ext`` (3,) [m], or None."""
    order = np.argsort(ext)
    return int(order[0]) if ext[order[0]] < 0.5 * ext[order[1]] else None


def _side_starts(kin, ext, digits, site, sides, base, idx, lo, span, standoff_mm, rng,
                 n_samples: int = 1500, k: int = 4) -> list:
    """Seeded starts for a grasp with side contacts (``site``): ``n_samples`` random
    configurations of the thumb and, independently, of each contact finger (the rest of the
    hand at ``base``); every thumb sample is paired with every sample of each finger, and a
    pair scores by how far its two contact frames are from facing each other across the
    object: the distance between the points and the depth of the thumb's point in front of
    the finger's face against the gap (the object's least extent for a thin object, else its
    middle one, plus twice the standoff; per 2 mm), and ``1 - cos`` of the normals' opposition
    (x3), as the pad residual weighs them. The ``k`` best thumb samples (summed over the
    fingers, each at its best sample for that thumb) become starts, the object's origin
    halfway between the contact points. Collisions are left to the solve that follows.
    Returns ``(starts, n_face)``: ``n_face`` the best start's side-face normal (palm frame;
    the first side finger's, else the thumb's reversed) for :func:`_align_thin_axis`."""
    thin = _thin_axis(ext)
    gap = (ext[thin] if thin is not None else np.sort(ext)[1]) + 2e-3 * standoff_mm
    fingers = [d for d in digits if d != "thumb"]

    def sample(d):
        cols = [ACTUATOR_NAMES.index(n) for n in _DIGIT_ACTS[d]]
        A = np.repeat(base[None, :], n_samples, axis=0)
        lo_d, hi_d = kin.actuator_limits.lo[cols], kin.actuator_limits.hi[cols]
        A[:, cols] = lo_d + (hi_d - lo_d) * rng.random((n_samples, len(cols)))
        P = kin.forward(kin.actuators_to_joints(A, check=False))
        return A[:, cols], cols, _contact_frames(P, d, site, sides)

    a_t, c_t, (p_t, n_t) = sample("thumb")
    total = np.zeros(n_samples)
    pick = {}
    for f in fingers:
        a_f, c_f, (p_f, n_f) = sample(f)
        d = p_t[None, :, :] - p_f[:, None, :]                   # (finger, thumb, 3)
        dist = np.linalg.norm(d, axis=-1)
        depth = np.einsum("ijk,ik->ij", d, n_f)
        opp = -(n_f @ n_t.T)
        cost = (np.abs(dist - gap) + np.abs(depth - gap)) / 2e-3 + 3.0 * (1.0 - opp)
        best = np.argmin(cost, axis=0)                          # per thumb sample
        total += cost[best, np.arange(n_samples)]
        pick[f] = (a_f, c_f, p_f, n_f, best)
    out, n_face = [], None
    for j in np.argsort(total)[:k]:
        A = base.copy()
        A[c_t] = a_t[j]
        pts = [p_t[j]]
        for f, (a_f, c_f, p_f, n_f, best) in pick.items():
            A[c_f] = a_f[best[j]]
            pts.append(p_f[best[j]])
            if n_face is None and (f in site or "thumb" not in site):
                n_face = n_f[best[j]]
        if n_face is None:
            n_face = -n_t[j]
        mid = np.mean(pts, axis=0)
        out.append((np.concatenate([np.clip((A[idx] - lo) / span, 0, 1), mid / _POS_SCALE_M]),
                    "posture", None))
    return out, n_face


def _align_thin_axis(ext, R_po: np.ndarray, n_face) -> np.ndarray:
    """``R_po`` (the object's axes in the palm frame) turned by the least rotation that lays
    a thin object's thin axis (:func:`_thin_axis` of its extents ``ext``) along ``n_face``
    (the side face's normal of the best sampled start, palm frame), so the face can lie flat
    on it; other objects, and ``n_face`` None, leave it as it is (the same
    array, which tells the caller nothing turned)."""
    from scipy.spatial.transform import Rotation
    thin = _thin_axis(ext)
    if n_face is None or thin is None:
        return R_po
    a = R_po[:, thin]
    n = np.asarray(n_face, float) / np.linalg.norm(n_face)
    n = n if a @ n >= 0 else -n              # either side of a card faces the digit
    rot, _ = Rotation.align_vectors([n], [a])
    return rot.as_matrix() @ R_po


def _side_closing(kin, A, site, sides, pad_thumb: bool = True) -> dict:
    """Per side-contact digit, the actuators that press its face onto the object and the
    share of the squeeze (and of the pregrasp opening, reversed) each moves: a radial or ulnar
    face closes with the digit's abduction, a palmar or dorsal one with its flexion; the sign
    and share of each from the finite-difference derivative of the face's middle along its
    outward normal (the largest share +-1). So a lateral pinch's index is pre-shaped curled
    and swings onto the card by its abduction servo, which then squeezes it against the
    thumb; flexing it, as for a pad, would slide its side along the card. The thumb of a
    side grasp (``pad_thumb``: it touches with its pad) closes the same way with all four of
    its actuators, abduction too, straight into the object: its pregrasp opens it straight
    away from the card (its flexion alone, already open at a lateral pinch's grasp, leaves
    its proximal phalanx within a millimetre of the card on the approach)."""
    out = {}
    every = dict(sides)
    if sides and "thumb" not in sides and pad_thumb:   # the thumb's pad presses the other side
        every["thumb"] = ("thumb_tip", "pad")
    for d, (ln, face) in every.items():
        pt, nrm = site[d] if d in site else (np.zeros(3), np.array([1.0, 0.0, 0.0]))
        names = (THUMB_ACTS if face == "pad" else
                 (f"{d}_abd",) if face in ("radial", "ulnar") else _FLEXION[d])
        _, J, R = _point_jacobian(kin, A, ln, pt, [ACTUATOR_NAMES.index(n) for n in names])
        out.update(_shares(names, J.T @ (R @ nrm)))   # each actuator's rate along the normal
    return out


def synthesize_pad_grasp(data: dict, kin, hc=None, *, standoff_mm: float = 1.0,
                         open_deg: float = 25.0, squeeze_deg: float = 12.0, seed: int = 0,
                         n_starts: int = 12, extra_digits=(), sides=None, hold_deg=None):
    """``data`` with a new pad grasp: the contact digits' actuators and the object's position
    in the palm frame solved together (its orientation relative to the palm kept), so that
    every contact digit's pad (``{digit}_tip``: origin on the pad, +x its normal) lies
    ``standoff_mm`` outside the object's collision surface, its normal pointing at the
    nearest surface point; hand links kept out of the object and out of each other (python-fcl
    penalty). Bounded least squares from the hand's best pinches at the object's size (thumb
    and lead finger first, then each further finger alone; module docstring), the posture as
    it is and ``n_starts`` seeded starts; the collision-free solution of least cost (residual
    plus the weighted opposition gap) wins; the best free ones with a gap above ``_GAP_OK``
    are first solved again with the gap in the residual. The grasp keyframe takes the
    solution, the pregrasp opens the contact digits' flexion by ``open_deg``, the squeeze
    closes it by ``squeeze_deg`` past the grasp; fingers out of the grasp that the solution
    opened or curled are written so in every keyframe. ``extra_digits``: fingers planned
    onto the object too although no expected-contact group lists them (a supporting digit the
    taxonomy's virtual fingers leave out, like the index on a writing tripod's pen); the
    expected contacts, and so the validation, stay as they are. ``sides``: ``{digit: (link,
    face)}``, digits that touch the object with the side of a phalanx instead of their pad
    (:func:`side_site`: the middle of that face ``standoff_mm`` off the surface, its outward
    normal facing it), as the index's radial side in a lateral pinch or the middle finger's
    in a tripod variation; such a grasp also starts from sampled thumb-finger pairs
    (:func:`_side_starts`), turns a thin object onto the face (:func:`_align_thin_axis`, the
    one exception to the kept orientation), keeps :data:`SIDE_CLEAR_M` for the links that
    are not contacts and closes each side by :func:`_side_closing`. ``hold_deg``: ``{actuator:
    deg}`` of contact digits held at that angle in every keyframe rather than solved (the
    fingers' abductions kept apart, so that PyBullet's 1 mm link margins do not jam
    neighbouring proximal phalanges, as on the opposed #6 Prismatic 4 Finger). Returns
    ``(new data, PadFit)``."""
    import fcl

    from dexgrasp.grasping.adapt import _link_distance, _parts
    from dexgrasp.grasping.plan import effective_actuators
    from dexgrasp.kinematics.chain import transform
    from dexgrasp.library.posture import hand_pose_mapping
    from dexgrasp.objects.catalog import load_catalog
    hc, lim, rng, eff, gi, si, T_op = _setup(data, kin, hc, seed)
    unknown = set(extra_digits) - (set(_DIGIT_ACTS) - {"thumb"})
    if unknown:
        raise ValueError(f"extra digits must be fingers ({', '.join(list(_DIGIT_ACTS)[1:])}); "
                         f"got {', '.join(sorted(unknown))}")
    digits = tuple(d for d in _DIGIT_ACTS if d in extra_digits or any(
        ln.split("_")[0] == d for g in data["expected_contacts"] for ln in g["links"]))
    if "thumb" not in digits or len(digits) < 2:
        raise ValueError("a pad grasp needs the thumb and at least one finger in "
                         "expected_contacts")
    sides = dict(sides or {})
    for d, (ln, _face) in sides.items():
        if ln.split("_")[0] != d:
            raise ValueError(f"side contact '{ln}' is not a link of the {d}")
    site = {d: side_site(kin.spec, ln, face) for d, (ln, face) in sides.items()}
    missing = set(site) - set(digits)
    if missing:
        raise ValueError(f"side contact on {', '.join(sorted(missing))}: no expected-contact "
                         "group lists that digit (or name it with --with-digit)")
    hold = {str(k): float(v) for k, v in (hold_deg or {}).items()}
    solvable = {a for d in digits for a in _DIGIT_ACTS[d]}
    for a, v in hold.items():
        if a not in solvable:
            raise ValueError(f"held actuator '{a}' is not an actuator of a contact digit "
                             f"({', '.join(digits)})")
        if not lim[a][0] <= v <= lim[a][1]:
            raise ValueError(f"held actuator '{a}' at {v:g} deg is outside its limits "
                             f"[{lim[a][0]:g}, {lim[a][1]:g}] deg")
    names = [a for d in digits for a in _DIGIT_ACTS[d] if a not in hold]
    idx = np.array([ACTUATOR_NAMES.index(a) for a in names])
    lo, hi = kin.actuator_limits.lo[idx], kin.actuator_limits.hi[idx]
    span = hi - lo
    hp = data["hand_pose"]
    T_po0 = np.linalg.inv(T_op)
    R_po = R_po0 = T_po0[:3, :3]
    ext = np.asarray(load_catalog()[data["object"]].extents_m)
    meshes, objs = _parts(data["object"])
    probe = fcl.CollisionObject(fcl.Sphere(1e-4), fcl.Transform())
    faces = _face_planes(meshes)
    base = np.radians([hold.get(n, eff[gi][n]) for n in ACTUATOR_NAMES])
    links = list(hc.links)          # every link, the curled fingers too, stays out
    pairs = [(a, b) for a, b in hc.pairs if a.split("_")[0] in digits
             or b.split("_")[0] in digits]      # the pairs the solved actuators move

    cur = {"base": base, "others": "posture"}   # the non-contact fingers of the current solve

    # digits whose expected contact is the fingertip (a ``region: tip`` group) touch with
    # their tip dome instead of the pad (a tip pinch, not a pad pinch): the dome is a sphere
    # (radius rt about a centre on the digit's axis, hand.geometry), so it touches the object
    # at the point facing the object's nearest point; that point must lie up the dome
    tip_digits = [d for d in digits if any(g.get("region") == "tip" and
                                           any(ln.split("_")[0] == d for ln in g["links"])
                                           for g in data["expected_contacts"])]
    from dexgrasp.hand.geometry import tip_dome
    dome = {d: tip_dome(kin.spec, d) for d in tip_digits}
    both = set(tip_digits) & set(site)
    if both:
        raise ValueError(f"side contact on {', '.join(sorted(both))}: its expected-contact "
                         "group says region: tip (a fingertip contact, not a side)")
    sin_tip = np.sin(np.radians(TIP_PLAN_ELEVATION_DEG))

    def unpack(x):
        A = cur["base"].copy()
        A[idx] = lo + span * np.clip(x[:len(idx)], 0, 1)
        t = x[len(idx):] * _POS_SCALE_M
        return A, t

    def terms(x):
        """Poses, object position and per contact digit (surface distance [m], direction to
        the nearest surface point, pad normal, and for a fingertip the sine of the contact's
        elevation up the dome) in the object frame."""
        A, t = unpack(x)
        P = kin.forward(kin.actuators_to_joints(A, check=False))
        out = []
        for d in digits:
            if d in dome:   # the dome's centre; its surface is rt nearer the object
                c, rt = dome[d]
                T = P[f"{d}_distal"]
                dist, u = _surface_distance(R_po.T @ (T[:3, :3] @ c + T[:3, 3] - t), objs,
                                            faces, probe)
                if u is None:
                    out.append((dist - rt, None, R_po.T @ T[:3, 0], -1.0))
                else:   # the contact's direction in the link frame: +z is up the dome
                    out.append((dist - rt, u, u, float((T[:3, :3].T @ (R_po @ u))[2])))
            elif d in site:   # the middle of a phalanx's side face
                pt, nrm = site[d]
                T = P[sides[d][0]]
                out.append((*_surface_distance(R_po.T @ (T[:3, :3] @ pt + T[:3, 3] - t), objs,
                                               faces, probe), R_po.T @ (T[:3, :3] @ nrm), None))
            else:
                T = P[f"{d}_tip"]
                out.append((*_surface_distance(R_po.T @ (T[:3, 3] - t), objs, faces, probe),
                            R_po.T @ T[:3, 0], None))
        return P, t, out

    def rows(tm, keep=None):
        r = []
        for d, (dist, u, n_obj, up) in zip(digits, tm, strict=True):
            if keep is None or d in keep:
                r.append((dist - standoff_mm * 1e-3) / 2e-3)
                if up is not None:   # the dome faces the object; keep the contact up it
                    r.append(_TIP_W * max(0.0, sin_tip - up))
                else:
                    r.append(_NORMAL_W * (1.0 - (n_obj @ u if u is not None and dist > 0
                                                 else -1.0)))
        return r

    def gap_of(tm) -> float:
        return _opposition([u if u is not None else -n_obj for _, u, n_obj, _ in tm])

    def residual(x, w_pen=0.0, keep=None, w_opp=0.0):
        P, t, tm = terms(x)
        r = rows(tm, keep)
        if w_pen:
            r.append(w_pen * penetration(P, t))
        if w_opp:
            r.append(w_opp * gap_of(tm))
        return np.array(r)

    # a side grasp: the links that are not its contacts keep the physics' margins (below)
    touching = {ln for ln, _ in sides.values()} | {
        f"{d}_distal" for d in digits if d not in sides}

    def penetration(P, t):
        T_ob = np.eye(4)
        T_ob[:3, :3], T_ob[:3, 3] = R_po.T, -R_po.T @ t      # palm frame -> object frame
        if sides:
            pen = sum(max(0.0, (_ALLOW_M if ln in touching else -SIDE_CLEAR_M)
                          - _link_distance(hc, ln, T_ob @ P[ln], objs) - _ALLOW_M)
                      for ln in links)
            pen += sum(max(0.0, SIDE_CLEAR_M - c.distance) for c in hc.pair_distances(
                {n: P[n] for n in hc.links}, pairs=pairs, cutoff=SIDE_CLEAR_M))
            return pen
        pen = sum(max(0.0, -_link_distance(hc, ln, T_ob @ P[ln], objs) - _ALLOW_M)
                  for ln in links)
        pen += sum(max(0.0, c.depth - _ALLOW_M) for c in
                   hc.check({n: P[n] for n in hc.links}, pairs=pairs))
        return pen

    def judge(x):
        P, t, tm = terms(x)
        ds = [round(dist * 1e3, 2) for dist, _, _, _ in tm]
        ns = [round(float(np.degrees(np.arccos(np.clip(n_obj @ u, -1, 1)))), 1)
              if u is not None else 180.0 for _, u, n_obj, _ in tm]
        gap = gap_of(tm)
        cost = float(np.sum(np.square(rows(tm)))) + (_OPPOSE_W * gap) ** 2
        return cost, penetration(P, t), x, ds, ns, cur["others"], gap

    x0 = np.concatenate([np.clip((base[idx] - lo) / span, 0, 1), T_po0[:3, 3] / _POS_SCALE_M])
    starts = [(s0, "posture", None) for s0 in [x0] + [
        np.concatenate([rng.random(len(idx)), T_po0[:3, 3] / _POS_SCALE_M + rng.normal(0, 0.3, 3)])
        for _ in range(n_starts)]]
    starts = _pinch_starts(kin, data["object"], digits, base, idx, lo, span, standoff_mm,
                           seed) + starts
    if site:   # the pad pinches do not start a side contact near its basin: sampled starts
        side0, n_face = _side_starts(kin, ext, digits, site, sides, base, idx, lo, span,
                                     standoff_mm, rng)
        R_po = _align_thin_axis(ext, R_po, n_face)
        starts = side0 + starts
    bounds = (np.concatenate([np.zeros(len(idx)), np.full(3, -10.0)]),
              np.concatenate([np.ones(len(idx)), np.full(3, 10.0)]))

    def pose_others(others):
        cur["base"], cur["others"] = _others_base(kin, base, digits, others), others

    def add_finger(x, f, keep):
        """``x`` with finger ``f``'s actuators re-solved alone (the rest held) so its pad
        meets the object too: from where ``x`` has it and from the posture's own values."""
        slots = [i for i, n in enumerate(names) if n in _DIGIT_ACTS[f]]
        best = None
        for z0 in (x[slots], x0[slots]):
            def sub(z):
                y = x.copy()
                y[slots] = z
                return residual(y, _PEN_W, keep)
            z = least_squares(sub, z0, bounds=(0.0, 1.0), diff_step=1e-4, max_nfev=100).x
            c = float(np.sum(np.square(sub(z))))
            if best is None or c < best[0]:
                best = (c, z)
        y = x.copy()
        y[slots] = best[1]
        return y

    cands = []
    for s0, others, lead in starts:
        pose_others(others)
        if lead is None or len(digits) == 2:
            x = least_squares(residual, s0, bounds=bounds, diff_step=1e-4, max_nfev=300).x
        else:   # the thumb and the lead finger's pinch first, then one more finger at a time
            keep = ["thumb", lead]
            x = least_squares(residual, s0, bounds=bounds, diff_step=1e-4, max_nfev=300,
                              args=(_PEN_W, tuple(keep))).x
            for f in digits:
                if f not in keep:
                    keep.append(f)
                    x = add_finger(x, f, tuple(keep))
        cands.append(judge(x))
    def resolve(c, w_opp=0.0, w_pen=_PEN_W):
        """Candidate ``c`` (a :func:`judge` tuple) solved again from where it is, with the
        penetration penalty at ``w_pen`` (and the opposition gap at ``w_opp``) in the
        residual."""
        pose_others(c[5])
        cands.append(judge(least_squares(residual, c[2], bounds=bounds, diff_step=1e-4,
                                         max_nfev=200, args=(w_pen, None, w_opp)).x))

    for c in sorted(cands, key=lambda c: c[0])[:2 * _N_REPAIR]:
        if c[1] > 0:   # colliding: push it out
            resolve(c)
    # pads that do not squeeze against each other: pull the best of them towards opposition
    for c in sorted((c for c in cands if c[1] <= 0 and c[6] > _GAP_OK),
                    key=lambda c: c[0])[:_N_OPPOSE]:
        resolve(c, _OPPOSE_W)
    if not any(c[1] <= 0 for c in cands):
        # the contacts compete with the penetration penalty at its weight, which can leave
        # every solution short of collision-free (a side grasp's margins, SIDE_CLEAR_M, by a
        # fraction of a millimetre; a pad pinch where the descent from the starts lands on
        # the other side of the object's edge, as it does on some hosts' floating point):
        # the least colliding ones are solved again with the penalty weighing ten times as much
        near = [c for c in cands if (c[0] < 1.0 if sides else
                                     max(c[3]) < standoff_mm + _NEAR_MM)]
        for c in sorted(near, key=lambda c: c[1])[:_N_REPAIR]:
            resolve(c, w_pen=_SIDE_PEN_W)
        if not sides:   # and pulled towards opposition as the free ones are (above)
            for c in sorted((c for c in cands if c[1] <= _PEN_TOL_M and c[6] > _GAP_OK),
                            key=lambda c: c[0])[:_N_OPPOSE]:
                resolve(c, _OPPOSE_W, w_pen=_SIDE_PEN_W)
    free = [c for c in cands if c[1] <= 0]
    if not free:    # nearly free: within the validator's 1 mm with the allowance
        free = [c for c in cands if c[1] <= _PEN_TOL_M]
    cost, pen, x, ds, ns, others, gap = (min(free, key=lambda c: c[0]) if free else
                                         min(cands, key=lambda c: (c[1], c[0])))
    pose_others(others)
    A, t = unpack(x)
    tm = terms(x)[2]
    el = {d: round(float(np.degrees(np.arcsin(np.clip(up, -1, 1)))))
          for d, (_, _, _, up) in zip(digits, tm, strict=True) if up is not None}
    grasp = {n: round(float(np.degrees(A[i])), 2) for i, n in enumerate(ACTUATOR_NAMES)
             if n in names or n in hold}

    # fingers out of the grasp, open or curled as the solution has them, in every keyframe
    rest = {} if others == "posture" else {
        n: round(float(np.degrees(A[i])), 2) for i, n in enumerate(ACTUATOR_NAMES)
        if n.split("_")[0] not in digits and n.split("_")[0] != "thumb"}
    T_po = np.eye(4)
    T_po[:3, :3], T_po[:3, 3] = R_po, t
    T_new = np.linalg.inv(T_po)
    side_close = _side_closing(kin, A, site, sides, pad_thumb="thumb" not in tip_digits)
    flex = ({a for d in digits for a in _FLEXION[d] if d not in site and not (
        d == "thumb" and sides)} | set(side_close)) - set(hold)    # a held one never moves
    closing = {k: v for k, v in {**_tip_closing(kin, A, tip_digits, dome, tm, digits, R_po),
                                 **side_close}.items() if k not in hold}

    def build(open_by, offset_mm, side_scale=1.0):
        out = copy.deepcopy(data)
        out["hand_pose"] = ({"position_mm": [round(float(v) * 1e3, 2) for v in T_new[:3, 3]],
                             "rpy_deg": list(hp.get("rpy_deg", [0.0, 0.0, 0.0]))}
                            if R_po is R_po0 else hand_pose_mapping(T_new))
        out.setdefault("approach", {})["offset_mm"] = [float(v) for v in offset_mm]
        opening = {n: v * (side_scale if n.endswith("_abd") and n != "thumb_abd" else 1.0)
                   for n, v in closing.items()}
        _write_stages(out, grasp, flex, gi, si, open_by, squeeze_deg, lim, rest, closing,
                      opening)
        return out

    def sweep_clearance(d) -> float:
        """Least hand-object distance [m] along the approach (pregrasp shape, palm from the
        approach offset to the hand pose) and the closing (pregrasp to 80% of the grasp)."""
        e = effective_actuators(d["keyframes"])
        a_pre = np.radians([e[0][n] for n in ACTUATOR_NAMES])
        a_g = np.radians([e[gi][n] for n in ACTUATOR_NAMES])
        off = np.asarray(d["approach"]["offset_mm"], float) * 1e-3
        worst = np.inf
        P = kin.forward(kin.actuators_to_joints(a_pre, check=False))
        for s_ in np.linspace(0.0, 1.0, 6):
            T_ob = T_new @ transform(off * (1.0 - s_))
            worst = min(worst, min(_link_distance(hc, ln, T_ob @ P[ln], objs)
                                   for ln in hc.links))
        for s_ in np.linspace(0.0, 0.8, 5):
            P = kin.forward(kin.actuators_to_joints(a_pre + s_ * (a_g - a_pre), check=False))
            worst = min(worst, min(_link_distance(hc, ln, T_new @ P[ln], objs)
                                   for ln in hc.links))
            if sides:   # and the opening does not run the moved digits into the others
                worst = min(worst, self_gap(P) - self_need + clear_ok)
        return worst

    def self_gap(P) -> float:
        return min((c.distance for c in hc.pair_distances(
            {n: P[n] for n in hc.links}, pairs=pairs, cutoff=SIDE_CLEAR_M)), default=np.inf)

    # what the grasp itself keeps between the moved digits and the others, at most the
    # physics' margin (two neighbouring fingers' proximal phalanges at their bases are
    # ~2 mm apart whatever the grasp): the pregrasp and the closing must keep as much
    self_need = (min(SIDE_CLEAR_M, self_gap(kin.forward(kin.actuators_to_joints(
        A, check=False)))) - 1e-4) if sides else 0.0

    offsets = [list(data.get("approach", {}).get("offset_mm", [-40.0, 0.0, 0.0])),
               [0.0, 0.0, -40.0], [-30.0, 0.0, -30.0], [-40.0, 0.0, 20.0]]
    clear_ok = 0.5e-3
    if sides:   # a side grasp slides in along the object's broad faces, its margin kept
        for k in np.argsort(ext)[1:]:
            for sgn in (1.0, -1.0):
                offsets.append([round(float(v), 1) for v in sgn * 40.0 * R_po[:, k]])
        clear_ok = 0.8 * SIDE_CLEAR_M
    best_d, best_c, best_how = None, -np.inf, None
    # a side digit's abduction opening can run it into its neighbour: tried smaller too
    scales = (1.0, 0.6, 0.3, 0.0) if any(n.endswith("_abd") for n in side_close) else (1.0,)
    for open_by in (open_deg, 1.8 * open_deg, 2.6 * open_deg):
        for sc in scales:
            for off in offsets:
                d = build(open_by, off, sc)
                c = sweep_clearance(d)
                if c > best_c:
                    best_d, best_c, best_how = d, c, (open_by, off, sc)
                if c > clear_ok:
                    break
            if best_c > clear_ok:
                break
        if best_c > clear_ok:
            break
    fit = PadFit(digits, tuple(ds), tuple(ns), round(pen * 1e3, 2), round(gap, 3))
    feix = data.get("feix", {})
    tips_how = ("; fingertip domes on the object, the contact up the dome by " + ", ".join(
        f"{d} {v} deg" for d, v in el.items()) if el else "")
    sides_how = ("; " + ", ".join(f"the {d} touches with the {fc} side of its {ln}"
                                  for d, (ln, fc) in sides.items()) +
                 " (for it 'pad' below means that face's middle)" if sides else "")
    best_d["notes"] = (
        f"Feix #{feix.get('id')} {feix.get('name')}: "
        f"{'fingertip' if el else 'side' if sides else 'pad'} grasp "
        f"planned by `dexgrasp plan pad` (seed {seed}"
        f"{''.join(f', --with-digit {d}' for d in digits if d in extra_digits)}"
        f"{''.join(f', --side {ln}:{fc}' for ln, fc in sides.values())}"
        f"{''.join(f', --hold {a}={v:g}' for a, v in hold.items())}; kinematic, "
        f"python-fcl{tips_how}{sides_how}): pads "
        f"{dict(zip(digits, ds, strict=True))} mm "
        f"from the object's surface (target {standoff_mm:g}), pad normals "
        f"{dict(zip(digits, ns, strict=True))} deg off the direction to it, worst penetration "
        f"{fit.penetration_mm:g} mm, opposition gap {fit.opposition_gap:g}"
        f"{'' if others == 'posture' else f', the other fingers {others}'}; pregrasp opened "
        f"{best_how[0]:g} deg{'' if best_how[2] == 1 else f' (side abduction x{best_how[2]:g})'}"
        f", approach offset "
        f"{best_how[1]} mm (least sweep clearance {best_c * 1e3:.1f} mm), squeeze "
        f"{squeeze_deg:g} deg past the grasp.")
    return best_d, fit


# ---- seating the thumb on the object ---------------------------------------------------------
class SeatFit(NamedTuple):
    """The thumb seated on the object at the grasp: its pad's distance to the object surface
    [mm], the angle between the pad normal and the direction to the nearest surface point
    [deg], the worst penetration of a thumb link into the object or the hand [mm], and the
    thumb actuators of the grasp keyframe [deg]."""

    distance_mm: float
    normal_deg: float
    penetration_mm: float
    actuators_deg: dict


def seat_thumb(data: dict, kin, hc=None, *, standoff_mm: float = 1.0, open_deg: float = 25.0,
               squeeze_deg: float = 8.0, seed: int = 0, n_starts: int = 16):
    """``data`` with the thumb re-solved to close onto the object, everything else kept: the
    palm pose, the object and every finger as the posture has them at its grasp keyframe;
    the thumb's four actuators solved (bounded least squares from the posture's own thumb and
    ``n_starts`` seeded starts) so that its pad (``thumb_tip``) lies ``standoff_mm`` outside
    the object's collision surface with its normal towards the nearest surface point, no
    thumb link inside the object, the palm or a finger (python-fcl penalty). The thumb for
    the side of a wrap or a lateral grasp, where :func:`retarget_thumb` has no source thumb
    that this hand can follow and :func:`synthesize_pad_grasp` would move the object off the
    fingers that hold it. The grasp keyframe takes the solution; the pregrasp opens the
    thumb's flexion (``thumb_cmc``, ``thumb_mcp``, ``thumb_ip``) by ``open_deg``, the squeeze
    closes it ``squeeze_deg`` past the grasp (each within its limits). Returns ``(new data,
    SeatFit)``."""
    import fcl

    from dexgrasp.grasping.adapt import _link_distance, _parts
    hc, lim, rng, eff, gi, si, T_op = _setup(data, kin, hc, seed)
    meshes, objs = _parts(data["object"])
    faces = _face_planes(meshes)
    probe = fcl.CollisionObject(fcl.Sphere(1e-4), fcl.Transform())
    base = np.radians([eff[gi][n] for n in ACTUATOR_NAMES])
    pairs = _thumb_pairs(hc)
    lo, span = _norm_bounds(kin)

    def poses(u):
        A = base.copy()
        A[_IDX] = lo + span * np.clip(u, 0.0, 1.0)
        return kin.forward(kin.actuators_to_joints(A, check=False))

    def terms(u):
        P = poses(u)
        T = T_op @ P["thumb_tip"]
        dist, d = _surface_distance(T[:3, 3], objs, faces, probe)
        pen = sum(max(0.0, -_link_distance(hc, ln, T_op @ P[ln], objs) - _ALLOW_M)
                  for ln in _THUMB_LINKS)
        pen += sum(max(0.0, c.depth - _ALLOW_M)
                   for c in hc.check({n: P[n] for n in hc.links}, pairs=pairs))
        cos = float(T[:3, 0] @ d) if d is not None and dist > 0 else -1.0
        return dist, cos, pen

    def residual(u, w_pen):
        dist, cos, pen = terms(u)
        return np.array([(dist - standoff_mm * 1e-3) / 2e-3, _NORMAL_W * (1.0 - cos),
                         w_pen * pen])

    def judge(u):
        dist, cos, pen = terms(u)
        return float(np.sum(residual(u, 0.0) ** 2)), pen, u, dist, cos

    u_post = np.clip((base[_IDX] - lo) / span, 0.0, 1.0)
    cands = []
    for u0 in [u_post] + [rng.random(4) for _ in range(n_starts)]:
        u = least_squares(residual, u0, bounds=(0.0, 1.0), diff_step=1e-4, max_nfev=200,
                          args=(0.0,)).x
        cands.append(judge(u))
    for c in sorted(cands, key=lambda c: c[0])[:2 * _N_REPAIR]:
        if c[1] > 0:
            u = least_squares(residual, c[2], bounds=(0.0, 1.0), diff_step=1e-4,
                              max_nfev=200, args=(_PEN_W,)).x
            cands.append(judge(u))
    free = [c for c in cands if c[1] <= 0]
    _, pen, u, dist, cos = (min(free, key=lambda c: c[0]) if free else
                            min(cands, key=lambda c: (c[1], c[0])))
    grasp = {n: round(float(np.degrees(v)), 2)
             for n, v in zip(THUMB_ACTS, lo + span * np.clip(u, 0, 1), strict=True)}
    out = copy.deepcopy(data)
    _write_stages(out, grasp, _FLEXION["thumb"], gi, si, open_deg, squeeze_deg, lim)
    fit = SeatFit(round(dist * 1e3, 2),
                  round(float(np.degrees(np.arccos(np.clip(cos, -1.0, 1.0)))), 1),
                  round(pen * 1e3, 2), grasp)
    return out, fit
