"""Benchmark: convex decomposition of a user's mesh, CoACD against PyBullet's V-HACD.

Run: ``python benchmarks/bench_decomposition.py [--object coffee_mug] [--concavity M=C ...]
[--points 20000] [--json]``.

A catalog object built here from convex parts (default the coffee mug: an open, thin-walled
container with a handle, 43 parts) is re-imported from its own ``visual.obj`` as a
``shape: mesh`` object, as ``dexgrasp objects add`` would, and decomposed by each method. Per
method: wall time, number of parts, and the fidelity of the parts against the built object by
seeded points in its bounding box: intersection over union of the two solids, and the share of
the built object the parts cover (a collision model that misses a part of the object lets a
finger through it). Both methods run in the same process; the times are reported as a ratio to
V-HACD's.
"""

from __future__ import annotations

import argparse
import json
import os
import shutil
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
import trimesh

from dexgrasp.objects import load_catalog, objects_dir


def _inside(parts, pts) -> np.ndarray:
    hit = np.zeros(len(pts), bool)
    for q in parts:
        hit |= q.contains(pts)
    return hit


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--object", default="coffee_mug")
    ap.add_argument("--concavity", action="append", default=None,
                    help="METHOD=C, repeatable (default: coacd=0.05 vhacd=0.0025)")
    ap.add_argument("--points", type=int, default=20000)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--json", action="store_true")
    args = ap.parse_args(argv)
    runs = [c.split("=") for c in (args.concavity or ["vhacd=0.0025", "coacd=0.05"])]
    src_dir = objects_dir() / args.object
    built = [trimesh.load(f) for f in sorted(src_dir.glob("collision*.obj"))]
    lo = np.min([q.bounds[0] for q in built], axis=0)
    hi = np.max([q.bounds[1] for q in built], axis=0)
    pts = np.random.default_rng(args.seed).uniform(lo, hi, (args.points, 3))
    ref = _inside(built, pts)
    spec0 = load_catalog()[args.object]
    rows = []
    with tempfile.TemporaryDirectory(prefix="dexgrasp-bench-") as tmp:
        os.environ["DEXGRASP_OBJECTS"] = tmp
        (Path(tmp) / "m").mkdir()
        shutil.copyfile(src_dir / "visual.obj", Path(tmp) / "m" / "source.obj")
        ext = trimesh.load(src_dir / "visual.obj", force="mesh").extents * 1e3
        from dexgrasp.objects.generate import build_mesh_parts
        for method, conc in runs:
            (Path(tmp) / "catalog.yaml").write_text(
                "objects:\n  - name: m\n    category: daily\n    shape: mesh\n"
                f"    dimensions: {{length_mm: {ext[0]:.3f}, width_mm: {ext[1]:.3f}, "
                f"height_mm: {ext[2]:.3f}}}\n"
                f"    mesh: {{file: source.obj, unit_mm: 1000, decomposition: {method}, "
                f"concavity: {conc}}}\n"
                f"    mass_g: {spec0.mass_kg * 1e3:g}\n    material: x {spec0.material}\n"
                f"    friction: 0.5\n    source: \"{args.object} re-imported\"\n"
                "    source_kind: derived\n    feix: [3]\n")
            spec = load_catalog()["m"]
            t = time.perf_counter()
            parts = build_mesh_parts(spec)
            dt = time.perf_counter() - t
            got = _inside(parts, pts)
            rows.append({"method": method, "concavity": float(conc), "parts": len(parts),
                         "seconds": round(dt, 2),
                         "iou": round(float((got & ref).sum() / (got | ref).sum()), 3),
                         "covered": round(float((got & ref).sum() / ref.sum()), 3)})
    base = next((r["seconds"] for r in rows if r["method"] == "vhacd"), None)
    for r in rows:
        r["time_vs_vhacd"] = round(r["seconds"] / base, 1) if base else None
    out = {"object": args.object, "built_parts": len(built), "points": args.points,
           "seed": args.seed, "runs": rows}
    if args.json:
        print(json.dumps(out, indent=1))
    else:
        print(f"{args.object} ({len(built)} parts as built), {args.points} points, seed "
              f"{args.seed}")
        for r in rows:
            print(f"  {r['method']:6s} concavity {r['concavity']:<7g} {r['parts']:4d} parts "
                  f"{r['seconds']:7.2f} s (x{r['time_vs_vhacd']} V-HACD)  IoU {r['iou']:.3f}  "
                  f"covered {r['covered']:.3f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
