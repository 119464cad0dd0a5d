"""Properties of the three linkage mechanisms, measured on the model over their strokes.

For each mechanism: output range, the largest loop-closure residual, the transmission ratio
(d joint / d actuator) at the ends and its extremes; for the spherical four-bar also the
decoupling figure the paper claims: the largest change of MCP flexion over the abduction range
at a fixed motor angle.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

__all__ = ["linkage_report", "plot_linkages"]

_N = 241


def linkage_report(kin) -> dict:
    """Figures of the finger linkages (degrees, metres for residuals)."""
    spec = kin.spec
    out: dict = {}
    cf = kin.pip_linkage
    a = np.linspace(0.0, cf.stroke, _N)
    pip, dip = cf.forward(a)
    r_pip, r_dip = cf.ratios(a)
    out["crossed_fourbar"] = {
        "actuator_stroke_deg": float(np.degrees(cf.stroke)),
        "pip_range_deg": float(np.degrees(pip[-1] - pip[0])),
        "dip_range_deg": float(np.degrees(dip[-1] - dip[0])),
        "dip_per_pip_mean": float((dip[-1] - dip[0]) / (pip[-1] - pip[0])),
        "max_closure_residual_m": float(np.max(cf.residual(a))),
        "ratio_pip_min": float(r_pip.min()), "ratio_pip_max": float(r_pip.max()),
        "ratio_dip_min": float(r_dip.min()), "ratio_dip_max": float(r_dip.max()),
    }
    sf = kin.mcp_linkage
    lo = kin.joint_limits.lo[kin.joint_index("index_mcp_abd")]
    hi = kin.joint_limits.hi[kin.joint_index("index_mcp_abd")]
    a = np.linspace(0.0, sf.stroke, _N)
    phis = np.linspace(lo, hi, 81)
    A, P = np.meshgrid(a, phis, indexing="ij")
    theta = sf.flexion(A, P)
    theta0 = sf.flexion(a, np.zeros_like(a))
    change = np.abs(theta - theta0[:, None])
    i, j = np.unravel_index(np.argmax(change), change.shape)
    ratio, _ = sf.ratios(a, np.zeros_like(a))
    out["spherical_fourbar"] = {
        "actuator_stroke_deg": float(np.degrees(sf.stroke)),
        "flexion_range_deg": float(np.degrees(theta0[-1] - theta0[0])),
        "coupler_arc_deg": float(np.degrees(sf.coupler_arc)),
        "abduction_range_deg": [float(np.degrees(lo)), float(np.degrees(hi))],
        "max_flexion_change_over_abduction_deg": float(np.degrees(change[i, j])),
        "at_actuator_deg": float(np.degrees(a[i])), "at_abduction_deg": float(np.degrees(phis[j])),
        "max_closure_residual": float(np.max(np.abs(sf.residual(A, theta, P)))),
        "ratio_start": float(ratio[0]), "ratio_end": float(ratio[-1]),
        "ratio_min": float(ratio.min()), "ratio_max": float(ratio.max()),
        "torque_gain_end_over_start": float(ratio[0] / ratio[-1]),
    }
    for key, link, name in (("planar_fourbar_finger", kin.abd_linkage, "index_abd"),
                            ("planar_fourbar_thumb", kin.thumb_abd_linkage, "thumb_abd")):
        act = spec.actuator(name)
        a = np.linspace(act.min, act.max, _N)
        q = link.forward(a)
        r = link.ratio(a)
        out[key] = {
            "servo_range_deg": [float(np.degrees(act.min)), float(np.degrees(act.max))],
            "abduction_range_deg": float(np.degrees(q.max() - q.min())),
            "max_closure_residual_m": float(np.max(link.residual(a))),
            "ratio_min": float(np.abs(r).min()), "ratio_max": float(np.abs(r).max()),
        }
    return out


def plot_linkages(kin, out_png: str | Path) -> Path:
    """Joint angle against actuator angle for the three mechanisms (paper Fig. 3f-h)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(1, 3, figsize=(12, 3.6))
    cf = kin.pip_linkage
    a = np.linspace(0, cf.stroke, _N)
    pip, dip = cf.forward(a)
    ax[0].plot(np.degrees(a), np.degrees(pip), label="PIP")
    ax[0].plot(np.degrees(a), np.degrees(dip), label="DIP")
    ax[0].set(title="Crossed four-bar", xlabel="crank [deg]", ylabel="joint [deg]")
    ax[0].legend()
    sf = kin.mcp_linkage
    a = np.linspace(0, sf.stroke, _N)
    for phi in (-15, 0, 15):
        ax[1].plot(np.degrees(a), np.degrees(sf.flexion(a, np.full_like(a, np.radians(phi)))),
                   label=f"abd {phi:+d} deg")
    ax[1].set(title="Spherical four-bar (MCP)", xlabel="crank [deg]", ylabel="flexion [deg]")
    ax[1].legend()
    for link, name in ((kin.abd_linkage, "index_abd"), (kin.thumb_abd_linkage, "thumb_abd")):
        act = kin.spec.actuator(name)
        a = np.linspace(act.min, act.max, _N)
        ax[2].plot(np.degrees(a), np.degrees(link.forward(a)), label=name)
    ax[2].set(title="Planar four-bar (abduction)", xlabel="servo [deg]", ylabel="abduction [deg]")
    ax[2].legend()
    fig.tight_layout()
    out = Path(out_png)
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, dpi=110)
    plt.close(fig)
    return out
