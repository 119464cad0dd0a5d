"""Grasp planning in simulation: tune a posture until it passes a validation protocol.

``tune_posture(path)`` searches the few knobs a posture has that are a *command*, never physics:

- ``squeeze_deg``: how far the squeeze keyframe drives past the grasp keyframe, along each
  actuator's closing direction (the sign of squeeze - grasp in the file; for flexion actuators
  of the digits in ``expected_contacts`` that the file leaves equal, flexion). A position-
  controlled motor stalled on the object pushes in proportion to its tracking error until its
  H-bridge saturates, so this is how hard the grasp squeezes;
- ``abd_scale``: a factor on the four fingers' abduction targets in every keyframe (1, 0.5, 0),
  since spread fingers can press on each other before they reach the object;
- ``thumb_abd_deg``: a shift of ``thumb_abd`` in every keyframe (+-12 deg), which turns the
  plane the thumb flexes in, so a thumb that lands on a finger instead of the object can clear
  it;
- ``centre`` (pad opposition, small objects): shift the palm so the object's origin sits at the
  centroid of the fingertip pads of the expected digits at the grasp keyframe;
- ``thumb_post`` (pad and side opposition): the thumb's squeeze target stays at its grasp
  target, so only the fingers drive past contact and press the object onto the thumb, which
  its worm drives hold like a post (two saturated motors pushing against each other leave the
  object in an unstable balance when it is released);
- ``offset_mm``: a shift of the palm in its own frame (+x palmar: towards an object in front of
  the palm; +y radial; +z distal), applied to ``hand_pose``; the approach keeps its offset;
- ``reach_deg`` / ``reach_digits``: the digits of an unmet contact group that do not touch
  the object close further (their flexion actuators, from the grasp keyframe on, within
  limits; a digit already at its limits is not tried);
- ``stall_deg`` / ``stall_squeeze_deg`` (contact-relative squeeze): where each closing actuator
  stalled on the object in the file's own rollout (``PostureResult.squeeze_actuators_deg``,
  measured at the end of the squeeze, object fixed) becomes its grasp target, and the squeeze
  drives ``stall_squeeze_deg`` (10, then 5) past it. A first guess commands one digit far
  deeper past contact than another (a ring that meets the object early keeps the file's whole
  overdrive as tracking error, an index that meets it late little of it), so their squeeze
  forces differ by up to 10x and the fixture carries the difference; this gives every pressing
  motor the same tracking error;
- ``spread_deg`` / ``spread_pairs``: neighbouring fingers that press on each other (a
  python-fcl self-collision between their phalanges at the grasped state) turn apart by their
  abduction servos in every keyframe, the radial one of each pair radially and the ulnar one
  ulnarly (a finger between two such pairs stays), within limits;
- ``grip_n`` / ``grip_at`` (balanced squeeze): the squeeze re-solved by
  :func:`dexgrasp.grasping.squeeze.normal_squeeze` from where the digits stalled in an
  earlier rollout (``grip_at``, ``PostureResult.squeeze_actuators_deg``): each contact point
  4 mm along the object's inward normal, every digit pressing an equal share of ``grip_n``
  [N] as nearly as a zero net force and torque allow, held by torque limits derived by
  virtual work (``dexgrasp plan squeeze --grip-n N --from-rollout --min-share 1``);
- ``clear``: the approach cleared first by :func:`dexgrasp.grasping.approach.clear_approach`
  (``dexgrasp plan approach --retreat``): digits that would press the object on the way in are
  opened in the pregrasp, a palm inside the object moved back. Tried right after the file
  when its rollout failed the protocol's approach criterion; later candidates keep it.

Friction, gains, masses and the world are untouched: every candidate is judged by the same
protocol (default ``dexgrasp``) as the final check. The search is deterministic for a seed: the
file as it is; the file with its approach cleared, if the approach pressed the object; then
the contact-relative squeeze (10 and 5 deg past the stall) if any digit stalled on the object;
the balanced squeeze (grips 15 and 6 N) from the same stall angles;
then what its own failure points at: the digits that do not touch closed 8 and
16 deg further, neighbouring fingers that press on each other spread 4 and 8 deg apart, a
palm that does not touch moved 2 and 4 mm palmar (towards the object), and,
when the hand pushed the object with a net force above 2 N at the instant the fixture let go
(``release_net_force_palm_n``), the palm moved 3 and 6 mm so the object starts where the digits
push it; squeeze 12 and 25 deg; for pad grasps the centring, for pad and side grasps the thumb
post; finger abduction x0.5 and x0; thumb_abd +-12 deg; squeeze 40 deg; a greedy pass over the
palm offset (+-4 mm along palmar, distal, radial; a second step where one helps); then seeded
random perturbations of the best so far; each step keeps the best candidate so far and the
search stops at the first pass or when ``budget`` rollouts are spent. Candidates are screened
with the protocol's ``fail_fast`` variant (the rollout stops at the first failed check, except
that a grasp which misses only an expected contact while the hand still touches the object runs
the disturbances up to the first it fails: otherwise a candidate that holds the object better
but still misses a contact would score no higher than the one before it); the winner is
re-checked with the full protocol, and that result is what :class:`TuneResult` reports and the
written file's notes cite. A file is written only when its best candidate scores above the file
as it was.

Scores (:func:`score`): a pass scores 1000 minus the worst drift [mm] and rotation [deg];
otherwise each held disturbance direction scores 100; each contact group scores up to 30 for
its links and digits pressing at the end of the squeeze (object still fixed) and up to 20 for
touching after release; hand-hand contact force costs 0.5 per N (at most 60); penetration and
self-collision cost 60 each, a rollout that ends early 200; hand-object contact while the palm
moves in (``approach_contact_n``, which the fixture carries) costs 0.5 per N (at most 100),
passes included, so of two passes the one with the clean approach wins.
"""

