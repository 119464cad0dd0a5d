"""Wrap (power) grasp synthesis: GraspIt!-style auto-grasp over a searched palm placement.

:func:`synthesize_wrap_grasp` plans a palm or wrap grasp afresh, kinematically (python-fcl
signed distances against the object's convex collision parts; no physics):

1. **Placement.** The palm keeps the posture's orientation relative to the object (so the
   grasp keeps its type: a light tool's oblique handle stays oblique) and moves in its own
   frame over a grid of ``offsets_mm`` along +y (radial) and +z (distal). At each grid point a
   grasp whose expected contacts list the ``palm`` is pushed along the palm normal (+x) until
   the palm is ``palm_gap_mm`` from the object (sphere tracing on the palm's signed distance,
   from either side); any other grasp keeps the file's depth and also tries the grid's
   offsets along +x. The thumb's abduction takes each of ``thumb_abd_deg``.
2. **Start shape.** The fingers' abduction as the posture has it; each contact digit's
   flexion from the posture's pregrasp, or fully open where that comes within the approach
   margin of the object (``clear_mm``, default the approach sweep's digit margin plus the
   object's PyBullet envelope, :mod:`dexgrasp.grasping.approach`). Where a link other than
   the palm is still that close (a knuckle or the thumb's base meets the object before the
   palm does), the palm backs off along its normal until it is clear (up to 15 mm).
3. **Auto-grasp** (GraspIt!'s ``autoGrasp``): every flexion actuator of the contact digits
   closes in steps of ``step_deg``; when a link comes within ``touch_mm`` of the object, the
   actuator that moves it and every actuator proximal to it on that digit stop (a proximal
   phalanx on the object stops the MCP, the middle and distal phalanges keep curling); a step
   that would press a link more than ``PEN_TOL_MM`` into the object is halved (down to
   ``MIN_STEP_DEG``, then the digit stops), and one that would drive the digit into another
   part of the hand stops it. Digits that no group lists keep the posture's values.
4. **Score.** Contacts are the links within ``touch_mm``: the nearest point on the object and
   the object's inward face normal there. Candidates rank by the number of expected-contact
   groups met (:meth:`dexgrasp.library.posture.ContactGroup.unmet`), then the Ferrari-Canny
   epsilon (L1, unit contact forces, friction ``mu``; :mod:`dexgrasp.metrics.grasp_quality`)
   about the object's centroid, then the number of contact links. Kinematic contacts are only
   where the grasp starts: physics decides whether it holds (``dexgrasp library check``,
   then ``dexgrasp plan tune``).

The grasp keyframe takes the closed actuators, the pregrasp the start shape, the squeeze
closes every actuator that stopped on the object ``squeeze_deg`` further (within limits).
Frames: palm frame for the search offsets, ``hand_pose`` the palm in the object frame; files
in mm and degrees, radians and metres inside.
"""

from __future__ import annotations

import copy
import itertools
from typing import NamedTuple

import numpy as np

from dexgrasp.hand.names import ACTUATOR_NAMES

__all__ = ["WrapFit", "synthesize_wrap_grasp", "DIGIT_CHAINS"]

#: per digit, proximal to distal: (flexion actuator, the links it moves that no more distal
#: actuator of the digit moves)
DIGIT_CHAINS = {
    "thumb": (("thumb_cmc", ("thumb_metacarpal",)), ("thumb_mcp", ("thumb_proximal",)),
              ("thumb_ip", ("thumb_distal",))),
    **{f: ((f"{f}_mcp", (f"{f}_proximal",)), (f"{f}_pip", (f"{f}_middle", f"{f}_distal")))
       for f in ("index", "middle", "ring", "little")},
}
PEN_TOL_MM = 0.3        # [mm] a closing step may press a link this far into the object
MIN_STEP_DEG = 0.25     # [deg] the smallest closing step before a digit is stopped
_MAX_STEPS = 400


