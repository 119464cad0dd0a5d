"""A squeeze along the contact normals (``dexgrasp plan squeeze``).

The planners write a squeeze that closes every flexion actuator of a contact digit by the same
angle past the grasp. Where a digit's joints move its contact point across the object's
surface rather than into it, that squeeze pushes the object sideways: on the opposed-thumb #6
Prismatic 4 Finger the thumb's three flexion actuators move its pad along the cylinder's
normal by 0.0 mm per degree, so the thumb pushes dorsally while the fingers push towards the
wrist, and the cylinder leaves the fingers at release (``grasp_library/JOURNAL.md``, "A 50 mm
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

With ``grip_n`` (``--grip-n``) the squeeze also says how hard each digit presses, as torque
limits (``torque_limits_nm``, :meth:`dexgrasp.actuation.motor_layer.MotorLayer.set_torque_limits`)
derived from the contacts rather than searched (:func:`balance_forces`):

4. Normal-force magnitudes ``f_d`` [N], one per digit at its contact point of step 1, that
   sum to ``grip_n`` and whose forces ``f_d n_d`` cancel in net force and in net torque about
   the contacts' centroid as nearly as the contacts allow (bounded least squares; each at
   least ``min_share`` of an equal share, so that none is balanced away to zero). A palm
   that an expected-contact group lists and that lies within ``max_gap_mm`` takes part as a
   passive contact: it pushes back with whatever force the balance asks of it (>= 0), as a
   power grasp is balanced (the fingers pull the object into the palm). One contact per
   digit: on the opposed #5 Light Tool, adding each digit's other listed links within
   ``max_gap_mm`` balanced the plan to 0.02 N, but the phalanges' shares cancel at the
   actuators they share, whose limits then fell to the floor, and the handle was held far
   worse (7.8-9.1 mm against 0.4 mm).
   Each contact's force is also at most what its digit can push along its normal: by virtual
   work a force ``f`` along ``n`` loads actuator ``a`` with ``f |J_a . n|``, so the digit's
   capacity is the least ``stall_a / |J_a . n|`` over its actuators (the servos' stall
   included). A grip beyond what the contacts can push together is an error, not a plan: on
   the opposed #6 Prismatic 4 Finger the thumb can push 5.9 N (its IP channel bounds it) and
   each finger 7.6-8.5 N (its MCP), so four fingers balance against the thumb only up to
   about 12 N.
5. Each DC actuator of a digit gets the torque that holds its share by virtual work,
   ``tau_a = f_d (J_a . n_d)`` [N m] (``J_a`` the contact point's Jacobian column for that
   actuator [m/rad]): its magnitude, at least ``floor_nm`` (an actuator that barely moves the
   point along the normal is held gently, so it cannot push the object sideways) and at
   most the channel's full-duty stall torque. The squeeze's targets (step 3) lie past
   contact, so each actuator stalls at its limit: the digits press with the balanced forces
   instead of with whatever their tracking errors give. Servos take no limit.

Frames: the palm frame for the Jacobian and the normals, ``hand_pose`` the palm in the object
frame; files in millimetres and degrees, metres and radians inside.
"""

from __future__ import annotations

import copy
from typing import NamedTuple

import numpy as np

from dexgrasp.hand.names import ACTUATOR_NAMES

__all__ = ["DigitSqueeze", "ForceBalance", "balance_forces", "digit_capacity_n",
           "normal_squeeze"]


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
    force_n: float | None = None          # the balanced normal force (``grip_n``) [N]
    capacity_n: float | None = None       # the most the digit can push there [N]
    limits_nm: dict | None = None         # the torque limits written for it [N m]


class ForceBalance(NamedTuple):
    """:func:`balance_forces`'s answer: the active contacts' normal forces [N], the passive
    contacts' [N], and what is left unbalanced: net force [N] and net torque [N m] about the
    contacts' centroid."""

    forces_n: tuple
    passive_n: tuple
    net_force_n: float
    net_torque_nm: float