from __future__ import annotations

import copy
import json
import re
import tempfile
import textwrap
from dataclasses import asdict, dataclass, field, replace
from functools import lru_cache
from pathlib import Path

import numpy as np
import yaml

from dexgrasp.hand.names import ACTUATOR_NAMES
from dexgrasp.yamlio import safe_load

__all__ = ["Candidate", "TuneResult", "tune_posture", "apply_candidate", "dump_posture_text",
           "score"]

_FLEX = {"thumb": ("thumb_cmc", "thumb_mcp", "thumb_ip")}
for _f in ("index", "middle", "ring", "little"):
    _FLEX[_f] = (f"{_f}_mcp", f"{_f}_pip")


@dataclass(frozen=True)
class Candidate:
    """One setting of the tuned knobs: squeeze overdrive [deg], palm shift in the palm frame
    [mm]. ``squeeze_deg=None`` keeps the file's own squeeze keyframe."""

    squeeze_deg: float | None = None
    offset_mm: tuple[float, float, float] = (0.0, 0.0, 0.0)
    abd_scale: float = 1.0
    thumb_abd_deg: float = 0.0
    centre: bool = False
    thumb_post: bool = False
    reach_deg: float = 0.0             # extra flexion of ``reach_digits`` at grasp and squeeze
    reach_digits: tuple[str, ...] = ()
    clear: bool = False                # approach cleared first (``dexgrasp plan approach``)
    #: contact-relative squeeze: ``(actuator, deg)`` where each closing actuator stalled on the
    #: object in an earlier rollout (``PostureResult.squeeze_actuators_deg``); the grasp
    #: keyframe moves there and the squeeze drives ``stall_squeeze_deg`` past it
    stall_deg: tuple[tuple[str, float], ...] = ()
    stall_squeeze_deg: float = 0.0
    #: neighbouring fingers ``(radial, ulnar)`` turned ``spread_deg`` apart by abduction
    spread_deg: float = 0.0
    spread_pairs: tuple[tuple[str, str], ...] = ()
    #: balanced squeeze: total normal force [N] and the actuator angles ``(name, deg)`` the
    #: contacts are found at (all 16, measured at the end of an earlier rollout's squeeze)
    grip_n: float = 0.0
    grip_at: tuple[tuple[str, float], ...] = ()

    def label(self) -> str:
        s = "file" if self.squeeze_deg is None else f"{self.squeeze_deg:g}"
        return (f"squeeze {s} deg, offset {tuple(round(v, 1) for v in self.offset_mm)} mm, "
                f"finger abduction x{self.abd_scale:g}, thumb_abd {self.thumb_abd_deg:+g} deg"
                f"{', object centred between the tips' if self.centre else ''}"
                f"{', thumb held at its grasp target' if self.thumb_post else ''}"
                f"{_reach_label(self)}"
                f"{', approach cleared' if self.clear else ''}"
                f"{_stall_label(self)}{_spread_label(self)}"
                f"{f', squeeze balanced at {self.grip_n:g} N' if self.grip_n else ''}")


def _spread_label(c: Candidate) -> str:
    if not (c.spread_deg and c.spread_pairs):
        return ""
    pairs = ", ".join(f"{r}-{u}" for r, u in c.spread_pairs)
    return f", {pairs} spread {c.spread_deg:g} deg apart"


def _stall_label(c: Candidate) -> str:
    if not c.stall_deg:
        return ""
    acts = ", ".join(n for n, _ in c.stall_deg)
    return f", squeeze {c.stall_squeeze_deg:g} deg past where {acts} stalled"


def _reach_label(c: Candidate) -> str:
    if not (c.reach_deg and c.reach_digits):
        return ""
    return f", {'+'.join(c.reach_digits)} closed {c.reach_deg:+g} deg further"


@dataclass
class TuneResult:
    """The search's outcome: the best candidate, its full-protocol result, every trial."""

    file: str
    best: Candidate
    passed: bool
    result: dict
    trials: list[dict] = field(default_factory=list)
    written: str | None = None
    #: with ``robust_repeats``: {"repeats", "noise_mm", "passed": repeats of the best that
    #: passed, "shifts_mm": the palm shifts tried}; None without
    robust: dict | None = None

    def to_dict(self) -> dict:
        d = asdict(self)
        d["best"] = asdict(self.best) | {"label": self.best.label()}
        return d


def _rpy_matrix(rpy_deg) -> np.ndarray:
    from dexgrasp.kinematics.chain import transform
    return transform(np.zeros(3), np.radians(rpy_deg))[:3, :3]


def effective_actuators(keyframes) -> list[dict]:
    """Each keyframe's full actuator map [deg] (unnamed actuators keep earlier values)."""
    cur = {n: 0.0 for n in ACTUATOR_NAMES}
    out = []
    for kf in keyframes:
        cur = cur | {k: float(v) for k, v in kf["actuators_deg"].items()}
        out.append(dict(cur))
    return out


def last_stage(keyframes, stage: str) -> int:
    """Index of the last keyframe of ``stage`` in a raw keyframe list."""
    stages = [k["stage"] for k in keyframes]
    return len(stages) - 1 - stages[::-1].index(stage)


