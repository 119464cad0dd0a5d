"""Benchmark: grasp-library validation wall time, worker scaling and the physics share.

Run: ``python benchmarks/bench_grasp.py [--files N] [--skip-experiments] [--skip-physics]
[--profile-files K] [--no-render] [--json]``. Default set: every posture of
``experiments/feix_taxonomy.yaml``'s library (the 33 Feix postures of grasp_library/feix);
``--files N`` takes the first N (sorted by file name, as the grasp-set experiment orders them).

1. Wall time of ``dexgrasp run experiment experiments/feix_taxonomy.yaml --workers 1`` and
   ``--workers 2`` on the set (``--set params.files=[...]``), each into a fresh temp dir,
   rendering as the experiment file says (``--no-render`` adds ``--set params.render=false``).
   Target: speed-up >= 1.7x. The pass counts of both runs, and every trial's pass/fail, must
   be equal (determinism across process layouts). The load average before and after each run
   and the CPU count are recorded, since a wall-clock speed-up needs two idle cores. With few
   files the speed-up is bounded by load imbalance (one trial per worker: the slower decides).
2. The share of time spent inside ``pybullet.stepSimulation`` during a single-process
   validation (``check_posture`` in this process, the experiment's protocol) of the same set.
   ``pybullet.stepSimulation`` is wrapped by a timer (the simulator calls it as
   ``p.stepSimulation`` on the module, so the wrapper sees every step), wall
   (``perf_counter``) and CPU (``process_time``) time both. Target: >= 80 % of the wall time.
   Then the same postures (the first ``--profile-files``, default all) once more under
   cProfile, without the timer: the top 10 functions by own time, stepSimulation excluded,
   are what to optimise (cProfile inflates Python-heavy costs, so its shares are not used for
   the target).
"""

from __future__ import annotations

import argparse
import cProfile
import functools
import json
import os
import pstats
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
import pybullet as p
import yaml

ROOT = Path(__file__).resolve().parents[1]
EXPERIMENT = ROOT / "experiments" / "feix_taxonomy.yaml"


def experiment_params() -> dict:
    return yaml.safe_load(EXPERIMENT.read_text()).get("params", {}) or {}


def posture_files(n: int | None) -> list[Path]:
    """The experiment's posture set (its ``files`` or every *.yaml of its ``library``)."""
    prm = experiment_params()
    if prm.get("files"):
        files = [Path(f) if Path(f).is_absolute() else ROOT / f for f in prm["files"]]
    else:
        lib = Path(prm.get("library", "grasp_library/feix"))
        files = sorted((lib if lib.is_absolute() else ROOT / lib).glob("*.yaml"))
    return files if n is None else files[:n]


def run_experiment(files: list[Path], workers: int, render: bool) -> dict:
    out = Path(tempfile.mkdtemp(prefix=f"bench-grasp-w{workers}-"))
    shutil.rmtree(out)  # the runner creates it
    sets = ["--set", "params.files=" + json.dumps([str(f) for f in files])]
    if not render:
        sets += ["--set", "params.render=false"]
    cmd = [sys.executable, "-m", "dexgrasp.cli", "run", "experiment", str(EXPERIMENT),
           "--out", str(out), "--workers", str(workers), "--json", *sets]
    load0 = os.getloadavg()
    t0 = time.perf_counter()
    proc = subprocess.run(cmd, capture_output=True, text=True, cwd=ROOT)
    wall = time.perf_counter() - t0
    try:
        if proc.returncode != 0:
            raise RuntimeError(f"{' '.join(cmd)} exited {proc.returncode}:\n{proc.stderr}")
        summary = json.loads(proc.stdout)
        trials = [json.loads(line) for line in (out / "trials.jsonl").read_text().splitlines()
                  if line.strip()]
    finally:
        shutil.rmtree(out, ignore_errors=True)
    return {"workers": workers, "wall_s": wall, "load_average_before": load0,
            "load_average_after": os.getloadavg(), "trials": summary["trials"],
            "passed": summary["passed"], "errors": summary["errors"],
            "per_trial_passed": {t["trial_id"]: t.get("passed") for t in trials}}


