"""CLI commands of the experiment runner: ``dexgrasp run experiment|schema`` and
``dexgrasp report``. Registered in :mod:`dexgrasp.cli` as ``run_group`` and ``report_cmd``.

Exit codes: 0 done, 1 the kind's summarize/plots failed (trials are kept), 2 bad input (every
config error printed as ``error: file:line: field: message``), 130 interrupted (Ctrl-C).
"""

from __future__ import annotations

import json
import os
import sys
import time

import click

__all__ = ["run_group", "report_cmd", "TerminalProgress"]


class TerminalProgress:
    """Progress bar on stderr when it is a TTY (tqdm, else rich, else one plain line)."""

    def __init__(self, enabled: bool | None = None):
        self.enabled = sys.stderr.isatty() if enabled is None else enabled
        self.impl = None

    def start(self, total: int, done: int) -> None:
        """Begin with ``done`` of ``total`` trials already recorded."""
        self.total, self.done, self.passed, self.errors = total, done, 0, 0
        self.t0 = time.monotonic()
        if not self.enabled:
            return
        try:
            from tqdm import tqdm
            self.impl = ("tqdm", tqdm(total=total, initial=done, unit="trial", file=sys.stderr,
                                      dynamic_ncols=True))
            return
        except ImportError:
            pass
        try:
            from rich.progress import Progress
            bar = Progress(transient=False)
            bar.start()
            self.impl = ("rich", bar, bar.add_task("trials", total=total, completed=done))
        except ImportError:
            self.impl = ("line",)
            self._line()

    def _line(self) -> None:
        el = time.monotonic() - self.t0
        sys.stderr.write(f"\r{self.done}/{self.total} trials  {self.passed} passed  "
                         f"{self.errors} errors  {el:6.1f} s ")
        sys.stderr.flush()

    def update(self, record: dict) -> None:
        """One more trial finished."""
        self.done += 1
        self.passed += record.get("passed") is True
        self.errors += record.get("status") == "error"
        if not self.impl:
            return
        if self.impl[0] == "tqdm":
            self.impl[1].set_postfix(passed=self.passed, errors=self.errors, refresh=False)
            self.impl[1].update(1)
        elif self.impl[0] == "rich":
            self.impl[1].update(self.impl[2], advance=1)
        else:
            self._line()

    def close(self) -> None:
        """Finish the bar (leaves the terminal on a new line)."""
        if not self.impl:
            return
        if self.impl[0] == "tqdm":
            self.impl[1].close()
        elif self.impl[0] == "rich":
            self.impl[1].stop()
        else:
            sys.stderr.write("\n")
        self.impl = None


def _print_summary(run_dir, summary: dict, as_json: bool) -> None:
    if as_json:
        click.echo(json.dumps(summary, indent=2))
        return
    state = "" if summary["complete"] else "  (INCOMPLETE)"
    click.echo(f"run directory: {run_dir}")
    click.echo(f"trials: {summary['trials']}/{summary['planned']} run, {summary['passed']} "
               f"passed, {summary['errors']} errors{state}")
    for k, v in summary["metrics"].items():
        click.echo(f"  {k:30s} {v:.6g}" if isinstance(v, float) else f"  {k:30s} {v}")
    click.echo(f"report: {os.path.join(str(run_dir), 'report.md')}")


@click.group("run")
def run_group():
    """Run experiments (YAML files in experiments/) into run directories."""


@run_group.command("experiment")
@click.argument("file", type=click.Path(dir_okay=False))
@click.option("-o", "--out", type=click.Path(file_okay=False), default=None,
              help="Run directory (default: runs/<name>-<UTC time>).")
@click.option("-j", "--workers", type=click.IntRange(min=1), default=None,
              help="Worker processes (default: CPU count; 1 runs in-process).")
@click.option("--seed", type=int, default=None, help="Override the file's run seed.")
@click.option("--set", "sets", multiple=True, metavar="KEY.PATH=VALUE",
              help="Override a field before validation (value parsed as YAML); repeatable.")