def straight_pips(data) -> set[str]:
    """The PIP actuators of raw posture ``data``'s extended fingers (``extended: true``,
    #17's index), which the search leaves where the file has them: a squeeze or reach that
    curls such a finger round the object fails the grasp type."""
    return {f"{ln.split('_')[0]}_pip" for grp in data["expected_contacts"]
            if grp.get("extended") for ln in grp["links"]}


def _closing_dirs(data) -> dict[str, float]:
    """Per actuator, the sign in which the squeeze closes (see the module docstring)."""
    eff = effective_actuators(data["keyframes"])
    g = eff[last_stage(data["keyframes"], "grasp")]
    s = eff[last_stage(data["keyframes"], "squeeze")]
    digits = {ln.split("_")[0] for grp in data["expected_contacts"] for ln in grp["links"]}
    straight = straight_pips(data)
    out = {}
    for n in ACTUATOR_NAMES:
        d = s[n] - g[n]
        if abs(d) > 1e-9:
            out[n] = float(np.sign(d))
        elif any(n in _FLEX.get(dg, ()) for dg in digits) and n not in ("thumb_cmc", *straight):
            out[n] = 1.0
    return out


def shift_palm(data: dict, offset_mm) -> None:
    """Move raw posture ``data``'s ``hand_pose`` by ``offset_mm`` in the palm's own frame."""
    hp = data["hand_pose"]
    R = _rpy_matrix(hp.get("rpy_deg", [0, 0, 0]))
    hp["position_mm"] = [round(float(v), 2) for v in
                         np.asarray(hp["position_mm"], float) + R @ np.asarray(offset_mm, float)]


def apply_candidate(data: dict, cand: Candidate, kin=None) -> dict:
    """A copy of the raw posture mapping (file units) with ``cand`` applied; ``kin`` (default
    the built-in hand) places the pads for the centring."""
    from dexgrasp.library.posture import actuator_limits_deg
    out = copy.deepcopy(data)
    if cand.clear:       # the pregrasp opened (and the pose retreated) to clear the approach
        from dexgrasp.grasping.approach import clear_approach
        out, _ = clear_approach(out, kin=kin, retreat=True)
    offset = np.asarray(cand.offset_mm, float)
    if cand.centre:
        offset = offset + _centring_mm(out, cand, kin)
    if np.any(offset):
        shift_palm(out, offset)
    if cand.abd_scale != 1.0:
        for kf in out["keyframes"]:
            for n in list(kf["actuators_deg"]):
                if n.endswith("_abd") and n != "thumb_abd":
                    kf["actuators_deg"][n] = round(cand.abd_scale * kf["actuators_deg"][n], 2)
    if cand.spread_deg and cand.spread_pairs:
        _spread(out, cand, kin)
    if cand.thumb_abd_deg:
        from dexgrasp.library.posture import actuator_limits_deg as _lim
        lo, hi = _lim()["thumb_abd"]
        eff = effective_actuators(out["keyframes"])
        for kf, e in zip(out["keyframes"], eff, strict=True):
            kf["actuators_deg"]["thumb_abd"] = round(float(np.clip(
                e["thumb_abd"] + cand.thumb_abd_deg, lo, hi)), 2)
    if cand.squeeze_deg is not None:
        lim = actuator_limits_deg()
        dirs = _closing_dirs(data)
        si = last_stage(out["keyframes"], "squeeze")
        g = effective_actuators(out["keyframes"])[last_stage(out["keyframes"], "grasp")]
        sq = {}
        for n, sign in dirs.items():
            v = g[n] + sign * (0.0 if cand.thumb_post and n.startswith("thumb_") else
                               cand.squeeze_deg)
            sq[n] = round(float(np.clip(v, lim[n][0], lim[n][1])), 2)
        out["keyframes"][si]["actuators_deg"] = sq
    if cand.stall_deg:
        _rebase_on_stall(out, data, cand)
    # after the contact-relative rebase, which sets stalled actuators' targets outright: a
    # short digit that stalled (on a neighbour, say) must still close further
    if cand.reach_deg and cand.reach_digits:
        _reach(out, cand)
    if cand.grip_n and cand.grip_at:      # last: it re-solves the squeeze keyframe
        try:
            out = _balanced_squeeze(out, kin or _default_kin(), cand.grip_n,
                                    dict(cand.grip_at))
        except ValueError:   # a later knob (a palm shift) took every digit out of reach:
            pass             # the candidate keeps the squeeze the other knobs gave it
    if out["keyframes"][0] != data["keyframes"][0]:   # the rollout teleports the hand there
        from dexgrasp.grasping.pregrasp import clear_pregrasp
        out, _ = clear_pregrasp(out, kin=kin)
    return out


def _rebase_on_stall(out: dict, data: dict, cand: Candidate) -> None:
    """The contact-relative squeeze of ``cand`` applied to ``out`` in place: each stalled
    actuator's grasp target becomes its stall angle and its squeeze target that angle plus
    ``stall_squeeze_deg`` along its closing direction (within limits), so every digit presses
    with the same tracking error, whatever depth past contact the file commanded."""
    from dexgrasp.library.posture import actuator_limits_deg
    lim = actuator_limits_deg()
    dirs = _closing_dirs(data)
    kfs = out["keyframes"]
    g, sq = kfs[last_stage(kfs, "grasp")]["actuators_deg"], \
        kfs[last_stage(kfs, "squeeze")]["actuators_deg"]
    for n, at in cand.stall_deg:
        at = float(np.clip(at, *lim[n]))
        g[n] = round(at, 2)
        sq[n] = round(float(np.clip(at + dirs.get(n, 1.0) * cand.stall_squeeze_deg, *lim[n])),
                      2)


