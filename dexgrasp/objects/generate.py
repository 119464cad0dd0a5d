"""Build every catalog object's meshes, URDF, README and metadata from ``objects/catalog.yaml``.

Deterministic (fixed section counts, no randomness). Each object is a list of convex parts
built with trimesh; ``visual.obj`` is their concatenation, ``collision.obj`` (one part) or
``collision_<i>.obj`` (several) the parts themselves, so PyBullet's convex-hull-per-file
collision is exact. Mass properties come from the parts at uniform density scaled to the
catalog mass (parts only touch, except for small overlaps where a handle meets a body).

A ``shape: mesh`` object (a user's file, ``dexgrasp objects add``) is the file scaled to metres
and centred on its bounding box: ``visual.obj`` is that mesh; its collision parts are the mesh
itself when it is closed and convex, else the convex hulls of the parts of its decomposition
(``mesh.decomposition``: CoACD with seed 0, the default, or PyBullet's V-HACD; at the
catalog's ``mesh.concavity``; deterministic for an input, though another CPU may round
differently); its mass properties come from the mesh when it is closed, else from the parts.

``python -m dexgrasp.objects.generate [NAME ...] [--out DIR] [--check]``; ``--check``
regenerates into a temporary folder and exits 1 if the committed files differ.
"""

from __future__ import annotations

import argparse
import contextlib
import io
import json
import os
import re
import sys
import tempfile
from functools import cache, lru_cache
from pathlib import Path

import numpy as np
import trimesh

from dexgrasp.errors import InputError, UnknownNameError
from dexgrasp.objects.catalog import (
    FEIX_GRASPS,
    SHAPES,
    ObjectSpec,
    load_catalog,
    load_mesh_file,
    objects_dir,
)

__all__ = ["build_mesh_parts", "mesh_source", "generate_object", "generate_all",
           "refresh_table", "check_generated", "main"]

TABLE_BEGIN, TABLE_END = "<!-- BEGIN OBJECT TABLE -->", "<!-- END OBJECT TABLE -->"
_RGBA = [("pla", "0.20 0.45 0.85 1"), ("felt", "0.80 0.90 0.20 1"), ("rubber", "0.15 0.15 0.15 1"),
         ("steel", "0.70 0.72 0.75 1"), ("alumin", "0.78 0.80 0.82 1"),
         ("ceramic", "0.95 0.95 0.92 1"), ("paper", "0.85 0.78 0.62 1"),
         ("wood", "0.70 0.52 0.32 1"), ("glass", "0.85 0.92 0.95 1"), ("fruit", "0.85 0.25 0.15 1"),
         ("egg", "0.93 0.87 0.75 1")]
_FLOAT_ATOL, _FLOAT_RTOL = 2e-6, 1e-6

# ---- geometry: every part is the convex hull of a point set (fixed section counts) ----------
N_ROUND, N_SECTORS, N_TUBE, N_SECTION, ICO_SUB = 48, 32, 24, 12, 3
_STAND = np.array([[1, 0, 0, 0], [0, 0, -1, 0], [0, 1, 0, 0], [0, 0, 0, 1]], float)  # y -> z


def _hull(*pts) -> trimesh.Trimesh:
    return trimesh.convex.convex_hull(np.vstack(pts))


def _circle(r, z=0.0, n=N_ROUND, c=(0.0, 0.0)):
    a = 2 * np.pi * np.arange(n) / n
    return np.column_stack([c[0] + r * np.cos(a), c[1] + r * np.sin(a), np.full(n, float(z))])


def _lift(xy, z):
    xy = np.asarray(xy, float)
    return np.column_stack([xy, np.full(len(xy), float(z))])


def _prism(xy, z0, z1):
    return _hull(_lift(xy, z0), _lift(xy, z1))


def _rect(x0, x1, y0, y1):
    return np.array([[x0, y0], [x1, y0], [x1, y1], [x0, y1]], float)


def _box(x0, x1, y0, y1, z0, z1):
    return _prism(_rect(x0, x1, y0, y1), z0, z1)


def _rrect(length, width, rc, n=8):
    """Rounded rectangle (2-D points) centred on the origin; quarter arcs of n segments."""
    if rc <= 0:
        return _rect(-length / 2, length / 2, -width / 2, width / 2)
    arcs = []
    for q, (sx, sy) in enumerate(((1, 1), (-1, 1), (-1, -1), (1, -1))):
        a = np.pi / 2 * (q + np.arange(n + 1) / n)
        arcs.append(np.column_stack([sx * (length / 2 - rc) + rc * np.cos(a),
                                     sy * (width / 2 - rc) + rc * np.sin(a)]))
    return np.vstack(arcs)


