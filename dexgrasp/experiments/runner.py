"""Run an experiment into a run directory: parallel trials, resume, Ctrl-C safety, report.

A run directory holds ``manifest.json`` (resolved config, seed, CLI args, versions, git commit,
planned trial ids), ``trials.jsonl`` (one record per finished trial, appended and fsync'ed by
the parent process as each finishes), ``summary.json`` and ``report.md``/``report.html``.
:func:`run_experiment` runs the trials not yet in ``trials.jsonl``, then
:func:`dexgrasp.report.finalize_run` builds summary and report from the directory alone.
"""

from __future__ import annotations

import json
import multiprocessing
import os
import platform
import re
import signal
import subprocess
import sys
from collections import deque
from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, wait
from concurrent.futures.process import BrokenProcessPool
from dataclasses import dataclass
from datetime import UTC, datetime
from importlib import metadata
from pathlib import Path

from dexgrasp.errors import InputError
from dexgrasp.experiments.registry import (
    error_record,
    execute_trial,
    get_kind,
    plan_trials,
    to_jsonable,
    trial_seed,
)
from dexgrasp.experiments.schema import load_config

__all__ = ["RunResult", "NoProgress", "run_experiment", "read_trials", "load_manifest",
           "write_json", "package_versions", "cpu_info", "git_commit", "MANIFEST", "TRIALS",
           "SUMMARY"]

MANIFEST, TRIALS, SUMMARY = "manifest.json", "trials.jsonl", "summary.json"
_DISTS = ("dexgrasp", "numpy", "scipy", "pybullet", "trimesh", "python-fcl", "click", "pyyaml",
          "matplotlib", "coacd")


@dataclass
class RunResult:
    """Where the run is, its summary, and whether it was interrupted (exit code 130)."""

    run_dir: Path
    summary: dict
    interrupted: bool = False

    @property
    def exit_code(self) -> int:
        if self.interrupted:
            return 130
        return 1 if "summary_error" in self.summary or "plot_error" in self.summary else 0


class NoProgress:
    """Progress protocol of :func:`run_experiment`; this one shows nothing."""

    def start(self, total: int, done: int) -> None:
        """``total`` planned trials, ``done`` already recorded."""

    def update(self, record: dict) -> None:
        """One more trial finished with ``record``."""

    def close(self) -> None:
        """The run stopped (finished or interrupted)."""


def _now() -> str:
    return datetime.now(UTC).strftime("%Y-%m-%dT%H:%M:%SZ")


def package_versions() -> dict[str, str | None]:
    """Installed versions of dexgrasp and the libraries results depend on (None: missing)."""
    out: dict[str, str | None] = {}
    for d in _DISTS:
        try:
            out[d] = metadata.version(d)
        except metadata.PackageNotFoundError:
            out[d] = None
    return out


def cpu_info() -> dict:
    """The processor results were computed on: its model name (Linux ``/proc/cpuinfo``, else
    :func:`platform.processor`) and the SIMD extensions numpy dispatches to. Contact-rich
    rollouts are chaotic, and numpy's SIMD sin/cos and sums differ in the last bits between,
    say, AVX2 and AVX-512 machines, so a marginal grasp can pass on one and fail on another
    with the same code, seed and versions; this says which machine a run was."""
    model = None
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                model = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    try:
        from numpy._core._multiarray_umath import __cpu_features__ as feats
        simd = sorted(k for k, v in feats.items() if v and k.startswith(("AVX", "X86_V", "FMA")))
    except ImportError:                        # numpy's private module moved: say nothing
        simd = None
    return {"model": model or platform.processor() or None, "numpy_simd": simd}


def git_commit() -> tuple[str | None, bool | None]:
    """``(HEAD commit, dirty)`` of the repository holding the dexgrasp package, or Nones."""
    cwd = Path(__file__).resolve().parent
    try:
        head = subprocess.run(["git", "rev-parse", "HEAD"], cwd=cwd, capture_output=True,
                              text=True, timeout=5)
        if head.returncode != 0:
            return None, None
        st = subprocess.run(["git", "status", "--porcelain", "--untracked-files=no"], cwd=cwd,
                            capture_output=True, text=True, timeout=5)
        return head.stdout.strip(), bool(st.stdout.strip()) if st.returncode == 0 else None
    except (OSError, subprocess.SubprocessError):
        return None, None