class WrapFit(NamedTuple):
    """The chosen wrap grasp: expected-contact groups met (of all), Ferrari-Canny epsilon
    (L1, unit forces) of the kinematic contacts, the links within the touch distance, the
    palm shift in its own frame [mm] from the file's pose, the thumb abduction [deg], the
    worst hand-object penetration [mm], how many placements were tried and closed, the
    rank of the one chosen among them by score (0 = the best; a better one whose approach
    cannot be cleared is passed over), its approach's least clearance [mm] and the palm's
    turn about its normal through the object's centroid [deg]."""

    groups_met: int
    groups: int
    epsilon: float
    contact_links: tuple
    palm_shift_mm: tuple
    thumb_abd_deg: float
    penetration_mm: float
    placements: int
    closed: int
    rank: int = 0
    approach_min_mm: float = 0.0
    yaw_deg: float = 0.0


class _Object:
    """The object's convex collision parts (object frame) as FCL objects, face planes and
    the union's centroid, and signed link distances / contact witnesses against them
    (``meshes``: convex trimesh parts to use instead of the named object's)."""

    def __init__(self, name, hc, meshes=None):
        import fcl
        import trimesh

        from dexgrasp.grasping.adapt import _parts
        from dexgrasp.grasping.thumb import _face_planes
        if meshes is None:
            self.meshes, self.objs = _parts(name)
        else:                      # convex parts given directly (object frame [m])
            from dexgrasp.collision.self_collision import fcl_geometry
            self.meshes = tuple(meshes)
            self.objs = [fcl.CollisionObject(fcl_geometry(m), fcl.Transform())
                         for m in self.meshes]
        self.faces = _face_planes(self.meshes)
        self.centroid = np.asarray(trimesh.util.concatenate(list(self.meshes)).centroid)
        self.hc = hc
        self._fcl = fcl

    def distance(self, link, T) -> float:
        """Signed distance [m] of ``link`` at ``T`` (object frame) to the object."""
        from dexgrasp.grasping.adapt import _link_distance
        return _link_distance(self.hc, link, T, self.objs)

    def witness(self, link, T):
        """(point on the object [m], inward unit normal) nearest to ``link`` at ``T``."""
        fcl = self._fcl
        lo = self.hc._place(link, T)
        best = (np.inf, None, None)
        for o, (fn, fp) in zip(self.objs, self.faces, strict=True):
            req = fcl.CollisionRequest(num_max_contacts=1, enable_contact=True)
            res = fcl.CollisionResult()
            if fcl.collide(lo, o, req, res) and res.contacts:
                c = max(res.contacts, key=lambda c: c.penetration_depth)
                d, q = -float(c.penetration_depth), np.asarray(c.pos, float)
            else:
                dres = fcl.DistanceResult()
                d = float(fcl.distance(lo, o, fcl.DistanceRequest(enable_nearest_points=True),
                                       dres))
                q = np.asarray(dres.nearest_points[1], float)
            if d < best[0]:
                k = int(np.argmax(np.einsum("ij,ij->i", fn, q - fp)))
                best = (d, q, -fn[k])
        return best[1], best[2]


def _groups(data):
    from dexgrasp.library.posture import ContactGroup
    return [ContactGroup(vf=g["vf"], links=tuple(g["links"]), min=int(g.get("min", 1)),
                         min_digits=int(g.get("min_digits", 1)), region=g.get("region", "any"))
            for g in data["expected_contacts"]]


def _place_palm(obj, T, gap_m, max_m=0.08, seat=None, iters=40, hair_m=0.02e-3):
    """``T`` moved along its palm normal until the palm is ``gap_m`` from the object, or
    None (sphere tracing: a move along the normal by the distance error never overshoots a
    convex gap; a few iterations settle non-convex ones). ``seat``: instead of the palm,
    ``(links, P)``: the nearest of those links, posed by ``P`` in the palm frame. ``hair_m``
    is added to the gap (by default a hair over it, so a file's 0.01 mm rounding keeps it)."""
    T = T.copy()
    n = T[:3, 0]
    moved = 0.0
    gap_m += hair_m

    def dist(T):
        if seat is None:
            return obj.distance("palm", T)
        links, P = seat
        return min(obj.distance(ln, T @ P[ln]) for ln in links)

    for _ in range(iters):
        d = dist(T)
        err = d - gap_m
        if abs(err) < 0.005e-3:
            return T
        step = err if d > 0 else min(err, -0.5e-3)
        T[:3, 3] += n * step
        moved += step
        if abs(moved) > max_m:
            return None
    return T if abs(dist(T) - gap_m) < 0.05e-3 else None


