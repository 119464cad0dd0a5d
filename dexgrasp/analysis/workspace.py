"""Fingertip workspaces (paper Sec. Workspace, Fig. 3c/e/i): sampling, volumes, plots.

Each digit's tip (the ``{finger}_tip`` pad frame) is sampled by drawing the 16 actuators
uniformly within their limits and running the forward kinematics. A tip depends only on its
own digit's actuators, so one 16-D uniform sample is a uniform sample of every digit's own
actuator box. Volumes are of the convex hulls of the sampled tips (an upper bound of the true,
non-convex reachable volume); the thumb-finger *opposition volume* is the exact volume of the
intersection of the two hulls (``scipy.spatial.HalfspaceIntersection`` of both hulls'
facet halfspaces; zero when they do not overlap). Positions in the palm frame [m], volumes
[m^3]; only the JSON written by :func:`run_workspace` uses cm^3.
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
from scipy.optimize import linprog
from scipy.spatial import ConvexHull, HalfspaceIntersection

from dexgrasp.hand.names import FINGERS, LONG_FINGERS

__all__ = ["sample_workspace", "workspace_volumes", "opposition_volumes", "hull_intersection",
           "plot_workspaces", "run_workspace", "OPPOSITION_METHOD"]

OPPOSITION_METHOD = ("exact volume of the intersection of the thumb and finger convex hulls "
                     "(scipy.spatial.HalfspaceIntersection)")
_CM3_PER_M3 = 1e6
_CHUNK = 4096
_PLOT_MAX = 4000           # points per digit drawn (the first ones: deterministic)
_COLORS = {"thumb": "tab:red", "index": "tab:blue", "middle": "tab:green",
           "ring": "tab:orange", "little": "tab:purple"}


def sample_workspace(kin, n_samples: int, seed: int) -> dict[str, np.ndarray]:
    """``{finger: (n_samples, 3) tip positions [m]}`` for uniform actuator samples (``seed``)."""
    if n_samples < 4:
        raise ValueError("need at least 4 samples for a 3-D hull")
    a = kin.sample_actuators(n_samples, seed)
    out = {f: np.empty((n_samples, 3)) for f in FINGERS}
    for i in range(0, n_samples, _CHUNK):
        poses = kin.forward(kin.actuators_to_joints(a[i:i + _CHUNK]))
        for f in FINGERS:
            out[f][i:i + _CHUNK] = poses[f"{f}_tip"][:, :3, 3]
    return out


def workspace_volumes(points: dict[str, np.ndarray]) -> dict[str, float]:
    """``{finger: convex-hull volume [m^3]}`` of each digit's sampled tip positions [m]."""
    return {f: float(ConvexHull(p).volume) for f, p in points.items()}


def hull_intersection(a: np.ndarray, b: np.ndarray) -> float:
    """Volume [m^3] of the intersection of the convex hulls of point sets ``a``, ``b`` [m]."""
    ha, hb = ConvexHull(a), ConvexHull(b)
    hs = np.vstack([ha.equations, hb.equations])            # A x + c <= 0 inside
    A, c = hs[:, :3], hs[:, 3]
    norm = np.linalg.norm(A, axis=1)
    # Chebyshev centre: max r subject to A x + r |A_i| <= -c  (an interior point, if any)
    res = linprog(np.array([0.0, 0.0, 0.0, -1.0]), A_ub=np.hstack([A, norm[:, None]]),
                  b_ub=-c, bounds=[(None, None)] * 3 + [(0.0, None)], method="highs")
    if not res.success or res.x[3] <= 1e-9:
        return 0.0
    inter = HalfspaceIntersection(hs, res.x[:3])
    return float(ConvexHull(inter.intersections).volume)


def opposition_volumes(points: dict[str, np.ndarray]) -> dict[str, float]:
    """``{finger: volume [m^3] of the thumb hull intersected with that finger's hull}`` for
    the four long fingers (always <= the smaller of the two hull volumes)."""
    return {f: hull_intersection(points["thumb"], points[f]) for f in LONG_FINGERS
            if f in points}


def _palm_box(spec) -> tuple[np.ndarray, np.ndarray]:
    p = spec.palm
    x0 = -p.thickness / 2 - p.dorsal_offset
    return (np.array([x0, -p.width / 2, 0.0]),
            np.array([x0 + p.thickness, p.width / 2, p.length]))


def _outline(ax, lo, hi, i, j) -> None:
    """Palm box outline [mm] projected on axes ``i``, ``j``."""
    x = [lo[i], hi[i], hi[i], lo[i], lo[i]]
    y = [lo[j], lo[j], hi[j], hi[j], lo[j]]
    ax.plot(np.array(x) * 1e3, np.array(y) * 1e3, color="0.4", lw=1.2, label="palm")


