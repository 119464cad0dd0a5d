"""Render a run report as Markdown (``report.md``) and as one self-contained HTML page
(``report.html``, images embedded as base64 data URIs, no external assets).

Both show the same content: a header (experiment, name, date, seed, git commit, package
versions, every hand and world override), the summary metrics table, the per-trial table
(trial_id, status, passed, the first scalar metrics, reason) and the plots.
"""

from __future__ import annotations

import base64
import html
import json
from pathlib import Path

__all__ = ["write_report", "render_markdown", "render_html", "header_items", "metric_rows",
           "trial_table"]

MAX_TRIAL_METRICS = 8
_MIME = {".png": "image/png", ".svg": "image/svg+xml", ".jpg": "image/jpeg",
         ".jpeg": "image/jpeg", ".gif": "image/gif"}


def _fmt(v) -> str:
    if isinstance(v, bool) or v is None:
        return {True: "yes", False: "no", None: "-"}[v]
    if isinstance(v, float):
        return f"{v:.6g}"
    if isinstance(v, (dict, list)):
        s = json.dumps(v)
        return s if len(s) <= 80 else s[:77] + "..."
    return str(v)


def header_items(manifest: dict, summary: dict) -> list[tuple[str, str]]:
    """``(label, text)`` rows of the report header."""
    cfg = manifest["config"]
    status = "complete" if summary["complete"] else \
        f"INCOMPLETE ({summary['trials']} of {summary['planned']} trials)"
    commit = manifest.get("git_commit") or "unknown"
    if manifest.get("git_dirty"):
        commit += " (uncommitted changes)"
    versions = ", ".join(f"{k} {v}" for k, v in manifest.get("versions", {}).items() if v)
    items = [("experiment", cfg["experiment"]), ("name", cfg["name"])]
    if cfg.get("description"):
        items.append(("description", cfg["description"]))
    items += [("status", status), ("date", manifest.get("start_time", "?")),
              ("seed", str(cfg["seed"])), ("config file", manifest.get("config_file", "?")),
              ("git commit", commit),
              ("python", f"{manifest.get('python', '?')} on {manifest.get('platform', '?')}"),
              ("packages", versions)]
    cpu = manifest.get("cpu")
    if isinstance(cpu, dict):
        items.append(("cpu", f"{cpu.get('model') or '?'}; numpy SIMD "
                             f"{' '.join(cpu.get('numpy_simd') or []) or '?'}"))
    items += [("hand spec", cfg["hand"]["spec"]),
              ("supply voltage", f"{cfg['hand']['supply_voltage']:g} V")]
    if cfg.get("trials") is not None:
        items.append(("repeats per trial", str(cfg["trials"])))
    items += [(f"hand override {k}", _fmt(v)) for k, v in cfg["hand"]["overrides"].items()]
    items += [(f"world override {k}", _fmt(v)) for k, v in cfg["world"]["overrides"].items()]
    for r in manifest.get("resumes", []):
        items.append(("resumed", r.get("time", "?")))
    return items


def _flatten(d: dict, prefix: str = "") -> list[tuple[str, object]]:
    out = []
    for k, v in d.items():
        key = f"{prefix}.{k}" if prefix else str(k)
        out += _flatten(v, key) if isinstance(v, dict) and v else [(key, v)]
    return out


def metric_rows(summary: dict) -> list[tuple[str, str]]:
    """``(metric, value)`` rows: trial counts, then the kind's (flattened) metrics."""
    rows = [("trials run", f"{summary['trials']} of {summary['planned']}"),
            ("passed", str(summary["passed"])), ("errors", str(summary["errors"]))]
    rows += [(k, _fmt(v)) for k, v in _flatten(summary.get("metrics", {}))]
    rows += [(k, summary[k]) for k in ("summary_error", "plot_error") if k in summary]
    return rows


def trial_table(records: list[dict]) -> tuple[list[str], list[list[str]]]:
    """Header and rows of the per-trial table."""
    keys: list[str] = []
    for r in records:
        for k, v in r.get("metrics", {}).items():
            if k not in keys and len(keys) < MAX_TRIAL_METRICS and (
                    v is None or isinstance(v, (int, float, str, bool))):
                keys.append(k)
    head = ["trial_id", "status", "passed", *keys, "reason"]
    rows = [[r["trial_id"], r.get("status", "?"), _fmt(r.get("passed")),
             *(_fmt(r.get("metrics", {}).get(k)) for k in keys), r.get("reason", "")]
            for r in records]
    return head, rows