def write_json(path: Path, obj) -> None:
    """Write ``obj`` as JSON atomically (temporary file + rename)."""
    tmp = path.with_suffix(path.suffix + ".tmp")
    tmp.write_text(json.dumps(to_jsonable(obj), indent=2, allow_nan=False) + "\n", "utf-8")
    os.replace(tmp, path)


def load_manifest(run_dir: str | Path) -> dict:
    """``manifest.json`` of a run directory (InputError if there is none)."""
    p = Path(run_dir) / MANIFEST
    try:
        return json.loads(p.read_text(encoding="utf-8"))
    except (OSError, ValueError) as exc:
        raise InputError(f"{run_dir} is not a run directory: cannot read {p}: {exc}") from None


def read_trials(path: str | Path, *, repair: bool = False) -> list[dict]:
    """Records of ``trials.jsonl``, first per trial_id. A torn last line (no newline) is
    ignored, and with ``repair`` cut off the file so that appending stays line-aligned."""
    p = Path(path)
    if not p.exists():
        return []
    raw = p.read_bytes()
    if raw and not raw.endswith(b"\n"):
        cut = raw.rfind(b"\n") + 1
        print(f"warning: {p}: ignoring a truncated last line", file=sys.stderr)
        if repair:
            with open(p, "r+b") as f:
                f.truncate(cut)
        raw = raw[:cut]
    out, seen = [], set()
    for n, line in enumerate(raw.decode("utf-8").splitlines(), 1):
        try:
            rec = json.loads(line)
            tid = rec["trial_id"]
        except (ValueError, KeyError, TypeError):
            print(f"warning: {p}:{n}: ignoring an unreadable line", file=sys.stderr)
            continue
        if tid not in seen:
            seen.add(tid)
            out.append(rec)
    return out


class _TrialLog:
    """Append-only ``trials.jsonl``: one ``os.write`` + fsync per record."""

    def __init__(self, path: Path):
        self.fd = os.open(path, os.O_WRONLY | os.O_APPEND | os.O_CREAT, 0o644)

    def write(self, rec: dict) -> None:
        data = (json.dumps(rec, allow_nan=False) + "\n").encode("utf-8")
        while data:
            data = data[os.write(self.fd, data):]
        os.fsync(self.fd)

    def close(self) -> None:
        os.close(self.fd)


def config_differences(a, b, path="") -> list[tuple[str, object, object]]:
    """``(dotted key, value in a, value in b)`` of every leaf where two configurations
    differ (``<config>`` when they differ at the top)."""
    if isinstance(a, dict) and isinstance(b, dict):
        return [d for k in dict.fromkeys([*a, *b]) for d in config_differences(
            a.get(k), b.get(k), f"{path}.{k}" if path else str(k))]
    return [] if a == b else [(path or "<config>", a, b)]


def _diff(a, b) -> list[str]:
    return [f"{k}: {json.dumps(va)} in the run, {json.dumps(vb)} now"
            for k, va, vb in config_differences(a, b)]


def _default_run_dir(name: str) -> Path:
    base = Path("runs") / f"{re.sub(r'[^A-Za-z0-9._-]', '_', name)}-" \
        f"{datetime.now(UTC).strftime('%Y%m%dT%H%M%SZ')}"
    p, k = base, 1
    while p.exists():
        k += 1
        p = base.with_name(f"{base.name}-{k}")
    return p


def _prepare(config, trials, config_file, out, resume, cli_args) -> Path:
    if resume and out is None:
        raise InputError("--resume needs --out RUN_DIR (the run to continue)")
    run_dir = Path(out) if out is not None else _default_run_dir(config["name"])
    commit, dirty = git_commit()
    ids = [t.trial_id for t in trials]
    if (run_dir / MANIFEST).exists():
        if not resume:
            raise InputError(f"{run_dir} already holds a run; pass --resume to continue it "
                             f"or choose another --out")
        manifest = load_manifest(run_dir)
        diff = _diff(manifest.get("config"), config)
        if diff:
            raise InputError(f"cannot resume {run_dir}: the resolved config differs from its "
                             f"manifest: " + "; ".join(diff))
        if manifest.get("trial_ids") != ids:
            raise InputError(f"cannot resume {run_dir}: the experiment now plans different "
                             f"trials than its manifest")
        manifest.setdefault("resumes", []).append({
            "time": _now(), "cli": cli_args, "versions": package_versions(),
            "cpu": cpu_info(), "git_commit": commit, "git_dirty": dirty})
    else:
        run_dir.mkdir(parents=True, exist_ok=True)
        manifest = {
            "format": 1, "experiment": config["experiment"], "name": config["name"],
            "config_file": str(config_file), "config": config, "seed": config["seed"],
            "cli": cli_args or {}, "versions": package_versions(),
            "python": sys.version.split()[0], "platform": platform.platform(),
            "cpu": cpu_info(), "git_commit": commit, "git_dirty": dirty, "start_time": _now(),
            "trial_ids": ids}
    write_json(run_dir / MANIFEST, manifest)
    return run_dir


