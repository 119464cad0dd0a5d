"""The grasp-object catalog: ``objects/catalog.yaml`` loaded into frozen, validated specs.

The YAML is the single source of every object's shape, dimensions [mm], mass [g], material,
friction coefficient, real-world source and Feix grasp types. Inside :class:`ObjectSpec`
everything is SI: lengths [m], mass [kg], density [kg/m^3]. Every error names the file, line
and field (:class:`~dexgrasp.errors.SpecError`).

Object frame (all objects): origin at the centre of the axis-aligned bounding box; ``z`` is the
symmetry axis of round objects and the length of long ones (pens, tools, cutlery, bananas);
flat objects (cards, phones, books, discs) lie with their thickness along ``z``; flat long
objects (keys, scissors, wrenches, pliers) have their length along ``z`` and thickness along
``y``. :data:`SHAPES` gives, per shape, the bounding-box extents the dimensions imply.
"""

from __future__ import annotations

import math
import os
import re
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path
from types import MappingProxyType

import numpy as np

from dexgrasp.errors import SpecError, UnknownNameError
from dexgrasp.yamlio import Located, load_yaml

__all__ = ["CATEGORIES", "SOURCE_KINDS", "FEIX_GRASPS", "SHAPES", "ShapeDef", "ObjectSpec",
           "objects_dir", "catalog_path", "load_catalog", "list_objects", "object_urdf",
           "load_mesh_file", "mesh_extents_m", "DECOMPOSITIONS"]

CATEGORIES = ("taxonomy_primitive", "daily")
#: how trustworthy ``source`` is: a published standard, a manufacturer datasheet, published
#: reference data (e.g. USDA FoodData), derived (computed from a standard plus a density), or
#: typical (a representative retail product, not a specific measured one).
SOURCE_KINDS = ("standard", "datasheet", "reference", "derived", "typical")
#: Feix et al., "The GRASP Taxonomy of Human Grasp Types", IEEE THMS 46(1), 2016.
FEIX_GRASPS = {
    1: "large_diameter", 2: "small_diameter", 3: "medium_wrap", 4: "adducted_thumb",
    5: "light_tool", 6: "prismatic_4_finger", 7: "prismatic_3_finger", 8: "prismatic_2_finger",
    9: "palmar_pinch", 10: "power_disk", 11: "power_sphere", 12: "precision_disk",
    13: "precision_sphere", 14: "tripod", 15: "fixed_hook", 16: "lateral",
    17: "index_finger_extension", 18: "extension_type", 19: "distal_type",
    20: "writing_tripod", 21: "tripod_variation", 22: "parallel_extension",
    23: "adduction_grip", 24: "tip_pinch", 25: "lateral_tripod", 26: "sphere_4_finger",
    27: "quadpod", 28: "sphere_3_finger", 29: "stick", 30: "palmar", 31: "ring",
    32: "ventral", 33: "inferior_pincer",
}
_KEYS = {"name", "category", "shape", "dimensions", "mass_g", "material", "friction", "source",
         "source_kind", "feix", "notes", "density_g_cm3", "fill_fraction", "mesh"}
#: the ``mesh:`` mapping of a ``shape: mesh`` object
_MESH_KEYS = {"file", "unit_mm", "rpy_deg", "decomposition", "concavity"}
#: a mesh's bounding box may differ from the stated dimensions by this much [m] or fraction
MESH_DIM_TOL_M, MESH_DIM_TOL_FRAC = 1.0e-3, 0.02
#: convex decompositions of a non-convex mesh and their default concavity thresholds:
#: CoACD's ``threshold`` (Wei et al., SIGGRAPH 2022; what DexGraspNet and BODex use) and
#: PyBullet's V-HACD ``concavity`` (faster, looser)
DECOMPOSITIONS = {"coacd": 0.05, "vhacd": 0.0025}
_REQUIRED = ("category", "shape", "dimensions", "mass_g", "material", "friction", "source",
             "source_kind", "feix")
_NAME_RE = re.compile(r"^[a-z][a-z0-9]*(_[a-z0-9]+)*$")


