"""``dexgrasp plan``: plan grasps in simulation (tune a posture file; adapt a grasp type to a
new object). See :mod:`dexgrasp.grasping.plan`."""

from __future__ import annotations

import copy
import json

import click

from dexgrasp.grasping.approach import DEFAULT_MARGIN_MM, PALM_MARGIN_MM
from dexgrasp.grasping.pregrasp import DEFAULT_CLEARANCE_MM
from dexgrasp.grasping.protocol import PROTOCOLS
from dexgrasp.hand.names import ACTUATOR_NAMES

__all__ = ["plan_group"]

_PROTOCOLS = click.Choice(list(PROTOCOLS))
_PAD_OPTION = click.option(
    "--pad/--no-pad", "pad", default=None,
    help="Re-plan the grasp with the pad planner (`plan pad`) and keep it when it is "
         "collision-free with every pad within 3 mm of the object. Default: for "
         "pad-opposition types only.")


@click.group("plan")
def plan_group():
    """Plan grasps in simulation: tune postures, adapt grasp types to objects."""


@plan_group.command("tune")
@click.argument("files", nargs=-1, required=True, type=click.Path(dir_okay=False))
@click.option("--protocol", default="dexgrasp", show_default=True, type=_PROTOCOLS,
              help="Validation protocol the search optimises and the result is judged by.")
@click.option("--budget", default=16, show_default=True, type=click.IntRange(1, 500),
              help="Screening rollouts per posture (then one full-protocol check).")
@click.option("--seed", default=0, show_default=True, type=int,
              help="Seed of the random part of the search.")
@click.option("--workers", default=1, show_default=True, type=click.IntRange(1, 64))
@click.option("--write", is_flag=True,
              help="Write the best candidate back into each file (only if it improves it).")
@click.option("--log", "log_path", type=click.Path(dir_okay=False), default=None,
              help="Write every screened candidate of every posture here (JSON lines).")
@click.option("--spec", "spec", type=click.Path(dir_okay=False, exists=True), default=None,
              help="Hand description to tune for (default: the built-in hand).")
@click.option("--robust", "robust", default=0, show_default=True, type=click.IntRange(0, 20),
              help="A pass counts only if this many repeats with the palm shifted by seeded "
                   "noise pass too (not counted in --budget).")
@click.option("--robust-noise-mm", default=0.5, show_default=True,
              type=click.FloatRange(0.0, 20.0),
              help="Standard deviation of --robust's palm shift per palm axis [mm].")
@click.option("--json", "as_json", is_flag=True, help="Machine-readable output.")
def plan_tune(files, protocol, budget, seed, workers, write, log_path, spec, robust,
              robust_noise_mm, as_json):
    """Search squeeze, finger spread and palm offset of POSTURE_FILE... until it passes.

    With --robust N a candidate passes only if N palm-shifted repeats pass as well: a grasp
    that passes by a thread can fail on another CPU (rollouts are chaotic), so ask for one
    that holds around its pose. Exit 0 when every posture passes the full protocol (and its
    repeats) after tuning, 1 otherwise."""
    from dexgrasp.grasping.plan import save_log, tune_many
    from dexgrasp.library.posture import load_posture
    for f in files:
        load_posture(f)  # every file valid before any rollout
    log = None if as_json else (lambda m: click.echo(m, err=True))
    results = tune_many(list(files), protocol=protocol, budget=budget, seed=seed,
                        write=write, workers=workers, log=log, spec=spec,
                        robust_repeats=robust, robust_noise_mm=robust_noise_mm)
    if log_path:
        save_log(results, log_path)
    if as_json:
        click.echo(json.dumps([{"file": r.file, "passed": r.passed, "best": r.best.label(),
                                "written": r.written,
                                "screened": sum(not t["full_protocol"] for t in r.trials),
                                "reasons": r.result["reasons"],
                                "drift_mm": r.result["drift_mm"],
                                "epsilon": r.result["epsilon"],
                                "robust": r.robust} for r in results],
                              indent=2, default=str))
    else:
        for r in results:
            click.echo(f"{'PASS' if r.passed else 'FAIL'}  {r.file}  {r.best.label()}"
                       f"{'  (written)' if r.written else ''}")
            for why in r.result["reasons"]:
                click.echo(f"      {why}")
            if r.robust:
                click.echo(f"      {r.robust['passed']} of {r.robust['repeats']} repeats with "
                           f"the palm shifted by N(0, {r.robust['noise_mm']:g} mm) pass")
    if not all(r.passed for r in results):
        raise click.exceptions.Exit(1)


@plan_group.command("adapt")
@click.argument("obj", metavar="OBJECT")
@click.option("--type", "feix_type", default=None,
              help="Feix grasp type: id 1..33 or name (its posture in --library is the "
                   "template). Required unless --from.")
@click.option("--from", "from_file", type=click.Path(dir_okay=False, exists=True),
              default=None,
              help="Start from this posture file instead: a grasp that holds another object "
                   "(e.g. grasp_library/daily_opposed_thumb/09_palmar_pinch__credit_card.yaml"
                   "), its palm pose and keyframes adapted to OBJECT. The file's grasp type "
                   "is kept (--type, if given, must name it); --as-type still applies.")
@click.option("--library", type=click.Path(file_okay=False), default=None,
              help="Template folder (default grasp_library/feix).")
