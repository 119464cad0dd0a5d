"""The posture file format as a schema: the validation subset and its JSON Schema export.

:data:`POSTURE_SCHEMA` is the format in the JSON-Schema subset that
:func:`dexgrasp.experiments.schema.validate` checks (types, enums, bounds, required and unknown
keys). :func:`posture_json_schema` exports it as JSON Schema draft 2020-12 for editors, adding
what :mod:`dexgrasp.library.posture` checks by hand: one property per actuator with its range
[deg] (from ``HandKinematics.default()``), the link names, and the taxonomy attributes each
Feix id implies. ``dexgrasp library schema -o grasp_library/schema/posture.schema.json``
writes it; every posture file's first line points a YAML language server at it.
"""

from __future__ import annotations

import copy
import json
from functools import lru_cache
from pathlib import Path

import numpy as np

from dexgrasp.hand.names import ACTUATOR_NAMES, LINK_NAMES
from dexgrasp.library.feix import CATEGORIES, FEIX_TABLE, OPPOSITIONS, THUMB_POSITIONS

__all__ = ["STAGES", "REQUIRED_STAGES", "SCHEMA_COMMENT", "POSTURE_SCHEMA",
           "actuator_limits_deg", "posture_json_schema", "write_posture_schema",
           "schema_path"]

#: keyframe stages in their required order; the first three are mandatory
STAGES: tuple[str, ...] = ("pregrasp", "grasp", "squeeze", "lift", "release")
REQUIRED_STAGES: tuple[str, ...] = STAGES[:3]
#: first line of every posture file: lets YAML language servers check the file as one types
SCHEMA_COMMENT = "# yaml-language-server: $schema=../schema/posture.schema.json"


def _vec3(desc: str, default=None) -> dict:
    out = {"type": "array", "items": {"type": "number"}, "minItems": 3, "maxItems": 3,
           "description": desc}
    return out if default is None else {**out, "default": default}


