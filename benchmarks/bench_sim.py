"""Benchmark: simulation speed with the full motor layer, experiment wall times, worker scaling.

Run: ``python benchmarks/bench_sim.py [--steps 3000] [--skip-experiments] [--json]``.

1. Motor-layer overhead: a grasp scene (the payload hook grasp holding a 2 kg handle, PIP motors
   powered against it) stepped N times with the full motor layer, drive and recording, against
   plain ``stepSimulation`` of the same scene restored from the same saved state (same contacts,
   same joint-motor commands). Target (issue 3): ratio >= 0.85.
2. Wall time of each shipped experiment (``--workers 1``).
3. Speed-up of ``--workers 2`` over ``--workers 1`` on the 16-trial step-response experiment.
   Target: >= 1.7x. All in one run, so the ratios compare like with like; the load average is
   recorded, since a wall-clock speed-up needs idle cores.
"""

from __future__ import annotations

import argparse
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
import pybullet as p

ROOT = Path(__file__).resolve().parents[1]


def grasp_scene():
    from dexgrasp.experiments.kinds import payload as PY
    from dexgrasp.experiments.kinds.common import rollout_from_config
    from dexgrasp.hand.names import LONG_FINGERS
    from dexgrasp.sim.rollout import Keyframe
    prm = {k: v[1] for k, v in PY.PARAMS.items()}
    cfg = {"hand": {"supply_voltage": 12.0}, "world": {}, "params": prm}
    r = rollout_from_config(cfg, fixed_base=False, record_hz=200.0)
    pre = r.kin.actuator_vector({"thumb_abd": 60.0, "thumb_cmc": 95.0})
    r.set_pose(pre)
    h, pos, quat, _ = PY._setup(r, prm)
    c = p.createConstraint(h, -1, -1, -1, p.JOINT_FIXED, [0, 0, 0], [0, 0, 0], pos.tolist(),
                           childFrameOrientation=quat, physicsClientId=r.cid)
    close = pre + r.kin.actuator_vector({f"{f}_pip": 89.0 for f in LONG_FINGERS})
    r.run([Keyframe(close, 1.0)])
    p.removeConstraint(c, physicsClientId=r.cid)
    p.changeDynamics(h, -1, mass=2.0, physicsClientId=r.cid)
    r.run([Keyframe(close, 0.3)])
    return r, close


def motor_layer_overhead(steps: int) -> dict:
    from dexgrasp.sim.rollout import Keyframe
    r, close = grasp_scene()
    n_contacts = len(p.getContactPoints(bodyA=r.hand.body_id, physicsClientId=r.cid))
    state = p.saveState(physicsClientId=r.cid)
    dt = r.world.dt
    t_full, t_plain = [], []
    # interleaved, best of three, on this process's CPU time (time.process_time): the loop is
    # single-threaded, so CPU time is what it costs, whatever else the machine runs
    for _ in range(3):
        p.restoreState(stateId=state, physicsClientId=r.cid)
        t0 = time.process_time()
        tr = r.run([Keyframe(close, steps * dt)])
        t_full.append(time.process_time() - t0)
        p.restoreState(stateId=state, physicsClientId=r.cid)
        t0 = time.process_time()
        for _ in range(steps):
            p.stepSimulation(physicsClientId=r.cid)
        t_plain.append(time.process_time() - t0)
    t_full, t_plain = min(t_full), min(t_plain)
    r.close()
    return {"steps": steps, "contacts": n_contacts, "status": tr.status,
            "full_steps_per_s": steps / t_full, "plain_steps_per_s": steps / t_plain,
            "ratio_full_over_plain_speed": t_plain / t_full,
            "overhead_share_of_step": 1 - t_plain / t_full}


def run_experiment(name: str, workers: int, extra=()) -> float:
    out = Path(tempfile.mkdtemp(prefix=f"bench-{name}-"))
    shutil.rmtree(out)
    cmd = [sys.executable, "-m", "dexgrasp.cli", "run", "experiment",
           str(ROOT / "experiments" / f"{name}.yaml"), "--out", str(out), "--workers",
           str(workers), "--json", *extra]
    t0 = time.perf_counter()
    subprocess.run(cmd, check=True, capture_output=True, cwd=ROOT)
    dt = time.perf_counter() - t0
    shutil.rmtree(out, ignore_errors=True)
    return dt


def main(argv=None) -> dict:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--steps", type=int, default=3000)
    ap.add_argument("--skip-experiments", action="store_true")
    ap.add_argument("--json", action="store_true")
    args = ap.parse_args(argv)
    res = {"motor_layer": motor_layer_overhead(args.steps), "cpu_count": os.cpu_count(),
           "load_average_at_start": os.getloadavg()}
    if not args.skip_experiments:
        res["experiment_wall_s_workers1"] = {
            n: run_experiment(n, 1) for n in ("fingertip_force", "finger_passive_load",
                                              "hand_payload", "motor_step_response")}
        w1 = res["experiment_wall_s_workers1"]["motor_step_response"]
        w2 = run_experiment("motor_step_response", 2)
        res["step_response_workers2_s"] = w2
        res["speedup_workers2"] = w1 / w2
    if args.json:
        print(json.dumps(res, indent=2))
    else:
        m = res["motor_layer"]
        print(f"grasp scene ({m['contacts']} contacts): full {m['full_steps_per_s']:,.0f} steps/s,"
              f" plain stepSimulation {m['plain_steps_per_s']:,.0f} steps/s, ratio "
              f"{m['ratio_full_over_plain_speed']:.3f} (target >= 0.85)")
        for n, s in res.get("experiment_wall_s_workers1", {}).items():
            print(f"  {n:22s} {s:7.1f} s (--workers 1)")
        if "speedup_workers2" in res:
            print(f"motor_step_response --workers 2: {res['step_response_workers2_s']:.1f} s, "
                  f"speed-up {res['speedup_workers2']:.2f}x (target >= 1.7)")
    return res


if __name__ == "__main__":
    np.set_printoptions(precision=3)
    main()
