"""Validation protocols for a grasp posture: staged rollout, collision checks, disturbances.

The default protocol, ``dexgrasp`` (documented in grasp_library/README.md):

1. The object (its URDF from ``objects/``) is held fixed at the world origin; gravity is off, as
   in DexGraspBench, because the disturbances below stand in for it. The palm starts at the
   posture's ``hand_pose`` retreated by ``approach.offset_mm`` and, during the pregrasp stage,
   moves in on the virtual arm. The staged keyframes (pregrasp, grasp, squeeze) run through the
   motor layer at the rated supply; then the object is released and the grasp settles.
2. Collision check with python-fcl at the grasped state: no contact between non-adjacent hand
   links; hand-object penetration at most ``max_penetration_mm`` (1 mm), depth reported.
3. The posture's expected contact links touch the object with non-zero normal force (each
   virtual finger at least its ``min`` links), so a wrong grasp type cannot pass as a right one.
4. Disturbance: a force of the object's weight (m g) along +x, -x, +y, -y, +z, -z of the world,
   ``disturb_s`` each, every one from the same grasped state, the hand holding by its motor
   layer; pass if the object stays within ``max_drift_mm`` and ``max_rotation_deg`` of its
   grasped pose (in the palm frame) in every direction.
5. The approach: while the palm moves in (the pregrasp stage) the hand may press the object with
   at most ``max_approach_contact_n`` (1 N). The fixture would carry any force there, so a grasp
   that only holds because the approach shoved the object into place (or drove the palm into
   it with the virtual arm's 2000 N) would pass; a free object would have been knocked away.
   ``dexgrasp plan approach`` clears an approach that fails this.
6. Recorded beside the physics: contacts, forces, drift, motor currents, and the analytic grasp
   quality (Ferrari-Canny epsilon, L1 grasp-wrench-space volume) of the contacts.

Presets for the peers' protocols: ``dexgraspbench`` (as DexGraspBench's force-closure test,
``src/task/eval_func/fc_mocap.py``: the object is free from the start, no fixture, so the
closing hand can push it; then 5 cm / 15 deg from the object's pose before the grasp, 2 s per
direction),
``dexgraspnet2`` (lift 20 cm with gravity on; pass if the object rises more than 3 cm) and
``hard`` (the default with friction halved, a named world override), ``guarded`` (the default
with a guarded approach: the arm stops moving in once the hand presses the object with
``GUARD_N``, as a real arm on its wrist force sensor, so a palm pose that errs into the object,
as the palm noise of ``--set trials=3`` makes it, stops short instead of driving in; the result
records how far short, ``approach_stop_mm``) and ``lenient`` (the default without the approach
criterion: the protocol as it was before 2026-12-17, for comparison with earlier runs) and
``gentle`` (the default with a fixture that lets go over ``GENTLE_RELEASE_S``, its force limit
ramped down from the force it carries: the default's fixture vanishes within one step, so a
squeeze whose digits do not balance flings a light object; with a gradual release the object
moves to where the digits balance, if there is such a place, as when a person hands the
object over; release_shift_mm then measures from the start of the ramp).
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, replace

__all__ = ["Protocol", "PROTOCOLS", "RELEASES", "DRIFT_REFERENCES", "get_protocol"]


#: when the object's fixture lets go (see ``Protocol.release``) and what drift is measured from
RELEASES = ("settle", "start", "grasp", "squeeze")
DRIFT_REFERENCES = ("grasped", "initial")


@dataclass(frozen=True)
class Protocol:
    """Thresholds and timings of a validation protocol (SI units except where named)."""

    name: str
    description: str
    max_penetration_mm: float = 1.0
    max_drift_mm: float = 20.0
    max_rotation_deg: float = 15.0
    disturb_s: float = 1.5
    settle_s: float = 0.3
    force_scale: float = 1.0           # disturbance = force_scale x m g
    directions: tuple = ("+x", "-x", "+y", "-y", "+z", "-z")
    check_contacts: bool = True
    check_self_collision: bool = True
    lift_m: float = 0.0                # > 0: lift test instead of disturbances
    lift_s: float = 1.0
    min_rise_m: float = 0.03
    gravity: bool = False
    world_overrides: tuple = ()        # named WorldConfig overrides (reported)
    release: str = "settle"            # the object's fixture lets go: "settle" (after the
    #                                    last keyframe), "start" (never fixed: the object is
    #                                    free from the first step) or a stage name ("grasp",
    #                                    "squeeze": as that stage begins)
    drift_reference: str = "grasped"   # drift and rotation measured from: "grasped" (the
    #                                    settled grasp) or "initial" (the object's planned pose
    #                                    relative to the palm, before the hand closes)
    max_approach_contact_n: float | None = 1.0   # peak hand-object force while the palm moves
    #                                    in [N]; None: not a criterion (a free object is judged
    #                                    by the physics)
    approach_guard_n: float | None = None   # a guarded approach: the arm stops moving in as
    #                                    soon as the hand-object force exceeds this [N], as a
    #                                    real arm on its wrist force sensor does; None: the
    #                                    virtual arm follows the planned approach regardless
    release_ramp_s: float = 0.0        # > 0: the fixture lets go over this long [s] (its
    #                                    force limit ramped from the force it carries to 0,
    #                                    the digits holding the squeeze) instead of at once;
    #                                    only with release "settle"
    fail_fast: bool = False            # stop at the first failure (screening in dexgrasp
    #                                    plan); a grasp that only misses an expected
    #                                    contact, with the object still touched, runs
    #                                    the disturbances to the first it fails

    def __post_init__(self):
        if self.release not in RELEASES:
            raise ValueError(f"protocol {self.name}: release '{self.release}' not one of "
                             f"{', '.join(RELEASES)}")
        if self.release_ramp_s < 0 or (self.release_ramp_s > 0 and self.release != "settle"):
            raise ValueError(f"protocol {self.name}: release_ramp_s {self.release_ramp_s:g} "
                             "needs release 'settle' and a value >= 0")
        if self.drift_reference not in DRIFT_REFERENCES:
            raise ValueError(f"protocol {self.name}: drift_reference '{self.drift_reference}' "
                             f"not one of {', '.join(DRIFT_REFERENCES)}")

    def to_dict(self) -> dict:
        d = asdict(self)
        d["world_overrides"] = dict(self.world_overrides)
        return d


#: ``gentle`` preset: how long the fixture takes to let go [s], about as long as a hand that
#: gives an object to another takes to open
GENTLE_RELEASE_S = 0.5

#: ``exact`` preset: Bullet's URDF default collision margin [m], which PyBullet keeps on every
#: multibody link (``WorldConfig.link_margin_inset_m``)
EXACT_INSET_M = 1e-3

#: ``guarded`` preset: the wrist force at which the arm stops moving in [N], half the approach
#: criterion's 1 N so the few steps the arm needs to stop stay within it
GUARD_N = 0.5

_DEFAULT = Protocol("dexgrasp", "staged rollout; the approach presses the object with <= 1 N; "
                    "fcl self-collision and <= 1 mm penetration; expected contacts; m g along "
                    "+-x, +-y, +-z for 1.5 s each; pass within 2 cm and 15 deg")
PROTOCOLS = {
    "dexgrasp": _DEFAULT,
    "dexgraspbench": replace(_DEFAULT, name="dexgraspbench", max_drift_mm=50.0, disturb_s=2.0,
                             max_penetration_mm=10.0, check_contacts=False,
                             check_self_collision=False, release="start",
                             drift_reference="initial", max_approach_contact_n=None,
                             description="DexGraspBench: the object free (no fixture, gravity "
                                         "off) while the hand closes; m g along six "
                                         "directions for 2 s, pass within 5 cm and 15 deg of "
                                         "the object's pose before the grasp; reject > 1 cm "
                                         "penetration"),
    "dexgraspnet2": replace(_DEFAULT, name="dexgraspnet2", lift_m=0.20, gravity=True,
                            check_contacts=False, check_self_collision=False,
                            max_penetration_mm=1e9, max_approach_contact_n=None,
                            description="DexGraspNet 2.0: grasp, lift 20 cm with gravity; pass "
                                        "if the object rises more than 3 cm"),
    "hard": replace(_DEFAULT, name="hard", world_overrides=(("friction", 0.4),),
                    description="the dexgrasp protocol with friction halved (0.8 -> 0.4)"),
    "exact": replace(_DEFAULT, name="exact",
                     world_overrides=(("link_margin_inset_m", EXACT_INSET_M),),
                     description="the dexgrasp protocol with the hand's true contact "
                                 "geometry: the phalanges loaded 1 mm smaller, so that "
                                 "PyBullet's 1 mm link margin pads them back to the "
                                 "python-fcl bodies (by default every phalanx touches 1 mm "
                                 "early and neighbouring fingers 2 mm early)"),
    "guarded": replace(_DEFAULT, name="guarded", approach_guard_n=GUARD_N,
                       description="the dexgrasp protocol with a guarded approach: the arm "
                                   f"stops moving in once the hand presses the object with "
                                   f"{GUARD_N:g} N (a wrist force sensor), so a palm pose "
                                   "that errs into the object stops short of it instead"),
    "gentle": replace(_DEFAULT, name="gentle", release_ramp_s=GENTLE_RELEASE_S,
                      description="the dexgrasp protocol with a fixture that lets go over "
                                  f"{GENTLE_RELEASE_S:g} s (its force limit ramped from the "
                                  "force it carries to 0) instead of at once, as a hand that "
                                  "passes the object over: an unbalanced squeeze moves the "
                                  "object to where the digits balance, if they can"),
    "lenient": replace(_DEFAULT, name="lenient", max_approach_contact_n=None,
                       description="the dexgrasp protocol without the approach criterion (the "
                                   "fixture carries what the approach presses), as before "
                                   "2026-12-17"),
}


def get_protocol(name: str) -> Protocol:
    from dexgrasp.errors import InputError
    if name not in PROTOCOLS:
        raise InputError(f"unknown protocol '{name}'; valid: {', '.join(PROTOCOLS)}")
    return PROTOCOLS[name]
