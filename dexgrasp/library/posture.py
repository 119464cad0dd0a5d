"""Grasp-library posture files: the format, validation that reports every error, and loading.

A posture file ``grasp_library/feix/NN_snake_name.yaml`` stages one Feix grasp type on one
object of ``objects/`` (format: grasp_library/README.md; JSON Schema:
:mod:`dexgrasp.library.jsonschema`). Units are in the field names (``_mm``, ``_deg``, ``_s``);
the loaded :class:`Posture` is SI: metres, radians, seconds.

Frames: the palm frame has +x palmar (the palm normal, out of the palm), +y radial (towards the
thumb), +z distal (towards the fingertips), origin at the centre of the wrist face.
``hand_pose`` is the palm frame in the object frame (URDF fixed-axis roll-pitch-yaw about the
object axes). Actuator angles are in each actuator's own coordinate; an actuator a keyframe
does not name keeps its previous value (0 before the first keyframe).

:func:`validate_paths` and :func:`load_posture` collect every problem of a file (unknown keys
at any level, wrong types, unknown actuators, links and objects, out-of-range angles,
non-positive durations, stage order, disagreement with the file name and the taxonomy table),
each as a :class:`~dexgrasp.errors.SpecError` reading ``file:line: field: message``.
"""

from __future__ import annotations

import copy
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from dexgrasp.errors import InputError, SpecError, UnknownNameError
from dexgrasp.experiments.schema import apply_defaults, validate
from dexgrasp.hand.names import ACTUATOR_NAMES
from dexgrasp.kinematics.chain import transform
from dexgrasp.library.feix import (
    FeixGrasp,
    check_contact_groups,
    check_feix_block,
    feix_grasp,
    hint,
)
from dexgrasp.library.jsonschema import (
    POSTURE_SCHEMA,
    REQUIRED_STAGES,
    SCHEMA_COMMENT,
    STAGES,
    actuator_limits_deg,
    actuator_stall_torque_nm,
)
from dexgrasp.yamlio import Located, load_yaml

__all__ = ["STAGES", "REQUIRED_STAGES", "SCHEMA_COMMENT", "POSTURE_SCHEMA", "LibraryError",
           "PostureKeyframe", "ContactGroup", "digit_of", "Posture", "library_dir",
           "actuator_limits_deg", "posture_files", "validate_file", "validate_paths",
           "load_posture", "load_library", "find_posture", "hand_pose_matrix",
           "hand_pose_mapping", "repo_relative"]

_LIMIT_TOL_DEG = 1e-6  # slack on the actuator-range check [deg] (round-off of rad <-> deg)


class LibraryError(InputError):
    """Every problem found in posture files; ``errors`` holds one SpecError each."""

    def __init__(self, errors: list[SpecError]):
        self.errors = list(errors)
        super().__init__("\n".join(str(e) for e in self.errors))


#: an ``extended`` contact group's fingers count as straight with their PIP crank (actuator
#: ``{finger}_pip``, 0..89.02 deg for PIP 0..90 deg) at most this far flexed once the grasp
#: settles [deg]: room for a relaxed finger lying along a handle (the #17 files command 0-8
#: deg), not for one curled round it (36 deg on the tuned toothbrush candidate that made the
#: rule, 2026-12-23)
EXTENDED_PIP_MAX_DEG = 20.0


@dataclass(frozen=True)
class PostureKeyframe:
    """One staged target: ``actuators`` (16,) [rad] reached ``duration_s`` [s] after the
    previous keyframe, i.e. at ``time_s`` [s] on the keyframe clock; ``torque_limits``
    (16,) [N m] the drive torque limits in force from it on (``inf``: none; the file's
    ``torque_limits_nm``, accumulated like the actuators)."""

    stage: str
    duration_s: float
    time_s: float
    actuators: np.ndarray
    torque_limits: np.ndarray | None = None

    @property
    def limited(self) -> dict[str, float]:
        """``{actuator: limit [N m]}`` of the torque-limited actuators at this keyframe."""
        if self.torque_limits is None:
            return {}
        return {n: float(v) for n, v in zip(ACTUATOR_NAMES, self.torque_limits, strict=True)
                if np.isfinite(v)}


