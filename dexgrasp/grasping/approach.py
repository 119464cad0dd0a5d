"""Collision-free approaches: sweep the palm's approach against the object, open what hits it.

The validation rollout (:func:`dexgrasp.grasping.check.check_posture`) places the hand at the
first keyframe's shape (the pregrasp) with the palm retreated by ``approach.offset_mm`` (palm
frame) and moves the palm in a straight line to ``hand_pose`` in ``approach.duration_s``; the
digits keep the pregrasp shape until the next keyframe closes them. An approach that runs into
the object presses it before any grasp exists: the default protocol's fixture carries that
force (``approach_contact_n``), a free object (``dexgraspbench``) is knocked away.

:func:`sweep_approach` checks that motion kinematically: at ``samples`` evenly spaced palm
positions on the path (0 = start, 1 = the grasp pose) every link of the hand in the pregrasp
shape is tested against the object's collision parts with python-fcl (signed distance:
negative is penetration). The signed distance is 1-Lipschitz in the palm's translation, so the
sampled minimum is within half a step of the path's true one (1 mm for the library's 40 mm
approaches at 21 samples). :func:`clear_approach` then edits the first keyframe so the path
keeps ``margin`` from the object:

- a digit whose links come closer is *opened*: its flexion actuators (thumb: CMC, MCP, IP;
  fingers: MCP, PIP) are scaled towards their open limit by the largest factor that clears the
  whole path (bisection; each digit's links depend on its own actuators only, so digits are
  cleared independently). Abduction is kept. The later keyframes get the digit's former values
  written out, so the grasp and squeeze targets are unchanged: the digit now closes onto the
  object in the grasp stage instead of arriving with the palm;
- the palm (which keeps only ``PALM_MARGIN_MM``: a palm-opposition grasp lands it on the
  object) and a digit that still hits with its flexion fully open cannot be cleared by the
  shape: with ``retreat=True`` the grasp pose itself is moved back along the approach
  direction by the smallest distance (bisection, up to ``max_retreat_mm``) that clears them.
  That changes the grasp, so it is opt-in; without it they are listed as ``blocked``.

The distances are python-fcl's less the object's extra contact envelope in PyBullet
(:func:`object_envelope_mm`, measured with a probe): an object of several convex parts is a
Bullet compound shape, whose parts keep Bullet's default 1 mm margin
(``changeDynamics(collisionMargin=...)`` only reaches a single-shape base), so PyBullet makes it
touch 0.9 mm earlier than a one-part object at ``WorldConfig.collision_margin_m`` (some
one-part meshes measure the same); the margins below hold for objects it models as given.

Deterministic; no dynamics (the envelope is a PyBullet closest-point query). Judge the edited
file with ``dexgrasp library check`` (both protocols) since a digit that used to press the
fixed object may have been what held it.
"""

from __future__ import annotations

import copy
import math
from functools import lru_cache
from typing import NamedTuple

import numpy as np

from dexgrasp.hand.names import ACTUATOR_NAMES, LINK_NAMES

__all__ = ["ApproachSweep", "ApproachFix", "sweep_approach", "clear_approach",
           "object_envelope_mm", "DEFAULT_MARGIN_MM", "PALM_MARGIN_MM", "DEFAULT_SAMPLES",
           "FLEXION"]

