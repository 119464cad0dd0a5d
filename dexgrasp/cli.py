"""The ``dexgrasp`` command line: thin click commands that parse, call one function, print.

Input errors (a bad file, name or range) print one line ``error: ...`` and exit with code 2;
see :mod:`dexgrasp.errors`.
"""

from __future__ import annotations

import json
import sys

import click
import numpy as np

from dexgrasp.errors import InputError

__all__ = ["main", "cli"]


def _dump(obj) -> str:
    return json.dumps(obj, indent=2, default=lambda o: o.tolist() if hasattr(o, "tolist") else
                      str(o))


def _kin(ctx):
    from dexgrasp.hand.spec import HandSpec
    from dexgrasp.kinematics import HandKinematics
    path = ctx.obj.get("spec") if ctx.obj else None
    spec = HandSpec.load(path) if path else HandSpec.default()
    return HandKinematics(spec)


def fmt(v) -> str:
    """A number or a [lo, hi] range, compactly."""
    return f"{v[0]:g}-{v[1]:g}" if isinstance(v, list) else f"{v:g}"


def _parse_assignments(values, what="NAME=DEG") -> dict[str, float]:
    out = {}
    for v in values:
        name, sep, num = v.partition("=")
        try:
            if not sep:
                raise ValueError
            out[name.strip()] = float(num)
        except ValueError:
            raise click.BadParameter(f"'{v}' is not {what}") from None
    return out


@click.group(context_settings={"help_option_names": ["-h", "--help"]})
@click.version_option(package_name="dexgrasp")
def cli():
    """dexgrasp: simulation-first grasp planner and experiment runner for the DexLink Hand."""


# ---- dexgrasp hand ... --------------------------------------------------------------------
@cli.group()
@click.option("--spec", type=click.Path(dir_okay=False), default=None,
              help="Hand description YAML (default: the built-in DexLink hand).")
@click.pass_context
def hand(ctx, spec):
    """Inspect, export and analyse the hand model."""
    ctx.ensure_object(dict)
    ctx.obj["spec"] = spec


@hand.command("info")
@click.option("--json", "as_json", is_flag=True, help="Machine-readable output.")
@click.pass_context
def hand_info(ctx, as_json):
    """Actuators, joints, dimensions, mass and cost (paper Table II)."""
    from dexgrasp.hand.info import hand_info as build
    info = build(_kin(ctx))
    if as_json:
        click.echo(_dump(info))
        return
    from dexgrasp.hand.info import format_info
    click.echo(format_info(info))


@hand.command("rom")
@click.option("--json", "as_json", is_flag=True, help="Machine-readable output.")
@click.pass_context
def hand_rom(ctx, as_json):
    """Range of motion derived from the actuator limits (paper Table III)."""
    from dexgrasp.analysis.rom import ROM_TOLERANCE_DEG, rom_table, rom_totals
    rows = rom_table(_kin(ctx))
    if as_json:
        click.echo(_dump([r.to_dict() for r in rows]))
        return
    click.echo(f"{'joint':18s} {'model':>7s} {'paper':>9s} {'human':>9s}  within "
               f"{ROM_TOLERANCE_DEG:g} deg")
    for r in rows:
        click.echo(f"{r.joint:18s} {r.model_deg:7.1f} {fmt(r.paper_deg):>9s} "
                   f"{fmt(r.human_deg):>9s}  {'yes' if r.within_tolerance else 'NO'}")
    for t in rom_totals(rows):
        click.echo(f"{'total ' + t['digit']:18s} {t['model_deg']:7.1f} {fmt(t['paper_deg']):>9s} "
                   f"{fmt(t['human_deg']):>9s}")


@hand.command("linkages")
@click.option("--json", "as_json", is_flag=True, help="Machine-readable output.")
@click.option("--plot", type=click.Path(dir_okay=False), default=None,
              help="Also write joint-vs-actuator curves to this PNG.")
