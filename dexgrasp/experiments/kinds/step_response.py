"""Motor step response: a position step on each of the 16 actuators, the others held.

Each trial (one per actuator) holds the hand in the open pose, steps the actuator's target
from ``start_fraction`` to ``end_fraction`` of its range and records its angle for
``duration_s``. Metrics (actuator angle, degrees and seconds): rise time 10-90 % of the step,
overshoot [% of the step], settling time (last entry into the band ``settle_band`` x step,
at least ``settle_min_deg``), steady-state error (mean over the last ``steady_window_s``).
Free motion (no contact), 12 V unless ``hand.supply_voltage`` says otherwise.
"""

from __future__ import annotations

import numpy as np

from dexgrasp.experiments.kinds.common import (
    load_series,
    pyplot,
    rollout_from_config,
    save_figure,
    save_series,
)
from dexgrasp.experiments.registry import ExperimentKind, TrialSpec, register
from dexgrasp.hand.names import ACTUATOR_NAMES

PARAMS = {
    "actuators": (list, list(ACTUATOR_NAMES), "actuators to step (default: all 16)"),
    "start_fraction": (float, 0.2, "start of the step, as a fraction of the range", 0.0, 1.0),
    "end_fraction": (float, 0.7, "end of the step, as a fraction of the range", 0.0, 1.0),
    "pre_s": (float, 0.3, "[s] hold at the start before the step", 0.0, 10.0),
    "duration_s": (float, 2.0, "[s] recorded after the step", 0.1, 30.0),
    "settle_band": (float, 0.02, "settling band as a fraction of the step", 0.001, 0.5),
    "settle_min_deg": (float, 0.5, "[deg] smallest settling band", 0.0, 10.0),
    "steady_window_s": (float, 0.3, "[s] window for the steady-state error", 0.01, 10.0),
    "record_hz": (float, 1000.0, "[Hz] recording rate", 10.0, 1000.0),
}


def make_trials(config):
    return [TrialSpec(trial_id=a, params={"actuator": a}) for a in config["params"]["actuators"]]


def step_metrics(t, y, y0, y1, *, band_frac, band_min, steady_s) -> dict:
    """Rise/overshoot/settling/steady-state figures of a step from ``y0`` to ``y1`` [deg]."""
    step = y1 - y0
    s = np.sign(step) or 1.0
    frac = (y - y0) / step
    def first(cond):
        idx = np.nonzero(cond)[0]
        return float(t[idx[0]]) if len(idx) else None
    t10, t90 = first(frac >= 0.1), first(frac >= 0.9)
    band = max(abs(step) * band_frac, band_min)
    outside = np.nonzero(np.abs(y - y1) > band)[0]
    settling = float(t[outside[-1] + 1]) if len(outside) and outside[-1] + 1 < len(t) else (
        None if len(outside) else float(t[0]))
    steady = t >= t[-1] - steady_s
    return {
        "rise_time_s": (t90 - t10) if t10 is not None and t90 is not None else None,
        "overshoot_pct": float(max(0.0, s * (np.max(s * y) * s - y1) / abs(step) * 100.0)),
        "settling_time_s": settling,
        "steady_state_error_deg": float(np.mean(y[steady]) - y1),
        "step_deg": float(step),
    }


def run_trial(config, trial, seed, trial_dir):
    prm = config["params"]
    name = trial.params["actuator"]
    from dexgrasp.sim.rollout import Keyframe
    with rollout_from_config(config, record_hz=prm["record_hz"]) as r:
        kin = r.kin
        i = kin.actuator_index(name)
        lo, hi = kin.actuator_limits.lo[i], kin.actuator_limits.hi[i]
        a0 = np.zeros(16)
        a0[i] = lo + prm["start_fraction"] * (hi - lo)
        a1 = a0.copy()
        a1[i] = lo + prm["end_fraction"] * (hi - lo)
        r.set_pose(a0)
        tr = r.run([Keyframe(a0, prm["pre_s"]), Keyframe(a1, prm["duration_s"])])
    t = tr["t"] - prm["pre_s"]
    after = t >= 0
    y = np.degrees(tr["a"][after, i])
    m = step_metrics(t[after], y, np.degrees(a0[i]), np.degrees(a1[i]),
                     band_frac=prm["settle_band"], band_min=prm["settle_min_deg"],
                     steady_s=prm["steady_window_s"])
    m["type"] = kin.spec.actuator(name).type
    series = save_series(trial_dir, "series", tr)
    settled = m["settling_time_s"] is not None
    return {"passed": bool(tr.status == "ok" and settled),
            "reason": tr.reason if tr.status != "ok" else (None if settled else "not settled"),
            "metrics": m, "artifacts": [series]}


def summarize(config, records):
    ok = [r for r in records if r.get("status") == "ok"]
    return {"by_actuator": {r["trial_id"]: {k: r["metrics"].get(k) for k in (
        "rise_time_s", "overshoot_pct", "settling_time_s", "steady_state_error_deg")}
        for r in ok},
        "max_abs_steady_state_error_deg": max((abs(r["metrics"]["steady_state_error_deg"])
                                               for r in ok), default=None),
        "settled": sum(r["metrics"]["settling_time_s"] is not None for r in ok)}


def plots(config, records, run_dir):
    plt = pyplot()
    ok = [r for r in records if r.get("status") == "ok"]
    if not ok:
        return []
    n = len(ok)
    cols = 4
    rows = int(np.ceil(n / cols))
    fig, axes = plt.subplots(rows, cols, figsize=(12, 2.3 * rows), squeeze=False)
    for ax, rec in zip(axes.flat, ok, strict=False):
        d = load_series(run_dir, rec)
        i = ACTUATOR_NAMES.index(rec["trial_id"])
        t = d["t"] - config["params"]["pre_s"]
        ax.plot(t, np.degrees(d["a_target"][:, i]), "k--", lw=0.8)
        ax.plot(t, np.degrees(d["a"][:, i]), lw=1.2)
        ax.set_title(rec["trial_id"], fontsize=9)
        ax.tick_params(labelsize=7)
    for ax in list(axes.flat)[n:]:
        ax.axis("off")
    fig.supxlabel("time after the step [s]")
    fig.supylabel("actuator angle [deg]")
    path = run_dir / "step_response.png"
    save_figure(fig, path, dpi=100)
    return [("Step responses (dashed: target)", path)]


KIND = register(ExperimentKind(
    name="motor_step_response", params_schema=PARAMS, make_trials=make_trials,
    run_trial=run_trial, summarize=summarize, plots=plots,
    description="Position step on each actuator through the firmware PID / servo loop."),
    replace=True)