#: clearance kept between every digit link and the object along the approach [mm]: the digits
#: are multibody links whose convex shapes keep Bullet's 1 mm margin (``WorldConfig.
#: collision_margin_m`` does not reach them), the object its 0.1 mm (plus
#: :func:`object_envelope_mm`), and 0.5 mm to spare. Measured: #20's thumb pad took 63 N from
#: the pen (envelope 0.9 mm) at a python-fcl gap of 1.99 mm (1 + 0.1 + 0.9 = 2.0 mm), while
#: #4's thumb and #15's fingers at 2.0 mm from one-part objects stay untouched
DEFAULT_MARGIN_MM = 1.6
#: clearance kept by the palm [mm]: in a palm-opposition grasp it is meant to land on the
#: object at the end of the approach, but not to be driven into it (the palm is the base body,
#: whose margin is 0.1 mm: #3 and #30 retreated to 0.5 mm arrive without contact)
PALM_MARGIN_MM = 0.5
#: palm positions checked along the approach path (both ends included)
DEFAULT_SAMPLES = 21
#: largest retreat of the grasp pose along the approach direction with ``retreat=True`` [mm]
MAX_RETREAT_MM = 30.0
#: the file's precision on positions and angles (0.01 mm / 0.01 deg) as a distance [mm]
FILE_TOL_MM = 0.01
_BISECT = 12            # bisection steps: 2^-12 of the range

#: the flexion actuators of each digit, opened to clear a digit
FLEXION = {"thumb": ("thumb_cmc", "thumb_mcp", "thumb_ip"),
           **{f: (f"{f}_mcp", f"{f}_pip") for f in ("index", "middle", "ring", "little")}}


class ApproachSweep(NamedTuple):
    """Per link the smallest signed distance to the object over the path [mm] (python-fcl's,
    less :func:`object_envelope_mm`) and where on the path (0 = start, 1 = grasp pose) it
    occurs; ``min_mm`` over all links."""

    min_mm: float
    links: dict            # {link: (distance_mm, path_fraction)}

    def hits(self, margin_mm: float = DEFAULT_MARGIN_MM,
             palm_margin_mm: float = PALM_MARGIN_MM) -> list[str]:
        """Links closer to the object than their margin somewhere on the path (less
        :data:`FILE_TOL_MM`, so a pose cleared exactly to the margin and written at the file's
        0.01 mm precision is not flagged again)."""
        return [ln for ln, (d, _) in self.links.items()
                if d < (palm_margin_mm if ln == "palm" else margin_mm) - FILE_TOL_MM]


class ApproachFix(NamedTuple):
    """What :func:`clear_approach` did: the sweep before and after, each opened digit with
    its scale on the pregrasp flexion (1 = unchanged, 0 = fully open), the retreat of the
    grasp pose [mm], and the links still closer than the margin (``blocked``)."""

    before: ApproachSweep
    after: ApproachSweep
    opened: dict           # {digit: scale}
    retreat_mm: float
    blocked: tuple

    def to_dict(self) -> dict:
        r = lambda d: {ln: {"distance_mm": round(v, 2), "path_fraction": round(s, 3)}  # noqa: E731
                       for ln, (v, s) in d.links.items()}
        return {"min_before_mm": round(self.before.min_mm, 2),
                "min_after_mm": round(self.after.min_mm, 2),
                "opened": {k: round(v, 4) for k, v in self.opened.items()},
                "retreat_mm": round(self.retreat_mm, 2), "blocked": list(self.blocked),
                "before": r(self.before), "after": r(self.after)}


#: probe sphere radius [m] and the python-fcl gap it is placed at [m], for
#: :func:`object_envelope_mm`
_PROBE_R_M, _PROBE_GAP_M = 5e-3, 3e-3


def _probe_directions() -> np.ndarray:
    """The 26 unit directions of a cube's faces, edges and corners."""
    d = np.array([(x, y, z) for x in (-1, 0, 1) for y in (-1, 0, 1) for z in (-1, 0, 1)
                  if (x, y, z) != (0, 0, 0)], float)
    return d / np.linalg.norm(d, axis=1, keepdims=True)


