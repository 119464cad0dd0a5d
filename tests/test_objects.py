"""The grasp-object set: catalog provenance, coverage, generated files, PyBullet loading."""

from __future__ import annotations

import json
import re
import shutil
import xml.etree.ElementTree as ET

import numpy as np
import pybullet as p
import pytest
import trimesh

from dexgrasp.errors import SpecError, UnknownNameError
from dexgrasp.objects import (
    FEIX_GRASPS,
    SHAPES,
    SOURCE_KINDS,
    catalog_path,
    list_objects,
    load_catalog,
    object_urdf,
    objects_dir,
)
from dexgrasp.objects.generate import build_mesh_parts, check_generated, generate_all

CATALOG = load_catalog()
NAMES = list(CATALOG)
BBOX_TOL_M = 1e-3
PRIMITIVES = ["prim_cylinder_large", "prim_cylinder_medium", "prim_cylinder_small",
              "prim_cylinder_adducted", "prim_tool_handle", "prim_sphere_70", "prim_sphere_50",
              "prim_sphere_40", "prim_sphere_20", "prim_disc_70", "prim_disc_40", "prim_card",
              "prim_ring", "prim_rod_pen", "prim_cube_25", "prim_plate", "prim_scissors_large",
              "prim_scissors_small", "prim_stick", "prim_bead_6", "prim_hook_bar"]


def _convex(mesh: trimesh.Trimesh, rounding_m: float = 1e-6) -> bool:
    """A closed mesh that fills its own convex hull, up to the files' 1 um vertex rounding
    (a gap of at most ``rounding_m`` over its surface)."""
    return abs(mesh.convex_hull.volume - mesh.volume) <= rounding_m * mesh.area


def _meta(name: str) -> dict:
    return json.loads((objects_dir() / name / "meta.json").read_text())


def test_catalog_counts_and_primitives():
    daily = list_objects("daily")
    assert len(daily) >= 46
    assert set(PRIMITIVES) <= set(list_objects("taxonomy_primitive"))
    assert len(NAMES) == len(daily) + len(list_objects("taxonomy_primitive"))
    with pytest.raises(UnknownNameError):
        list_objects("furniture")


@pytest.mark.parametrize("name", NAMES)
def test_entry_has_source_and_real_values(name):
    s = CATALOG[name]
    assert len(s.source) >= 12 and s.source_kind in SOURCE_KINDS
    assert s.shape in SHAPES and s.mass_kg > 0 and 0 < s.friction <= 1.5
    assert all(v > 0 for v in s.dims.values())
    assert set(SHAPES[s.shape].fields) <= set(s.dims)
    assert 1e-4 < max(s.extents_m) < 0.5  # a hand-held object, in metres
    # a real object: mean density of the model between a tissue box and a heavy metal
    density_g_cm3 = s.mass_kg * 1e3 / _meta(name)["volume_cm3"]
    assert 0.03 < density_g_cm3 < 11.5, f"{name}: implausible mean density {density_g_cm3:.3f}"
    if s.category == "taxonomy_primitive":
        assert s.material.startswith("PLA") and s.density_kg_m3 == pytest.approx(1240)


@pytest.mark.parametrize("name", list_objects("taxonomy_primitive"))
def test_printed_mass_is_volume_density_fill(name):
    s = CATALOG[name]
    computed = _meta(name)["volume_cm3"] * s.density_kg_m3 / 1e3 * s.fill_fraction
    assert s.mass_kg * 1e3 == pytest.approx(computed, rel=0.01, abs=0.005)


def test_every_feix_type_has_an_object():
    covered = {g for s in CATALOG.values() for g in s.feix}
    assert covered == set(FEIX_GRASPS) == set(range(1, 34))


def test_generated_files_are_not_stale():
    assert check_generated() == []


def _obj_text(V, F):
    return "".join(f"v {x:.9g} {y:.9g} {z:.9g}\n" for x, y, z in V) + \
        "".join(f"f {a + 1} {b + 1} {c + 1}\n" for a, b, c in F)


