"""Link-chain description and forward kinematics of the whole hand (pure numpy).

The chain is the one source of truth for the URDF writer and for :meth:`HandKinematics.
forward`, so the two agree by construction (and the tests check it against PyBullet).

Conventions: URDF-style. Each joint has an ``origin`` (4x4, child frame in the parent frame at
zero angle) and a unit ``axis`` in the child frame; a link's frame sits on its proximal joint
axis. Poses are 4x4 homogeneous transforms ``T_palm_link`` (the link frame expressed in the
palm frame), positions in [m].
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from dexgrasp.hand.names import FINGERS, JOINT_NAMES, digit_joints, digit_links

__all__ = ["ChainJoint", "FixedFrame", "HandChain", "rpy_to_matrix", "transform"]


def rpy_to_matrix(rpy) -> np.ndarray:
    """URDF roll-pitch-yaw [rad] (fixed axes x, y, z) -> 3x3 rotation ``Rz @ Ry @ Rx``."""
    r, p, y = rpy
    cr, sr, cp, sp, cy, sy = np.cos(r), np.sin(r), np.cos(p), np.sin(p), np.cos(y), np.sin(y)
    return np.array([[cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
                     [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
                     [-sp, cp * sr, cp * cr]])


def transform(xyz=(0.0, 0.0, 0.0), rpy=(0.0, 0.0, 0.0)) -> np.ndarray:
    T = np.eye(4)
    T[:3, :3] = rpy_to_matrix(rpy)
    T[:3, 3] = xyz
    return T


@dataclass(frozen=True)
class ChainJoint:
    name: str
    parent: str
    child: str
    origin: np.ndarray  # (4, 4)
    axis: np.ndarray    # (3,) unit, in the child (= joint) frame


@dataclass(frozen=True)
class FixedFrame:
    name: str
    parent: str
    origin: np.ndarray  # (4, 4)


def _axis_angle(axis: np.ndarray, q: np.ndarray) -> np.ndarray:
    """Rotation matrices (..., 3, 3) about a fixed unit ``axis`` by angles ``q`` (...);
    ``axis`` may be (3, n), one axis per last entry of ``q`` (..., n)."""
    x, y, z = axis
    c, s = np.cos(q), np.sin(q)
    C = 1.0 - c
    R = np.empty(np.broadcast_shapes(q.shape, np.shape(x)) + (3, 3))
    R[..., 0, 0] = c + x * x * C
    R[..., 0, 1] = x * y * C - z * s
    R[..., 0, 2] = x * z * C + y * s
    R[..., 1, 0] = y * x * C + z * s
    R[..., 1, 1] = c + y * y * C
    R[..., 1, 2] = y * z * C - x * s
    R[..., 2, 0] = z * x * C - y * s
    R[..., 2, 1] = z * y * C + x * s
    R[..., 2, 2] = c + z * z * C
    return R


class HandChain:
    """The 20-joint serial tree: palm -> 5 digits x 4 revolute joints, plus 5 tip frames."""

    def __init__(self, spec):
        joints: list[ChainJoint] = []
        tips: list[FixedFrame] = []
        flex = np.array([0.0, 1.0, 0.0])
        for f in FINGERS:
            dims = spec.digit(f)
            m = spec.mounts[f]
            abd_axis = np.array(spec.thumb_cmc_abd_axis) if f == "thumb" else \
                np.array([-1.0, 0.0, 0.0])
            jn, ln = digit_joints(f), digit_links(f)
            L1, L2, L3 = dims.lengths
            joints.append(ChainJoint(jn[0], "palm", ln[0], transform(m.xyz, m.rpy), abd_axis))
            joints.append(ChainJoint(jn[1], ln[0], ln[1], np.eye(4), flex))
            joints.append(ChainJoint(jn[2], ln[1], ln[2], transform((0, 0, L1)), flex))
            joints.append(ChainJoint(jn[3], ln[2], ln[3], transform((0, 0, L2)), flex))
            tips.append(FixedFrame(f"{f}_tip", ln[3],
                                   transform((dims.thickness / 2, 0, L3 - dims.pad_depth))))
        order = {n: i for i, n in enumerate(JOINT_NAMES)}
        self.joints: tuple[ChainJoint, ...] = tuple(sorted(joints, key=lambda j: order[j.name]))
        self.tips: tuple[FixedFrame, ...] = tuple(tips)
        self.link_names: tuple[str, ...] = ("palm",) + tuple(j.child for j in self.joints)
        self._index = [order[j.name] for j in self.joints]
        # per joint, for one vectorised Rodrigues step over all 20 at once (forward(); the
        # same arithmetic as _axis_angle, element by element, so the poses agree to the bit)
        self._axes = np.array([j.axis for j in self.joints]).T           # (3, 20)
        self._origins = np.array([j.origin for j in self.joints])        # (20, 4, 4)
        self._origin_R = self._origins[:, :3, :3]
        pos = {"palm": -1} | {j.child: i for i, j in enumerate(self.joints)}
        self._parent = [pos[j.parent] for j in self.joints]

    def forward(self, q) -> dict[str, np.ndarray]:
        """Joint angles ``q`` (..., 20) [rad] -> ``{link or tip name: T_palm_link (..., 4, 4)}``.

        Joints are in :data:`~dexgrasp.hand.names.JOINT_NAMES` order; the palm is identity.
        """
        q = np.asarray(q, dtype=float)
        if q.shape[-1] != len(JOINT_NAMES):
            raise ValueError(f"expected (..., {len(JOINT_NAMES)}) joint angles, got {q.shape}")
        batch = q.shape[:-1]
        local = np.empty(batch + self._origins.shape)
        local[...] = self._origins
        local[..., :3, :3] = self._origin_R @ _axis_angle(self._axes, q[..., self._index])
        poses = {"palm": np.broadcast_to(np.eye(4), batch + (4, 4))}
        chain: list[np.ndarray] = []
        for i, (j, p) in enumerate(zip(self.joints, self._parent, strict=True)):
            T = local[..., i, :, :]
            chain.append(T if p < 0 else chain[p] @ T)
            poses[j.child] = chain[-1]
        for t in self.tips:
            poses[t.name] = poses[t.parent] @ t.origin
        return poses
