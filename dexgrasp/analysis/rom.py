"""Range of motion (paper Table III), derived from the actuator limits through the kinematics.

Nothing here is typed in except the paper's and the human reference columns: the model column
is ``HandKinematics.joint_limits`` (the joint angles swept by the actuator ranges).
"""

from __future__ import annotations

from dataclasses import asdict, dataclass

import numpy as np

from dexgrasp.hand.names import JOINT_NAMES, LONG_FINGERS

__all__ = ["RomRow", "rom_table", "rom_totals", "TABLE_III", "ROM_TOLERANCE_DEG"]

#: the issue's acceptance band against the paper's value [deg]
ROM_TOLERANCE_DEG = 5.0

# Table III of the paper: (paper range, human range); a (lo, hi) tuple is a range of ranges.
# Human values: Barakat et al. 2013 and Bain et al. 2015 as cited by the paper.
TABLE_III: dict[str, tuple[object, object, str]] = {
    "cmc_abd": (90.0, 73.1, "Thumb CMC Abd/Add"),
    "cmc_flex": (95.0, 61.2, "Thumb CMC Flex/Ext"),
    "thumb_mcp": (100.0, 68.1, "Thumb MCP Flex/Ext"),
    "thumb_ip": (80.0, 100.0, "Thumb IP Flex/Ext"),
    "mcp_abd": ((30.0, 40.0), (25.0, 30.0), "Finger MCP Abd/Add"),
    "mcp_flex": (60.0, 71.0, "Finger MCP Flex/Ext"),
    "pip": (90.0, 87.0, "Finger PIP Flex/Ext"),
    "dip": (50.0, 64.0, "Finger DIP Flex/Ext"),
}
TOTALS = {"thumb": (365.0, 302.4), "finger": ((230.0, 240.0), (247.0, 252.0))}


@dataclass(frozen=True)
class RomRow:
    joint: str
    row: str
    model_deg: float
    paper_deg: float | list[float]
    human_deg: float | list[float]
    within_tolerance: bool

    def to_dict(self) -> dict:
        return asdict(self)


def _key(joint: str) -> str:
    if joint.startswith("thumb_"):
        return {"thumb_cmc_abd": "cmc_abd", "thumb_cmc_flex": "cmc_flex"}.get(joint, joint)
    return joint.split("_", 1)[1]


def _within(model: float, paper) -> bool:
    if isinstance(paper, tuple):
        return paper[0] - ROM_TOLERANCE_DEG <= model <= paper[1] + ROM_TOLERANCE_DEG
    return abs(model - paper) <= ROM_TOLERANCE_DEG


def _jsonable(v):
    return list(v) if isinstance(v, tuple) else v


def rom_table(kin) -> list[RomRow]:
    """One row per joint: the model's range [deg] beside the paper's and the human value."""
    span = np.degrees(kin.joint_limits.hi - kin.joint_limits.lo)
    rows = []
    for name, r in zip(JOINT_NAMES, span, strict=True):
        paper, human, label = TABLE_III[_key(name)]
        rows.append(RomRow(name, label, round(float(r), 2), _jsonable(paper), _jsonable(human),
                           _within(float(r), paper)))
    return rows


def rom_totals(rows: list[RomRow]) -> list[dict]:
    """Total RoM per digit beside the paper's and human totals (Table III bold rows)."""
    out = []
    for digit in ("thumb",) + LONG_FINGERS:
        total = sum(r.model_deg for r in rows if r.joint.startswith(digit + "_"))
        paper, human = TOTALS["thumb" if digit == "thumb" else "finger"]
        out.append({"digit": digit, "model_deg": round(total, 2), "paper_deg": _jsonable(paper),
                    "human_deg": _jsonable(human)})
    return out