#: the format (the JSON-Schema subset of :func:`dexgrasp.experiments.schema.validate`); the
#: exported JSON Schema adds per-actuator ranges and link enums, checked here by hand
POSTURE_SCHEMA: dict = {
    "type": "object", "additionalProperties": False,
    "required": ["feix", "object", "hand_pose", "keyframes", "expected_contacts"],
    "properties": {
        "feix": {
            "type": "object", "additionalProperties": False,
            "description": "the grasp type; must equal the Feix (2016) table and the file name",
            "required": ["id", "name", "category", "opposition", "virtual_fingers", "thumb"],
            "properties": {
                "id": {"type": "integer", "minimum": 1, "maximum": len(FEIX_TABLE),
                       "description": "Feix grasp number 1..33 (the file name's NN)"},
                "name": {"type": "string", "description": "Feix grasp name, e.g. Large Diameter"},
                "category": {"type": "string", "enum": list(CATEGORIES)},
                "opposition": {"type": "string", "enum": list(OPPOSITIONS)},
                "virtual_fingers": {"type": "string",
                                    "description": "VF2 digits (1 thumb .. 5 little), e.g. 2-5"},
                "thumb": {"type": "string", "enum": list(THUMB_POSITIONS)},
                "vf3": {"type": "string", "description": "VF3 digits, only where the taxonomy "
                                                         "gives one (#4, #5, #17)"}}},
        "object": {"type": "string", "description": "object folder name in objects/"},
        "hand_pose": {
            "type": "object", "additionalProperties": False,
            "required": ["position_mm", "rpy_deg"],
            "description": "the palm frame expressed in the object frame (at the grasp)",
            "properties": {
                "position_mm": _vec3("palm-frame origin (wrist-face centre) in the object "
                                     "frame [mm]"),
                "rpy_deg": _vec3("URDF fixed-axis roll, pitch, yaw about the object axes "
                                 "[deg]")}},
        "approach": {
            "type": "object", "additionalProperties": False, "default": {},
            "description": "pre-grasp retreat: the wrist starts offset and moves to hand_pose "
                           "after the pregrasp keyframe",
            "properties": {
                "offset_mm": _vec3("retreat in the palm frame [mm] (+x is the palm normal)",
                                   [-40.0, 0.0, 0.0]),
                "duration_s": {"type": "number", "exclusiveMinimum": 0, "default": 0.5,
                               "description": "time to move from the retreat to hand_pose [s]"}}},
        "keyframes": {
            "type": "array", "minItems": 3,
            "description": "actuator targets, staged pregrasp -> grasp -> squeeze "
                           "[-> lift -> release]",
            "items": {
                "type": "object", "additionalProperties": False,
                "required": ["stage", "duration_s", "actuators_deg"],
                "properties": {
                    "stage": {"type": "string", "enum": list(STAGES)},
                    "duration_s": {"type": "number", "exclusiveMinimum": 0,
                                   "description": "time to reach this keyframe from the "
                                                  "previous one [s]"},
                    "actuators_deg": {"type": "object", "additionalProperties": {
                        "type": "number"}, "description": "actuator name -> angle [deg]; "
                                                          "unnamed ones keep their value"},
                    "torque_limits_nm": {
                        "type": "object", "additionalProperties": {
                            "type": "number", "exclusiveMinimum": 0},
                        "description": "DC actuator name -> drive torque limit [N m] at the "
                                       "actuator, from this keyframe on (the firmware caps "
                                       "the channel's duty where its stall torque equals "
                                       "it); unnamed ones keep theirs (none before the "
                                       "first)"}}}},
        "expected_contacts": {
            "type": "array", "minItems": 1,
            "description": "per virtual finger: links that must touch the object",
            "items": {
                "type": "object", "additionalProperties": False, "required": ["vf", "links"],
                "properties": {
                    "vf": {"type": "integer", "enum": [1, 2, 3], "description": "virtual finger"},
                    "links": {"type": "array", "minItems": 1, "items": {"type": "string"},
                              "description": "hand link names"},
                    "min": {"type": "integer", "minimum": 1, "default": 1,
                            "description": "how many of the links must touch"},
                    "min_digits": {"type": "integer", "minimum": 1, "default": 1,
                                   "description": "how many distinct digits of the links "
                                                  "(thumb, index, middle, ring, little; the "
                                                  "palm counts as one) must touch"},
                    "region": {"type": "string", "enum": ["any", "tip"], "default": "any",
                               "description": "where on the links the contact must be: any"
                                              "where, or (distal links only) the fingertip, "
                                              "the distal half of the tip dome (a tip "
                                              "pinch)"},
                    "extended": {"type": "boolean", "default": False,
                                 "description": "fingers only: each digit of the group must "
                                                "also stay straight once the grasp settles "
                                                "(PIP crank at most 20 deg), as the index of "
                                                "#17 Index Finger Extension"}}}},
        "notes": {"type": "string", "default": "", "description": "free text"},
    },
}


@lru_cache(maxsize=1)
def actuator_limits_deg() -> dict[str, tuple[float, float]]:
    """``{actuator: (lo, hi)}`` [deg] of ``HandKinematics.default()``."""
    from dexgrasp.kinematics import HandKinematics
    lim = HandKinematics.default().actuator_limits
    return {n: (float(np.degrees(lo)), float(np.degrees(hi)))
            for n, lo, hi in zip(ACTUATOR_NAMES, lim.lo, lim.hi, strict=True)}


@lru_cache(maxsize=1)
def actuator_stall_torque_nm() -> dict[str, float]:
    """``{actuator: stall torque [N m] at its duty limit}`` of the DC channels of
    ``HandKinematics.default()`` (the servos take no torque limit)."""
    from dexgrasp.actuation.motor_layer import MotorLayer
    from dexgrasp.kinematics import HandKinematics
    m = MotorLayer(HandKinematics.default().spec)
    return {n: float(t) for n, t, dc in zip(ACTUATOR_NAMES, m.stall_torque(), m.dc,
                                             strict=True) if dc}


