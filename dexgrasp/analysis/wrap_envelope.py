"""Which bars the four fingers can enclose against the palm: the hand's wrap envelope.

A palm grasp without the thumb (Feix #15 Fixed Hook; #5 Light Tool, whose thumb is optional)
can hold an object in every direction only if the fingers and the palm *enclose* it:
with gravity off, as in the ``dexgrasp`` and DexGraspBench protocols, nothing else pushes
back. This analysis asks, kinematically, for a bar (a cylinder of diameter ``d``, its axis
across the fingers along the palm's +y) how well the palm and the four fingers can enclose it:

1. **Placement.** The bar's axis at height ``z`` along the palm (palm frame, +z distal) over a
   grid from the wrist to past the fingertips; at each ``z`` it is lowered along -x (the palm
   normal) onto the open hand (fingers straight, abductions 0) until the palm or a phalanx is
   ``gap_mm`` from it. Off the palm that seats it on the fingers, as a hook holds a handle.
2. **Closing.** The four fingers close from open as GraspIt!'s auto-grasp does
   (:func:`dexgrasp.grasping.wrap._auto_grasp`: a proximal phalanx on the bar stops the MCP,
   the middle and distal phalanges keep curling through the coupled PIP-DIP crank; kinematic,
   python-fcl against the hand's collision meshes; a finger that would close into another
   finger or the palm stops). The thumb is left out altogether, as if absent: its links
   neither touch the bar nor stop a finger; with ``thumb=True`` (``dexgrasp hand wrap
   --thumb``) it closes too, its flexion actuators from 0 at five abductions, for the wrap it
   completes.
3. **Enclosure.** Each link within ``touch_mm`` of the bar is a contact pushing the bar along the
   bar's inward surface normal ``n_i`` there (the bar is a 64-sided prism: its face normals, 5.6
   deg apart, and two contacts on opposite faces face each other exactly). In the bar's
   cross-section (the palm's x-z plane) the bar can move along a direction ``u`` without pressing
   into any link when ``u . n_i >= 0`` for every contact. ``escape`` = max over unit ``u`` of
   min_i ``u . n_i``: negative when the contact normals positively span the plane (the bar is
   *enclosed*: with no friction at all, every planar motion presses into a link), positive when a
   sector of directions lets it out; that sector's width and middle direction are reported (angle
   in the palm's x-z plane: 0 = +x, away from the palm; 90 = +z, distal; 180 = into the palm; 270
   = -z, towards the wrist). Beside it the Ferrari-Canny epsilon (L1, unit normal forces,
   friction ``mu``; :mod:`dexgrasp.metrics.grasp_quality`) of the same contacts about the bar's
   centre, which friction can make positive where the bar is not enclosed.

Per diameter the placement with the most negative ``escape`` (then the larger epsilon, then
more contacts) is the hand's best. Kinematic and rigid: the physics (motor stall, PyBullet's
contact margin) decides whether a grasp holds (``dexgrasp library check``); this says where
geometry alone leaves a way out. Frames: palm frame; mm and degrees in the results.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass

import numpy as np

from dexgrasp.hand.names import ACTUATOR_NAMES

__all__ = ["BarWrap", "WrapEnvelope", "wrap_envelope", "escape_sector", "DEFAULT_DIAMETERS_MM"]

DEFAULT_DIAMETERS_MM = (10.0, 15.0, 20.0, 25.0, 30.0, 40.0, 50.0, 60.0)
FINGERS = ("index", "middle", "ring", "little")
_BAR_LENGTH_M = 0.20       # longer than the four fingers are wide, so no end cap is touched
_SECTIONS = 64


def escape_sector(normals_xz, step_deg: float = 0.25) -> tuple[float, float, float | None]:
    """``(escape, open_deg, middle_deg)`` of planar contact normals ``normals_xz`` (k, 2; the
    force directions on the object, any length > 0) over unit directions ``u`` sampled every
    ``step_deg``: ``escape`` = max_u min_i u . n_i (< 0: the normals positively span the
    plane; no contacts: 1; exact, the samples joined by the normals and their pairwise
    bisectors, where the maximum lies), ``open_deg`` the width of the directions with
    min_i u . n_i > 0 and ``middle_deg`` their circular mean (None when there are none)."""
    n = np.asarray(normals_xz, float).reshape(-1, 2)
    th = np.radians(np.arange(0.0, 360.0, step_deg))
    u = np.stack([np.cos(th), np.sin(th)], axis=1)
    if len(n) == 0:
        return 1.0, 360.0, None
    n = n / np.linalg.norm(n, axis=1, keepdims=True)
    g = (u @ n.T).min(axis=1)
    # the maximum of a minimum of cosines lies on one of the normals or where two of them
    # cross (a bisector of a pair): evaluated there exactly, besides the sampled directions
    a = np.arctan2(n[:, 1], n[:, 0])
    i, j = np.triu_indices(len(a), 1)
    cand = np.concatenate([a, (a[i] + a[j]) / 2.0, (a[i] + a[j]) / 2.0 + np.pi])
    uc = np.stack([np.cos(cand), np.sin(cand)], axis=1)
    escape = float(max(g.max(), (uc @ n.T).min(axis=1).max()))
    free = g > 1e-9
    if not free.any():
        return escape, 0.0, None
    mid = float(np.degrees(np.arctan2(u[free, 1].sum(), u[free, 0].sum())) % 360.0)
    return escape, float(free.sum() * step_deg), mid


@dataclass(frozen=True)
class BarWrap:
    """One bar placement closed: diameter and placement [mm] (bar axis at palm-frame x, z),
    the closing actuators where they stopped [deg] (with the thumb, its abduction too), the
    links touching, ``escape`` (module docstring; < 0 enclosed), the open sector [deg] and
    its middle direction [deg] in the palm's x-z plane, and the Ferrari-Canny epsilon."""

    diameter_mm: float
    z_mm: float
    x_mm: float
    contact_links: tuple
    escape: float
    open_deg: float
    open_middle_deg: float | None
    epsilon: float
    actuators_deg: dict

    @property
    def enclosed(self) -> bool:
        return self.escape < 0.0


