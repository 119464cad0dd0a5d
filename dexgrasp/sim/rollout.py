"""Rollouts: actuator-space keyframes through the motor layer in a PyBullet world, recorded.

A :class:`Rollout` owns one world with the hand (fixed to a virtual arm: the palm base is
either fixed or carried by a constraint that follows a wrist-pose trajectory) and any objects
an experiment adds. ``run(keyframes)`` executes them and returns a :class:`Trace` sampled at
``record_hz``: time, actuator angles and targets, duty, motor current, drive mode, joint
angles, per-link contact normal force, object pose and any experiment channels. A physics
blow-up (NaN, an object flung away, a joint far past its limit) ends the rollout with
``status = "failed"`` and a reason; it never raises.
"""

from __future__ import annotations

import hashlib
import os
import tempfile
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import pybullet as p

from dexgrasp.actuation.motor_layer import MotorLayer
from dexgrasp.hand.names import JOINT_NAMES
from dexgrasp.sim.drive import HandDrive
from dexgrasp.sim.pybullet_hand import (
    link_poses,
    load_hand,
    palm_pose,
    set_base_pose,
    set_joint_angles,
)
from dexgrasp.sim.world import World, WorldConfig

__all__ = ["Keyframe", "Trace", "Rollout", "TrialFailure", "JOINT_LIMIT_SLACK"]

#: a joint this far past its range is a blow-up [rad]. PyBullet's joint limits are soft: a finger
#: pressed hard into an end stop goes a few degrees past it, which is contact, not a blow-up
JOINT_LIMIT_SLACK = np.radians(20.0)
#: [kg m^2] floor on each moving link's principal moments in the simulated URDF. The phalanges'
#: own moments are 1e-8..1e-6 kg m^2, which leaves PyBullet's velocity motors unable to hold
#: their force limits (a 0.5 N m torque was held by a 0.2 N m motor); 1e-5 makes them exact
#: and is still far below the drivetrain's reflected rotor inertia (J_m N^2 ~ 1e-2..1e-1).
SIM_INERTIA_FLOOR = 1e-5
FLUNG_DISTANCE_M = 0.5
FLUNG_SPEED_M_S = 10.0
_URDF_CACHE: dict[str, Path] = {}


class TrialFailure(Exception):
    """A rollout ended early; ``reason`` says why."""


@dataclass(frozen=True)
class Keyframe:
    """Move to ``actuators`` (16 [rad]) over ``move_s`` [s], then hold until ``duration_s``.

    ``powered``: motor power (bool or 16 bools) during this keyframe; ``wrist``: optional 4x4
    palm pose in the world frame reached linearly (position) over ``move_s``;
    ``torque_limits``: optional (16,) drive torque limits [N m] (``inf``: none) set as the
    keyframe starts and kept after it (:meth:`MotorLayer.set_torque_limits
    <dexgrasp.actuation.motor_layer.MotorLayer.set_torque_limits>`).
    """

    actuators: np.ndarray
    duration_s: float
    move_s: float = 0.0
    powered: object = True
    wrist: np.ndarray | None = None
    label: str = ""
    torque_limits: np.ndarray | None = None


@dataclass
class Trace:
    """Recorded channels: name -> array with time along axis 0.

    ``t`` [s]; ``a``, ``a_target`` actuator angles [rad]; ``motor_angle_rad`` the rotor angle
    (actuator angle x gear ratio; servos: the horn); ``duty`` [-1, 1]; ``current_a`` [A];
    ``mode`` (0 drive, 1 hold, 2 servo); ``q`` joint angles [rad]; ``link_force_n`` summed
    contact normal force per link [N] (order: :attr:`Rollout.link_order`); ``<object>_pos``
    [m] and ``<object>_quat`` (x, y, z, w) in the world frame; plus experiment channels."""

    channels: dict[str, np.ndarray] = field(default_factory=dict)
    status: str = "ok"
    reason: str | None = None

    def __getitem__(self, k):
        return self.channels[k]

    def save(self, path: Path) -> Path:
        np.savez_compressed(path, **self.channels)
        return path


_PAIRS: dict[int, tuple] = {}


