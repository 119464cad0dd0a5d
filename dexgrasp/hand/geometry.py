"""Link geometry of the hand: trimesh bodies in each link's frame, masses and inertials.

Every mesh is expressed in its link's frame (see the YAML header of ``dexlink.yaml``), lengths
in [m]. Bodies are convex hulls of spheres, so they are convex and watertight, and the same mesh
serves for display and collision:

* ``palm`` -- a rounded box spanning z in [0, palm.length], y in [-width/2, width/2] and
  x in [-thickness/2 - dorsal_offset, thickness/2 - dorsal_offset], edge radius
  ``palm.corner_radius``.
* phalanges -- rounded boxes ``width`` (y) by ``thickness`` (x), centred on the joint axis,
  from the link's proximal joint (z = 0) to the next joint (z = segment length); the distal
  phalanx ends in a dome of radius thickness/2 that reaches z = L3 on the digit axis.
* ``{finger}_knuckle`` -- no geometry (the abduction stage is inside the palm and the
  proximal phalanx); a small fixed mass, :data:`KNUCKLE_MASS`.

Masses: parts listed in ``spec.link_parts`` (counts x ``spec.masses`` part masses [g]) plus the
printed structure, mesh volume [cm^3] x ``pla_density_g_cm3`` x ``effective_fill``.
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np
import trimesh

from dexgrasp.errors import SpecError
from dexgrasp.hand.names import FINGERS, LINK_NAMES, LONG_FINGERS, digit_links

__all__ = ["PHALANX_EDGE_RADIUS", "KNUCKLE_MASS", "KNUCKLE_RADIUS", "SPHERE_SUBDIVISIONS",
           "link_visual_meshes", "link_collision_meshes", "link_contact_meshes", "link_masses",
           "link_inertials",
           "hand_dimensions", "geometry_links", "TIP_REGION_ELEVATION_DEG", "in_tip_region",
           "tip_dome"]

#: [m] edge rounding of the phalanges ([design]: a printed shell with filleted edges)
PHALANX_EDGE_RADIUS = 4.0e-3
#: [kg] mass of each ``{finger}_knuckle`` ([estimate] a printed abduction yoke, about 0.5 g)
KNUCKLE_MASS = 0.5e-3
#: [m] radius of the solid sphere used for the knuckle's inertia ([estimate])
KNUCKLE_RADIUS = 4.0e-3
#: icosphere subdivisions of the hull spheres (3: 642 vertices per sphere, volume -0.5 %)
SPHERE_SUBDIVISIONS = 3

#: [deg] the fingertip region of a distal phalanx starts this far up its dome from the pad
#: equator (the dome's palmar point, where the ``{digit}_tip`` pad frame sits): a tip pinch
#: presses the distal half of the dome, a pad grasp the pad below it ([design], see
#: :func:`in_tip_region`)
TIP_REGION_ELEVATION_DEG = 30.0

_G_PER_KG = 1e3
_CM3_PER_M3 = 1e6


@lru_cache(maxsize=4)
def _unit_sphere(subdivisions: int) -> np.ndarray:
    v = np.array(trimesh.creation.icosphere(subdivisions=subdivisions, radius=1.0).vertices)
    v.flags.writeable = False
    return v


def _sphere_points(center, radius: float) -> np.ndarray:
    """Vertices (n, 3) [m] of an icosphere of ``radius`` [m] around ``center`` [m]."""
    return _unit_sphere(SPHERE_SUBDIVISIONS) * radius + np.asarray(center, dtype=float)


def _hull(points: np.ndarray) -> trimesh.Trimesh:
    mesh = trimesh.convex.convex_hull(points)
    if not mesh.is_watertight or mesh.volume <= 0:  # pragma: no cover - qhull guarantees it
        raise RuntimeError("convex hull of the link geometry is not a closed solid")
    return mesh


def _rounded_box(lo, hi, radius: float, inset: float = 0.0) -> trimesh.Trimesh:
    """Box [lo, hi] (3,) [m] with every edge and corner rounded by ``radius`` [m]; with
    ``inset`` [m] every corner sphere is that much smaller about the same centre (the body
    whose Minkowski sum with a ball of radius ``inset`` is the box)."""
    lo, hi = np.asarray(lo, dtype=float), np.asarray(hi, dtype=float)
    r = min(radius, *(0.5 * (hi - lo)))
    a, b = lo + r, hi - r
    corners = [(x, y, z) for x in (a[0], b[0]) for y in (a[1], b[1]) for z in (a[2], b[2])]
    return _hull(np.vstack([_sphere_points(c, r - inset) for c in corners]))


def _palm(spec) -> trimesh.Trimesh:
    p = spec.palm
    x0 = -p.thickness / 2 - p.dorsal_offset
    return _rounded_box((x0, -p.width / 2, 0.0), (x0 + p.thickness, p.width / 2, p.length),
                        p.corner_radius)


def _phalanx(length: float, width: float, thickness: float, *, tip: bool,
             inset: float = 0.0) -> trimesh.Trimesh:
    """One phalanx along +z of its link frame, z in [0, length] [m], centred in x and y;
    ``inset`` [m] as in :func:`_rounded_box`."""
    lo = np.array([-thickness / 2, -width / 2, 0.0])
    hi = np.array([thickness / 2, width / 2, length])
    if not tip:
        return _rounded_box(lo, hi, PHALANX_EDGE_RADIUS, inset)
    r = min(PHALANX_EDGE_RADIUS, thickness / 2, width / 2)
    rt = min(thickness, width) / 2       # dome radius: the tip is round across the section
    if length < r + rt:
        raise SpecError(f"distal segment {length * 1e3:.1f} mm is shorter than its rounded "
                        f"tip ({(r + rt) * 1e3:.1f} mm)")
    pts = [_sphere_points((x, y, r), r - inset) for x in (lo[0] + r, hi[0] - r)
           for y in (lo[1] + r, hi[1] - r)]
    dy = width / 2 - rt
    pts += [_sphere_points((0.0, y, length - rt), rt - inset) for y in (-dy, dy)]
    return _hull(np.vstack(pts))


def tip_dome(spec, digit: str) -> tuple[np.ndarray, float]:
    """The sphere that ends ``digit``'s distal phalanx: its centre (3,) [m] in the
    ``{digit}_distal`` link frame (on the digit's axis) and its radius [m]. The collision mesh
    is the hull of two such spheres 1 mm apart across the digit (width 17 vs thickness 16 mm),
    so a fingertip touches an object where this sphere faces the object's nearest point."""
    d = spec.digit(digit)
    rt = min(d.thickness, d.width) / 2
    return np.array([0.0, 0.0, d.lengths[2] - rt]), rt


def in_tip_region(spec, digit: str, p_link) -> np.ndarray:
    """Whether points ``p_link`` (..., 3) [m] in the ``{digit}_distal`` link frame lie on the
    fingertip: beyond :data:`TIP_REGION_ELEVATION_DEG` up the tip dome, i.e. within
    ``rt (1 - sin 30 deg)`` (4 mm on the 16 mm phalanges) of the digit's end along its axis."""
    c, rt = tip_dome(spec, digit)
    z0 = c[2] + rt * np.sin(np.radians(TIP_REGION_ELEVATION_DEG))
    return np.asarray(p_link, float)[..., 2] >= z0


def geometry_links() -> tuple[str, ...]:
    """Names of the links that carry a mesh: every link except the ``{finger}_knuckle``."""
    return tuple(n for n in LINK_NAMES if not n.endswith("_knuckle"))


def _link_meshes(spec, inset: float = 0.0) -> dict[str, trimesh.Trimesh]:
    meshes = {"palm": _palm(spec)}
    for f in FINGERS:
        dims = spec.digit(f)
        for link, length, tip in zip(digit_links(f)[1:], dims.lengths, (False, False, True),
                                     strict=True):
            meshes[link] = _phalanx(length, dims.width, dims.thickness, tip=tip, inset=inset)
    return {n: meshes[n] for n in geometry_links()}


def link_visual_meshes(spec) -> dict[str, trimesh.Trimesh]:
    """``{link name: mesh}`` in the link's frame [m]; knuckles have no mesh."""
    return _link_meshes(spec)


def link_collision_meshes(spec) -> dict[str, trimesh.Trimesh]:
    """``{link name: convex, watertight mesh}`` [m]; the bodies are convex, so these are the
    visual meshes."""
    return link_visual_meshes(spec)


def link_contact_meshes(spec, margin_m: float) -> dict[str, trimesh.Trimesh]:
    """The phalanges' collision meshes for a simulator that pads every convex shape by a
    margin ``margin_m`` [m] (Bullet: its contact surface is the mesh's Minkowski sum with a
    ball of that radius): each hull sphere ``margin_m`` smaller about the same centre, so
    mesh plus margin is the body of :func:`link_collision_meshes` (the python-fcl one) to
    within the icosphere's tessellation. The palm is returned as it is (a base body, whose
    margin the world sets itself). ``margin_m`` must stay below the smallest rounding
    radius (:data:`PHALANX_EDGE_RADIUS`)."""
    if not 0.0 <= margin_m < PHALANX_EDGE_RADIUS:
        raise ValueError(f"contact margin {margin_m * 1e3:g} mm outside [0, "
                         f"{PHALANX_EDGE_RADIUS * 1e3:g}) mm")
    return _link_meshes(spec, margin_m) if margin_m else link_collision_meshes(spec)


def _parts_mass_g(spec) -> dict[str, float]:
    """Mass [g] of the bought parts inside each link, from ``link_parts`` x ``masses``."""
    out = dict.fromkeys(LINK_NAMES, 0.0)
    for key, counts in spec.link_parts.items():
        if key in out:
            targets = [key]
        elif key.startswith("finger_") and f"index_{key[7:]}" in out:
            targets = [f"{f}_{key[7:]}" for f in LONG_FINGERS]
        else:
            raise SpecError(f"link_parts: '{key}' is neither a link name nor finger_<segment>",
                            file=spec.path)
        grams = sum(n * spec.masses[part] for part, n in counts.items())
        for t in targets:
            out[t] += grams
    return out


def _masses_from(spec, meshes) -> dict[str, float]:
    fill = spec.masses["pla_density_g_cm3"] * spec.masses["effective_fill"]   # [g/cm^3]
    parts = _parts_mass_g(spec)
    out = {}
    for name in LINK_NAMES:
        if name in meshes:
            out[name] = (parts[name] + meshes[name].volume * _CM3_PER_M3 * fill) / _G_PER_KG
        else:
            out[name] = KNUCKLE_MASS + parts[name] / _G_PER_KG
    return out


def link_masses(spec) -> dict[str, float]:
    """``{link name: mass [kg]}`` for every link of :data:`LINK_NAMES` (tips are massless)."""
    return _masses_from(spec, link_collision_meshes(spec))


def link_inertials(spec) -> dict[str, tuple[float, np.ndarray, np.ndarray]]:
    """``{link: (mass [kg], com (3,) [m] in the link frame, inertia (3, 3) [kg m^2] about the
    com, link-frame axes)}``; a uniform density fills the collision mesh to the link mass.
    Knuckles: a solid sphere of :data:`KNUCKLE_RADIUS` at the link origin."""
    meshes = link_collision_meshes(spec)
    masses = _masses_from(spec, meshes)
    out = {}
    for name in LINK_NAMES:
        m = masses[name]
        if name in meshes:
            mesh = meshes[name].copy()
            mesh.density = m / mesh.volume
            com, inertia = np.array(mesh.center_mass), np.array(mesh.moment_inertia)
        else:
            com, inertia = np.zeros(3), np.eye(3) * 0.4 * m * KNUCKLE_RADIUS ** 2
        out[name] = (float(m), com, 0.5 * (inertia + inertia.T))
    return out


def flat_joints(spec) -> np.ndarray:
    """Joint angles (20,) [rad] of the hand laid flat, as the paper measures it: every joint
    at zero except the thumb's CMC abduction, which takes whichever of its servo's centre and
    two ends gives the thinnest hand (smallest palmar extent), where the thumb lies against
    the palm (the centre for the built-in hand; the adducted end for a thumb whose rest pose
    is at the end of its stroke, such as ``dexlink_opposed_thumb.yaml``)."""
    from dexgrasp.hand.names import JOINT_NAMES
    from dexgrasp.kinematics.planar_fourbar import PlanarFourBar

    act = spec.actuator("thumb_abd")
    four_bar = PlanarFourBar(**spec.planar_fourbar_thumb, sign=act.joint_sign)
    j = JOINT_NAMES.index("thumb_cmc_abd")
    best, best_depth = None, np.inf
    for servo in (0.0, act.min, act.max):
        q = np.zeros(len(JOINT_NAMES))
        q[j] = float(four_bar.forward(servo))
        depth = _extent(spec, q)[0]
        if depth < best_depth - 1e-9:
            best, best_depth = q, depth
    return best


def _extent(spec, q) -> np.ndarray:
    """Axis-aligned extent (x, y, z) [m] of the link meshes posed at joint angles ``q``."""
    from dexgrasp.kinematics.chain import HandChain

    poses = HandChain(spec).forward(q)
    pts = [np.asarray(m.vertices) @ poses[n][:3, :3].T + poses[n][:3, 3]
           for n, m in link_visual_meshes(spec).items()]
    return np.ptp(np.vstack(pts), axis=0)


def hand_dimensions(spec, q=None) -> dict[str, float]:
    """Axis-aligned extent [m] of the posed link meshes in the palm frame: ``length`` (z),
    ``width`` (y), ``depth`` (x). ``q`` (20,) joint angles [rad]; default :func:`flat_joints`
    (the flat hand). Poses come from :class:`HandChain` (what ``HandKinematics.forward``
    evaluates), which skips deriving the joint limits."""
    q = flat_joints(spec) if q is None else np.asarray(q, dtype=float)
    ext = _extent(spec, q)
    return {"length": float(ext[2]), "width": float(ext[1]), "depth": float(ext[0])}
