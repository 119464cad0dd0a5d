r"""Synthesis of the crossed four-bar (PIP-DIP coupling) by differential evolution.

The paper fitted the link lengths with particle swarm optimisation to data-glove recordings we
do not have. We fit instead to a published human coupling: the linear PIP-DIP synergy
``theta_DIP = 2/3 theta_PIP`` (Rijpkema H., Girard M., "Computer animation of knowledge-based
human grasping", SIGGRAPH 1991, pp. 339-348; also Kuch & Huang, ICCV 1995), subject to the
paper's ranges (Table III: PIP 90 deg, DIP 50 deg). Since 50/90 != 2/3, both cannot hold at
once; we keep the human *shape* (a linear synergy, DIP proportional to PIP) and the paper's
end points, and report the deviation from the raw human line beside it.

Objective over the stroke (41 samples, degrees)::

    J = rms(q_dip - (50/90) q_pip)                 # shape: linear synergy
      + (q_pip(end) - 90)^2 + (q_dip(end) - 50)^2   # paper ranges
      + 100 * max(0, 30 - min transmission angle)   # keep away from toggle
      + infeasible / non-monotonic penalties

As the paper states, ``l_j`` is the proximal phalanx length (fixed, from the hand spec); the
other three lengths (each at most 45 mm, so the linkage fits along the phalanx), the crank's
open angle ``theta_m0`` and its stroke are free. The optimiser is ``scipy.optimize.
differential_evolution`` with an explicit seed, so the shipped parameters are reproducible.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass

import numpy as np
from scipy.optimize import differential_evolution

from dexgrasp.kinematics.crossed_fourbar import CrossedFourBar

__all__ = ["FitResult", "fit_crossed_fourbar", "HUMAN_DIP_PER_PIP", "evaluate"]

#: Rijpkema & Girard (1991) linear PIP-DIP synergy
HUMAN_DIP_PER_PIP = 2.0 / 3.0
PIP_RANGE_DEG = 90.0
DIP_RANGE_DEG = 50.0
MIN_TRANSMISSION_DEG = 30.0
_N = 41

# search box: lengths [mm], angles [deg]
BOUNDS = {
    "l_m_mm": (3.0, 45.0),
    "l_p_mm": (3.0, 45.0),
    "l_d_mm": (5.0, 45.0),
    "theta_m0_deg": (-180.0, 180.0),
    "stroke_deg": (40.0, 200.0),
}


@dataclass(frozen=True)
class FitResult:
    """Result of :func:`fit_crossed_fourbar`; lengths in [mm], angles in [deg]."""

    l_m_mm: float
    l_p_mm: float
    l_d_mm: float
    l_j_mm: float
    theta_m0_deg: float
    stroke_deg: float
    branch: int
    seed: int
    shape_rms_deg: float
    pip_range_deg: float
    dip_range_deg: float
    human_line_rms_deg: float
    min_transmission_deg: float
    objective: float

    def to_dict(self) -> dict:
        return asdict(self)


def _mechanism(x, branch):
    l_m, l_p, l_d, t0, st, l_j = x
    return CrossedFourBar(l_m * 1e-3, l_p * 1e-3, l_d * 1e-3, l_j * 1e-3,
                          np.radians(t0), np.radians(st), branch)


def evaluate(mech: CrossedFourBar) -> dict:
    """Figures of merit of a crossed four-bar over its stroke (degrees)."""
    a = np.linspace(0.0, mech.stroke, _N)
    qp, qd = (np.degrees(v) for v in mech.forward(a))
    tm = mech.theta_m0 + a
    tp, td = mech._outputs_abs(tm)
    # transmission angle: between the coupler (l_d) and the output link (l_j)
    mu = np.degrees(np.abs(np.arcsin(np.clip(np.sin(td - tp), -1, 1))))
    human = HUMAN_DIP_PER_PIP * qp
    mask = human <= DIP_RANGE_DEG
    return {
        "q_pip_deg": qp, "q_dip_deg": qd,
        "shape_rms_deg": float(np.sqrt(np.mean((qd - DIP_RANGE_DEG / PIP_RANGE_DEG * qp) ** 2))),
        "pip_range_deg": float(qp[-1] - qp[0]), "dip_range_deg": float(qd[-1] - qd[0]),
        "human_line_rms_deg": float(np.sqrt(np.mean((qd[mask] - human[mask]) ** 2))),
        "min_transmission_deg": float(np.min(mu)),
        "monotonic": bool(np.all(np.diff(qp) > 0) and np.all(np.diff(qd) > 0)),
    }


def _objective(x, branch):
    try:
        mech = _mechanism(x, branch)
    except Exception:
        return 1e6
    with np.errstate(all="ignore"):
        ev = evaluate(mech)
    if not np.all(np.isfinite(ev["q_pip_deg"])) or not np.all(np.isfinite(ev["q_dip_deg"])):
        return 1e6
    j = ev["shape_rms_deg"]
    j += (ev["pip_range_deg"] - PIP_RANGE_DEG) ** 2 + (ev["dip_range_deg"] - DIP_RANGE_DEG) ** 2
    j += 100.0 * max(0.0, MIN_TRANSMISSION_DEG - ev["min_transmission_deg"])
    if not ev["monotonic"]:
        j += 1e4
    return float(j)


def fit_crossed_fourbar(l_j_mm: float, *, seed: int = 7, maxiter: int = 300,
                        popsize: int = 20, branch: int | None = None) -> FitResult:
    """Fit the crossed four-bar for a proximal phalanx ``l_j_mm``; deterministic per ``seed``.

    ``branch`` None tries both assembly modes and keeps the better. Returns the rounded
    parameters the hand spec stores and their figures of merit.
    """
    bounds = dict(BOUNDS)
    bounds["l_j_mm"] = (float(l_j_mm), float(l_j_mm))
    best = None
    for br in ((1, -1) if branch is None else (branch,)):
        r = differential_evolution(_objective, list(bounds.values()), args=(br,), seed=seed,
                                   maxiter=maxiter, popsize=popsize, tol=1e-10, polish=True,
                                   updating="immediate", workers=1)
        if best is None or r.fun < best[0].fun:
            best = (r, br)
    r, br = best
    x = np.round(r.x, 3)  # what the hand spec stores
    ev = evaluate(_mechanism(x, br))
    return FitResult(float(x[0]), float(x[1]), float(x[2]), float(x[5]), float(x[3]),
                     float(x[4]), br, seed, ev["shape_rms_deg"], ev["pip_range_deg"],
                     ev["dip_range_deg"], ev["human_line_rms_deg"], ev["min_transmission_deg"],
                     _objective(x, br))