@dataclass(frozen=True)
class ShapeDef:
    """A shape: required/optional dimension names (without ``_mm``), the bounding-box extents
    ``(x, y, z)`` [m] they imply, a one-line description of the model, and a consistency rule
    (returns an error message or ``None``)."""

    fields: tuple[str, ...]
    extents: Callable[[Mapping[str, float]], tuple[float, float, float]]
    model: str
    optional: tuple[str, ...] = ()
    rule: Callable[[Mapping[str, float]], str | None] | None = None


def _need(ok: bool, msg: str) -> str | None:
    return None if ok else msg


def _sh(fields, extents, model, optional="", rule=None) -> ShapeDef:
    return ShapeDef(tuple(fields.split()), extents, model, tuple(optional.split()), rule)


_COS30 = math.cos(math.pi / 6)
SHAPES: dict[str, ShapeDef] = {
    "box": _sh("length width height", lambda d: (d["length"], d["width"], d["height"]),
               "one convex prism, vertical edges rounded by corner_radius", "corner_radius",
               lambda d: _need(2 * d.get("corner_radius", 0) < min(d["length"], d["width"]),
                               "2 corner_radius must be < length and width")),
    "card": _sh("length width thickness corner_radius",
                lambda d: (d["length"], d["width"], d["thickness"]),
                "one convex rounded-rectangle plate",
                rule=lambda d: _need(2 * d["corner_radius"] < d["width"],
                                     "2 corner_radius must be < width")),
    "cylinder": _sh("diameter height", lambda d: (d["diameter"],) * 2 + (d["height"],),
                    "one convex 48-sided cylinder"),
    "disc": _sh("diameter thickness", lambda d: (d["diameter"],) * 2 + (d["thickness"],),
                "one convex 48-sided disc"),
    "sphere": _sh("diameter", lambda d: (d["diameter"],) * 3, "one icosphere (subdivision 3)"),
    "ellipsoid": _sh("length width height", lambda d: (d["length"], d["width"], d["height"]),
                     "one scaled icosphere (subdivision 3)"),
    "dome": _sh("length width height", lambda d: (d["length"], d["width"], d["height"]),
                "upper half of an ellipsoid (semi-axes length/2, width/2, height), flat base"),
    "capsule": _sh("diameter length", lambda d: (d["diameter"],) * 2 + (d["length"],),
                   "one convex capsule (hull of two icospheres)",
                   rule=lambda d: _need(d["length"] > d["diameter"], "length must be > diameter")),
    "curved_capsule": _sh("diameter length bow",
                          lambda d: (d["diameter"] + d["bow"], d["diameter"], d["length"]),
                          "tube swept along a circular arc (bow = sagitta of the centre line) "
                          "in 12 mitred convex segments plus two hemispherical caps",
                          rule=lambda d: _need(d["length"] > d["diameter"] + d["bow"],
                                               "length must be > diameter + bow")),
    "torus": _sh("outer_diameter inner_diameter",
                 lambda d: (d["outer_diameter"],) * 2 +
                 ((d["outer_diameter"] - d["inner_diameter"]) / 2,),
                 "circular-section ring in the xy plane, 24 mitred convex segments",
                 rule=lambda d: _need(d["inner_diameter"] < d["outer_diameter"],
                                      "inner_diameter must be < outer_diameter")),
    "annulus": _sh("outer_diameter inner_diameter height",
                   lambda d: (d["outer_diameter"],) * 2 + (d["height"],),
                   "rectangular-section ring (hollow cylinder), 32 convex sectors",
                   rule=lambda d: _need(d["inner_diameter"] < d["outer_diameter"],
                                        "inner_diameter must be < outer_diameter")),
    "hex_nut": _sh("across_flats height hole_diameter",
                   lambda d: (d["across_flats"] / _COS30, d["across_flats"], d["height"]),
                   "hexagonal prism with a round (12-sided) hole, 12 convex sectors; threads "
                   "not modelled",
                   rule=lambda d: _need(d["hole_diameter"] < d["across_flats"],
                                        "hole_diameter must be < across_flats")),
    "cup": _sh("top_diameter bottom_diameter height wall",
               lambda d: (d["top_diameter"],) * 2 + (d["height"],),
               "open-topped tapered container: bottom disc + 32 convex wall sectors",
               rule=lambda d: _need(d["bottom_diameter"] <= d["top_diameter"] and
                                    2 * d["wall"] < d["bottom_diameter"] and
                                    d["wall"] < d["height"],
                                    "need bottom_diameter <= top_diameter, 2 wall < "
                                    "bottom_diameter, wall < height")),
    "mug": _sh("diameter height wall handle_reach handle_height handle_thickness",
               lambda d: (d["diameter"] + d["handle_reach"], d["diameter"], d["height"]),
               "open cylindrical container (bottom disc + 32 wall sectors) with a handle "
               "swept as a round tube along a half ellipse in 10 mitred convex segments",
               rule=lambda d: _need(d["handle_height"] <= d["height"] and
                                    d["handle_thickness"] < d["handle_reach"] and
                                    2 * d["wall"] < d["diameter"],
                                    "need handle_height <= height, handle_thickness < "
                                    "handle_reach, 2 wall < diameter")),
    "bottle": _sh("diameter height neck_diameter neck_length shoulder",
                  lambda d: (d["diameter"],) * 2 + (d["height"],),
                  "two convex parts: body with conical shoulder, cylindrical neck (with cap)",
                  rule=lambda d: _need(d["neck_diameter"] < d["diameter"] and
                                       d["neck_length"] + d["shoulder"] < d["height"],
                                       "need neck_diameter < diameter, neck_length + "
                                       "shoulder < height")),
    "pen": _sh("diameter length tip_length tip_diameter",
               lambda d: (d["diameter"],) * 2 + (d["length"],),
               "one convex part: cylinder ending in a conical tip",
               rule=lambda d: _need(d["tip_length"] < d["length"] and
                                    d["tip_diameter"] <= d["diameter"],
                                    "need tip_length < length, tip_diameter <= diameter")),
    "bulb": _sh("globe_diameter length base_diameter base_length",
                lambda d: (d["globe_diameter"],) * 2 + (d["length"],),
                "two convex parts: screw base cylinder; globe and neck as one hull",
                rule=lambda d: _need(d["base_length"] + d["globe_diameter"] <= d["length"] and
                                     d["base_diameter"] < d["globe_diameter"],
                                     "need base_length + globe_diameter <= length, "
                                     "base_diameter < globe_diameter")),
    "scissors": _sh("length blade_length blade_width thickness ring_outer_diameter "
                    "ring_inner_diameter",
                    lambda d: (max(2 * d["ring_outer_diameter"], d["blade_width"]),
                               max(2 * d["thickness"],
                                   (d["ring_outer_diameter"] - d["ring_inner_diameter"]) / 2),
                               d["length"]),
                    "closed scissors: two tapered flat blades stacked in y, two shanks, two "
                    "round-section ring handles (16 mitred segments each) side by side",
                    rule=lambda d: _need(d["blade_length"] + d["ring_outer_diameter"] <
                                         d["length"] and
                                         d["ring_inner_diameter"] < d["ring_outer_diameter"],
                                         "need blade_length + ring_outer_diameter < length, "
                                         "ring_inner_diameter < ring_outer_diameter")),
    "key": _sh("length bow_diameter blade_width thickness",
               lambda d: (max(d["bow_diameter"], d["blade_width"]), d["thickness"], d["length"]),
               "flat key: round bow (disc, ring hole not modelled) + rectangular blade (cuts "
               "not modelled)",
               rule=lambda d: _need(d["bow_diameter"] < d["length"], "bow_diameter < length")),
    "hammer": _sh("length handle_diameter head_length head_width head_height",
                  lambda d: (max(d["head_length"], d["handle_diameter"]),
                             max(d["head_width"], d["handle_diameter"]), d["length"]),
                  "round handle along z + box head across x at the top (claw not modelled)",
                  rule=lambda d: _need(d["head_height"] < d["length"], "head_height < length")),
    "screwdriver": _sh("length handle_diameter handle_length shaft_diameter",
                       lambda d: (d["handle_diameter"],) * 2 + (d["length"],),
                       "round handle + round shaft (tip not modelled), two convex parts",
                       rule=lambda d: _need(d["handle_length"] < d["length"] and
                                            d["shaft_diameter"] < d["handle_diameter"],
                                            "need handle_length < length, shaft_diameter < "
                                            "handle_diameter")),
    "pliers": _sh("length head_length head_width thickness handle_spread handle_width",
                  lambda d: (max(d["head_width"], d["handle_spread"]), d["thickness"],
                             d["length"]),
                  "closed pliers: tapered jaw block + two straight handles splaying to "
                  "handle_spread, three convex parts",
                  rule=lambda d: _need(d["head_length"] < d["length"] and
                                       2 * d["handle_width"] <= d["handle_spread"],
                                       "need head_length < length, 2 handle_width <= "
                                       "handle_spread")),
    "wrench": _sh("length head_diameter thickness shank_width ring_inner_diameter",
                  lambda d: (d["head_diameter"], d["thickness"], d["length"]),
                  "combination spanner: flat shank, closed ring end (24 sectors), open end as "
                  "a ring with a 120 degree gap; flat in xz",
                  rule=lambda d: _need(d["ring_inner_diameter"] < d["head_diameter"] and
                                       d["shank_width"] < d["head_diameter"] and
                                       2 * d["head_diameter"] < d["length"],
                                       "need ring_inner_diameter, shank_width < head_diameter "
                                       "and 2 head_diameter < length")),
}
_UTENSIL = ("length head_length head_width head_thickness handle_width handle_thickness")
for _name, _head in (("spoon", "an ellipsoidal bowl (modelled solid)"), ("fork", "a flat "
                     "box head (tines as a solid plate)"), ("knife", "a flat box blade"),
                     ("toothbrush", "a box head including the bristle tuft")):
    SHAPES[_name] = _sh(_UTENSIL, lambda d: (max(d["head_width"], d["handle_width"]),
                                             max(d["head_thickness"], d["handle_thickness"]),
                                             d["length"]),
                        f"flat box handle along z + {_head}",
                        rule=lambda d: _need(d["head_length"] < d["length"],
                                             "head_length must be < length"))
