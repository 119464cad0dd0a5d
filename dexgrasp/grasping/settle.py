"""Re-staging a posture where its grasp settles (``dexgrasp plan settle``).

A posture stages the object at its ``hand_pose`` (held by a fixture while the hand closes),
then lets it go. When the squeeze does not balance there, the object moves on release and
the grasp that the disturbances test is one the object fell into
(:attr:`dexgrasp.grasping.check.CheckResult.release_shift_mm`). Re-staging moves the
posture's ``hand_pose`` to where the grasp settled in the full-protocol rollout
(:attr:`~dexgrasp.grasping.check.CheckResult.settled_hand_pose`: the palm in the object frame
at the end of the settle), so the fixture holds the object where the digits hold it; the
actuator targets, the approach (in the palm frame) and the expected contacts are kept. Each
round starts from the previous one's settled pose; the posture is then judged afresh, the
whole protocol from its approach (the digits' pregrasp first opened where the moved
approach would run into the object, as ``dexgrasp plan approach`` does). Only a round that
passes replaces the posture: the passing round with the least release shift (then the least
drift), if the posture as it was fails or passes with a larger release shift; a failing
round is reported, never kept. The object has to be held at the end of a round's settle
(some contact) for the next round; a posture that loses it has nowhere to re-stage.

Frames and units as in the posture files: ``hand_pose`` is ``T_object_palm``, millimetres and
URDF roll-pitch-yaw in degrees.
"""

from __future__ import annotations

import copy
import tempfile
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

__all__ = ["SettleRound", "SettleResult", "settle_posture"]


@dataclass
class SettleRound:
    """One staging of the posture: its hand pose and what the full protocol made of it."""

    round: int                       # 0: the posture as it was
    hand_pose: dict
    passed: bool
    drift_mm: float | None
    release_shift_mm: float | None
    release_rotation_deg: float | None
    contact_margin_n: float | None
    reasons: list[str] = field(default_factory=list)


@dataclass
class SettleResult:
    rounds: list[SettleRound]
    best: int                        # index into rounds (0: keep the posture)
    data: dict                       # the posture mapping (file units) of the best round
    moved_mm: float = 0.0            # palm position change of the best round [mm]
    turned_deg: float = 0.0          # palm rotation change of the best round [deg]

    def to_dict(self) -> dict:
        return {"best_round": self.best, "moved_mm": self.moved_mm,
                "turned_deg": self.turned_deg,
                "rounds": [r.__dict__ for r in self.rounds]}


def _key(r: SettleRound):
    return (not r.passed, np.inf if r.release_shift_mm is None else r.release_shift_mm,
            np.inf if r.drift_mm is None else r.drift_mm)


def settle_posture(data: dict, *, kin=None, hc=None, protocol="dexgrasp", rounds: int = 2,
                   log=None) -> SettleResult:
    """Re-stage the posture mapping ``data`` (file units, a valid posture) where its grasp
    settles, for up to ``rounds`` rounds (module docstring); ``log(line)`` hears each round.
    ``kin``: the hand (default: the built-in one), ``hc`` its collision model. The result's
    ``data`` is the kept round's posture, its notes saying how it was re-staged (``data``
    itself, unchanged, when no round is kept)."""
    from dexgrasp.grasping.approach import clear_approach
    from dexgrasp.grasping.check import _hand_collision, _rot_deg, check_posture
    from dexgrasp.grasping.plan import dump_posture_text
    from dexgrasp.kinematics import HandKinematics
    from dexgrasp.library.feix import feix_grasp
    from dexgrasp.library.posture import hand_pose_matrix, load_posture
    kin = kin or HandKinematics.default()
    hc = hc or _hand_collision(kin.spec)
    out: list[SettleRound] = []
    datas = []
    cur = copy.deepcopy(data)
    with tempfile.TemporaryDirectory(prefix="dexgrasp-settle-") as tmp:
        # the loader checks the file name against the Feix type
        f = Path(tmp) / f"{feix_grasp(data['feix']['id']).file_stem}.yaml"
        for k in range(rounds + 1):
            f.write_text(dump_posture_text(cur))
            res = check_posture(load_posture(f), protocol, kin=kin)
            out.append(SettleRound(k, copy.deepcopy(cur["hand_pose"]), res.passed, res.drift_mm,
                                   res.release_shift_mm, res.release_rotation_deg,
                                   res.contact_margin_n, list(res.reasons)))
            datas.append(cur)
            if log:
                log(f"round {k}: {'PASS' if res.passed else 'FAIL'}, release shift "
                    f"{res.release_shift_mm} mm, drift {res.drift_mm} mm"
                    + (f" ({res.reasons[0][:120]})" if res.reasons else ""))
            if k == rounds or res.settled_hand_pose is None or not res.contact_links:
                break               # the last round, or the object was not held: nowhere to go
            cur = copy.deepcopy(cur)
            cur["hand_pose"] = dict(res.settled_hand_pose)
            # the digits open their pregrasp where the moved approach would run into the
            # object (the sweep of `dexgrasp plan approach`), grasp and squeeze kept
            cur, _ = clear_approach(cur, kin=kin, hc=hc)
    ok = [i for i in range(len(out)) if out[i].passed]
    best = min(ok, key=lambda i: (_key(out[i]), i)) if ok else 0
    if best == 0:
        return SettleResult(out, 0, data)
    T0, T1 = hand_pose_matrix(data["hand_pose"]), hand_pose_matrix(datas[best]["hand_pose"])
    moved = round(float(np.linalg.norm(T1[:3, 3] - T0[:3, 3])) * 1e3, 2)
    turned = round(_rot_deg(T0[:3, :3], T1[:3, :3]), 2)
    new = datas[best]
    new["notes"] = (str(data.get("notes", "")).rstrip() + (
        f" Re-staged by `dexgrasp plan settle` (protocol {protocol}, round {best}): the hand "
        f"pose moved {moved:.1f} mm and turned {turned:.1f} deg to where the grasp settled; "
        f"release shift {out[0].release_shift_mm} mm before, {out[best].release_shift_mm} mm "
        f"after.")).strip()
    return SettleResult(out, best, new, moved, turned)