#: the balanced squeeze's grips [N], in the order tried
_GRIPS_N = (15.0, 6.0)


def _balanced_squeeze(data: dict, kin, grip_n: float, at_deg: dict) -> dict:
    """The ``grip_n`` knob: ``dexgrasp plan squeeze --grip-n GRIP --from-rollout --min-share 1
    --depth-mm 4 --max-gap-mm 5`` on ``data``, the contacts found at ``at_deg`` [deg]; raises
    ValueError when no contact digit is within reach there."""
    from dexgrasp.grasping.squeeze import normal_squeeze
    return normal_squeeze(data, kin, depth_mm=4.0, grip_n=grip_n, min_share=1.0,
                          max_gap_mm=5.0, at_deg=at_deg)[0]


def _grip_at(ev, cand) -> tuple[tuple[str, float], ...]:
    """All 16 actuator angles [deg] measured at the end of ``cand``'s screened squeeze, if
    the balanced squeeze can be solved there (some contact digit within reach), else ``()``."""
    at = getattr(ev.results.get(cand), "squeeze_actuators_deg", None)
    if not at:
        return ()
    grip_at = tuple((n, round(float(v), 3)) for n, v in at.items())
    try:
        _balanced_squeeze(apply_candidate(ev.data, cand, ev.kin), ev.kin, _GRIPS_N[0],
                          dict(grip_at))
    except ValueError:            # no contact digit near the object there
        return ()
    return grip_at


#: an actuator whose measured angle at the end of the squeeze is this far short of its target
#: [deg] stalled on the object (it is pressing); closer, it reached its target
_STALL_DEG = 1.0


def _stalled(ev, cand) -> tuple[tuple[str, float], ...]:
    """The closing actuators that stalled short of their squeeze target in ``cand``'s
    screened rollout, with the angle [deg] each stopped at (``()`` if none or no rollout)."""
    res = ev.results.get(cand)
    at = getattr(res, "squeeze_actuators_deg", None)
    if not at:
        return ()
    data = apply_candidate(ev.data, cand)
    sq = effective_actuators(data["keyframes"])[last_stage(data["keyframes"], "squeeze")]
    return tuple((n, round(float(at[n]), 2)) for n, sign in _closing_dirs(data).items()
                 if (sq[n] - at[n]) * sign > _STALL_DEG)


#: the four fingers from radial to ulnar (neighbours are adjacent here)
_FINGER_ORDER = ("index", "middle", "ring", "little")
#: neighbouring fingers that press on each other turn apart by this much [deg], then twice it
_SPREAD_DEG = 4.0


def _radial_sign(kin, finger: str) -> float:
    """+1 if raising ``finger``'s abduction servo moves its fingertip radially (palm +y) at the
    open hand, -1 if ulnarly (``kin``'s own convention, measured, not assumed)."""
    from dexgrasp.hand.names import ACTUATOR_NAMES
    a = np.zeros(len(ACTUATOR_NAMES))
    y0 = kin.forward(kin.actuators_to_joints(a))[f"{finger}_tip"][1, 3]
    a[ACTUATOR_NAMES.index(f"{finger}_abd")] = 0.05
    y1 = kin.forward(kin.actuators_to_joints(a))[f"{finger}_tip"][1, 3]
    return 1.0 if y1 > y0 else -1.0


def _colliding_neighbours(ev, cand) -> tuple[tuple[str, str], ...]:
    """Pairs ``(radial, ulnar)`` of neighbouring fingers whose phalanges collide (python-fcl,
    at the grasped state) in ``cand``'s screened result."""
    res = ev.results.get(cand)
    if res is None or res.passed or not res.self_collisions:
        return ()
    from dexgrasp.library.posture import digit_of
    order = _FINGER_ORDER
    pairs = set()
    for a, b, *_ in res.self_collisions:
        da, db = digit_of(a), digit_of(b)
        if da in order and db in order and abs(order.index(da) - order.index(db)) == 1:
            pairs.add(tuple(sorted((da, db), key=order.index)))
    return tuple(sorted(pairs, key=lambda pr: order.index(pr[0])))


def _spread(out: dict, cand: Candidate, kin=None) -> None:
    """Turn each pair of ``cand.spread_pairs`` apart by ``cand.spread_deg`` of abduction in
    every keyframe (within limits), in place."""
    from dexgrasp.library.posture import actuator_limits_deg
    kin = kin or _default_kin()
    lim = actuator_limits_deg()
    radial = dict.fromkeys(_FINGER_ORDER, 0.0)     # [deg] towards palm +y
    for r, u in cand.spread_pairs:
        radial[r] += cand.spread_deg
        radial[u] -= cand.spread_deg
    turn = {f: _radial_sign(kin, f) * d for f, d in radial.items() if d}   # [deg] servo
    eff = effective_actuators(out["keyframes"])
    for kf, e in zip(out["keyframes"], eff, strict=True):
        for f, d in turn.items():
            n = f"{f}_abd"
            kf["actuators_deg"][n] = round(float(np.clip(e[n] + d, *lim[n])), 2)


