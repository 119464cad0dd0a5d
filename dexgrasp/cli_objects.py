"""``dexgrasp objects ...``: list the grasp objects and add one from a mesh file.

``objects add MESH`` is how a user brings their own object (a scan, a CAD export, a YCB or
Objaverse mesh) to the planner: the file is copied into ``objects/<name>/``, a ``shape: mesh``
entry is appended to ``objects/catalog.yaml`` (its bounding box as the dimensions, the mass and
provenance the user gives), and the folder is generated as for every other object (convex
collision parts by CoACD or V-HACD, URDF, README, meta.json). Any error leaves the catalog and the
folder as they were. ``DEXGRASP_OBJECTS`` points every command at another objects folder.
"""

from __future__ import annotations

import json
import re
import shutil
from pathlib import Path

import click
import numpy as np

__all__ = ["objects_group"]

_NAME_RE = re.compile(r"^[a-z][a-z0-9]*(_[a-z0-9]+)*$")


@click.group("objects")
def objects_group():
    """Grasp objects (objects/catalog.yaml): list them, add one from a mesh file."""


@objects_group.command("list")
@click.option("--category", type=click.Choice(["taxonomy_primitive", "daily"]), default=None)
@click.option("--json", "as_json", is_flag=True, help="Machine-readable output (SI units).")
def objects_list(category, as_json):
    """One line per object: name, category, shape, bounding box [mm], mass [g], Feix types."""
    from dexgrasp.objects import load_catalog
    rows = [{"name": s.name, "category": s.category, "shape": s.shape,
             "extents_m": [round(v, 6) for v in s.extents_m], "mass_kg": s.mass_kg,
             "feix": list(s.feix)}
            for s in load_catalog().values() if category in (None, s.category)]
    if as_json:
        click.echo(json.dumps(rows, indent=1))
        return
    for r in rows:
        ext = " x ".join(f"{v * 1e3:g}" for v in r["extents_m"])
        click.echo(f"{r['name']:24s} {r['category']:18s} {r['shape']:14s} {ext:>22s} mm  "
                   f"{r['mass_kg'] * 1e3:8g} g  Feix {', '.join(map(str, r['feix']))}")


def _entry_yaml(name, category, ext_mm, mass_g, material, friction, source, source_kind, feix,
                fname, unit_mm, rpy_deg, decomposition, concavity, notes) -> str:
    q = json.dumps       # a JSON string is a valid YAML double-quoted scalar
    lines = [f"  - name: {name}", f"    category: {category}", "    shape: mesh",
             f"    dimensions: {{length_mm: {ext_mm[0]:.2f}, width_mm: {ext_mm[1]:.2f}, "
             f"height_mm: {ext_mm[2]:.2f}}}",
             f"    mesh: {{file: {q(fname)}, unit_mm: {unit_mm:g}, "
             + (f"rpy_deg: [{', '.join(f'{a:g}' for a in rpy_deg)}], " if any(rpy_deg) else "")
             + f"decomposition: {decomposition}, concavity: {concavity:g}}}",
             f"    mass_g: {mass_g:g}", f"    material: {q(material)}",
             f"    friction: {friction:g}", f"    source: {q(source)}",
             f"    source_kind: {source_kind}", f"    feix: [{', '.join(map(str, feix))}]"]
    if notes:
        lines.append(f"    notes: {q(notes)}")
    return "\n".join(lines) + "\n"


@objects_group.command("add")
@click.argument("mesh", type=click.Path(dir_okay=False))
@click.option("--name", required=True, help="snake_case name: the folder objects/NAME/.")
@click.option("--mass-g", type=click.FloatRange(min=0, min_open=True), required=True,
              help="The real object's mass [g].")
@click.option("--feix", "feix", type=click.IntRange(1, 33), multiple=True, required=True,
              help="A Feix grasp type (1..33) the object is held with; repeatable (`plan "
                   "daily --search` tries them in increasing order).")
@click.option("--unit-mm", type=click.FloatRange(min=0, min_open=True), default=1.0,
              show_default=True, help="Length of one mesh-file unit [mm]: 1 for a file in "
                                      "millimetres, 1000 for metres, 25.4 for inches.")
@click.option("--rpy-deg", type=(float, float, float), default=(0.0, 0.0, 0.0), show_default=True,
              metavar="R P Y",
              help="Turn the file's axes into the object's: roll, pitch, yaw [deg] about the "
                   "fixed x, y, z axes (R = Rz Ry Rx, URDF's convention), applied before "
                   "centring; e.g. 0 90 0 lays a file's x axis along z.")
@click.option("--category", type=click.Choice(["daily", "taxonomy_primitive"]), default="daily",
              show_default=True)
