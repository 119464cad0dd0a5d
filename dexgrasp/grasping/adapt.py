"""Adapt a grasp type's library posture to another object (kinematic, python-fcl).

``adapt_posture(template, object)`` keeps what makes the grasp its type and recomputes what
depends on the object's size:

1. **Palm pose.** The palm keeps the template's orientation relative to the object frame (both
   objects' frames: bounding-box centre, z the symmetry or long axis, objects/README.md) and its
   position across the palm normal; along the palm normal ``n`` (+x of the palm) it moves so
   that the object's near face keeps the template's gap: ``p = p_t - n (h(-n) - h_t(-n))`` with
   ``h(d) = max_v v.d`` the support function of the collision mesh, clipped to the prism the
   hand sweeps along ``n`` (:func:`hand_footprint`, :func:`near_extent`): a part beside the
   hand, such as a hammer's head beyond the palm's side, does not set the gap (until
   2026-12-24 the whole object's support did, and put the hammer's handle 52.5 mm beyond the
   template's gap, out of the fingers' reach). If the hand at the pregrasp shape then
   overlaps the object, the palm backs off along ``-n`` in 1 mm steps.
2. **Closing (auto-grasp).** Each digit named in ``expected_contacts`` closes along its
   template path ``a(s) = a_pre + s (a_grasp - a_pre)`` (extrapolated past the template up to
   ``s_max``, within the actuator limits) until one of its links comes within ``touch_mm`` of
   the object (python-fcl signed distance against the object's convex parts); that ``s`` is the
   digit's grasp target. A digit that never touches stops at ``s_max``. Digits the template
   does not name keep its values. The PIP of a finger whose contact group says ``extended:
   true`` (#17's index, #22's fingers) keeps the template's grasp target: the finger reaches
   by its MCP alone, since a PIP closed round the object fails the grasp type (the
   ``extended`` rule; ``plan tune`` leaves such a PIP alone too).
3. **Squeeze.** ``squeeze_deg`` past the grasp target along each digit's closing direction;
   an extended finger's PIP takes the template's squeeze target.
4. **Pad types re-planned.** For a pad-opposition type (``feix.opposition: pad``) the closing
   of step 2 keeps the template's path, which on a new object often ends with the pads
   nowhere near it (a digit driven to its limits, "never touched"). With ``pad`` on (default:
   for pad-opposition types) the pad planner
   (:func:`dexgrasp.grasping.thumb.synthesize_pad_grasp`, ``dexgrasp plan pad``) then solves the
   contact digits and the object's position together from the hand's best pinches at the
   object's size; its grasp replaces steps 1-3 when it is clear of the object and of the hand
   (penetration at most :data:`PAD_MAX_PENETRATION_MM`) with every pad within
   :data:`PAD_MAX_DISTANCE_MM` of the surface. Otherwise the step-2 grasp is kept, and the
   notes say why.

``as_type`` (``plan adapt --as-type``) writes the result as another grasp type: that type's
``feix`` attributes and expected contacts replace the template's before step 2, so they decide
the digits that close, whether step 4 runs and what the validation judges; the template gives
only the starting shape (palm orientation, keyframes).

The template need not be a Feix library file: any posture file will do (``plan adapt
--from``), such as a grasp that holds a similar object. :func:`transfer_templates` picks those
from an experiment run for ``plan daily --search --transfer-from``, the nearest in size first,
and the search adapts them with ``pad=False``: the pad planner of step 4 would replace the
template's grasp with its own.

The result is a raw posture mapping (file units: mm, degrees) that validates like any library
file; :func:`dexgrasp.grasping.plan.tune_posture` then tunes it in simulation.
"""

from __future__ import annotations

import copy
from functools import lru_cache
from pathlib import Path

import fcl
import numpy as np

from dexgrasp.hand.names import ACTUATOR_NAMES, LONG_FINGERS
from dexgrasp.yamlio import safe_load

__all__ = ["adapt_posture", "support", "near_extent", "hand_footprint", "daily_file_name",
           "transfer_templates", "tried_label",
           "PAD_MAX_PENETRATION_MM", "PAD_MAX_DISTANCE_MM"]

#: a pad-planner grasp replaces the kinematic fit only if no hand link is deeper than this in
#: the object or in another hand link [mm] (the validation's own penetration bound) ...
PAD_MAX_PENETRATION_MM = 1.0
#: ... and every contact pad is within this of the object's surface [mm] (the planner's
#: target is 1 mm; 3 mm is what the squeeze still closes).
PAD_MAX_DISTANCE_MM = 3.0