_ACTUATOR_DOC = {
    "thumb_abd": "thumb abduction servo; + turns the thumb's flexion plane from across the "
                 "palm towards the front of the palm",
    "thumb_cmc": "thumb CMC flexion", "thumb_mcp": "thumb MCP flexion",
    "thumb_ip": "thumb IP flexion",
    "abd": "finger abduction servo (about 0.32 deg of joint per servo deg); + moves index "
           "and middle radially, ring and little ulnarly (spreads the hand)",
    "mcp": "MCP flexion crank (MCP joint 0..58 deg)",
    "pip": "PIP flexion crank (PIP 0..90 deg, DIP 0..50 deg coupled)",
}


def schema_path() -> Path:
    """The committed schema: ``grasp_library/schema/posture.schema.json``."""
    return Path(__file__).resolve().parents[2] / "grasp_library" / "schema" / \
        "posture.schema.json"


def posture_json_schema() -> dict:
    """The posture format as JSON Schema (draft 2020-12), for editors and other tools."""
    s = copy.deepcopy(POSTURE_SCHEMA)
    lim = actuator_limits_deg()
    kf = s["properties"]["keyframes"]["items"]["properties"]
    kf["actuators_deg"] = {
        "type": "object", "additionalProperties": False,
        "description": kf["actuators_deg"]["description"],
        "properties": {n: {"type": "number", "minimum": round(lim[n][0], 6),
                           "maximum": round(lim[n][1], 6),
                           "description": f"{_ACTUATOR_DOC.get(n) or _ACTUATOR_DOC[n[-3:]]} "
                                         f"[deg]"} for n in ACTUATOR_NAMES}}
    stall = actuator_stall_torque_nm()
    kf["torque_limits_nm"] = {
        "type": "object", "additionalProperties": False,
        "description": kf["torque_limits_nm"]["description"],
        "properties": {n: {"type": "number", "exclusiveMinimum": 0,
                           "maximum": np.floor(stall[n] * 1e4) / 1e4,   # never above the stall
                           "description": f"{_ACTUATOR_DOC.get(n) or _ACTUATOR_DOC[n[-3:]]}: "
                                          f"drive torque limit [N m]"} for n in stall}}
    ec = s["properties"]["expected_contacts"]["items"]["properties"]
    ec["links"]["items"] = {"type": "string", "enum": list(LINK_NAMES)}
    feix = s["properties"]["feix"]
    feix["properties"]["name"]["enum"] = [g.name for g in FEIX_TABLE]
    feix["allOf"] = [
        {"if": {"properties": {"id": {"const": g.id}}, "required": ["id"]},
         "then": {"properties": {
             "name": {"const": g.name}, "category": {"const": g.category},
             "opposition": {"const": g.opposition},
             "virtual_fingers": {"const": g.virtual_fingers}, "thumb": {"const": g.thumb},
             **({"vf3": {"const": g.vf3}} if g.vf3 else {})}}}
        for g in FEIX_TABLE]
    out = {"$schema": "https://json-schema.org/draft/2020-12/schema",
           "$id": "https://dexgrasp.invalid/posture.schema.json",
           "title": "dexgrasp grasp-library posture",
           "description": "One Feix grasp type staged on one object for the DexLink hand. "
                          "Palm frame: +x palmar (palm normal), +y radial (towards the thumb), "
                          "+z distal; origin at the wrist-face centre. Units in field names.",
           **s}
    return json.loads(json.dumps(out))


def write_posture_schema(path: str | Path | None = None) -> Path:
    """Write :func:`posture_json_schema` to ``path`` (default :func:`schema_path`)."""
    p = Path(path) if path is not None else schema_path()
    p.parent.mkdir(parents=True, exist_ok=True)
    p.write_text(json.dumps(posture_json_schema(), indent=2) + "\n", encoding="utf-8")
    return p
