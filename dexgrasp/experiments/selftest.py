"""``selftest``: a tiny fake experiment kind that exercises the runner without any physics.

Trial ``t<i>`` draws ``value`` = one uniform random number from its seed; trials listed in
``fail_ids`` return ``passed: False``, those in ``raise_ids`` raise, every trial first sleeps
``sleep_s`` seconds. The summary is the mean value; the plot a bar chart of the values.
"""

from __future__ import annotations

import time
from pathlib import Path

import numpy as np

from dexgrasp.experiments.registry import ExperimentKind, TrialSpec, register

__all__ = ["SELFTEST", "make_trials", "run_trial", "summarize", "plots"]

PARAMS = {
    "n": (int, 4, "number of trials", 0, 10000),
    "fail_ids": (list[int], [], "indices of trials that return passed=False", 0),
    "raise_ids": (list[int], [], "indices of trials that raise RuntimeError", 0),
    "sleep_s": (float, 0.0, "sleep per trial [s]", 0.0, 60.0),
}


def make_trials(config: dict) -> list[TrialSpec]:
    """Trials ``t000`` ... one per index below ``params.n``."""
    return [TrialSpec(f"t{i:03d}", {"index": i}) for i in range(config["params"]["n"])]


def run_trial(config: dict, trial: TrialSpec, seed: int, trial_dir: Path) -> dict:
    """Sleep, maybe raise, draw ``value`` in [0, 1) from ``seed``."""
    p, i = config["params"], trial.params["index"]
    if p["sleep_s"] > 0:
        time.sleep(p["sleep_s"])
    if i in p["raise_ids"]:
        raise RuntimeError(f"selftest trial {i} raised on purpose")
    value = float(np.random.default_rng(seed).random())
    rec = {"passed": i not in p["fail_ids"], "metrics": {"value": value}}
    if not rec["passed"]:
        rec["reason"] = f"index {i} is in fail_ids"
    return rec


def summarize(config: dict, records: list[dict]) -> dict:
    """Mean, min and max of ``value`` over the trials that ran without error."""
    values = [r["metrics"]["value"] for r in records if r["status"] == "ok"]
    if not values:
        return {"value_mean": None, "value_min": None, "value_max": None, "n_ok": 0}
    return {"value_mean": float(np.mean(values)), "value_min": float(min(values)),
            "value_max": float(max(values)), "n_ok": len(values)}


def plots(config: dict, records: list[dict], run_dir: Path) -> list[tuple[str, Path]]:
    """One bar chart ``plots/values.png`` (green passed, red failed, grey error)."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    fig = Figure(figsize=(6, 3), dpi=80)
    FigureCanvasAgg(fig)
    ax = fig.add_subplot()
    ids = [r["trial_id"] for r in records]
    vals = [r["metrics"].get("value", 0.0) for r in records]
    colors = ["grey" if r["status"] != "ok" else ("tab:green" if r["passed"] else "tab:red")
              for r in records]
    ax.bar(range(len(ids)), vals, color=colors)
    ax.set_xticks(range(len(ids)), ids, rotation=90, fontsize=7)
    ax.set_ylabel("value [-]")
    ax.set_ylim(0, 1)
    fig.tight_layout()
    out = Path(run_dir) / "plots" / "values.png"
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out)
    return [("Trial values", out)]


SELFTEST = register(ExperimentKind(
    name="selftest", params_schema=PARAMS, make_trials=make_trials, run_trial=run_trial,
    summarize=summarize, plots=plots,
    description="fake kind for testing the runner: seeded random values, no physics"))