@dataclass(frozen=True)
class ContactGroup:
    """At least ``min`` of ``links`` of virtual finger ``vf`` must touch the object, on at
    least ``min_digits`` distinct digits (:func:`digit_of`). ``region`` ``"tip"`` counts only
    what a distal link presses with its fingertip (the distal half of its tip dome,
    :func:`dexgrasp.hand.geometry.in_tip_region`): a tip pinch, which a pad pinch must not
    pass for; ``"any"`` (default) counts the whole link. ``extended`` (fingers only): each of
    the group's digits must also stay straight once the grasp settles, its PIP crank at most
    :data:`EXTENDED_PIP_MAX_DEG` (the extended index of #17 Index Finger Extension, which a
    squeeze that curls the index round the handle must not pass for)."""

    vf: int
    links: tuple[str, ...]
    min: int
    min_digits: int = 1
    region: str = "any"
    extended: bool = False

    def counted(self, anywhere, on_tip):
        """What the group counts: ``on_tip`` (links or forces pressed with the fingertip) for
        a ``tip`` group, else ``anywhere`` (the whole links)."""
        return on_tip if self.region == "tip" else anywhere

    def unmet(self, touching, tip_touching=()) -> str | None:
        """Why ``touching`` (link names; ``tip_touching``: the links touching with their
        fingertip, for a ``tip`` group) does not meet the group, or ``None``."""
        hit = [ln for ln in self.links if ln in self.counted(touching, tip_touching)]
        digits = sorted({digit_of(ln) for ln in hit})
        if len(hit) < self.min or len(digits) < self.min_digits:
            where = " with their fingertips" if self.region == "tip" else ""
            return (f"VF{self.vf}: {len(hit)} of {list(self.links)} touch the object{where} "
                    f"({', '.join(hit) or 'none'}; digits {', '.join(digits) or 'none'}), "
                    f"need {self.min} link(s) on {self.min_digits} digit(s)")
        return None

    def margin_n(self, forces, tip_forces=None) -> float:
        """How hard the weakest contact this group depends on presses [N], from ``forces``
        (link name -> normal force; ``tip_forces``: the part of it pressed with the
        fingertip, for a ``tip`` group): the ``min``-th largest force among its links or the
        ``min_digits``-th largest of its digits' strongest links, whichever is lower (0 when
        too few touch at all). The group is met (:meth:`unmet`, on the links pressing above a
        threshold) exactly when this margin exceeds that threshold: a pass whose margin sits
        just above it holds by a thread."""
        forces = self.counted(forces, tip_forces or {})
        per_link = {ln: float(forces.get(ln, 0.0)) for ln in self.links}
        digit: dict[str, float] = {}
        for ln, v in per_link.items():
            digit[digit_of(ln)] = max(digit.get(digit_of(ln), 0.0), v)
        f = sorted(per_link.values(), reverse=True)
        g = sorted(digit.values(), reverse=True)

        def kth(v, k):
            return float("inf") if k <= 0 else (v[k - 1] if len(v) >= k else 0.0)
        return min(kth(f, self.min), kth(g, self.min_digits))

    def bent(self, actuators_deg) -> str | None:
        """Why an ``extended`` group's digits are not straight at ``actuators_deg`` (actuator
        name -> measured angle [deg]), or ``None`` (also when the group is not ``extended``)."""
        if not self.extended:
            return None
        out = []
        for d in sorted({digit_of(ln) for ln in self.links}):
            v = actuators_deg.get(f"{d}_pip")
            if v is not None and v > EXTENDED_PIP_MAX_DEG:
                out.append(f"{d} PIP crank {v:.1f} deg")
        if not out:
            return None
        return (f"VF{self.vf}: not extended ({', '.join(out)} > {EXTENDED_PIP_MAX_DEG:g} deg "
                f"once settled): the grasp type needs that finger straight")


def digit_of(link: str) -> str:
    """The digit a link belongs to: ``thumb``, ``index``, ..., or ``palm``."""
    return link.split("_")[0]