def balance_forces(points, normals, grip_n: float, *, passive=(), min_share: float = 0.25,
                   max_n=None) -> ForceBalance:
    """Normal-force magnitudes for contacts at ``points`` [m] pushing along the inward unit
    ``normals`` (one frame), summing to ``grip_n`` [N], whose net force and net torque about
    the centroid of all contacts are least (bounded least squares, torques scaled by the
    contacts' spread so both are in newtons); each at least ``min_share * grip_n / n``.
    ``passive``: ``(point, normal)`` pairs of unactuated contacts (the palm), each free to push
    with any force >= 0 and not counted in ``grip_n``. ``max_n``: each active contact's
    largest force [N] (what its digit can push, :func:`digit_capacity_n`); raises ValueError
    when they cannot reach ``grip_n`` together (a minimum share above a contact's capacity
    is lowered to it)."""
    from scipy.optimize import lsq_linear
    pts = [np.asarray(p, float) for p in points] + [np.asarray(p, float) for p, _ in passive]
    nrm = [np.asarray(n, float) for n in normals] + [np.asarray(n, float) for _, n in passive]
    na, n_all = len(points), len(pts)
    if na == 0 or not grip_n > 0:
        raise ValueError("balance_forces needs at least one active contact and grip_n > 0")
    c = np.mean(pts, axis=0)
    spread = max(max(float(np.linalg.norm(p - c)) for p in pts), 1e-3)
    F = np.column_stack(nrm)
    M = np.column_stack([np.cross(p - c, n) for p, n in zip(pts, nrm, strict=True)])
    w = 1e3            # the sum is a constraint in all but name (and is made exact below)
    A = np.vstack([F, M / spread, w * np.r_[np.ones(na), np.zeros(n_all - na)][None, :]])
    b = np.r_[np.zeros(6), w * grip_n]
    cap = np.full(na, float(grip_n)) if max_n is None else np.minimum(
        np.asarray(max_n, float), grip_n)
    if cap.shape != (na,):
        raise ValueError(f"max_n needs one capacity per active contact ({na}), got {cap.shape}")
    if float(np.sum(cap)) < grip_n * (1 - 1e-9):
        raise ValueError(f"a grip of {grip_n:g} N is more than the contacts can push together "
                         f"({float(np.sum(cap)):.2f} N: "
                         + ", ".join(f"{c:.2f}" for c in np.atleast_1d(cap)) + " N each)")
    lo = np.r_[np.minimum(min_share * grip_n / na, cap), np.zeros(n_all - na)]
    hi = np.r_[cap, np.full(n_all - na, np.inf)]
    f = lsq_linear(A, b, bounds=(lo, np.maximum(hi, lo + 1e-9)), method="bvls").x
    f = f * (grip_n / float(np.sum(f[:na])))      # homogeneous: scaled, still balanced
    f[:na] = np.minimum(f[:na], cap)              # the scaling is within 1e-3 of 1
    return ForceBalance(tuple(float(v) for v in f[:na]), tuple(float(v) for v in f[na:]),
                        float(np.linalg.norm(F @ f)), float(np.linalg.norm(M @ f)))


