"""Small helpers shared by the mechanism modules."""

from __future__ import annotations

import numpy as np

__all__ = ["wrap", "pick_branch", "uniform_branch", "BRANCH_TOL"]

#: two candidate inputs reproduce the requested output when their forward error is below this [rad]
BRANCH_TOL = 1e-7


_TWO_PI = 2.0 * np.pi


def wrap(x):
    """Wrap angles [rad] to [-pi, pi).

    Computed as ``(x + pi) % 2pi - pi``; an array already inside the range (the linkages'
    outputs over their strokes, the whole-hand hot path) skips the remainder, which is the
    identity there, bit for bit (``fmod(y, 2pi) == y`` for ``0 <= y < 2pi``), at a sixth of
    its cost; NaN fails the range test and takes the remainder as before."""
    y = x + np.pi
    if np.ndim(y) and y.size and y.min() >= 0.0 and y.max() < _TWO_PI:
        return y - np.pi
    return y % _TWO_PI - np.pi


def pick_branch(candidates, forward_error, offset):
    """Choose, elementwise, the candidate input angle that solves the inverse problem.

    A loop-closure inverse ``atan2 +- arccos`` has two candidates; for a crank that can turn
    further than its working stroke both may even map to the requested output. We keep the
    candidates whose forward solution reproduces the output (error below :data:`BRANCH_TOL`) and,
    among those, the one nearest the actuator's zero (the working stroke). Returns the actuator
    angle ``wrap(candidate - offset)``.
    """
    best_a, best_key = None, None
    for th in candidates:
        a = wrap(th - offset)
        err = forward_error(th)
        key = np.where(err < BRANCH_TOL, np.abs(a), 1e3 + err)
        key = np.where(np.isnan(key), np.inf, key)
        if best_a is None:
            best_a, best_key = a, key
        else:
            take = key < best_key
            best_a = np.where(take, a, best_a)
            best_key = np.where(take, key, best_key)
    return best_a


def uniform_branch(inverse_candidates, forward, a_grid):
    """The candidate index (0 or 1) that inverts ``forward`` everywhere on ``a_grid``, or None.

    ``inverse_candidates(out) -> (cand0, cand1)`` in actuator coordinates; ``forward(a)`` the
    forward map. When one branch is right over the whole working stroke (no singularity in
    it) the inverse can skip :func:`pick_branch` (the whole-hand hot path).
    """
    a_grid = np.asarray(a_grid, dtype=float)
    out = forward(a_grid)
    ok = np.isfinite(out)
    a_grid, out = a_grid[ok], out[ok]
    for k, cand in enumerate(inverse_candidates(out)):
        if np.all(np.abs(wrap(cand - a_grid)) < 1e-9):
            return k
    return None
