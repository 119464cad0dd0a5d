"""The hand's stable public names. Users script against them: never rename.

Order is by digit (thumb, index, middle, ring, little), proximal to distal; array layouts in
:mod:`dexgrasp.kinematics` follow these tuples.
"""

from __future__ import annotations

__all__ = ["FINGERS", "LONG_FINGERS", "ACTUATOR_NAMES", "JOINT_NAMES", "LINK_NAMES",
           "TIP_NAMES", "digit_joints", "digit_links"]

FINGERS: tuple[str, ...] = ("thumb", "index", "middle", "ring", "little")
LONG_FINGERS: tuple[str, ...] = FINGERS[1:]

ACTUATOR_NAMES: tuple[str, ...] = ("thumb_abd", "thumb_cmc", "thumb_mcp", "thumb_ip") + tuple(
    f"{f}_{a}" for f in LONG_FINGERS for a in ("abd", "mcp", "pip"))

JOINT_NAMES: tuple[str, ...] = ("thumb_cmc_abd", "thumb_cmc_flex", "thumb_mcp", "thumb_ip") + \
    tuple(f"{f}_{j}" for f in LONG_FINGERS for j in ("mcp_abd", "mcp_flex", "pip", "dip"))


def digit_joints(finger: str) -> tuple[str, str, str, str]:
    """The digit's four joints, proximal to distal."""
    return tuple(j for j in JOINT_NAMES if j.startswith(finger + "_"))  # type: ignore[return-value]


def digit_links(finger: str) -> tuple[str, str, str, str]:
    """The bodies moved by the digit's four joints, proximal to distal.

    ``{finger}_knuckle`` is the small abduction stage between the two MCP (thumb: CMC) axes.
    The thumb has ``thumb_metacarpal``, ``thumb_proximal``, ``thumb_distal``; the four long
    fingers have ``_proximal``, ``_middle``, ``_distal``.
    """
    if finger == "thumb":
        return ("thumb_knuckle", "thumb_metacarpal", "thumb_proximal", "thumb_distal")
    return (f"{finger}_knuckle", f"{finger}_proximal", f"{finger}_middle", f"{finger}_distal")


LINK_NAMES: tuple[str, ...] = ("palm",) + tuple(l for f in FINGERS for l in digit_links(f))
TIP_NAMES: tuple[str, ...] = tuple(f"{f}_tip" for f in FINGERS)
