"""``dexgrasp library check``: run the validation rollout on posture files, one by one.

Registered on the ``library`` group of :mod:`dexgrasp.cli_library`. Prints one line per
posture (or JSON with ``--json``: per posture ``{file, passed, reasons, drift_mm,
rotation_deg, penetration_mm, epsilon, ...}``); exit 0 when all pass, 1 when any fails, 2 on
bad input.
"""

from __future__ import annotations

import json

import click
import numpy as np

from dexgrasp.cli_library import library_group
from dexgrasp.grasping.protocol import PROTOCOLS

__all__ = ["library_check"]


@library_group.command("check")
@click.argument("files", nargs=-1, required=True, type=click.Path(dir_okay=False))
@click.option("--protocol", default="dexgrasp", show_default=True,
              type=click.Choice(list(PROTOCOLS)),
              help="Validation protocol (see grasp_library/README.md).")
@click.option("--render", type=click.Path(file_okay=False), default=None,
              help="Also save a picture of each grasped state into this folder.")
@click.option("--motors", default="on", show_default=True,
              type=click.Choice(["on", "off", "off-after-grasp"]),
              help="Motor supply (a negative control): on; off from the start; off from the "
                   "object's release.")
@click.option("--spec", type=click.Path(dir_okay=False, exists=True), default=None,
              help="Hand description to check with (default: the built-in hand; the library "
                   "is written for it).")
@click.option("--json", "as_json", is_flag=True, help="Machine-readable output.")
def library_check(files, protocol, render, motors, spec, as_json):
    """Validate POSTURE_FILE... in simulation (collision check, contacts, disturbances)."""
    from pathlib import Path

    from dexgrasp.experiments.kinds.common import kinematics_from_config
    from dexgrasp.grasping.check import (
        LOST_AT_REST,
        MOVED_WHILE_CLOSING,
        OBJECT_HEIGHT_M,
        check_posture,
    )
    from dexgrasp.library.posture import load_posture
    postures = [load_posture(f) for f in files]  # every file valid before any rollout
    kin = kinematics_from_config({"hand": {"spec": spec}}) if spec else None
    out, failed = [], 0
    for f, post in zip(files, postures, strict=True):
        res, r = check_posture(post, protocol, keep_open=True, motors=motors, kin=kin)
        try:
            if render:
                from dexgrasp.sim.camera import save_png, snapshot
                img = snapshot(r.cid, [0, 0, OBJECT_HEIGHT_M])
                save_png(img, Path(render) / f"{Path(f).stem}.png")
        finally:
            r.close()
        d = res.to_dict()
        d["file"] = f
        out.append(d)
        failed += not res.passed
        if not as_json:
            fmt = (lambda v, u: "-" if v is None else f"{v:.1f} {u}")  # noqa: E731
            margin = res.contact_margin_n
            click.echo(f"{'PASS' if res.passed else 'FAIL'}  {f}  drift {fmt(res.drift_mm, 'mm')}"
                       f"  rot {fmt(res.rotation_deg, 'deg')}  pen "
                       f"{fmt(res.penetration_mm, 'mm')}  eps "
                       f"{'-' if res.epsilon is None else f'{res.epsilon:.4f}'}  weakest "
                       f"contact {'-' if margin is None else f'{margin:.3g} N'}  release "
                       f"shift {fmt(res.release_shift_mm, 'mm')}")
            for why in res.reasons:
                click.echo(f"      {why}")
            if res.rest_drift_mm is not None and not any(
                    r.startswith(LOST_AT_REST) for r in res.reasons):
                who = ("the offset the closing made fails it" if any(
                    r.startswith(MOVED_WHILE_CLOSING) for r in res.reasons)
                    else "the pushes lost it")
                click.echo(f"      no-push control: held within {res.rest_drift_mm:.1f} mm, "
                           f"{res.rest_rotation_deg:.1f} deg of the settled grasp ({who})")
            push = None if res.passed else _release_push_line(res)
            if push:
                click.echo(f"      {push}")
            press = None if res.passed else _self_press_line(res)
            if press:
                click.echo(f"      {press}")
            cmd = _keyframe_collision_line(res)
            if cmd:
                click.echo(f"      {cmd}")
    if as_json:
        click.echo(json.dumps(out, indent=2, default=str))
    if failed:
        raise click.exceptions.Exit(1)


def _keyframe_collision_line(res) -> str | None:
    """The posture's own keyframes that command hand links into each other (deepest three),
    as a note under the result line (``None``: none do)."""
    hits = sorted(res.keyframe_self_collisions or (), key=lambda h: -h[3])
    if not hits:
        return None
    each = ", ".join(f"{st}: {a}-{b} {d:.2f} mm" for st, a, b, d in hits[:3])
    more = f" and {len(hits) - 3} more" if len(hits) > 3 else ""
    return f"note: the keyframes command hand links into each other (python-fcl): {each}{more}"


#: ``library check`` names the links that press each other when they do with more than this [N]
SELF_PRESS_N = 10.0


def _self_press_line(res) -> str | None:
    """Which of the hand's own links press each other at the end of the squeeze (strongest
    three pairs, [N]): a digit held back by its neighbour rather than by the object, or an
    abduction servo back-driven by it (``None``: under ``SELF_PRESS_N`` in all)."""
    pairs = res.hand_self_contact_pairs_n or {}   # strongest first (check._self_contacts)
    total = sum(pairs.values())
    if total < SELF_PRESS_N:
        return None
    top = list(pairs.items())
    each = ", ".join(f"{k.replace('/', '-')} {v:.1f} N" for k, v in top[:3])
    more = f" and {len(top) - 3} more" if len(top) > 3 else ""
    return f"at the squeeze the hand's links press each other with {total:.1f} N: {each}{more}"


#: ``library check`` names the digits' pushes when the fixture carried more than this [N]
RELEASE_PUSH_N = 2.0


def _release_push_line(res) -> str | None:
    """What the fixture was holding the object against when it let go: the net force and
    each digit's share [N, palm frame; +x palmar, +y radial, +z distal], strongest first, so
    a user sees whether any digit opposes the others (``None`` below ``RELEASE_PUSH_N``)."""
    if not res.release_net_force_n or res.release_net_force_n < RELEASE_PUSH_N:
        return None
    size = {d: float(np.linalg.norm(f)) for d, f in (res.release_digit_force_palm_n or {}).items()}
    each = ", ".join(f"{d} ({', '.join(f'{v:.1f}' for v in res.release_digit_force_palm_n[d])})"
                     for d in sorted(size, key=size.get, reverse=True) if size[d] > 0.01)
    return (f"at release the hand pushed the object with {res.release_net_force_n:.1f} N "
            f"(palm frame, N): {each}")