@click.option("--material", default="unspecified", show_default=True)
@click.option("--friction", type=click.FloatRange(min=0, min_open=True), default=0.5,
              show_default=True, help="Assumed Coulomb coefficient (the world's shared friction "
                                      "model may override it).")
@click.option("--source", default=None,
              help="Where the mesh, size and mass come from (default: the mesh file's name).")
@click.option("--source-kind", type=click.Choice(["standard", "datasheet", "reference",
                                                  "derived", "typical"]),
              default="typical", show_default=True)
@click.option("--decomposition", type=click.Choice(["coacd", "vhacd"]), default="coacd",
              show_default=True,
              help="How a non-convex mesh is split into convex collision parts: CoACD "
                   "(tighter, as DexGraspNet and BODex use; seconds to a minute or two) or "
                   "PyBullet's V-HACD (about a second, looser: a thin wall's parts fill "
                   "their chords).")
@click.option("--concavity", type=click.FloatRange(min=0, max=1, min_open=True),
              default=None,
              help="The decomposition's concavity threshold (fraction of the object's size; "
                   "default 0.05 for CoACD, 0.0025 for V-HACD): smaller gives more, tighter "
                   "parts.")
@click.option("--notes", default="", help="Free text kept in the catalog entry.")
def objects_add(mesh, name, mass_g, feix, unit_mm, rpy_deg, category, material, friction, source,
                source_kind, decomposition, concavity, notes):
    """Add the object in MESH (STL, OBJ, PLY, OFF, GLB...) to objects/ and generate its files.

    The mesh's axes, turned by --rpy-deg, are the object's axes (objects/README.md: z along
    the length of a long object, the thickness of a flat one); it is centred on its bounding
    box. Then plan it: `dexgrasp plan adapt NAME --type N`, and check the file written.
    """
    from dexgrasp.errors import InputError
    from dexgrasp.objects import catalog_path, load_catalog, objects_dir
    from dexgrasp.objects.catalog import DECOMPOSITIONS, load_mesh_file, mesh_extents_m
    from dexgrasp.objects.generate import generate_all, refresh_table

    src = Path(mesh)
    if not src.is_file():
        raise click.UsageError(f"MESH: no file {src}")
    if not _NAME_RE.match(name):
        raise click.UsageError(f"--name: must be snake_case (a-z, 0-9, _), got {name!r}")
    cat_path = catalog_path()
    catalog = load_catalog()
    folder = objects_dir() / name
    if name in catalog or folder.exists():
        raise click.UsageError(f"--name: object '{name}' already exists in {cat_path}")
    m = load_mesh_file(src)                        # SpecError naming the file: exit 2
    ext_mm = [float(v) * 1e3 for v in mesh_extents_m(m, unit_mm * 1e-3, np.radians(rpy_deg))]
    if min(ext_mm) <= 0:
        raise InputError(f"{src}: the mesh is flat ({' x '.join(f'{v:g}' for v in ext_mm)} "
                         f"mm); a grasp object needs a volume")
    fname = "source" + "".join(src.suffixes[-1:]).lower()
    entry = _entry_yaml(name, category, ext_mm, mass_g, material, friction,
                        source or f"user mesh {src.name}", source_kind, list(dict.fromkeys(feix)),
                        fname, unit_mm, rpy_deg, decomposition,
                        DECOMPOSITIONS[decomposition] if concavity is None else concavity, notes)
    old = cat_path.read_text()
    readme = objects_dir() / "README.md"
    old_readme = readme.read_text() if readme.is_file() else None
    folder.mkdir(parents=True)
    try:
        shutil.copyfile(src, folder / fname)
        head = re.sub(r"^objects:[ \t]*\[[ \t]*\][ \t]*$", "objects:", old, flags=re.M)
        cat_path.write_text(head.rstrip("\n") + "\n\n" + entry)
        spec = load_catalog()[name]
        generate_all(names=[name])
        refresh_table()                            # the README's object table, if any
    except BaseException:
        cat_path.write_text(old)
        if old_readme is not None:
            readme.write_text(old_readme)
        shutil.rmtree(folder, ignore_errors=True)
        raise
    meta = json.loads((folder / "meta.json").read_text())
    click.echo(f"added {name} to {cat_path}: {' x '.join(f'{v:.1f}' for v in ext_mm)} mm, "
               f"{mass_g:g} g, volume {meta['volume_cm3']:g} cm^3, "
               f"{meta['collision_parts']} convex collision part(s)")
    click.echo(f"wrote {folder}/ ({spec.name}.urdf, visual.obj, collision*.obj, README.md)")
    click.echo(f"next: dexgrasp plan adapt {name} --type {feix[0]} --out-dir DIR")