@click.pass_context
def hand_linkages(ctx, as_json, plot):
    """Mechanism figures: ranges, closure residuals, transmission ratios, MCP decoupling."""
    from dexgrasp.analysis.linkages import linkage_report, plot_linkages
    kin = _kin(ctx)
    rep = linkage_report(kin)
    if plot:
        rep["plot"] = str(plot_linkages(kin, plot))
    if as_json:
        click.echo(_dump(rep))
        return
    for mech, figs in rep.items():
        if mech == "plot":
            click.echo(f"plot: {figs}")
            continue
        click.echo(mech)
        for k, v in figs.items():
            click.echo(f"  {k:40s} {v if not isinstance(v, float) else f'{v:.6g}'}")


@hand.command("export")
@click.option("--format", "fmt", type=click.Choice(["urdf"]), default="urdf", show_default=True)
@click.option("-o", "--out", "out_dir", type=click.Path(file_okay=False), required=True,
              help="Output directory (created).")
@click.option("--contact-margin-mm", type=click.FloatRange(0.0, 3.99), default=0.0,
              show_default=True,
              help="Write each phalanx's collision mesh this much smaller, for a simulator "
                   "that pads convex shapes by a margin (PyBullet's URDF loader: 1 mm), so "
                   "mesh plus margin is the true body; 0 writes the true bodies.")
@click.pass_context
def hand_export(ctx, fmt, out_dir, contact_margin_mm):
    """Write a self-contained hand model (URDF + meshes)."""
    from dexgrasp.hand.urdf import write_urdf
    path = write_urdf(_kin(ctx).spec, out_dir, contact_margin_m=contact_margin_mm * 1e-3)
    click.echo(str(path))


@hand.command("render")
@click.option("--actuators", "-a", multiple=True, metavar="NAME=DEG",
              help="Actuator angle in degrees; repeat, or give several separated by spaces.")
@click.option("--view", type=click.Choice(["front", "back", "side", "ulnar", "top", "iso"]),
              default="iso", show_default=True)
@click.option("--size", default="640x480", show_default=True, help="Image size WxH in pixels.")
@click.option("-o", "--out", "out_png", type=click.Path(dir_okay=False), required=True)
@click.pass_context
def hand_render(ctx, actuators, view, size, out_png):
    """Pose the hand in actuator space and render it offscreen (TinyRenderer) to a PNG."""
    from dexgrasp.sim.render import render_hand
    values = _parse_assignments([t for a in actuators for t in a.split()])
    try:
        w, h = (int(v) for v in size.lower().split("x"))
    except ValueError:
        raise click.BadParameter(f"'{size}' is not WxH", param_hint="--size") from None
    kin = _kin(ctx)
    kin.actuators_to_joints(kin.actuator_vector(values))  # names and ranges, before any I/O
    path = render_hand(kin.spec, values, view, out_png, width=w, height=h)
    click.echo(str(path))


@hand.command("workspace")
@click.option("--samples", default=20000, show_default=True, type=click.IntRange(min=100))
@click.option("--seed", default=0, show_default=True, type=int)
@click.option("-o", "--out", "out_dir", type=click.Path(file_okay=False), required=True)
@click.option("--json", "as_json", is_flag=True, help="Machine-readable output.")
@click.pass_context
def hand_workspace(ctx, samples, seed, out_dir, as_json):
    """Sampled fingertip workspaces, hull volumes, thumb opposition volumes and plots."""
    from dexgrasp.analysis.workspace import run_workspace
    res = run_workspace(_kin(ctx), samples, seed, out_dir)
    if as_json:
        click.echo(_dump(res))
        return
    click.echo(_dump(res))


@hand.command("kapandji")
@click.option("--seed", default=0, show_default=True, type=int)
@click.option("--tol-mm", default=5.0, show_default=True, type=click.FloatRange(min=0.1),
              help="Contact tolerance between thumb pad and target point [mm].")
