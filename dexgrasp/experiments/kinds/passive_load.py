"""Finger passive load (paper Fig. 6c): motors unpowered, a rising pull on the middle phalanx.

The hand is held fixed; the finger is posed (``mcp_deg``, ``pip_deg`` actuator angles), its
motors are switched off (the other fingers keep holding their pose), and a force
perpendicular to the middle phalanx (``direction``: ``extension`` pulls it dorsally, away from
the palm; ``flexion`` palmar) rises at ``rate_n_s`` at ``attach_fraction`` of the phalanx
length. The finger "gives way" when any of its joints
has moved ``give_way_deg`` from where it started; ``max_held_force_n`` is the pull at that
moment (or the largest pull applied if it never gives way). What holds is the model: a
self-locking worm up to its tooth strength, a spur gearbox up to its friction, a joint at its
mechanical end stop structurally.
"""

from __future__ import annotations

import numpy as np
import pybullet as p

from dexgrasp.experiments.kinds.common import (
    load_series,
    pyplot,
    rollout_from_config,
    save_figure,
    save_series,
)
from dexgrasp.experiments.registry import ExperimentKind, TrialSpec, register

PARAMS = {
    "finger": (str, "index", "finger under test"),
    "scenarios": (list, [
        {"name": "mcp_straight_pip45_extension", "mcp_deg": 0.0, "pip_deg": 45.0,
         "direction": "extension"},
        {"name": "mcp60_pip45_extension", "mcp_deg": 60.0, "pip_deg": 45.0,
         "direction": "extension"},
        {"name": "mcp60_pip45_flexion", "mcp_deg": 60.0, "pip_deg": 45.0,
         "direction": "flexion"},
    ], "poses and pull directions; each is a trial (name, mcp_deg, pip_deg, direction)"),
    "attach_fraction": (float, 0.5, "where on the middle phalanx the pull acts (0 = PIP)",
                        0.0, 1.0),
    "rate_n_s": (float, 25.0, "[N/s] rate the pull rises", 0.1, 1000.0),
    "max_force_n": (float, 200.0, "[N] the pull stops rising here", 1.0, 2000.0),
    "give_way_deg": (float, 3.0, "[deg] joint motion that counts as giving way", 0.1, 45.0),
    "settle_s": (float, 0.3, "[s] settle after posing, before the pull", 0.0, 5.0),
    "paper_n": (float, 65.0, "[N] the paper's figure (about 65 N)"),
    "thumb_out": (dict, {"thumb_abd": 60.0, "thumb_cmc": 95.0},
                  "[deg] thumb actuators that park the thumb out of the finger's way"),
}


def make_trials(config):
    return [TrialSpec(trial_id=s["name"], params=dict(s)) for s in config["params"]["scenarios"]]


