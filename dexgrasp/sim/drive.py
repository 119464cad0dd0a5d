"""Drive the 20 PyBullet joints from the 16-channel motor layer through the linkages.

Each actuator drives one *primary* joint with a PyBullet velocity motor (see
:mod:`dexgrasp.actuation.motor_layer` for the drive law): abduction servos their MCP (CMC)
abduction joint, the spherical four-bar motor the MCP flexion joint, the crossed four-bar
motor the PIP joint, the thumb's worm motors their joint. In joint space the drive is
``qdot_target = r v_target`` with force limit ``f_max / |r|``, where ``r = dq/da`` is the
analytic transmission ratio at the current pose: by virtual work that is exactly the joint
torque the actuator torque produces, so force varies along the stroke as the linkage dictates.

The DIP joint is slaved to the PIP by a PyBullet gear constraint re-linearised every step
about the current PIP angle (``dip = f(pip)`` of the crossed four-bar, with position-error
correction), so a load on the distal phalanx is carried back through the linkage to the PIP
motor (``tau_a = r_pip tau_pip + r_dip tau_dip``), as in the real finger.

The drive law and the DIP linearisation are updated every ``update_every`` physics steps (by
default at the firmware rate); PyBullet holds the joint-motor commands in between, as the
H-bridges hold their duty between firmware ticks.
"""

from __future__ import annotations

import numpy as np
import pybullet as p

from dexgrasp.actuation.motor_layer import HOLD
from dexgrasp.hand.names import ACTUATOR_NAMES, JOINT_NAMES, LONG_FINGERS

__all__ = ["HandDrive", "PRIMARY_JOINT"]

PRIMARY_JOINT = {
    **{f"{f}_abd": f"{f}_mcp_abd" for f in LONG_FINGERS},
    **{f"{f}_mcp": f"{f}_mcp_flex" for f in LONG_FINGERS},
    **{f"{f}_pip": f"{f}_pip" for f in LONG_FINGERS},
    "thumb_abd": "thumb_cmc_abd", "thumb_cmc": "thumb_cmc_flex", "thumb_mcp": "thumb_mcp",
    "thumb_ip": "thumb_ip",
}
_JI = {n: i for i, n in enumerate(JOINT_NAMES)}
_AI = {n: i for i, n in enumerate(ACTUATOR_NAMES)}
_PRIM = np.array([_JI[PRIMARY_JOINT[a]] for a in ACTUATOR_NAMES])
_ABD_A = np.array([_AI[f"{f}_abd"] for f in LONG_FINGERS])
_MCP_A = np.array([_AI[f"{f}_mcp"] for f in LONG_FINGERS])
_PIP_A = np.array([_AI[f"{f}_pip"] for f in LONG_FINGERS])
_ABD_J = np.array([_JI[f"{f}_mcp_abd"] for f in LONG_FINGERS])
_PIP_J = np.array([_JI[f"{f}_pip"] for f in LONG_FINGERS])
_DIP_J = np.array([_JI[f"{f}_dip"] for f in LONG_FINGERS])
GEAR_ERP = 0.3
#: [1/s] position feedback of a holding channel: PyBullet's velocity motors hold a velocity,
#: not a position, and creep under a steady load; a held (self-locked) joint must not creep
HOLD_GAIN = 50.0
#: [N m] strength of a joint's mechanical end stop, which this layer enforces on the primary
#: joints: PyBullet's own joint limits are soft (a finger pushed by a neighbour went 20 deg
#: past one), while the hand's end stops are structural
END_STOP_TORQUE = 20.0
GEAR_MAX_FORCE = 50.0  # [N m] the linkage is structural; far above any motor torque


