"""Collision-free pregrasps: move the digits a posture's first keyframe commands into each other.

The validation rollout (:func:`dexgrasp.grasping.check.check_posture`) *teleports* the hand to
its first keyframe (the pregrasp) before any physics runs. A pregrasp whose actuator targets put
two non-adjacent links of the hand into each other (python-fcl on the true link bodies; the
palm and a thumb phalanx, two neighbouring fingers curled across each other) starts the rollout
with interpenetrating links, which PyBullet then pushes apart with whatever impulse it takes: a
start no hand can be put in, and a kick to the hand before it grasps. ``dexgrasp library check``
lists such keyframes (``keyframe_self_collisions``); :func:`clear_pregrasp` edits them away.

The repair is the smallest change that works, pair by pair, deepest first:

- for the overlapping (or closer than ``clearance_mm``) pair ``(a, b)`` the candidate moves are
  digit ``a`` alone, digit ``b`` alone, and both (the palm does not move); a digit is either
  *opened* (its flexion actuators scaled towards their open limit, abduction kept, as
  :func:`dexgrasp.grasping.approach.clear_approach` opens a digit), *straightened* (every
  actuator of the digit, abduction too, scaled towards 0), or, alone, has one actuator turned
  towards 0 or towards either end of its range (an abduction servo turned back out of the
  neighbour it crossed into, a thumb turned on its abduction out of the palm);
- each move's largest scale (1 = unchanged, 0 = all the way) that puts the pair at least
  ``clearance_mm`` apart is found by bisection (each link's pose depends on its own digit's
  actuators only, so the pair's distance depends on the two digits alone);
- a move is dropped if it brings a moved digit closer to the object on the palm's approach than
  ``approach.DEFAULT_MARGIN_MM`` (or than the original pregrasp came, if closer; the python-fcl
  sweep of :func:`dexgrasp.grasping.approach.sweep_approach`): opening opposed #2's thumb out
  of the palm would have swept it through the cylinder;
- of the moves that bring no other pair of the moved digits under ``clearance_mm`` (or closer
  than it was, if it was), the one that changes the fewest degrees (summed over the actuators
  it moves) is taken; if every move does, the cheapest that still lowers the summed shortfall
  of those pairs; then the next pair is cleared from there. The flat hand (every actuator 0) is
  collision-free with more than the default clearance on both shipped hands, so straightening
  digits always clears: when the pair-by-pair moves leave a pair closer (a digit straightened
  out of one pair into a third digit), every digit of the close pairs is straightened by one
  common scale instead, then each is given back as much of its own shape as stays clear (the
  approach checked as above). A pair still closer after that is reported ``blocked``.

The later keyframes get a moved actuator's former value written out, so the grasp and squeeze
targets are unchanged: the digits now close from a wider pregrasp. Only the first keyframe is
edited, since it is the only one the rollout places the hand in; later keyframes are motor
targets the physics reaches (or is stopped short of) through contact.

Deterministic, kinematic (no dynamics). Judge the edited file with ``dexgrasp library check``:
a wider pregrasp sweeps more space on the approach (``dexgrasp plan approach`` checks that).
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np

from dexgrasp.grasping.approach import FLEXION, _bisect, _defaults, with_pregrasp
from dexgrasp.hand.names import ACTUATOR_NAMES
from dexgrasp.library.posture import digit_of as _digit

__all__ = ["PregraspFix", "clear_pregrasp", "pregrasp_pairs", "DEFAULT_CLEARANCE_MM"]

#: smallest python-fcl gap [mm] kept between non-adjacent links at the pregrasp: clear of
#: touching by far more than the 0.01 deg file rounding moves a link (microns), and below what
#: the flat hand keeps (1.67 mm on the built-in hand, 2.0 mm on the opposed-thumb variant, its
#: closest pairs being neighbouring fingers), so straightening can always reach it
DEFAULT_CLEARANCE_MM = 0.5
#: pairs cleared at most (each round clears the deepest remaining pair)
MAX_ROUNDS = 12
#: every actuator of each digit (moved by a *straighten*)
DIGIT_ACTUATORS = {d: tuple(n for n in ACTUATOR_NAMES if n.startswith(d + "_"))
                   for d in FLEXION}


class PregraspFix(NamedTuple):
    """What :func:`clear_pregrasp` found and did (distances python-fcl, signed, mm)."""
    #: ``(link_a, link_b, distance_mm)`` of the pairs closer than the clearance, before
    before: tuple
    #: the same after the edit (``blocked`` when not empty)
    after: tuple
    #: ``{digit: [(move, scale), ...]}`` in the order applied: ``move`` "open" (its flexion),
    #: "straighten" (all its actuators) or one actuator's name, ``scale`` the factor left on
    #: what it moves (1 unchanged, 0 fully open)
    moved: dict
    #: actuators whose pregrasp value changed, ``{name: [before_deg, after_deg]}``
    changed_deg: dict
    clearance_mm: float

    @property
    def blocked(self) -> tuple:
        return tuple(f"{a}-{b}" for a, b, _ in self.after)

    def to_dict(self) -> dict:
        return {"before": [list(p) for p in self.before], "after": [list(p) for p in self.after],
                "moved": {k: [list(m) for m in v] for k, v in self.moved.items()},
                "changed_deg": {k: list(v) for k, v in self.changed_deg.items()},
                "clearance_mm": self.clearance_mm, "blocked": list(self.blocked)}


def _limits_deg(kin) -> dict[str, tuple[float, float]]:
    lo, hi = np.degrees(kin.actuator_limits.lo), np.degrees(kin.actuator_limits.hi)
    return {n: (float(a), float(b)) for n, a, b in zip(ACTUATOR_NAMES, lo, hi, strict=True)}


def _toward_open(deg: dict, digits, move: str, scale: float, lim) -> dict:
    """``deg`` with each of ``digits`` scaled towards open by ``scale`` (``move`` "open": its
    flexion towards 0 or its lower limit; "straighten": every actuator towards 0 clipped to
    its range; an actuator's name: that actuator alone, towards 0, or with a trailing ``+`` /
    ``-`` towards its upper / lower limit), rounded to 0.01 deg towards the target."""
    out = dict(deg)
    for d in digits:
        names = (FLEXION[d] if move == "open" else DIGIT_ACTUATORS[d] if move == "straighten"
                 else [move.rstrip("+-")])
        for n in names:
            lo, hi = lim[n]
            z = hi if move.endswith("+") else lo if move.endswith("-") else min(max(0.0, lo), hi)
            v = z + scale * (deg[n] - z)
            out[n] = (math.floor(100.0 * v) if v >= z else math.ceil(100.0 * v)) / 100.0
    return out


class _Pairs:
    """Pair distances of one hand shape, for repeated queries."""

    def __init__(self, kin, hc):
        self.kin, self.hc = kin, hc

    def distances(self, deg: dict, pairs=None, cutoff: float = np.inf) -> dict:
        """``{(a, b): signed distance [mm]}`` over ``pairs`` (default all) of shape ``deg``;
        with ``cutoff`` [m] only pairs whose boxes lie within it are guaranteed listed."""
        fk = self.kin.forward_actuators(self.kin.actuator_vector(deg))
        poses = {n: fk[n] for n in self.hc.links}
        return {(p.link_a, p.link_b): 1e3 * p.distance
                for p in self.hc.pair_distances(poses, pairs=pairs, cutoff=cutoff)}

    def close(self, deg: dict, clearance_mm: float) -> list[tuple[str, str, float]]:
        """Pairs closer than ``clearance_mm``, deepest first."""
        d = self.distances(deg, cutoff=(max(clearance_mm, 0.0) + 0.5) * 1e-3)  # broad phase
        return sorted(((a, b, round(v, 3)) for (a, b), v in d.items() if v < clearance_mm),
                      key=lambda t: t[2])


def pregrasp_pairs(data: dict, *, kin=None, hc=None,
                   clearance_mm: float = DEFAULT_CLEARANCE_MM) -> list[tuple[str, str, float]]:
    """``(link_a, link_b, distance_mm)`` of the non-adjacent pairs closer than
    ``clearance_mm`` at the first keyframe of raw posture mapping ``data``, deepest first."""
    from dexgrasp.grasping.approach import _pregrasp_deg
    kin, hc = _defaults(kin, hc)
    return _Pairs(kin, hc).close(_pregrasp_deg(data), clearance_mm)


class _Approach:
    """The palm's approach to the object (:mod:`dexgrasp.grasping.approach`): a moved digit may
    not come closer to the object on the way in than ``DEFAULT_MARGIN_MM``, or than it came at
    the original pregrasp if that was closer."""

    def __init__(self, data, kin, hc, pre: dict):
        from dexgrasp.grasping.approach import DEFAULT_MARGIN_MM, DEFAULT_SAMPLES, _Sweeper
        self.sw = _Sweeper(data, kin, hc, DEFAULT_SAMPLES)
        base = self.sw.links(pre, [ln for ln in hc.links if _digit(ln) in FLEXION])
        self.floor = {ln: min(DEFAULT_MARGIN_MM, d) for ln, (d, _) in base.items()}

    def ok(self, shape: dict, digits) -> bool:
        links = [ln for ln in self.floor if _digit(ln) in digits]
        return all(d >= self.floor[ln] - 1e-6
                   for ln, (d, _) in self.sw.links(shape, links).items())


def _violation(d: dict, clearance_mm: float) -> float:
    """How far [mm] the pairs of ``d`` fall short of ``clearance_mm``, summed."""
    return sum(max(0.0, clearance_mm - v) for v in d.values())


def _single_moves(digit: str, lim) -> list[str]:
    """Each actuator of ``digit`` alone towards 0 (its name) and towards either end of its range
    (``name+`` / ``name-``), an end that is the actuator's 0 listed once."""
    out = []
    for n in DIGIT_ACTUATORS[digit]:
        lo, hi = lim[n]
        z = min(max(0.0, lo), hi)
        out += [n] + [n + sign for sign, end in (("+", hi), ("-", lo)) if end != z]
    return out


