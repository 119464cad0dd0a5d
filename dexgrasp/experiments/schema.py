"""The experiment YAML: schema, ``--set`` overrides and validation that reports every error.

:func:`load_config` reads a file, applies ``--set key.path=value`` overrides, validates the
whole document (the top level here, ``params`` by the kind's schema) and returns the resolved
config with every default filled in. All problems are collected and raised together as an
:class:`ExperimentConfigError` whose lines read ``file:line: field: message`` (``--set:
field: message`` for an overridden field). :func:`experiment_json_schema` gives the same schema
as JSON Schema for editors. Validation implements the JSON-Schema subset used here (type,
enum, const, minimum/maximum and exclusive bounds, properties, required, additionalProperties,
items, minItems/maxItems) without a dependency. :func:`load_hand_spec` gives a kind the hand
model of a config, with ``hand.overrides`` applied.
"""

from __future__ import annotations

import copy
import json
import math
import os
from pathlib import Path
from typing import Any

import yaml

from dexgrasp.errors import InputError, SpecError
from dexgrasp.experiments.registry import REQUIRED, get_kind, known_kinds, object_schema
from dexgrasp.yamlio import Located, load_yaml, path_str, safe_load

__all__ = ["REQUIRED", "ExperimentConfigError", "load_config", "validate_config",
           "parse_set", "experiment_json_schema", "write_json_schema", "load_hand_spec",
           "object_schema", "validate", "apply_defaults", "TOP_SCHEMA"]

_WORDS = {"boolean": "true or false", "integer": "an integer", "number": "a number",
          "string": "a string", "array": "a list", "object": "a mapping", "null": "null"}


def _is(value, t: str) -> bool:
    if t in ("integer", "number") and isinstance(value, bool):
        return False
    return {"integer": lambda v: isinstance(v, int), "null": lambda v: v is None,
            "number": lambda v: isinstance(v, (int, float)),
            "boolean": lambda v: isinstance(v, bool), "string": lambda v: isinstance(v, str),
            "array": lambda v: isinstance(v, list), "object": lambda v: isinstance(v, dict),
            }[t](value)


def validate(value, schema: dict, path: tuple = ()) -> list[tuple[tuple, str]]:
    """Every violation of ``schema`` by ``value`` as ``(path, message)``, in document order."""
    types = schema.get("type")
    types = [types] if isinstance(types, str) else types
    if types and not any(_is(value, t) for t in types):
        want = " or ".join(_WORDS[t] for t in types)
        return [(path, f"expected {want}, got {value!r} ({type(value).__name__})")]
    if "const" in schema and value != schema["const"]:
        return [(path, f"must be {schema['const']!r}, got {value!r}")]
    if "enum" in schema and value not in schema["enum"]:
        return [(path, f"must be one of {', '.join(map(repr, schema['enum']))}; got {value!r}")]
    out: list[tuple[tuple, str]] = []
    if isinstance(value, (int, float)) and not isinstance(value, bool):
        if not math.isfinite(value):
            return [(path, f"must be finite, got {value}")]
        for key, bad, op in (("minimum", lambda v, b: v < b, ">="),
                             ("exclusiveMinimum", lambda v, b: v <= b, ">"),
                             ("maximum", lambda v, b: v > b, "<="),
                             ("exclusiveMaximum", lambda v, b: v >= b, "<")):
            if key in schema and bad(value, schema[key]):
                out.append((path, f"must be {op} {schema[key]}, got {value}"))
    if isinstance(value, list):
        if len(value) < schema.get("minItems", 0):
            out.append((path, f"needs at least {schema['minItems']} items, got {len(value)}"))
        if "maxItems" in schema and len(value) > schema["maxItems"]:
            out.append((path, f"allows at most {schema['maxItems']} items, got {len(value)}"))
        if isinstance(schema.get("items"), dict):
            for i, v in enumerate(value):
                out += validate(v, schema["items"], path + (i,))
    if isinstance(value, dict):
        props = schema.get("properties", {})
        extra = schema.get("additionalProperties", True)
        out += [(path + (k,), "missing required field") for k in schema.get("required", ())
                if k not in value]
        for k, v in value.items():
            if k in props:
                out += validate(v, props[k], path + (k,))
            elif extra is False:
                out.append((path + (k,), f"unknown field; expected one of: {', '.join(props)}"))
            elif isinstance(extra, dict):
                out += validate(v, extra, path + (k,))
    return out


