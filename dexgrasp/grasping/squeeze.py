"""A squeeze along the contact normals (``dexgrasp plan squeeze``).

The planners write a squeeze that closes every flexion actuator of a contact digit by the same
angle past the grasp. Where a digit's joints move its contact point across the object's
surface rather than into it, that squeeze pushes the object sideways: on the opposed-thumb #6
Prismatic 4 Finger the thumb's three flexion actuators move its pad along the cylinder's
normal by 0.0 mm per degree, so the thumb pushes dorsally while the fingers push towards the
wrist, and the cylinder leaves the fingers at release (``grasp_library/README.md``, "A 50 mm
sphere for #13"). DexGraspBench and BODex build the squeeze the other way: each contact point
is moved a set depth along the object's inward normal and the joint targets solved for it.

:func:`normal_squeeze` does that at the posture's grasp keyframe, kinematically (python-fcl):

1. Per contact digit (a digit that an expected-contact group lists), the link among that
   digit's listed links nearest the object; the digit takes part if that link is within
   ``max_gap_mm`` of the surface, outside or inside (a grasp keyframe that drives a link
   deeper into the object, as tuned files that squeeze past the stall do, is not at a
   contact, and the nearest point of a deep overlap is no contact point). Its contact point
   is the nearest point of the object to that link
   (:meth:`dexgrasp.grasping.wrap._Object.witness`), held fixed in the link's frame, and its
   direction the object's inward unit normal there.
2. The point's forward-difference Jacobian in the digit's actuators (its flexion actuators,
   and for the thumb its abduction servo too, which is what moves an opposed thumb's pad into
   an object it meets from the side), and the least-squares actuator step that moves the
   point ``depth_mm`` along the normal (pseudo-inverse, linear in the step).
3. The squeeze keyframe takes the grasp keyframe's targets plus that step; where the step
   would drive an actuator past its limit, the step is solved again as a bounded least-squares
   problem (the digit's other actuators make up what they can) and the actuators held at a
   limit are reported. Every other actuator of the squeeze and every other keyframe is kept.

Frames: the palm frame for the Jacobian and the normals, ``hand_pose`` the palm in the object
frame; files in millimetres and degrees, metres and radians inside.
"""

from __future__ import annotations

import copy
from typing import NamedTuple

import numpy as np

from dexgrasp.hand.names import ACTUATOR_NAMES

__all__ = ["DigitSqueeze", "normal_squeeze"]


class DigitSqueeze(NamedTuple):
    """One digit's squeeze: the link whose contact it drives, its gap to the object [mm] at
    the grasp keyframe (negative: inside), the contact point in that link's frame [mm], the
    object's inward normal there (palm frame), the actuator steps [deg] past the grasp
    targets, the angle [deg] between the point's linearised motion and the normal, the depth
    the step moves it along the normal [mm] (linearised) and the actuators whose unbounded
    step would have passed a limit (``clipped``: the step was then solved within the limits)."""

    digit: str
    link: str
    gap_mm: float
    point_link_mm: tuple
    normal_palm: tuple
    steps_deg: dict
    direction_err_deg: float
    depth_mm: float
    clipped: tuple


def _bounded_step(J, target, names, start_deg, lim) -> tuple[np.ndarray, list[str]]:
    """The actuator step [rad] whose linearised motion ``J @ step`` comes nearest ``target``
    [m] with every actuator within its limits [deg] (bounded least squares,
    :func:`scipy.optimize.lsq_linear`). Returns the step and the names it leaves at a limit
    that the unbounded solution would have passed."""
    from scipy.optimize import lsq_linear
    lo = np.radians([lim[nm][0] - a for nm, a in zip(names, start_deg, strict=True)])
    hi = np.radians([lim[nm][1] - a for nm, a in zip(names, start_deg, strict=True)])
    free = np.linalg.pinv(J) @ target
    if np.all((free >= lo) & (free <= hi)):
        return free, []
    lo_b, hi_b = np.minimum(lo, -1e-12), np.maximum(hi, 1e-12)   # lsq_linear needs lo < hi
    step = lsq_linear(J, target, bounds=(lo_b, hi_b), method="bvls").x
    step = np.clip(step, lo, hi)
    return step, [nm for nm, v, a, b in zip(names, free, lo, hi, strict=True)
                  if v < a or v > b]