@dataclass(frozen=True)
class WrapEnvelope:
    """Per diameter the best placement, and every placement closed (``placements``);
    ``thumb``: whether the thumb closed too; ``unplaced_mm``: the diameters at which every
    start had the open thumb inside the bar."""

    best: tuple
    placements: tuple
    mu: float
    gap_mm: float
    touch_mm: float
    thumb: bool = False
    unplaced_mm: tuple = ()     # diameters with no placement (the open thumb inside the bar)

    def to_dict(self) -> dict:
        return {"mu": self.mu, "gap_mm": self.gap_mm, "touch_mm": self.touch_mm,
                "thumb": self.thumb, "unplaced_diameters_mm": list(self.unplaced_mm),
                "best": [asdict(b) | {"enclosed": b.enclosed} for b in self.best],
                "placements": [asdict(b) | {"enclosed": b.enclosed} for b in self.placements]}


def _bar(diameter_m: float):
    import trimesh
    return trimesh.creation.cylinder(radius=diameter_m / 2.0, height=_BAR_LENGTH_M,
                                     sections=_SECTIONS)


# the bar's frame in the palm frame: its axis (bar z) along the palm's +y
_R_PALM_BAR = np.array([[1.0, 0.0, 0.0], [0.0, 0.0, 1.0], [0.0, -1.0, 0.0]])


def _palm_in_bar(x_m: float, y_m: float, z_m: float) -> np.ndarray:
    """The palm frame in the bar's frame for a bar centred at palm-frame (x, y, z)."""
    T_pb = np.eye(4)
    T_pb[:3, :3] = _R_PALM_BAR
    T_pb[:3, 3] = (x_m, y_m, z_m)
    return np.linalg.inv(T_pb)