@click.option("--resume", is_flag=True, help="Continue the run in --out, skipping done trials.")
@click.option("--json", "as_json", is_flag=True, help="Print only the summary JSON.")
@click.option("--gui", is_flag=True, help="Watch in the PyBullet GUI (implies --workers 1).")
def run_experiment_cmd(file, out, workers, seed, sets, resume, as_json, gui):
    """Validate FILE, run its trials in parallel, write trials.jsonl, summary and report."""
    from dexgrasp.experiments.runner import run_experiment
    if gui:
        os.environ["DEXGRASP_GUI"] = "1"
        workers = 1
    from dexgrasp.experiments.schema import ExperimentConfigError
    args = {"command": "run experiment", "file": file, "out": out, "workers": workers,
            "seed": seed, "set": list(sets), "resume": resume, "json": as_json, "gui": gui}
    try:
        res = run_experiment(file, out=out, workers=workers, seed=seed, sets=sets,
                             resume=resume, progress=TerminalProgress(), cli_args=args)
    except ExperimentConfigError as exc:
        for e in exc.errors:
            click.echo(f"error: {e}", err=True)
        raise click.exceptions.Exit(exc.exit_code) from None
    if res.interrupted:
        click.echo(f"interrupted: {res.summary['trials']} of {res.summary['planned']} trials "
                   f"recorded; continue with --resume --out {res.run_dir}", err=True)
    _print_summary(res.run_dir, res.summary, as_json)
    if res.exit_code:
        raise click.exceptions.Exit(res.exit_code)


@run_group.command("schema")
@click.option("-o", "--out", type=click.Path(dir_okay=False), default=None,
              help="Write here instead of printing.")
def run_schema_cmd(out):
    """The experiment file format as JSON Schema (for editors' YAML support)."""
    from dexgrasp.experiments.schema import experiment_json_schema, write_json_schema
    if out:
        click.echo(str(write_json_schema(out)))
    else:
        click.echo(json.dumps(experiment_json_schema(), indent=2))


@click.command("report")
@click.argument("run_dir", type=click.Path(file_okay=False))
@click.option("--json", "as_json", is_flag=True, help="Print only the summary JSON.")
def report_cmd(run_dir, as_json):
    """Rebuild summary.json, plots and report.md/.html of RUN_DIR from its stored trials."""
    from dexgrasp.report import finalize_run
    summary = finalize_run(run_dir)
    _print_summary(run_dir, summary, as_json)
    if "summary_error" in summary or "plot_error" in summary:
        raise click.exceptions.Exit(1)


@click.command("compare")
@click.argument("run_a", type=click.Path(file_okay=False))
@click.argument("run_b", type=click.Path(file_okay=False))
@click.option("--metric", "metrics", multiple=True, metavar="NAME",
              help="A per-trial metric to compare (repeatable; default drift_mm, "
                   "rotation_deg, epsilon).")
@click.option("--only-changes", is_flag=True,
              help="List only the trials that pass in one run and not the other.")
@click.option("--fail-on-regression", is_flag=True,
              help="Exit 1 if a trial that passed in RUN_A fails in RUN_B (or is missing).")
@click.option("--markdown", "as_markdown", is_flag=True, help="A Markdown table instead of text.")
@click.option("--by", "by", type=click.Choice(["trial", "object"]), default="trial",
              show_default=True,
              help="Match trials by id, or by the object their id names (NN_type__OBJECT: the "
                   "daily libraries of two hands, which may grasp an object by different types).")
@click.option("--json", "as_json", is_flag=True, help="Machine-readable output.")
def compare_cmd(run_a, run_b, metrics, only_changes, fail_on_regression, as_markdown, by,
                as_json):
    """Compare two runs of one experiment kind trial by trial: pass/fail in each, metrics A -> B.

    Trials are matched by id (a library's file names), so the same library on two hands, under
    two protocols, or before and after an edit line up; with --by object, by the object a
    daily library's file names. Nothing is re-run.
    """
    from dexgrasp.report.compare import (
        METRICS,
        compare_runs,
        comparison_json,
        format_comparison,
        format_comparison_markdown,
    )
    cmp = compare_runs(run_a, run_b, metrics or METRICS, by=by)
    fmt = format_comparison_markdown if as_markdown else format_comparison
    click.echo(comparison_json(cmp) if as_json else fmt(cmp, only_changes=only_changes))
    if fail_on_regression:
        lost = [t["trial_id"] for t in cmp["trials"]
                if t["a"] == "pass" and t["b"] != "pass"]
        if lost:
            if not as_json:
                click.echo(f"regression: {len(lost)} trial(s) passed in A and not in B: "
                           + ", ".join(lost), err=True)
            raise click.exceptions.Exit(1)