_DIGIT_ACTS = {"thumb": ("thumb_cmc", "thumb_mcp", "thumb_ip"),
               **{f: (f"{f}_mcp", f"{f}_pip") for f in ("index", "middle", "ring", "little")}}


def support(mesh, d) -> float:
    """Support function ``max_v v . d`` of a mesh's vertices [m] along unit ``d``."""
    return float(np.max(np.asarray(mesh.vertices) @ np.asarray(d, float)))


#: margin of the hand's footprint beyond the palm's sides and the fingertips [m]
FOOTPRINT_MARGIN_M = 5e-3


def hand_footprint(spec) -> tuple[float, float, float, float]:
    """The rectangle ``(y_lo, y_hi, z_lo, z_hi)`` [m] of the palm frame's y-z plane that the
    palm and the straight fingers cover (palm width across, wrist face to the longest
    fingertip along), widened by :data:`FOOTPRINT_MARGIN_M`: what the hand can meet when it
    moves along its palm normal."""
    half = spec.palm.width / 2 + FOOTPRINT_MARGIN_M
    reach = max(spec.mounts[f].xyz[2] + sum(spec.digit(f).lengths)
                for f in LONG_FINGERS)
    return -half, half, -FOOTPRINT_MARGIN_M, reach + FOOTPRINT_MARGIN_M


def near_extent(meshes, T_obj_palm, box) -> float:
    """How far the object reaches towards the palm [m]: the support ``h(-n)`` (``n`` the
    palm normal, +x of ``T_obj_palm``, the palm pose in the object frame) of the object's
    convex parts clipped to the prism that ``box`` (:func:`hand_footprint`, a rectangle of
    the palm's y-z plane) sweeps along ``n``; one linear program per part, over its faces'
    half-spaces and the prism's four. So a part the hand cannot meet when it moves along its
    normal (a hammer's head beyond the palm's side) does not push the palm off the part it
    grasps. A part whose program has no answer counts with its whole support; an object
    wholly outside the prism: the unclipped support."""
    from scipy.optimize import linprog

    from dexgrasp.grasping.thumb import _face_planes
    T = np.asarray(T_obj_palm, float)
    n, y, z, p = T[:3, 0], T[:3, 1], T[:3, 2], T[:3, 3]
    y_lo, y_hi, z_lo, z_hi = box
    # the prism as half-spaces a . v <= b
    A_box = np.array([-y, y, -z, z])
    b_box = np.array([-(y @ p + y_lo), y @ p + y_hi, -(z @ p + z_lo), z @ p + z_hi])
    best = -np.inf
    for m, (N, on_face) in zip(meshes, _face_planes(meshes), strict=True):
        b = np.einsum("ij,ij->i", N, on_face)
        res = linprog(n, A_ub=np.vstack([N, A_box]), b_ub=np.concatenate([b, b_box]),
                      bounds=[(None, None)] * 3, method="highs")
        if res.status == 0:
            best = max(best, float(-n @ res.x))
        elif res.status != 2:                   # 2: the part lies outside the prism
            best = max(best, support(m, -n))    # no answer: the part's whole support
    return best if np.isfinite(best) else max(support(m, -n) for m in meshes)


def _other_type(template_path, as_type):
    """``as_type`` unless it is ``template_path`` itself (then ``None``: a plain adapt)."""
    if as_type is None or Path(as_type).resolve() == Path(template_path).resolve():
        return None
    return as_type


def daily_file_name(feix_stem: str, obj: str) -> str:
    """``NN_snake_name__object.yaml``: the grasp type's stem, two underscores, the object."""
    return f"{feix_stem}__{obj}.yaml"


@lru_cache(maxsize=64)
def _parts(name: str):
    """The object's convex collision parts and one FCL object each (at the identity)."""
    from dexgrasp.collision.self_collision import fcl_geometry
    from dexgrasp.grasping.check import object_collision_parts
    meshes = object_collision_parts(name)
    return meshes, [fcl.CollisionObject(fcl_geometry(m), fcl.Transform()) for m in meshes]