@click.option("--out-dir", type=click.Path(file_okay=False), default="grasp_library/daily",
              show_default=True, help="Where NN_name__OBJECT.yaml is written.")
@click.option("--tune/--no-tune", default=True, show_default=True,
              help="Tune the adapted posture in simulation (dexgrasp plan tune).")
@click.option("--budget", default=10, show_default=True, type=click.IntRange(1, 500))
@click.option("--seed", default=0, show_default=True, type=int)
@click.option("--spec", "spec", type=click.Path(dir_okay=False, exists=True), default=None,
              help="Hand description to fit and tune for (default: the built-in hand); use "
                   "with a --library written for it.")
@_PAD_OPTION
@click.option("--as-type", "as_type", default=None,
              help="Write the result as this Feix grasp type (id or name): its attributes and "
                   "expected contacts from its posture in --library, which decide the digits "
                   "that close and what the validation judges; the --type posture gives "
                   "only the starting shape. For a type whose own posture fails on its "
                   "object, started from a related type that holds a similar object.")
def plan_adapt(obj, feix_type, from_file, library, out_dir, tune, budget, seed, spec, pad,
               as_type):
    """Adapt a grasp type's library posture (or, with --from, any posture file) to OBJECT
    (kinematic fit, then tuning). The template's palm pose is moved to the object's size and
    each contact digit closes along the template's path until it touches; a pad-opposition
    type is then re-planned by the pad planner (see --pad). See dexgrasp.grasping.adapt."""
    from dexgrasp.grasping.adapt import write_adapted
    from dexgrasp.library.feix import feix_grasp
    from dexgrasp.library.posture import find_posture, load_posture
    from dexgrasp.objects.catalog import load_catalog
    if obj not in load_catalog():
        from dexgrasp.errors import UnknownNameError
        raise UnknownNameError("object", obj, list(load_catalog()))
    if from_file is None and feix_type is None:
        raise click.UsageError("give the grasp type (--type) or a posture file (--from)")
    if from_file is not None:
        tpl = load_posture(from_file)             # a file error: file:line: field: message
        asked = feix_grasp(feix_type) if feix_type is not None else None
        if asked is not None and asked.id != tpl.feix.id:
            raise click.BadParameter(f"{from_file} is Feix #{tpl.feix.id} {tpl.feix.name}, "
                                     f"not #{asked.id} {asked.name}", param_hint="'--type'")
    else:
        tpl = find_posture(feix_type, library)    # id, name or stem: feix_grasp parses it
    typed = None
    if as_type is not None:
        target = find_posture(as_type, library)
        typed = target.path
        if _contact_rule(target) == _contact_rule(tpl) and target.feix.id != tpl.feix.id:
            click.echo(f"note: #{tpl.feix.id} {tpl.feix.name} and #{target.feix.id} "
                       f"{target.feix.name} expect the same contacts, so the validation "
                       f"cannot tell the written type from the starting shape; judge the "
                       f"grasp's shape yourself", err=True)
    path = write_adapted(tpl.path, obj, out_dir, kin=_kin(spec) if spec else None, pad=pad,
                         seed=seed, as_type=typed)
    load_posture(path)
    click.echo(f"wrote {path}")
    if tune:
        from dexgrasp.grasping.plan import tune_posture
        r = tune_posture(path, budget=budget, seed=seed, write=True, spec=spec)
        click.echo(f"{'PASS' if r.passed else 'FAIL'}  {path}  {r.best.label()}")
        for why in r.result["reasons"]:
            click.echo(f"      {why}")
        if not r.passed:
            raise click.exceptions.Exit(1)


def _contact_rule(posture) -> set:
    """A posture's expected contacts as comparable tuples (the links as a set)."""
    return {(g.vf, frozenset(g.links), g.min, g.min_digits, g.region, g.extended)
            for g in posture.expected_contacts}


@plan_group.command("daily")
@click.option("--out-dir", type=click.Path(file_okay=False), default="grasp_library/daily",
              show_default=True)
@click.option("--library", type=click.Path(file_okay=False), default=None,
              help="Template folder (default grasp_library/feix).")
@click.option("--only", multiple=True, help="Only these objects (repeatable).")
@click.option("--tune/--no-tune", default=True, show_default=True)
@click.option("--budget", default=8, show_default=True, type=click.IntRange(1, 500))
@click.option("--seed", default=0, show_default=True, type=int)
@click.option("--workers", default=1, show_default=True, type=click.IntRange(1, 64))
@click.option("--prefer-passing", "feix_run", type=click.Path(file_okay=False, exists=True),
              default=None, help="A feix_taxonomy run directory: give each object the first "
                                 "of its listed types whose library posture passed there.")
@click.option("--log", "log_path", type=click.Path(dir_okay=False), default=None)
@click.option("--spec", "spec", type=click.Path(dir_okay=False, exists=True), default=None,
              help="Hand description to fit and tune for (default: the built-in hand); use "
                   "with a --library written for it.")
@_PAD_OPTION
@click.option("--search", is_flag=True,
              help="Judge each object's adapted posture by the full protocol and, where it "
                   "fails, adapt the object's next listed type (among those that passed in "
                   "--prefer-passing), keeping the first that passes (each candidate tuned "
                   "first with --tune).")
@click.option("--protocol", default="dexgrasp", show_default=True,
              type=_PROTOCOLS, help="Validation protocol of --search.")