del _name, _head
SHAPES["mesh"] = _sh("length width height", lambda d: (d["length"], d["width"], d["height"]),
                     "a mesh file (`mesh.file` in the object's folder) scaled by `mesh.unit_mm` "
                     "and centred on its bounding box; one convex part if it is convex, else "
                     "the convex parts of its CoACD (or V-HACD) decomposition")


@dataclass(frozen=True)
class ObjectSpec:
    """One catalog object. SI units: ``dims`` [m] keyed by the YAML name without ``_mm``;
    ``mass_kg`` [kg]; ``density_kg_m3`` and ``fill_fraction`` only for 3D-printed objects
    (their mass is solid volume x density x fill). ``friction`` is a Coulomb coefficient that
    the shared world friction model may override."""

    name: str
    category: str
    shape: str
    dims: Mapping[str, float]
    mass_kg: float
    material: str
    friction: float
    source: str
    source_kind: str
    feix: tuple[int, ...]
    notes: str = ""
    density_kg_m3: float | None = None
    fill_fraction: float | None = None
    #: ``shape: mesh`` only: the source mesh file (absolute path), its length unit [m], the
    #: rotation from the file's axes to the object's (roll-pitch-yaw about the fixed x, y, z
    #: axes, ``R = Rz(yaw) Ry(pitch) Rx(roll)``, [rad]), the convex decomposition
    #: (:data:`DECOMPOSITIONS`) and its concavity threshold
    mesh_path: str | None = None
    mesh_unit_m: float | None = None
    mesh_rpy_rad: tuple[float, float, float] | None = None
    mesh_decomposition: str | None = None
    mesh_concavity: float | None = None

    def __hash__(self) -> int:  # dims is a read-only mapping; the name identifies the object
        return hash((self.name, self.shape, self.mass_kg))

    @property
    def extents_m(self) -> tuple[float, float, float]:
        """Bounding-box size ``(x, y, z)`` [m] implied by the dimensions."""
        return tuple(float(v) for v in SHAPES[self.shape].extents(self.dims))

    @property
    def dims_mm(self) -> dict[str, float]:
        """Dimensions as written in the YAML (``*_mm`` keys, millimetres)."""
        return {f"{k}_mm": round(v * 1e3, 6) for k, v in self.dims.items()}

    @property
    def folder(self) -> Path:
        return objects_dir() / self.name


