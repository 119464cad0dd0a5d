"""Objects from mesh files: ``shape: mesh`` catalog entries, their convex decomposition, and
``dexgrasp objects add``."""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import numpy as np
import pybullet as p
import pytest
import trimesh

from dexgrasp.cli import main
from dexgrasp.errors import SpecError
from dexgrasp.objects import load_catalog, objects_dir
from dexgrasp.objects.generate import build_mesh_parts, check_generated, generate_all

R_OUT, R_IN, HEIGHT = 0.025, 0.015, 0.030   # [m]: a tube 50 x 50 x 30 mm, a 30 mm bore

ENTRY = """objects:
  - name: tube_scan
    category: daily
    shape: mesh
    dimensions: {{length_mm: {x:.2f}, width_mm: {y:.2f}, height_mm: {z:.2f}}}
    mesh: {{file: "source.stl", unit_mm: 1}}
    mass_g: 50
    material: "PLA"
    friction: 0.5
    source: "trimesh.creation.annulus, in a test"
    source_kind: derived
    feix: [31]
"""


def _tube(scale: float = 1.0) -> trimesh.Trimesh:
    """A closed tube in millimetres (the file's unit), its bore along z."""
    return trimesh.creation.annulus(r_min=R_IN * 1e3 * scale, r_max=R_OUT * 1e3,
                                    height=HEIGHT * 1e3)


def _tube_stl(path: Path, scale: float = 1.0) -> trimesh.Trimesh:
    m = _tube(scale)
    m.export(path)
    return m


@pytest.fixture()
def tube_dir(tmp_path, monkeypatch):
    """An objects folder holding one mesh object, the tube, not yet generated."""
    monkeypatch.setenv("DEXGRASP_OBJECTS", str(tmp_path))
    (tmp_path / "tube_scan").mkdir()
    m = _tube_stl(tmp_path / "tube_scan" / "source.stl")
    x, y, z = m.extents
    (tmp_path / "catalog.yaml").write_text(ENTRY.format(x=x, y=y, z=z))
    return tmp_path


def _convex(mesh: trimesh.Trimesh) -> bool:
    return abs(mesh.convex_hull.volume - mesh.volume) <= 1e-6 * mesh.area


@pytest.mark.parametrize("method", ["coacd", "vhacd"])
def test_a_non_convex_mesh_is_split_into_convex_parts_that_keep_its_hole(tube_dir, method):
    cat = tube_dir / "catalog.yaml"
    cat.write_text(cat.read_text().replace("unit_mm: 1", f"unit_mm: 1, decomposition: {method}"))
    spec = load_catalog()["tube_scan"]
    assert spec.shape == "mesh" and spec.mesh_unit_m == pytest.approx(1e-3)
    assert spec.mesh_decomposition == method
    parts = build_mesh_parts(spec)
    assert len(parts) > 4 and all(_convex(q) for q in parts)
    lo = np.min([q.bounds[0] for q in parts], axis=0)
    hi = np.max([q.bounds[1] for q in parts], axis=0)
    want = np.array([2 * R_OUT, 2 * R_OUT, HEIGHT])
    assert np.allclose(hi - lo, want, atol=2e-3)            # the voxels' size, 1-2 mm
    assert np.allclose((lo + hi) / 2, 0.0, atol=1e-3)       # centred on the box
    rng = np.random.default_rng(0)                          # seeded points in the wall
    a, z = rng.uniform(0, 2 * np.pi, 500), rng.uniform(-0.4, 0.4, 500) * HEIGHT

    def covered(r):
        pts = np.column_stack([r * np.cos(a), r * np.sin(a), z])
        return np.any([q.contains(pts) for q in parts], axis=0).mean()
    assert covered(rng.uniform(R_IN + 1e-3, R_OUT - 1e-3, 500)) > 0.98
    assert covered(rng.uniform(0.0, R_IN - 1.5e-3, 500)) == 0.0     # the bore stays open
    total = sum(q.volume for q in parts)
    v_true = np.pi * (R_OUT ** 2 - R_IN ** 2) * HEIGHT
    assert 0.8 * v_true < total < 1.3 * v_true


def test_generated_mesh_object_loads_in_pybullet_and_is_not_stale(tube_dir):
    generate_all()
    folder = tube_dir / "tube_scan"
    meta = json.loads((folder / "meta.json").read_text())
    # a closed source gives the mass properties: the tube's pi (R^2 - r^2) h (the 32-sided
    # one is 0.6 % smaller)
    assert meta["volume_cm3"] == pytest.approx(np.pi * (R_OUT ** 2 - R_IN ** 2) * HEIGHT * 1e6,
                                               rel=0.01)
    assert meta["collision_parts"] == len(list(folder.glob("collision_*.obj")))
    assert "source.stl" in (folder / "README.md").read_text()
    assert check_generated() == []                          # the source is an input, not extra
    cid = p.connect(p.DIRECT)
    try:
        body = p.loadURDF(str(folder / "tube_scan.urdf"), physicsClientId=cid)
        assert p.getDynamicsInfo(body, -1, physicsClientId=cid)[0] == pytest.approx(0.05)
        assert len(p.getCollisionShapeData(body, -1, physicsClientId=cid)) == \
            meta["collision_parts"]
    finally:
        p.disconnect(cid)
    _tube_stl(folder / "source.stl")                       # regenerated from the same file
    assert check_generated() == []
    _tube_stl(folder / "source.stl", scale=0.8)             # a thicker wall, the same box
    assert any("stale" in s for s in check_generated())


