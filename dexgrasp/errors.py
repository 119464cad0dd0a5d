"""One exception hierarchy for dexgrasp.

Every error a user can cause (bad input file, out-of-range value, unknown name) derives from
:class:`InputError`; the CLI maps it to a one-line message and exit code 2. Anything else that
escapes is a bug.
"""

from __future__ import annotations

__all__ = [
    "DexgraspError",
    "InputError",
    "SpecError",
    "OutOfRangeError",
    "UnreachableError",
    "UnknownNameError",
]


class DexgraspError(Exception):
    """Base of every dexgrasp exception."""


class InputError(DexgraspError):
    """The user's input is wrong; the CLI exits with code 2."""

    exit_code = 2


class SpecError(InputError):
    """A specification file is invalid. ``str(err)`` reads ``file:line: field: message``."""

    def __init__(self, message: str, *, file: str | None = None, line: int | None = None,
                 field: str | None = None):
        self.file, self.line, self.field, self.message = file, line, field, message
        where = ""
        if file:
            where = f"{file}:{line}: " if line else f"{file}: "
        super().__init__(f"{where}{field + ': ' if field else ''}{message}")


class OutOfRangeError(InputError, ValueError):
    """A value lies outside the valid range of a named actuator or joint."""

    def __init__(self, name: str, value_deg: float, lo_deg: float, hi_deg: float,
                 kind: str = "actuator"):
        self.name, self.value_deg, self.lo_deg, self.hi_deg = name, value_deg, lo_deg, hi_deg
        super().__init__(
            f"{kind} '{name}': {value_deg:.3f} deg is outside the valid range "
            f"[{lo_deg:.3f}, {hi_deg:.3f}] deg"
        )


class UnreachableError(InputError, ValueError):
    """A mechanism cannot assemble for the requested input (loop closure has no solution)."""


class UnknownNameError(InputError, KeyError):
    """An actuator, joint, link or finger name that the hand does not have."""

    def __init__(self, kind: str, name: str, valid: list[str] | tuple[str, ...]):
        self.kind, self.name = kind, name
        super().__init__(f"unknown {kind} '{name}'; valid: {', '.join(valid)}")

    def __str__(self) -> str:  # KeyError would quote the message
        return self.args[0]