@click.option("--transfer-from", "transfer_run", type=click.Path(file_okay=False, exists=True),
              default=None,
              help="With --search: an experiment run of posture files (e.g. a daily_objects "
                   "run). Where the library's own postures fail, also adapt the grasps that "
                   "held other objects there by one of the object's listed types, the "
                   "nearest in size first (kinematically; no pad re-plan).")
@click.option("--transfer-max", default=2, show_default=True, type=click.IntRange(1, 20),
              help="With --transfer-from: grasps tried per listed type.")
@click.option("--json", "as_json", is_flag=True, help="With --search: machine-readable output.")
def plan_daily(out_dir, library, only, tune, budget, seed, workers, feix_run, log_path, spec,
               pad, search, protocol, transfer_run, transfer_max, as_json):
    """Build the daily-object library: every daily object of objects/catalog.yaml with the
    first Feix type its entry lists (or, with --prefer-passing, the first that passed),
    adapted from the grasp library and tuned. With --search the types are tried in the
    catalog's order until one holds the object (see --search); it reports per object the
    types tried, pass or fail, drift [mm] and the type kept, and exits 1 if an object has
    no passing type."""
    from pathlib import Path

    from dexgrasp.grasping.adapt import daily_assignments, write_adapted
    from dexgrasp.grasping.plan import save_log, tune_many
    from dexgrasp.library.posture import find_posture
    ids = None
    if feix_run:
        from dexgrasp.experiments.runner import read_trials
        ids = {int(r["trial_id"][:2]) for r in read_trials(Path(feix_run) / "trials.jsonl")
               if r.get("passed") and r["trial_id"][:2].isdigit()}
        click.echo(f"types that passed in {feix_run}: {sorted(ids)}", err=True)
    if transfer_run and not search:
        raise click.UsageError("--transfer-from needs --search")
    if transfer_run and not (Path(transfer_run) / "trials.jsonl").is_file():
        raise click.BadParameter(f"{transfer_run} holds no trials.jsonl (not a run directory)",
                                 param_hint="'--transfer-from'")
    if search:
        _daily_search(out_dir, library, only, tune, budget, seed, workers, ids, spec, pad,
                      protocol, as_json, transfer_run, transfer_max)
        return
    pairs = [(o, i) for o, i in daily_assignments(ids) if not only or o in only]
    paths = []
    kin = _kin(spec) if spec else None
    for o, i in pairs:
        for old in Path(out_dir).glob(f"*__{o}.yaml"):   # the object's earlier posture
            old.unlink()
        paths.append(write_adapted(find_posture(i, library).path, o, out_dir, kin=kin, pad=pad,
                                   seed=seed))
        click.echo(f"wrote {paths[-1]}", err=True)
    if not tune:
        return
    results = tune_many([str(p) for p in paths], budget=budget, seed=seed, write=True,
                        workers=workers, log=lambda m: click.echo(m, err=True), spec=spec)
    if log_path:
        save_log(results, log_path)
    n = sum(r.passed for r in results)
    for r in results:
        click.echo(f"{'PASS' if r.passed else 'FAIL'}  {Path(r.file).name}  {r.best.label()}")
    click.echo(f"{n}/{len(results)} pass after tuning")


def _daily_search(out_dir, library, only, tune, budget, seed, workers, ids, spec, pad,
                  protocol, as_json, transfer_run=None, transfer_max=2):
    """``plan daily --search``: :func:`dexgrasp.grasping.adapt.search_daily_types` per
    object, ``workers`` objects at a time."""
    from dexgrasp.errors import UnknownNameError
    from dexgrasp.grasping.adapt import (
        daily_type_order,
        search_daily_types,
        transfer_templates,
        tried_label,
    )
    order = daily_type_order(ids)
    for o in only:
        if o not in order:
            raise UnknownNameError("daily object", o, list(order))
    from dexgrasp.objects.catalog import load_catalog
    cat = load_catalog()
    jobs = [(o, types, transfer_templates(o, cat[o].feix, transfer_run, transfer_max)
             if transfer_run else []) for o, types in order.items() if not only or o in only]
    kw = {"library": library, "spec": spec, "protocol": protocol, "seed": seed, "pad": pad,
          "tune": tune, "budget": budget}

    def line(r) -> str:
        tried = ", ".join(f"{tried_label(t)} {'PASS' if t['passed'] else 'FAIL'}"
                          + (f" (drift {t['drift_mm']:.1f} mm)"
                             if t["drift_mm"] is not None else "") for t in r["tried"])
        return f"{'PASS' if r['passed'] else 'FAIL'}  {r['object']}: {tried}; kept {r['kept']}"

    if workers <= 1 or len(jobs) <= 1:
        rows = []
        for o, t, tr in jobs:
            rows.append(search_daily_types(o, t, out_dir, transfer=tr, **kw))
            click.echo(line(rows[-1]), err=True)      # progress; each file is written already
    else:
        from concurrent.futures import ProcessPoolExecutor, as_completed
        with ProcessPoolExecutor(max_workers=workers) as ex:
            futs = {ex.submit(search_daily_types, o, t, out_dir, transfer=tr, **kw): o
                    for o, t, tr in jobs}
            done = {}
            for f in as_completed(futs):
                done[futs[f]] = f.result()
                click.echo(line(done[futs[f]]), err=True)
            rows = [done[o] for o, _, _ in jobs]
    if as_json:
        click.echo(json.dumps(rows, indent=2))
    else:
        for r in rows:
            click.echo(line(r))
        click.echo(f"{sum(r['passed'] for r in rows)}/{len(rows)} objects held")
    if not all(r["passed"] for r in rows):
        raise click.exceptions.Exit(1)


