r"""Spatial spherical four-bar of the finger MCP joint (paper Eqs. 8-13, sign problems resolved).

Geometry (all vectors are unit directions from the spherical centre ``O``)
-------------------------------------------------------------------------
Frame: the finger base frame, palm-fixed, origin at ``O``; ``+z`` distal along the finger in the
open pose, ``+x`` palmar (the direction flexion moves the finger), ``+y = z x x`` radial.

* The motor turns a crank about the palm-fixed axis ``u_m``; its pin ``A`` lies on a cone of
  half-angle ``a`` about ``u_m``::

      A(psi) = cos(a) u_m + sin(a) (cos(psi) e1 + sin(psi) e2),  e1 = unit(u_m x y), e2 = u_m x e1

* The proximal phalanx carries the pin ``B``; the MCP is abduction ``phi`` about ``-x``
  (positive = radial) followed by flexion ``theta`` about the carried ``+y``::

      B(theta, phi) = R_x(-phi) R_y(theta) b0

* The coupler keeps the arc ``AB`` fixed, the paper's "fixed spatial angle" (Eq. 10)::

      g = A(psi) . B(theta, phi) - cos(c) = 0

Why not the printed equations: with ``OA = -l_a(cos a sin psi, cos a cos psi, sin a)`` and
``alpha > 0``, Eq. (11) at ``phi = 0`` reads ``cos psi cos theta - tan alpha sin theta = 1``,
whose left side is below 1 for every ``theta > 0``: the printed model cannot flex. Its abduction
also turns about the motor axis, which couples the two motions to first order. We keep the
paper's structure (crank on a cone, constant coupler angle, closed-form ``atan2 +- arccos``
solution in both directions) and place the axes so that flexion is positive and abduction
barely moves it: the crank cone is narrow and centred near the abduction axis, so ``B``'s
rotation about ``x`` hardly changes the arc ``AB``. Setting ``u_m = z``-like paper vectors
with the sign of ``OA_z`` flipped reproduces the corrected Eq. (12) (see the tests).

Solving ``g`` in ``theta`` (forward) or ``psi`` (inverse) is ``P cos t + Q sin t = S`` in each
case, so ``t = atan2(Q, P) + branch * arccos(S / hypot(P, Q))``. The coupler arc ``c`` is derived
so that the open pose (``psi = psi0``, ``phi = 0``) has ``theta = 0``, and each branch is the one
through that pose.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from dexgrasp.kinematics._common import wrap

__all__ = ["SphericalFourBar"]

_Y = np.array([0.0, 1.0, 0.0])


def _unit(v):
    v = np.asarray(v, dtype=float)
    return v / np.linalg.norm(v)


def _rx(phi, v):
    """``R_x(phi) @ v`` for broadcastable ``phi`` (...,) and ``v`` (..., 3)."""
    c, s = np.cos(phi), np.sin(phi)
    return np.stack([v[..., 0] * np.ones_like(c), c * v[..., 1] - s * v[..., 2],
                     s * v[..., 1] + c * v[..., 2]], axis=-1)


@dataclass(frozen=True)
class SphericalFourBar:
    """Spherical MCP flexion linkage; angles in [rad], directions dimensionless."""

    motor_axis: tuple[float, float, float]
    crank_cone: float
    crank_rest: float
    b0: tuple[float, float, float]
    stroke: float
    name: str = "spherical_fourbar"
    _c: dict = field(init=False, repr=False, compare=False)

    def __post_init__(self):
        um = _unit(self.motor_axis)
        e1 = _unit(np.cross(um, _Y))
        e2 = np.cross(um, e1)
        b0 = _unit(self.b0)
        b_par = (b0 @ _Y) * _Y
        b_perp = b0 - b_par
        b_x = np.cross(_Y, b0)
        A0 = self._crank(np.float64(self.crank_rest), um, e1, e2)
        cos_c = float(A0 @ b0)
        ca, sa = np.cos(self.crank_cone), np.sin(self.crank_cone)
        c = dict(um=um, e1=e1, e2=e2, b0=b0, b_par=b_par, b_perp=b_perp, b_x=b_x, cos_c=cos_c,
                 ca=ca, sa=sa, k0=ca * um, k1=sa * e1, k2=sa * e2)
        object.__setattr__(self, "_c", c)
        # branch of the forward solution through the open pose (theta = 0)
        for br in (1, -1):
            c["fbranch"] = br
            if abs(float(self.flexion(0.0, 0.0))) < 1e-9:
                break
        else:  # pragma: no cover - geometry error
            raise ValueError(f"{self.name}: open pose is not an assembly of the linkage")
        for br in (1, -1):
            c["ibranch"] = br
            if abs(float(self.actuator(0.0, 0.0))) < 1e-9:
                break

    @property
    def coupler_arc(self) -> float:
        """Derived coupler arc ``c`` [rad]."""
        return float(np.arccos(self._c["cos_c"]))

    def _crank(self, psi, um=None, e1=None, e2=None):
        c = getattr(self, "_c", None)
        um = c["um"] if um is None else um
        e1 = c["e1"] if e1 is None else e1
        e2 = c["e2"] if e2 is None else e2
        ca, sa = np.cos(self.crank_cone), np.sin(self.crank_cone)
        cp, sp = np.cos(psi)[..., None], np.sin(psi)[..., None]
        return ca * um + sa * (cp * e1 + sp * e2)

    def pin_b(self, theta, phi):
        """``B(theta, phi)``, shape ``(..., 3)``."""
        c = self._c
        theta = np.asarray(theta, dtype=float)[..., None]
        v = c["b_par"] + np.cos(theta) * c["b_perp"] + np.sin(theta) * c["b_x"]
        return _rx(-np.asarray(phi, dtype=float), v)

    def flexion(self, a, phi):
        """Forward: actuator angle ``a`` and abduction ``phi`` [rad] -> MCP flexion [rad]."""
        phi = np.asarray(phi, dtype=float)
        return self.flexion_cs(a, np.cos(phi), np.sin(phi))

    def flexion_cs(self, a, cphi, sphi):
        """:meth:`flexion` from ``cos(phi)``, ``sin(phi)``; written in components (hot path).

        ``A' = R_x(phi) A``; ``P cos(t) + Q sin(t) = S`` with ``P = A'.b_perp``, ``Q = A'.b_x``,
        ``S = cos(c) - A'.b_par``; ``t = atan2(Q, P) + branch * arccos(S / r)`` is composed from
        sines and cosines and one ``atan2``.
        """
        c = self._c
        psi = self.crank_rest + np.asarray(a, dtype=float)
        cp, sp = np.cos(psi), np.sin(psi)
        k0, k1, k2 = c["k0"], c["k1"], c["k2"]
        ax = k0[0] + cp * k1[0] + sp * k2[0]
        ay = k0[1] + cp * k1[1] + sp * k2[1]
        az = k0[2] + cp * k1[2] + sp * k2[2]
        apy = cphi * ay - sphi * az
        apz = sphi * ay + cphi * az
        bp, bx = c["b_perp"], c["b_x"]
        S = c["cos_c"] - apy * c["b0"][1]
        P = ax * bp[0] + apy * bp[1] + apz * bp[2]
        Q = ax * bx[0] + apy * bx[1] + apz * bx[2]
        r2 = P * P + Q * Q
        with np.errstate(invalid="ignore"):
            sb = c["fbranch"] * np.sqrt(r2 - S * S)   # r sin(beta)
        return np.arctan2(Q * S + P * sb, P * S - Q * sb)

    def _b_components(self, theta, cphi, sphi):
        """``B`` and ``dB/dtheta`` as component tuples (hot path, no stacking)."""
        c = self._c
        ct, st = np.cos(theta), np.sin(theta)
        bpa, bpe, bx = c["b_par"], c["b_perp"], c["b_x"]
        v = [bpa[k] + ct * bpe[k] + st * bx[k] for k in range(3)]
        dv = [-st * bpe[k] + ct * bx[k] for k in range(3)]
        # R_x(-phi): (x, c y + s z, -s y + c z)
        B = (v[0], cphi * v[1] + sphi * v[2], -sphi * v[1] + cphi * v[2])
        Bt = (dv[0], cphi * dv[1] + sphi * dv[2], -sphi * dv[1] + cphi * dv[2])
        return B, Bt

    def actuator(self, theta, phi):
        """Inverse: flexion ``theta`` and abduction ``phi`` [rad] -> actuator angle [rad]."""
        c = self._c
        theta = np.asarray(theta, dtype=float)
        phi = np.asarray(phi, dtype=float)
        B, _ = self._b_components(theta, np.cos(phi), np.sin(phi))
        um, e1, e2 = c["um"], c["e1"], c["e2"]
        S = c["cos_c"] - c["ca"] * (B[0] * um[0] + B[1] * um[1] + B[2] * um[2])
        P = c["sa"] * (B[0] * e1[0] + B[1] * e1[1] + B[2] * e1[2])
        Q = c["sa"] * (B[0] * e2[0] + B[1] * e2[1] + B[2] * e2[2])
        with np.errstate(invalid="ignore"):
            psi = np.arctan2(Q, P) + c["ibranch"] * np.arccos(S / np.sqrt(P * P + Q * Q))
        return wrap(psi - self.crank_rest)

    def residual(self, a, theta, phi):
        """Closure residual ``A.B - cos c`` (dimensionless, zero on the mechanism)."""
        A = self._crank(self.crank_rest + np.asarray(a, dtype=float))
        return np.sum(A * self.pin_b(theta, phi), axis=-1) - self._c["cos_c"]

    def ratios(self, a, phi):
        """``(dtheta/da, dtheta/dphi)`` [rad/rad] at the assembled pose, analytic.

        From ``g(psi, theta, phi) = A.B - cos c``: ``dtheta/da = -g_psi / g_theta`` and
        ``dtheta/dphi = -g_phi / g_theta`` with ``g_phi = -A.(x cross B)``.
        """
        c = self._c
        a = np.asarray(a, dtype=float)
        phi = np.asarray(phi, dtype=float)
        cphi, sphi = np.cos(phi), np.sin(phi)
        theta = self.flexion_cs(a, cphi, sphi)
        psi = self.crank_rest + a
        cp, sp = np.cos(psi), np.sin(psi)
        k0, k1, k2 = c["k0"], c["k1"], c["k2"]
        A = [k0[k] + cp * k1[k] + sp * k2[k] for k in range(3)]
        Ap = [-sp * k1[k] + cp * k2[k] for k in range(3)]
        B, Bt = self._b_components(theta, cphi, sphi)
        g_psi = Ap[0] * B[0] + Ap[1] * B[1] + Ap[2] * B[2]
        g_t = A[0] * Bt[0] + A[1] * Bt[1] + A[2] * Bt[2]
        # x cross B = (0, -B_z, B_y)
        g_phi = -(A[1] * -B[2] + A[2] * B[1])
        return -g_psi / g_t, -g_phi / g_t
