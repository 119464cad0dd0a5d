r"""Planar four-bar lateral (abduction) linkage driven by a micro servo (paper Eqs. 14-16).

Loop closure in the plane of the palm, servo pivot at the origin, base-joint pivot at
``(x_b, y_b)`` [m], all angles absolute and counter-clockwise [rad] (paper Eq. 14)::

    (x_b, y_b) = l_s e(theta_s) + l_c e(theta_c) + l_b e(theta_b)

Eliminating the coupler angle ``theta_c`` gives paper Eq. (15)-(16), which are consistent as
printed::

    l_b R cos(theta_b - varphi) = C - x_b l_s cos(theta_s) - y_b l_s sin(theta_s)
    C = (x_b^2 + y_b^2 + l_s^2 + l_b^2 - l_c^2) / 2
    R = |(x_b, y_b) - l_s e(theta_s)|,  varphi = atan2(y_b - l_s sin, x_b - l_s cos)

The inverse is the same construction with the roles of servo arm and base link swapped.
Coordinates: actuator ``a = theta_s - theta_s0`` (servo horn from its centre position);
abduction ``q = sign * (theta_b(a) - theta_b(0))`` with ``sign`` from the hand spec (it maps
the linkage plane onto the joint axis: +1 means positive servo rotation gives positive
abduction when the plane is seen from the palm side).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from dexgrasp.kinematics._common import pick_branch, uniform_branch, wrap

__all__ = ["PlanarFourBar", "SERVO_TRAVEL_DEG"]

#: servo horn travel over which the inverse branch is checked [deg] (KST X06: +-60 default)
SERVO_TRAVEL_DEG = 65.0


@dataclass(frozen=True)
class PlanarFourBar:
    """Servo-driven planar four-bar; lengths [m], angles [rad]."""

    l_s: float
    l_c: float
    l_b: float
    x_b: float
    y_b: float
    theta_s0: float
    branch: int = 1
    sign: float = 1.0
    name: str = "planar_fourbar"
    _ref: float = field(init=False, repr=False, compare=False)
    _inv_branch: int | None = field(init=False, repr=False, compare=False, default=None)

    def __post_init__(self):
        tb0 = self._theta_b(np.float64(self.theta_s0))
        if not np.isfinite(tb0):
            raise ValueError(f"{self.name}: the loop does not close at the servo centre")
        object.__setattr__(self, "_ref", float(tb0))
        object.__setattr__(self, "_inv_branch", None)
        object.__setattr__(self, "_inv_branch", uniform_branch(
            lambda q: self._inverse_candidates(q)[:2], self.forward,
            np.radians(np.linspace(-SERVO_TRAVEL_DEG, SERVO_TRAVEL_DEG, 1201))))

    def _theta_b(self, ts):
        return np.arctan2(*self._sc_b(ts))

    def _sc_b(self, ts):
        """``(sin, cos)`` of ``theta_b`` for servo angles ``ts`` (Eq. 15 solved without arccos:
        ``theta_b = varphi + beta``, ``cos(beta) = k``, ``sin(beta) = branch*sqrt(1-k^2)``)."""
        ls, lc, lb, xb, yb = self.l_s, self.l_c, self.l_b, self.x_b, self.y_b
        cs, ss = np.cos(ts), np.sin(ts)
        C = 0.5 * (xb * xb + yb * yb + ls * ls + lb * lb - lc * lc)
        wx, wy = xb - ls * cs, yb - ls * ss
        R = np.sqrt(wx * wx + wy * wy)
        k = (C - xb * ls * cs - yb * ls * ss) / (lb * R)
        with np.errstate(invalid="ignore"):
            sb = self.branch * np.sqrt(1.0 - k * k)
        return (wy * k + wx * sb) / R, (wx * k - wy * sb) / R

    def forward(self, a):
        """Servo angle ``a`` [rad] -> abduction [rad]."""
        tb = self._theta_b(self.theta_s0 + np.asarray(a, dtype=float))
        return self.sign * wrap(tb - self._ref)

    def forward_cs(self, a):
        """``(q, cos q, sin q)`` for servo angles ``a`` [rad]; the cosines come for free."""
        sb, cb = self._sc_b(self.theta_s0 + np.asarray(a, dtype=float))
        c0, s0 = np.cos(self._ref), np.sin(self._ref)
        cq = cb * c0 + sb * s0
        sq = self.sign * (sb * c0 - cb * s0)
        return np.arctan2(sq, cq), cq, sq

    def _inverse_candidates(self, q):
        tb = self._ref + self.sign * np.asarray(q, dtype=float)
        ls, lc, lb, xb, yb = self.l_s, self.l_c, self.l_b, self.x_b, self.y_b
        wx, wy = xb - lb * np.cos(tb), yb - lb * np.sin(tb)
        w = np.sqrt(wx * wx + wy * wy)
        with np.errstate(invalid="ignore"):
            acos = np.arccos((w * w + ls * ls - lc * lc) / (2.0 * ls * w))
        base = np.arctan2(wy, wx)
        return wrap(base + acos - self.theta_s0), wrap(base - acos - self.theta_s0), tb

    def inverse(self, q):
        """Abduction ``q`` [rad] -> servo angle [rad] (same assembly mode)."""
        c0, c1, tb = self._inverse_candidates(q)
        if self._inv_branch is not None:
            return (c0, c1)[self._inv_branch]
        return pick_branch((c0 + self.theta_s0, c1 + self.theta_s0),
                           lambda ts: np.abs(wrap(self._theta_b(ts) - tb)), self.theta_s0)

    def ratio(self, a):
        """``dq/da`` [rad/rad], analytic from the differentiated closure."""
        ts = self.theta_s0 + np.asarray(a, dtype=float)
        tb = self._theta_b(ts)
        ls, lb = self.l_s, self.l_b
        # r = P - S - L_b is the coupler vector (times -1); F = |r|^2 - l_c^2
        rx = self.x_b - ls * np.cos(ts) - lb * np.cos(tb)
        ry = self.y_b - ls * np.sin(ts) - lb * np.sin(tb)
        f_s = rx * (-ls * np.sin(ts)) * -1 + ry * (ls * np.cos(ts)) * -1
        f_b = rx * (-lb * np.sin(tb)) * -1 + ry * (lb * np.cos(tb)) * -1
        return self.sign * (-f_s / f_b)

    def residual(self, a):
        """Closure residual [m]: ``| |coupler| - l_c |``."""
        ts = self.theta_s0 + np.asarray(a, dtype=float)
        tb = self._theta_b(ts)
        rx = self.x_b - self.l_s * np.cos(ts) - self.l_b * np.cos(tb)
        ry = self.y_b - self.l_s * np.sin(ts) - self.l_b * np.sin(tb)
        return np.abs(np.hypot(rx, ry) - self.l_c)