@lru_cache(maxsize=256)
def object_envelope_mm(name: str) -> float:
    """How much earlier than python-fcl's geometry plus the world's margin PyBullet makes
    object ``name`` touch [mm], measured (0 for an object PyBullet models as given).

    A sphere (exact in both engines) is placed around the object in 26 directions, each at a
    python-fcl gap of 3 mm; PyBullet's closest distance to the object, loaded with the check's
    contact properties (the default ``WorldConfig``'s margin), is subtracted,
    and the world margin that a one-part object carries (which the sweep's margins already
    cover) is taken off; the largest over the directions, to 0.1 mm (below that it is the
    facets' numerical noise), is the envelope. Two things make it
    non-zero: an object of several convex parts is a Bullet compound, whose parts keep Bullet's
    default 1 mm margin (``changeDynamics`` sets the compound's margin only: 0.9 mm), and some
    one-part meshes measure the same (the pen, the computer mouse; not traced further)."""
    import fcl
    import pybullet as p

    from dexgrasp.collision.self_collision import fcl_geometry
    from dexgrasp.grasping.check import _object_mesh, object_collision_parts
    from dexgrasp.objects.catalog import object_urdf
    from dexgrasp.sim.world import World, WorldConfig
    cfg = WorldConfig()
    parts = [fcl.CollisionObject(fcl_geometry(m), fcl.Transform())
             for m in object_collision_parts(name)]
    mesh = _object_mesh(name)
    c = np.asarray(mesh.bounds, float).mean(axis=0)
    reach = float(np.linalg.norm(np.asarray(mesh.vertices) - c, axis=1).max())
    sphere = fcl.CollisionObject(fcl.Sphere(_PROBE_R_M), fcl.Transform())

    def fcl_gap(x):
        sphere.setTransform(fcl.Transform(np.eye(3), x))
        return min(fcl.distance(sphere, o, fcl.DistanceRequest(), fcl.DistanceResult())
                   for o in parts)

    w = World(cfg)
    try:
        body = p.loadURDF(str(object_urdf(name)), [0, 0, 0], physicsClientId=w.cid)
        w.set_contact_properties(body, [-1])
        col = p.createCollisionShape(p.GEOM_SPHERE, radius=_PROBE_R_M, physicsClientId=w.cid)
        probe = p.createMultiBody(0, col, physicsClientId=w.cid)
        worst = 0.0
        for u in _probe_directions():
            x = c + u * (reach + _PROBE_R_M + _PROBE_GAP_M)
            for _ in range(3):      # walk in along u to a 3 mm python-fcl gap
                x = x - u * (fcl_gap(x) - _PROBE_GAP_M)
            g = fcl_gap(x)
            p.resetBasePositionAndOrientation(probe, x.tolist(), [0, 0, 0, 1],
                                              physicsClientId=w.cid)
            pts = p.getClosestPoints(body, probe, 0.05, physicsClientId=w.cid)
            if pts:
                worst = max(worst, g - min(q[8] for q in pts) - cfg.collision_margin_m)
    finally:
        w.close()
    return round(1e3 * worst, 1)   # 0.1 mm: below that it is the facets' numerical noise


def _digit(link: str) -> str:
    return link.split("_")[0]


def _pose_T(data) -> tuple[np.ndarray, np.ndarray]:
    """``(T_object_palm, approach offset [m] in the palm frame)`` of a raw posture mapping."""
    from dexgrasp.library.posture import POSTURE_SCHEMA, apply_defaults, hand_pose_matrix
    d = apply_defaults(copy.deepcopy(data), POSTURE_SCHEMA)
    hp = d["hand_pose"]
    T = hand_pose_matrix(hp)
    return T, np.asarray(d["approach"]["offset_mm"], float) * 1e-3


def _pregrasp_deg(data) -> dict:
    from dexgrasp.grasping.plan import effective_actuators
    return effective_actuators(data["keyframes"])[0]


