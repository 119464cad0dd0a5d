"""``dexgrasp library ...``: check, list and show the grasp-library postures; export the schema.

``validate`` prints one ``file:line: field: message`` line per problem and a final
``N files, M errors`` line, and exits with 2 when there is any error. Other input errors (an
unknown grasp, an invalid library file) surface as :class:`~dexgrasp.errors.InputError` and
``dexgrasp.cli.main`` maps them to exit code 2.
"""

from __future__ import annotations

import json
import math
from pathlib import Path

import click
import numpy as np

__all__ = ["library_group"]


def _rel(path: Path) -> str:
    from dexgrasp.library.posture import repo_relative
    return repo_relative(path)


def _rpy_deg(R) -> list[float]:
    """URDF roll-pitch-yaw [deg] of a rotation matrix (``R = Rz @ Ry @ Rx``)."""
    pitch = -math.asin(max(-1.0, min(1.0, R[2][0])))
    roll, yaw = math.atan2(R[2][1], R[2][2]), math.atan2(R[1][0], R[0][0])
    return [round(math.degrees(v), 3) + 0.0 for v in (roll, pitch, yaw)]


def _row(p) -> dict:
    g = p.feix
    return {"id": g.id, "name": g.name, "category": g.category, "opposition": g.opposition,
            "thumb": g.thumb, "object": p.object, "file": _rel(p.path)}


@click.group("library")
def library_group():
    """Grasp library: the 33 Feix-taxonomy postures in grasp_library/feix."""


@library_group.command("validate")
@click.argument("paths", nargs=-1, type=click.Path())
@click.option("--self-collision", is_flag=True,
              help="Also check that no keyframe before the squeeze commands two non-adjacent "
                   "hand links into each other (python-fcl, the true link bodies; a squeeze "
                   "drives past contact by design).")
@click.option("--spec", type=click.Path(dir_okay=False, exists=True), default=None,
              help="Hand description for --self-collision (default: the built-in hand).")
@click.pass_context
def library_validate(ctx, paths, self_collision, spec):
    """Check posture files (default: all of grasp_library/feix); every error is reported."""
    from dexgrasp.library.posture import posture_files, validate_file
    files, errors = posture_files(list(paths) or None)
    valid = []
    for f in files:
        errs = validate_file(f)
        errors += errs
        if not errs:
            valid.append(f)
    if self_collision:
        errors += _keyframe_collision_errors(valid, spec)
    for e in errors:
        click.echo(str(e))
    click.echo(f"{len(files)} files, {len(errors)} errors")
    if errors:
        ctx.exit(2)


def _keyframe_collision_errors(files, spec) -> list:
    """One ``file:line: keyframes[i].actuators_deg: ...`` error per overlapping link pair of
    each keyframe before the squeeze (:func:`dexgrasp.grasping.check.
    keyframe_self_collision_hits`)."""
    from dexgrasp.experiments.kinds.common import kinematics_from_config
    from dexgrasp.grasping.check import keyframe_self_collision_hits
    from dexgrasp.library.posture import load_posture, load_yaml
    kin = kinematics_from_config({"hand": {"spec": spec}})   # None: the built-in hand
    out = []
    for f in files:
        loc = load_yaml(f)
        for i, stage, a, b, depth in keyframe_self_collision_hits(load_posture(f), kin):
            out.append(loc.error(("keyframes", i, "actuators_deg"),
                                 f"the {stage} keyframe commands {a} into {b} by {depth:.2f} "
                                 f"mm (python-fcl)"))
    return out


@library_group.command("list")
@click.option("--json", "as_json", is_flag=True, help="Machine-readable output.")
def library_list(as_json):
    """One line per posture: id, name, category, opposition, thumb, object, file."""
    from dexgrasp.library.posture import load_library
    rows = [_row(p) for p in load_library()]
    if as_json:
        click.echo(json.dumps(rows, indent=2))
        return
    click.echo(f"{'id':>2}  {'name':24s} {'category':12s} {'opposition':10s} {'thumb':9s} "
               f"{'object':24s} file")
    for r in rows:
        click.echo(f"{r['id']:2d}  {r['name']:24s} {r['category']:12s} {r['opposition']:10s} "
                   f"{r['thumb']:9s} {r['object']:24s} {r['file']}")


@library_group.command("show")
@click.argument("grasp")
@click.option("--json", "as_json", is_flag=True, help="Machine-readable output (SI units).")
@click.option("--library", "library", type=click.Path(file_okay=False), default=None,
              help="Posture folder to look in (default grasp_library/feix), e.g. "
                   "grasp_library/feix_opposed_thumb.")
def library_show(grasp, as_json, library):
    """One posture, by Feix id (1..33) or name (e.g. 'Large Diameter', large_diameter), or a
    posture file's path (e.g. grasp_library/daily/01_large_diameter__soda_can.yaml)."""
    from dexgrasp.hand.names import ACTUATOR_NAMES
    from dexgrasp.library.posture import find_posture, load_posture
    p = load_posture(grasp) if grasp.endswith(".yaml") else \
        find_posture(grasp, library)
    if as_json:
        d = p.to_dict()
        d["file"] = _rel(p.path)
        click.echo(json.dumps(d, indent=2))
        return
    g, T = p.feix, p.hand_pose_T_object_palm
    click.echo(f"#{g.id} {g.name}: {g.category}, {g.opposition} opposition, VF1 {g.vf1}, "
               f"VF2 {g.virtual_fingers}{f', VF3 {g.vf3}' if g.vf3 else ''}, thumb {g.thumb}")
    click.echo(f"file      {_rel(p.path)}")
    click.echo(f"object    {p.object}")
    click.echo(f"hand pose position {np.round(T[:3, 3] * 1e3, 2).tolist()} mm, rpy "
               f"{_rpy_deg(T[:3, :3].tolist())} deg (palm frame in the object frame)")
    click.echo(f"approach  offset {np.round(p.approach_offset * 1e3, 2).tolist()} mm (palm "
               f"frame), {p.approach_duration_s:g} s")
    click.echo("keyframes (time at the end of each; actuators in deg, non-zero ones)")
    for k in p.keyframes:
        vals = ", ".join(f"{n}={np.degrees(v):g}" for n, v in zip(ACTUATOR_NAMES, k.actuators,
                                                                   strict=True) if v != 0)
        click.echo(f"  {k.time_s:5.2f} s  {k.stage:9s} {vals or '(all 0)'}")
        if k.limited:
            click.echo(" " * 20 + "torque limits " + ", ".join(
                f"{n}={v:g} N m" for n, v in k.limited.items()))
    click.echo("expected contacts")
    for c in p.expected_contacts:
        click.echo(f"  VF{c.vf}: at least {c.min} of {', '.join(c.links)}"
                   + (f" on {c.min_digits} digits" if c.min_digits > 1 else "")
                   + (" with their fingertips" if c.region == "tip" else "")
                   + (" (kept straight)" if c.extended else ""))
    if p.notes:
        click.echo(f"notes     {p.notes.strip()}")
    if g.note:
        click.echo(f"taxonomy  {g.note}")


@library_group.command("schema")
@click.option("-o", "--out", "out", type=click.Path(dir_okay=False), default=None,
              help="Write the JSON Schema here (e.g. grasp_library/schema/posture.schema.json)"
                   "; default: print it.")
def library_schema(out):
    """The posture format as JSON Schema (draft 2020-12), for editors' YAML checking."""
    from dexgrasp.library.jsonschema import posture_json_schema, write_posture_schema
    if out:
        click.echo(str(write_posture_schema(out)))
        return
    click.echo(json.dumps(posture_json_schema(), indent=2))
