"""Fingertip force (paper Fig. 6a-b): the index finger presses a rigid plate on a force sensor.

Set-up: the hand is held fixed (as on the paper's UR5e), fingers up, palm facing +x. A rigid
plate stands in front of the index fingertip with its face where the pad is at the contact
pose (``contact_mcp_deg``, ``contact_pip_deg``). Each cycle commands the MCP and PIP motors to
full flexion (the firmware PID saturates at full duty of ``hand.supply_voltage``): the finger
stalls on the plate, holds, and returns. The simulated sensor reads the normal force between
plate and hand, smoothed over ``sensor_window_s`` (a load cell's bandwidth); the metric is the
peak per cycle. Nothing here sets a force: it follows from the motor, driver, worm and linkage
models through the contact.
"""

from __future__ import annotations

import numpy as np
import pybullet as p

from dexgrasp.experiments.kinds.common import (
    load_series,
    moving_average,
    pyplot,
    rollout_from_config,
    save_figure,
    save_series,
)
from dexgrasp.experiments.registry import ExperimentKind, TrialSpec, register

PARAMS = {
    "finger": (str, "index", "finger that presses (index, middle, ring, little)"),
    "cycles": (int, 8, "press-hold-return cycles", 1, 100),
    "press_s": (float, 1.6, "[s] flex command and hold (paper: hold about 1 s)", 0.1, 30.0),
    "return_s": (float, 1.2, "[s] return to the open pose", 0.1, 30.0),
    "contact_mcp_deg": (float, 60.0, "[deg] MCP actuator angle at which the pad meets the plate",
                        0.0, 120.0),
    "contact_pip_deg": (float, 40.0, "[deg] PIP actuator angle at which the pad meets the plate",
                        0.0, 89.0),
    "command_mcp_deg": (float, 120.0, "[deg] commanded MCP actuator angle (beyond contact)",
                        0.0, 120.0),
    "command_pip_deg": (float, 89.0, "[deg] commanded PIP actuator angle (beyond contact)",
                        0.0, 89.02),
    "sensor_window_s": (float, 0.01, "[s] moving-average window of the force sensor", 0.0, 1.0),
    "record_hz": (float, 500.0, "[Hz] recording rate", 10.0, 1000.0),
    "target_n": (float, 6.0, "[N] paper figure: peak force above this in every cycle"),
    "thumb_out": (dict, {"thumb_abd": 60.0, "thumb_cmc": 95.0},
                  "[deg] thumb actuators that park the thumb out of the finger's way (it lies "
                  "in front of the index in the open pose)"),
}


def make_trials(config):
    return [TrialSpec(trial_id=f"{config['params']['finger']}_press")]