def apply_defaults(value: dict, schema: dict) -> dict:
    """Fill missing properties that have a ``default`` (recursively, in place); returns value."""
    for k, sub in schema.get("properties", {}).items():
        if k not in value and "default" in sub:
            value[k] = copy.deepcopy(sub["default"])
        if isinstance(value.get(k), dict) and "properties" in sub:
            apply_defaults(value[k], sub)
    return value

_ANY = {"description": "any YAML value"}
TOP_SCHEMA: dict = {
    "type": "object", "additionalProperties": False, "required": ["experiment"],
    "properties": {
        "experiment": {"type": "string", "description": "experiment kind name"},
        "name": {"type": "string", "description": "run name (default: the file name)"},
        "description": {"type": "string", "default": "", "description": "free text"},
        "seed": {"type": "integer", "minimum": 0, "default": 0,
                 "description": "run seed; each trial's seed derives from it and the trial_id"},
        "hand": {"type": "object", "default": {}, "additionalProperties": False, "properties": {
            "spec": {"type": "string", "default": "builtin",
                     "description": "hand-spec YAML path (relative to this file) or 'builtin'"},
            "supply_voltage": {"type": "number", "exclusiveMinimum": 0, "default": 12.0,
                               "description": "supply voltage [V]"},
            "overrides": {"type": "object", "default": {}, "additionalProperties": _ANY,
                          "description": "dotted hand-spec path -> value, in the spec file's "
                                         "units (e.g. finger.proximal_mm: 52.0)"}}},
        "world": {"type": "object", "default": {}, "additionalProperties": False, "properties": {
            "overrides": {"type": "object", "default": {}, "additionalProperties": _ANY,
                          "description": "world parameter name -> value (SI units)"}}},
        "trials": {"type": ["integer", "null"], "minimum": 1, "default": None,
                   "description": "repeat every trial this many times (seeds differ)"},
        "params": {"type": "object", "default": {},
                   "description": "kind-specific parameters"},
    },
}


class ExperimentConfigError(InputError):
    """Every problem found in an experiment config; ``errors`` holds one SpecError each."""

    def __init__(self, errors: list[SpecError]):
        self.errors = errors
        super().__init__("\n".join(str(e) for e in errors))


def parse_set(text: str) -> tuple[tuple[str, ...], Any]:
    """``'a.b=6'`` -> ``(('a', 'b'), 6)``; the value is parsed as a YAML scalar or flow value."""
    key, sep, raw = text.partition("=")
    key = key.strip()
    if not sep or not key or any(not p for p in key.split(".")):
        raise SpecError(f"'{text}' is not KEY.PATH=VALUE", file="--set")
    try:
        value = safe_load(raw) if raw.strip() else ""
    except yaml.YAMLError as exc:
        raise SpecError(f"cannot parse value '{raw}': {exc}", file="--set",
                        field=key) from None
    return tuple(key.split(".")), value


def _apply_override(data: dict, path: tuple, value, origin: dict, label: str):
    node: Any = data
    for i, p in enumerate(path[:-1]):
        if isinstance(node, list) and p.isdigit() and int(p) < len(node):
            node = node[int(p)]
            continue
        if not isinstance(node, dict):
            raise SpecError(f"cannot set a field inside a {type(node).__name__} ({label})",
                            file="--set", field=path_str(path[:i]))
        if p in node and not isinstance(node[p], (dict, list)):
            raise SpecError(f"cannot set a field inside a {type(node[p]).__name__} ({label})",
                            file="--set", field=path_str(path[:i + 1]))
        if p not in node:
            node[p] = {}
            origin.setdefault(path[:i + 1], label)
        node = node[p]
    last = path[-1]
    if isinstance(node, list) and last.isdigit() and int(last) < len(node):
        node[int(last)] = value
        path = path[:-1] + (int(last),)
    elif isinstance(node, dict):
        node[last] = value
    else:
        raise SpecError(f"cannot set a field inside a {type(node).__name__} ({label})",
                        file="--set", field=path_str(path[:-1]))
    origin[path] = label