@click.option("--json", "as_json", is_flag=True, help="Machine-readable output.")
@click.pass_context
def hand_kapandji(ctx, seed, tol_mm, as_json):
    """Kapandji opposition test done kinematically (score 0-10)."""
    from dexgrasp.analysis.kapandji import kapandji_test
    res = kapandji_test(_kin(ctx), seed=seed, tol_mm=tol_mm)
    d = res.to_dict()
    if as_json:
        click.echo(_dump(d))
        return
    for loc in d["locations"]:
        click.echo(f"{loc['index']:2d} {loc['name']:40s} {loc['distance_mm']:7.2f} mm  "
                   f"{'reached' if loc['reached'] else 'NOT reached'}")
    click.echo(f"Kapandji score: {d['score']}/10 (tolerance {d['tolerance_mm']:g} mm)")


@hand.command("wrap")
@click.option("--diameter-mm", "diameters", multiple=True,
              type=click.FloatRange(min=1.0, max=200.0),
              help="Bar diameter [mm]; repeat.  [default: 10, 15, 20, 25, 30, 40, 50, 60]")
@click.option("--mu", type=click.FloatRange(min=0.0, min_open=True), default=None,
              help="Friction coefficient of the epsilon (default: the world configuration's).")
@click.option("--thumb", is_flag=True,
              help="Close the thumb too (its flexion from 0 at five abductions), for the "
                   "wrap it completes; by default it is left out, as if absent.")
@click.option("--all", "show_all", is_flag=True,
              help="Also list every placement tried, not only each diameter's best.")
@click.option("--json", "as_json", is_flag=True, help="Machine-readable output.")
@click.pass_context
def hand_wrap(ctx, diameters, mu, thumb, show_all, as_json):
    """Which bars the four fingers (with --thumb, and the thumb) can enclose against the palm.

    For each diameter a bar across the fingers (along the palm's +y) is seated on the open
    hand at heights along the palm (and held 4 and 8 mm above that seat), the fingers close
    on it GraspIt!-style, and the contacts' normals say whether it is enclosed (every planar
    motion of its cross-section presses into a link: escape < 0) or which sector of
    directions lets it out. Kinematic (python-fcl); a palm grasp without the thumb (Feix #15
    Fixed Hook; #5 Light Tool, whose thumb is optional) holds with gravity off only if
    enclosed. See dexgrasp.analysis.wrap_envelope."""
    from dexgrasp.analysis.wrap_envelope import DEFAULT_DIAMETERS_MM, wrap_envelope
    res = wrap_envelope(_kin(ctx), diameters_mm=diameters or DEFAULT_DIAMETERS_MM, mu=mu,
                        thumb=thumb)
    d = res.to_dict()
    if not show_all:
        d.pop("placements")
    if as_json:
        click.echo(_dump(d))
        return
    who = "the thumb closing too" if thumb else "the thumb left out"
    click.echo(f"bar across the four fingers, {who}; "
               "palm frame: z along the palm (distal), x its normal; directions in the x-z "
               "plane: 0 deg = away from the palm, 90 = distal, 180 = into the palm, 270 = "
               f"towards the wrist; epsilon with mu {d['mu']:g}")

    def line(b):
        way = ("enclosed" if b["enclosed"] else
               f"open {b['open_deg']:5.1f} deg towards {b['open_middle_deg']:5.1f} deg"
               if b["open_middle_deg"] is not None else "open along a line")
        return (f"{b['diameter_mm']:11.1f}  {b['z_mm']:6.1f}  {b['x_mm']:6.1f}  "
                f"{b['escape']:+7.3f}  {way:38s}  {b['epsilon']:7.4f}  "
                f"{len(b['contact_links']):2d}  {', '.join(b['contact_links'])}")
    head = ("diameter_mm    z_mm    x_mm   escape  enclosure                               "
            "epsilon   n  contacts")
    click.echo(head)
    for b in d["best"]:
        click.echo(line(b))
    for dm in d["unplaced_diameters_mm"]:
        click.echo(f"{dm:11.1f}  no placement: the open thumb lies inside the bar at every "
                   "start")
    if show_all:
        click.echo("every placement:")
        click.echo(head)
        for b in d["placements"]:
            click.echo(line(b))