class _Sweeper:
    """The object's geometry and the path, for repeated link-clearance queries."""

    def __init__(self, data, kin, hc, samples):
        from dexgrasp.grasping.check import _object_mesh
        self.kin, self.hc = kin, hc
        self.mesh = _object_mesh(data["object"])
        self.envelope_mm = object_envelope_mm(data["object"])
        self.s = np.linspace(0.0, 1.0, samples)
        self.T, self.offset = _pose_T(data)

    def _object_in_palm(self, s: float, retreat_m: float) -> np.ndarray:
        """The object's pose in the palm frame at path fraction ``s`` (palm retreated by
        ``(1 - s) * offset`` plus ``retreat_m`` along the approach direction)."""
        back = (1.0 - s) * self.offset + retreat_m * _unit(self.offset)
        T_op = self.T.copy()
        T_op[:3, 3] = self.T[:3, 3] + self.T[:3, :3] @ back
        return np.linalg.inv(T_op)

    def links(self, deg: dict, links, retreat_m: float = 0.0) -> dict:
        """``{link: (min signed distance [mm], path fraction)}`` for ``links`` in shape
        ``deg`` [deg]."""
        fk = self.kin.forward_actuators(np.radians([deg[n] for n in ACTUATOR_NAMES]))
        out = {}
        for s in self.s:
            T_po = self._object_in_palm(float(s), retreat_m)
            for ln in links:
                d = 1e3 * self.hc.clearance(ln, fk[ln], self.mesh, T_po) - self.envelope_mm
                if ln not in out or d < out[ln][0]:
                    out[ln] = (float(d), float(s))
        return out


def _unit(v) -> np.ndarray:
    n = float(np.linalg.norm(v))
    return np.asarray(v, float) / n if n > 0 else np.array([-1.0, 0.0, 0.0])


def _sweep(sw: _Sweeper, deg: dict, retreat_m: float = 0.0) -> ApproachSweep:
    links = sw.links(deg, [ln for ln in LINK_NAMES if ln in sw.hc.links], retreat_m)
    return ApproachSweep(min(d for d, _ in links.values()), links)


def sweep_approach(data: dict, *, kin=None, hc=None,
                   samples: int = DEFAULT_SAMPLES) -> ApproachSweep:
    """Kinematic sweep of the approach of raw posture mapping ``data`` (file units): every
    link in the pregrasp shape against the object along the path (module docstring)."""
    kin, hc = _defaults(kin, hc)
    return _sweep(_Sweeper(data, kin, hc, samples), _pregrasp_deg(data))


def _defaults(kin, hc):
    from dexgrasp.grasping.check import _hand_collision
    from dexgrasp.grasping.plan import _default_kin
    kin = kin or _default_kin()
    return kin, hc or _hand_collision(kin.spec)


def _open(deg: dict, digit: str, scale: float, lim) -> dict:
    """``deg`` with ``digit``'s flexion scaled towards open (0, or the lower limit if 0 is
    outside the range) by ``scale``, floored to 0.01 deg (the file's precision, towards open)."""
    out = dict(deg)
    for n in FLEXION[digit]:
        lo = 0.0 if lim[n][0] <= 0.0 <= lim[n][1] else lim[n][0]
        out[n] = max(lo, math.floor(100.0 * (lo + scale * (deg[n] - lo))) / 100.0)
    return out


def _bisect(pred, lo: float, hi: float) -> tuple[float, float]:
    """Shrink ``[lo, hi]`` (``pred(lo)`` true, ``pred(hi)`` false) around the boundary."""
    for _ in range(_BISECT):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if pred(mid) else (lo, mid)
    return lo, hi


def _digit_scale(sw, shape, digit, lim, margin_mm) -> float | None:
    """The largest scale on ``digit``'s pregrasp flexion that keeps its links ``margin_mm``
    from the object over the path; ``None`` if it is clear already or cannot be cleared."""
    links = [ln for ln in sw.hc.links if _digit(ln) == digit]

    def clear(sc):
        return min(d for d, _ in sw.links(_open(shape, digit, sc, lim),
                                          links).values()) >= margin_mm
    if clear(1.0) or not clear(0.0):
        return None
    return _bisect(clear, 0.0, 1.0)[0]