def test_staleness_ignores_a_coplanar_facet_triangulated_the_other_way():
    """A box's +z square split along either diagonal is the same surface (qhull may pick
    either, by the last bits of its input); a moved vertex or a face across the box's inside
    is not."""
    from dexgrasp.objects.generate import _same_mesh

    box = trimesh.creation.box(extents=(0.02, 0.03, 0.04))
    V, F = np.asarray(box.vertices), np.asarray(box.faces).copy()
    top = [i for i, f in enumerate(F) if np.allclose(V[f][:, 2], 0.02)]
    assert len(top) == 2
    quad = sorted(set(F[top[0]]) | set(F[top[1]]))
    shared = sorted(set(F[top[0]]) & set(F[top[1]]))
    other = [i for i in quad if i not in shared]
    flipped = F.copy()
    flipped[top[0]] = [other[0], shared[0], other[1]]
    flipped[top[1]] = [other[1], shared[1], other[0]]
    assert not np.array_equal(np.sort(flipped, axis=1), np.sort(F, axis=1))
    assert _same_mesh(_obj_text(V, F), _obj_text(V, flipped))
    moved = V.copy()
    moved[0] += 1e-4
    assert not _same_mesh(_obj_text(V, F), _obj_text(moved, F))
    inside = F.copy()                                   # a triangle through the box's inside
    inside[top[0]] = [0, 7, 3] if 7 not in F[top[0]] else [0, 6, 3]
    assert not _same_mesh(_obj_text(V, F), _obj_text(V, inside))


def test_check_detects_stale_and_regenerates(tmp_path):
    generate_all(tmp_path, names=["golf_ball", "coffee_mug"])
    assert check_generated(tmp_path, names=["golf_ball", "coffee_mug"]) == []
    obj = tmp_path / "golf_ball" / "visual.obj"
    obj.write_text(obj.read_text().replace("v ", "v 1", 1))
    (tmp_path / "coffee_mug" / "collision_3.obj").unlink()
    problems = check_generated(tmp_path, names=["golf_ball", "coffee_mug"])
    assert problems == ["golf_ball/visual.obj: stale", "coffee_mug/collision_3.obj: missing"]


@pytest.mark.parametrize("name", NAMES)
def test_mesh_bounding_box_matches_catalog(name):
    vis = trimesh.load(objects_dir() / name / "visual.obj", force="mesh", process=False)
    assert np.allclose(vis.extents, CATALOG[name].extents_m, atol=BBOX_TOL_M), \
        f"{name}: mesh {vis.extents * 1e3} mm vs catalog {np.array(CATALOG[name].extents_m) * 1e3}"
    assert np.allclose(vis.bounds.sum(axis=0), 0.0, atol=2e-6)  # origin at bbox centre


@pytest.mark.parametrize("name", NAMES)
def test_collision_parts_are_convex_and_closed(name):
    files = sorted((objects_dir() / name).glob("collision*.obj"))
    assert files and (len(files) == 1) == (files[0].name == "collision.obj")
    assert _meta(name)["collision_parts"] == len(files)
    for f in files:
        m = trimesh.load(f, force="mesh")
        assert m.is_watertight and _convex(m) and m.volume > 0, f"{f} is not a convex solid"


def test_every_urdf_loads_in_pybullet_with_catalog_mass():
    cid = p.connect(p.DIRECT)
    try:
        for name in NAMES:
            urdf = object_urdf(name)
            body = p.loadURDF(str(urdf), physicsClientId=cid)
            assert body >= 0
            info = p.getDynamicsInfo(body, -1, physicsClientId=cid)
            mass, inertia, friction = info[0], np.array(info[2]), info[1]
            assert mass > 0 and abs(mass - CATALOG[name].mass_kg) < 1e-6, name
            assert np.all(inertia > 0), name
            assert friction == pytest.approx(CATALOG[name].friction), name
            lo, hi = p.getAABB(body, -1, physicsClientId=cid)
            assert np.all(np.array(hi) - np.array(lo) > 0.5 * np.array(CATALOG[name].extents_m))
            p.removeBody(body, physicsClientId=cid)
    finally:
        p.disconnect(cid)


def test_inertia_matches_analytic_solids():
    sphere = _meta("prim_sphere_70")
    r, m = 0.035, CATALOG["prim_sphere_70"].mass_kg
    assert np.diag(sphere["inertia_g_mm2"]) * 1e-9 == pytest.approx([0.4 * m * r * r] * 3,
                                                                     rel=0.01)
    can, s = _meta("soda_can"), CATALOG["soda_can"]
    R, h = s.dims["diameter"] / 2, s.dims["height"]
    izz, ixx = s.mass_kg * R * R / 2, s.mass_kg * (3 * R * R + h * h) / 12
    assert np.diag(can["inertia_g_mm2"]) * 1e-9 == pytest.approx([ixx, ixx, izz], rel=0.01)