def experiments_part(files: list[Path], render: bool) -> dict:
    w1 = run_experiment(files, 1, render)
    w2 = run_experiment(files, 2, render)
    return {"files": len(files), "render": render, "workers1": w1, "workers2": w2,
            "speedup_workers2": w1["wall_s"] / w2["wall_s"],
            "pass_counts_equal": w1["passed"] == w2["passed"],
            "per_trial_equal": w1["per_trial_passed"] == w2["per_trial_passed"]}


class StepTimer:
    """Wraps ``pybullet.stepSimulation``: call count, wall and CPU time inside it."""

    def __init__(self):
        self.calls, self.wall_s, self.cpu_s = 0, 0.0, 0.0
        self._orig = None

    def __enter__(self):
        self._orig = orig = p.stepSimulation

        @functools.wraps(orig)
        def timed(*args, **kwargs):
            w0, c0 = time.perf_counter(), time.process_time()
            try:
                return orig(*args, **kwargs)
            finally:
                self.wall_s += time.perf_counter() - w0
                self.cpu_s += time.process_time() - c0
                self.calls += 1
        p.stepSimulation = timed
        return self

    def __exit__(self, *exc):
        p.stepSimulation = self._orig


def _validate(files: list[Path], protocol: str) -> dict:
    from dexgrasp.grasping.check import check_posture
    from dexgrasp.library.posture import load_posture
    return {f.stem: check_posture(load_posture(f), protocol).passed for f in files}


def physics_part(files: list[Path], profile_files: int) -> dict:
    protocol = experiment_params().get("protocol", "dexgrasp")
    import dexgrasp.grasping.check  # noqa: F401  (imports are not part of the measurement)
    import dexgrasp.library.posture  # noqa: F401
    load0 = os.getloadavg()
    with StepTimer() as st:
        w0, c0 = time.perf_counter(), time.process_time()
        passed = _validate(files, protocol)
        wall, cpu = time.perf_counter() - w0, time.process_time() - c0
    res = {"files": len(files), "protocol": protocol, "load_average_before": load0,
           "load_average_after": os.getloadavg(), "passed": sum(passed.values()),
           "per_trial_passed": passed, "steps": st.calls,
           "total_wall_s": wall, "total_cpu_s": cpu,
           "step_wall_s": st.wall_s, "step_cpu_s": st.cpu_s,
           "step_share_wall": st.wall_s / wall, "step_share_cpu": st.cpu_s / cpu,
           "us_per_step_wall": 1e6 * st.wall_s / max(st.calls, 1),
           "non_physics_us_per_step_wall": 1e6 * (wall - st.wall_s) / max(st.calls, 1)}
    if profile_files:
        sub = files[:profile_files]
        prof = cProfile.Profile()
        t0 = time.perf_counter()
        prof.runcall(_validate, sub, protocol)
        prof_wall = time.perf_counter() - t0
        stats = pstats.Stats(prof)
        rows = []
        for (fn, line, name), (_, ncalls, tt, ct, _) in stats.stats.items():
            label = f"{Path(fn).name}:{line}({name})" if fn != "~" else name
            rows.append({"function": label, "ncalls": ncalls, "tottime_s": tt,
                         "cumtime_s": ct})
        rows.sort(key=lambda r: -r["tottime_s"])
        step = [r for r in rows if "stepSimulation" in r["function"]]
        res["profile"] = {
            "files": len(sub), "wall_s_under_cprofile": prof_wall,
            "step_tottime_s": sum(r["tottime_s"] for r in step),
            "top10_non_physics": [r for r in rows if "stepSimulation" not in r["function"]][:10]}
    return res