def with_pregrasp(data: dict, shape: dict) -> tuple[dict, list[str]]:
    """A copy of raw posture mapping ``data`` whose first keyframe takes the actuator values of
    ``shape`` [deg] where they differ from its own, and the names that changed; the later
    keyframes get a changed actuator's former value written out where they relied on the
    first, so every later stage keeps its targets."""
    from dexgrasp.grasping.plan import effective_actuators
    out = copy.deepcopy(data)
    eff = effective_actuators(data["keyframes"])
    changed = [n for n in ACTUATOR_NAMES if abs(shape[n] - eff[0][n]) > 1e-9]
    for kf, e in zip(out["keyframes"][1:], eff[1:], strict=True):
        for n in changed:
            kf["actuators_deg"].setdefault(n, round(e[n], 2))
    for n in changed:
        out["keyframes"][0]["actuators_deg"][n] = float(shape[n])
    return out, changed


def clear_approach(data: dict, *, kin=None, hc=None, margin_mm: float = DEFAULT_MARGIN_MM,
                   palm_margin_mm: float = PALM_MARGIN_MM, samples: int = DEFAULT_SAMPLES,
                   retreat: bool = False,
                   max_retreat_mm: float = MAX_RETREAT_MM) -> tuple[dict, ApproachFix]:
    """A copy of raw posture mapping ``data`` whose approach keeps ``margin_mm`` (the palm
    ``palm_margin_mm``) from the object where opening the digits (and, with ``retreat``,
    moving the grasp pose back) can do it, and what was done (module docstring)."""
    from dexgrasp.grasping.plan import shift_palm
    from dexgrasp.library.posture import actuator_limits_deg
    kin, hc = _defaults(kin, hc)
    lim = actuator_limits_deg()
    sw = _Sweeper(data, kin, hc, samples)
    pre = _pregrasp_deg(data)
    before = _sweep(sw, pre)
    shape, opened = dict(pre), {}
    for digit in FLEXION:
        scale = _digit_scale(sw, shape, digit, lim, margin_mm)
        if scale is not None:
            shape = _open(shape, digit, scale, lim)
            opened[digit] = scale
    back = 0.0
    opened_sweep = _sweep(sw, shape)
    stuck = opened_sweep.hits(margin_mm, palm_margin_mm)
    if retreat and stuck:
        def ok(r):
            return all(d >= (palm_margin_mm if ln == "palm" else margin_mm)
                       for ln, (d, _) in sw.links(shape, stuck, r).items())
        hi = max_retreat_mm * 1e-3
        if ok(hi):
            back = _bisect(lambda r: not ok(r), 0.0, hi)[1]
    after = _sweep(sw, shape, back) if back > 0.0 else opened_sweep
    out, changed = with_pregrasp(data, shape)
    if back > 0.0:
        shift_palm(out, _unit(sw.offset) * back * 1e3)
    fix = ApproachFix(before, after, opened, back * 1e3,
                      tuple(after.hits(margin_mm, palm_margin_mm)))
    if changed or back > 0.0:
        out["notes"] = " ".join(filter(None, [str(data.get("notes") or "").strip(),
                                               _note(fix, margin_mm, palm_margin_mm)]))
    return out, fix


def _note(fix: ApproachFix, margin_mm: float, palm_margin_mm: float) -> str:
    """The sentence a cleared file's notes get, so the edit is traceable."""
    done = [f"opened the pregrasp {', '.join(f'{k} x{v:.2f}' for k, v in fix.opened.items())}"
            ] if fix.opened else []
    if fix.retreat_mm:
        done.append(f"moved the grasp pose {fix.retreat_mm:.1f} mm back along the approach")
    return (f"Approach cleared by `dexgrasp plan approach` (margin {margin_mm:g} mm, palm "
            f"{palm_margin_mm:g} mm; closest {fix.before.min_mm:+.1f} mm before, "
            f"{fix.after.min_mm:+.1f} mm after): {'; '.join(done)}.")