def run_trial(config, trial, seed, trial_dir):
    prm, sc = config["params"], trial.params
    f = prm["finger"]
    from dexgrasp.sim.rollout import Keyframe
    with rollout_from_config(config, record_hz=200.0) as r:
        kin = r.kin
        a0 = kin.actuator_vector({f"{f}_mcp": sc["mcp_deg"], f"{f}_pip": sc["pip_deg"],
                                  **prm["thumb_out"]})
        r.set_pose(a0)
        link = r.hand.link_index[f"{f}_middle"]
        L2 = kin.spec.finger.lengths[1]
        sign = -1.0 if sc["direction"] == "extension" else 1.0
        joints = [kin.joint_index(f"{f}_{j}") for j in ("mcp_flex", "pip", "dip")]
        state = {"F": 0.0, "t0": None}

        def pull(rr, t):
            if t < prm["settle_s"]:
                return
            state["F"] = min(prm["rate_n_s"] * (t - prm["settle_s"]), prm["max_force_n"])
            T = rr.link_poses()[f"{f}_middle"]
            point = T[:3, :3] @ np.array([0.0, 0.0, prm["attach_fraction"] * L2]) + T[:3, 3]
            force = sign * state["F"] * T[:3, 0]  # link +x is the palmar (flexion) side
            p.applyExternalForce(rr.hand.body_id, link, force.tolist(), point.tolist(),
                                 p.WORLD_FRAME, physicsClientId=rr.cid)
        r.step_hooks.append(pull)
        r.channel_hooks["pull_n"] = lambda rr: state["F"]
        duration = prm["settle_s"] + prm["max_force_n"] / prm["rate_n_s"] + 0.5
        # the finger under test is unpowered; the rest of the hand holds its pose
        powered = np.array([not n.startswith(f + "_") for n in kin.ACTUATOR_NAMES])
        tr = r.run([Keyframe(a0, duration, powered=powered)])
    q = tr["q"][:, joints]
    t = tr["t"]
    before = t <= prm["settle_s"]
    q_ref = q[before][-1] if np.any(before) else q[0]
    moved = np.degrees(np.abs(q - q_ref)).max(axis=1)
    gave = np.nonzero((moved > prm["give_way_deg"]) & ~before)[0]
    pull_n = tr["pull_n"]
    if len(gave):
        k = gave[0]
        held = float(pull_n[max(k - 1, 0)])
        which = ("mcp_flex", "pip", "dip")[int(np.argmax(np.abs(q[k] - q_ref)))]
        gave_way = True
    else:
        held, which, gave_way = float(pull_n.max(initial=0.0)), None, False
    series = save_series(trial_dir, "series", tr)
    return {
        "passed": tr.status == "ok",
        "reason": tr.reason,
        "metrics": {"max_held_force_n": held, "gave_way": gave_way, "gave_way_joint":
                    f"{f}_{which}" if which else None, "direction": sc["direction"],
                    "mcp_deg": sc["mcp_deg"], "pip_deg": sc["pip_deg"]},
        "artifacts": [series],
    }


def summarize(config, records):
    ok = [r for r in records if r.get("status") == "ok"]
    if not ok:
        return {}
    first = next((r for r in ok if r["trial_id"] == config["params"]["scenarios"][0]["name"]),
                 ok[0])
    return {"max_held_force_n": first["metrics"]["max_held_force_n"],
            "primary_scenario": first["trial_id"],
            "by_scenario": {r["trial_id"]: {"max_held_force_n": r["metrics"]["max_held_force_n"],
                                            "gave_way_joint": r["metrics"]["gave_way_joint"]}
                            for r in ok},
            "paper_n": config["params"]["paper_n"]}


def plots(config, records, run_dir):
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(7, 3.2))
    for rec in records:
        if rec.get("status") != "ok":
            continue
        d = load_series(run_dir, rec)
        f = config["params"]["finger"]
        from dexgrasp.hand.names import JOINT_NAMES
        j = [JOINT_NAMES.index(f"{f}_{n}") for n in ("mcp_flex", "pip", "dip")]
        moved = np.degrees(np.abs(d["q"][:, j] - d["q"][0, j])).max(axis=1)
        ax.plot(d["pull_n"], moved, label=rec["trial_id"])
    ax.axhline(config["params"]["give_way_deg"], color="k", ls=":", lw=0.8)
    ax.axvline(config["params"]["paper_n"], color="r", ls="--", lw=0.8, label="paper ~65 N")
    ax.set(xlabel="pull on the middle phalanx [N]", ylabel="largest joint motion [deg]",
           title="Finger passive load (cf. paper Fig. 6c)", ylim=(0, 20))
    ax.legend(fontsize=7)
    path = run_dir / "passive_load.png"
    save_figure(fig, path)
    return [("Joint motion against pull", path)]


KIND = register(ExperimentKind(
    name="finger_passive_load", params_schema=PARAMS, make_trials=make_trials,
    run_trial=run_trial, summarize=summarize, plots=plots,
    description="Unpowered finger under a rising pull on the middle phalanx (paper Fig. 6c)."),
    replace=True)