def _md_cell(s) -> str:
    return str(s).replace("|", "\\|").replace("\n", " ")


def _md_table(head, rows) -> list[str]:
    return ["| " + " | ".join(map(_md_cell, head)) + " |",
            "|" + "---|" * len(head),
            *("| " + " | ".join(map(_md_cell, r)) + " |" for r in rows), ""]


def render_markdown(manifest: dict, summary: dict, records: list[dict],
                    plots: list[tuple[str, Path]]) -> str:
    """The Markdown report; plot paths relative to the run directory."""
    cfg = manifest["config"]
    out = [f"# {cfg['experiment']}: {cfg['name']}", ""]
    out += [f"- **{_md_cell(k)}**: {_md_cell(v)}" for k, v in header_items(manifest, summary)]
    out += ["", "## Summary", "", *_md_table(["metric", "value"], metric_rows(summary))]
    out += ["## Trials", "", *_md_table(*trial_table(records))]
    if plots:
        out += ["## Plots", ""]
        for title, path in plots:
            out += [f"### {title}", "", f"![{title}]({Path(path).as_posix()})", ""]
    return "\n".join(out).rstrip("\n") + "\n"


def _html_table(head, rows) -> str:
    th = "".join(f"<th>{html.escape(str(h))}</th>" for h in head)
    trs = "".join("<tr>" + "".join(f"<td>{html.escape(str(c))}</td>" for c in r) + "</tr>"
                  for r in rows)
    return f"<table><thead><tr>{th}</tr></thead><tbody>{trs}</tbody></table>"


_CSS = ("body{font-family:sans-serif;max-width:1100px;margin:2em auto;padding:0 1em}"
        "table{border-collapse:collapse;margin:1em 0}td,th{border:1px solid #ccc;"
        "padding:2px 8px;text-align:left;font-size:90%}th{background:#f0f0f0}"
        "img{max-width:100%}dt{font-weight:bold;float:left;clear:left;width:14em}"
        "dd{margin-left:15em}")


def render_html(manifest: dict, summary: dict, records: list[dict],
                plots: list[tuple[str, Path]], run_dir: Path) -> str:
    """The same report as one HTML page with the images inlined."""
    cfg = manifest["config"]
    e = html.escape
    title = f"{cfg['experiment']}: {cfg['name']}"
    parts = [f"<!DOCTYPE html><html><head><meta charset='utf-8'><title>{e(title)}</title>"
             f"<style>{_CSS}</style></head><body><h1>{e(title)}</h1><dl>"]
    parts += [f"<dt>{e(k)}</dt><dd>{e(str(v))}</dd>" for k, v in header_items(manifest, summary)]
    parts += ["</dl><h2>Summary</h2>", _html_table(["metric", "value"], metric_rows(summary)),
              "<h2>Trials</h2>", _html_table(*trial_table(records))]
    if plots:
        parts.append("<h2>Plots</h2>")
    for t, path in plots:
        p = Path(run_dir) / path
        try:
            data = base64.b64encode(p.read_bytes()).decode("ascii")
        except OSError:
            parts.append(f"<h3>{e(t)}</h3><p>(missing image {e(str(path))})</p>")
            continue
        mime = _MIME.get(p.suffix.lower(), "application/octet-stream")
        parts.append(f"<h3>{e(t)}</h3><img alt='{e(t)}' src='data:{mime};base64,{data}'>")
    parts.append("</body></html>\n")
    return "\n".join(parts)


def write_report(run_dir: str | Path, manifest: dict, summary: dict, records: list[dict],
                 plots: list[tuple[str, Path]]) -> tuple[Path, Path]:
    """Write ``report.md`` and ``report.html`` into ``run_dir``; returns both paths."""
    run_dir = Path(run_dir)
    md, page = run_dir / "report.md", run_dir / "report.html"
    md.write_text(render_markdown(manifest, summary, records, plots), encoding="utf-8")
    page.write_text(render_html(manifest, summary, records, plots, run_dir), encoding="utf-8")
    return md, page