def _reach(out: dict, cand: Candidate) -> None:
    """Close ``cand.reach_digits`` ``cand.reach_deg`` further (flexion actuators, within
    limits) in the grasp keyframe and every keyframe after it, so a digit that stops short of
    the object reaches it."""
    from dexgrasp.library.posture import actuator_limits_deg
    lim = actuator_limits_deg()
    gi = last_stage(out["keyframes"], "grasp")
    eff = effective_actuators(out["keyframes"])
    straight = straight_pips(out)
    names = [n for d in cand.reach_digits for n in _FLEX.get(d, ()) if n not in straight]
    for kf, e in list(zip(out["keyframes"], eff, strict=True))[gi:]:
        for n in names:
            kf["actuators_deg"][n] = round(float(np.clip(e[n] + cand.reach_deg, *lim[n])), 2)


def _met(group, forces) -> float:
    """How far (0..1) contact ``forces`` {link: N} go towards meeting a contact group."""
    hit = [ln for ln in group.links if forces.get(ln, 0.0) > 1e-3]
    digits = {ln.split("_")[0] for ln in hit}
    return 0.5 * min(1.0, len(hit) / group.min) + \
        0.5 * min(1.0, len(digits) / group.min_digits)


def _centring_mm(data, cand, kin=None) -> np.ndarray:
    """The palm shift [mm, palm frame] that puts the object's origin at the centroid of the
    fingertip pads (``{digit}_tip``) of the digits in ``expected_contacts``, at the grasp
    keyframe with ``cand``'s abduction and thumb changes (pinch-point placement)."""
    from dexgrasp.library.posture import hand_pose_matrix
    tmp = apply_candidate(data, replace(cand, centre=False, offset_mm=(0.0, 0.0, 0.0),
                                        squeeze_deg=None))
    g = effective_actuators(tmp["keyframes"])[last_stage(tmp["keyframes"], "grasp")]
    fk = (kin or _default_kin()).forward_actuators(np.radians([g[n] for n in ACTUATOR_NAMES]))
    digits = sorted({ln.split("_")[0] for grp in data["expected_contacts"]
                     for ln in grp["links"]} - {"palm"})
    if not digits:
        return np.zeros(3)
    m = np.mean([fk[f"{d}_tip"][:3, 3] for d in digits], axis=0)
    c = np.linalg.inv(hand_pose_matrix(data["hand_pose"]))[:3, 3]   # object origin, palm [m]
    return (c - m) * 1e3


@lru_cache(maxsize=1)
def _default_kin():
    from dexgrasp.kinematics import HandKinematics
    return HandKinematics.default()


def score(res, groups=()) -> float:
    """The search objective of a :class:`~dexgrasp.grasping.check.PostureResult` whose
    posture has contact ``groups`` (module docstring)."""
    # an approach that runs into the (fixed) object: a free object would be knocked away
    approach = min(100.0, 0.5 * (res.approach_contact_n or 0.0))
    if res.passed:
        return 1000.0 - (res.drift_mm or 0.0) - (res.rotation_deg or 0.0) - approach
    s = 100.0 * sum(bool(d["held"]) for d in res.per_direction.values()) - approach
    for g in groups:   # pressing at the end of the squeeze (object still fixed) ...
        s += 30.0 * _met(g, res.squeeze_contact_links)
        # ... and still touching after release
        s += 20.0 * _met(g, g.counted(res.contact_links, res.tip_contact_links))
    s -= min(60.0, 0.5 * (res.hand_self_contact_n or 0.0))
    s -= 60.0 * any(r.startswith("penetration") for r in res.reasons)
    s -= 60.0 * any(r.startswith("self-collision") for r in res.reasons)
    s -= 200.0 * any(r.startswith(("rollout", "settle")) for r in res.reasons)
    return s


def _fmt(v) -> str:
    return yaml.safe_dump(v, default_flow_style=True, width=10_000, sort_keys=False).strip() \
        .removesuffix("...").strip()


def dump_posture_text(data: dict, header: list[str] | None = None) -> str:
    """Posture file text in the library's layout (flow-style keyframes, one per line)."""
    lines = list(header or ["# yaml-language-server: $schema=../schema/posture.schema.json"])
    fx = ", ".join(f"{k}: {json.dumps(v)}" if k in ("virtual_fingers", "vf3") else
                   f"{k}: {_fmt(v)}" for k, v in data["feix"].items())
    lines.append(f"feix: {{{fx}}}")
    lines.append(f"object: {data['object']}")
    hp = data["hand_pose"]
    lines += ["hand_pose:            # the palm frame in the object frame",
              f"  position_mm: {_fmt([round(float(v), 2) for v in hp['position_mm']])}",
              f"  rpy_deg: {_fmt([round(float(v), 3) for v in hp.get('rpy_deg', [0, 0, 0])])}"]
    if "approach" in data:
        lines.append("approach:")
        lines += [f"  {k}: {_fmt(v)}" for k, v in data["approach"].items()]
    lines.append("keyframes:")
    lines += [f"  - {_fmt(k)}" for k in data["keyframes"]]
    lines.append("expected_contacts:")
    lines += [f"  - {_fmt(g)}" for g in data["expected_contacts"]]
    if data.get("notes"):
        lines.append("notes: >-")
        lines += ["  " + ln for ln in textwrap.wrap(" ".join(str(data["notes"]).split()), 92,
                                                        break_on_hyphens=False)]
    return "\n".join(lines) + "\n"


def leading_comments(text: str) -> list[str]:
    """The file's leading comment lines, unchanged."""
    out = []
    for ln in text.splitlines():
        if not ln.startswith("#"):
            break
        out.append(ln)
    return out


