"""Experiment kinds: what an experiment is made of, and the registry that finds one by name.

A kind is an :class:`ExperimentKind` built from four functions (plus an optional ``plots``)::

    make_trials(config) -> list[TrialSpec]
    run_trial(config, trial, seed, trial_dir) -> {"passed": bool, "metrics": {...}, ...}
    summarize(config, records) -> {...}
    plots(config, records, run_dir) -> [(title, path), ...]

``config`` is the validated, resolved experiment config (see :mod:`dexgrasp.experiments.schema`).
A module registers its kinds on import with :func:`register`; :func:`get_kind` imports
:mod:`dexgrasp.experiments.selftest` and, if it exists, :mod:`dexgrasp.experiments.kinds`.
:func:`execute_trial` is the runner's wrapper around ``run_trial`` (same in-process and in a
worker process): it derives the trial seed, times the call and turns an exception or an invalid
return value into an ``"error"`` record instead of crashing the run.
"""

from __future__ import annotations

import copy
import hashlib
import importlib
import math
import os
import re
import time
import traceback
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, get_args, get_origin

import numpy as np

from dexgrasp.errors import UnknownNameError

__all__ = ["REQUIRED", "object_schema", "TrialSpec", "ExperimentKind", "register", "get_kind",
           "known_kinds", "load_kinds", "trial_seed", "plan_trials", "execute_trial",
           "error_record", "to_jsonable", "trial_dir_name"]


class _Required:
    def __repr__(self) -> str:
        return "REQUIRED"


REQUIRED = _Required()
"""Default of a required field in the tuple form ``(type, REQUIRED, description)``."""
_JSON_TYPES = {bool: "boolean", int: "integer", float: "number", str: "string", list: "array",
               tuple: "array", dict: "object", type(None): "null"}


def _type_schema(typ) -> dict:
    if isinstance(typ, str):
        return {"type": typ}
    if isinstance(typ, tuple):
        return {"type": [_type_schema(t)["type"] for t in typ]}
    if get_origin(typ) in (list, tuple):
        args = get_args(typ)
        return {"type": "array", **({"items": _type_schema(args[0])} if args else {})}
    if typ in _JSON_TYPES:
        return {"type": _JSON_TYPES[typ]}
    raise TypeError(f"unsupported field type {typ!r}")


def _field_schema(spec) -> dict:
    if isinstance(spec, dict):
        return copy.deepcopy(spec)
    typ, default, desc, *bounds = spec
    s = _type_schema(typ)
    s["description"] = desc
    if default is not REQUIRED:
        s["default"] = copy.deepcopy(default)
    target = s.get("items", s)
    for key, b in zip(("minimum", "maximum"), bounds, strict=False):
        if b is not None:
            target[key] = b
    return s


def object_schema(fields: dict) -> dict:
    """A kind's ``params_schema`` (tuple form, field -> JSON schema, or a whole object schema)
    as a JSON object schema; tuple fields with REQUIRED, dict fields without default, are
    required."""
    if fields.get("type") == "object" and isinstance(fields.get("properties"), dict):
        return copy.deepcopy(fields)
    props = {k: _field_schema(v) for k, v in fields.items()}
    return {"type": "object", "properties": props, "additionalProperties": False,
            "required": [k for k, v in props.items() if "default" not in v]}


@dataclass
class TrialSpec:
    """One trial: a stable ``trial_id`` (unique within the run) and kind-specific ``params``.

    ``repeat`` is the repetition index when the config sets ``trials: N`` (0 otherwise).
    """

    trial_id: str
    params: dict = field(default_factory=dict)
    repeat: int = 0


def _no_plots(config: dict, records: list[dict], run_dir: Path) -> list[tuple[str, Path]]:
    return []


@dataclass
class ExperimentKind:
    """An experiment kind (see the module docstring for the function signatures).

    ``params_schema`` maps field -> ``(type, default, description, [min, [max]])`` (type a
    Python type such as ``int``, ``float``, ``list[int]`` or a JSON type name; default
    :data:`dexgrasp.experiments.schema.REQUIRED` for a required field), or field -> JSON schema,
    or is a whole JSON object schema. ``world_schema`` (same forms, optional) validates
    ``world.overrides``; without it any names are accepted. With ``handles_repeats`` the kind
    reads ``config["trials"]`` itself; otherwise the runner repeats every trial that many times.

    ``summarize`` and ``plots`` get the records in planned order, including ``status: "error"``
    records (``passed`` False, ``metrics`` {}, ``reason``); ``plots`` writes image files under
    ``run_dir`` (e.g. ``run_dir / "plots"``) and returns ``(title, path)`` pairs.
    """

    name: str
    params_schema: dict
    make_trials: Callable[[dict], list[TrialSpec]]
    run_trial: Callable[[dict, TrialSpec, int, Path], dict]
    summarize: Callable[[dict, list[dict]], dict]
    plots: Callable[[dict, list[dict], Path], list[tuple[str, Path]]] = _no_plots
    description: str = ""
    world_schema: dict | None = None
    handles_repeats: bool = False


_REGISTRY: dict[str, ExperimentKind] = {}
_KIND_MODULES = ("dexgrasp.experiments.selftest", "dexgrasp.experiments.kinds")


def register(kind: ExperimentKind, *, replace: bool = False) -> ExperimentKind:
    """Add ``kind`` to the registry (returns it). A second, different kind of the same name is
    an error unless ``replace``."""
    old = _REGISTRY.get(kind.name)
    if old is not None and old is not kind and not replace:
        raise ValueError(f"experiment kind '{kind.name}' is already registered")
    _REGISTRY[kind.name] = kind
    return kind


