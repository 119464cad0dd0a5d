"""The hand description: one YAML file loaded into frozen, validated dataclasses (SI units).

``HandSpec.load(path)`` reads a file like ``dexgrasp/hand/data/dexlink.yaml``; ``HandSpec.
default()`` the built-in DexLink hand. Every error names the file, line and field. Inside the
dataclasses lengths are in [m], angles in [rad], masses in [kg]; see the YAML header for frames.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import lru_cache
from importlib import resources
from pathlib import Path
from typing import Any

import numpy as np

from dexgrasp.errors import SpecError
from dexgrasp.hand.names import ACTUATOR_NAMES, FINGERS
from dexgrasp.yamlio import Located, load_yaml

__all__ = ["HandSpec", "Mount", "DigitDims", "PalmDims", "ActuatorSpec", "CostItem",
           "DEFAULT_SPEC_PATH"]

DEFAULT_SPEC_PATH = Path(str(resources.files("dexgrasp.hand") / "data" / "dexlink.yaml"))

_MM, _DEG, _G = 1e-3, np.pi / 180.0, 1e-3
_PROVENANCE = ("source", "sources")
ACTUATOR_TYPES = ("servo", "dc_motor", "dc_motor_worm")
MECHANISMS = ("planar_fourbar_finger", "planar_fourbar_thumb", "spherical_fourbar",
              "crossed_fourbar", "worm")


@dataclass(frozen=True)
class Mount:
    """A digit's base frame in the palm frame: ``xyz`` [m], ``rpy`` [rad] (URDF order)."""

    xyz: tuple[float, float, float]
    rpy: tuple[float, float, float]


@dataclass(frozen=True)
class DigitDims:
    """Segment lengths of one digit, proximal to distal [m], and its section [m]."""

    lengths: tuple[float, float, float]
    width: float
    thickness: float
    pad_depth: float


@dataclass(frozen=True)
class PalmDims:
    """Palm box: ``length`` (z), ``width`` (y), ``thickness`` (x), offsets [m]."""

    length: float
    width: float
    thickness: float
    dorsal_offset: float
    corner_radius: float


@dataclass(frozen=True)
class ActuatorSpec:
    """One actuator: limits in [rad] of its actuator coordinate (see the YAML)."""

    name: str
    type: str
    mechanism: str
    min: float
    max: float
    joint_sign: float = 1.0
    motor: str | None = None

    @property
    def finger(self) -> str:
        return self.name.split("_", 1)[0]


@dataclass(frozen=True)
class CostItem:
    item: str
    unit_usd: float
    number: int | None

    @property
    def total_usd(self) -> float:
        return self.unit_usd * (self.number if self.number is not None else 1)


@dataclass(frozen=True)
class HandSpec:
    """Everything the model needs, validated; build the kinematics with
    :meth:`dexgrasp.kinematics.HandKinematics.from_spec`."""

    name: str
    path: str
    hand_length: float
    palm: PalmDims
    finger: DigitDims
    thumb: DigitDims
    thumb_cmc_abd_axis: tuple[float, float, float]
    mounts: dict[str, Mount]
    crossed_fourbar: dict[str, float]
    spherical_fourbar: dict[str, Any]
    planar_fourbar_finger: dict[str, float]
    planar_fourbar_thumb: dict[str, float]
    actuators: tuple[ActuatorSpec, ...]
    masses: dict[str, float]
    link_parts: dict[str, dict[str, int]]
    cost_items: tuple[CostItem, ...]
    paper_cost_usd: float
    motors: dict[str, dict[str, float]]
    driver: dict[str, float]
    worm: dict[str, float]
    servo: dict[str, float]
    controller: dict[str, float]
    raw: Located = field(repr=False, compare=False)

    # ---- construction ----------------------------------------------------------------
    @classmethod
    def load(cls, path: str | Path) -> HandSpec:
        return _parse(load_yaml(path))

    @classmethod
    def default(cls) -> HandSpec:
        return _default()

    def with_overrides(self, overrides: dict[str, Any] | None) -> HandSpec:
        """A new spec with ``{"dotted.path": value}`` set in the YAML data (YAML units), then
        validated again; an unknown path is a :class:`SpecError` naming it."""
        if not overrides:
            return self
        import copy
        data = copy.deepcopy(self.raw.data)
        for dotted, value in overrides.items():
            node = data
            keys = str(dotted).split(".")
            for k in keys[:-1]:
                if not isinstance(node, dict) or k not in node:
                    raise SpecError(f"no such hand-spec field '{dotted}'", file="overrides",
                                    field=str(dotted))
                node = node[k]
            if not isinstance(node, dict) or keys[-1] not in node:
                raise SpecError(f"no such hand-spec field '{dotted}'", file="overrides",
                                field=str(dotted))
            node[keys[-1]] = value
        return _parse(Located(data, self.raw.file, self.raw.lines))

    def actuator(self, name: str) -> ActuatorSpec:
        for a in self.actuators:
            if a.name == name:
                return a
        from dexgrasp.errors import UnknownNameError
        raise UnknownNameError("actuator", name, ACTUATOR_NAMES)

    def digit(self, finger: str) -> DigitDims:
        return self.thumb if finger == "thumb" else self.finger

    @property
    def cost_total_usd(self) -> float:
        return float(sum(c.total_usd for c in self.cost_items))