def _rpy_matrix(r, p_, y):
    cr, sr, cp, sp, cy, sy = np.cos(r), np.sin(r), np.cos(p_), np.sin(p_), np.cos(y), np.sin(y)
    return np.array([[cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
                     [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
                     [-sp, cp * sr, cp * cr]])


@pytest.mark.parametrize("name", ["coffee_mug", "scissors", "banana", "hammer", "bowl"])
def test_urdf_principal_inertia_reproduces_the_tensor(name):
    link = ET.parse(object_urdf(name)).getroot().find("link/inertial")
    R = _rpy_matrix(*map(float, link.find("origin").get("rpy").split()))
    w = [float(link.find("inertia").get(k)) for k in ("ixx", "iyy", "izz")]
    meta = _meta(name)
    assert R @ np.diag(w) @ R.T * 1e9 == pytest.approx(np.array(meta["inertia_g_mm2"]),
                                                       rel=1e-5, abs=1e-6 * max(w) * 1e9)
    com = [float(v) * 1e3 for v in link.find("origin").get("xyz").split()]
    assert com == pytest.approx(meta["center_of_mass_mm"], abs=1e-3)


def test_parts_are_deterministic():
    a = build_mesh_parts(CATALOG["scissors"])
    b = build_mesh_parts(CATALOG["scissors"])
    assert all(np.array_equal(x.vertices, y.vertices) and np.array_equal(x.faces, y.faces)
               for x, y in zip(a, b, strict=True))


def test_objects_folder_is_small():
    size = sum(f.stat().st_size for f in objects_dir().rglob("*") if f.is_file())
    assert size < 15e6


def _catalog_with(tmp_path, edit):
    text = catalog_path().read_text()
    (tmp_path / "catalog.yaml").write_text(edit(text))
    return tmp_path / "catalog.yaml"


@pytest.mark.parametrize("edit, message", [
    (lambda t: t.replace("shape: torus", "shape: donut"), r"unknown shape 'donut'"),
    (lambda t: re.sub(r'source: "ITF[^\n]*', 'source: ""', t), r"lacks required field 'source'"),
    (lambda t: t.replace("diameter_mm: 67.0", "diameter_mm: -67.0"), r"must be > 0"),
    (lambda t: t.replace("diameter_mm: 67.0", "length_mm: 67.0"), r"unknown dimension"),
    (lambda t: t.replace("feix: [11, 13, 26, 28]", "feix: [11, 34]"), r"Feix numbers 1\.\.33"),
    (lambda t: t.replace("name: golf_ball", "name: Golf Ball"), r"snake_case"),
    (lambda t: t.replace("inner_diameter_mm: 26.0", "inner_diameter_mm: 46.0"),
     r"inner_diameter must be < outer_diameter"),
])
def test_validation_errors_name_the_field(tmp_path, edit, message):
    path = _catalog_with(tmp_path, edit)
    with pytest.raises(SpecError, match=message) as err:
        load_catalog(path)
    assert re.search(r"catalog\.yaml:\d+: objects\[\d+\]", str(err.value))


def test_folder_name_mismatch_is_an_error(tmp_path):
    path = _catalog_with(tmp_path, lambda t: t)
    shutil.copytree(objects_dir() / "golf_ball", tmp_path / "golfball")
    with pytest.raises(SpecError, match="golfball/' has no catalog entry"):
        load_catalog(path)
    shutil.rmtree(tmp_path / "golfball")
    (tmp_path / "golf_ball").mkdir()
    (tmp_path / "golf_ball" / "golf.urdf").write_text("<robot/>")
    with pytest.raises(SpecError, match="name/folder mismatch"):
        load_catalog(path)


def test_objects_dir_env_override(tmp_path, monkeypatch):
    monkeypatch.setenv("DEXGRASP_OBJECTS", str(tmp_path))
    assert objects_dir() == tmp_path
    with pytest.raises(SpecError, match="cannot read file"):
        load_catalog()


def test_object_urdf_unknown_name():
    with pytest.raises(UnknownNameError, match="unknown object 'teapot'"):
        object_urdf("teapot")