def objects_dir() -> Path:
    """The repository's ``objects/`` folder, or ``$DEXGRASP_OBJECTS`` if set."""
    env = os.environ.get("DEXGRASP_OBJECTS")
    return Path(env) if env else Path(__file__).resolve().parents[2] / "objects"


def catalog_path() -> Path:
    return objects_dir() / "catalog.yaml"


def _num(doc: Located, path: tuple, v, lo: float = 0.0) -> float:
    if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
        raise doc.error(path, f"must be a number, got {v!r}")
    if v <= lo:
        raise doc.error(path, f"must be > {lo:g}, got {v!r}")
    return float(v)


def _parse(doc: Located, i: int, e) -> ObjectSpec:
    p = ("objects", i)
    if not isinstance(e, dict):
        raise doc.error(p, "each object must be a mapping")
    name = e.get("name")
    if not isinstance(name, str) or not _NAME_RE.match(name):
        raise doc.error(p + ("name",), f"must be a snake_case name, got {name!r}")
    for k in e:
        if k not in _KEYS:
            raise doc.error(p + (k,), f"unknown field; valid: {', '.join(sorted(_KEYS))}")
    for k in _REQUIRED:
        if k not in e or e[k] in (None, ""):
            raise doc.error(p + (k,), f"object '{name}' lacks required field '{k}'")
    for k, valid in (("category", CATEGORIES), ("shape", tuple(SHAPES)),
                     ("source_kind", SOURCE_KINDS)):
        if e[k] not in valid:
            raise doc.error(p + (k,), f"unknown {k} '{e[k]}'; valid: {', '.join(valid)}")
    for k in ("source", "material"):
        if not isinstance(e[k], str) or len(e[k].strip()) < (12 if k == "source" else 2):
            raise doc.error(p + (k,), f"must name the real-world {k}, got {e[k]!r}")
    shape, dmm = SHAPES[e["shape"]], e["dimensions"]
    if not isinstance(dmm, dict):
        raise doc.error(p + ("dimensions",), "must be a mapping of *_mm fields")
    dims = {}
    for k, v in dmm.items():
        base = k[:-3] if k.endswith("_mm") else None
        if base not in shape.fields + shape.optional:
            raise doc.error(p + ("dimensions", k), f"unknown dimension for shape "
                            f"'{e['shape']}'; valid: "
                            f"{', '.join(f + '_mm' for f in shape.fields + shape.optional)}")
        dims[base] = _num(doc, p + ("dimensions", k), v) * 1e-3
    for f in shape.fields:
        if f not in dims:
            raise doc.error(p + ("dimensions",), f"shape '{e['shape']}' needs {f}_mm")
    if shape.rule and (msg := shape.rule(dims)):
        raise doc.error(p + ("dimensions",), msg)
    feix = e["feix"]
    if not isinstance(feix, list) or not feix or any(
            isinstance(g, bool) or not isinstance(g, int) or g not in FEIX_GRASPS for g in feix):
        raise doc.error(p + ("feix",), "must be a non-empty list of Feix numbers 1..33")
    mesh = _parse_mesh(doc, p, e, name, dims)
    printed = [k for k in ("density_g_cm3", "fill_fraction") if k in e]
    if len(printed) == 1:
        raise doc.error(p + (printed[0],), "density_g_cm3 and fill_fraction go together")
    fill = _num(doc, p + ("fill_fraction",), e["fill_fraction"]) if printed else None
    if fill is not None and fill > 1:
        raise doc.error(p + ("fill_fraction",), "must be <= 1")
    return ObjectSpec(
        name=name, category=e["category"], shape=e["shape"], dims=MappingProxyType(dims),
        mass_kg=_num(doc, p + ("mass_g",), e["mass_g"]) * 1e-3, material=e["material"],
        friction=_num(doc, p + ("friction",), e["friction"]), source=e["source"].strip(),
        source_kind=e["source_kind"], feix=tuple(sorted(set(feix))),
        notes=str(e.get("notes", "") or "").strip(),
        density_kg_m3=_num(doc, p + ("density_g_cm3",), e["density_g_cm3"]) * 1e3
        if printed else None, fill_fraction=fill, **mesh)


