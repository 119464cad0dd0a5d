"""Hand payload (paper Fig. 6d): the hand hooks a dumbbell handle, motors off, mass in steps.

Set-up: the hand hangs from the virtual arm fingers-down, palm facing sideways, as one carries
a dumbbell at one's side; the wrist is rolled so the line of the PIP joints (the fingers sit
at different heights) is horizontal. The thumb is pre-shaped out of the way (palmar, near the
wrist). A handle (``handle_diameter_mm``) is placed in the hook the four fingers make when the
PIP motors flex: straight MCPs rest on their extension stops, the crossed four-bars curl the
middle and distal phalanges under the handle. Each trial (one per mass) closes the PIPs at the
supply voltage while the handle is held, releases it, switches every motor off, sets the
handle's mass (ramped over ``ramp_s``, as weights are hung on, not dropped) and holds for
``hold_s``.

Metrics per mass: ``opening_deg`` (largest change of a finger flexion joint during the hold),
``slip_mm`` (handle displacement in the palm frame during the hold, across the handle: slipping
out of the hook), ``axial_slide_mm`` (along the handle, reported, not a failure: a dumbbell
sliding sideways in the hand stays held), ``held`` (opening below
``max_opening_deg``, slip below ``max_slip_mm``, not dropped). ``max_held_mass_kg``: the
largest mass such that it and every lighter one were held. What holds: the self-locking worm
of each PIP up to its tooth strength, the MCP extension end stops, contact friction.
"""

from __future__ import annotations

import numpy as np
import pybullet as p

from dexgrasp.experiments.kinds.common import pyplot, rollout_from_config, save_figure
from dexgrasp.experiments.registry import ExperimentKind, TrialSpec, register
from dexgrasp.hand.names import LONG_FINGERS

PARAMS = {
    "masses_kg": (list, [0.5, 1.0, 2.0, 4.0, 6.0, 8.0, 10.0, 12.0, 15.0, 20.0],
                  "[kg] handle masses, one trial each"),
    "handle_diameter_mm": (float, 28.0, "[mm] dumbbell handle diameter", 10.0, 60.0),
    "handle_length_mm": (float, 130.0, "[mm] handle length", 60.0, 300.0),
    "clearance_mm": (float, 1.0, "[mm] gap between handle and finger at the start", 0.0, 10.0),
    "close_s": (float, 1.5, "[s] PIP motors powered, handle held", 0.1, 10.0),
    "settle_s": (float, 0.5, "[s] motors off, handle released, light", 0.0, 10.0),
    "ramp_s": (float, 0.5, "[s] the mass rises linearly to the trial's mass", 0.0, 10.0),
    "hold_s": (float, 2.0, "[s] hold at the trial's mass", 0.1, 30.0),
    "max_opening_deg": (float, 5.0, "[deg] 'no noticeable opening' threshold", 0.1, 45.0),
    "max_slip_mm": (float, 5.0, "[mm] 'no noticeable slip' threshold", 0.1, 100.0),
    "paper_kg": (float, 10.0, "[kg] the paper's figure"),
}
_FLEX = [f"{f}_{j}" for f in LONG_FINGERS for j in ("mcp_flex", "pip", "dip")]


def make_trials(config):
    return [TrialSpec(trial_id=f"m{m:06.2f}kg", params={"mass_kg": float(m)})
            for m in config["params"]["masses_kg"]]


def _pip_line(kin):
    """Least-squares line ``z = slope * y + icpt`` through the four PIP axes (palm frame)."""
    P = kin.forward(np.zeros(20))
    pips = np.array([P[f"{f}_middle"][:3, 3] for f in LONG_FINGERS])
    return np.polyfit(pips[:, 1], pips[:, 2], 1)


def _setup(r, prm):
    """Place hand and handle; returns (handle id, handle centre in the palm frame, palm pose)."""
    from scipy.spatial.transform import Rotation
    kin = r.kin
    slope, icpt = _pip_line(kin)
    tilt = np.arctan(slope)
    R0 = np.diag([1.0, -1.0, -1.0])  # fingers down, palm facing world +x
    T = np.eye(4)
    T[:3, :3] = R0 @ Rotation.from_rotvec([-tilt, 0, 0]).as_matrix()
    T[2, 3] = 0.5
    from dexgrasp.sim.pybullet_hand import set_base_pose
    set_base_pose(r.hand, T)
    if r.arm is not None:
        r.set_wrist(T)
    R = prm["handle_diameter_mm"] / 2000.0
    half_t = kin.spec.finger.thickness / 2
    y_mid = 0.0
    centre = np.array([half_t + R + 1e-3, y_mid,
                       icpt + slope * y_mid - half_t - R - prm["clearance_mm"] / 1000.0])
    axis = np.array([0.0, np.cos(tilt), np.sin(tilt)])
    pos = T[:3, :3] @ centre + T[:3, 3]
    quat = Rotation.align_vectors([T[:3, :3] @ axis], [[0.0, 0.0, 1.0]])[0].as_quat()
    h = r.world.add_cylinder(R, prm["handle_length_mm"] / 1000.0, pos.tolist(), mass=0.3,
                             quat=tuple(quat))
    r.add_object("handle", h)
    return h, pos, quat, T