def validate_config(loc: Located, sets=(), *, seed: int | None = None) -> dict:
    """Apply ``sets`` (strings ``KEY=VALUE``) and ``seed``, validate, fill defaults, resolve."""
    data = copy.deepcopy(loc.data)
    if not isinstance(data, dict):
        raise ExperimentConfigError([loc.error((), "expected a mapping of experiment fields")])
    errors: list[SpecError] = []
    origin: dict[tuple, str] = {}
    overrides = []
    for s in sets:
        try:
            overrides.append((*parse_set(s), f"--set {s}"))
        except SpecError as err:
            errors.append(err)
    if seed is not None:
        overrides.append((("seed",), seed, f"--seed {seed}"))
    for path, value, label in overrides:
        try:
            _apply_override(data, path, value, origin, label)
        except SpecError as err:
            errors.append(err)

    def err(path, msg):
        for i in range(len(path), -1, -1):
            if path[:i] in origin:
                return SpecError(f"{msg} ({origin[path[:i]]})", file="--set",
                                 field=path_str(path))
        return loc.error(path, msg)

    found = validate(data, TOP_SCHEMA)
    kind = None
    if isinstance(data.get("experiment"), str):
        names = known_kinds()
        if data["experiment"] in names:
            kind = get_kind(data["experiment"])
        else:
            found.append((("experiment",), f"unknown experiment kind '{data['experiment']}'; "
                                            f"known: {', '.join(names)}"))
    params = data.get("params", {})
    if kind is not None and isinstance(params, dict):
        found += validate(params, object_schema(kind.params_schema), ("params",))
    world = data.get("world", {})
    if kind is not None and kind.world_schema is not None and isinstance(world, dict) and \
            isinstance(world.get("overrides", {}), dict):
        found += validate(world.get("overrides", {}), object_schema(kind.world_schema),
                          ("world", "overrides"))
    hand = data.get("hand", {})
    if isinstance(hand, dict) and not any(p[:1] == ("hand",) for p, _ in found):
        apply_defaults(hand, TOP_SCHEMA["properties"]["hand"])
        found += _resolve_hand(hand, loc, origin)
    if not found:
        apply_defaults(data, TOP_SCHEMA)
        apply_defaults(data["params"], object_schema(kind.params_schema))
        data.setdefault("name", Path(loc.file).stem)
    errors += [err(p, m) for p, m in found]
    if errors:
        raise ExperimentConfigError(errors)
    order = list(TOP_SCHEMA["properties"])
    return json.loads(json.dumps({k: data[k] for k in order if k in data}))


def load_config(path: str | Path, sets=(), *, seed: int | None = None) -> dict:
    """Read, override, validate and resolve an experiment YAML (see :func:`validate_config`)."""
    return validate_config(load_yaml(path), sets, seed=seed)


def _resolve_hand(hand: dict, loc: Located, origin: dict) -> list[tuple[tuple, str]]:
    if hand["spec"] != "builtin":
        p = Path(hand["spec"]).expanduser()
        if not p.is_absolute() and ("hand", "spec") not in origin and ("hand",) not in origin:
            p = Path(loc.file).parent / p
        hand["spec"] = os.path.normpath(p)
        if not p.is_file():
            return [(("hand", "spec"), f"hand spec file not found: {hand['spec']}")]
    elif not hand["overrides"]:
        return []
    try:
        _build_hand(hand["spec"], hand["overrides"])
    except _OverrideError as exc:
        return [(("hand", "overrides", k), m) for k, m in exc.errors]
    except SpecError as exc:
        return [(("hand", "spec"), f"invalid hand spec: {exc}")]
    return []