def _collision_pairs(spec):
    """Non-adjacent link pairs that collide physically (same rule as the fcl checker)."""
    hit = _PAIRS.get(id(spec))
    if hit is None or hit[0] is not spec:
        from dexgrasp.collision.self_collision import HandCollision
        hit = _PAIRS[id(spec)] = (spec, HandCollision(spec).pairs)
    return hit[1]


def _urdf_cache_root() -> Path:
    """Where generated hand URDFs are kept: ``$DEXGRASP_CACHE/urdf`` (default
    ``<tempdir>/dexgrasp-cache/urdf``), one folder per content key, shared by every process."""
    base = os.environ.get("DEXGRASP_CACHE") or Path(tempfile.gettempdir()) / "dexgrasp-cache"
    return Path(base) / "urdf"


def _cached_urdf(spec, contact_margin_m: float = 0.0) -> Path:
    """The hand's URDF for PyBullet, written once per content: the key hashes the spec, the
    inertia floor and the source of the URDF and mesh writers, so an edit to any of them gets
    a new folder; a folder is completed under a temporary name and renamed into place, so
    concurrent workers never read a half-written one (and no folder is left per process)."""
    from dexgrasp.hand import geometry, urdf
    src = b"".join(Path(m.__file__).read_bytes() for m in (geometry, urdf))
    key = hashlib.sha1(repr((spec.path, spec.raw.data, SIM_INERTIA_FLOOR, contact_margin_m)
                            ).encode() + src).hexdigest()[:16]
    hit = _URDF_CACHE.get(key)
    if hit is not None and hit.exists():
        return hit
    root = _urdf_cache_root()
    final = root / key
    name = "dexlink"
    if not (final / f"{name}.urdf").exists():
        import shutil
        root.mkdir(parents=True, exist_ok=True)
        tmp = Path(tempfile.mkdtemp(prefix=f".{key}-", dir=root))
        urdf.write_urdf(spec, tmp, name=name, inertia_floor=SIM_INERTIA_FLOOR,
                        contact_margin_m=contact_margin_m)
        try:
            os.rename(tmp, final)
        except OSError:               # another process finished first: use its folder
            shutil.rmtree(tmp, ignore_errors=True)
    _URDF_CACHE[key] = final / f"{name}.urdf"
    return _URDF_CACHE[key]