def test_a_convex_mesh_is_its_own_single_part(tmp_path, monkeypatch):
    monkeypatch.setenv("DEXGRASP_OBJECTS", str(tmp_path))
    (tmp_path / "tube_scan").mkdir()
    box = trimesh.creation.box([40.0, 30.0, 20.0])
    box.export(tmp_path / "tube_scan" / "source.stl")
    (tmp_path / "catalog.yaml").write_text(ENTRY.format(x=40, y=30, z=20))
    parts = build_mesh_parts(load_catalog()["tube_scan"])
    assert len(parts) == 1
    assert np.allclose(parts[0].extents, [0.04, 0.03, 0.02])


def test_rpy_turns_the_file_axes_into_the_object_axes(tube_dir):
    """Rolled 90 deg about x, the tube's bore (the file's z) lies along the object's y; the
    box the catalog states must be the turned one."""
    cat = tube_dir / "catalog.yaml"
    text = cat.read_text().replace("unit_mm: 1", "unit_mm: 1, rpy_deg: [90, 0, 0], "
                                   "decomposition: vhacd")
    cat.write_text(text)
    with pytest.raises(SpecError, match=r"50\.0 x 30\.0 x 50\.0 mm .* rpy_deg \[90\.0, 0\.0, "
                       r"0\.0\]") as err:
        load_catalog()                                      # the file's own box, unturned
    assert err.value.field == "objects[0].dimensions"
    cat.write_text(text.replace("width_mm: 50.00, height_mm: 30.00",
                                "width_mm: 30.00, height_mm: 50.00"))
    spec = load_catalog()["tube_scan"]
    assert spec.mesh_rpy_rad == pytest.approx((np.pi / 2, 0.0, 0.0))
    parts = build_mesh_parts(spec)
    lo = np.min([q.bounds[0] for q in parts], axis=0)
    hi = np.max([q.bounds[1] for q in parts], axis=0)
    assert np.allclose(hi - lo, [2 * R_OUT, HEIGHT, 2 * R_OUT], atol=2e-3)
    bore_y = np.array([[0.0, y, 0.0] for y in np.linspace(-0.4, 0.4, 9) * HEIGHT])
    a = np.radians([17.0, 107.0, 197.0, 287.0])             # the wall, off the parts' seams
    wall = np.column_stack([0.02 * np.cos(a), np.full(4, 1e-3), 0.02 * np.sin(a)])
    assert not np.any([q.contains(bore_y) for q in parts])    # open along y
    assert np.all(np.any([q.contains(wall) for q in parts], axis=0))    # walled in x and z


@pytest.mark.parametrize("edit, field, message", [
    (lambda t: t.replace("height_mm: 30.00", "height_mm: 36.00"), "objects[0].dimensions",
     r"the mesh measures 50\.0 x 50\.0 x 30\.0 mm"),
    (lambda t: t.replace('"source.stl"', '"missing.stl"'), "objects[0].mesh.file", "no file"),
    (lambda t: t.replace('"source.stl"', '"../x.stl"'), "objects[0].mesh.file",
     "must be a file name"),
    (lambda t: t.replace("unit_mm: 1", "unit_mm: 1, scale: 2"), "objects[0].mesh.scale",
     "unknown field"),
    (lambda t: t.replace("unit_mm: 1", "unit_mm: 1000"), "objects[0].dimensions",
     "50000"),
    (lambda t: t.replace("unit_mm: 1", "unit_mm: 1, decomposition: manifold"),
     "objects[0].mesh.decomposition", "unknown decomposition 'manifold'"),
    (lambda t: t.replace("unit_mm: 1", "unit_mm: 1, rpy_deg: [90, 0]"), "objects[0].mesh.rpy_deg",
     "must be \\[roll, pitch, yaw\\]"),
    (lambda t: t.replace("shape: mesh", "shape: box"), "objects[0].mesh",
     "only a 'shape: mesh' object"),
    (lambda t: t.replace('    mesh: {file: "source.stl", unit_mm: 1}\n', ""), "objects[0].mesh",
     "needs 'mesh:"),
])
def test_mesh_entry_errors_name_file_line_and_field(tube_dir, edit, field, message):
    path = tube_dir / "catalog.yaml"
    path.write_text(edit(path.read_text()))
    with pytest.raises(SpecError, match=message) as err:
        load_catalog()
    assert "catalog.yaml:" in str(err.value) and err.value.line and err.value.field == field