def load_mesh_file(path: str | Path):
    """A mesh file (any format trimesh reads: STL, OBJ, PLY, OFF, GLB...) as one
    ``trimesh.Trimesh`` in the file's own units; :class:`SpecError` naming the file if it
    cannot be read or holds no triangles."""
    p = Path(path)
    try:
        return _load_mesh(str(p.resolve()), p.stat().st_mtime).copy()
    except OSError as exc:
        raise SpecError(f"cannot read mesh: {exc.strerror}", file=str(p)) from None


@lru_cache(maxsize=16)
def _load_mesh(path: str, mtime: float):
    import trimesh
    try:
        m = trimesh.load(path, force="mesh")
    except Exception as exc:  # noqa: BLE001 - trimesh raises many kinds on a bad file
        raise SpecError(f"cannot read mesh: {exc}", file=path) from None
    if not isinstance(m, trimesh.Trimesh) or len(m.faces) == 0:
        raise SpecError("the file holds no triangles", file=path)
    return m


def _parse_mesh(doc: Located, p: tuple, e: dict, name: str, dims: dict) -> dict:
    """The ``mesh:`` mapping of a ``shape: mesh`` entry, its file checked against the stated
    dimensions; ``{}`` for the other shapes."""
    if e["shape"] != "mesh":
        if "mesh" in e:
            raise doc.error(p + ("mesh",), "only a 'shape: mesh' object takes a mesh file")
        return {}
    m = e.get("mesh")
    if not isinstance(m, dict) or "file" not in m:
        raise doc.error(p + ("mesh",), "shape 'mesh' needs 'mesh: {file: NAME, unit_mm: U}'")
    for k in m:
        if k not in _MESH_KEYS:
            raise doc.error(p + ("mesh", k),
                            f"unknown field; valid: {', '.join(sorted(_MESH_KEYS))}")
    f = m["file"]
    if not isinstance(f, str) or not f or Path(f).name != f:
        raise doc.error(p + ("mesh", "file"), f"must be a file name in objects/{name}/, got {f!r}")
    unit = _num(doc, p + ("mesh", "unit_mm"), m.get("unit_mm", 1.0)) * 1e-3
    rpy = m.get("rpy_deg", [0.0, 0.0, 0.0])
    if not isinstance(rpy, list) or len(rpy) != 3 or any(
            isinstance(a, bool) or not isinstance(a, (int, float)) or not math.isfinite(a)
            for a in rpy):
        raise doc.error(p + ("mesh", "rpy_deg"), f"must be [roll, pitch, yaw] in degrees, got "
                        f"{rpy!r}")
    rpy = tuple(math.radians(a) for a in rpy)
    method = m.get("decomposition", "coacd")
    if method not in DECOMPOSITIONS:
        raise doc.error(p + ("mesh", "decomposition"), f"unknown decomposition {method!r}; "
                        f"valid: {', '.join(DECOMPOSITIONS)}")
    conc = _num(doc, p + ("mesh", "concavity"), m.get("concavity", DECOMPOSITIONS[method]))
    if conc > 1:
        raise doc.error(p + ("mesh", "concavity"), "must be <= 1")
    path = Path(doc.file).resolve().parent / name / f
    if not path.is_file():
        raise doc.error(p + ("mesh", "file"), f"no file {path}")
    try:
        mesh = load_mesh_file(path)
    except SpecError as exc:
        raise doc.error(p + ("mesh", "file"), f"{path}: {exc.message}") from None
    ext = mesh_extents_m(mesh, unit, rpy)
    want = [dims["length"], dims["width"], dims["height"]]
    if any(abs(a - b) > max(MESH_DIM_TOL_M, MESH_DIM_TOL_FRAC * b) for a, b in zip(ext, want,
                                                                                strict=True)):
        got = " x ".join(f"{v * 1e3:.1f}" for v in ext)
        raise doc.error(p + ("dimensions",), f"the mesh measures {got} mm (x y z) at unit_mm "
                        f"{unit * 1e3:g} and rpy_deg "
                        f"{[round(math.degrees(a), 3) for a in rpy]}; length_mm, width_mm, "
                        f"height_mm must match it within 1 mm or 2 %")
    return {"mesh_path": str(path), "mesh_unit_m": unit, "mesh_rpy_rad": rpy,
            "mesh_decomposition": method, "mesh_concavity": conc}