def _header(text: str) -> list[str]:
    """The file's leading comment lines, with "not yet tuned" wording updated."""
    joined = "\n".join(leading_comments(text))
    if "not yet\n# tuned in simulation" in joined:
        joined = joined.replace("first-guess posture (kinematic contact search, not yet\n"
                                "# tuned in simulation)", "kinematic first guess, tuned in "
                                "simulation by\n# `dexgrasp plan tune`")
    return joined.splitlines()


def _short_digits(ev, cand) -> tuple[str, ...]:
    """Digits of the unmet contact groups that do not touch the object after release in
    ``cand``'s screened result (palm excluded: it has no actuator)."""
    res = ev.results.get(cand)
    if res is None or res.passed:
        return ()
    from dexgrasp.library.posture import actuator_limits_deg, digit_of
    touching = {ln for ln, f in res.contact_links.items() if f > 1e-3}
    tips = {ln for ln, f in res.tip_contact_links.items() if f > 1e-3}
    out = set()
    for g in ev.groups:
        if g.unmet(touching, tips):
            out |= {digit_of(ln) for ln in g.links} - {digit_of(ln) for ln in touching}
    # a digit already closed to its limits at the squeeze cannot reach further
    lim = actuator_limits_deg()
    data = apply_candidate(ev.data, cand)
    sq = effective_actuators(data["keyframes"])[last_stage(data["keyframes"], "squeeze")]
    room = {d for d in out - {"palm"}
            if any(sq[n] < lim[n][1] - 1.0 for n in _FLEX.get(d, ()))}
    return tuple(sorted(room))


def _palm_short(ev, cand) -> bool:
    """Whether an unmet contact group lists the palm and the palm does not touch."""
    res = ev.results.get(cand)
    if res is None or res.passed or res.contact_links.get("palm", 0.0) > 1e-3:
        return False
    touching = {ln for ln, f in res.contact_links.items() if f > 1e-3}
    return any(g.unmet(touching) and "palm" in g.links for g in ev.groups)


#: the contact-relative squeeze: how far past its stall angle each pressing actuator drives
#: [deg] (then half of it)
_STALL_SQUEEZE_DEG = 10.0

_PUSH_MIN_N = 2.0    # a net force at release above this [N] moves the object ...
_PUSH_STEP_MM = 3.0  # ... by this much along it


def _push_offset_mm(ev, cand):
    """A palm shift [mm, palm frame] that moves the object ``_PUSH_STEP_MM`` along the net
    force the hand put on it when the fixture let go (``None`` below ``_PUSH_MIN_N``): the
    object is placed where the digits would push it."""
    res = ev.results.get(cand)
    if res is None or res.passed or not res.release_net_force_n or \
            res.release_net_force_n < _PUSH_MIN_N:
        return None
    F = np.asarray(res.release_net_force_palm_n, float)
    return -_PUSH_STEP_MM * F / np.linalg.norm(F)


class _Evaluator:
    """Runs candidates of one posture file through a protocol; keeps every trial."""

    def __init__(self, path: Path, protocol: str, kin=None):
        from dexgrasp.grasping.protocol import get_protocol
        from dexgrasp.kinematics import HandKinematics
        from dexgrasp.library.posture import load_posture
        self.path = Path(path)
        self.text = self.path.read_text()
        self.data = safe_load(self.text)
        self.proto = get_protocol(protocol)
        self.screen = replace(self.proto, fail_fast=True)
        self.kin = kin or HandKinematics.default()
        # candidate files; removed when the evaluator is collected (or at exit)
        self._tmpdir = tempfile.TemporaryDirectory(prefix="dexgrasp-plan-")
        self.tmp = Path(self._tmpdir.name)
        self.trials: list[dict] = []
        self.seen: dict[Candidate, float] = {}
        self.results: dict = {}     # screened results by candidate
        self.groups = load_posture(self.path).expected_contacts
        self.passed_result = None   # a screened pass: fail-fast changed nothing, so it is final

    def run(self, cand: Candidate, *, full: bool = False, shift_mm=None):
        """One rollout of ``cand`` (screened, or ``full``); ``shift_mm``: a robustness repeat
        with the palm moved that far in its own frame [mm] (not recorded as the candidate's
        own result)."""
        from dexgrasp.grasping.check import check_posture
        from dexgrasp.library.posture import load_posture
        f = self.tmp / self.path.name
        data = apply_candidate(self.data, cand, self.kin)
        if shift_mm is not None:
            shift_palm(data, shift_mm)
        f.write_text(dump_posture_text(data))
        posture = load_posture(f)
        proto = self.proto if full else self.screen
        if shift_mm is not None and proto.approach_guard_n is None:
            # the shift models the arm's pose error: a palm that sits on the object moved
            # into it would fail the approach criterion however good the grasp; a real arm
            # that misses its pose stops on contact, so the repeats approach guarded
            from dexgrasp.grasping.protocol import GUARD_N
            proto = replace(proto, approach_guard_n=GUARD_N)
        res = check_posture(posture, proto, kin=self.kin)
        sc = score(res, self.groups)
        if not full and shift_mm is None:
            self.seen[cand] = sc
            self.results[cand] = res
        self.trials.append({"candidate": cand.label(), "full_protocol": full,
                            "palm_shift_mm": None if shift_mm is None else
                            [round(float(v), 4) for v in shift_mm],
                            "score": round(sc, 2), "passed": res.passed,
                            "reasons": res.reasons, "drift_mm": res.drift_mm,
                            "epsilon": res.epsilon})
        return res, sc