def _link_distance(hc, link: str, T_obj_link, parts) -> float:
    """Signed distance [m] of ``link`` posed in the object frame to the object's ``parts``
    (FCL objects at the identity)."""
    lo = hc._place(link, T_obj_link)
    best = np.inf
    for obj in parts:
        req = fcl.CollisionRequest(num_max_contacts=1, enable_contact=True)
        res = fcl.CollisionResult()
        if fcl.collide(lo, obj, req, res):
            return -max((c.penetration_depth for c in res.contacts), default=0.0)
        dres = fcl.DistanceResult()
        best = min(best, float(fcl.distance(lo, obj, fcl.DistanceRequest(), dres)))
    return best


def adapt_posture(template_path, obj: str, *, touch_mm: float = 0.3, s_max: float = 1.8,
                  squeeze_deg: float = 12.0, kin=None, pad: bool | None = None,
                  seed: int = 0, as_type=None) -> dict:
    """The template posture file's grasp type on object ``obj`` (module docstring).
    ``pad``: re-plan with the pad planner (step 4); ``None`` does so for pad-opposition
    types. ``seed``: the pad planner's seeded starts. ``as_type``: another posture file
    whose grasp type the result takes instead (its ``feix`` attributes and expected
    contacts, which decide the digits that close and which the validation judges); the
    template then gives only the starting shape: palm orientation and keyframes."""
    from dexgrasp.collision.self_collision import HandCollision
    from dexgrasp.grasping.plan import effective_actuators, last_stage, straight_pips
    from dexgrasp.kinematics import HandKinematics
    from dexgrasp.library.posture import actuator_limits_deg, load_posture
    template = load_posture(template_path)
    data = safe_load(Path(template_path).read_text())
    as_type = _other_type(template_path, as_type)
    target = template
    if as_type is not None:
        target = load_posture(as_type)
        typed = safe_load(Path(as_type).read_text())
        data["feix"] = typed["feix"]
        data["expected_contacts"] = typed["expected_contacts"]
    kin = kin or HandKinematics.default()
    hc = HandCollision(kin.spec)
    lim = actuator_limits_deg()
    m_t, _ = _parts(template.object)
    m_n, objs = _parts(obj)

    T = np.array(template.hand_pose_T_object_palm)
    n = T[:3, 0]
    box = hand_footprint(kin.spec)
    h_t = near_extent(m_t, T, box)
    h_n = near_extent(m_n, T, box)
    T[:3, 3] = T[:3, 3] - n * (h_n - h_t)

    eff = effective_actuators(data["keyframes"])
    gi = last_stage(data["keyframes"], "grasp")
    a_pre, a_g = eff[0], eff[gi]
    a_sq = eff[last_stage(data["keyframes"], "squeeze")]
    straight = straight_pips(data)   # extended fingers: their PIPs keep the template's
    links = list(hc.links)

    def poses(a_deg: dict, T_palm) -> dict:
        a = np.radians([a_deg[k] for k in ACTUATOR_NAMES])
        fk = kin.forward_actuators(a)
        return {ln: T_palm @ fk[ln] for ln in links}

    def clearance(a_deg, T_palm, only=None) -> float:
        P = poses(a_deg, T_palm)
        return min(_link_distance(hc, ln, P[ln], objs) for ln in (only or links))

    backed = 0.0
    while clearance(a_pre, T) < 0.5e-3 and backed < 60e-3:   # 3. clear at the pregrasp
        T[:3, 3] -= n * 1e-3
        backed += 1e-3

    digits = [d for d in _DIGIT_ACTS if any(ln.split("_")[0] == d for g in
                                            data["expected_contacts"] for ln in g["links"])]
    grasp = dict(a_g)
    closed = {}
    for d in digits:
        acts = [k for k in _DIGIT_ACTS[d] if k not in straight]   # what closes the digit
        dlinks = [ln for ln in links if ln.startswith(d + "_")]
        reached = s_max
        for s in np.arange(0.0, s_max + 1e-9, 0.04):
            trial = dict(grasp)
            for k in acts:
                trial[k] = float(np.clip(a_pre[k] + s * (a_g[k] - a_pre[k]), *lim[k]))
            if clearance(trial, T, dlinks) <= touch_mm * 1e-3:
                reached = s
                break
        for k in acts:
            grasp[k] = round(float(np.clip(a_pre[k] + reached * (a_g[k] - a_pre[k]), *lim[k])), 2)
        closed[d] = round(float(reached), 2)

    out = copy.deepcopy(data)
    out["object"] = obj
    out["hand_pose"]["position_mm"] = [round(float(v) * 1e3, 2) for v in T[:3, 3]]
    kfs = out["keyframes"]
    kfs[gi]["actuators_deg"] = {k: grasp[k] for k in ACTUATOR_NAMES if k in
                                {*kfs[gi]["actuators_deg"], *[a for d in digits
                                                             for a in _DIGIT_ACTS[d]]}}
    squeeze = {}
    for d in digits:
        for k in _DIGIT_ACTS[d]:
            sign = np.sign(a_g[k] - a_pre[k])
            if k in straight:                  # as straight as the template squeezes it
                squeeze[k] = round(float(a_sq[k]), 2)
            elif sign:
                squeeze[k] = round(float(np.clip(grasp[k] + sign * squeeze_deg, *lim[k])), 2)
    si = last_stage(kfs, "squeeze")
    kfs[si]["actuators_deg"] = squeeze
    back = f", backed off {backed * 1e3:.0f} mm to clear the pregrasp" if backed else ""
    start = "" if target is template else (
        f" (Feix #{template.feix.id} {template.feix.name}'s posture as the starting shape, "
        f"the grasp type and expected contacts of {target.path.name})")
    out["notes"] = (f"Feix #{target.feix.id} {target.feix.name} adapted from "
                    f"{template.path.name} ({template.object}) to {obj}{start} by `dexgrasp "
                    f"plan adapt`: palm moved {round((h_n - h_t) * 1e3, 1)} mm along its normal"
                    f"{back}"
                    f"; auto-grasp closing fraction per digit {closed} (1 = the template's "
                    f"grasp, {s_max:g} = never touched); squeeze {squeeze_deg:g} deg past "
                    f"contact.")
    if pad is None:
        pad = target.feix.opposition == "pad"
    if pad:
        out = _pad_replan(out, kin, hc, seed)
    from dexgrasp.grasping.pregrasp import clear_pregrasp
    out, _ = clear_pregrasp(out, kin=kin)   # the rollout teleports the hand there
    return out


