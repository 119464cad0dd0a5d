"""Trial-by-trial comparison of two runs of one experiment kind (``dexgrasp compare A B``).

:func:`compare_runs` reads two run directories (``manifest.json`` and ``trials.jsonl`` only;
nothing is re-run), matches their trials by ``trial_id`` and reports, per trial, pass or fail
in each run, the first failure reason and chosen metrics with their change (B - A); and for the
pair of runs the pass counts, how the trials moved (pass in both, only in A, only in B, in
neither, present in one run only) and where their configurations differ. Typical uses: one
library on two hands (``feix_taxonomy`` against ``feix_opposed_thumb``, whose files share their
names), one library under two protocols (``--set params.protocol=hard``), and a run before and
after an edit, where ``dexgrasp compare --fail-on-regression`` exits 1 if a trial that passed
in A fails in B. With ``by="object"`` trials are matched by the object their id names
(``NN_type__OBJECT``, the daily libraries) so two hands that grasp an object with different
types still line up (``daily_objects`` against ``daily_opposed_thumb``). Where a run grasps an
object by more than one type (the opposed thumb's sticky-note pad by #9 and #22), the object
is represented by its best trial: a pass before a fail, then the least drift; the row says how
many trials the object had (``n_a``, ``n_b``).

Metrics are read from each record's ``metrics`` mapping in the units the experiment reports
them (for ``grasp_set``: ``drift_mm`` [mm], ``rotation_deg`` [deg], ``epsilon`` [-],
``contact_margin_n`` [N], the weakest expected contact, ``release_shift_mm`` [mm], how far
the object moved when the fixture let go; runs made before they existed show ``-``).
"""

from __future__ import annotations

import json
from pathlib import Path

from dexgrasp.errors import InputError
from dexgrasp.experiments.runner import TRIALS, config_differences, load_manifest, read_trials

__all__ = ["compare_runs", "format_comparison", "format_comparison_markdown", "comparison_json",
           "METRICS", "CHANGES", "KEYS", "match_key"]

#: metrics compared by default (``grasp_set`` records; other kinds name theirs)
METRICS = ("drift_mm", "rotation_deg", "epsilon", "contact_margin_n", "release_shift_mm")
#: what matches a trial of A with one of B
KEYS = ("trial", "object")
#: how a trial moved from run A to run B
CHANGES = ("both", "only_a", "only_b", "neither", "missing")
_LABEL = {"both": "pass in both", "only_a": "only in A", "only_b": "only in B",
          "neither": "in neither", "missing": "in one run only"}


def match_key(trial_id: str, by: str = "trial") -> str:
    """The key trials are matched by: the id itself, or with ``by="object"`` what follows its
    ``__`` (the object, with any ``-rK`` repeat suffix; an id without ``__`` is kept)."""
    return trial_id.split("__", 1)[1] if by == "object" and "__" in trial_id else trial_id


def _load(run_dir) -> tuple[dict, dict, dict]:
    manifest = load_manifest(run_dir)
    records = read_trials(Path(run_dir) / TRIALS)
    cfg = manifest.get("config") or {}
    info = {"dir": str(run_dir), "experiment": manifest.get("experiment"),
            "name": manifest.get("name"),
            "hand_spec": (cfg.get("hand") or {}).get("spec") or "builtin",
            "protocol": (cfg.get("params") or {}).get("protocol"),
            "git_commit": manifest.get("git_commit"), "trials": len(records),
            "planned": len(manifest.get("trial_ids") or records),
            "passed": sum(r.get("passed") is True for r in records)}
    return manifest, info, {r["trial_id"]: r for r in records}


def environment_differences(ma: dict, mb: dict) -> list[str]:
    """What differs between two manifests' machines: ``versions.<package>``, ``python``,
    ``cpu.model``, ``cpu.numpy_simd`` (a key a manifest lacks is not compared). Contact-rich
    rollouts are chaotic: the same code and seed on another CPU or numpy can move a marginal
    grasp across the line, so a comparison says when the runs were not on the same setup."""
    out = []
    va, vb = ma.get("versions") or {}, mb.get("versions") or {}
    out += [f"versions.{k}" for k in sorted(set(va) & set(vb)) if va[k] != vb[k]]
    if ma.get("python") and mb.get("python") and ma["python"] != mb["python"]:
        out.append("python")
    ca, cb = ma.get("cpu"), mb.get("cpu")
    if isinstance(ca, dict) and isinstance(cb, dict):
        out += [f"cpu.{k}" for k in ("model", "numpy_simd") if ca.get(k) != cb.get(k)]
    return out