def wrap_envelope(kin, hc=None, *, diameters_mm=DEFAULT_DIAMETERS_MM, z_mm=None,
                  lift_mm=(0.0, 4.0, 8.0), thumb: bool = False, thumb_abd_deg=None,
                  gap_mm: float = 0.25, touch_mm: float = 0.5, step_deg: float = 2.0,
                  mu: float | None = None) -> WrapEnvelope:
    """The wrap envelope of ``kin``'s hand (module docstring). ``z_mm``: bar heights along
    the palm tried [mm] (default every 5 mm from the wrist to past the fingertips);
    ``gap_mm``: how far above the open hand the bar is seated; ``lift_mm``: heights above
    that seat tried too [mm] (a bar held up in the fingers' curl, off the palm); ``thumb``:
    close the thumb too (its flexion actuators from 0, at each of ``thumb_abd_deg``, default
    five across its range; a start whose thumb is inside the bar is skipped), for the wrap
    the thumb completes; ``touch_mm``: a link this close is a contact; ``mu``: friction of
    the epsilon (default the world configuration's)."""
    from dexgrasp.grasping.check import _hand_collision
    from dexgrasp.grasping.wrap import DIGIT_CHAINS, _auto_grasp, _Object, _place_palm
    from dexgrasp.library.posture import actuator_limits_deg
    from dexgrasp.metrics.grasp_quality import contacts_from_points, ferrari_canny_l1
    from dexgrasp.sim.world import WorldConfig
    diameters = [float(d) for d in diameters_mm]
    if not diameters or min(diameters) <= 0:
        raise ValueError("bar diameters must be > 0 mm")
    mu = WorldConfig().friction if mu is None else float(mu)
    hc = hc or _hand_collision(kin.spec)
    lim = actuator_limits_deg()
    digits = FINGERS + (("thumb",) if thumb else ())
    if not thumb:
        abds = (0.0,)
    elif thumb_abd_deg is None:
        abds = tuple(float(v) for v in np.linspace(*lim["thumb_abd"], 5))
    else:
        abds = tuple(float(v) for v in thumb_abd_deg)
    P0 = kin.forward_actuators(np.zeros(len(ACTUATOR_NAMES)))
    seat = ["palm"] + [f"{f}_{s}" for f in FINGERS for s in ("proximal", "middle", "distal")]
    tips = [P0[f"{f}_distal"][:3, 3] for f in FINGERS]
    y_mid = float(np.mean([P0[f"{f}_proximal"][1, 3] for f in FINGERS]))
    if z_mm is None:
        z_top = max(t[2] for t in tips) * 1e3 + 20.0
        z_mm = np.arange(0.0, z_top + 1e-9, 5.0)
    moving = {ln for d in digits for _, lns in DIGIT_CHAINS[d] for ln in lns}
    thumb_links = [ln for _, lns in DIGIT_CHAINS["thumb"] for ln in lns]
    # without the thumb it is left out altogether: not an obstacle to the fingers either
    pairs = [p for p in hc.pairs if moving & set(p)
             and (thumb or not any(ln.startswith("thumb") for ln in p))]

    def self_pairs(P):
        return hc.check({n: P[n] for n in hc.links}, pairs=pairs, min_depth=0.3e-3)

    def close(obj, d, z, x, abd):
        """The digits closed on bar ``d`` [mm] centred at palm-frame (x [m], z [mm]), or
        None when the open thumb starts inside it."""
        T = _palm_in_bar(x, y_mid, z * 1e-3)
        start = {k: 0.0 for k in ACTUATOR_NAMES}
        start["thumb_abd"] = abd
        if thumb:
            Ps = kin.forward_actuators(np.radians([start[k] for k in ACTUATOR_NAMES]))
            if min(obj.distance(ln, T @ Ps[ln]) for ln in thumb_links) < 0.0:
                return None
        a, P, dist = _auto_grasp(kin, obj, T, start, digits, lim, touch_mm * 1e-3, step_deg,
                                 self_pairs)
        dist["palm"] = obj.distance("palm", T @ P["palm"])
        touching = sorted(ln for ln, dv in dist.items() if dv <= touch_mm * 1e-3)
        pts, nrm = [], []
        for ln in touching:
            q, nv = obj.witness(ln, T @ P[ln])
            pts.append(q)
            nrm.append(nv)
        R_pb = np.linalg.inv(T)[:3, :3]
        n_palm = [R_pb @ np.asarray(nv) for nv in nrm]
        # an end cap's normal (along the bar) says nothing about the cross-section
        escape, open_deg, mid = escape_sector([(nv[0], nv[2]) for nv in n_palm
                                               if np.hypot(nv[0], nv[2]) > 0.5])
        eps = 0.0
        if len(pts) >= 2:
            m = contacts_from_points(pts, nrm)
            eps = float(ferrari_canny_l1(m.points, m.normals, mu, np.zeros(3)))
        acts = [act for dg in digits for act, _ in DIGIT_CHAINS[dg]]
        acts += ["thumb_abd"] if thumb else []
        return BarWrap(
            d, round(float(z), 2), round(x * 1e3, 2), tuple(touching), round(escape, 4),
            round(open_deg, 2), None if mid is None else round(mid, 1), round(eps, 4),
            {k: round(float(a[k]), 2) for k in acts})

    rows, best, none = [], [], []
    for d in diameters:
        obj = _Object(None, hc, meshes=[_bar(d * 1e-3)])
        mine = []
        for z in z_mm:
            # lowered from well above the palm onto the open hand (sphere tracing)
            x0 = 0.15 + d * 1e-3
            T = _place_palm(obj, _palm_in_bar(x0, y_mid, z * 1e-3), gap_mm * 1e-3,
                            max_m=x0 + 0.10, seat=(seat, P0), iters=60, hair_m=0.0)
            if T is not None:
                x = float(np.linalg.inv(T)[0, 3])    # the bar's centre, palm frame x [m]
                for lift in lift_mm:
                    for abd in abds:
                        b = close(obj, d, z, x + lift * 1e-3, abd)
                        if b is not None:
                            mine.append(b)
        rows.extend(mine)
        if mine:
            best.append(min(mine, key=lambda b: (b.escape, -b.epsilon, -len(b.contact_links))))
        else:
            none.append(d)
    return WrapEnvelope(tuple(best), tuple(rows), mu, gap_mm, touch_mm, thumb, tuple(none))