def _best_move(pq: _Pairs, shape: dict, pair, clearance_mm: float, lim, appr):
    """The cheapest move (module docstring) clearing ``pair`` from ``shape``:
    ``(cost_deg, digits, move, scale, new_shape)`` or None. A move that brings another pair
    of the moved digits under the clearance (or closer than it was) is taken only when no
    move avoids that, and only if it lowers the pairs' summed shortfall."""
    a, b = pair
    movable = [d for d in dict.fromkeys((_digit(a), _digit(b))) if d in FLEXION]
    options = [(d,) for d in movable] + ([tuple(movable)] if len(movable) == 2 else [])
    best = {True: None, False: None}
    for digits in options:
        watched = [p for p in pq.hc.pairs if {_digit(p[0]), _digit(p[1])} & set(digits)]
        start = pq.distances(shape, watched)
        floor = {p: min(clearance_mm, v) for p, v in start.items() if p != tuple(pair)}
        singles = _single_moves(digits[0], lim) if len(digits) == 1 else []
        for move in ("open", "straighten", *singles):
            def cleared(sc, digits=digits, move=move, watched=watched):
                d = pq.distances(_toward_open(shape, digits, move, sc, lim), watched)
                return d, d[tuple(pair)] >= clearance_mm
            if not cleared(0.0)[1]:
                continue
            sc = _bisect(lambda s: cleared(s)[1], 0.0, 1.0)[0]
            d, _ = cleared(sc)
            new = _toward_open(shape, digits, move, sc, lim)
            if new == shape or (appr is not None and not appr.ok(new, digits)):
                continue
            strict = all(d[p] >= f - 1e-6 for p, f in floor.items())
            if not strict and _violation(d, clearance_mm) >= _violation(start, clearance_mm):
                continue
            cost = sum(abs(new[n] - shape[n]) for n in ACTUATOR_NAMES)
            if best[strict] is None or cost < best[strict][0] - 1e-9:
                best[strict] = (cost, digits, move, sc, new)
    return best[True] or best[False]