@dataclass(frozen=True)
class Posture:
    """A validated posture, SI: ``hand_pose_T_object_palm`` 4x4 [m], ``approach_offset``
    (3,) [m] in the palm frame, keyframe actuators [rad], durations and times [s]."""

    path: Path
    feix: FeixGrasp
    object: str
    hand_pose_T_object_palm: np.ndarray
    approach_offset: np.ndarray
    approach_duration_s: float
    keyframes: tuple[PostureKeyframe, ...]
    expected_contacts: tuple[ContactGroup, ...]
    notes: str = ""

    @property
    def stages(self) -> tuple[str, ...]:
        return tuple(k.stage for k in self.keyframes)

    @property
    def times_s(self) -> np.ndarray:
        """Cumulative keyframe times [s] (strictly increasing)."""
        return np.array([k.time_s for k in self.keyframes])

    @property
    def actuators(self) -> np.ndarray:
        """(K, 16) keyframe actuator targets [rad]."""
        return np.stack([k.actuators for k in self.keyframes])

    @property
    def pregrasp_T_object_palm(self) -> np.ndarray:
        """The retreated palm pose (hand_pose moved by ``approach_offset`` in the palm frame)."""
        return self.hand_pose_T_object_palm @ transform(self.approach_offset)

    def keyframe(self, stage: str) -> PostureKeyframe:
        """The last keyframe of ``stage``."""
        for k in reversed(self.keyframes):
            if k.stage == stage:
                return k
        raise UnknownNameError("stage", stage, self.stages)

    def to_dict(self) -> dict:
        """JSON-ready summary (SI values, plus degrees for the actuators)."""
        return {
            "file": str(self.path), "feix": self.feix.to_dict(), "object": self.object,
            "hand_pose_T_object_palm": self.hand_pose_T_object_palm.tolist(),
            "approach": {"offset_m": self.approach_offset.tolist(),
                         "duration_s": self.approach_duration_s},
            "keyframes": [{"stage": k.stage, "duration_s": k.duration_s, "time_s": k.time_s,
                           "actuators_rad": k.actuators.tolist(),
                           "actuators_deg": {n: round(float(np.degrees(v)), 6) for n, v in
                                             zip(ACTUATOR_NAMES, k.actuators, strict=True)},
                           "torque_limits_nm": k.limited}
                          for k in self.keyframes],
            "expected_contacts": [{"vf": c.vf, "links": list(c.links), "min": c.min,
                                   "min_digits": c.min_digits, "region": c.region,
                                   "extended": c.extended}
                                  for c in self.expected_contacts],
            "notes": self.notes}


def hand_pose_matrix(hp: dict) -> np.ndarray:
    """``T_object_palm`` (4x4, metres) of a file's ``hand_pose`` mapping (``position_mm``,
    URDF roll-pitch-yaw ``rpy_deg``, zero when absent)."""
    return transform(np.asarray(hp["position_mm"], float) * 1e-3,
                     np.radians(hp.get("rpy_deg", [0.0, 0.0, 0.0])))


def hand_pose_mapping(T_object_palm) -> dict:
    """The file's ``hand_pose`` mapping of a 4x4 ``T_object_palm`` (mm and deg, the file's
    0.01 resolution): the inverse of :func:`hand_pose_matrix`."""
    from dexgrasp.hand.urdf import matrix_to_rpy
    T = np.asarray(T_object_palm, float)
    return {"position_mm": [round(float(v) * 1e3, 2) for v in T[:3, 3]],
            "rpy_deg": [round(float(np.degrees(v)), 2) for v in matrix_to_rpy(T[:3, :3])]}


def library_dir() -> Path:
    """The repository's ``grasp_library/feix`` folder."""
    return Path(__file__).resolve().parents[2] / "grasp_library" / "feix"


def repo_relative(path) -> str:
    """``path`` relative to the repository (or the working directory) when inside it, else
    absolute (for listings and generated file headers)."""
    p = Path(path).resolve()
    for root in (library_dir().parents[1], Path.cwd()):
        try:
            return p.relative_to(root).as_posix()
        except ValueError:
            continue
    return str(p)