@lru_cache(maxsize=1)
def _default() -> HandSpec:
    return HandSpec.load(DEFAULT_SPEC_PATH)


# ---- parsing -------------------------------------------------------------------------------
class _Reader:
    def __init__(self, loc: Located):
        self.loc = loc

    def err(self, path, msg):
        return self.loc.error(tuple(path), msg)

    def get(self, path, kind=float, *, allow_none=False):
        node: Any = self.loc.data
        for i, p in enumerate(path):
            ok = (isinstance(node, dict) and p in node) or (
                isinstance(node, list) and isinstance(p, int) and p < len(node))
            if not ok:
                raise self.err(path[: i + 1], "missing required field")
            node = node[p]
        if node is None and allow_none:
            return None
        if kind is float:
            if isinstance(node, bool) or not isinstance(node, (int, float)):
                raise self.err(path, f"expected a number, got {node!r}")
            if not np.isfinite(node):
                raise self.err(path, "must be finite")
            return float(node)
        if kind is int:
            if isinstance(node, bool) or not isinstance(node, int):
                raise self.err(path, f"expected an integer, got {node!r}")
            return node
        if kind == "vec3":
            if not (isinstance(node, list) and len(node) == 3 and all(
                    isinstance(v, (int, float)) and not isinstance(v, bool) for v in node)):
                raise self.err(path, f"expected a list of 3 numbers, got {node!r}")
            return tuple(float(v) for v in node)
        if kind is str:
            if not isinstance(node, str):
                raise self.err(path, f"expected a string, got {node!r}")
            return node
        if kind is dict:
            if not isinstance(node, dict):
                raise self.err(path, "expected a mapping")
            return node
        if kind is list:
            if not isinstance(node, list):
                raise self.err(path, "expected a list")
            return node
        raise TypeError(kind)

    def positive(self, path, scale=1.0):
        v = self.get(path)
        if v <= 0:
            raise self.err(path, f"must be > 0, got {v}")
        return v * scale

    def only_keys(self, path, allowed):
        d = self.get(path, dict)
        for k in d:
            if k not in allowed and k not in _PROVENANCE:
                raise self.err(tuple(path) + (k,), f"unknown field; expected one of: "
                               f"{', '.join(sorted(allowed))}")
        return d


_TOP = ("name", "version", "anthropometry", "palm", "finger", "mounts", "thumb",
        "crossed_fourbar", "spherical_fourbar", "planar_fourbar_finger", "planar_fourbar_thumb",
        "actuators", "masses", "link_parts", "cost", "motors", "driver", "worm", "servo",
        "controller")

# motor-layer sections: every field a positive number, units in the field names
MOTOR_FIELDS = ("nominal_voltage_v", "resistance_ohm", "torque_constant_nm_per_a",
                "back_emf_v_s_per_rad", "no_load_current_a", "rotor_inertia_kg_m2", "gear_ratio",
                "gear_efficiency", "gearbox_torque_limit_nm", "encoder_counts_per_motor_rev")
SECTION_FIELDS = {
    "driver": ("supply_voltage_v", "duty_bits", "drop_v", "drop_ohm", "current_limit_a"),
    "worm": ("wheel_teeth", "module_mm", "worm_pitch_diameter_mm", "pressure_angle_deg",
             "friction_coefficient", "face_width_mm", "lewis_form_factor",
             "allowable_bending_stress_mpa"),
    "servo": ("supply_voltage_v", "stall_torque_nm_at_8v4", "speed_rad_s", "deadband_us",
              "us_per_deg"),
    "controller": ("firmware_rate_hz", "kp_duty_per_rad", "ki_duty_per_rad_s",
                   "kd_duty_s_per_rad", "duty_limit", "duty_limit_phi6", "integral_limit_duty"),
}