def load_kinds() -> None:
    """Import the modules that register the built-in kinds (a missing ``kinds`` is fine)."""
    for mod in _KIND_MODULES:
        try:
            importlib.import_module(mod)
        except ModuleNotFoundError as exc:
            if exc.name != mod:
                raise


def known_kinds() -> list[str]:
    """Sorted names of every registered kind."""
    load_kinds()
    return sorted(_REGISTRY)


def get_kind(name: str) -> ExperimentKind:
    """The kind called ``name``; unknown -> :class:`~dexgrasp.errors.UnknownNameError` (exit 2)."""
    load_kinds()
    try:
        return _REGISTRY[name]
    except KeyError:
        raise UnknownNameError("experiment kind", name, sorted(_REGISTRY)) from None


def trial_seed(run_seed: int, trial_id: str) -> int:
    """Per-trial seed in [0, 2**63): SeedSequence of the run seed and a SHA-256 of the id."""
    digest = hashlib.sha256(trial_id.encode("utf-8")).digest()
    words = [int.from_bytes(digest[i:i + 4], "little") for i in range(0, 16, 4)]
    state = np.random.SeedSequence([int(run_seed), *words]).generate_state(2, dtype=np.uint32)
    return int(state[0]) | (int(state[1]) & 0x7FFFFFFF) << 32


def plan_trials(kind: ExperimentKind, config: dict) -> list[TrialSpec]:
    """``kind.make_trials(config)``, repeated ``config["trials"]`` times unless the kind handles
    repeats; checks the ids are non-empty, unique strings."""
    trials = list(kind.make_trials(config))
    reps = config.get("trials")
    if reps is not None and not kind.handles_repeats:
        width = len(str(reps - 1))
        trials = [TrialSpec(f"{t.trial_id}-r{k:0{width}d}", dict(t.params), k)
                  for t in trials for k in range(reps)]
    seen: set[str] = set()
    for t in trials:
        if not isinstance(t, TrialSpec) or not isinstance(t.trial_id, str) or not t.trial_id:
            raise ValueError(f"{kind.name}.make_trials returned an invalid trial: {t!r}")
        if t.trial_id in seen:
            raise ValueError(f"{kind.name}.make_trials returned trial_id '{t.trial_id}' twice")
        seen.add(t.trial_id)
    return trials


def to_jsonable(obj: Any) -> Any:
    """Plain JSON data: numpy -> Python, tuples -> lists, paths -> str, NaN/inf -> None."""
    if isinstance(obj, dict):
        return {str(k): to_jsonable(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [to_jsonable(v) for v in obj]
    if isinstance(obj, np.ndarray | np.generic):
        return to_jsonable(obj.tolist())
    if isinstance(obj, float):
        return obj if math.isfinite(obj) else None
    if obj is None or isinstance(obj, (bool, int, str)):
        return obj
    if isinstance(obj, Path):
        return str(obj)
    raise TypeError(f"{type(obj).__name__} is not JSON-serialisable")


def trial_dir_name(trial_id: str) -> str:
    """A file-system-safe directory name for a trial id."""
    return re.sub(r"[^A-Za-z0-9._-]", "_", trial_id)


def error_record(trial: TrialSpec, seed: int, reason: str, wall_time_s: float = 0.0,
                 **extra) -> dict:
    """The record of a trial that did not complete."""
    return {"trial_id": trial.trial_id, "status": "error", "passed": False, "reason": reason,
            "metrics": {}, "params": to_jsonable(trial.params), "repeat": trial.repeat,
            "seed": seed, "wall_time_s": round(wall_time_s, 6), **extra}


def _artifact(path, run_dir: Path) -> str:
    p = Path(path)
    if p.is_absolute():
        p = Path(os.path.relpath(p, run_dir))
    return p.as_posix()


def execute_trial(kind_name: str, config: dict, trial: TrialSpec, run_dir: Path) -> dict:
    """Run one trial and return its complete record (never raises ``Exception``).

    The trial directory ``run_dir/trials/<id>`` exists during the call and is removed if left
    empty. ``artifacts`` may be absolute paths or paths relative to ``run_dir``; they are stored
    relative to ``run_dir``.
    """
    kind = get_kind(kind_name)
    seed = trial_seed(config["seed"], trial.trial_id)
    trial_dir = Path(run_dir) / "trials" / trial_dir_name(trial.trial_id)
    trial_dir.mkdir(parents=True, exist_ok=True)
    t0 = time.perf_counter()
    try:
        out = kind.run_trial(config, trial, seed, trial_dir)
        wall = time.perf_counter() - t0
        out = to_jsonable(out)
        if not isinstance(out, dict) or not isinstance(out.get("passed"), bool) or \
                not isinstance(out.get("metrics"), dict):
            raise TypeError(f"run_trial returned {str(out)[:200]!r}; expected a dict with a "
                            f"bool 'passed' and a dict 'metrics'")
        out["artifacts"] = [_artifact(a, Path(run_dir)) for a in out.get("artifacts", [])]
        if not out["artifacts"]:
            del out["artifacts"]
    except Exception as exc:
        tb = "".join(traceback.format_exception(exc)[-6:])
        return error_record(trial, seed, f"{type(exc).__name__}: {exc}",
                            time.perf_counter() - t0, traceback=tb)
    finally:
        if trial_dir.is_dir() and not any(trial_dir.iterdir()):
            trial_dir.rmdir()
    rec = {"trial_id": trial.trial_id, "status": "ok", "passed": out.pop("passed")}
    if "reason" in out:
        rec["reason"] = str(out.pop("reason"))
    rec["metrics"] = out.pop("metrics")
    rec.update({k: v for k, v in out.items() if k not in ("trial_id", "seed", "status")})
    rec.update({"params": to_jsonable(trial.params), "repeat": trial.repeat, "seed": seed,
                "wall_time_s": round(wall, 6)})
    return rec