@plan_group.command("thumb")
@click.argument("files", nargs=-1, required=True, type=click.Path(dir_okay=False))
@click.option("--retarget-from", "src_spec", default=None,
              type=click.Path(dir_okay=False, exists=True),
              help="Hand description the files were written for: land every keyframe's thumb "
                   "pad where that hand put it.")
@click.option("--seat", is_flag=True,
              help="Instead close the thumb onto the object: its pad on the object's surface "
                   "facing it at the grasp, the palm, object and fingers kept.")
@click.option("--standoff-mm", default=1.0, show_default=True, type=click.FloatRange(0, 10),
              help="With --seat: the pad's distance outside the object's surface at the grasp "
                   "[mm].")
@click.option("--squeeze-deg", default=8.0, show_default=True, type=click.FloatRange(0, 30),
              help="With --seat: how far the squeeze closes the thumb's flexion past the grasp "
                   "[deg].")
@click.option("--spec", "dst_spec", type=click.Path(dir_okay=False, exists=True), default=None,
              help="Hand description to solve for (default: the built-in hand).")
@click.option("--seed", default=0, show_default=True, type=int)
@click.option("--write", is_flag=True, help="Write the re-solved thumb into each file.")
@click.option("--json", "as_json", is_flag=True, help="Machine-readable output.")
def plan_thumb(files, src_spec, seat, standoff_mm, squeeze_deg, dst_spec, seed, write, as_json):
    """Re-solve the thumb of POSTURE_FILE... (kinematic; python-fcl collisions), one of:

    --retarget-from HAND: for another hand, every keyframe's thumb pad lands where HAND put
    it. Reports per file the worst keyframe's pad position error [mm], pad normal error [deg]
    and thumb penetration into the hand [mm].

    --seat: the thumb closes onto the object (the side of a wrap, a lateral or a stick
    grasp): at the grasp its pad lies --standoff-mm outside the object's surface facing it,
    no thumb link in the object or the hand; the pregrasp opens the thumb's flexion 25 deg,
    the squeeze closes it --squeeze-deg past the grasp. Reports the pad's distance [mm], its normal
    against the direction to the surface [deg] and the worst thumb penetration [mm].

    Judge the result with `dexgrasp library check`. See dexgrasp.grasping.thumb."""
    from dexgrasp.grasping.thumb import retarget_thumb, seat_thumb
    if bool(src_spec) == seat:
        raise click.UsageError("give exactly one of --retarget-from FILE and --seat")
    if seat:
        _resolve_files(files, dst_spec, write, as_json,
                       lambda data, dst, hc: seat_thumb(data, dst, hc, standoff_mm=standoff_mm,
                                                        squeeze_deg=squeeze_deg, seed=seed),
                       lambda fit: fit._asdict(),
                       lambda fit: (f"pad {fit.distance_mm:.2f} mm from the surface, normal "
                                    f"{fit.normal_deg:.1f} deg off, penetration "
                                    f"{fit.penetration_mm:.2f} mm"))
        return
    src = _kin(src_spec)
    _resolve_files(files, dst_spec, write, as_json,
                   lambda data, dst, hc: retarget_thumb(data, src, dst, hc, seed=seed),
                   lambda fits: {"keyframes": [f._asdict() for f in fits]},
                   lambda fits: (f"worst pad error {max(f.pos_err_mm for f in fits):.1f} mm, "
                                 f"normal {max(f.normal_err_deg for f in fits):.1f} deg, "
                                 f"penetration {max(f.penetration_mm for f in fits):.2f} mm"))


@plan_group.command("pad")
@click.argument("files", nargs=-1, required=True, type=click.Path(dir_okay=False))
@click.option("--spec", "dst_spec", type=click.Path(dir_okay=False, exists=True), default=None,
              help="Hand description to plan for (default: the built-in hand).")
@click.option("--seed", default=0, show_default=True, type=int)
@click.option("--with-digit", "extra", multiple=True,
              type=click.Choice(["index", "middle", "ring", "little"]),
              help="Also plan this finger onto the object, though no expected-contact group "
                   "lists it (a supporting digit, like the index on a writing tripod's pen); "
                   "the expected contacts are kept. Repeatable.")
@click.option("--side", "sides", multiple=True, metavar="LINK:FACE",
              help="That digit touches with the side of a phalanx instead of its pad: LINK a "
                   "phalanx (index_middle, thumb_proximal, ...), FACE palmar, dorsal, radial "
                   "or ulnar (e.g. index_middle:radial for a lateral pinch). Repeatable, one "
                   "per digit.")
@click.option("--hold", "holds", multiple=True, metavar="ACTUATOR=DEG",
              help="Hold this actuator of a contact digit at DEG [deg] in every keyframe "
                   "instead of solving it (e.g. the fingers' abductions kept apart: "
                   "--hold index_abd=4 --hold middle_abd=0). Repeatable.")