def _turned(T, c, yaw_deg):
    """``T`` (palm in the object frame) turned by ``yaw_deg`` about the line through ``c``
    along its own palm normal (+x)."""
    if yaw_deg == 0.0:
        return T.copy()
    n = T[:3, 0]
    a = np.radians(yaw_deg)
    K = np.array([[0, -n[2], n[1]], [n[2], 0, -n[0]], [-n[1], n[0], 0]])
    Rn = np.eye(3) + np.sin(a) * K + (1 - np.cos(a)) * K @ K     # Rodrigues
    out = np.eye(4)
    out[:3, :3] = Rn @ T[:3, :3]
    out[:3, 3] = c + Rn @ (T[:3, 3] - c)
    return out


def _retreat(obj, T, P, links, clear_m, max_m=0.015):
    """``T`` moved back along its palm normal until every one of ``links`` (posed by ``P`` in
    the palm frame) is ``clear_m`` from the object, or None beyond ``max_m``: where the open
    hand's knuckles or thumb base meet the object before the palm does, the palm stops short
    of it."""
    T = T.copy()
    back = 0.0
    for _ in range(20):
        d = min(obj.distance(ln, T @ P[ln]) for ln in links)
        if d >= clear_m - 0.005e-3:
            return T
        step = clear_m - d + 0.01e-3
        T[:3, 3] -= T[:3, 0] * step
        back += step
        if back > max_m:
            return None
    return None


def _auto_grasp(kin, obj, T, start, digits, lim, touch_m, step_deg, self_pairs):
    """Close ``digits`` from ``start`` [deg] (module docstring, step 3); returns the closed
    actuators [deg] and per link its signed distance [m] at the end."""
    a = dict(start)
    stage_of = {ln: (d, j) for d in digits for j, (_, lns) in enumerate(DIGIT_CHAINS[d])
                for ln in lns}
    active = {act: a[act] < lim[act][1] - 1e-9 for d in digits for act, _ in DIGIT_CHAINS[d]}
    step = {d: step_deg for d in digits}
    links = list(stage_of)

    def measure(vals):
        P = kin.forward_actuators(np.radians([vals[k] for k in ACTUATOR_NAMES]))
        return P, {ln: obj.distance(ln, T @ P[ln]) for ln in links}

    P, dist = measure(a)
    for _ in range(_MAX_STEPS):
        moving = [d for d in digits if any(active[act] for act, _ in DIGIT_CHAINS[d])]
        if not moving:
            break
        trial = dict(a)
        for d in moving:
            for act, _ in DIGIT_CHAINS[d]:
                if active[act]:
                    trial[act] = min(lim[act][1], a[act] + step[d])
        P2, dist2 = measure(trial)
        hit = {(c.link_a, c.link_b) for c in self_pairs(P2)}
        for d in moving:
            dl = [ln for ln in links if stage_of[ln][0] == d]
            acts = [act for act, _ in DIGIT_CHAINS[d]]
            if any(d in (x.split("_")[0], y.split("_")[0]) for x, y in hit):
                for act in acts:                       # into the hand: stop where it was
                    active[act] = False
                continue
            if min(dist2[ln] for ln in dl) < -PEN_TOL_MM * 1e-3:
                step[d] /= 2.0                          # too deep: retry with half the step
                if step[d] < MIN_STEP_DEG:
                    for act in acts:
                        active[act] = False
                continue
            for act in acts:
                a[act] = trial[act]
                if a[act] >= lim[act][1] - 1e-9:
                    active[act] = False
            for ln in dl:
                dist[ln] = dist2[ln]
                if dist2[ln] <= touch_m:
                    for act, _ in DIGIT_CHAINS[d][:stage_of[ln][1] + 1]:
                        active[act] = False
    P, dist = measure(a)
    return a, P, dist