def _cyl(r, z0, z1, n=N_ROUND, c=(0.0, 0.0)):
    return _hull(_circle(r, z0, n, c), _circle(r, z1, n, c))


@cache
def _ico(sub: int = ICO_SUB) -> np.ndarray:
    return np.asarray(trimesh.creation.icosphere(subdivisions=sub).vertices)


def _sectors(out0, in0, out1, in1, keep=None):
    """Convex wall sectors between an outer and an inner ring at two levels."""
    n = len(out0)
    return [_hull(out0[[j, k]], in0[[j, k]], out1[[j, k]], in1[[j, k]])
            for j in range(n) for k in ((j + 1) % n,) if keep is None or keep(j)]


def _annulus(ro, ri, z0, z1, n=N_SECTORS, keep=None, c=(0.0, 0.0)):
    return _sectors(_circle(ro, z0, n, c), _circle(ri, z0, n, c), _circle(ro, z1, n, c),
                    _circle(ri, z1, n, c), keep)


def _tube(path, r, b, closed=False, k=N_SECTION):
    """Round tube of radius r along a planar polyline (b: normal of its plane) as mitred
    convex segments that share their end sections (no gaps, no overlaps)."""
    P, b, m = np.asarray(path, float), np.asarray(b, float), len(path)
    phi = 2 * np.pi * np.arange(k) / k
    unit = lambda v: v / np.linalg.norm(v)  # noqa: E731
    secs = []
    for i in range(m):
        d_in = unit(P[i] - P[i - 1] if closed or i > 0 else P[1] - P[0])
        d_out = unit(P[(i + 1) % m] - P[i] if closed or i < m - 1 else P[-1] - P[-2])
        n = unit(d_in + d_out)
        u = unit(np.cross(b, n))
        s = r / float(n @ d_out)
        secs.append(P[i] + np.outer(r * np.cos(phi), b) + np.outer(s * np.sin(phi), u))
    return [_hull(secs[i], secs[(i + 1) % m]) for i in range(m if closed else m - 1)], secs


def _stand(parts):
    """Flat layout (length y, thickness z) -> object frame (length z, thickness y)."""
    for p in parts:
        p.apply_transform(_STAND)
    return parts


def _cup(rt, rb, h, w):
    rz = lambda z: rb + (rt - rb) * z / h  # noqa: E731
    ring = lambda r, z: _circle(r, z, N_SECTORS)  # noqa: E731
    return [_hull(ring(rb, 0), ring(rz(w), w))] + _sectors(
        ring(rz(w), w), ring(rz(w) - w, w), ring(rt, h), ring(rt - w, h))


def _b_curved_capsule(d):
    r, c, s = d["diameter"] / 2, d["length"] - d["diameter"], d["bow"]
    rho = (c * c / 4 + s * s) / (2 * s)
    th = np.linspace(-np.arcsin(c / (2 * rho)), np.arcsin(c / (2 * rho)), 13)
    path = np.column_stack([s - rho + rho * np.cos(th), 0 * th, c / 2 + rho * np.sin(th)])
    parts, secs = _tube(path, r, (0.0, 1.0, 0.0))
    v = _ico(2)
    for end, nxt, sec in ((path[0], path[1], secs[0]), (path[-1], path[-2], secs[-1])):
        t = (end - nxt) / np.linalg.norm(end - nxt)
        parts.append(_hull(sec, end + r * v[v @ t >= -1e-12]))
    return parts


def _b_mug(d):
    R, H, w, t = d["diameter"] / 2, d["height"], d["wall"], d["handle_thickness"]
    a, c = d["handle_reach"] + w / 2 - t / 2, (d["handle_height"] - t) / 2
    th = np.linspace(-np.pi / 2, np.pi / 2, 11)
    path = np.column_stack([R - w / 2 + a * np.cos(th), 0 * th, H / 2 + c * np.sin(th)])
    return _cup(R, R, H, w) + _tube(path, t / 2, (0.0, 1.0, 0.0))[0]


def _b_hex_nut(d):
    af, h, k = d["across_flats"], d["height"], np.arange(12)
    a, rad = np.pi / 6 * k, np.where(k % 2 == 0, d["across_flats"] / 2 / np.cos(np.pi / 6), af / 2)
    out = np.column_stack([rad * np.cos(a), rad * np.sin(a)])
    inn = d["hole_diameter"] / 2 * np.column_stack([np.cos(a), np.sin(a)])
    return _sectors(_lift(out, 0), _lift(inn, 0), _lift(out, h), _lift(inn, h))


