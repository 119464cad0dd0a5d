"""YAML loading that remembers where every value came from (file and line).

``load_yaml(path)`` returns a :class:`Located` document: plain Python data plus a map from each
key path (a tuple of keys and list indices) to its 1-based line, so that validators can report
``file:line: field: message`` for any field.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml

from dexgrasp.errors import SpecError

__all__ = ["Located", "Loader", "load_yaml", "loads_yaml", "path_str", "safe_load"]


class Loader(yaml.SafeLoader):
    """PyYAML's safe loader, with YAML 1.2's floats: ``1e-12`` and ``5E3`` are numbers (YAML
    1.1, which PyYAML follows, reads an exponent without a dot as a string)."""


Loader.add_implicit_resolver(
    "tag:yaml.org,2002:float",
    re.compile(r"""^(?:[-+]?(?:[0-9][0-9_]*)\.[0-9_]*(?:[eE][-+]?[0-9]+)?
                  |[-+]?(?:[0-9][0-9_]*)(?:[eE][-+]?[0-9]+)
                  |\.[0-9_]+(?:[eE][-+]?[0-9]+)?
                  |[-+]?\.(?:inf|Inf|INF)
                  |\.(?:nan|NaN|NAN))$""", re.X),
    list("-+0123456789."))


def safe_load(text):
    """``yaml.safe_load`` with :class:`Loader` (YAML 1.2 floats)."""
    return yaml.load(text, Loader=Loader)


@dataclass
class Located:
    """Parsed YAML ``data`` with ``lines[path] -> line`` and the ``file`` it came from."""

    data: Any
    file: str
    lines: dict[tuple, int] = field(default_factory=dict)

    def line(self, path: tuple) -> int | None:
        """Line of ``path``, or of its nearest ancestor that has one."""
        path = tuple(path)
        while path:
            if path in self.lines:
                return self.lines[path]
            path = path[:-1]
        return self.lines.get((), None)

    def error(self, path: tuple, message: str) -> SpecError:
        return SpecError(message, file=self.file, line=self.line(path), field=path_str(path))


def path_str(path: tuple) -> str:
    """``('a', 0, 'b')`` -> ``'a[0].b'``."""
    out = ""
    for p in path:
        out += f"[{p}]" if isinstance(p, int) else (f".{p}" if out else str(p))
    return out


def _walk(node, path, lines):
    lines[path] = node.start_mark.line + 1
    if isinstance(node, yaml.MappingNode):
        out = {}
        for k, v in node.value:
            key = safe_load(yaml.serialize(k)) if not isinstance(k, yaml.ScalarNode) else \
                _scalar(k)
            if key in out:
                raise SpecError(f"duplicate key '{key}'", line=k.start_mark.line + 1,
                                field=path_str(path + (key,)))
            lines[path + (key,)] = k.start_mark.line + 1
            out[key] = _walk(v, path + (key,), lines)
        return out
    if isinstance(node, yaml.SequenceNode):
        return [_walk(v, path + (i,), lines) for i, v in enumerate(node.value)]
    return _scalar(node)


def _scalar(node):
    return Loader(yaml.serialize(node)).get_single_data() if node.tag != \
        "tag:yaml.org,2002:str" else node.value


def loads_yaml(text: str, file: str = "<string>") -> Located:
    """Parse YAML text; a syntax error becomes a :class:`SpecError` with its line."""
    try:
        node = yaml.compose(text, Loader=Loader)
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        line = mark.line + 1 if mark else None
        msg = getattr(exc, "problem", None) or str(exc)
        raise SpecError(f"YAML syntax error: {msg}", file=file, line=line) from None
    lines: dict[tuple, int] = {}
    try:
        data = _walk(node, (), lines) if node is not None else None
    except SpecError as err:
        raise SpecError(err.message, file=file, line=err.line, field=err.field) from None
    return Located(data, file, lines)


def load_yaml(path: str | Path) -> Located:
    """Read and parse a YAML file (see :func:`loads_yaml`)."""
    p = Path(path)
    try:
        text = p.read_text(encoding="utf-8")
    except OSError as exc:
        raise SpecError(f"cannot read file: {exc.strerror}", file=str(p)) from None
    return loads_yaml(text, str(p))