def _known_objects() -> tuple[str, ...]:
    """Object names: the catalog's if it loads, else the folder names in ``objects/``."""
    try:
        from dexgrasp.objects.catalog import list_objects
        return tuple(list_objects())
    except (ImportError, InputError):
        root = Path(__file__).resolve().parents[2] / "objects"
        return tuple(sorted(p.name for p in root.iterdir() if p.is_dir())) \
            if root.is_dir() else ()


def _check_keyframes(kfs, ok) -> list:
    out: list[tuple[tuple, str]] = []
    lim = actuator_limits_deg()
    rank, seen, order = -1, set(), " -> ".join(REQUIRED_STAGES) + " [-> lift -> release]"
    stall = actuator_stall_torque_nm()
    for i, kf in enumerate(kfs if isinstance(kfs, list) else []):
        if not isinstance(kf, dict):
            continue
        st = kf.get("stage")
        if st in STAGES:
            seen.add(st)
            if STAGES.index(st) < rank:
                out.append((("keyframes", i, "stage"), f"stage '{st}' after "
                            f"'{STAGES[rank]}': stages must go {order}"))
            rank = max(rank, STAGES.index(st))
        acts = kf.get("actuators_deg")
        for n, v in (acts.items() if isinstance(acts, dict) else ()):
            p = ("keyframes", i, "actuators_deg", n)
            if n not in lim:
                out.append((p, f"unknown actuator '{n}'{hint(n, lim)}; valid: "
                               f"{', '.join(ACTUATOR_NAMES)}"))
            elif ok(p) and not lim[n][0] - _LIMIT_TOL_DEG <= v <= lim[n][1] + _LIMIT_TOL_DEG:
                out.append((p, f"{v:g} deg is outside the valid range [{lim[n][0]:g}, "
                               f"{lim[n][1]:g}] deg of actuator '{n}'"))
        tl = kf.get("torque_limits_nm")
        for n, v in (tl.items() if isinstance(tl, dict) else ()):
            p = ("keyframes", i, "torque_limits_nm", n)
            if n not in lim:
                out.append((p, f"unknown actuator '{n}'{hint(n, lim)}; valid: "
                               f"{', '.join(stall)}"))
            elif n not in stall:
                out.append((p, f"'{n}' is a servo, which takes no torque limit; limited "
                               f"actuators: {', '.join(stall)}"))
            elif ok(p) and v > stall[n] + 1e-9:
                out.append((p, f"{v:g} N m is above the stall torque of '{n}' at its duty "
                               f"limit ({stall[n]:.4g} N m): it would limit nothing"))
    missing = [s for s in REQUIRED_STAGES if s not in seen]
    if isinstance(kfs, list) and missing and ok(("keyframes",)):
        out.append((("keyframes",), f"missing stage {', '.join(missing)}; stages must go "
                                    f"{order}"))
    return out


def _readonly(a) -> np.ndarray:
    a = np.array(a, dtype=float)
    a.setflags(write=False)
    return a


def _build(loc: Located, grasp: FeixGrasp) -> Posture:
    data = apply_defaults(copy.deepcopy(loc.data), POSTURE_SCHEMA)
    hp, ap = data["hand_pose"], data["approach"]
    a, t, kfs = np.zeros(len(ACTUATOR_NAMES)), 0.0, []
    tau = np.full(len(ACTUATOR_NAMES), np.inf)
    for kf in data["keyframes"]:
        a, tau = a.copy(), tau.copy()
        for n, v in kf["actuators_deg"].items():
            a[ACTUATOR_NAMES.index(n)] = np.radians(v)
        for n, v in (kf.get("torque_limits_nm") or {}).items():
            tau[ACTUATOR_NAMES.index(n)] = float(v)
        t += float(kf["duration_s"])
        kfs.append(PostureKeyframe(kf["stage"], float(kf["duration_s"]), t, _readonly(a),
                                   _readonly(tau)))
    return Posture(
        path=Path(loc.file), feix=grasp, object=data["object"],
        hand_pose_T_object_palm=_readonly(hand_pose_matrix(hp)),
        approach_offset=_readonly(np.array(ap["offset_mm"]) * 1e-3),
        approach_duration_s=float(ap["duration_s"]), keyframes=tuple(kfs),
        expected_contacts=tuple(ContactGroup(g["vf"], tuple(g["links"]), g.get("min", 1),
                                             g.get("min_digits", 1), g.get("region", "any"),
                                             bool(g.get("extended", False)))
                                for g in data["expected_contacts"]),
        notes=data["notes"])