def _b_scissors(d):
    L, bw, t = d["length"], d["blade_width"], d["thickness"]
    ro, ri = d["ring_outer_diameter"], d["ring_inner_diameter"]
    rc, r, y0, parts = (ro + ri) / 4, (ro - ri) / 4, L - d["blade_length"], []
    for sx, z0, z1 in ((1, 0.0, t), (-1, -t, 0.0)):
        cx, cy = sx * ro / 2, ro / 2
        parts += _tube(_circle(rc, 0, 16, (cx, cy)), r, (0.0, 0.0, 1.0), closed=True)[0]
        shank = [[cx - r, cy + rc], [cx + r, cy + rc], [0, y0], [sx * bw / 2, y0]]
        blade = [[-bw / 2, y0], [bw / 2, y0], [bw * 0.08, L], [-bw * 0.08, L]]
        parts += [_prism(shank, z0, z1), _prism(blade, z0, z1)]
    return _stand(parts)


def _b_pliers(d):
    L, y0, hw, t = d["length"], d["length"] - d["head_length"], d["head_width"], d["thickness"]
    sp, hwid = d["handle_spread"], d["handle_width"]
    parts = [_prism([[-hw / 2, y0], [hw / 2, y0], [hw / 4, L], [-hw / 4, L]], -t / 2, t / 2)]
    for sx in (1, -1):
        quad = [[0, y0], [sx * hw / 2, y0], [sx * sp / 2, 0], [sx * (sp / 2 - hwid), 0]]
        parts.append(_prism(quad, -t / 2, t / 2))
    return _stand(parts)


def _b_wrench(d):
    L, ro, ri, t, n = d["length"], d["head_diameter"] / 2, d["ring_inner_diameter"] / 2, \
        d["thickness"], 24
    mid = (ro + ri) / 2
    parts = _annulus(ro, ri, -t / 2, t / 2, n, c=(0.0, L - ro))
    parts += _annulus(ro, ri, -t / 2, t / 2, n, keep=lambda j: not 14 <= j <= 21, c=(0, ro / 2))
    sw = d["shank_width"] / 2
    return _stand(parts + [_box(-sw, sw, ro / 2 + mid, L - ro - mid, -0.4 * t, 0.4 * t)])


def _utensil(ellipsoid: bool):
    def build(d):
        L, hl, hw, ht = d["length"], d["head_length"], d["head_width"], d["head_thickness"]
        gw, gt = d["handle_width"] / 2, d["handle_thickness"] / 2
        if ellipsoid:
            head, top = _hull(_ico() * [hw / 2, ht / 2, hl / 2] + [0, 0, L - hl / 2]), L - 0.85 * hl
        else:
            head, top = _box(-hw / 2, hw / 2, -ht / 2, ht / 2, L - hl, L), L - hl
        return [_box(-gw, gw, -gt, gt, 0.0, top), head]
    return build


def _dome(a, b, h):
    lat, lon = np.linspace(0, np.pi / 2, 9)[:, None], 2 * np.pi * np.arange(32)[None, :] / 32
    return _hull(np.column_stack([(a * np.cos(lat) * np.cos(lon)).ravel(),
                                  (b * np.cos(lat) * np.sin(lon)).ravel(),
                                  (h * np.sin(lat) * np.ones_like(lon)).ravel()]))