def _pad_replan(out: dict, kin, hc, seed: int) -> dict:
    """Step 4 of the module docstring: the pad planner's grasp of ``out`` when it is clear
    and on the object, else ``out`` with a note saying why it was kept."""
    from dexgrasp.grasping.thumb import synthesize_pad_grasp
    try:
        new, fit = synthesize_pad_grasp(copy.deepcopy(out), kin, hc, seed=seed)
    except ValueError as exc:              # no thumb and finger among the expected contacts
        out["notes"] += f" The pad planner was not used: {exc}."
        return out
    far = max(fit.distance_mm)
    if fit.penetration_mm <= PAD_MAX_PENETRATION_MM and far <= PAD_MAX_DISTANCE_MM:
        new["notes"] = (f"Feix #{out['feix']['id']} {out['feix']['name']} on {out['object']} "
                        f"by `dexgrasp plan adapt`, re-planned by the pad planner (seed "
                        f"{seed}), whose notes follow; the template-path fit it replaced: "
                        f"{out['notes']} Pad planner: {new['notes']}")
        return new
    out["notes"] += (f" The pad planner's grasp (seed {seed}) was not used: penetration "
                     f"{fit.penetration_mm:.2f} mm (at most {PAD_MAX_PENETRATION_MM:g}), "
                     f"farthest pad {far:.2f} mm (at most {PAD_MAX_DISTANCE_MM:g}).")
    return out


def daily_type_order(feix_ids=None) -> dict[str, list[int]]:
    """``{object: [Feix id, ...]}`` for every daily object of the catalog: the grasp types its
    catalog entry lists (``feix``, in increasing order: the catalog loader sorts them), only
    those in ``feix_ids`` when given (e.g. the types whose library posture passes), or the
    first listed one if none is."""
    from dexgrasp.objects.catalog import load_catalog
    out = {}
    for name, spec in load_catalog().items():
        if spec.category != "daily" or not spec.feix:
            continue
        pick = [i for i in spec.feix if feix_ids is None or i in feix_ids]
        out[name] = pick or list(spec.feix)[:1]
    return out


def daily_assignments(feix_ids=None) -> list[tuple[str, int]]:
    """``(object, Feix id)`` for every daily object of the catalog: the first grasp type its
    catalog entry lists (``feix``, sorted, so the lowest Feix number), or the first of them in
    ``feix_ids`` when given (e.g. the types whose library posture passes)."""
    return [(name, types[0]) for name, types in daily_type_order(feix_ids).items()]