def synthesize_wrap_grasp(data: dict, kin, hc=None, *, offsets_mm=(-12, -6, 0, 6, 12),
                          thumb_abd_deg=None, palm_gap_mm: float | None = None,
                          clear_mm: float | None = None, touch_mm: float = 0.5,
                          step_deg: float = 2.0, squeeze_deg: float = 10.0, mu: float = 0.8,
                          seed: int = 0, max_approach_tries: int = 40, yaw_deg=(0.0,)):
    """``data`` with a new wrap grasp (module docstring). ``thumb_abd_deg``: the thumb
    abductions tried (default: the posture's own and five across its range, when the thumb
    is a contact digit). ``yaw_deg``: turns of the palm about its normal through the
    object's centroid tried [deg] (each then with the grid). The search is a grid and draws
    nothing at random (``seed`` is kept for the planners' common call). Returns ``(new data,
    WrapFit)``; raises ValueError when no placement closes."""
    from dexgrasp.grasping.approach import (
        DEFAULT_MARGIN_MM,
        PALM_MARGIN_MM,
        clear_approach,
        object_envelope_mm,
    )
    from dexgrasp.grasping.thumb import _setup
    from dexgrasp.metrics.grasp_quality import contacts_from_points, ferrari_canny_l1
    hc, lim, _rng, eff, gi, si, T_op = _setup(data, kin, hc, seed)
    obj = _Object(data["object"], hc)
    env = object_envelope_mm(data["object"])
    palm_gap_mm = PALM_MARGIN_MM + env if palm_gap_mm is None else palm_gap_mm
    clear_mm = DEFAULT_MARGIN_MM + env if clear_mm is None else clear_mm
    groups = _groups(data)
    digits = tuple(d for d in DIGIT_CHAINS if any(ln.split("_")[0] == d for g in groups
                                                   for ln in g.links))
    if not digits:
        raise ValueError("no digit in expected_contacts to close")
    uses_palm = any("palm" in g.links for g in groups)
    pre, grasp0 = eff[0], eff[gi]
    if thumb_abd_deg is None:
        lo_t, hi_t = lim["thumb_abd"]
        thumb_abd_deg = ((grasp0["thumb_abd"], *np.linspace(lo_t, hi_t, 5))
                         if "thumb" in digits else (grasp0["thumb_abd"],))
    moving_links = {ln for d in digits for _, lns in DIGIT_CHAINS[d] for ln in lns}
    pairs = [p for p in hc.pairs if moving_links & set(p)]

    def self_pairs(P):
        return hc.check({n: P[n] for n in hc.links}, pairs=pairs,
                        min_depth=PEN_TOL_MM * 1e-3)

    xs = (0.0,) if uses_palm else offsets_mm
    cands, tried, closed = [], 0, 0
    for yaw, dx in itertools.product(yaw_deg, xs):
        T_y = _turned(T_op, obj.centroid, float(yaw))
        R = T_y[:3, :3]
        for dy, dz in itertools.product(offsets_mm, offsets_mm):
            T = T_y.copy()
            T[:3, 3] = T_y[:3, 3] + R @ (np.array([dx, dy, dz], float) * 1e-3)
            if uses_palm:
                T = _place_palm(obj, T, palm_gap_mm * 1e-3)
                if T is None:
                    continue
            for tabd in thumb_abd_deg:
                tried += 1
                start = dict(grasp0)
                start["thumb_abd"] = float(tabd)
                for d in digits:
                    for act, _ in DIGIT_CHAINS[d]:
                        start[act] = float(min(pre[act], grasp0[act]))
                P = kin.forward_actuators(np.radians([start[k] for k in ACTUATOR_NAMES]))
                for d in digits:      # a digit whose pregrasp overlaps the object opens
                    dl = [ln for _, lns in DIGIT_CHAINS[d] for ln in lns]
                    if min(obj.distance(ln, T @ P[ln]) for ln in dl) < clear_mm * 1e-3:
                        for act, _ in DIGIT_CHAINS[d]:
                            start[act] = float(lim[act][0])
                P = kin.forward_actuators(np.radians([start[k] for k in ACTUATOR_NAMES]))
                if self_pairs(P):
                    continue
                Tc = _retreat(obj, T, P, [ln for ln in hc.links if ln != "palm"],
                              clear_mm * 1e-3)
                if Tc is None:
                    continue
                a, P, dist = _auto_grasp(kin, obj, Tc, start, digits, lim, touch_mm * 1e-3,
                                         step_deg, self_pairs)
                closed += 1
                if uses_palm:
                    dist["palm"] = obj.distance("palm", Tc @ P["palm"]) - palm_gap_mm * 1e-3
                touching = sorted(ln for ln, dv in dist.items() if dv <= touch_mm * 1e-3)
                met = sum(g.unmet(touching) is None for g in groups)
                pts, nrm = [], []
                for ln in touching:
                    q, nv = obj.witness(ln, Tc @ P[ln])
                    pts.append(q)
                    nrm.append(nv)
                eps = 0.0
                if len(pts) >= 2:
                    m = contacts_from_points(pts, nrm)
                    eps = float(ferrari_canny_l1(m.points, m.normals, mu, obj.centroid))
                key = (met, round(eps, 4), len(touching))
                cands.append((key, Tc, a, start, touching, (dx, dy, dz, yaw), float(tabd),
                              max(0.0, -min(dist.values()))))
    if not cands:
        raise ValueError("no placement of the palm closes a collision-free grasp")
    cands.sort(key=lambda c: c[0], reverse=True)
    first = None
    for rank in range(min(len(cands), max_approach_tries)):
        cand = cands[rank]
        out = _write(data, cand, digits, lim, gi, si, squeeze_deg)
        # the sweep measures python-fcl's distance less the object's envelope
        cleared, fix = clear_approach(out, kin=kin, hc=hc, margin_mm=clear_mm - env,
                                      palm_margin_mm=palm_gap_mm - env)
        if not fix.blocked:
            break
        first = first or fix
    else:
        worst = ", ".join(f"{ln} {first.after.links[ln][0]:+.1f} mm" for ln in first.blocked)
        raise ValueError(f"none of the best {min(len(cands), max_approach_tries)} of "
                         f"{len(cands)} closed grasps has an approach that clears the object "
                         f"(the best one's approach comes too close with {worst})")
    (met, eps, _), T, a, start, touching, shift, tabd, pen = cand
    fit = WrapFit(int(met), len(groups), float(eps), tuple(touching),
                  tuple(round(float(v), 1) for v in shift[:3]), round(tabd, 2),
                  round(pen * 1e3, 3), tried, closed, rank, round(fix.after.min_mm, 2),
                  round(float(shift[3]), 2))
    feix = data.get("feix", {})
    cleared["notes"] = (
        f"Feix #{feix.get('id')} {feix.get('name')}: wrap grasp planned by `dexgrasp plan "
        f"wrap` (kinematic auto-grasp, python-fcl): palm "
        f"{f'turned {fit.yaw_deg:g} deg about its normal, ' if fit.yaw_deg else ''}moved "
        f"{list(fit.palm_shift_mm)} mm in its frame{' and onto the object' if uses_palm else ''}"
        f", thumb_abd "
        f"{fit.thumb_abd_deg:g} deg; {fit.groups_met} of {fit.groups} contact groups met by "
        f"{', '.join(touching)}; epsilon {fit.epsilon:g} (L1, mu {mu:g}); worst penetration "
        f"{fit.penetration_mm:g} mm; approach clearance {fit.approach_min_mm:g} mm "
        f"(candidate {rank + 1} of {len(cands)} by score); squeeze {squeeze_deg:g} deg past "
        f"contact.")
    return cleared, fit


def _write(data, cand, digits, lim, gi, si, squeeze_deg) -> dict:
    """``data`` with candidate ``cand``'s palm pose and actuators in its keyframes."""
    from dexgrasp.library.posture import hand_pose_mapping
    _key, T, a, start, touching, _shift, tabd, _pen = cand
    out = copy.deepcopy(data)
    out["hand_pose"] = hand_pose_mapping(T)
    touched_digits = {ln.split("_")[0] for ln in touching}
    for i, kf in enumerate(out["keyframes"]):
        vals = dict(kf["actuators_deg"])
        if "thumb" in digits:
            vals["thumb_abd"] = round(tabd, 2)
        for d in digits:
            for act, _ in DIGIT_CHAINS[d]:
                if i < gi:
                    v = start[act]
                elif i < si:
                    v = a[act]
                else:
                    v = a[act] + (squeeze_deg if d in touched_digits else 0.0)
                vals[act] = round(float(np.clip(v, *lim[act])), 2)
        kf["actuators_deg"] = vals
    return out