_BUILDERS = {
    "box": lambda d: [_prism(_rrect(d["length"], d["width"], d.get("corner_radius", 0.0)),
                             0.0, d["height"])],
    "card": lambda d: [_prism(_rrect(d["length"], d["width"], d["corner_radius"]), 0.0,
                              d["thickness"])],
    "cylinder": lambda d: [_cyl(d["diameter"] / 2, 0.0, d["height"])],
    "disc": lambda d: [_cyl(d["diameter"] / 2, 0.0, d["thickness"])],
    "sphere": lambda d: [_hull(_ico() * d["diameter"] / 2)],
    "ellipsoid": lambda d: [_hull(_ico() * [d["length"] / 2, d["width"] / 2, d["height"] / 2])],
    "dome": lambda d: [_dome(d["length"] / 2, d["width"] / 2, d["height"])],
    "capsule": lambda d: [_hull(*(_ico() * d["diameter"] / 2 + [0, 0, z] for z in (
        d["diameter"] / 2, d["length"] - d["diameter"] / 2)))],
    "curved_capsule": _b_curved_capsule,
    "torus": lambda d: _tube(_circle((d["outer_diameter"] + d["inner_diameter"]) / 4, 0, N_TUBE),
                             (d["outer_diameter"] - d["inner_diameter"]) / 4, (0.0, 0.0, 1.0),
                             closed=True)[0],
    "annulus": lambda d: _annulus(d["outer_diameter"] / 2, d["inner_diameter"] / 2, 0.0,
                                  d["height"]),
    "hex_nut": _b_hex_nut,
    "cup": lambda d: _cup(d["top_diameter"] / 2, d["bottom_diameter"] / 2, d["height"], d["wall"]),
    "mug": _b_mug,
    "bottle": lambda d: [
        _hull(_circle(d["diameter"] / 2, 0.0),
              _circle(d["diameter"] / 2, d["height"] - d["neck_length"] - d["shoulder"]),
              _circle(d["neck_diameter"] / 2, d["height"] - d["neck_length"])),
        _cyl(d["neck_diameter"] / 2, d["height"] - d["neck_length"], d["height"])],
    "pen": lambda d: [_hull(_circle(d["diameter"] / 2, 0.0),
                            _circle(d["diameter"] / 2, d["length"] - d["tip_length"]),
                            _circle(d["tip_diameter"] / 2, d["length"]))],
    "bulb": lambda d: [_cyl(d["base_diameter"] / 2, 0.0, d["base_length"]),
                       _hull(_circle(d["base_diameter"] / 2, d["base_length"]),
                             _ico() * d["globe_diameter"] / 2
                             + [0, 0, d["length"] - d["globe_diameter"] / 2])],
    "scissors": _b_scissors,
    "key": lambda d: _stand([_cyl(d["bow_diameter"] / 2, -d["thickness"] / 2,
                                  d["thickness"] / 2, c=(0.0, d["bow_diameter"] / 2)),
                             _box(-d["blade_width"] / 2, d["blade_width"] / 2,
                                  0.95 * d["bow_diameter"], d["length"],
                                  -d["thickness"] / 2, d["thickness"] / 2)]),
    "hammer": lambda d: [_cyl(d["handle_diameter"] / 2, 0.0, d["length"] - d["head_height"]),
                         _box(-d["head_length"] / 2, d["head_length"] / 2, -d["head_width"] / 2,
                              d["head_width"] / 2, d["length"] - d["head_height"], d["length"])],
    "screwdriver": lambda d: [_cyl(d["handle_diameter"] / 2, 0.0, d["handle_length"]),
                              _cyl(d["shaft_diameter"] / 2, d["handle_length"], d["length"])],
    "pliers": _b_pliers,
    "wrench": _b_wrench,
    "spoon": _utensil(True), "fork": _utensil(False), "knife": _utensil(False),
    "toothbrush": _utensil(False),
    "mesh": None,                      # a mesh file: _mesh_parts
}
assert set(_BUILDERS) == set(SHAPES), "every catalog shape needs a builder"


def mesh_source(spec: ObjectSpec) -> trimesh.Trimesh:
    """A ``shape: mesh`` object's source mesh in the object's axes (turned by ``rpy_deg``),
    in metres, centred on its bounding box."""
    from dexgrasp.kinematics.chain import transform
    m = load_mesh_file(spec.mesh_path)
    if any(spec.mesh_rpy_rad or ()):
        m.apply_transform(transform(rpy=spec.mesh_rpy_rad))
    m.apply_scale(spec.mesh_unit_m)
    m.apply_translation(-(m.bounds[0] + m.bounds[1]) / 2)
    return m


@contextlib.contextmanager
def _quiet_fd(fd: int = 1):
    """Silence a C library's writes to file descriptor ``fd`` (V-HACD prints its progress)."""
    sys.stdout.flush()
    saved = os.dup(fd)
    try:
        with open(os.devnull, "w") as null:
            os.dup2(null.fileno(), fd)
        yield
    finally:
        os.dup2(saved, fd)
        os.close(saved)


def _obj_groups(text: str) -> list[np.ndarray]:
    """The vertex sets of an OBJ text's ``o`` groups (V-HACD writes one group per part)."""
    verts, groups, cur = [], [], None
    for ln in text.splitlines():
        if ln.startswith("o ") or cur is None and ln.startswith("v "):
            cur = []
            groups.append(cur)
        if ln.startswith("v "):
            verts.append([float(x) for x in ln.split()[1:4]])
            cur.append(len(verts) - 1)
    v = np.asarray(verts, float)
    return [v[g] for g in groups if len(g) >= 4]