@click.option("--write", is_flag=True, help="Write the planned grasp into each file.")
@click.option("--json", "as_json", is_flag=True, help="Machine-readable output.")
def plan_pad(files, dst_spec, seed, extra, sides, holds, write, as_json):
    """Plan the pad grasp of POSTURE_FILE... afresh: the contact digits and the object's
    position solved together so every contact pad sits on the object's surface facing it
    (kinematic; python-fcl collisions). Judge the result with `dexgrasp library check`.

    Reports per file each contact digit's pad distance to the surface [mm], pad normal vs
    the surface direction [deg], the worst penetration [mm] and the opposition gap (0 when
    the pads can push against each other to a zero net force, 1 when they all push the same
    way). The search starts from the hand's best pad-to-pad pinches at the object's size
    (`dexgrasp hand opposition`), the other fingers open or curled as those have them, and
    from seeded random starts. A digit whose expected-contact group says `region: tip` is
    planned on its fingertip instead (its tip dome on the object, the squeeze driving the
    tip into it). With --side LINK:FACE a digit is planned on the middle of that face of one
    of its phalanges instead (a lateral pinch on the index's radial side). See
    dexgrasp.grasping.thumb."""
    from dexgrasp.grasping.thumb import synthesize_pad_grasp
    side_map = {}
    for opt in sides:
        link, _, face = opt.partition(":")
        d = link.split("_")[0]
        if not face or d in side_map:
            raise click.BadParameter(f"{opt!r}: give LINK:FACE, at most one per digit",
                                     param_hint="--side")
        side_map[d] = (link, face)
    hold = {}
    for opt in holds:
        name, _, deg = opt.partition("=")
        name = name.strip()
        try:
            hold[name] = float(deg)
        except ValueError:
            raise click.BadParameter(f"{opt!r}: give ACTUATOR=DEG, DEG a number",
                                     param_hint="--hold") from None
        if name not in ACTUATOR_NAMES:
            raise click.BadParameter(f"{opt!r}: unknown actuator {name!r}",
                                     param_hint="--hold")
    _resolve_files(files, dst_spec, write, as_json,
                   lambda data, dst, hc: synthesize_pad_grasp(data, dst, hc, seed=seed,
                                                              extra_digits=tuple(extra),
                                                              sides=side_map,
                                                              hold_deg=hold),
                   lambda fit: fit._asdict(),
                   lambda fit: (f"pads {dict(zip(fit.digits, fit.distance_mm, strict=True))} "
                                f"mm, normals {dict(zip(fit.digits, fit.normal_deg, strict=True))}"
                                f" deg, penetration {fit.penetration_mm:.2f} mm, opposition gap "
                                f"{fit.opposition_gap:.2f}"))


def _number_list(text: str, option: str) -> tuple[float, ...]:
    """A comma-separated option value as numbers (a usage error, exit 2, if it is not)."""
    try:
        out = tuple(float(v) for v in text.split(",") if v.strip())
    except ValueError:
        raise click.BadParameter(f"not a comma-separated list of numbers: {text!r}",
                                 param_hint=option) from None
    if not out:
        raise click.BadParameter("give at least one number", param_hint=option)
    return out


@plan_group.command("squeeze")
@click.argument("files", nargs=-1, required=True, type=click.Path(dir_okay=False))
@click.option("--spec", "dst_spec", type=click.Path(dir_okay=False, exists=True), default=None,
              help="Hand description (default: the built-in hand).")
@click.option("--depth-mm", type=click.FloatRange(0.1, 20.0), default=4.0, show_default=True,
              help="How far each contact point is driven into the object along its inward "
                   "normal past the grasp keyframe [mm].")
@click.option("--max-gap-mm", type=click.FloatRange(0.0, 20.0), default=3.0,
              show_default=True,
              help="A contact digit takes part when its nearest listed link is this close to "
                   "the object's surface at the grasp keyframe, outside or inside [mm].")
@click.option("--grip-n", type=click.FloatRange(0.1, 200.0), default=None,
              help="Also balance the pushes: normal forces summing to this [N] that cancel in "
                   "net force and torque (the palm, when listed and within --max-gap-mm, "
                   "pushing back as it must), held by torque limits on the squeeze keyframe "
                   "(each actuator's share by virtual work through the contact point's "
                   "Jacobian). Without it no limits are written and any the file had stay.")
@click.option("--min-share", type=click.FloatRange(0.0, 1.0), default=0.25, show_default=True,
              help="With --grip-n: each contact presses at least this fraction of an equal "
                   "share of the grip.")
@click.option("--from-rollout", is_flag=True,
              help="Find the contacts where a rollout (`library check`, protocol dexgrasp) "
                   "measured the actuators at the end of its squeeze, the digits stalled on "
                   "the object, instead of at the grasp keyframe's targets (which may command "
                   "them past contact); the taking-part digits' grasp targets move there.")
