"""Reports of experiment runs: summary, plots, Markdown and self-contained HTML.

:func:`finalize_run` rebuilds ``summary.json``, the kind's plots and ``report.md`` /
``report.html`` of a run directory from ``manifest.json`` and ``trials.jsonl`` alone (no trial
is run); the runner calls it at the end of every run, ``dexgrasp report`` on demand.
"""

from __future__ import annotations

import os
import sys
from pathlib import Path

from dexgrasp.experiments.registry import get_kind, to_jsonable
from dexgrasp.experiments.runner import SUMMARY, TRIALS, load_manifest, read_trials, write_json
from dexgrasp.report.markdown import render_html, render_markdown, write_report

__all__ = ["finalize_run", "write_report", "render_markdown", "render_html"]


def finalize_run(run_dir: str | Path) -> dict:
    """Summarize a run (records in planned order, ``kind.summarize``), draw its plots
    (``kind.plots``) and write summary and report. Returns the summary::

        {"experiment", "name", "trials", "passed", "errors", "planned", "complete", "metrics"}

    An exception in ``summarize``/``plots`` is reported as ``summary_error``/``plot_error``
    (and a warning) instead of losing the run's outputs.
    """
    run_dir = Path(run_dir)
    manifest = load_manifest(run_dir)
    config = manifest["config"]
    kind = get_kind(config["experiment"])
    by_id = {r["trial_id"]: r for r in read_trials(run_dir / TRIALS)}
    planned = manifest["trial_ids"]
    records = [by_id[i] for i in planned if i in by_id]
    summary = {"experiment": config["experiment"], "name": config["name"],
               "trials": len(records), "passed": sum(r.get("passed") is True for r in records),
               "errors": sum(r.get("status") == "error" for r in records),
               "planned": len(planned), "complete": len(records) == len(planned),
               "metrics": {}}
    try:
        metrics = to_jsonable(kind.summarize(config, records))
        if not isinstance(metrics, dict):
            raise TypeError(f"summarize returned {type(metrics).__name__}, expected a dict")
        summary["metrics"] = metrics
    except Exception as exc:
        summary["summary_error"] = f"{type(exc).__name__}: {exc}"
    plots = []
    try:
        absdir = run_dir.resolve()  # kinds may return absolute or run-dir-relative paths
        for title, path in kind.plots(config, records, absdir):
            plots.append((str(title), Path(os.path.relpath(absdir / path, absdir))))
    except Exception as exc:
        summary["plot_error"] = f"{type(exc).__name__}: {exc}"
    for key in ("summary_error", "plot_error"):
        if key in summary:
            print(f"warning: {kind.name}: {summary[key]}", file=sys.stderr)
    write_json(run_dir / SUMMARY, summary)
    write_report(run_dir, manifest, summary, records, plots)
    trials_dir = run_dir / "trials"
    if trials_dir.is_dir() and not any(trials_dir.iterdir()):
        trials_dir.rmdir()
    return summary