def write_adapted(template_path, obj: str, out_dir, *, kin=None, **kw):
    """Adapt ``template_path`` to ``obj`` for the hand of ``kin`` (default the built-in one)
    and write ``out_dir/NN_name__obj.yaml``; returns the path. The file validates like any
    library file; its header names the template and, for another hand, that hand's file."""

    from dexgrasp.grasping.plan import dump_posture_text
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    as_type = _other_type(template_path, kw.get("as_type"))
    from dexgrasp.hand.spec import DEFAULT_SPEC_PATH
    from dexgrasp.library.feix import feix_grasp
    from dexgrasp.library.posture import repo_relative
    data = adapt_posture(template_path, obj, kin=kin, **kw)
    # named by the grasp type, so a template that is itself an object's posture
    # (NN_name__other.yaml, `--transfer-from`) gives NN_name__obj.yaml as well
    path = out_dir / daily_file_name(feix_grasp(int(data["feix"]["id"])).file_stem, obj)
    head = ["# yaml-language-server: $schema=../schema/posture.schema.json",
            f"# Feix #{data['feix']['id']} {data['feix']['name']} on {obj}: generated by "
            f"`dexgrasp plan adapt` from",
            f"# {repo_relative(template_path)}. Frames and units: grasp_library/README.md."]
    if as_type:
        head.insert(2, f"# {repo_relative(template_path)}, as the grasp type of")
        head[3] = f"# {repo_relative(as_type)}. Frames and units: grasp_library/README.md."
    if kin is not None and Path(kin.spec.path).resolve() != DEFAULT_SPEC_PATH.resolve():
        head.append(f"# Hand: {repo_relative(kin.spec.path)} (check and tune with --spec).")
    path.write_text(dump_posture_text(data, head))
    return path


def _size_distance(a: str, b: str) -> float:
    """How unlike two catalog objects' sizes are: the sum over their sorted bounding-box
    extents of ``|log e_a - log e_b|`` (0 for the same box; a factor of 2 on one side adds
    0.69)."""
    from dexgrasp.objects.catalog import load_catalog
    cat = load_catalog()
    ea, eb = (np.sort(np.log(np.asarray(cat[n].extents_m, float))) for n in (a, b))
    return float(np.abs(ea - eb).sum())


@lru_cache(maxsize=8)
def _run_passes(trials_path: str, mtime: float) -> tuple[dict, ...]:
    """The passing trials of a run's ``trials.jsonl`` as ``{"feix_id", "file", "object"}``,
    each file resolved (:func:`transfer_templates`); read once per file version, not once
    per object searched."""
    from dexgrasp.experiments.runner import read_trials
    from dexgrasp.library.posture import library_dir
    root = library_dir().parent
    out = []
    for t in read_trials(trials_path):
        m = t.get("metrics") or {}
        if not t.get("passed") or m.get("object") is None or not m.get("file"):
            continue
        f = Path(m["file"])
        if not f.is_file() and "grasp_library" in f.parts:
            f = root.joinpath(*f.parts[f.parts.index("grasp_library") + 1:])
        if f.is_file() and m.get("feix_id") is not None:
            out.append({"feix_id": int(m["feix_id"]), "file": f, "object": m["object"]})
    return tuple(out)


def transfer_templates(obj: str, type_ids, run_dir, top: int = 2) -> list[dict]:
    """The postures that passed in experiment run ``run_dir`` (its ``trials.jsonl``) whose
    grasp type is one of ``type_ids`` and whose object is another one than ``obj``, the
    ``top`` nearest in size (:func:`_size_distance`) per type, in ``type_ids`` order:
    ``[{"feix_id", "file", "object"}]``. A trial's file is looked up as recorded, else by
    its path from ``grasp_library/`` in this repository (a run made in another checkout);
    a file found in neither is skipped. Each file is read as it is now, which may differ
    from what the run judged."""
    path = (Path(run_dir) / "trials.jsonl").resolve()
    passes = _run_passes(str(path), path.stat().st_mtime if path.exists() else 0.0)
    out = []
    for i in dict.fromkeys(int(i) for i in type_ids):
        mine = [dict(c) for c in passes if c["feix_id"] == i and c["object"] != obj]
        out += sorted(mine, key=lambda c: (_size_distance(obj, c["object"]),
                                           c["object"]))[:top]
    return out