def _straighten_together(pq: _Pairs, pre: dict, close, clearance_mm: float, lim, appr):
    """The fallback when pair-by-pair moves leave a pair closer than the clearance: every digit
    of a close pair straightened by one common scale (bisection), the set grown by the digits
    of what is still close at scale 0, then each digit given back as much of its own shape as
    stays clear. Returns ``(shape, moved, still_close)``."""
    digits: list[str] = []
    while True:
        new = [d for a, b, _ in close for d in (_digit(a), _digit(b))
               if d in FLEXION and d not in digits]
        if not new:
            break
        digits += list(dict.fromkeys(new))
        close = pq.close(_toward_open(pre, digits, "straighten", 0.0, lim), clearance_mm)
    if close:   # not even straight: nothing to do here (left as blocked)
        return pre, {}, pq.close(pre, clearance_mm)

    def clear(scales):
        sh = dict(pre)
        for d, sc in scales.items():
            sh = _toward_open(sh, (d,), "straighten", sc, lim)
        return sh, not pq.close(sh, clearance_mm) and (appr is None or appr.ok(sh, digits))
    if not clear(dict.fromkeys(digits, 0.0))[1]:   # straight, they would hit the object
        return pre, {}, pq.close(pre, clearance_mm)
    sc = _bisect(lambda x: clear(dict.fromkeys(digits, x))[1], 0.0, 1.0)[0]
    scales = dict.fromkeys(digits, sc)
    for d in digits:        # give each digit back what it can keep
        scales[d] = _bisect(lambda x, d=d: clear(scales | {d: x})[1], sc, 1.0)[0]
    shape, _ = clear(scales)
    return shape, {d: [("straighten", round(x, 4))] for d, x in scales.items()
                   if any(shape[n] != pre[n] for n in DIGIT_ACTUATORS[d])}, \
        pq.close(shape, clearance_mm)