class HandDrive:
    """Couples a :class:`~dexgrasp.actuation.motor_layer.MotorLayer` to a loaded hand."""

    def __init__(self, hand, kin, motors, *, update_every: int = 1):
        self.hand, self.kin, self.motors = hand, kin, motors
        self.update_every = max(1, int(update_every))
        self._count = 0
        self.cid, self.body = hand.client_id, hand.body_id
        self.pb_joints = np.array(hand.joint_indices)
        self.pb_primary = [int(self.pb_joints[j]) for j in _PRIM]
        for j in self.pb_joints:  # no default motors: we drive every joint ourselves
            p.setJointMotorControl2(self.body, int(j), p.VELOCITY_CONTROL, force=0.0,
                                    physicsClientId=self.cid)
        self.gears = []
        for k in range(4):
            c = p.createConstraint(self.body, int(self.pb_joints[_PIP_J[k]]), self.body,
                                   int(self.pb_joints[_DIP_J[k]]), p.JOINT_GEAR, [0, 1, 0],
                                   [0, 0, 0], [0, 0, 0], physicsClientId=self.cid)
            self.gears.append(c)
        self.applied_a = np.zeros(16)
        self.last = None
        self._held_q = np.full(16, np.nan)  # primary-joint angle latched when a hold begins
        self._lo = kin.joint_limits.lo[_PRIM]
        self._hi = kin.joint_limits.hi[_PRIM]

    def snapshot(self) -> dict:
        return {"count": self._count, "held_q": self._held_q.copy(), "last": self.last,
                "motors": self.motors.snapshot()}

    def restore(self, snap: dict) -> None:
        self._count, self._held_q, self.last = snap["count"], snap["held_q"].copy(), snap["last"]
        self.motors.restore(snap["motors"])

    # ---- state in actuator space ---------------------------------------------------------
    def joint_state(self):
        st = p.getJointStates(self.body, self.pb_joints.tolist(), physicsClientId=self.cid)
        q = np.array([s[0] for s in st])
        qd = np.array([s[1] for s in st])
        tau = np.array([s[3] for s in st])
        return q, qd, tau

    def ratios(self, a, abd):
        """Primary-joint ratios ``r = dq_primary/da`` (16,) and MCP ``dtheta/dphi`` (4,), at
        actuator angles ``a`` with the fingers' abduction joint angles ``abd`` (4,)."""
        kin = self.kin
        r = np.ones(16)
        r[_ABD_A] = kin.abd_linkage.ratio(a[_ABD_A]) * kin._abd_sign
        r_m, r_phi = kin.mcp_linkage.ratios(a[_MCP_A], abd)
        r[_MCP_A] = r_m
        r_pip, r_dip = kin.pip_linkage.ratios(a[_PIP_A])
        r[_PIP_A] = r_pip
        ta = _AI["thumb_abd"]
        r[ta] = kin.thumb_abd_linkage.ratio(a[ta])
        return r, r_phi, r_pip, r_dip

    # ---- one physics step ------------------------------------------------------------------
    def apply(self, t: float):
        """Read the joints, run the motor layer, command the joints; returns the state of the
        last update ``(q, qd, a, a_dot, drive)`` and whether this call updated."""
        self._count += 1
        if self.last is not None and (self._count - 1) % self.update_every:
            return self.last, False
        q, qd, tau_q = self.joint_state()
        a = self.kin.joints_to_actuators(q, project=True, check=False)
        r, r_phi, r_pip, r_dip = self.ratios(a, q[_ABD_J])
        qd_p = qd[_PRIM]
        phid = qd[_ABD_J]
        ad = qd_p / r
        ad[_MCP_A] = (qd_p[_MCP_A] - r_phi * phid) / r[_MCP_A]
        self.applied_a = tau_q[_PRIM] * r
        drive = self.motors.step(t, a, ad, self.applied_a)
        v_j = r * drive.v_target
        v_j[_MCP_A] += r_phi * phid
        f_j = drive.f_max / np.abs(r)
        holding = drive.mode == HOLD
        q_p = q[_PRIM]
        self._held_q = np.where(holding, np.where(np.isnan(self._held_q), q_p, self._held_q),
                                np.nan)
        v_j = np.where(holding, HOLD_GAIN * (np.nan_to_num(self._held_q) - q_p), v_j)
        below, above = q_p < self._lo, q_p > self._hi
        stop = below | above
        if np.any(stop):
            v_j = np.where(below, np.maximum(v_j, HOLD_GAIN * (self._lo - q_p)), v_j)
            v_j = np.where(above, np.minimum(v_j, HOLD_GAIN * (self._hi - q_p)), v_j)
            f_j = np.where(stop, np.maximum(f_j, END_STOP_TORQUE), f_j)
        p.setJointMotorControlArray(self.body, self.pb_primary, p.VELOCITY_CONTROL,
                                    targetVelocities=v_j.tolist(), forces=f_j.tolist(),
                                    physicsClientId=self.cid)
        # DIP = f(PIP), linearised: dip - s pip = f(p0) - s p0, s = r_dip / r_pip
        pip = q[_PIP_J]
        dip_c = self.kin.pip_linkage.forward(a[_PIP_A])[1]
        s = r_dip / r_pip
        for k, c in enumerate(self.gears):
            # PyBullet gear: pos_parent + g pos_child = target  ->  g = -1/s
            g = -1.0 / s[k]
            target = g * (dip_c[k] - s[k] * pip[k])
            p.changeConstraint(c, gearRatio=float(g), relativePositionTarget=float(target),
                               erp=GEAR_ERP, maxForce=GEAR_MAX_FORCE, physicsClientId=self.cid)
        self.last = (q, qd, a, ad, drive)
        return self.last, True
