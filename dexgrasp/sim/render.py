"""Headless pictures of the hand: PyBullet's TinyRenderer in a DIRECT client, saved as PNG.

Views are named by where the camera stands in the palm frame (+x palmar, +y radial, +z distal):
``front`` (+x, looking at the palm), ``back`` (-x), ``side`` (+y, radial), ``ulnar`` (-y),
``top`` (+z, looking down the fingers) and ``iso`` (palmar-radial-distal). Digits are coloured
per :data:`dexgrasp.hand.urdf.DIGIT_RGBA`; the background is light grey.
"""

from __future__ import annotations

import tempfile
from pathlib import Path

import numpy as np
import pybullet as p

from dexgrasp.sim.pybullet_hand import load_hand, set_joint_angles

__all__ = ["VIEWS", "BACKGROUND_RGB", "render_hand", "render_array"]

#: view name -> (camera direction from the hand's centre, camera up), palm frame
VIEWS: dict[str, tuple[tuple[float, float, float], tuple[float, float, float]]] = {
    "front": ((1.0, 0.0, 0.0), (0.0, 0.0, 1.0)),
    "back": ((-1.0, 0.0, 0.0), (0.0, 0.0, 1.0)),
    "side": ((0.0, 1.0, 0.0), (0.0, 0.0, 1.0)),
    "ulnar": ((0.0, -1.0, 0.0), (0.0, 0.0, 1.0)),
    "top": ((0.0, 0.0, 1.0), (-1.0, 0.0, 0.0)),
    "iso": ((1.0, 0.7, 0.55), (0.0, 0.0, 1.0)),
}
#: background colour (r, g, b) in [0, 255]
BACKGROUND_RGB = (224, 224, 224)
_FOV_DEG = 30.0
_MARGIN = 1.12


def _camera(lo, hi, view: str, width: int, height: int):
    """View and projection matrices that fit the box [lo, hi] [m] into the image."""
    direction, up = (np.asarray(v, dtype=float) for v in VIEWS[view])
    direction /= np.linalg.norm(direction)
    right = np.cross(-direction, up)
    right /= np.linalg.norm(right)
    up = np.cross(right, -direction)
    center = (lo + hi) / 2
    corners = np.array([[x, y, z] for x in (lo[0], hi[0]) for y in (lo[1], hi[1])
                        for z in (lo[2], hi[2])]) - center
    tan_v = np.tan(np.radians(_FOV_DEG) / 2)   # PyBullet's fov is the vertical one
    tan_h = tan_v * width / height
    # camera distance at which every corner projects inside the frame (times a margin)
    fwd = corners @ direction
    dist = _MARGIN * float(np.max(np.maximum(np.abs(corners @ right) / tan_h,
                                             np.abs(corners @ up) / tan_v) + fwd))
    radius = float(np.linalg.norm(hi - lo) / 2)
    eye = center + dist * direction
    vm = p.computeViewMatrix(eye.tolist(), center.tolist(), up.tolist())
    pm = p.computeProjectionMatrixFOV(_FOV_DEG, width / height, max(dist - 2 * radius, 1e-3),
                                      dist + 2 * radius)
    return vm, pm, direction + 0.6 * up


def render_array(spec, actuators_deg: dict[str, float] | None, view: str, *, width: int = 640,
                 height: int = 480) -> np.ndarray:
    """The picture as an (height, width, 3) uint8 array. Raises ``OutOfRangeError`` for an
    actuator outside its limits and ``ValueError`` for an unknown view."""
    from dexgrasp.hand.urdf import write_urdf
    from dexgrasp.kinematics.hand import HandKinematics

    if view not in VIEWS:
        raise ValueError(f"unknown view '{view}'; valid: {', '.join(VIEWS)}")
    kin = HandKinematics(spec)
    q = kin.actuators_to_joints(kin.actuator_vector(actuators_deg or {}))  # checks the limits
    with tempfile.TemporaryDirectory(prefix="dexgrasp_render_") as tmp:
        urdf = write_urdf(spec, tmp)
        cid = p.connect(p.DIRECT)
        try:
            hand = load_hand(cid, urdf)
            set_joint_angles(hand, q)
            boxes = [p.getAABB(hand.body_id, i, physicsClientId=cid)
                     for i in hand.link_index.values()]
            lo = np.min([b[0] for b in boxes], axis=0)
            hi = np.max([b[1] for b in boxes], axis=0)
            vm, pm, light = _camera(lo, hi, view, width, height)
            _, _, rgba, _, seg = p.getCameraImage(
                width, height, viewMatrix=vm, projectionMatrix=pm,
                lightDirection=light.tolist(), lightColor=[1.0, 1.0, 1.0], shadow=0,
                lightAmbientCoeff=0.55, lightDiffuseCoeff=0.55, lightSpecularCoeff=0.1,
                renderer=p.ER_TINY_RENDERER, physicsClientId=cid)
        finally:
            p.disconnect(cid)
    rgb = np.reshape(np.asarray(rgba, dtype=np.uint8), (height, width, 4))[..., :3].copy()
    background = np.reshape(np.asarray(seg), (height, width)) < 0
    rgb[background] = BACKGROUND_RGB
    return rgb


def render_hand(spec, actuators_deg: dict[str, float] | None, view: str, out_png, *,
                width: int = 640, height: int = 480) -> Path:
    """Pose the hand at ``actuators_deg`` ({actuator name: [deg]}, others 0), render ``view``
    and save a ``width`` x ``height`` PNG at ``out_png``; return its path."""
    import matplotlib.image

    rgb = render_array(spec, actuators_deg, view, width=width, height=height)
    out = Path(out_png)
    out.parent.mkdir(parents=True, exist_ok=True)
    matplotlib.image.imsave(out, rgb, format="png")
    return out
