"""PyBullet adapters of dexgrasp.

This package is the only importer of :mod:`pybullet`: everything else in dexgrasp is pure
numpy/trimesh and works with dexgrasp data (4x4 poses, joint vectors), never engine handles.
Clients are always ``p.DIRECT`` (headless) unless a caller opens a GUI itself.
"""

from dexgrasp.sim.pybullet_hand import (
    PyBulletHand,
    link_poses,
    load_hand,
    set_joint_angles,
)

__all__ = ["PyBulletHand", "load_hand", "set_joint_angles", "link_poses"]
