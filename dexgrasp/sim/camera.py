"""Offscreen pictures of a live scene (PyBullet's TinyRenderer: no display needed)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pybullet as p

from dexgrasp.sim.render import BACKGROUND_RGB

__all__ = ["snapshot", "save_png"]


def snapshot(cid: int, target, *, eye_dir=(1.0, -0.8, 0.6), distance: float = 0.35,
             width: int = 320, height: int = 320) -> np.ndarray:
    """RGB image (h, w, 3) uint8 of client ``cid`` looking at ``target`` [m] from
    ``target + distance * unit(eye_dir)``; empty pixels are the report's grey."""
    target = np.asarray(target, dtype=float)
    d = np.asarray(eye_dir, dtype=float)
    eye = target + distance * d / np.linalg.norm(d)
    vm = p.computeViewMatrix(eye.tolist(), target.tolist(), [0, 0, 1])
    pm = p.computeProjectionMatrixFOV(35.0, width / height, 0.02, 2.0)
    w, h, rgba, _, seg = p.getCameraImage(width, height, vm, pm, renderer=p.ER_TINY_RENDERER,
                                          lightDirection=(eye - target).tolist(),
                                          physicsClientId=cid)
    img = np.reshape(np.asarray(rgba, dtype=np.uint8), (h, w, 4))[..., :3].copy()
    img[np.reshape(np.asarray(seg), (h, w)) < 0] = BACKGROUND_RGB
    return img


def save_png(img: np.ndarray, path) -> Path:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.image as mpimg
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    mpimg.imsave(path, img)
    return path