@click.option("--write", is_flag=True, help="Write the re-solved squeeze into each file.")
@click.option("--json", "as_json", is_flag=True, help="Machine-readable output.")
def plan_squeeze(files, dst_spec, depth_mm, max_gap_mm, grip_n, min_share, from_rollout,
                 write, as_json):
    """Re-solve the squeeze of POSTURE_FILE... along the contact normals: each contact
    digit's contact point at the grasp keyframe moves DEPTH into the object along the
    object's inward normal there (least squares over the digit's actuators, the thumb's
    abduction servo included; kinematic, python-fcl), as DexGraspBench and BODex build their
    squeeze, instead of every flexion actuator closing by the same angle. The other keyframes
    are kept. Reports per digit the link, its gap [mm], how far the step moves the point
    along the normal [mm], its direction error [deg] and the actuators whose limits bounded
    the step (the steps [deg] in --json and in the file's notes). Judge the result with
    `dexgrasp library check`. With --grip-n each digit's normal force [N] is reported too
    (its torque limits [N m] in --json and the notes). See dexgrasp.grasping.squeeze."""
    from dexgrasp.grasping.squeeze import normal_squeeze

    order = iter(files)        # _resolve_files solves the files in their order

    def solve(data, dst, hc):
        at = _rollout_squeeze_deg(next(order), dst) if from_rollout else None
        return normal_squeeze(data, dst, hc, depth_mm=depth_mm, max_gap_mm=max_gap_mm,
                              grip_n=grip_n, min_share=min_share, at_deg=at)
    _resolve_files(files, dst_spec, write, as_json, solve,
                   lambda rows: {"digits": [r._asdict() for r in rows]},
                   lambda rows: "; ".join(
                       f"{r.digit} {r.link} gap {r.gap_mm:g} mm: {r.depth_mm:g} mm along the "
                       f"normal ({r.direction_err_deg:g} deg off)"
                       + (f", bounded by the limits of {', '.join(r.clipped)}"
                          if r.clipped else "")
                       + ("" if r.force_n is None else f", {r.force_n:g} N"
                          + ("" if r.capacity_n is None else
                             f" (at most {r.capacity_n:g} N)"))
                       for r in rows),
                   pregrasp=False)


@plan_group.command("wrap")
@click.argument("files", nargs=-1, required=True, type=click.Path(dir_okay=False))
@click.option("--spec", "dst_spec", type=click.Path(dir_okay=False, exists=True), default=None,
              help="Hand description to plan for (default: the built-in hand).")
@click.option("--offsets-mm", default="-12,-6,0,6,12", show_default=True,
              help="Palm shifts tried along each of its axes [mm], comma-separated.")
@click.option("--yaw-deg", default="0", show_default=True,
              help="Turns of the palm about its normal through the object's centroid tried "
                   "[deg], comma-separated (each with the whole grid of offsets).")
@click.option("--squeeze-deg", default=10.0, show_default=True, type=click.FloatRange(0, 40),
              help="How far the squeeze closes each digit that touches past contact [deg].")
@click.option("--write", is_flag=True, help="Write the planned grasp into each file.")
@click.option("--json", "as_json", is_flag=True, help="Machine-readable output.")
def plan_wrap(files, dst_spec, offsets_mm, yaw_deg, squeeze_deg, write, as_json):
    """Plan the wrap (power) grasp of POSTURE_FILE... afresh, GraspIt!-style: the palm,
    in the posture's orientation, moved over a grid of offsets in its own frame (onto the
    object when a contact group lists the palm), the thumb's abduction over its range, and at
    each placement every contact digit closed from open until its links touch the object
    (a link on the object stops its own actuator and those proximal to it; kinematic,
    python-fcl). The placement that meets the most expected-contact groups, then has the
    largest Ferrari-Canny epsilon of its contacts, and whose approach clears the object wins.

    Reports per file the groups met, epsilon, the contact links, the palm shift [mm], the
    thumb abduction [deg] and the worst penetration [mm]. Judge the result with `dexgrasp
    library check`; `dexgrasp plan tune` then squeezes it from where the digits stall. A file
    for which no placement closes a grasp with a clear approach is reported and left as it
    is, and the command exits 1. See dexgrasp.grasping.wrap."""
    from dexgrasp.grasping.wrap import synthesize_wrap_grasp
    offsets = _number_list(offsets_mm, "--offsets-mm")
    yaws = _number_list(yaw_deg, "--yaw-deg")
    def solve(data, dst, hc):
        try:
            return synthesize_wrap_grasp(data, dst, hc, offsets_mm=offsets, yaw_deg=yaws,
                                         squeeze_deg=squeeze_deg)
        except ValueError as exc:        # no grasp found: report it, go on with the next file
            return data, str(exc)

    rows = _resolve_files(
        files, dst_spec, write, as_json, solve,
        lambda fit: {"error": fit} if isinstance(fit, str) else fit._asdict(),
        lambda fit: (f"no grasp: {fit}" if isinstance(fit, str) else
                     f"{fit.groups_met}/{fit.groups} contact groups met "
                                f"({', '.join(fit.contact_links)}), epsilon {fit.epsilon:g}, "
                                f"palm shift {list(fit.palm_shift_mm)} mm, turned "
                                f"{fit.yaw_deg:g} deg, thumb_abd "
                                f"{fit.thumb_abd_deg:g} deg, penetration "
                                f"{fit.penetration_mm:g} mm, approach clearance "
                                f"{fit.approach_min_mm:g} mm ({fit.closed} of "
                                f"{fit.placements} placements closed)"))
    if any("error" in r for r in rows):
        raise SystemExit(1)


@plan_group.command("settle")
@click.argument("files", nargs=-1, required=True, type=click.Path(dir_okay=False))
@click.option("--protocol", default="dexgrasp", show_default=True,
              type=click.Choice(list(PROTOCOLS)), help="Validation protocol of the rounds.")
@click.option("--rounds", default=2, show_default=True, type=click.IntRange(1, 5),
              help="Re-stagings tried, each from the previous one's settled pose.")