def _load(path) -> tuple[list[SpecError], Posture | None]:
    try:
        loc = load_yaml(path)
    except SpecError as err:
        return [err], None
    data = loc.data
    if not isinstance(data, dict):
        return [loc.error((), "expected a mapping of posture fields")], None
    found = validate(data, POSTURE_SCHEMA)
    bad = [p for p, _ in found]

    def ok(path: tuple) -> bool:
        n = len(path)
        return not any(b[:n] == path or path[:len(b)] == b for b in bad)

    more, grasp = check_feix_block(loc.file, data.get("feix"), ok)
    obj = data.get("object")
    if isinstance(obj, str) and ok(("object",)) and obj not in (known := _known_objects()):
        more.append((("object",), f"unknown object '{obj}': no folder objects/{obj}"
                                  f"{hint(obj, known)}"))
    from dexgrasp.library.feix import _FILE_RE
    m = _FILE_RE.match(Path(loc.file).name)
    if m and m[3] and isinstance(obj, str) and ok(("object",)) and obj != m[3]:
        more.append((("object",), f"object '{obj}' does not match the file name "
                                  f"'{Path(loc.file).name}' (expects object '{m[3]}')"))
    more += _check_keyframes(data.get("keyframes"), ok)
    more += check_contact_groups(data.get("expected_contacts"), grasp, ok)
    errors = sorted((loc.error(p, m) for p, m in found + more), key=lambda e: e.line or 0)
    if errors or grasp is None:
        return errors, None
    return [], _build(loc, grasp)


def posture_files(paths=None) -> tuple[list[Path], list[SpecError]]:
    """The ``*.yaml`` files of ``paths`` (files, or folders searched with their subfolders;
    default :func:`library_dir`), sorted, and an error for each path that does not exist."""
    files, errors = [], []
    for p in [Path(x) for x in (paths or [library_dir()])]:
        if p.is_dir():
            files += sorted(p.rglob("*.yaml"))
        elif p.is_file():
            files.append(p)
        else:
            errors.append(SpecError("no such file or directory", file=str(p)))
    return files, errors


def validate_file(path: str | Path) -> list[SpecError]:
    """Every problem of one posture file (empty when it is valid)."""
    return _load(path)[0]


def validate_paths(paths=None) -> list[SpecError]:
    """Every problem of every posture file in ``paths`` (default: the whole library)."""
    files, errors = posture_files(paths)
    for f in files:
        errors += validate_file(f)
    return errors


def load_posture(path: str | Path) -> Posture:
    """Load one posture file; raises :class:`LibraryError` with every problem found."""
    errors, posture = _load(path)
    if errors:
        raise LibraryError(errors)
    return posture


def load_library(directory: str | Path | None = None) -> list[Posture]:
    """Every posture of ``directory`` (default :func:`library_dir`), by Feix id; raises
    :class:`LibraryError` with the problems of all files."""
    files, errors = posture_files([directory or library_dir()])
    out = []
    for f in files:
        errs, posture = _load(f)
        errors += errs
        if posture is not None:
            out.append(posture)
    if errors:
        raise LibraryError(errors)
    return sorted(out, key=lambda p: p.feix.id)


def find_posture(id_or_name: int | str, directory: str | Path | None = None) -> Posture:
    """The posture of a Feix grasp given by id, name, slug or file stem (see
    :func:`~dexgrasp.library.feix.feix_grasp`)."""
    grasp = feix_grasp(id_or_name)
    d = Path(directory or library_dir())
    path = d / f"{grasp.file_stem}.yaml"
    if not path.is_file():
        raise UnknownNameError("posture file", f"{path}", [p.name for p in sorted(
            d.glob("*.yaml"))])
    return load_posture(path)