def run_trial(config, trial, seed, trial_dir):
    prm = config["params"]
    f = prm["finger"]
    with rollout_from_config(config, record_hz=prm["record_hz"]) as r:
        kin = r.kin
        contact = kin.actuator_vector({f"{f}_mcp": prm["contact_mcp_deg"],
                                       f"{f}_pip": prm["contact_pip_deg"], **prm["thumb_out"]})
        tip = kin.forward_actuators(contact)[f"{f}_tip"][:3, 3]
        # the pad's normal at the contact pose points along the tip frame's +x
        n = kin.forward_actuators(contact)[f"{f}_tip"][:3, 0]
        half = 0.004
        centre = tip + n * half
        plate = r.world.add_box([half, 0.03, 0.03], centre.tolist(),
                                quat=_quat_from_x(n), rgba=(0.3, 0.5, 0.8, 1))
        r.add_object("plate", plate)
        hand_id = r.hand.body_id

        def sensor(rr):
            return sum(c[9] for c in p.getContactPoints(bodyA=plate, bodyB=hand_id,
                                                        physicsClientId=rr.cid))
        r.channel_hooks["plate_force_n"] = sensor
        from dexgrasp.sim.rollout import Keyframe
        park = kin.actuator_vector(prm["thumb_out"])
        r.set_pose(park)
        press = park + kin.actuator_vector({f"{f}_mcp": prm["command_mcp_deg"],
                                            f"{f}_pip": prm["command_pip_deg"]})
        kfs = []
        for c in range(prm["cycles"]):
            kfs += [Keyframe(press, prm["press_s"], label=f"press{c}"),
                    Keyframe(park, prm["return_s"], label=f"return{c}")]
        tr = r.run(kfs)
    t = tr["t"]
    dt = float(np.median(np.diff(t))) if len(t) > 1 else 1.0
    force = moving_average(tr["plate_force_n"], int(round(prm["sensor_window_s"] / dt)))
    period = prm["press_s"] + prm["return_s"]
    peaks = [float(force[(t >= c * period) & (t < (c + 1) * period)].max(initial=0.0))
             for c in range(prm["cycles"])]
    ia, ip = kin.actuator_index(f"{f}_mcp"), kin.actuator_index(f"{f}_pip")
    stall_i = tr["current_a"][:, [ia, ip]].max(axis=0) if len(t) else np.zeros(2)
    series = save_series(trial_dir, "series", tr)
    ok = tr.status == "ok"
    return {
        "passed": bool(ok and min(peaks) > prm["target_n"]),
        "reason": tr.reason if not ok else (None if min(peaks) > prm["target_n"] else
                                            f"min peak {min(peaks):.2f} N <= {prm['target_n']} N"),
        "metrics": {"peak_force_n": peaks, "min_peak_force_n": min(peaks),
                    "mean_peak_force_n": float(np.mean(peaks)),
                    "max_motor_current_a": {f"{f}_mcp": float(stall_i[0]),
                                            f"{f}_pip": float(stall_i[1])}},
        "artifacts": [series],
    }


def summarize(config, records):
    ok = [r for r in records if r.get("status") == "ok" and "peak_force_n" in r["metrics"]]
    if not ok:
        return {}
    m = ok[0]["metrics"]
    return {"peak_force_n": m["peak_force_n"], "min_peak_force_n": m["min_peak_force_n"],
            "mean_peak_force_n": m["mean_peak_force_n"],
            "paper_n": f"> {config['params']['target_n']:g} in every cycle",
            "supply_voltage_v": float(config["hand"].get("supply_voltage", 12.0))}


def plots(config, records, run_dir):
    plt = pyplot()
    out = []
    for rec in records:
        if rec.get("status") != "ok" or not rec.get("artifacts"):
            continue
        d = load_series(run_dir, rec)
        t = d["t"]
        dt = float(np.median(np.diff(t)))
        f = moving_average(d["plate_force_n"], int(round(config["params"]["sensor_window_s"] / dt)))
        fig, ax = plt.subplots(figsize=(8, 3))
        ax.plot(t, f, lw=1)
        ax.axhline(config["params"]["target_n"], color="r", ls="--", lw=0.8, label="paper: 6 N")
        ax.set(xlabel="time [s]", ylabel="fingertip force [N]",
               title=f"Fingertip force, {rec['trial_id']} (cf. paper Fig. 6b)")
        ax.legend(loc="upper right")
        path = run_dir / f"force_{rec['trial_id']}.png"
        save_figure(fig, path)
        out.append(("Fingertip force against time", path))
    return out


def _quat_from_x(n):
    """Quaternion (x, y, z, w) rotating +x onto unit vector ``n``."""
    from scipy.spatial.transform import Rotation
    n = np.asarray(n, float) / np.linalg.norm(n)
    x = np.array([1.0, 0.0, 0.0])
    axis = np.cross(x, n)
    s = np.linalg.norm(axis)
    if s < 1e-12:
        return (0.0, 0.0, 0.0, 1.0) if n[0] > 0 else (0.0, 0.0, 1.0, 0.0)
    ang = np.arctan2(s, x @ n)
    return tuple(Rotation.from_rotvec(axis / s * ang).as_quat().tolist())


KIND = register(ExperimentKind(
    name="fingertip_force", params_schema=PARAMS, make_trials=make_trials, run_trial=run_trial,
    summarize=summarize, plots=plots,
    description="Index fingertip pressing a rigid plate on a simulated force sensor "
                "(paper Fig. 6b)."), replace=True)
