"""Grasp-set experiments: every posture of a library through a validation protocol.

``feix_taxonomy.yaml`` runs the 33 Feix postures, ``daily_objects.yaml`` the everyday-object
postures. One trial per posture file (parallel over ``--workers``); each records the protocol's
result (pass, reasons, drift, rotation, penetration, contacts, epsilon) and a picture of the
grasped state. The report lays the pictures out like the paper's Fig. 7a: a grid by Feix
number, coloured by category (power blue, intermediate green, precision orange).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from dexgrasp.experiments.kinds.common import pyplot, save_figure
from dexgrasp.experiments.registry import ExperimentKind, TrialSpec, register
from dexgrasp.grasping.protocol import PROTOCOLS

PARAMS = {
    "library": (str, "grasp_library/feix", "posture folder (relative to the repository)"),
    "files": (list, [], "posture files to run (default: every *.yaml in the folder)"),
    "protocol": {"type": "string", "default": "dexgrasp", "enum": list(PROTOCOLS),
                 "description": "validation protocol (grasp_library/README.md)"},
    "render": (bool, True, "save a picture of each grasped state"),
    "image_px": (int, 240, "picture size [px]", 64, 1024),
    "pose_noise_mm": (float, 0.0, "std of a Gaussian shift of the palm [mm] per palm axis, for "
                                  "repeats >= 1 of `trials: N` (repeat 0 is the nominal pose)",
                      0.0, 50.0),
}
CATEGORY_RGB = {"power": (0.75, 0.85, 1.0), "intermediate": (0.78, 0.95, 0.78),
                "precision": (1.0, 0.86, 0.70)}


def _root() -> Path:
    return Path(__file__).resolve().parents[3]


def _files(config) -> list[Path]:
    """The posture files of the run; a missing one is an input error before any trial runs
    (not one error trial per file, nor an empty run)."""
    from dexgrasp.errors import InputError
    prm = config["params"]
    where = f"(paths are relative to the repository, {_root()})"
    if prm["files"]:
        files = [Path(f) if Path(f).is_absolute() else _root() / f for f in prm["files"]]
        missing = [str(f) for f in files if not f.is_file()]
        if missing:
            raise InputError(f"params.files: no such posture file: {', '.join(missing)} {where}")
        return files
    d = Path(prm["library"])
    d = d if d.is_absolute() else _root() / d
    files = sorted(d.glob("*.yaml"))
    if not files:
        raise InputError(f"params.library: no posture files (*.yaml) in {d} {where}")
    return files


def make_trials(config):
    return [TrialSpec(trial_id=f.stem, params={"file": str(f)}) for f in _files(config)]


def _perturbed(posture, trial, seed, noise_mm):
    """The posture with its palm shifted by seeded N(0, noise) [mm] along each palm axis
    (repeat 0 and zero noise: unchanged). Returns the posture and the shift [mm]."""
    if noise_mm <= 0 or trial.repeat == 0:
        return posture, [0.0, 0.0, 0.0]
    from dataclasses import replace

    from dexgrasp.kinematics.chain import transform
    d = np.random.default_rng(seed).normal(0.0, noise_mm, 3)
    T = posture.hand_pose_T_object_palm @ transform(d * 1e-3)
    return replace(posture, hand_pose_T_object_palm=T), [round(float(v), 3) for v in d]


#: metrics shown in the report's per-trial table, in this order (the rest follow in the JSON)
_TABLE_FIRST = ("feix_type", "object", "drift_mm", "rotation_deg", "penetration_mm", "epsilon",
                "contact_margin_n", "release_shift_mm", "release_net_force_n",
                "rest_drift_mm", "closing_shift_mm", "approach_contact_n",
                "max_current_a")


#: the picture shows the grasp before release when the object ended this far from where the
#: posture holds it, in the palm frame [m] (lost: flung or drifted out of the hand)
LOST_PICTURE_M = 0.05


def _object_lost(r, posture) -> bool:
    from dexgrasp.grasping.check import _object_in_palm, planned_object_in_palm
    body = r.objects.get(posture.object)
    if body is None:
        return False
    planned = planned_object_in_palm(posture)[:3, 3]
    return bool(np.linalg.norm(_object_in_palm(r, body)[:3, 3] - planned) > LOST_PICTURE_M)


def run_trial(config, trial, seed, trial_dir):
    from dexgrasp.experiments.kinds.common import kinematics_from_config, world_from_config
    from dexgrasp.grasping.check import check_posture
    from dexgrasp.library.posture import load_posture
    prm = config["params"]
    posture, shift = _perturbed(load_posture(trial.params["file"]), trial, seed,
                                prm["pose_noise_mm"])
    # the experiment's hand (hand.spec, hand.overrides), world overrides and supply voltage
    res, r = check_posture(posture, prm["protocol"], keep_open=True,
                           kin=kinematics_from_config(config),
                           world_config=world_from_config(config),
                           supply_voltage=(config.get("hand") or {}).get("supply_voltage"))
    artifacts, shown = [], None
    try:
        if prm["render"]:
            from dexgrasp.grasping.check import OBJECT_HEIGHT_M
            from dexgrasp.sim.camera import save_png, snapshot
            shown = "grasped"
            if _object_lost(r, posture) and getattr(r, "grasp_snapshot", None) is not None:
                r.restore(r.grasp_snapshot)   # show the attempt, not an empty hand
                shown = "before release"
            img = snapshot(r.cid, [0, 0, OBJECT_HEIGHT_M], width=prm["image_px"],
                           height=prm["image_px"])
            artifacts.append(str(save_png(img, Path(trial_dir) / "grasp.png")))
    finally:
        r.close()
    d = res.to_dict()
    d["picture_state"] = shown
    d.update(category=posture.feix.category, name=posture.feix.name,
             feix_type=f"{posture.feix.id:02d} {posture.feix.name}", palm_shift_mm=shift)
    # the report's trial table shows the first scalar metrics: the headline ones go first
    d = {k: d[k] for k in _TABLE_FIRST if k in d} | d
    return {"passed": res.passed, "reason": "; ".join(res.reasons) or None, "metrics": d,
            "artifacts": artifacts}


def _rate(records, key) -> dict[str, str]:
    """``{value of metrics[key]: "passed/total"}``, sorted by value."""
    out: dict[str, list[int]] = {}
    for r in records:
        k = str(r["metrics"].get(key, "?"))
        out.setdefault(k, [0, 0])
        out[k][0] += bool(r["passed"])
        out[k][1] += 1
    return {k: f"{v[0]}/{v[1]}" for k, v in sorted(out.items())}


#: failure modes of a grasp trial, in the order the protocol meets them; a failed trial is
#: counted under the first that applies (see :func:`failure_mode`)
FAILURE_MODES = (
    "error",                   # the trial raised (status != ok)
    "approach presses",        # the palm's approach pressed the fixed object (> 1 N)
    "rollout failed",          # a physics blow-up or a joint far past its limit
    "no contact once settled",  # nothing touches the object after the settle (the fixture
    #                             let go): the grasp pushed it out, or it floats in a loose cage
    "penetration",             # python-fcl finds the hand deeper in the object than allowed
    "self-collision",          # non-adjacent hand links touch
    "lost at rest",            # touching after the settle, but lost within one push's time
    #                            with no push at all (the control of a failed push test)
    "moved while closing",     # drift from the pose before the grasp (DexGraspBench): the
    #                            closing hand already pushed the free object past the limits
    "slips under disturbance",  # held at rest, but a push moves it past the drift/rotation limit
    "wrong contacts",          # held, but not by the posture's virtual fingers
    "other",
)


def failure_mode(record) -> str | None:
    """The first :data:`FAILURE_MODES` entry a trial record meets (None if it passed): read
    from its reasons and its settled contacts, so a reader sees at a glance why misses miss."""
    if record.get("status") != "ok":
        return "error"
    if record.get("passed"):
        return None
    m = record.get("metrics") or {}
    reasons = m.get("reasons") or []
    if any(r.startswith("approach presses") for r in reasons):
        return "approach presses"
    if any(r.startswith(("rollout:", "settle:")) for r in reasons):
        return "rollout failed"
    if not m.get("contact_links"):
        return "no contact once settled"
    if any(r.startswith("penetration") for r in reasons):
        return "penetration"
    if any(r.startswith("self-collision") for r in reasons):
        return "self-collision"
    from dexgrasp.grasping.check import LOST_AT_REST, MOVED_WHILE_CLOSING
    if any(r.startswith(LOST_AT_REST) for r in reasons):
        return "lost at rest"
    if any(r.startswith(MOVED_WHILE_CLOSING) for r in reasons):
        return "moved while closing"
    if any(r.startswith(("disturbance", "lift")) for r in reasons):
        return "slips under disturbance"
    if any(r.startswith("VF") for r in reasons):
        return "wrong contacts"
    return "other"


def _failure_modes(records) -> dict[str, str]:
    """``{mode: "n: trial, trial, ..."}`` over the failed trials, in :data:`FAILURE_MODES`
    order (modes no trial meets are left out)."""
    by: dict[str, list[str]] = {}
    for r in records:
        mode = failure_mode(r)
        if mode:
            by.setdefault(mode, []).append(str(r["trial_id"]))
    return {k: f"{len(by[k])}: {', '.join(sorted(by[k]))}" for k in FAILURE_MODES if k in by}


def _robustness(records) -> dict | None:
    """With repeats (``trials: N``, repeats >= 1 shifted by ``pose_noise_mm``): how many
    posture files pass at their own pose (repeat 0), how many shifted repeats pass, and which
    files pass every repeat (errors count as misses). None without repeats."""
    if not any((r.get("repeat") or 0) > 0 for r in records):
        return None
    by_file: dict[str, list[tuple[int, bool]]] = {}
    for r in records:
        f = str(r["trial_id"]).rsplit("-r", 1)[0]
        ok = r.get("status") == "ok" and bool(r.get("passed"))
        by_file.setdefault(f, []).append((int(r.get("repeat") or 0), ok))
    nominal = sorted(f for f, v in by_file.items() if any(k == 0 and p for k, p in v))
    shifted = [p for v in by_file.values() for k, p in v if k > 0]
    every = sorted(f for f, v in by_file.items() if all(p for _, p in v))
    return {"files": len(by_file),
            "nominal_passed": len(nominal),
            "shifted_repeats_passed": f"{sum(shifted)}/{len(shifted)}",
            "every_repeat_passed": len(every),
            "every_repeat_files": every,
            # passed at the nominal pose but lost at least one shifted repeat
            "fragile_files": [f for f in nominal if f not in every]}


def summarize(config, records):
    ok = [r for r in records if r.get("status") == "ok"]
    by_cat: dict[str, list[int]] = {}
    for r in ok:
        c = r["metrics"].get("category", "?")
        by_cat.setdefault(c, [0, 0])
        by_cat[c][0] += bool(r["passed"])
        by_cat[c][1] += 1
    out = {"protocol": config["params"]["protocol"],
           "passed": sum(bool(r["passed"]) for r in ok), "total": len(records),
           "by_category": {k: f"{v[0]}/{v[1]}" for k, v in sorted(by_cat.items())},
           "by_type": _rate(ok, "feix_type"), "by_object": _rate(ok, "object"),
           "failure_modes": _failure_modes(records),
           "failures": {r["trial_id"]: r.get("reason") for r in records if not r["passed"]},
           # approaches that run into the object (> 1 N while the palm moves in; the fixture
           # carries it): a free object would be knocked away (see the dexgraspbench preset)
           "approach_contact": {r["trial_id"]: r["metrics"]["approach_contact_n"] for r in ok
                                if (r["metrics"].get("approach_contact_n") or 0.0) > 1.0},
           # passes by their weakest expected contact [N], thinnest first: the contact rule
           # needs more than CONTACT_FORCE_N (1 mN), so the first few hold by a thread
           "pass_contact_margin_n": dict(sorted(
               ((r["trial_id"], r["metrics"]["contact_margin_n"]) for r in ok
                if r["passed"] and r["metrics"].get("contact_margin_n") is not None),
               key=lambda kv: kv[1])),
           "median_epsilon": float(np.median([r["metrics"]["epsilon"] for r in ok
                                              if r["metrics"].get("epsilon") is not None]))
           if ok else None}
    robust = _robustness(records)   # only with palm-shifted repeats
    if robust is not None:
        out["robustness"] = robust
    return out


def plots(config, records, run_dir):
    plt = pyplot()
    import matplotlib.image as mpimg
    recs = sorted(records, key=lambda r: (r.get("metrics", {}).get("feix_id") or 999,
                                          r["trial_id"]))
    if not recs:
        return []
    cols = 6
    rows = int(np.ceil(len(recs) / cols))
    fig, axes = plt.subplots(rows, cols, figsize=(2.1 * cols, 2.45 * rows), squeeze=False)
    for ax, rec in zip(axes.flat, recs, strict=False):
        m = rec.get("metrics", {})
        ax.set_facecolor(CATEGORY_RGB.get(m.get("category"), (0.9, 0.9, 0.9)))
        art = rec.get("artifacts") or []
        if art and (Path(run_dir) / art[0]).exists():
            ax.imshow(mpimg.imread(Path(run_dir) / art[0]))
        eps = m.get("epsilon")
        drift = m.get("drift_mm")
        title = f"{m.get('feix_id', '')} {m.get('name', rec['trial_id'])}"
        if "__" in rec["trial_id"]:   # a grasp type on another object: name the object
            title = f"{m.get('feix_id', '')} {m.get('object', '')}"
        if m.get("picture_state") == "before release":
            title = title[:24] + " *"
        ax.set_title(title[:26], fontsize=7)
        ax.set_xlabel(f"{'PASS' if rec.get('passed') else 'FAIL'}  drift "
                      f"{'-' if drift is None else f'{drift:.0f}'} mm  eps "
                      f"{'-' if eps is None else f'{eps:.3f}'}", fontsize=6,
                      color="green" if rec.get("passed") else "red")
        ax.set_xticks([])
        ax.set_yticks([])
        for s in ax.spines.values():
            s.set_edgecolor(CATEGORY_RGB.get(m.get("category"), (0.5, 0.5, 0.5)))
            s.set_linewidth(4)
    for ax in list(axes.flat)[len(recs):]:
        ax.axis("off")
    lost = any(r.get("metrics", {}).get("picture_state") == "before release" for r in recs)
    fig.suptitle(f"{config.get('name', '')}: blue power, green intermediate, orange precision "
                 f"(cf. paper Fig. 7a)" + ("\n* object lost: pictured at the end of the "
                                           "squeeze, before release" if lost else ""),
                 fontsize=9)
    path = Path(run_dir) / "grasp_grid.png"
    save_figure(fig, path)
    return [("Grasps by Feix number", path)]


KIND = register(ExperimentKind(
    name="grasp_set", params_schema=PARAMS, make_trials=make_trials, run_trial=run_trial,
    summarize=summarize, plots=plots,
    description="Every posture of a grasp library through a validation protocol."),
    replace=True)