@lru_cache(maxsize=8)
def _decompose(obj_text: str, method: str, concavity: float) -> tuple[np.ndarray, ...]:
    """The vertex sets [m] of the convex parts of the mesh in ``obj_text`` (memoised: a
    regeneration in the same process, as ``--check`` does, reuses them; both methods are
    deterministic, CoACD with its seed fixed at 0)."""
    if method == "coacd":
        import coacd
        m = _obj_mesh(obj_text)
        coacd.set_log_level("error")
        with _quiet_fd():
            res = coacd.run_coacd(coacd.Mesh(np.asarray(m.vertices), np.asarray(m.faces)),
                                  threshold=concavity, seed=0)
        return tuple(np.asarray(v, float) for v, _ in res if len(v) >= 4)
    import pybullet as pb
    with tempfile.TemporaryDirectory(prefix="dexgrasp-vhacd-") as tmp:
        src, out = Path(tmp) / "in.obj", Path(tmp) / "out.obj"
        src.write_text(obj_text)
        with _quiet_fd():
            pb.vhacd(str(src), str(out), str(Path(tmp) / "log.txt"), resolution=100000,
                     concavity=concavity, maxNumVerticesPerCH=64)
        return tuple(_obj_groups(out.read_text())) if out.is_file() else ()


def _mesh_parts(spec: ObjectSpec, m: trimesh.Trimesh) -> list[trimesh.Trimesh]:
    """The convex parts of a mesh object whose :func:`mesh_source` is ``m``: the mesh itself
    when it is a closed convex surface, else the hulls of the parts of its decomposition
    (CoACD, or PyBullet's V-HACD in voxel mode at resolution 1e5), at the catalog's concavity
    threshold."""
    if m.is_watertight and m.is_convex:
        return [m]
    groups = _decompose(_obj_text([m], "source"), spec.mesh_decomposition,
                        float(spec.mesh_concavity))
    parts = []
    for g in groups:
        try:
            h = trimesh.convex.convex_hull(g)
        except Exception:  # noqa: BLE001 - qhull rejects a flat or degenerate group
            continue
        if h.volume > 0:
            parts.append(h)
    if not parts:
        raise InputError(f"{spec.mesh_path}: the convex decomposition gave no solid part")
    return parts


def build_mesh_parts(spec: ObjectSpec) -> list[trimesh.Trimesh]:
    """The object's convex parts [m], translated so the bounding-box centre is the origin."""
    if spec.shape == "mesh":       # already centred on the source's box
        return _mesh_parts(spec, mesh_source(spec))
    parts = _BUILDERS[spec.shape](dict(spec.dims))
    lo = np.min([p.bounds[0] for p in parts], axis=0)
    hi = np.max([p.bounds[1] for p in parts], axis=0)
    shift = -(lo + hi) / 2
    for p in parts:
        p.apply_translation(shift)
    return parts


def _fmt(x: float) -> str:
    s = f"{x:.6f}"
    return "0.000000" if s == "-0.000000" else s


def _obj_text(meshes: list[trimesh.Trimesh], name: str) -> str:
    out, base = [f"# {name}: generated by dexgrasp.objects.generate, units m\n"], 1
    for i, m in enumerate(meshes):
        out.append(f"o {name}_{i}\n" if len(meshes) > 1 else f"o {name}\n")
        out.extend(f"v {_fmt(a)} {_fmt(b)} {_fmt(c)}\n" for a, b, c in m.vertices)
        out.extend(f"f {a + base} {b + base} {c + base}\n" for a, b, c in m.faces)
        base += len(m.vertices)
    return "".join(out)


def _mass_properties(parts, mass: float):
    """Volume [m^3], centre of mass [m] and inertia about it [kg m^2] (object axes)."""
    vols = np.array([p.volume for p in parts])
    coms = np.array([p.center_mass for p in parts])
    vol = float(vols.sum())
    com = (vols[:, None] * coms).sum(axis=0) / vol
    inertia = np.zeros((3, 3))
    for v, c, p in zip(vols, coms, parts, strict=True):
        d = c - com
        inertia += p.moment_inertia + v * (d @ d * np.eye(3) - np.outer(d, d))
    return vol, com, inertia * (mass / vol)


def _principal(inertia: np.ndarray):
    """Principal moments and URDF rpy of the principal axes (identity if already diagonal)."""
    off = inertia - np.diag(np.diag(inertia))
    if np.abs(off).max() <= 1e-6 * np.abs(inertia).max():  # symmetric up to discretisation
        return np.diag(inertia), (0.0, 0.0, 0.0)
    w, R = np.linalg.eigh(inertia)
    order = np.argsort(-np.abs(R), axis=0)[0]          # the object axis each column is nearest
    if len(set(order)) == 3:
        perm = np.argsort(order)
        w, R = w[perm], R[:, perm]
    R = R * np.sign(np.diag(R) + 1e-300)
    if np.linalg.det(R) < 0:
        R[:, 2] *= -1
    rpy = (np.arctan2(R[2, 1], R[2, 2]), -np.arcsin(np.clip(R[2, 0], -1, 1)),
           np.arctan2(R[1, 0], R[0, 0]))
    return w, tuple(float(a) if abs(a) > 1e-12 else 0.0 for a in rpy)


