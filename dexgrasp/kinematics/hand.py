"""Whole-hand actuator-space kinematics: 16 actuators <-> 20 joints, link-chain FK.

Array layouts follow :data:`ACTUATOR_NAMES` and :data:`JOINT_NAMES`; all angles in [rad].
Every map is vectorised over leading dimensions: ``(..., 16) -> (..., 20)``.

Coupling: each finger's PIP and DIP are one degree of freedom (the crossed four-bar), and its
MCP flexion depends (weakly) on the abduction through the spherical four-bar. So
``joints_to_actuators`` is exact on the coupling manifold; off it (a DIP angle that the linkage
cannot take for the given PIP) it raises :class:`OffManifoldError`, or with ``project=True``
takes the PIP angle as authoritative and ignores the DIP (the documented projection).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from dexgrasp.errors import OutOfRangeError, UnknownNameError, UnreachableError
from dexgrasp.hand.names import ACTUATOR_NAMES, FINGERS, JOINT_NAMES, LONG_FINGERS
from dexgrasp.kinematics.chain import HandChain
from dexgrasp.kinematics.crossed_fourbar import CrossedFourBar
from dexgrasp.kinematics.planar_fourbar import PlanarFourBar
from dexgrasp.kinematics.spherical_fourbar import SphericalFourBar

__all__ = ["HandKinematics", "OffManifoldError", "ACTUATOR_NAMES", "JOINT_NAMES",
           "LIMIT_TOL", "MANIFOLD_TOL"]

#: slack on range checks [rad] (round-off of the closed forms, far below encoder resolution)
LIMIT_TOL = 1e-9
#: largest DIP deviation from the coupled value accepted as "on the manifold" [rad]
MANIFOLD_TOL = 1e-6

_A = {n: i for i, n in enumerate(ACTUATOR_NAMES)}
_J = {n: i for i, n in enumerate(JOINT_NAMES)}
_ABD_A = [_A[f"{f}_abd"] for f in LONG_FINGERS]
_MCP_A = [_A[f"{f}_mcp"] for f in LONG_FINGERS]
_PIP_A = [_A[f"{f}_pip"] for f in LONG_FINGERS]
_ABD_J = [_J[f"{f}_mcp_abd"] for f in LONG_FINGERS]
_FLEX_J = [_J[f"{f}_mcp_flex"] for f in LONG_FINGERS]
_PIP_J = [_J[f"{f}_pip"] for f in LONG_FINGERS]
_DIP_J = [_J[f"{f}_dip"] for f in LONG_FINGERS]
_CHUNK = 4096
_WORM = [(_A["thumb_cmc"], _J["thumb_cmc_flex"]), (_A["thumb_mcp"], _J["thumb_mcp"]),
         (_A["thumb_ip"], _J["thumb_ip"])]


class OffManifoldError(UnreachableError):
    """A DIP angle the crossed four-bar cannot produce together with the given PIP."""


@dataclass(frozen=True)
class _Limits:
    lo: np.ndarray
    hi: np.ndarray


class HandKinematics:
    """The DexLink hand's kinematics. Build with :meth:`default` or :meth:`from_spec`."""

    ACTUATOR_NAMES = ACTUATOR_NAMES
    JOINT_NAMES = JOINT_NAMES

    def __init__(self, spec):
        self.spec = spec
        pf = spec.planar_fourbar_finger
        self._abd_sign = np.array([spec.actuator(f"{f}_abd").joint_sign for f in LONG_FINGERS])
        # the four fingers share one linkage geometry; the mirror sign is applied per finger
        self.abd_linkage = PlanarFourBar(**pf, name="finger abduction four-bar")
        pt = spec.planar_fourbar_thumb
        self.thumb_abd_linkage = PlanarFourBar(
            **pt, sign=spec.actuator("thumb_abd").joint_sign, name="thumb abduction four-bar")
        self.mcp_linkage = SphericalFourBar(**spec.spherical_fourbar, name="MCP spherical")
        self.pip_linkage = CrossedFourBar(**spec.crossed_fourbar, name="PIP-DIP crossed")
        self.chain = HandChain(spec)
        a_lo = np.array([a.min for a in spec.actuators])
        a_hi = np.array([a.max for a in spec.actuators])
        self.actuator_limits = _Limits(a_lo, a_hi)
        self.joint_limits = self._derive_joint_limits()

    @classmethod
    def default(cls) -> HandKinematics:
        from dexgrasp.hand.spec import HandSpec
        return cls(HandSpec.default())

    @classmethod
    def from_spec(cls, spec) -> HandKinematics:
        return cls(spec)

    # ---- derived joint ranges ----------------------------------------------------------
    def _derive_joint_limits(self) -> _Limits:
        """Joint ranges swept by the actuator ranges (dense sampling of each mechanism)."""
        lo, hi = self.actuator_limits.lo, self.actuator_limits.hi
        n = 721
        grid = lo[None, :] + (hi - lo)[None, :] * np.linspace(0, 1, n)[:, None]
        # MCP flexion depends on abduction: sweep the product of both strokes
        ab = np.linspace(0, 1, 41)
        big = np.repeat(grid, len(ab), axis=0)
        for ia in _ABD_A + [_A["thumb_abd"]]:
            big[:, ia] = lo[ia] + (hi[ia] - lo[ia]) * np.tile(ab, n)
        q = self.actuators_to_joints(big, check=False)
        q_lo, q_hi = np.min(q, axis=0), np.max(q, axis=0)
        # MCP flexion is monotonic in its motor but its extremes over abduction can fall
        # between grid samples: polish them with a bounded scalar search
        from scipy.optimize import minimize_scalar
        for k in range(4):
            ia, im = _ABD_A[k], _MCP_A[k]
            for end, sgn in ((lo[im], 1.0), (hi[im], -1.0)):
                def f(s, end=end, sgn=sgn, k=k, ia=ia):
                    x = np.zeros(16)
                    x[ia], x[_MCP_A[k]] = s, end
                    return sgn * self.actuators_to_joints(x, check=False)[_FLEX_J[k]]
                r = minimize_scalar(f, bounds=(lo[ia], hi[ia]), method="bounded",
                                    options={"xatol": 1e-12})
                if sgn > 0:
                    q_lo[_FLEX_J[k]] = min(q_lo[_FLEX_J[k]], r.fun)
                else:
                    q_hi[_FLEX_J[k]] = max(q_hi[_FLEX_J[k]], -r.fun)
        return _Limits(q_lo, q_hi)

    # ---- actuators -> joints -----------------------------------------------------------
    def actuators_to_joints(self, a, *, check: bool = True) -> np.ndarray:
        """Actuator angles (..., 16) [rad] -> joint angles (..., 20) [rad]."""
        a = np.asarray(a, dtype=float)
        if a.shape[-1:] != (16,):
            raise ValueError(f"expected (..., 16) actuator angles, got shape {a.shape}")
        if check:
            self.check_actuators(a)
        flat = a.reshape(-1, 16)
        out = np.empty((flat.shape[0], 20))
        for i in range(0, flat.shape[0], _CHUNK):  # cache-sized blocks: ~2x faster on 1e6 rows
            self._a2q(flat[i:i + _CHUNK], out[i:i + _CHUNK])
        return out.reshape(a.shape[:-1] + (20,))

    def _a2q(self, a, q):
        abd, c_abd, s_abd = self.abd_linkage.forward_cs(a[:, _ABD_A])
        s_abd = s_abd * self._abd_sign
        q[:, _ABD_J] = abd * self._abd_sign
        q[:, _FLEX_J] = self.mcp_linkage.flexion_cs(a[:, _MCP_A], c_abd, s_abd)
        pip, dip = self.pip_linkage.forward(a[:, _PIP_A])
        q[:, _PIP_J] = pip
        q[:, _DIP_J] = dip
        q[:, _J["thumb_cmc_abd"]] = self.thumb_abd_linkage.forward(a[:, _A["thumb_abd"]])
        for ia, jq in _WORM:
            q[:, jq] = a[:, ia]

    # ---- joints -> actuators -----------------------------------------------------------
    def joints_to_actuators(self, q, *, project: bool = False, check: bool = True) -> np.ndarray:
        """Joint angles (..., 20) [rad] -> actuator angles (..., 16) [rad].

        Exact inverse on the coupling manifold. A DIP off it raises :class:`OffManifoldError`
        unless ``project`` (then the DIP is ignored: PIP is authoritative).
        """
        q = np.asarray(q, dtype=float)
        if q.shape[-1:] != (20,):
            raise ValueError(f"expected (..., 20) joint angles, got shape {q.shape}")
        if check:
            self.check_joints(q)
        a = np.empty(q.shape[:-1] + (16,))
        abd = q[..., _ABD_J]
        a[..., _ABD_A] = self.abd_linkage.inverse(abd * self._abd_sign)
        a[..., _MCP_A] = self.mcp_linkage.actuator(q[..., _FLEX_J], abd)
        a_pip = self.pip_linkage.inverse(q[..., _PIP_J])
        a[..., _PIP_A] = a_pip
        if not project:
            dip = self.pip_linkage.forward(a_pip)[1]
            dev = np.abs(dip - q[..., _DIP_J])
            if np.any(dev > MANIFOLD_TOL):
                idx = np.unravel_index(np.argmax(dev), dev.shape)
                f = LONG_FINGERS[idx[-1]]
                raise OffManifoldError(
                    f"joint '{f}_dip': {np.degrees(q[..., _DIP_J][idx]):.3f} deg is off the "
                    f"PIP-DIP coupling; with {f}_pip = {np.degrees(q[..., _PIP_J][idx]):.3f} deg "
                    f"the linkage gives {np.degrees(dip[idx]):.3f} deg (use project=True to "
                    f"take PIP as authoritative)")
        a[..., _A["thumb_abd"]] = self.thumb_abd_linkage.inverse(q[..., _J["thumb_cmc_abd"]])
        for ia, jq in _WORM:
            a[..., ia] = q[..., jq]
        if check:
            bad = ~np.isfinite(a)
            if np.any(bad):
                i = int(np.argmax(bad.reshape(-1, 16).any(axis=0)))
                raise UnreachableError(f"actuator '{ACTUATOR_NAMES[i]}': no linkage assembly "
                                       "reaches the requested joint angles")
            self.check_actuators(a)
        return a

    # ---- transmission ------------------------------------------------------------------
    def transmission(self, a) -> np.ndarray:
        """Jacobian ``dq/da`` (..., 20, 16) [rad/rad] at actuator angles ``a``, analytic.

        Joint torque from actuator torque is ``tau_a = J^T tau_q`` (virtual work), so a
        coupled actuator's torque reaches its joints through these ratios.
        """
        a = np.asarray(a, dtype=float)
        J = np.zeros(a.shape[:-1] + (20, 16))
        r_abd = self.abd_linkage.ratio(a[..., _ABD_A]) * self._abd_sign
        abd = self.abd_linkage.forward(a[..., _ABD_A]) * self._abd_sign
        d_da, d_dphi = self.mcp_linkage.ratios(a[..., _MCP_A], abd)
        r_pip, r_dip = self.pip_linkage.ratios(a[..., _PIP_A])
        for k in range(4):
            J[..., _ABD_J[k], _ABD_A[k]] = r_abd[..., k]
            J[..., _FLEX_J[k], _MCP_A[k]] = d_da[..., k]
            J[..., _FLEX_J[k], _ABD_A[k]] = d_dphi[..., k] * r_abd[..., k]
            J[..., _PIP_J[k], _PIP_A[k]] = r_pip[..., k]
            J[..., _DIP_J[k], _PIP_A[k]] = r_dip[..., k]
        J[..., _J["thumb_cmc_abd"], _A["thumb_abd"]] = self.thumb_abd_linkage.ratio(
            a[..., _A["thumb_abd"]])
        for ia, jq in _WORM:
            J[..., jq, ia] = 1.0
        return J

    # ---- FK ------------------------------------------------------------------------------
    def forward(self, q) -> dict[str, np.ndarray]:
        """Joint angles (..., 20) -> ``{link or tip: T_palm_link (..., 4, 4)}`` (palm frame)."""
        return self.chain.forward(q)

    def forward_actuators(self, a) -> dict[str, np.ndarray]:
        return self.forward(self.actuators_to_joints(a))

    # ---- checks and helpers ------------------------------------------------------------
    def check_actuators(self, a) -> None:
        _check(np.asarray(a, dtype=float), self.actuator_limits, ACTUATOR_NAMES, "actuator")

    def check_joints(self, q) -> None:
        _check(np.asarray(q, dtype=float), self.joint_limits, JOINT_NAMES, "joint")

    def actuator_vector(self, values_deg: dict[str, float] | None = None) -> np.ndarray:
        """A (16,) actuator vector [rad] from ``{name: degrees}``; unnamed ones at 0."""
        a = np.zeros(16)
        for name, v in (values_deg or {}).items():
            if name not in _A:
                raise UnknownNameError("actuator", name, ACTUATOR_NAMES)
            a[_A[name]] = np.radians(v)
        return a

    def open_pose(self) -> np.ndarray:
        """Actuator vector of the flat open hand (every actuator at 0, within limits)."""
        return np.clip(np.zeros(16), self.actuator_limits.lo, self.actuator_limits.hi)

    @staticmethod
    def actuator_index(name: str) -> int:
        if name not in _A:
            raise UnknownNameError("actuator", name, ACTUATOR_NAMES)
        return _A[name]

    @staticmethod
    def joint_index(name: str) -> int:
        if name not in _J:
            raise UnknownNameError("joint", name, JOINT_NAMES)
        return _J[name]

    def sample_actuators(self, n: int, seed: int) -> np.ndarray:
        """``n`` uniform random actuator vectors within limits (explicit ``seed``)."""
        rng = np.random.default_rng(seed)
        lo, hi = self.actuator_limits.lo, self.actuator_limits.hi
        return lo + (hi - lo) * rng.random((n, 16))

    @property
    def fingers(self) -> tuple[str, ...]:
        return FINGERS


def _check(x: np.ndarray, lim: _Limits, names, kind: str) -> None:
    bad = ~((x >= lim.lo - LIMIT_TOL) & (x <= lim.hi + LIMIT_TOL))
    if np.any(bad):
        flat = bad.reshape(-1, len(names))
        row = int(np.argmax(flat.any(axis=1)))
        col = int(np.argmax(flat[row]))
        v = x.reshape(-1, len(names))[row, col]
        raise OutOfRangeError(names[col], float(np.degrees(v)), float(np.degrees(lim.lo[col])),
                              float(np.degrees(lim.hi[col])), kind)