@hand.command("opposition")
@click.option("--gap-mm", "gaps", multiple=True, type=click.FloatRange(min=1.0, max=120.0),
              help="Pinch width between the pads [mm]; repeat.  [default: 5, 20, 40]")
@click.option("--mu", type=click.FloatRange(min=0.0, min_open=True), default=None,
              help="Friction coefficient of the cones (default: the world configuration's).")
@click.option("--seed", default=0, show_default=True, type=int)
@click.option("--starts", default=16, show_default=True, type=click.IntRange(min=1),
              help="Seeded multi-starts per finger and gap.")
@click.option("--json", "as_json", is_flag=True, help="Machine-readable output.")
@click.pass_context
def hand_opposition(ctx, gaps, mu, seed, starts, as_json):
    """Best pad-to-pad pinch of the thumb with each finger against the friction cone."""
    from dexgrasp.analysis.opposition import DEFAULT_GAPS_MM, facing_axes, pinch_opposition
    kin = _kin(ctx)
    res = pinch_opposition(kin, gaps_mm=gaps or DEFAULT_GAPS_MM, mu=mu, seed=seed,
                           n_starts=starts)
    d = res.to_dict()
    d["facing_axis_from_palm_z_deg"] = facing_axes(kin, seed=seed)
    if as_json:
        click.echo(_dump(d))
        return
    click.echo(f"friction mu {d['mu']:g}: cone half-angle {d['cone_half_angle_deg']:.1f} deg "
               "(a pinch holds by friction when both angles are below it)")
    click.echo("finger  gap_mm  thumb_angle_deg  finger_angle_deg  margin_deg  others  "
               "collision-free")
    for pr in d["pinches"]:
        click.echo(f"{pr['finger']:7s} {pr['gap_mm']:6.1f}  {pr['thumb_angle_deg']:15.1f}  "
                   f"{pr['finger_angle_deg']:16.1f}  {pr['margin_deg']:+10.1f}  "
                   f"{pr['others']:6s}  "
                   f"{_pinch_hits(pr)}")
    click.echo("exact-facing axis (thumb x finger flexion axes) from the palm's +z over the "
               "workspace, median / 95% / max [deg]:")
    for f, a in d["facing_axis_from_palm_z_deg"].items():
        click.echo(f"  {f:7s} {a['median_deg']:5.1f} / {a['p95_deg']:5.1f} / {a['max_deg']:5.1f}")


# ---- dexgrasp design ... ------------------------------------------------------------------
@cli.group()
def design():
    """Mechanism synthesis."""


@design.command("fit-linkage")
@click.option("--seed", default=7, show_default=True, type=int)
@click.option("--l-j-mm", type=click.FloatRange(min=1.0), default=None,
              help="Proximal phalanx length (default: from the hand spec).")
@click.option("--spec", type=click.Path(dir_okay=False), default=None)
@click.option("--json", "as_json", is_flag=True, help="Machine-readable output.")
def design_fit_linkage(seed, l_j_mm, spec, as_json):
    """Fit the crossed four-bar (PIP-DIP) to the human coupling; prints shipped parameters."""
    from dexgrasp.design.fit_linkage import fit_crossed_fourbar
    from dexgrasp.hand.spec import HandSpec
    hs = HandSpec.load(spec) if spec else HandSpec.default()
    lj = l_j_mm if l_j_mm is not None else hs.finger.lengths[0] * 1e3
    res = fit_crossed_fourbar(lj, seed=seed).to_dict()
    shipped = {k: round(v * 1e3, 3) if k.startswith("l_") else v
               for k, v in hs.crossed_fourbar.items()}
    res["matches_spec"] = bool(
        all(abs(res[f"{k}_mm"] - shipped[k]) < 1e-9 for k in ("l_m", "l_p", "l_d", "l_j")) and
        abs(res["theta_m0_deg"] - np.degrees(hs.crossed_fourbar["theta_m0"])) < 1e-6 and
        abs(res["stroke_deg"] - np.degrees(hs.crossed_fourbar["stroke"])) < 1e-6 and
        res["branch"] == hs.crossed_fourbar["branch"])
    if as_json:
        click.echo(_dump(res))
        return
    for k, v in res.items():
        click.echo(f"{k:22s} {v if not isinstance(v, float) else f'{v:.6g}'}")