def _rgba(material: str) -> str:
    m = material.lower()
    return next((c for k, c in _RGBA if k in m), "0.60 0.60 0.60 1")


def _urdf(spec: ObjectSpec, com, inertia, ncoll: int) -> str:
    w, rpy = _principal(inertia)
    files = ["collision.obj"] if ncoll == 1 else [f"collision_{i}.obj" for i in range(ncoll)]
    coll = "".join(f'    <collision>\n      <origin xyz="0 0 0" rpy="0 0 0"/>\n      <geometry>'
                   f'<mesh filename="{f}"/></geometry>\n    </collision>\n' for f in files)
    xyz = " ".join(_fmt(c) for c in com)
    return (f'<?xml version="1.0"?>\n<!-- generated by dexgrasp.objects.generate from '
            f'objects/catalog.yaml; do not edit -->\n<robot name="{spec.name}">\n'
            f'  <link name="{spec.name}">\n    <contact>\n'
            f'      <lateral_friction value="{spec.friction:g}"/>\n    </contact>\n'
            f'    <inertial>\n      <origin xyz="{xyz}" rpy="{" ".join(f"{a:.9g}" for a in rpy)}"/>'
            f'\n      <mass value="{spec.mass_kg:.9g}"/>\n'
            f'      <inertia ixx="{w[0]:.9g}" ixy="0" ixz="0" iyy="{w[1]:.9g}" iyz="0" '
            f'izz="{w[2]:.9g}"/>\n    </inertial>\n'
            f'    <visual>\n      <origin xyz="0 0 0" rpy="0 0 0"/>\n      <geometry>'
            f'<mesh filename="visual.obj"/></geometry>\n      <material name="{spec.name}">'
            f'<color rgba="{_rgba(spec.material)}"/></material>\n    </visual>\n'
            f'{coll}  </link>\n</robot>\n')


def _meta(spec: ObjectSpec, visual, vol, com, inertia, ncoll) -> dict:
    mm = lambda a: [round(float(x) * 1e3, 4) + 0.0 for x in a]  # noqa: E731
    big = np.abs(inertia).max()
    return {"name": spec.name, "category": spec.category, "shape": spec.shape,
            "dimensions_mm": spec.dims_mm, "mass_g": round(spec.mass_kg * 1e3, 6),
            "material": spec.material, "friction": spec.friction,
            "bounding_box_mm": {"min": mm(visual.bounds[0]), "max": mm(visual.bounds[1]),
                                "extents": mm(visual.extents)},
            "volume_cm3": round(vol * 1e6, 4), "center_of_mass_mm": mm(com),
            "inertia_g_mm2": [[float(f"{x * 1e9:.6g}") if abs(x) > 1e-6 * big else 0.0
                               for x in row] for row in inertia],
            "collision_parts": ncoll, "visual_vertices": len(visual.vertices),
            "visual_faces": len(visual.faces), "feix": list(spec.feix)}


def _readme(spec: ObjectSpec, meta: dict) -> str:
    dims = "\n".join(f"| {k} | {v:g} |" for k, v in spec.dims_mm.items())
    feix = ", ".join(f"{g} {FEIX_GRASPS[g].replace('_', ' ')}" for g in spec.feix)
    printed = (f"\nMass = solid volume x {spec.density_kg_m3 / 1e3:g} g/cm^3 x fill "
               f"{spec.fill_fraction:g} (3D print).\n" if spec.density_kg_m3 else "")
    ext = " x ".join(f"{v:g}" for v in meta["bounding_box_mm"]["extents"])
    files = "collision.obj" if meta["collision_parts"] == 1 else \
        f"collision_0.obj .. collision_{meta['collision_parts'] - 1}.obj"
    return (f"# {spec.name}\n\n{spec.category.replace('_', ' ')}, shape `{spec.shape}`: "
            f"{SHAPES[spec.shape].model}.\n\n| dimension | value |\n|---|---|\n{dims}\n"
            f"| mass_g | {spec.mass_kg * 1e3:g} |\n\n"
            f"- Material: {spec.material} (friction coefficient {spec.friction:g}; assumed, and "
            f"the simulated world may apply its own shared friction model instead)\n"
            f"- Source ({spec.source_kind}): {spec.source}\n- Feix grasp types: {feix}\n"
            + (f"- Notes: {spec.notes}\n" if spec.notes else "") + printed +
            (f"- Mesh source: `{Path(spec.mesh_path).name}` (1 file unit = "
             f"{spec.mesh_unit_m * 1e3:g} mm; turned by rpy "
             f"{[round(float(np.degrees(a)), 3) + 0.0 for a in spec.mesh_rpy_rad]} deg); "
             f"convex parts by {spec.mesh_decomposition}, "
             f"concavity threshold {spec.mesh_concavity:g}\n"
             if spec.mesh_path else "") +
            f"\nMesh: bounding box {ext} mm, volume {meta['volume_cm3']:g} cm^3, "
            f"{meta['visual_vertices']} visual vertices, {meta['collision_parts']} convex "
            f"collision part(s) ({files}).\nFrame: origin at the bounding-box centre (see "
            f"../README.md).\n\nGenerated by `python -m dexgrasp.objects.generate` from "
            f"`objects/catalog.yaml`; do not edit by hand.\n")