class _OverrideError(Exception):
    def __init__(self, errors: list[tuple[str, str]]):
        super().__init__("; ".join(f"{k}: {m}" for k, m in errors))
        self.errors = errors


def _key_path(key: str) -> str:
    return path_str(tuple(int(p) if p.isdigit() else p for p in str(key).split(".")))


def _build_hand(spec: str, overrides: dict):
    """Parse the hand spec file (or the built-in one) with ``overrides`` applied."""
    from dexgrasp.hand.spec import DEFAULT_SPEC_PATH, _parse
    src = load_yaml(DEFAULT_SPEC_PATH if spec == "builtin" else spec)
    data = copy.deepcopy(src.data)
    errors = []
    for key, value in overrides.items():
        node, parts = data, str(key).split(".")
        for i, p in enumerate(parts):
            idx = int(p) if isinstance(node, list) and p.isdigit() else p
            if not ((isinstance(node, dict) and idx in node) or (
                    isinstance(node, list) and isinstance(idx, int) and idx < len(node))):
                errors.append((key, f"no field '{'.'.join(parts[:i + 1])}' in hand spec "
                                    f"{src.file}"))
                break
            if i == len(parts) - 1:
                node[idx] = value
            node = node[idx]
    if errors:
        raise _OverrideError(errors)
    try:
        return _parse(Located(data, src.file, src.lines))
    except SpecError as exc:
        hit = [k for k in overrides if exc.field and (exc.field == _key_path(k) or
               exc.field.startswith((f"{_key_path(k)}.", f"{_key_path(k)}[")))]
        if not hit:
            raise
        raise _OverrideError([(hit[0], f"hand spec rejects the value: {exc.message}")]) \
            from None


_HAND_CACHE: dict[str, Any] = {}


def load_hand_spec(config: dict):
    """The :class:`~dexgrasp.hand.spec.HandSpec` of ``config["hand"]`` with its overrides."""
    from dexgrasp.hand.spec import HandSpec
    hand = config["hand"]
    if hand["spec"] == "builtin" and not hand["overrides"]:
        return HandSpec.default()
    key = json.dumps([hand["spec"], hand["overrides"]], sort_keys=True)
    if key not in _HAND_CACHE:
        try:
            _HAND_CACHE[key] = _build_hand(hand["spec"], hand["overrides"])
        except _OverrideError as exc:
            raise SpecError(str(exc), field="hand.overrides") from None
    return _HAND_CACHE[key]


def experiment_json_schema() -> dict:
    """The experiment file format as JSON Schema (2020-12), ``params`` per registered kind."""
    schema = copy.deepcopy(TOP_SCHEMA)
    kinds = known_kinds()
    schema = {"$schema": "https://json-schema.org/draft/2020-12/schema",
              "$id": "https://dexgrasp.invalid/experiment.schema.json",
              "title": "dexgrasp experiment", **schema}
    schema["properties"]["experiment"]["enum"] = kinds
    schema["allOf"] = []
    for name in kinds:
        kind = get_kind(name)
        then: dict = {"properties": {"params": object_schema(kind.params_schema)}}
        if kind.world_schema is not None:
            then["properties"]["world"] = {"properties": {
                "overrides": object_schema(kind.world_schema)}}
        schema["allOf"].append({"if": {"properties": {"experiment": {"const": name}}},
                                "then": then})
    return json.loads(json.dumps(schema))


def write_json_schema(path: str | Path) -> Path:
    """Write :func:`experiment_json_schema` to ``path`` (for editors' YAML language servers)."""
    p = Path(path)
    p.parent.mkdir(parents=True, exist_ok=True)
    p.write_text(json.dumps(experiment_json_schema(), indent=2) + "\n", encoding="utf-8")
    return p
