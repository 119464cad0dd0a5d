"""Shared pieces of the physics experiment kinds: hand, world and rollout from a config."""

from __future__ import annotations

from functools import lru_cache
from pathlib import Path

import numpy as np

__all__ = ["kinematics_from_config", "world_from_config", "rollout_from_config",
           "moving_average", "save_series", "load_series", "palm_down_pose", "pyplot",
           "save_figure"]


@lru_cache(maxsize=8)
def _kin(spec_path: str, overrides_key: tuple):
    from dexgrasp.hand.spec import HandSpec
    from dexgrasp.kinematics import HandKinematics
    spec = HandSpec.default() if spec_path in ("", "builtin", None) else HandSpec.load(spec_path)
    return HandKinematics(spec.with_overrides(dict(overrides_key)))


def kinematics_from_config(config: dict):
    """The hand of an experiment config: ``hand.spec`` plus ``hand.overrides``."""
    hand = config.get("hand", {}) or {}
    overrides = tuple(sorted((str(k), v if not isinstance(v, list) else tuple(v))
                             for k, v in (hand.get("overrides") or {}).items()))
    return _kin(str(hand.get("spec") or "builtin"), overrides)


def world_from_config(config: dict):
    from dexgrasp.sim.world import WorldConfig
    return WorldConfig().with_overrides((config.get("world") or {}).get("overrides"))


def rollout_from_config(config: dict, **kw):
    """A :class:`~dexgrasp.sim.rollout.Rollout` with the config's hand, world and supply."""
    from dexgrasp.sim.rollout import Rollout
    hand = config.get("hand", {}) or {}
    return Rollout(kinematics_from_config(config), world_config=world_from_config(config),
                   supply_voltage=float(hand.get("supply_voltage", 12.0)), **kw)


def moving_average(x, n: int):
    """Centred moving average over ``n`` samples (``n <= 1``: unchanged)."""
    x = np.asarray(x, dtype=float)
    if n <= 1 or len(x) < n:
        return x
    return np.convolve(x, np.ones(n) / n, mode="same")


def save_series(trial_dir: Path, name: str, trace) -> str:
    """Save a trace's channels as ``<trial_dir>/<name>.npz``; returns its path (the runner
    stores artifacts relative to the run directory)."""
    trial_dir = Path(trial_dir)
    trial_dir.mkdir(parents=True, exist_ok=True)
    path = trial_dir / f"{name}.npz"
    trace.save(path)
    return str(path)


def palm_down_pose(height_m: float) -> np.ndarray:
    """Palm frame in the world: palm facing down (palm +x = world -z), fingers along world +x,
    palm at ``height_m`` [m]."""
    T = np.eye(4)
    T[:3, :3] = np.array([[0.0, 0.0, 1.0], [0.0, 1.0, 0.0], [-1.0, 0.0, 0.0]])
    T[2, 3] = height_m
    return T


def load_series(run_dir: Path, record: dict, index: int = 0):
    """The ``index``-th stored artifact of a trial record, loaded (npz)."""
    return np.load(Path(run_dir) / record["artifacts"][index])


def pyplot():
    """``matplotlib.pyplot`` on the Agg backend (plots need no display)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    return plt


def save_figure(fig, path, dpi: int = 110) -> Path:
    """Lay out, save (PNG) and close ``fig``; returns ``path``."""
    import matplotlib.pyplot as plt
    fig.tight_layout()
    fig.savefig(path, dpi=dpi)
    plt.close(fig)
    return Path(path)