def generate_object(spec: ObjectSpec, out_dir: Path) -> Path:
    """Write one object's folder ``out_dir/<name>/``; returns the folder."""
    if spec.shape == "mesh":
        visual = mesh_source(spec)
        parts = _mesh_parts(spec, visual)
        closed = visual.is_watertight and visual.is_volume    # else the parts give the mass
        vol, com, inertia = _mass_properties([visual] if closed else parts, spec.mass_kg)
    else:
        parts = build_mesh_parts(spec)
        visual = trimesh.util.concatenate(parts)
        vol, com, inertia = _mass_properties(parts, spec.mass_kg)
    folder = Path(out_dir) / spec.name
    folder.mkdir(parents=True, exist_ok=True)
    for old in folder.glob("collision*.obj"):
        old.unlink()
    (folder / "visual.obj").write_text(_obj_text([visual], spec.name))
    names = ["collision.obj"] if len(parts) == 1 else \
        [f"collision_{i}.obj" for i in range(len(parts))]
    for n, p in zip(names, parts, strict=True):
        (folder / n).write_text(_obj_text([p], spec.name))
    (folder / f"{spec.name}.urdf").write_text(_urdf(spec, com, inertia, len(parts)))
    meta = _meta(spec, visual, vol, com, inertia, len(parts))
    text = re.sub(r"\[\s+([^\[\]]*?)\s+\]", lambda m: "[" + " ".join(m.group(1).split()) + "]",
                  json.dumps(meta, indent=1))
    (folder / "meta.json").write_text(text + "\n")
    (folder / "README.md").write_text(_readme(spec, meta))
    return folder


def _table(catalog: dict[str, ObjectSpec]) -> str:
    rows = ["| name | category | shape | size x*y*z mm | mass g | source kind | Feix |",
            "|---|---|---|---|---|---|---|"]
    for s in catalog.values():
        ext = " x ".join(f"{v * 1e3:g}" for v in s.extents_m)
        rows.append(f"| [{s.name}]({s.name}/) | {s.category} | {s.shape} | {ext} | "
                    f"{s.mass_kg * 1e3:g} | {s.source_kind} | {', '.join(map(str, s.feix))} |")
    return "\n".join(rows)


def _with_table(readme: str, catalog) -> str:
    head, _, rest = readme.partition(TABLE_BEGIN)
    _, _, tail = rest.partition(TABLE_END)
    return f"{head}{TABLE_BEGIN}\n{_table(catalog)}\n{TABLE_END}{tail}"


def generate_all(out_dir: Path | None = None, names=None) -> list[Path]:
    """Generate the folders of ``names`` (default: every catalog object) under ``out_dir``
    (default :func:`~dexgrasp.objects.catalog.objects_dir`); returns the folders. With every
    object, also refreshes the object table in ``out_dir/README.md`` if it has the markers."""
    catalog = load_catalog()
    out = Path(out_dir) if out_dir is not None else objects_dir()
    for n in names or ():
        if n not in catalog:
            raise UnknownNameError("object", n, list(catalog))
    folders = [generate_object(catalog[n], out) for n in (names or catalog)]
    if not names:
        refresh_table(out)
    return folders


def refresh_table(out_dir: Path | None = None) -> None:
    """Rewrite the object table of ``out_dir/README.md`` (default the objects folder) from the
    catalog, if the README has the table markers."""
    readme = (Path(out_dir) if out_dir is not None else objects_dir()) / "README.md"
    if readme.is_file() and TABLE_BEGIN in (text := readme.read_text()):
        new = _with_table(text, load_catalog())
        if new != text:
            readme.write_text(new)


_NUM = re.compile(r"[-+]?\d*\.?\d+(?:[eE][-+]?\d+)?")