class Rollout:
    """One simulated hand in one world. See the module docstring."""

    def __init__(self, kin, *, world_config: WorldConfig | None = None,
                 supply_voltage: float | None = None, base_pose=None, fixed_base: bool = True,
                 record_hz: float = 200.0, motors: MotorLayer | None = None,
                 gui: bool | None = None,
                 drive_rate_hz: float | None = None):
        self.kin = kin
        if gui is None:  # `dexgrasp run experiment --gui` sets this for its (single) worker
            gui = os.environ.get("DEXGRASP_GUI") == "1"
        self.world = World(world_config, gui=gui)
        self.cid = self.world.cid
        base = np.eye(4) if base_pose is None else np.asarray(base_pose, dtype=float)
        self.hand = load_hand(self.cid, _cached_urdf(kin.spec,
                                                     self.world.config.link_margin_inset_m),
                              base_pose=base,
                              fixed_base=fixed_base,
                              self_collision_pairs=_collision_pairs(kin.spec)
                              if self.world.config.self_collision else None)
        self.world.set_contact_properties(self.hand.body_id,
                                          [-1] + list(range(p.getNumJoints(
                                              self.hand.body_id, physicsClientId=self.cid))))
        self.motors = motors or MotorLayer(kin.spec, supply_voltage=supply_voltage)
        rate = drive_rate_hz or self.motors.rate_hz
        self.drive = HandDrive(self.hand, kin, self.motors,
                               update_every=int(round(1.0 / (rate * self.world.dt))))
        self.record_every = max(1, int(round(1.0 / (record_hz * self.world.dt))))
        self.objects: dict[str, int] = {}
        self.arm = None
        if not fixed_base:
            pos, quat = p.getBasePositionAndOrientation(self.hand.body_id,
                                                        physicsClientId=self.cid)
            self.arm = p.createConstraint(self.hand.body_id, -1, -1, -1, p.JOINT_FIXED,
                                          [0, 0, 0], [0, 0, 0], pos, childFrameOrientation=quat,
                                          physicsClientId=self.cid)
            p.changeConstraint(self.arm, maxForce=2000.0, physicsClientId=self.cid)
        self._wrist_T = base  # the commanded wrist (palm) pose; wrist ramps start here
        self._link_ids = sorted(i for i in self.hand.link_index.values())
        self.channel_hooks: dict[str, Callable[[Rollout], np.ndarray | float]] = {}
        self.step_hooks: list[Callable[[Rollout, float], None]] = []
        #: a guarded move: while a keyframe ramps the wrist, this is asked every step and,
        #: once it returns True, the wrist holds the palm's position of the step before (a
        #: real arm stopping on its wrist force sensor; holding the palm pressed in would
        #: leave the contact and the arm's constraint fighting; the orientation stays the
        #: commanded one) for the rest of the rollout; the time it stopped is
        #: ``wrist_stopped_t`` [s] (None: it never did)
        self.wrist_guard: Callable[[Rollout], bool] | None = None
        self.wrist_stopped_t: float | None = None

    # ---- scene -------------------------------------------------------------------------------
    def set_pose(self, a) -> None:
        """Teleport the hand to actuator angles ``a`` [rad] and make them the motor targets."""
        a = np.asarray(a, dtype=float)
        set_joint_angles(self.hand, self.kin.actuators_to_joints(a))
        self.motors.reset(a)

    def add_object(self, name: str, body_id: int) -> int:
        self.objects[name] = body_id
        return body_id

    def contact_forces(self) -> np.ndarray:
        """Sum of contact normal forces [N] on each hand link from other bodies."""
        out = np.zeros(len(self._link_ids))
        for c in p.getContactPoints(bodyA=self.hand.body_id, physicsClientId=self.cid):
            if c[2] != self.hand.body_id:
                out[self._link_ids.index(c[3])] += c[9]
        return out

    @property
    def link_order(self) -> list[str]:
        return [self.hand.link_name[i] for i in self._link_ids]

    def _wrist(self, T) -> None:
        from dexgrasp.sim.pybullet_hand import matrix_to_pose
        if self.arm is None:
            set_base_pose(self.hand, T)
            return
        pos, quat = matrix_to_pose(T @ self.hand.T_palm_inertial)
        p.changeConstraint(self.arm, pos, quat, maxForce=2000.0, physicsClientId=self.cid)

    # ---- run -----------------------------------------------------------------------------
    def run(self, keyframes: list[Keyframe]) -> Trace:
        """Execute ``keyframes`` in order; never raises on a physics blow-up."""
        rec: dict[str, list] = {k: [] for k in ("t", "a", "a_target", "motor_angle_rad", "duty",
                                                "current_a", "mode", "q", "link_force_n")}
        for name in self.objects:
            rec[f"{name}_pos"], rec[f"{name}_quat"] = [], []
        for name in self.channel_hooks:
            rec[name] = []
        trace = Trace()
        start = {n: np.array(p.getBasePositionAndOrientation(b, physicsClientId=self.cid)[0])
                 for n, b in self.objects.items()}
        lo = self.kin.joint_limits.lo - JOINT_LIMIT_SLACK
        hi = self.kin.joint_limits.hi + JOINT_LIMIT_SLACK
        step = 0
        T_prev = self._wrist_T
        try:
            for kf in keyframes:
                a_from = self.motors.target.copy()
                a_to = np.clip(np.asarray(kf.actuators, float), self.motors.lo, self.motors.hi)
                self.motors.set_powered(kf.powered)
                if kf.torque_limits is not None:
                    self.motors.set_torque_limits(kf.torque_limits)
                n = int(round(kf.duration_s / self.world.dt))
                n_move = max(1, int(round(kf.move_s / self.world.dt)))
                # no wrist move, or a guarded move that stopped: the wrist stays
                ramp = kf.wrist is not None and self.wrist_stopped_t is None
                T_to = np.asarray(kf.wrist, float) if ramp else T_prev
                guard = self.wrist_guard if ramp else None
                palm_prev = palm_pose(self.hand)[:3, 3] if guard else None
                for i in range(n):
                    w = min(1.0, (i + 1) / n_move)
                    if i < n_move:  # the target ramp; then it stays
                        self.motors.set_targets(a_from + w * (a_to - a_from))
                    if guard and guard(self):          # it stops: see ``wrist_guard``
                        self.wrist_stopped_t = self.world.t
                        T_to = T_to.copy()
                        T_to[:3, 3] = palm_prev
                        self._wrist(T_to)
                        ramp = guard = False
                    elif ramp:
                        if guard:
                            palm_prev = palm_pose(self.hand)[:3, 3]
                        T = T_to.copy()
                        T[:3, 3] = T_prev[:3, 3] + w * (T_to[:3, 3] - T_prev[:3, 3])
                        self._wrist(T)
                    for hook in self.step_hooks:
                        hook(self, self.world.t)
                    (q, qd, a, ad, drive), fresh = self.drive.apply(self.world.t)
                    self.world.step()
                    step += 1
                    if fresh and not np.all(np.isfinite(q)):
                        raise TrialFailure("physics blow-up: non-finite joint state")
                    if fresh and (np.any(q < lo) or np.any(q > hi)):
                        j = int(np.argmax((q < lo) | (q > hi)))
                        raise TrialFailure(f"joint {JOINT_NAMES[j]} at {np.degrees(q[j]):.1f} "
                                           "deg, far past its limit")
                    if step % self.record_every == 0:
                        self._record(rec, a, drive, start)
                T_prev = self._wrist_T = T_to
        except TrialFailure as exc:
            trace.status, trace.reason = "failed", str(exc)
        trace.channels = {k: np.asarray(v) for k, v in rec.items()}
        return trace

    def _record(self, rec, a, drive, start) -> None:
        q = self.drive.joint_state()[0]
        rec["t"].append(self.world.t)
        rec["a"].append(a)
        rec["a_target"].append(self.motors.target.copy())
        rec["motor_angle_rad"].append(a * self.motors.ratio)  # rotor angle (servos: horn)
        rec["duty"].append(drive.duty)
        rec["current_a"].append(drive.current_a)
        rec["mode"].append(drive.mode)
        rec["q"].append(q)
        rec["link_force_n"].append(self.contact_forces())
        for name, b in self.objects.items():
            pos, quat = p.getBasePositionAndOrientation(b, physicsClientId=self.cid)
            vel, _ = p.getBaseVelocity(b, physicsClientId=self.cid)
            if not np.all(np.isfinite(pos)):
                raise TrialFailure(f"physics blow-up: object {name} pose is not finite")
            if (np.linalg.norm(np.array(pos) - start[name]) > FLUNG_DISTANCE_M
                    or np.linalg.norm(vel) > FLUNG_SPEED_M_S):
                raise TrialFailure(f"object {name} flung away")
            rec[f"{name}_pos"].append(pos)
            rec[f"{name}_quat"].append(quat)
        for name, fn in self.channel_hooks.items():
            rec[name].append(fn(self))

    def save(self) -> tuple:
        """Snapshot of the simulator and motor-layer state (see :meth:`restore`)."""
        return (p.saveState(physicsClientId=self.cid), self.drive.snapshot(), self.world.t,
                self._wrist_T)

    def restore(self, snap: tuple) -> None:
        state, drive, t, self._wrist_T = snap
        p.restoreState(stateId=state, physicsClientId=self.cid)
        self.drive.restore(drive)
        self.world.t = t

    @property
    def wrist_T(self) -> np.ndarray:
        """The commanded wrist (palm) pose (4x4, world): where the last wrist move ended, or
        where a guarded one stopped."""
        return self._wrist_T

    def set_wrist(self, T) -> None:
        """Place the wrist (palm) at ``T`` (4x4, world) now; later wrist ramps start here."""
        self._wrist_T = np.asarray(T, dtype=float)
        self._wrist(self._wrist_T)

    def link_poses(self) -> dict[str, np.ndarray]:
        return link_poses(self.hand)

    def close(self) -> None:
        self.world.close()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()


