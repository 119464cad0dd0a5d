"""``dexgrasp hand info``: what the hand is, measured on the model."""

from __future__ import annotations

import numpy as np

from dexgrasp.hand.names import JOINT_NAMES, LINK_NAMES, TIP_NAMES

__all__ = ["hand_info", "format_info"]

_DRIVES = {
    "planar_fourbar_finger": "planar four-bar", "planar_fourbar_thumb": "planar four-bar",
    "spherical_fourbar": "spherical four-bar", "crossed_fourbar": "crossed four-bar (PIP+DIP)",
    "worm": "worm gear",
}


def _actuated_by(kin) -> dict[str, list[str]]:
    """Joint -> actuators with a non-zero transmission ratio somewhere in range."""
    a = kin.sample_actuators(64, seed=0)
    J = np.abs(kin.transmission(a)).max(axis=0)
    return {j: [kin.ACTUATOR_NAMES[i] for i in np.nonzero(J[k] > 1e-9)[0]]
            for k, j in enumerate(JOINT_NAMES)}


def hand_info(kin) -> dict:
    """Actuators, joints, links, dimensions [mm], mass [g] and cost [USD] of the model."""
    from dexgrasp.hand.geometry import hand_dimensions, link_masses

    spec = kin.spec
    by = _actuated_by(kin)
    dims = hand_dimensions(spec)
    masses = link_masses(spec)
    return {
        "name": spec.name,
        "spec_file": spec.path,
        "actuators": [{"name": a.name, "type": a.type, "mechanism": _DRIVES[a.mechanism],
                       "motor": a.motor, "min_deg": round(float(np.degrees(a.min)), 4),
                       "max_deg": round(float(np.degrees(a.max)), 4)} for a in spec.actuators],
        "joints": [{"name": j, "min_deg": round(float(np.degrees(lo)), 4),
                    "max_deg": round(float(np.degrees(hi)), 4), "actuated_by": by[j]}
                   for j, lo, hi in zip(JOINT_NAMES, kin.joint_limits.lo, kin.joint_limits.hi,
                                        strict=True)],
        "links": list(LINK_NAMES), "tips": list(TIP_NAMES),
        "dimensions_mm": {k: round(v * 1e3, 2) for k, v in dims.items()},
        "dimensions_paper_mm": {"length": 190.0, "width": 88.0, "depth": 55.0},
        "mass_g": round(sum(masses.values()) * 1e3, 2),
        "mass_paper_g": 320.0,
        "link_mass_g": {k: round(v * 1e3, 3) for k, v in masses.items()},
        "cost_usd": {"items": [{"item": c.item, "unit_usd": c.unit_usd, "number": c.number,
                                "total_usd": c.total_usd} for c in spec.cost_items],
                     "total": spec.cost_total_usd, "paper_total": spec.paper_cost_usd},
        "frames": "palm frame: origin at the wrist-face centre, +z distal, +x palmar, "
                  "+y radial (right hand); quaternions (x, y, z, w)",
    }


def format_info(info: dict) -> str:
    d, dp = info["dimensions_mm"], info["dimensions_paper_mm"]
    lines = [f"{info['name']} hand  ({info['spec_file']})",
             f"  size  {d['length']:.1f} x {d['width']:.1f} x {d['depth']:.1f} mm "
             f"(paper {dp['length']:g} x {dp['width']:g} x {dp['depth']:g})",
             f"  mass  {info['mass_g']:.1f} g (paper {info['mass_paper_g']:g} g)",
             f"  cost  USD {info['cost_usd']['total']:g} (paper Table II: "
             f"USD {info['cost_usd']['paper_total']:g})", "",
             f"Actuators ({len(info['actuators'])})"]
    for a in info["actuators"]:
        lines.append(f"  {a['name']:12s} {a['type']:14s} {a['mechanism']:28s} "
                     f"[{a['min_deg']:8.2f}, {a['max_deg']:8.2f}] deg")
    lines += ["", f"Joints ({len(info['joints'])})"]
    for j in info["joints"]:
        lines.append(f"  {j['name']:16s} [{j['min_deg']:8.2f}, {j['max_deg']:8.2f}] deg  "
                     f"<- {', '.join(j['actuated_by'])}")
    lines += ["", "Cost (paper Table II)"]
    for c in info["cost_usd"]["items"]:
        n = "-" if c["number"] is None else str(c["number"])
        lines.append(f"  {c['item']:24s} {c['unit_usd']:6.1f} x {n:>3s} = {c['total_usd']:6.1f}")
    lines.append(f"  {'total':24s} {info['cost_usd']['total']:21.1f}")
    return "\n".join(lines)