def _same(a: str, b: str) -> bool:
    """Equal text, or equal apart from numbers that agree within the float tolerance."""
    if a == b:
        return True
    if _NUM.sub("#", a) != _NUM.sub("#", b):
        return False
    x = np.array(_NUM.findall(a), float)
    y = np.array(_NUM.findall(b), float)
    return x.shape == y.shape and bool(np.allclose(x, y, rtol=_FLOAT_RTOL, atol=_FLOAT_ATOL))


def _same_file(fresh: Path, have: Path) -> bool:
    """Equal files: texts equal up to float tolerance, or, for meshes, the same surface."""
    a, b = fresh.read_text(), have.read_text()
    return _same(a, b) or (fresh.suffix == ".obj" and _same_mesh(a, b))


def _obj_mesh(text: str) -> trimesh.Trimesh:
    """An OBJ text as a mesh with its vertices and faces as written (no merging)."""
    return trimesh.load(io.StringIO(text), file_type="obj", process=False, maintain_order=True)


def _same_mesh(a: str, b: str) -> bool:
    """Two OBJ texts describe the same surface: equal non-geometry lines, the same vertices in
    the same order (float tolerance), the same number of faces, equal total area, and every
    face's centre on the other's surface. A coplanar facet of a convex hull (a cap or a
    side of a prism) may be triangulated either way by qhull depending on the last bits of
    the input, which differ between CPUs (numpy's SIMD sin/cos); those files are the same
    mesh, whatever the triangulation."""
    def other(text):
        return [ln for ln in text.splitlines() if not ln.startswith(("v ", "f "))]
    if other(a) != other(b):
        return False
    try:
        ma, mb = _obj_mesh(a), _obj_mesh(b)
    except (ValueError, IndexError):          # a line that does not parse: not the same file
        return False
    if not isinstance(ma, trimesh.Trimesh) or not isinstance(mb, trimesh.Trimesh) or \
            ma.vertices.shape != mb.vertices.shape or ma.faces.shape != mb.faces.shape or \
            len(ma.faces) == 0:
        return False
    if not np.allclose(ma.vertices, mb.vertices, rtol=_FLOAT_RTOL, atol=_FLOAT_ATOL):
        return False
    tol = 10 * _FLOAT_ATOL
    if not np.isclose(ma.area, mb.area, rtol=1e-6, atol=tol * tol):
        return False
    return all(float(trimesh.proximity.closest_point(m, n.triangles_center)[1].max()) <= tol
               for m, n in ((ma, mb), (mb, ma)))


def check_generated(out_dir: Path | None = None, names=None) -> list[str]:
    """Regenerate into a temporary folder and compare with ``out_dir``; returns one line per
    stale, missing or extra file (empty list: up to date)."""
    catalog, out = load_catalog(), Path(out_dir) if out_dir is not None else objects_dir()
    problems: list[str] = []
    with tempfile.TemporaryDirectory(prefix="dexgrasp-objects-") as tmp:
        generate_all(Path(tmp), names=list(names or catalog))
        for n in names or catalog:
            fresh = {p.name: p for p in (Path(tmp) / n).iterdir()}
            have = {p.name: p for p in (out / n).iterdir()} if (out / n).is_dir() else {}
            if catalog[n].mesh_path:                    # the source mesh is an input
                have.pop(Path(catalog[n].mesh_path).name, None)
            problems += [f"{n}/{f}: missing" for f in sorted(set(fresh) - set(have))]
            problems += [f"{n}/{f}: not generated by the catalog" for f in
                         sorted(set(have) - set(fresh))]
            problems += [f"{n}/{f}: stale" for f in sorted(set(fresh) & set(have))
                         if not _same_file(fresh[f], have[f])]
    readme = out / "README.md"
    if not names and readme.is_file() and TABLE_BEGIN in (text := readme.read_text()):
        if _with_table(text, catalog) != text:
            problems.append("README.md: object table stale")
    return problems


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python -m dexgrasp.objects.generate",
                                 description=__doc__.split("\n")[0])
    ap.add_argument("names", nargs="*", help="objects to build (default: all)")
    ap.add_argument("--out", type=Path, default=None, help="output folder (default objects/)")
    ap.add_argument("--check", action="store_true", help="exit 1 if committed files are stale")
    args = ap.parse_args(argv)
    try:
        return _run(args)
    except InputError as err:
        print(f"error: {err}", file=sys.stderr)
        return err.exit_code


def _run(args) -> int:
    if args.check:
        problems = check_generated(args.out, args.names or None)
        for line in problems:
            print(line)
        print(f"{len(problems)} stale file(s)" if problems else "objects are up to date")
        return 1 if problems else 0
    folders = generate_all(args.out, args.names or None)
    print(f"generated {len(folders)} object(s) in {args.out or objects_dir()}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