def main(argv=None) -> dict:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--files", type=int, default=None, metavar="N",
                    help="only the first N posture files (default: all)")
    ap.add_argument("--skip-experiments", action="store_true",
                    help="skip part 1 (runner wall times, --workers 1 vs 2)")
    ap.add_argument("--skip-physics", action="store_true",
                    help="skip part 2 (stepSimulation share, cProfile)")
    ap.add_argument("--profile-files", type=int, default=None, metavar="K",
                    help="profile only the first K of the set (0: no profile; default: all)")
    ap.add_argument("--physics-files", type=int, default=None, metavar="K",
                    help="part 2 on K postures evenly spaced over the set (default: all)")
    ap.add_argument("--no-render", action="store_true",
                    help="part 1 without the pictures (--set params.render=false)")
    ap.add_argument("--json", action="store_true")
    args = ap.parse_args(argv)
    files = posture_files(args.files)
    render = bool(experiment_params().get("render", True)) and not args.no_render
    res = {"cpu_count": os.cpu_count(), "load_average_at_start": os.getloadavg(),
           "files": [f.name for f in files]}
    if not args.skip_experiments:
        res["experiments"] = experiments_part(files, render)
    if not args.skip_physics:
        pf = files
        if args.physics_files and args.physics_files < len(files):
            idx = np.linspace(0, len(files) - 1, args.physics_files).round().astype(int)
            pf = [files[i] for i in sorted(set(idx))]
        k = len(pf) if args.profile_files is None else args.profile_files
        res["physics"] = physics_part(pf, k)
    if "experiments" in res and "physics" in res:
        ph, w1 = res["physics"]["per_trial_passed"], res["experiments"]["workers1"]
        res["in_process_matches_runner"] = all(w1["per_trial_passed"].get(k) == v
                                               for k, v in ph.items())
    if args.json:
        print(json.dumps(res, indent=2))
        return res
    print(f"{len(files)} postures, {res['cpu_count']} CPUs, load average at start "
          f"{', '.join(f'{x:.2f}' for x in res['load_average_at_start'])}")
    if "experiments" in res:
        e = res["experiments"]
        for w in ("workers1", "workers2"):
            r = e[w]
            print(f"  run experiment --workers {r['workers']}: {r['wall_s']:7.1f} s, "
                  f"{r['passed']}/{r['trials']} passed, {r['errors']} errors, load "
                  f"{r['load_average_before'][0]:.2f} -> {r['load_average_after'][0]:.2f}")
        print(f"  speed-up --workers 2: {e['speedup_workers2']:.2f}x (target >= 1.7); pass "
              f"counts equal: {e['pass_counts_equal']}, every trial equal: "
              f"{e['per_trial_equal']}")
    if "physics" in res:
        ph = res["physics"]
        print(f"  in-process validation: {ph['total_wall_s']:.1f} s wall, "
              f"{ph['total_cpu_s']:.1f} s CPU, {ph['steps']} steps, {ph['passed']}/"
              f"{ph['files']} passed")
        print(f"  inside stepSimulation: {ph['step_wall_s']:.1f} s wall "
              f"({100 * ph['step_share_wall']:.1f} %, target >= 80 %), {ph['step_cpu_s']:.1f} s"
              f" CPU ({100 * ph['step_share_cpu']:.1f} %); {ph['us_per_step_wall']:.0f} us/step"
              f" physics + {ph['non_physics_us_per_step_wall']:.0f} us/step the rest")
        if "profile" in ph:
            pr = ph["profile"]
            print(f"  cProfile ({pr['files']} postures, {pr['wall_s_under_cprofile']:.1f} s "
                  f"under the profiler), top 10 by own time without stepSimulation "
                  f"({pr['step_tottime_s']:.1f} s):")
            for r in pr["top10_non_physics"]:
                print(f"    {r['tottime_s']:7.2f} s  {r['ncalls']:>9d}  {r['function']}")
    if "in_process_matches_runner" in res:
        print(f"  in-process pass/fail equals the runner's: {res['in_process_matches_runner']}")
    return res


if __name__ == "__main__":
    main()