@design.command("thumb-mount")
@click.option("--seed", default=4, show_default=True, type=int)
@click.option("--maxiter", default=12, show_default=True, type=click.IntRange(0, 1000),
              help="Differential-evolution generations after the initial population.")
@click.option("--popsize", default=10, show_default=True, type=click.IntRange(2, 100))
@click.option("--workers", default=1, show_default=True, type=click.IntRange(1, 64),
              help="Processes (the result does not depend on them).")
@click.option("--json", "as_json", is_flag=True, help="Machine-readable output.")
def design_thumb_mount(seed, maxiter, popsize, workers, as_json):
    """Search the thumb's CMC mount and abduction axis for pad-to-pad opposition (slow: about
    20 min at the defaults on 2 workers). See dexgrasp.design.thumb_mount."""
    from dexgrasp.design.thumb_mount import search_thumb_mount
    log = None if as_json else (lambda m: click.echo(m, err=True))
    res = search_thumb_mount(seed=seed, maxiter=maxiter, popsize=popsize, workers=workers,
                             log=log)
    if as_json:
        click.echo(_dump(res))
        return
    m = res["mount"]
    click.echo(f"thumb mount  xyz_mm {m['xyz_mm']}  rpy_deg {m['rpy_deg']}")
    click.echo(f"cmc_abd_axis {res['cmc_abd_axis']}  (thumb base frame)")
    click.echo(f"cost {res['cost']:.2f}; rest pose x_max {res['rest_x_max_mm']:.1f} mm, "
               f"y_max {res['rest_y_max_mm']:.1f} mm")
    for r in res["pinches"]:
        click.echo(f"  {r['finger']:7s} gap {r['gap_mm']:5.1f} mm  "
                   f"margin {r['margin_deg']:+6.1f} deg")


def main(argv=None) -> int:
    """Console entry point; input errors -> one line on stderr and exit code 2."""
    try:
        rc = cli.main(args=argv, prog_name="dexgrasp", standalone_mode=False)
    except click.exceptions.Abort:
        click.echo("aborted", err=True)
        return 130
    except click.ClickException as exc:
        exc.show()
        return exc.exit_code
    except InputError as exc:
        click.echo(f"error: {exc}", err=True)
        return exc.exit_code
    except KeyboardInterrupt:
        return 130
    return rc if isinstance(rc, int) else 0


from dexgrasp.cli_run import compare_cmd, report_cmd, run_group  # noqa: E402

cli.add_command(run_group)
cli.add_command(report_cmd)
cli.add_command(compare_cmd)
cli.add_command(__import__("dexgrasp.cli_library").cli_library.library_group)
__import__("dexgrasp.cli_grasp")  # adds `library check` to the library group
cli.add_command(__import__("dexgrasp.cli_plan").cli_plan.plan_group)
cli.add_command(__import__("dexgrasp.cli_objects").cli_objects.objects_group)


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())


def _pinch_hits(pr) -> str:
    if pr["collision_free"]:
        return "yes"
    hits = ", ".join(f"{a}-{b} {d:g} mm" for a, b, d in pr["collisions"])
    return f"NO, none found; best shown: {hits}"