def robust_shifts_mm(seed: int, repeats: int, noise_mm: float) -> list[list[float]]:
    """The palm shifts [mm] of the robustness repeats: seeded N(0, ``noise_mm``) per palm axis,
    the same for every candidate of a search (common random numbers: candidates differ by
    their grasp, not by their luck)."""
    rng = np.random.default_rng([seed, 7919])
    return [[float(v) for v in rng.normal(0.0, noise_mm, 3)] for _ in range(repeats)]


def tune_posture(path, *, protocol: str = "dexgrasp", budget: int = 16, seed: int = 0,
                 write: bool = False, log=None, kin=None, spec: str | None = None,
                 robust_repeats: int = 0, robust_noise_mm: float = 0.5) -> TuneResult:
    """Search ``path``'s squeeze and palm offset (module docstring); with ``write`` the best
    candidate is written back to ``path`` (only when it beats the file as it is). ``spec``: a
    hand description file to tune for (default the built-in hand; ``kin`` overrides it).
    ``robust_repeats``: a candidate that passes counts as a pass only if it also passes that
    many repeats with the palm shifted by :func:`robust_shifts_mm` (``robust_noise_mm`` per
    axis), approaching guarded (the arm stops on contact, as the ``guarded`` protocol's, so a
    palm moved into the object is stopped by it rather than failing the approach); its score
    is the worst of its rollouts. Contact-rich rollouts are chaotic, so a
    grasp that passes by a thread can fail on another CPU; this asks for one that passes
    around its pose. Repeats do not count against ``budget``."""
    if kin is None and spec is not None:
        from dexgrasp.experiments.kinds.common import kinematics_from_config
        kin = kinematics_from_config({"hand": {"spec": str(spec)}})
    ev = _Evaluator(path, protocol, kin)
    rng = np.random.default_rng(seed)
    best, best_s = Candidate(), -np.inf
    shifts = robust_shifts_mm(seed, robust_repeats, robust_noise_mm)
    robust_passed: dict[Candidate, int] = {}

    def trial(c: Candidate) -> bool:
        nonlocal best, best_s
        if c in ev.seen or len(ev.seen) >= budget:
            return False
        res, sc = ev.run(c)
        passed = res.passed
        if passed and shifts:
            n_ok = 0
            for d in shifts:
                r_k, s_k = ev.run(c, shift_mm=d)
                n_ok += r_k.passed
                sc = min(sc, s_k)
                if log:
                    log(f"{Path(path).stem}: {c.label()}: palm shift "
                        f"{[round(v, 2) for v in d]} mm: score {s_k:.0f}"
                        f"{' PASS' if r_k.passed else ''}")
            robust_passed[c] = n_ok
            passed = n_ok == len(shifts)
            ev.seen[c] = sc
        if passed:
            ev.passed_result = res
        if log:
            log(f"{Path(path).stem}: {c.label()}: score {sc:.0f}"
                f"{' PASS' if passed else ''}")
        if sc > best_s:
            best, best_s = c, sc
        return passed

    done = trial(Candidate())
    # an approach that presses the object: clear it (every later candidate builds on that)
    first = ev.results.get(Candidate())
    cap = ev.proto.max_approach_contact_n
    if first is not None and cap is not None and (first.approach_contact_n or 0.0) > cap:
        done = done or trial(Candidate(clear=True))
    # every stalled digit pressed with the same tracking error (the file's grasp keyframe may
    # command one digit far deeper past contact than another: unequal squeeze forces)
    stall = _stalled(ev, best)
    for deg in (_STALL_SQUEEZE_DEG, _STALL_SQUEEZE_DEG / 2):
        if stall:
            done = done or trial(replace(best, stall_deg=stall, stall_squeeze_deg=deg))
    # the pushes balanced and held by torque limits, from where the digits stalled
    grip_at = () if done else _grip_at(ev, Candidate(clear=best.clear))
    for g in _GRIPS_N:
        if grip_at:
            done = done or trial(Candidate(clear=best.clear, grip_n=g, grip_at=grip_at))
    # the file's own failure: digits that do not touch close further; an object the
    # digits push away (net force at release) is placed where they push it
    short = _short_digits(ev, best)
    for deg in (8.0, 16.0):
        if short:
            done = done or trial(replace(best, reach_deg=deg, reach_digits=short))
    spread = _colliding_neighbours(ev, best)   # fingers pressing on each other: apart
    for deg in (_SPREAD_DEG, 2 * _SPREAD_DEG):
        if spread:
            done = done or trial(replace(best, spread_deg=deg, spread_pairs=spread))
    if _palm_short(ev, best):   # the palm does not touch: move it towards the object
        for mm in (2.0, 4.0):
            off = tuple(float(v) for v in np.asarray(best.offset_mm) + (mm, 0.0, 0.0))
            done = done or trial(replace(best, offset_mm=off))
    push = _push_offset_mm(ev, best)
    for k in (1.0, 2.0):
        if push is not None:
            off = tuple(round(float(v), 1) for v in np.asarray(best.offset_mm) + k * push)
            done = done or trial(replace(best, offset_mm=off))
    pinch = ev.data["feix"]["opposition"] == "pad" and \
        np.linalg.norm(_centring_mm(ev.data, Candidate())) < 15.0
    for sq in (12.0, 25.0):
        done = done or trial(Candidate(sq, clear=best.clear))
    if pinch:   # small objects between the pads: put the object where the pads meet
        done = done or trial(replace(best, centre=True))
    if ev.data["feix"]["opposition"] != "palm":   # the worm-driven thumb as a fixed post
        done = done or trial(replace(best, thumb_post=True,
                                     squeeze_deg=max(best.squeeze_deg or 0.0, 20.0)))
    for k in (0.5, 0.0):
        done = done or trial(Candidate(best.squeeze_deg, best.offset_mm, k, clear=best.clear))
    for k in (12.0, -12.0):
        done = done or trial(replace(best, thumb_abd_deg=k))
    done = done or trial(replace(best, squeeze_deg=40.0))
    for axis in (0, 2, 1):           # palmar first, then distal, then radial
        for step in (4.0, -4.0):
            before = best
            off = list(best.offset_mm)
            off[axis] += step
            done = done or trial(replace(best, offset_mm=tuple(off)))
            if best is not before:   # it helped: one more step the same way
                off[axis] += step
                done = done or trial(replace(best, offset_mm=tuple(off)))
                break
    while not done and len(ev.seen) < budget:
        s0 = best.squeeze_deg if best.squeeze_deg is not None else 12.0
        s = float(np.clip(round(s0 + rng.normal(0, 8)), 0, 60))
        off = tuple(round(float(v), 1) for v in np.asarray(best.offset_mm) +
                    rng.normal(0, [3.0, 4.0, 6.0]))
        done = trial(replace(best, squeeze_deg=s, offset_mm=off))
    res = ev.passed_result
    if res is None:
        res, _ = ev.run(best, full=True)
    robust = None
    if shifts:
        if best not in robust_passed and res.passed:     # not screened as a pass: repeat now
            robust_passed[best] = sum(ev.run(best, shift_mm=d)[0].passed for d in shifts)
        robust = {"repeats": len(shifts), "noise_mm": robust_noise_mm,
                  "passed": robust_passed.get(best, 0),
                  "shifts_mm": [[round(v, 4) for v in d] for d in shifts]}
    ok = res.passed and (robust is None or robust["passed"] == robust["repeats"])
    out = TuneResult(str(path), best, ok, res.to_dict(), ev.trials, robust=robust)
    base_s = ev.seen.get(Candidate())     # the file as it is (robust score with repeats)
    improved = best != Candidate() and (base_s is None or best_s > base_s)
    if write and improved:
        data = apply_candidate(ev.data, best, ev.kin)
        hand = "" if spec is None else f", hand {spec}"
        rb = "" if robust is None else (
            f"; {robust['passed']} of {robust['repeats']} repeats with the palm shifted by "
            f"N(0, {robust_noise_mm:g} mm) per axis pass")
        note = (f" Tuned by `dexgrasp plan tune` (protocol {protocol}, seed {seed}{hand}, "
                f"{len(ev.seen)} screened rollouts): {best.label()}; full-protocol result "
                f"{'PASS' if res.passed else 'FAIL'}"
                f"{'' if res.passed else ': ' + _clip('; '.join(res.reasons), 300)}{rb}.")
        data["notes"] = _without_tune_note(data.get("notes", "")) + note
        Path(path).write_text(dump_posture_text(data, _header(ev.text)))
        out.written = str(path)
    return out