def digit_capacity_n(lever_m, names, stall_nm) -> float:
    """The largest normal force [N] a digit can push at a contact whose point moves
    ``lever_m[k]`` [m/rad] along the contact normal per radian of actuator ``names[k]``
    (``J . n``): the least ``stall_nm[name] / |lever|`` over actuators that move it (more than
    0.1 mm/rad), since by virtual work the force loads each of them with ``f |lever|``.
    ``stall_nm``: every actuator's stall torque [N m], servos included; ``inf`` when none of
    them moves the point along the normal."""
    caps = [stall_nm[n] / abs(float(v)) for n, v in zip(names, lever_m, strict=True)
            if abs(float(v)) > 1e-4]
    return float(min(caps)) if caps else float("inf")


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
                   max_gap_mm: float = 3.0, grip_n: float | None = None,
                   min_share: float = 0.25, floor_nm: float = 0.02,
                   at_deg: dict | None = None) -> tuple[dict, list[DigitSqueeze]]:
    """``data`` with its last squeeze keyframe re-solved so each contact digit's contact point
    moves ``depth_mm`` into the object along its inward normal (module docstring); with
    ``grip_n`` [N] the squeeze keyframe also gets the balanced torque limits of steps 4-5
    (replacing any it had). ``at_deg``: the actuator angles [deg] to find the contacts at
    instead of the grasp keyframe's targets, the angles a rollout measured at the end of its
    squeeze (``PostureResult.squeeze_actuators_deg``: the digits stalled on the object, which
    a grasp keyframe commanding them past contact does not say); the taking-part digits' grasp
    targets move there and their squeeze steps start from there. Returns ``(new data,
    [DigitSqueeze, ...])``; raises ValueError when the posture has no squeeze keyframe or no
    contact digit lies within ``max_gap_mm`` of the object."""
    from dexgrasp.grasping.thumb import _FLEXION, THUMB_ACTS, _point_jacobian, _setup
    from dexgrasp.grasping.wrap import _Object
    if not depth_mm > 0:
        raise ValueError(f"depth_mm must be > 0, got {depth_mm}")
    hc, lim, _rng, eff, gi, si, T_op = _setup(data, kin, hc, 0)
    if si <= gi:
        raise ValueError("the posture needs a grasp keyframe followed by a squeeze keyframe")
    obj = _Object(data["object"], hc)
    T_po = np.linalg.inv(T_op)
    base = dict(eff[gi]) if at_deg is None else {   # a measured angle can pass a limit a hair
        n: float(np.clip(at_deg[n], *lim[n])) for n in ACTUATOR_NAMES}
    A = np.radians([base[n] for n in ACTUATOR_NAMES])
    P = kin.forward_actuators(A)
    per_digit: dict[str, list[str]] = {}
    for g in data["expected_contacts"]:
        for ln in g["links"]:
            d = ln.split("_")[0]
            if d != "palm" and ln not in per_digit.setdefault(d, []):
                per_digit[d].append(ln)
    out = copy.deepcopy(data)
    vals = dict(out["keyframes"][si]["actuators_deg"])
    rows, contacts = [], []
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
                                         [base[nm] for nm in names], lim)
        for k, name in enumerate(names):
            vals[name] = round(base[name] + float(np.degrees(applied[k])), 2)
            if at_deg is not None:     # the grasp keyframe brings the digit to its contact
                out["keyframes"][gi]["actuators_deg"][name] = round(base[name], 2)
        contacts.append((T_po[:3, :3] @ q_obj + T_po[:3, 3], n, J, names))  # for step 4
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
    bal = None
    if grip_n is not None:
        rows, bal = _balanced_limits(out, si, rows, contacts, obj, T_op, P, grip_n,
                                     min_share, floor_nm, max_gap_mm, kin.spec)
    how = "; ".join(f"{r.digit} ({r.link}, gap {r.gap_mm:g} mm): "
                    + ", ".join(f"{k} {v:+g}" for k, v in r.steps_deg.items())
                    + f" deg, {r.depth_mm:g} mm along the normal"
                    + (f", bounded by the limits of {', '.join(r.clipped)}"
                       if r.clipped else "")
                    + ("" if r.force_n is None else
                       f", {r.force_n:.2f} N"
                       + ("" if r.capacity_n is None else f" of at most {r.capacity_n:g} N")
                       + " (limits "
                       + ", ".join(f"{k} {v:g}" for k, v in r.limits_nm.items()) + " N m)")
                    for r in rows)
    flags = f"--depth-mm {depth_mm:g} --max-gap-mm {max_gap_mm:g}" + (
        "" if bal is None else f" --grip-n {grip_n:g} --min-share {min_share:g}")
    grip = "" if bal is None else (
        f"; the pushes balanced, normal forces summing to {grip_n:g} N with "
        f"{bal.net_force_n:.2f} N and {bal.net_torque_nm * 1e3:.1f} N mm left over"
        + (f" and the palm pushing back {sum(bal.passive_n):.2f} N" if bal.passive_n
           else "") + ", each held by torque limits")
    note = (f"Squeeze re-solved by `dexgrasp plan squeeze {flags}` (each contact point "
            f"{depth_mm:g} mm along the object's inward normal past the grasp, least squares "
            f"over the digit's actuators{grip}): {how}.")
    prev = str(data.get("notes", "")).strip()
    out["notes"] = f"{prev} {note}".strip()
    return out, rows


def _balanced_limits(out, si, rows, contacts, obj, T_op, P, grip_n, min_share, floor_nm,
                     max_gap_mm, spec):
    """Steps 4-5 of the module docstring on ``out``'s squeeze keyframe ``si`` in place:
    returns the rows with their forces and limits, and the :class:`ForceBalance`."""
    from dexgrasp.actuation.motor_layer import MotorLayer
    from dexgrasp.library.jsonschema import actuator_stall_torque_nm
    stall = actuator_stall_torque_nm()
    every = dict(zip(ACTUATOR_NAMES, (float(t) for t in MotorLayer(spec).stall_torque()),
                     strict=True))
    caps = [digit_capacity_n(J.T @ n, names, every) for _p, n, J, names in contacts]
    T_po = np.linalg.inv(T_op)
    passive = []
    if any("palm" in g["links"] for g in out["expected_contacts"]):
        gap = obj.distance("palm", T_op @ P["palm"])
        if abs(gap) <= max_gap_mm * 1e-3:
            q, n = obj.witness("palm", T_op @ P["palm"])
            n = T_po[:3, :3] @ np.asarray(n, float)
            passive.append((T_po[:3, :3] @ q + T_po[:3, 3], n / np.linalg.norm(n)))
    bal = balance_forces([c[0] for c in contacts], [c[1] for c in contacts], grip_n,
                         passive=passive, min_share=min_share, max_n=caps)
    limits = {}
    new_rows = []
    for r, (_p, n, J, names), f, c in zip(rows, contacts, bal.forces_n, caps, strict=True):
        lim = {}
        for k, name in enumerate(names):
            if name not in stall:          # a servo: no torque limit
                continue
            cap = np.floor(stall[name] * 1e3) / 1e3    # rounded, still within the stall
            lim[name] = round(float(np.clip(abs(f * float(J[:, k] @ n)), floor_nm, cap)), 3)
        limits.update(lim)
        new_rows.append(r._replace(force_n=round(f, 3), limits_nm=lim,
                                   capacity_n=round(c, 2) if np.isfinite(c) else None))
    out["keyframes"][si]["torque_limits_nm"] = limits
    return new_rows, bal