def run_trial(config, trial, seed, trial_dir):
    prm = config["params"]
    mass = trial.params["mass_kg"]
    from dexgrasp.sim.rollout import Keyframe
    with rollout_from_config(config, fixed_base=False, record_hz=100.0) as r:
        kin = r.kin
        pre = kin.actuator_vector({"thumb_abd": 60.0, "thumb_cmc": 95.0})
        r.set_pose(pre)
        h, pos, quat, T = _setup(r, prm)
        hold = p.createConstraint(h, -1, -1, -1, p.JOINT_FIXED, [0, 0, 0], [0, 0, 0],
                                  pos.tolist(), childFrameOrientation=quat,
                                  physicsClientId=r.cid)
        t_rel, t_mass = prm["close_s"], prm["close_s"] + prm["settle_s"]
        dt = r.world.dt

        def events(rr, t):
            if abs(t - t_rel) < dt / 2:
                p.removeConstraint(hold, physicsClientId=rr.cid)
            if t_mass - dt / 2 <= t <= t_mass + prm["ramp_s"] + dt / 2:
                w = 1.0 if prm["ramp_s"] <= 0 else min(1.0, (t - t_mass) / prm["ramp_s"])
                p.changeDynamics(h, -1, mass=0.3 + w * (mass - 0.3), physicsClientId=rr.cid)
        r.step_hooks.append(events)
        close = pre + kin.actuator_vector({f"{f}_pip": 89.0 for f in LONG_FINGERS})
        tr = r.run([Keyframe(close, prm["close_s"]),
                    Keyframe(close, prm["settle_s"] + prm["ramp_s"] + prm["hold_s"],
                             powered=False)])
    t = tr["t"]
    if len(t) == 0:
        return {"passed": False, "reason": tr.reason, "metrics": {"mass_kg": mass}}
    Tinv = np.linalg.inv(T)
    rel = (Tinv[:3, :3] @ tr["handle_pos"].T).T + Tinv[:3, 3]
    k0 = int(np.searchsorted(t, t_mass))
    jidx = [kin.joint_index(n) for n in _FLEX]
    q = tr["q"][:, jidx]
    opening = float(np.degrees(np.max(np.abs(q[k0:] - q[k0]))))
    move = rel[-1] - rel[k0]
    axis = np.array([0.0, np.cos(np.arctan(_pip_line(kin)[0])), np.sin(np.arctan(
        _pip_line(kin)[0]))])
    axial = float(abs(move @ axis) * 1000.0)
    slip = float(np.linalg.norm(move - (move @ axis) * axis) * 1000.0)
    dropped = tr.status != "ok" or slip > 50.0
    held = (not dropped) and opening < prm["max_opening_deg"] and slip < prm["max_slip_mm"]
    grasp_pip = np.degrees(q[k0, 1::3]).round(2).tolist()
    return {"passed": bool(held),
            "reason": tr.reason if tr.status != "ok" else (None if held else (
                "dropped" if dropped else f"opening {opening:.1f} deg, slip {slip:.1f} mm")),
            "metrics": {"mass_kg": mass, "held": bool(held), "opening_deg": opening,
                        "slip_mm": slip, "axial_slide_mm": axial, "dropped": bool(dropped),
                        "contact_force_n": float(tr["link_force_n"][-1].sum()),
                        "grasp_pip_deg": grasp_pip}}


def summarize(config, records):
    rows = sorted((r for r in records if r.get("metrics", {}).get("mass_kg") is not None),
                  key=lambda r: r["metrics"]["mass_kg"])
    best = 0.0
    for r in rows:
        if not r["metrics"].get("held"):
            break
        best = r["metrics"]["mass_kg"]
    return {"max_held_mass_kg": best, "paper_kg": config["params"]["paper_kg"],
            "steps": [{k: r["metrics"].get(k) for k in ("mass_kg", "held", "opening_deg",
                                                        "slip_mm", "axial_slide_mm", "dropped")}
                      for r in rows]}


def plots(config, records, run_dir):
    plt = pyplot()
    rows = sorted((r["metrics"] for r in records if r.get("metrics", {}).get("mass_kg")),
                  key=lambda m: m["mass_kg"])
    if not rows:
        return []
    m = [r["mass_kg"] for r in rows]
    fig, ax = plt.subplots(1, 2, figsize=(9, 3.2))
    ax[0].plot(m, [r.get("opening_deg", np.nan) for r in rows], "o-")
    ax[0].axhline(config["params"]["max_opening_deg"], color="k", ls=":")
    ax[0].set(xlabel="mass [kg]", ylabel="finger opening [deg]", yscale="symlog")
    ax[1].plot(m, [r.get("slip_mm", np.nan) for r in rows], "o-")
    ax[1].axhline(config["params"]["max_slip_mm"], color="k", ls=":")
    ax[1].set(xlabel="mass [kg]", ylabel="handle slip [mm]", yscale="symlog")
    for a in ax:
        a.axvline(config["params"]["paper_kg"], color="r", ls="--", lw=0.8)
    fig.suptitle("Hand payload, motors off (cf. paper Fig. 6d)")
    path = run_dir / "payload.png"
    save_figure(fig, path)
    return [("Opening and slip against mass", path)]


KIND = register(ExperimentKind(
    name="hand_payload", params_schema=PARAMS, make_trials=make_trials, run_trial=run_trial,
    summarize=summarize, plots=plots,
    description="Unpowered hook grasp of a dumbbell handle, mass in steps (paper Fig. 6d)."),
    replace=True)