def run_experiment(config_file: str | Path, *, out: str | Path | None = None,
                   workers: int | None = None, seed: int | None = None, sets=(),
                   resume: bool = False, progress=None,
                   cli_args: dict | None = None) -> RunResult:
    """Validate ``config_file`` (with ``sets``/``seed`` overrides), run the trials not yet
    recorded in ``out`` on ``workers`` processes (default: CPU count; 1 = in-process), then
    write summary and report. Ctrl-C stops scheduling and returns ``interrupted=True``.
    ``progress``: an object like :class:`NoProgress` (the CLI passes a progress bar)."""
    config = load_config(config_file, sets, seed=seed)
    kind = get_kind(config["experiment"])
    trials = plan_trials(kind, config)
    run_dir = _prepare(config, trials, config_file, out, resume, cli_args)
    done = {r["trial_id"] for r in read_trials(run_dir / TRIALS, repair=True)}
    pending = [t for t in trials if t.trial_id not in done]
    n = max(1, min(workers or os.cpu_count() or 1, len(pending)))
    bar = progress or NoProgress()
    bar.start(len(trials), len(trials) - len(pending))
    log = _TrialLog(run_dir / TRIALS)
    interrupted = False
    try:
        if n == 1:
            for t in pending:
                rec = execute_trial(kind.name, config, t, run_dir.resolve())
                log.write(rec)
                bar.update(rec)
        else:
            _run_pool(kind.name, config, deque(pending), run_dir.resolve(), n, log, bar)
    except KeyboardInterrupt:
        interrupted = True
    finally:
        log.close()
        bar.close()
    from dexgrasp.report import finalize_run
    return RunResult(run_dir, finalize_run(run_dir), interrupted)


def _worker_init() -> None:
    signal.signal(signal.SIGINT, signal.SIG_IGN)  # the parent handles Ctrl-C


def _pool_pass(kind_name, config, todo: deque, run_dir, n, log, bar) -> list:
    """Run ``todo`` on one pool until it is empty; returns the trials in flight if the pool
    broke (a worker died)."""
    ctx = multiprocessing.get_context("fork") if sys.platform.startswith("linux") else None
    ex = ProcessPoolExecutor(n, mp_context=ctx, initializer=_worker_init)
    inflight: dict = {}
    broken: list = []
    clean = False
    try:
        while True:
            while todo and not broken and len(inflight) < 2 * n:
                t = todo.popleft()
                inflight[ex.submit(execute_trial, kind_name, config, t, run_dir)] = t
            if not inflight:
                break
            finished, _ = wait(inflight, return_when=FIRST_COMPLETED)
            for fut in sorted(finished, key=lambda f: inflight[f].trial_id):
                t = inflight.pop(fut)
                try:
                    rec = fut.result()
                except BrokenProcessPool:
                    broken.append(t)
                    continue
                log.write(rec)
                bar.update(rec)
        clean = True
    finally:
        if not clean:  # Ctrl-C or an error: drop pending work, stop the workers now
            ex.shutdown(wait=False, cancel_futures=True)
            for proc in list((getattr(ex, "_processes", None) or {}).values()):
                proc.terminate()
        ex.shutdown(wait=True, cancel_futures=True)
    return broken


def _run_pool(kind_name, config, todo: deque, run_dir, n, log, bar) -> None:
    while todo:
        for t in _pool_pass(kind_name, config, todo, run_dir, n, log, bar):
            # the pool broke with t in flight: rerun it alone to find out if it is the culprit
            if _pool_pass(kind_name, config, deque([t]), run_dir, 1, log, bar):
                rec = error_record(t, trial_seed(config["seed"], t.trial_id),
                                   "BrokenProcessPool: the worker process died running this "
                                   "trial (crash, abort or out of memory)")
                log.write(rec)
                bar.update(rec)