@click.option("--spec", "dst_spec", type=click.Path(dir_okay=False, exists=True), default=None,
              help="Hand description (default: the built-in hand).")
@click.option("--write", is_flag=True, help="Write the best round's hand pose into each file.")
@click.option("--json", "as_json", is_flag=True, help="Machine-readable output.")
def plan_settle(files, protocol, rounds, dst_spec, write, as_json):
    """Re-stage POSTURE_FILE... where its grasp settles: the hand pose moves to where the
    object came to rest in the hand after the fixture let go, so the staged object sits where
    the digits hold it (actuator targets, approach and expected contacts kept). Each round is
    judged by the full protocol; the round that passes with the least release shift is kept,
    or none when none beats the posture as it was. Reports every round's pass, release shift
    and drift [mm]. See dexgrasp.grasping.settle."""
    from dexgrasp.grasping.settle import settle_posture

    def text(res):
        b = res.rounds[res.best]
        return ("kept as it was" if res.best == 0 else
                f"round {res.best}: moved {res.moved_mm:.1f} mm, turned {res.turned_deg:.1f} "
                f"deg, PASS, release shift {b.release_shift_mm} mm")

    def solve(data, dst, hc):
        res = settle_posture(data, kin=dst, hc=hc, protocol=protocol, rounds=rounds,
                             log=None if as_json else (lambda m: click.echo(f"  {m}")))
        return res.data, res

    _resolve_files(files, dst_spec, write, as_json, solve, lambda res: res.to_dict(), text,
                   pregrasp=False)   # moves the hand pose only, not the keyframes


@plan_group.command("approach")
@click.argument("files", nargs=-1, required=True, type=click.Path(dir_okay=False))
@click.option("--margin-mm", default=DEFAULT_MARGIN_MM, show_default=True,
              type=click.FloatRange(0, 20),
              help="Clearance every digit link keeps from the object along the approach [mm], "
                   "beyond the object's measured PyBullet envelope.")
@click.option("--palm-margin-mm", default=PALM_MARGIN_MM, show_default=True,
              type=click.FloatRange(0, 20),
              help="Clearance the palm keeps [mm] (a palm grasp lands it on the object).")
@click.option("--samples", default=21, show_default=True, type=click.IntRange(2, 1000),
              help="Palm positions checked along the approach path, both ends included.")
@click.option("--retreat", is_flag=True,
              help="Also move the grasp pose back along the approach direction (at most 30 mm) "
                   "to clear the palm and digits that opening cannot clear.")
@click.option("--spec", "dst_spec", type=click.Path(dir_okay=False, exists=True), default=None,
              help="Hand description (default: the built-in hand).")
@click.option("--write", is_flag=True, help="Write the cleared approach into each file.")
@click.option("--json", "as_json", is_flag=True, help="Machine-readable output.")
def plan_approach(files, margin_mm, palm_margin_mm, samples, retreat, dst_spec, write, as_json):
    """Sweep the approach of POSTURE_FILE... against the object (python-fcl, no physics) and
    open the pregrasp shape of every digit that comes closer than the margin, so the hand
    does not press the object before it grasps it. The grasp and squeeze targets are kept.

    Reports per file the closest approach before and after [mm] (negative: penetration), the
    links that came too close, each opened digit's scale on its pregrasp flexion (1 unchanged,
    0 fully open), the retreat [mm] and what is still blocked. Exit 0 when every approach is
    clear afterwards, 1 when some link is still blocked. Judge the result in simulation
    with `dexgrasp library check` under both `--protocol dexgrasp` and `dexgraspbench`; see
    dexgrasp.grasping.approach."""
    from dexgrasp.grasping.approach import clear_approach
    from dexgrasp.grasping.plan import leading_comments

    def text(fix):
        hits = ", ".join(f"{ln} {d:+.1f}" for ln, (d, _) in fix.before.links.items()
                         if ln in fix.before.hits(margin_mm, palm_margin_mm))
        opened = ", ".join(f"{k} x{v:.2f}" for k, v in fix.opened.items())
        return (f"closest {fix.before.min_mm:+.1f} -> {fix.after.min_mm:+.1f} mm"
                f"{'; too close: ' + hits + ' mm' if hits else ''}"
                f"{'; opened ' + opened if opened else ''}"
                f"{f'; retreat {fix.retreat_mm:.1f} mm' if fix.retreat_mm else ''}"
                f"{'; still blocked: ' + ', '.join(fix.blocked) if fix.blocked else ''}")

    rows = _resolve_files(files, dst_spec, write, as_json,
                          lambda data, dst, hc: clear_approach(
                              data, kin=dst, hc=hc, margin_mm=margin_mm,
                              palm_margin_mm=palm_margin_mm, samples=samples, retreat=retreat),
                          lambda fix: fix.to_dict(), text, header=leading_comments)
    if any(r["blocked"] for r in rows):
        raise click.exceptions.Exit(1)


@plan_group.command("pregrasp")
@click.argument("files", nargs=-1, required=True, type=click.Path(dir_okay=False))
@click.option("--clearance-mm", default=DEFAULT_CLEARANCE_MM, show_default=True,
              type=click.FloatRange(0.0, 1.5),
              help="Smallest python-fcl gap kept between non-adjacent hand links [mm].")