def clear_pregrasp(data: dict, *, kin=None, hc=None,
                   clearance_mm: float = DEFAULT_CLEARANCE_MM,
                   max_rounds: int = MAX_ROUNDS,
                   approach: bool = True) -> tuple[dict, PregraspFix]:
    """A copy of raw posture mapping ``data`` (file units) whose first keyframe keeps every
    non-adjacent pair of hand links at least ``clearance_mm`` apart (python-fcl), opening as
    little as it can, and what was done (module docstring). A file already clear comes back
    equal to ``data``."""
    from dexgrasp.grasping.approach import _pregrasp_deg
    kin, hc = _defaults(kin, hc)
    lim = _limits_deg(kin)
    pq = _Pairs(kin, hc)
    pre = _pregrasp_deg(data)
    before = pq.close(pre, clearance_mm)
    appr = _Approach(data, kin, hc, pre) if approach and before else None
    shape, moved = dict(pre), {}
    close = before
    for _ in range(max_rounds):
        if not close:
            break
        best = None
        for a, b, _d in close:   # deepest first; a pair no move clears is left for `blocked`
            best = _best_move(pq, shape, (a, b), clearance_mm, lim, appr)
            if best is not None:
                break
        if best is None:
            break
        _, digits, move, sc, shape = best
        for d in digits:
            moved.setdefault(d, []).append((move, round(sc, 4)))
        close = pq.close(shape, clearance_mm)
    if close:
        shape, moved, close = _straighten_together(pq, pre, before, clearance_mm, lim, appr)
    out, changed = with_pregrasp(data, shape)
    fix = PregraspFix(tuple(before), tuple(close), moved,
                      {n: [round(pre[n], 2), round(shape[n], 2)] for n in changed},
                      float(clearance_mm))
    if changed:
        out["notes"] = " ".join(filter(None, [str(data.get("notes") or "").strip(),
                                               _note(fix)]))
    return out, fix


def moved_text(moved: dict) -> str:
    """``index straighten x0.04, thumb thumb_cmc x0.95`` from :attr:`PregraspFix.moved`."""
    return ", ".join(f"{d} {m} x{s:.2f}" for d, steps in moved.items() for m, s in steps)


def _note(fix: PregraspFix) -> str:
    """The sentence a cleared file's notes get, so the edit is traceable."""
    worst = min((d for _, _, d in fix.before), default=0.0)
    pairs = ", ".join(f"{a}-{b}" for a, b, d in fix.before if d < 0) or "none overlapping"
    changes = ", ".join(f"{n} {a:g} -> {b:g}" for n, (a, b) in fix.changed_deg.items())
    return (f"Pregrasp cleared by `dexgrasp plan pregrasp` (clearance {fix.clearance_mm:g} mm; "
            f"the first keyframe put {pairs} into each other, deepest {-worst:.2f} mm): "
            f"{changes} deg{'; still closer: ' + ', '.join(fix.blocked) if fix.blocked else ''}.")