def _number(rec, key):
    v = ((rec or {}).get("metrics") or {}).get(key)
    return float(v) if isinstance(v, (int, float)) and not isinstance(v, bool) else None


def _state(rec) -> str:
    if rec is None:
        return "missing"
    if rec.get("status") == "error":
        return "error"
    return "pass" if rec.get("passed") is True else "fail"


def _rank(rec) -> tuple:
    """Sort key of the trials of one object (lower is better): a pass first, then the least
    drift, then a present record before a missing one."""
    if rec is None:
        return (2, float("inf"))
    d = _number(rec, "drift_mm")
    return (0 if rec.get("passed") is True else 1, float("inf") if d is None else d)


def compare_runs(run_a, run_b, metrics=METRICS, by: str = "trial") -> dict:
    """Compare two run directories trial by trial (see the module docstring)::

        {"a": {dir, experiment, name, hand_spec, protocol, git_commit, trials, planned,
               passed}, "b": {...}, "by": "trial" | "object", "config_differences": [dotted
         keys], "environment_differences": [keys, :func:`environment_differences`],
         "counts": {change: n}, "metrics": [names],
         "trials": [{trial_id, trial_a, trial_b, a, b, change, reason_a, reason_b,
                     <metric>: {a, b, delta}}]}

    ``trial_id`` is the match key (:func:`match_key`); ``trial_a``/``trial_b`` the ids in each
    run (None where missing). Trials are in A's planned order, then those only B has. Raises
    InputError if either is not a run directory, the two are of different experiment kinds,
    or (``by="trial"``) two trials of one run share a key; by object, several trials of one
    object are represented by the best (module docstring).
    """
    if by not in KEYS:
        raise InputError(f"compare: by must be one of {', '.join(KEYS)}, not {by!r}")
    ma, ia, ta = _load(run_a)
    mb, ib, tb = _load(run_b)
    if ia["experiment"] != ib["experiment"]:
        raise InputError(f"cannot compare a {ia['experiment']} run ({run_a}) with a "
                         f"{ib['experiment']} run ({run_b})")
    ids, n = {}, {}
    for tag, run, m, t in (("a", run_a, ma, ta), ("b", run_b, mb, tb)):
        ids[tag], n[tag] = {}, {}
        for tid in dict.fromkeys([*(m.get("trial_ids") or []), *t]):
            key = match_key(tid, by)
            n[tag][key] = n[tag].get(key, 0) + 1
            held = ids[tag].setdefault(key, tid)
            if held == tid:
                continue
            if by == "trial":
                raise InputError(f"compare --by {by}: trials {held} and {tid} of "
                                 f"{run} both match {key}")
            if _rank(t.get(tid)) < _rank(t.get(held)):
                ids[tag][key] = tid
    ta = {k: ta.get(tid) for k, tid in ids["a"].items()}
    tb = {k: tb.get(tid) for k, tid in ids["b"].items()}
    order = list(dict.fromkeys([*ids["a"], *ids["b"]]))
    counts = dict.fromkeys(CHANGES, 0)
    rows = []
    for tid in order:
        ra, rb = ta.get(tid), tb.get(tid)
        sa, sb = _state(ra), _state(rb)
        if "missing" in (sa, sb):
            change = "missing"
        else:
            change = {(True, True): "both", (True, False): "only_a",
                      (False, True): "only_b", (False, False): "neither"}[
                          (sa == "pass", sb == "pass")]
        counts[change] += 1
        row = {"trial_id": tid, "trial_a": ids["a"].get(tid), "trial_b": ids["b"].get(tid),
               "n_a": n["a"].get(tid, 0), "n_b": n["b"].get(tid, 0),
               "a": sa, "b": sb, "change": change,
               "reason_a": (ra or {}).get("reason"), "reason_b": (rb or {}).get("reason")}
        for k in metrics:
            va, vb = _number(ra, k), _number(rb, k)
            row[k] = {"a": va, "b": vb,
                      "delta": None if va is None or vb is None else vb - va}
        rows.append(row)
    diffs = [k for k, _, _ in config_differences(ma.get("config"), mb.get("config"))]
    return {"a": ia, "b": ib, "by": by, "config_differences": diffs,
            "environment_differences": environment_differences(ma, mb), "counts": counts,
            "metrics": list(metrics), "trials": rows}