def plot_workspaces(points: dict[str, np.ndarray], out_dir, *, spec=None) -> list[Path]:
    """Write the workspace figures (like the paper's Fig. 3c, 3e, 3i) as PNGs in ``out_dir``:
    per-finger side views, the thumb (side and front views), and the whole hand in 3-D with
    the palm box. ``spec`` gives the palm outline (default: the DexLink hand)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    if spec is None:
        from dexgrasp.hand.spec import HandSpec
        spec = HandSpec.default()
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    lo, hi = _palm_box(spec)
    pts = {f: np.asarray(p)[:_PLOT_MAX] * 1e3 for f, p in points.items()}   # [mm]
    files = []

    fig, axes = plt.subplots(1, 4, figsize=(16, 5), sharey=True)
    for ax, f in zip(axes, [f for f in LONG_FINGERS if f in pts], strict=False):
        ax.scatter(pts[f][:, 0], pts[f][:, 2], s=1, alpha=0.3, color=_COLORS[f])
        _outline(ax, lo, hi, 0, 2)
        ax.set_title(f"{f} fingertip (side view)")
        ax.set_xlabel("x palmar [mm]")
        ax.set_aspect("equal")
    axes[0].set_ylabel("z distal [mm]")
    files.append(_save(fig, out / "workspace_fingers.png"))

    if "thumb" in pts:
        fig, axes = plt.subplots(1, 2, figsize=(11, 5))
        for ax, (i, j, lx, ly, name) in zip(axes, ((0, 2, "x palmar", "z distal", "side"),
                                                    (1, 2, "y radial", "z distal", "front")),
                                            strict=True):
            ax.scatter(pts["thumb"][:, i], pts["thumb"][:, j], s=1, alpha=0.3, color="tab:red")
            _outline(ax, lo, hi, i, j)
            ax.set_title(f"thumb tip ({name} view)")
            ax.set_xlabel(f"{lx} [mm]")
            ax.set_ylabel(f"{ly} [mm]")
            ax.set_aspect("equal")
        files.append(_save(fig, out / "workspace_thumb.png"))

    fig = plt.figure(figsize=(8, 8))
    ax = fig.add_subplot(projection="3d")
    for f, p in pts.items():
        ax.scatter(p[:, 0], p[:, 1], p[:, 2], s=2, alpha=0.3, color=_COLORS.get(f, "k"), label=f)
    c = np.array([[x, y, z] for x in (lo[0], hi[0]) for y in (lo[1], hi[1])
                  for z in (lo[2], hi[2])]) * 1e3
    for a in range(8):
        for b in range(a + 1, 8):
            if np.sum(np.abs(c[a] - c[b]) > 1e-9) == 1:          # box edges
                ax.plot(*zip(c[a], c[b], strict=True), color="0.3", lw=1)
    ax.set_xlabel("x palmar [mm]")
    ax.set_ylabel("y radial [mm]")
    ax.set_zlabel("z distal [mm]")
    ax.set_title("fingertip workspaces of the hand")
    ax.legend(markerscale=8, loc="upper left")
    ax.set_box_aspect(np.ptp(np.vstack([*pts.values(), c]), axis=0))
    files.append(_save(fig, out / "workspace_hand.png"))
    return files


def _save(fig, path: Path) -> Path:
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    import matplotlib.pyplot as plt
    plt.close(fig)
    return path


def run_workspace(kin, n: int, seed: int, out_dir) -> dict:
    """Sample ``n`` configurations (``seed``), write the PNGs and ``workspace.json`` (volumes
    in cm^3) to ``out_dir``; returns the JSON content."""
    pts = sample_workspace(kin, n, seed)
    vol = workspace_volumes(pts)
    opp = opposition_volumes(pts)
    files = plot_workspaces(pts, out_dir, spec=kin.spec)
    result = {
        "n_samples": int(n), "seed": int(seed),
        "volumes_cm3": {f: round(v * _CM3_PER_M3, 3) for f, v in vol.items()},
        "opposition_volumes_cm3": {f: round(v * _CM3_PER_M3, 3) for f, v in opp.items()},
        "volume_method": "convex hull of the sampled tip positions (scipy.spatial.ConvexHull)",
        "opposition_method": OPPOSITION_METHOD,
        "files": [p.name for p in files],
    }
    path = Path(out_dir) / "workspace.json"
    path.write_text(json.dumps(result, indent=2) + "\n")
    return result