def test_a_file_that_is_not_a_mesh_is_an_error_naming_it(tube_dir):
    (tube_dir / "tube_scan" / "source.stl").write_text("not a mesh\n")
    with pytest.raises(SpecError, match="source.stl") as err:
        load_catalog()
    assert err.value.field == "objects[0].mesh.file"


def test_cli_objects_add_generates_the_object_and_rolls_back_on_error(tmp_path, monkeypatch,
                                                                     capsys):
    monkeypatch.setenv("DEXGRASP_OBJECTS", str(tmp_path / "objs"))
    (tmp_path / "objs").mkdir()
    (tmp_path / "objs" / "catalog.yaml").write_text("objects: []\n")
    src = tmp_path / "tube.stl"
    _tube_stl(src)
    assert main(["objects", "add", str(src), "--name", "my_tube", "--mass-g", "50",
                 "--feix", "31", "--feix", "33", "--material", "PLA"]) == 0
    out = capsys.readouterr().out
    assert "added my_tube" in out and "50.0 x 50.0 x 30.0 mm" in out
    spec = load_catalog()["my_tube"]
    assert spec.feix == (31, 33) and spec.mass_kg == pytest.approx(0.05)
    assert (tmp_path / "objs" / "my_tube" / "my_tube.urdf").is_file()
    assert check_generated() == []
    assert main(["objects", "add", str(src), "--name", "my_tube_lying", "--mass-g", "50",
                 "--feix", "31", "--rpy-deg", "90", "0", "0", "--decomposition", "vhacd"]) == 0
    assert "50.0 x 30.0 x 50.0 mm" in capsys.readouterr().out
    assert load_catalog()["my_tube_lying"].mesh_decomposition == "vhacd"
    assert main(["objects", "list", "--json"]) == 0
    rows = json.loads(capsys.readouterr().out)
    assert [r["name"] for r in rows] == ["my_tube", "my_tube_lying"]
    assert rows[1]["extents_m"] == pytest.approx([0.05, 0.03, 0.05], abs=1e-4)
    before = (tmp_path / "objs" / "catalog.yaml").read_text()
    # the same name again, a missing file, a file that is no mesh: exit 2, one line, no change
    bad = tmp_path / "bad.stl"
    bad.write_text("solid nothing\nendsolid\n")
    for args in (["--name", "my_tube"], ["--name", "other"]):
        for mesh in (src, tmp_path / "none.stl", bad):
            if args[1] == "other" and mesh == src:
                continue
            assert main(["objects", "add", str(mesh), *args, "--mass-g", "5",
                         "--feix", "9"]) == 2
            err = capsys.readouterr().err
            assert "Traceback" not in err
            assert len([ln for ln in err.splitlines() if ln.lower().startswith("error:")]) == 1
    assert (tmp_path / "objs" / "catalog.yaml").read_text() == before
    assert sorted(q.name for q in (tmp_path / "objs").iterdir()) == ["catalog.yaml", "my_tube",
                                                                     "my_tube_lying"]


def test_a_catalog_object_reimported_from_its_mesh_plans_and_checks_the_same(
        tmp_path, monkeypatch, capsys):
    """End to end from the CLI: the soda can's own visual mesh (a closed convex cylinder,
    metres) added as a user object is one convex part like the built-in can, and `plan adapt`
    then `library check` (the quicker lift protocol) give it the same posture and the same
    result."""
    objs = tmp_path / "objs"
    shutil.copytree(objects_dir(), objs)
    monkeypatch.setenv("DEXGRASP_OBJECTS", str(objs))
    can = load_catalog()["soda_can"]
    assert main(["objects", "add", str(objs / "soda_can" / "visual.obj"), "--name", "user_can",
                 "--mass-g", f"{can.mass_kg * 1e3:g}", "--feix", "1", "--unit-mm", "1000",
                 "--friction", f"{can.friction:g}", "--material", can.material]) == 0
    assert "1 convex collision part(s)" in capsys.readouterr().out
    assert "| [user_can](user_can/) | daily | mesh | 66 x 66 x 115 |" in \
        (objs / "README.md").read_text()                  # the object table, refreshed
    rows = {}
    for name in ("soda_can", "user_can"):
        assert main(["plan", "adapt", name, "--type", "1", "--no-tune",
                     "--out-dir", str(tmp_path / "lib")]) == 0
        f = tmp_path / "lib" / f"01_large_diameter__{name}.yaml"
        body = [ln for ln in f.read_text().splitlines() if "_can" not in ln]
        capsys.readouterr()
        rc = main(["library", "check", str(f), "--json", "--protocol", "dexgraspnet2"])
        rows[name] = (rc, body, json.loads(capsys.readouterr().out)[0])
    (rc_a, body_a, a), (rc_b, body_b, b) = rows["soda_can"], rows["user_can"]
    assert rc_a == rc_b and body_a == body_b            # the same palm pose and keyframes
    assert a["passed"] == b["passed"] and a["reasons"] == b["reasons"]
    for k in ("penetration_mm", "epsilon"):
        assert b[k] == pytest.approx(a[k], abs=0.02)