def _fmt(v) -> str:
    return "-" if v is None else f"{v:.3g}" if abs(v) < 1 else f"{v:.1f}"


_MARK = {"only_a": "(lost in B)", "only_b": "(gained in B)"}


def _run_line(r: dict, q=lambda x: x) -> str:
    """One run's heading: name, directory, hand, protocol, commit, passes (``q`` quotes)."""
    planned = "" if r["trials"] == r["planned"] else f" ({r['planned']} planned)"
    return (f"{q(r['name'])} ({q(r['dir'])}), hand {q(r['hand_spec'])}, protocol "
            f"{q(r['protocol'])}, commit {q((r['git_commit'] or 'unknown')[:7])}: "
            f"{r['passed']} of {r['trials']} passed{planned}")


def _shown(cmp: dict, only_changes: bool):
    """The trials listed: all, or with ``only_changes`` those passing in one run only and
    those present in one run only."""
    return [t for t in cmp["trials"]
            if not (only_changes and t["change"] in ("both", "neither"))]


def _label(t: dict) -> str:
    """A row's name: its key, and where the two runs' ids differ (matched by object) the
    grasp type number of each, ``A -> B`` (``#22 of 2``: the best of the object's 2 trials)."""
    a, b = t.get("trial_a"), t.get("trial_b")
    if not a or not b or a == b:
        return t["trial_id"]

    def num(tid, k):   # "#22", or "#22 of 2" for the best of an object's trials
        return f"#{tid.split('_', 1)[0]}" + (f" of {k}" if k > 1 else "")
    return f"{t['trial_id']} ({num(a, t.get('n_a', 1))} -> {num(b, t.get('n_b', 1))})"


def _moves(cmp: dict, sep: str) -> str:
    return sep.join(f"{_LABEL[k]} {cmp['counts'][k]}" for k in CHANGES)


def format_comparison(cmp: dict, *, only_changes: bool = False) -> str:
    """Plain-text table of :func:`compare_runs`' result (``only_changes``: see
    :func:`_shown`)."""
    lines = [f"{tag.upper()}: {_run_line(cmp[tag])}" for tag in ("a", "b")]
    lines.append("configs differ in: " + (", ".join(cmp["config_differences"]) or "nothing"))
    if cmp.get("environment_differences"):
        lines.append("machines differ in: " + ", ".join(cmp["environment_differences"]))
    lines.append(_moves(cmp, " | "))
    width = max([len(_label(t)) for t in cmp["trials"]] + [5])
    lines += ["", f"{'trial':<{width}}  {'A':<5} {'B':<5} " + "  ".join(
        f"{m + ' A -> B':>22}" for m in cmp["metrics"])]
    for t in _shown(cmp, only_changes):
        cells = "  ".join(f"{_fmt(t[m]['a']) + ' -> ' + _fmt(t[m]['b']):>22}"
                          for m in cmp["metrics"])
        mark = f"  {_MARK[t['change']]}" if t["change"] in _MARK else ""
        lines.append(f"{_label(t):<{width}}  {t['a']:<5} {t['b']:<5} {cells}{mark}")
    return "\n".join(lines)


def format_comparison_markdown(cmp: dict, *, only_changes: bool = False) -> str:
    """:func:`format_comparison` as Markdown: the two runs, the counts and a table."""
    def q(x):
        return f"`{x}`"
    lines = [f"- **{tag.upper()}**: {_run_line(cmp[tag], q)}" for tag in ("a", "b")]
    lines.append("- configs differ in: " + (", ".join(map(q, cmp["config_differences"]))
                                            or "nothing"))
    if cmp.get("environment_differences"):
        lines.append("- machines differ in: " + ", ".join(map(q, cmp["environment_differences"])))
    lines.append("- " + _moves(cmp, "; "))
    lines += ["", "| trial | A | B | " + " | ".join(f"{m} A -> B" for m in cmp["metrics"])
              + " |", "|---|---|---|" + "---|" * len(cmp["metrics"])]
    for t in _shown(cmp, only_changes):
        mark = f" {_MARK[t['change']]}" if t["change"] in _MARK else ""
        lines.append(f"| {_label(t)} | {t['a']} | {t['b']}{mark} | " + " | ".join(
            f"{_fmt(t[m]['a'])} -> {_fmt(t[m]['b'])}" for m in cmp["metrics"]) + " |")
    return "\n".join(lines)


def comparison_json(cmp: dict) -> str:
    return json.dumps(cmp, indent=2, allow_nan=False)