def _clip(text: str, n: int) -> str:
    """``text`` cut to at most ``n`` characters at a word boundary, marked with an ellipsis."""
    if len(text) <= n:
        return text
    return text[:n - 4].rsplit(" ", 1)[0].rstrip(";,(") + " ..."


def _without_tune_note(notes) -> str:
    """``notes`` without an earlier ``dexgrasp plan tune`` sentence; every other sentence
    (``dexgrasp plan approach``'s and ``plan pregrasp``'s, a user's) is kept. The tune sentence
    ends at the first full stop followed by a new sentence (a capital, a backtick or a
    parenthesis) or the end: its own numbers and reasons have no full stop followed by a
    space."""
    return re.sub(r"\s*Tuned by `dexgrasp plan tune`.*?\.(?=\s+[A-Z`(]|$)", "",
                  " ".join(str(notes or "").split())).strip()


def tune_many(paths, *, protocol="dexgrasp", budget=16, seed=0, write=False, workers=1,
              log=None, spec=None, robust_repeats=0, robust_noise_mm=0.5) -> list[TuneResult]:
    """:func:`tune_posture` over ``paths``, ``workers`` processes (results in input order)."""
    rob = {"robust_repeats": robust_repeats, "robust_noise_mm": robust_noise_mm}
    if workers <= 1 or len(paths) <= 1:
        return [tune_posture(p, protocol=protocol, budget=budget, seed=seed, write=write,
                             log=log, spec=spec, **rob) for p in paths]
    from concurrent.futures import ProcessPoolExecutor
    with ProcessPoolExecutor(max_workers=workers) as ex:
        futs = [ex.submit(tune_posture, p, protocol=protocol, budget=budget, seed=seed,
                          write=write, log=_stderr if log else None, spec=spec, **rob)
                for p in paths]
        out = []
        for p, f in zip(paths, futs, strict=True):
            r = f.result()
            if log:
                log(f"{Path(p).stem}: best {r.best.label()}: "
                    f"{'PASS' if r.passed else 'FAIL ' + '; '.join(r.result['reasons'])[:160]}")
            out.append(r)
        return out


def _stderr(msg: str) -> None:
    import sys
    print(msg, file=sys.stderr, flush=True)


def save_log(results, path) -> Path:
    """Every trial of every tuned posture as JSON lines."""
    path = Path(path)
    with path.open("w") as fh:
        for r in results:
            fh.write(json.dumps(r.to_dict(), default=str) + "\n")
    return path