def normal_squeeze(data: dict, kin, hc=None, *, depth_mm: float = 4.0,
                   max_gap_mm: float = 3.0) -> tuple[dict, list[DigitSqueeze]]:
    """``data`` with its last squeeze keyframe re-solved so each contact digit's contact point
    moves ``depth_mm`` into the object along its inward normal (module docstring). Returns
    ``(new data, [DigitSqueeze, ...])``; raises ValueError when the posture has no squeeze
    keyframe or no contact digit lies within ``max_gap_mm`` of the object."""
    from dexgrasp.grasping.thumb import _FLEXION, THUMB_ACTS, _point_jacobian, _setup
    from dexgrasp.grasping.wrap import _Object
    if not depth_mm > 0:
        raise ValueError(f"depth_mm must be > 0, got {depth_mm}")
    hc, lim, _rng, eff, gi, si, T_op = _setup(data, kin, hc, 0)
    if si <= gi:
        raise ValueError("the posture needs a grasp keyframe followed by a squeeze keyframe")
    obj = _Object(data["object"], hc)
    T_po = np.linalg.inv(T_op)
    A = np.radians([eff[gi][n] for n in ACTUATOR_NAMES])
    P = kin.forward_actuators(A)
    per_digit: dict[str, list[str]] = {}
    for g in data["expected_contacts"]:
        for ln in g["links"]:
            d = ln.split("_")[0]
            if d != "palm" and ln not in per_digit.setdefault(d, []):
                per_digit[d].append(ln)
    out = copy.deepcopy(data)
    vals = dict(out["keyframes"][si]["actuators_deg"])
    rows = []
    for d, links in per_digit.items():
        gaps = {ln: obj.distance(ln, T_op @ P[ln]) for ln in links}
        ln = min(gaps, key=gaps.get)
        if abs(gaps[ln]) > max_gap_mm * 1e-3:
            continue
        q_obj, n_obj = obj.witness(ln, T_op @ P[ln])
        T = P[ln]
        p_link = (np.linalg.inv(T) @ T_po @ np.r_[q_obj, 1.0])[:3]
        names = THUMB_ACTS if d == "thumb" else _FLEXION[d]   # the thumb's abduction too
        cols = [ACTUATOR_NAMES.index(n) for n in names]
        _p0, J, _R = _point_jacobian(kin, A, ln, p_link, cols)
        n = T_po[:3, :3] @ np.asarray(n_obj, float)
        n /= np.linalg.norm(n)
        applied, clipped = _bounded_step(J, n * depth_mm * 1e-3, names,
                                         [eff[gi][nm] for nm in names], lim)
        for k, name in enumerate(names):
            vals[name] = round(eff[gi][name] + float(np.degrees(applied[k])), 2)
        move = J @ applied
        norm = float(np.linalg.norm(move))
        err = (float(np.degrees(np.arccos(np.clip(move @ n / norm, -1.0, 1.0))))
               if norm > 1e-9 else 180.0)
        rows.append(DigitSqueeze(d, ln, round(gaps[ln] * 1e3, 2),
                                 tuple(round(float(v) * 1e3, 4) for v in p_link),
                                 tuple(round(float(v), 4) for v in n),
                                 {nm: round(float(np.degrees(s)), 2)
                                  for nm, s in zip(names, applied, strict=True)},
                                 round(err, 1), round(float(move @ n) * 1e3, 2),
                                 tuple(clipped)))
    if not rows:
        raise ValueError(f"no contact digit within {max_gap_mm:g} mm of the object's surface "
                         "at the grasp keyframe, outside or inside it (nothing to squeeze "
                         "along a normal)")
    out["keyframes"][si]["actuators_deg"] = vals
    how = "; ".join(f"{r.digit} ({r.link}, gap {r.gap_mm:g} mm): "
                    + ", ".join(f"{k} {v:+g}" for k, v in r.steps_deg.items())
                    + f" deg, {r.depth_mm:g} mm along the normal"
                    + (f", bounded by the limits of {', '.join(r.clipped)}"
                       if r.clipped else "")
                    for r in rows)
    note = (f"Squeeze re-solved by `dexgrasp plan squeeze --depth-mm {depth_mm:g}` "
            f"(each contact point {depth_mm:g} mm along the object's inward normal past the "
            f"grasp, least squares over the digit's actuators): {how}.")
    prev = str(data.get("notes", "")).strip()
    out["notes"] = f"{prev} {note}".strip()
    return out, rows