def search_daily_types(obj: str, type_ids, out_dir, *, library=None, spec=None,
                       protocol: str = "dexgrasp", seed: int = 0, pad=None, tune: bool = False,
                       budget: int = 8, transfer=()) -> dict:
    """Adapt ``obj``'s listed grasp types ``type_ids`` in order (each from its posture in
    ``library``, for the hand file ``spec``), judge each adapted file by the full
    validation protocol (tuned first with ``tune``), and keep the first that passes as
    ``out_dir/NN_name__obj.yaml``, removing every other file of ``obj`` there (one posture
    per object). If none passes, the ``transfer`` templates (:func:`transfer_templates`:
    grasps that hold other objects) are adapted in turn the same way, kinematically only
    (the pad planner, which would discard the template's grasp, is not run on them).
    When nothing passes, ``out_dir`` keeps the object's file as it was (perhaps tuned by
    hand), or gets the first type's file if it had none. The candidates are written in a
    scratch folder first, so a failure mid-search leaves ``out_dir`` as it was. Returns
    ``{"object", "kept" (file name), "passed", "tried": [{"feix_id", "passed", "drift_mm",
    "reasons", and for a transfer "from" (the template's object)}]}``."""
    import shutil
    import tempfile

    from dexgrasp.experiments.kinds.common import kinematics_from_config
    from dexgrasp.grasping.check import check_posture
    from dexgrasp.library.posture import find_posture, load_posture
    kin = kinematics_from_config({"hand": {"spec": str(spec) if spec else None}})
    out_dir = Path(out_dir)
    tried, files, keep = [], [], None
    cands = [(int(i), find_posture(int(i), library).path, None, pad) for i in type_ids]
    cands += [(c["feix_id"], c["file"], c["object"], False) for c in transfer]
    with tempfile.TemporaryDirectory(prefix=f"dexgrasp_{obj}_") as tmp:
        for k, (i, template, src, use_pad) in enumerate(cands):
            path = write_adapted(template, obj, Path(tmp) / str(k),
                                 kin=kin if spec else None, pad=use_pad, seed=seed)
            if tune:
                from dexgrasp.grasping.plan import tune_posture
                tune_posture(path, protocol=protocol, budget=budget, seed=seed, write=True,
                             kin=kin)
            res = check_posture(load_posture(path), protocol, kin=kin)
            tried.append({"feix_id": i, "passed": bool(res.passed),
                          "drift_mm": res.drift_mm, "reasons": list(res.reasons),
                          **({"from": src} if src else {})})
            files.append(path)
            if res.passed:
                keep = path
                _note_search(path, tried, protocol)
                break
        if keep is None and files and not list(out_dir.glob(f"*__{obj}.yaml")):
            keep = files[0]
        if keep is not None:
            out_dir.mkdir(parents=True, exist_ok=True)
            for old in out_dir.glob(f"*__{obj}.yaml"):
                old.unlink()
            shutil.copy(keep, out_dir / keep.name)
    if keep is None:
        keep = next(iter(sorted(out_dir.glob(f"*__{obj}.yaml"))), None)
    return {"object": obj, "kept": keep.name if keep else None,
            "passed": any(t["passed"] for t in tried), "tried": tried}


def tried_label(t) -> str:
    """``#9`` for a library template, ``#9 from eraser`` for a transfer."""
    return f"#{t['feix_id']}" + (f" from {t['from']}" if t.get("from") else "")


def search_note(tried, protocol: str) -> str:
    """The sentence a type search adds to the notes of the file it keeps."""
    failed = [tried_label(t) for t in tried if not t["passed"]]
    last = tried[-1]
    src = (f" (adapted from the posture that holds {last['from']}, kinematically)"
           if last.get("from") else "")
    return (f"Chosen by `dexgrasp plan daily --search` (protocol {protocol}): "
            + (f"the object's listed type{'s' if len(failed) > 1 else ''} "
               f"{', '.join(failed)} failed first; " if failed else "")
            + f"{tried_label(last)} passed{src} (drift {last['drift_mm']:.1f} mm).")


def _note_search(path: Path, tried, protocol: str) -> None:
    from dexgrasp.grasping.plan import _header, dump_posture_text
    text = path.read_text()
    data = safe_load(text)
    data["notes"] = f"{data.get('notes', '')} {search_note(tried, protocol)}".strip()
    path.write_text(dump_posture_text(data, _header(text)))