def mesh_extents_m(mesh, unit_m: float, rpy_rad=(0.0, 0.0, 0.0)) -> np.ndarray:
    """Bounding-box size ``(x, y, z)`` [m] of a mesh in file units once turned by ``rpy_rad``
    (URDF roll-pitch-yaw) and scaled by ``unit_m``: what a ``shape: mesh`` entry's
    ``dimensions`` must state."""
    from dexgrasp.kinematics.chain import rpy_to_matrix
    return np.ptp(np.asarray(mesh.vertices) @ rpy_to_matrix(rpy_rad).T, axis=0) * unit_m


@lru_cache(maxsize=8)
def _load(path: str, mtime: float) -> dict[str, ObjectSpec]:
    doc = load_yaml(path)
    if not isinstance(doc.data, dict) or not isinstance(doc.data.get("objects"), list):
        raise doc.error((), "the catalog must have a top-level 'objects:' list")
    out: dict[str, ObjectSpec] = {}
    for i, e in enumerate(doc.data["objects"]):
        spec = _parse(doc, i, e)
        if spec.name in out:
            raise doc.error(("objects", i, "name"), f"duplicate object name '{spec.name}'")
        out[spec.name] = spec
    root = Path(path).parent
    for d in sorted(q for q in root.iterdir() if q.is_dir() and not q.name.startswith(".")):
        urdfs = [u.stem for u in d.glob("*.urdf")]
        if d.name not in out:
            raise SpecError(f"folder '{d.name}/' has no catalog entry (name/folder mismatch)",
                            file=path)
        if urdfs and urdfs != [d.name]:
            raise SpecError(f"folder '{d.name}/' holds {urdfs[0]}.urdf; expected "
                            f"{d.name}.urdf (name/folder mismatch)", file=path)
    return out