def _digit(r: _Reader, key: str, segs: tuple[str, str, str]) -> DigitDims:
    r.only_keys((key,), segs + ("width_mm", "thickness_mm", "pad_depth_mm", "cmc_abd_axis"))
    return DigitDims(tuple(r.positive((key, s), _MM) for s in segs),  # type: ignore[arg-type]
                     r.positive((key, "width_mm"), _MM), r.positive((key, "thickness_mm"), _MM),
                     r.positive((key, "pad_depth_mm"), _MM))


def _parse(loc: Located) -> HandSpec:
    r = _Reader(loc)
    if not isinstance(loc.data, dict):
        raise SpecError("the hand spec must be a YAML mapping", file=loc.file, line=1)
    r.only_keys((), _TOP)
    r.only_keys(("palm",), ("length_mm", "width_mm", "thickness_mm", "dorsal_offset_mm",
                            "corner_radius_mm"))
    palm = PalmDims(*(r.positive(("palm", k), _MM) for k in (
        "length_mm", "width_mm", "thickness_mm")), r.get(("palm", "dorsal_offset_mm")) * _MM,
        r.positive(("palm", "corner_radius_mm"), _MM))
    finger = _digit(r, "finger", ("proximal_mm", "middle_mm", "distal_mm"))
    thumb = _digit(r, "thumb", ("metacarpal_mm", "proximal_mm", "distal_mm"))
    axis = np.array(r.get(("thumb", "cmc_abd_axis"), "vec3"))
    if np.linalg.norm(axis) < 1e-9:
        raise r.err(("thumb", "cmc_abd_axis"), "must be a non-zero vector")
    axis = tuple(float(v) for v in axis / np.linalg.norm(axis))

    r.only_keys(("mounts",), FINGERS)
    mounts = {}
    for f in FINGERS:
        r.only_keys(("mounts", f), ("xyz_mm", "rpy_deg"))
        xyz = tuple(v * _MM for v in r.get(("mounts", f, "xyz_mm"), "vec3"))
        rpy = tuple(v * _DEG for v in r.get(("mounts", f, "rpy_deg"), "vec3"))
        mounts[f] = Mount(xyz, rpy)  # type: ignore[arg-type]

    cf_keys = ("l_m_mm", "l_p_mm", "l_d_mm", "l_j_mm", "theta_m0_deg", "stroke_deg", "branch")
    r.only_keys(("crossed_fourbar",), cf_keys)
    cf = {k[:-3]: r.positive(("crossed_fourbar", k), _MM) for k in cf_keys[:4]}
    cf["theta_m0"] = r.get(("crossed_fourbar", "theta_m0_deg")) * _DEG
    cf["stroke"] = r.positive(("crossed_fourbar", "stroke_deg"), _DEG)
    cf["branch"] = _branch(r, ("crossed_fourbar", "branch"))

    sf_keys = ("motor_axis", "crank_cone_deg", "crank_rest_deg", "b0", "stroke_deg")
    r.only_keys(("spherical_fourbar",), sf_keys)
    sf = {"motor_axis": r.get(("spherical_fourbar", "motor_axis"), "vec3"),
          "crank_cone": r.positive(("spherical_fourbar", "crank_cone_deg"), _DEG),
          "crank_rest": r.get(("spherical_fourbar", "crank_rest_deg")) * _DEG,
          "b0": r.get(("spherical_fourbar", "b0"), "vec3"),
          "stroke": r.positive(("spherical_fourbar", "stroke_deg"), _DEG)}

    planar = {}
    for key in ("planar_fourbar_finger", "planar_fourbar_thumb"):
        pk = ("l_s_mm", "l_c_mm", "l_b_mm", "x_b_mm", "y_b_mm", "theta_s0_deg", "branch")
        r.only_keys((key,), pk)
        p = {k[:-3]: r.positive((key, k), _MM) for k in pk[:3]}
        p["x_b"] = r.get((key, "x_b_mm")) * _MM
        p["y_b"] = r.get((key, "y_b_mm")) * _MM
        p["theta_s0"] = r.get((key, "theta_s0_deg")) * _DEG
        p["branch"] = _branch(r, (key, "branch"))
        planar[key] = p

    acts = r.only_keys(("actuators",), ACTUATOR_NAMES)
    actuators = []
    for name in ACTUATOR_NAMES:
        if name not in acts:
            raise r.err(("actuators", name), "missing actuator")
        base = ("actuators", name)
        r.only_keys(base, ("type", "mechanism", "motor", "joint_sign", "min_deg", "max_deg"))
        typ = r.get(base + ("type",), str)
        if typ not in ACTUATOR_TYPES:
            raise r.err(base + ("type",), f"must be one of {', '.join(ACTUATOR_TYPES)}")
        mech = r.get(base + ("mechanism",), str)
        if mech not in MECHANISMS:
            raise r.err(base + ("mechanism",), f"must be one of {', '.join(MECHANISMS)}")
        lo, hi = r.get(base + ("min_deg",)), r.get(base + ("max_deg",))
        if not lo < hi:
            raise r.err(base + ("max_deg",), f"max_deg ({hi}) must exceed min_deg ({lo})")
        sign = 1.0
        if "joint_sign" in acts[name]:
            sign = r.get(base + ("joint_sign",))
            if sign not in (-1.0, 1.0):
                raise r.err(base + ("joint_sign",), "must be 1 or -1")
        motor = acts[name].get("motor")
        if typ != "servo" and not isinstance(motor, str):
            raise r.err(base + ("motor",), "DC-motor actuators name their motor")
        actuators.append(ActuatorSpec(name, typ, mech, lo * _DEG, hi * _DEG, sign, motor))

    mass_keys = ("pla_density_g_cm3", "effective_fill", "n20_motor_g", "phi6_motor_g",
                 "servo_g", "worm_gear_g", "bearing_g")
    r.only_keys(("masses",), mass_keys)
    masses = {k: r.positive(("masses", k)) for k in mass_keys}
    parts = {}
    for link, counts in r.get(("link_parts",), dict).items():
        if link in _PROVENANCE:
            continue
        r.get(("link_parts", link), dict)
        parts[link] = {}
        for part in counts:
            if part not in mass_keys[2:]:
                raise r.err(("link_parts", link, part), "unknown part; expected a *_g field "
                            "of masses")
            parts[link][part] = r.get(("link_parts", link, part), int)

    r.only_keys(("cost",), ("items", "paper_total_usd"))
    items = []
    for i in range(len(r.get(("cost", "items"), list))):
        base = ("cost", "items", i)
        r.only_keys(base, ("item", "unit_usd", "number"))
        num = r.get(base + ("number",), int, allow_none=True)
        items.append(CostItem(r.get(base + ("item",), str), r.get(base + ("unit_usd",)), num))

    motors = {}
    for mname in r.get(("motors",), dict):
        if mname in _PROVENANCE:
            continue
        r.only_keys(("motors", mname), MOTOR_FIELDS)
        motors[mname] = {k: r.positive(("motors", mname, k)) for k in MOTOR_FIELDS}
    for a, name in zip(actuators, ACTUATOR_NAMES, strict=True):
        if a.motor is not None and a.motor not in motors:
            raise r.err(("actuators", name, "motor"), f"unknown motor '{a.motor}'; defined: "
                        f"{', '.join(sorted(motors))}")
    sections = {}
    for sec, keys in SECTION_FIELDS.items():
        r.only_keys((sec,), keys)
        sections[sec] = {k: r.positive((sec, k)) for k in keys}
    gain = sections["controller"]
    for k in ("duty_limit", "duty_limit_phi6"):
        if gain[k] > 1.0:
            raise r.err(("controller", k), "a duty limit is a fraction of the supply, <= 1")

    return HandSpec(
        name=r.get(("name",), str), path=loc.file,
        hand_length=r.positive(("anthropometry", "hand_length_mm"), _MM), palm=palm,
        finger=finger, thumb=thumb, thumb_cmc_abd_axis=axis,  # type: ignore[arg-type]
        mounts=mounts, crossed_fourbar=cf, spherical_fourbar=sf,
        planar_fourbar_finger=planar["planar_fourbar_finger"],
        planar_fourbar_thumb=planar["planar_fourbar_thumb"], actuators=tuple(actuators),
        masses=masses, link_parts=parts, cost_items=tuple(items),
        paper_cost_usd=r.get(("cost", "paper_total_usd")), motors=motors, **sections, raw=loc)


def _branch(r: _Reader, path) -> int:
    b = r.get(path, int)
    if b not in (-1, 1):
        raise r.err(path, "assembly-mode branch must be 1 or -1")
    return b
