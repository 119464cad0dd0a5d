r"""Crossed four-bar: one worm-driven crank drives the coupled PIP and DIP joints (paper Eqs. 1-7).

Convention (the paper's, made explicit)
---------------------------------------
All angles are absolute angles of link vectors in the plane of the finger, measured in the
proximal-phalanx frame, counter-clockwise positive [rad]. The loop closure is paper Eq. (1)::

    l_j e(theta_p) = l_p e_y + l_m e(theta_m) + l_d e(theta_d),   e(t) = (cos t, sin t)

with ``l_m`` the motor-driven crank, ``l_p`` the fixed pivot distance (the ground link, along
+y), ``l_d`` the link whose angle ``theta_d`` follows the DIP joint and ``l_j`` the link whose
angle ``theta_p`` follows the PIP joint. Squaring and adding eliminates ``theta_p`` (Eq. 2-5)::

    l_d R cos(theta_d - varphi) = -l_m l_p sin(theta_m) - C
    C = (l_m^2 + l_p^2 + l_d^2 - l_j^2) / 2
    R = sqrt(l_p^2 + l_m^2 + 2 l_m l_p sin(theta_m)),  varphi = atan2(l_p + l_m sin, l_m cos)

so ``theta_d = varphi + branch * arccos(...)`` (Eq. 6, the sign is the assembly mode) and
``theta_p`` follows from Eq. (7). The printed equations are self-consistent here; what the paper
leaves open is the map to joint angles, which we fix as: the actuator coordinate is the crank
rotation from the open pose, ``theta_m = theta_m0 + a``; the joint angles are the rotations of
the two output links from the open pose, signed so that flexion is positive::

    q_pip = s_p (theta_p(a) - theta_p(0)),   q_dip = s_d (theta_d(a) - theta_d(0))

``s_p`` and ``s_d`` are derived (the sign of the output motion over the stroke), not chosen.
The assembly mode is the one the paper's ranges admit (``branch`` in the hand spec); it is
checked by the closure residual, which is zero to machine precision on the whole stroke.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from dexgrasp.errors import UnreachableError
from dexgrasp.kinematics._common import pick_branch, uniform_branch, wrap

__all__ = ["CrossedFourBar"]


def _e(t):
    return np.cos(t), np.sin(t)


@dataclass(frozen=True)
class CrossedFourBar:
    """Crossed four-bar with link lengths in [m] and crank angles in [rad]."""

    l_m: float
    l_p: float
    l_d: float
    l_j: float
    theta_m0: float
    stroke: float
    branch: int = 1
    name: str = "crossed_fourbar"
    _ref: tuple = field(init=False, repr=False, compare=False)
    _inv_branch: int | None = field(init=False, repr=False, compare=False, default=None)

    def __post_init__(self):
        if min(self.l_m, self.l_p, self.l_d, self.l_j) <= 0:
            raise ValueError(f"{self.name}: link lengths must be positive")
        if self.branch not in (-1, 1):
            raise ValueError(f"{self.name}: branch must be +1 or -1")
        tp0, td0 = self._outputs_abs(np.float64(self.theta_m0))
        tp1, td1 = self._outputs_abs(np.float64(self.theta_m0 + self.stroke))
        if not (np.isfinite(tp0) and np.isfinite(tp1)):
            raise UnreachableError(f"{self.name}: the loop does not close at the stroke ends")
        s_p = 1.0 if tp1 >= tp0 else -1.0
        s_d = 1.0 if td1 >= td0 else -1.0
        object.__setattr__(self, "_ref", (float(tp0), float(td0), s_p, s_d))
        object.__setattr__(self, "_inv_branch", None)
        grid = np.linspace(-0.05, 1.05, 1101) * self.stroke
        object.__setattr__(self, "_inv_branch", uniform_branch(
            lambda q: self._inverse_candidates(q)[:2], lambda a: self.forward(a)[0], grid))

    # ---- absolute-angle solution (paper Eqs. 2-7) ---------------------------------------
    def _outputs_abs(self, theta_m):
        """``(theta_p, theta_d)`` [rad] for crank angles ``theta_m``; NaN where it cannot close.

        Eq. (6) written without the ``arccos``: with ``cos(beta) = k`` the right side of Eq. (5)
        over ``l_d R`` and ``sin(beta) = branch * sqrt(1 - k^2)``, ``theta_d = varphi + beta`` is
        composed from sines and cosines and then one ``atan2`` (same value, fewer
        transcendental calls; this is the hot path of the whole-hand map).
        """
        lm, lp, ld = self.l_m, self.l_p, self.l_d
        c, s = np.cos(theta_m), np.sin(theta_m)
        u = lp + lm * s          # R sin(varphi)
        v = lm * c               # R cos(varphi)
        R = np.sqrt(u * u + v * v)
        k = (-lm * lp * s - self._C) / (ld * R)
        with np.errstate(invalid="ignore"):
            sb = self.branch * np.sqrt(1.0 - k * k)
        cd = (v * k - u * sb) / R
        sd = (u * k + v * sb) / R
        theta_d = np.arctan2(sd, cd)
        theta_p = np.arctan2(u + ld * sd, v + ld * cd)
        return theta_p, theta_d

    @property
    def _C(self) -> float:
        return 0.5 * (self.l_m ** 2 + self.l_p ** 2 + self.l_d ** 2 - self.l_j ** 2)

    # ---- public API in actuator / joint coordinates ---------------------------------------
    def forward(self, a):
        """Actuator angle ``a`` [rad] (any shape) -> ``(q_pip, q_dip)`` [rad], same shape."""
        a = np.asarray(a, dtype=float)
        tp, td = self._outputs_abs(self.theta_m0 + a)
        tp0, td0, s_p, s_d = self._ref
        q_pip = s_p * wrap(tp - tp0)
        q_dip = s_d * wrap(td - td0)
        return q_pip, q_dip

    def _inverse_candidates(self, q_pip):
        tp0, _, s_p, _ = self._ref
        tp = tp0 + s_p * np.asarray(q_pip, dtype=float)
        lm, lp, ld, lj = self.l_m, self.l_p, self.l_d, self.l_j
        vx, vy = lj * np.cos(tp), lj * np.sin(tp) - lp
        v = np.sqrt(vx * vx + vy * vy)
        with np.errstate(invalid="ignore"):
            acos = np.arccos((v * v + lm * lm - ld * ld) / (2.0 * lm * v))
        base = np.arctan2(vy, vx)
        return wrap(base + acos - self.theta_m0), wrap(base - acos - self.theta_m0), tp

    def inverse(self, q_pip):
        """PIP angle [rad] -> actuator angle [rad], the exact inverse on the coupling manifold."""
        c0, c1, tp = self._inverse_candidates(q_pip)
        if self._inv_branch is not None:
            return (c0, c1)[self._inv_branch]
        return pick_branch((c0 + self.theta_m0, c1 + self.theta_m0),
                           lambda th: np.abs(wrap(self._outputs_abs(th)[0] - tp)), self.theta_m0)

    def dip_from_pip(self, q_pip):
        """DIP angle on the coupling manifold for a PIP angle [rad]."""
        return self.forward(self.inverse(q_pip))[1]

    def ratios(self, a):
        """Transmission ratios ``(dq_pip/da, dq_dip/da)`` [rad/rad], analytic."""
        a = np.asarray(a, dtype=float)
        tm = self.theta_m0 + a
        tp, td = self._outputs_abs(tm)
        lm, lp, ld, lj = self.l_m, self.l_p, self.l_d, self.l_j
        f_m = -lm * ld * np.sin(tm - td) + lp * lm * np.cos(tm)
        f_d = lm * ld * np.sin(tm - td) + lp * ld * np.cos(td)
        dtd = -f_m / f_d
        dtp = (lm * np.cos(tm - tp) + ld * np.cos(td - tp) * dtd) / lj
        _, _, s_p, s_d = self._ref
        return s_p * dtp, s_d * dtd

    def residual(self, a):
        """Loop-closure residual [m] of Eq. (1) at actuator angle ``a`` (norm of both rows)."""
        tm = self.theta_m0 + np.asarray(a, dtype=float)
        tp, td = self._outputs_abs(tm)
        rx = self.l_j * np.cos(tp) - self.l_m * np.cos(tm) - self.l_d * np.cos(td)
        ry = self.l_j * np.sin(tp) - self.l_p - self.l_m * np.sin(tm) - self.l_d * np.sin(td)
        return np.hypot(rx, ry)