def load_catalog(path: str | Path | None = None) -> dict[str, ObjectSpec]:
    """Load and validate a catalog (default :func:`catalog_path`): ``{name: ObjectSpec}`` in
    file order. Object folders next to the catalog must each match an entry."""
    p = Path(path) if path is not None else catalog_path()
    try:
        mtime = p.stat().st_mtime
    except OSError as exc:
        raise SpecError(f"cannot read file: {exc.strerror}", file=str(p)) from None
    return dict(_load(str(p.resolve()), mtime))


def list_objects(category: str | None = None) -> list[str]:
    """Names of the catalog's objects in file order, optionally of one ``category``."""
    if category is not None and category not in CATEGORIES:
        raise UnknownNameError("object category", category, CATEGORIES)
    return [n for n, s in load_catalog().items() if category in (None, s.category)]


def object_urdf(name: str) -> Path:
    """Path of the generated URDF of object ``name`` (run ``python -m
    dexgrasp.objects.generate`` if it is missing)."""
    cat = load_catalog()
    if name not in cat:
        raise UnknownNameError("object", name, list(cat))
    path = objects_dir() / name / f"{name}.urdf"
    if not path.is_file():
        raise FileNotFoundError(f"{path} is missing; run: python -m dexgrasp.objects.generate")
    return path