@click.option("--spec", "dst_spec", type=click.Path(dir_okay=False, exists=True), default=None,
              help="Hand description (default: the built-in hand).")
@click.option("--write", is_flag=True, help="Write the cleared pregrasp into each file.")
@click.option("--json", "as_json", is_flag=True, help="Machine-readable output.")
def plan_pregrasp(files, clearance_mm, dst_spec, write, as_json):
    """Clear the pregrasp of POSTURE_FILE... of self-collisions: the validation rollout
    teleports the hand to the first keyframe, so a first keyframe that puts two non-adjacent
    hand links into each other (python-fcl, the true bodies) starts the physics with the hand
    inside itself. The digits of each pair closer than the clearance are opened, straightened
    or turned on one actuator, as little as clears it and without sweeping a digit into the
    object on the approach; the grasp and squeeze targets are kept.

    Reports per file the pairs closer than the clearance before [mm, negative: overlap], what
    moved and what is still too close. Exit 0 when every pregrasp is clear afterwards, 1
    otherwise. Judge the result with `dexgrasp library check`; see
    dexgrasp.grasping.pregrasp."""
    from dexgrasp.grasping.plan import leading_comments
    from dexgrasp.grasping.pregrasp import clear_pregrasp

    rows = _resolve_files(files, dst_spec, write, as_json,
                          lambda data, dst, hc: clear_pregrasp(data, kin=dst, hc=hc,
                                                               clearance_mm=clearance_mm),
                          lambda fix: fix.to_dict(), _pregrasp_text, header=leading_comments,
                          pregrasp=False)
    if any(r["blocked"] for r in rows):
        raise click.exceptions.Exit(1)


def _pregrasp_text(fix) -> str:
    """One line of `plan pregrasp` from a :class:`~dexgrasp.grasping.pregrasp.PregraspFix`."""
    from dexgrasp.grasping.pregrasp import moved_text
    if not fix.before:
        return f"pregrasp clear (every pair at least {fix.clearance_mm:g} mm apart)"
    pairs = ", ".join(f"{a}-{b} {d:+.2f}" for a, b, d in fix.before)
    moved = moved_text(fix.moved)
    changes = ", ".join(f"{n} {a:g} -> {b:g}" for n, (a, b) in fix.changed_deg.items())
    return (f"closer than {fix.clearance_mm:g} mm: {pairs} mm; "
            f"{moved + ' (' + changes + ' deg)' if moved else 'nothing moved'}"
            f"{'; still too close: ' + ', '.join(fix.blocked) if fix.blocked else ''}")


def _kin(spec_path):
    from dexgrasp.experiments.kinds.common import kinematics_from_config
    return kinematics_from_config({"hand": {"spec": spec_path}})


def _rollout_squeeze_deg(path, kin) -> dict:
    """The actuator angles [deg] a ``dexgrasp``-protocol rollout of the posture file ``path``
    measured at the end of its squeeze (``PostureResult.squeeze_actuators_deg``)."""
    from dexgrasp.grasping.check import check_posture
    from dexgrasp.library.posture import load_posture
    res = check_posture(load_posture(path), "dexgrasp", kin=kin)
    if not res.squeeze_actuators_deg:
        raise ValueError("the rollout recorded no actuator angles at its squeeze")
    return dict(res.squeeze_actuators_deg)


def _resolve_files(files, dst_spec, write, as_json, solve, to_json, to_text, header=None,
                   pregrasp=True):
    """Load every file first (exit 2 on a bad one), re-solve each, report, optionally write
    (keeping the file's leading comments through ``header``, default :func:`_header`).
    With ``pregrasp`` every re-solved posture also gets its first keyframe cleared of
    self-collisions (:func:`dexgrasp.grasping.pregrasp.clear_pregrasp`), since the rollout
    teleports the hand there; the row then says what that moved under ``pregrasp``."""
    from pathlib import Path

    from dexgrasp.errors import InputError
    from dexgrasp.grasping.check import _hand_collision
    from dexgrasp.grasping.plan import _header, dump_posture_text
    from dexgrasp.grasping.pregrasp import clear_pregrasp
    from dexgrasp.library.posture import load_posture
    from dexgrasp.yamlio import safe_load
    for f in files:
        load_posture(f)
    dst = _kin(dst_spec)
    hc = _hand_collision(dst.spec)
    rows = []
    for f in files:
        text = Path(f).read_text()
        orig = safe_load(text)
        try:                               # the solver gets its own copy to change
            new, fit = solve(copy.deepcopy(orig), dst, hc)
        except ValueError as exc:          # e.g. no thumb and finger to plan a pad grasp for
            raise InputError(f"{f}: {exc}") from None
        row = {"file": f, **to_json(fit)}
        extra = ""
        if pregrasp and new != orig:
            new, pfix = clear_pregrasp(new, kin=dst, hc=hc)
            if pfix.before:
                row["pregrasp"] = pfix.to_dict()
                extra = f"; pregrasp {_pregrasp_text(pfix)}"
        rows.append(row)
        write_f = write and new != orig    # an unchanged file is not rewritten
        if write_f:
            Path(f).write_text(dump_posture_text(new, (header or _header)(text)))
            load_posture(f)
        if not as_json:
            click.echo(f"{f}: {to_text(fit)}{extra}{'  (written)' if write_f else ''}")
    if as_json:
        click.echo(json.dumps(rows, indent=2))
    return rows
