"""The hand as a PyBullet multibody: load the URDF, set joint angles, read link frames.

Poses are 4x4 homogeneous transforms of the URDF link frames (not PyBullet's centre-of-mass
frames) in the world frame, positions in [m]; with the default base pose the world frame is the
palm frame, so :func:`link_poses` agrees with :meth:`HandKinematics.forward`.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import cached_property
from pathlib import Path

import numpy as np
import pybullet as p

from dexgrasp.hand.names import JOINT_NAMES

__all__ = ["PyBulletHand", "load_hand", "set_base_pose", "set_joint_angles", "link_poses",
           "pose_to_matrix", "matrix_to_pose"]


def pose_to_matrix(pos, quat_xyzw) -> np.ndarray:
    """PyBullet position [m] + quaternion (x, y, z, w) -> 4x4 transform."""
    T = np.eye(4)
    T[:3, :3] = np.reshape(p.getMatrixFromQuaternion(quat_xyzw), (3, 3))
    T[:3, 3] = pos
    return T


def matrix_to_pose(T) -> tuple[tuple[float, ...], tuple[float, ...]]:
    """4x4 transform -> (position [m], quaternion (x, y, z, w))."""
    from scipy.spatial.transform import Rotation

    T = np.asarray(T, dtype=float)
    return tuple(T[:3, 3].tolist()), tuple(Rotation.from_matrix(T[:3, :3]).as_quat().tolist())


@dataclass(frozen=True)
class PyBulletHand:
    """A loaded hand. ``joint_index``: joint name -> PyBullet joint index (the 20 revolute
    joints and the fixed ``{finger}_tip_joint``); ``link_index``: link name -> link index
    (``palm`` is the base, -1). ``T_palm_inertial``: the palm COM frame in the palm frame."""

    client_id: int
    body_id: int
    urdf_path: Path
    joint_index: dict[str, int]
    link_index: dict[str, int]
    T_palm_inertial: np.ndarray = field(repr=False)

    @cached_property
    def link_name(self) -> dict[int, str]:
        """PyBullet link index -> link name (``link_index`` inverted; -1 is the palm)."""
        return {v: k for k, v in self.link_index.items()}

    @property
    def joint_indices(self) -> list[int]:
        """PyBullet indices of the 20 revolute joints in :data:`JOINT_NAMES` order."""
        return [self.joint_index[n] for n in JOINT_NAMES]


def _as_matrix(base_pose) -> np.ndarray:
    if base_pose is None:
        return np.eye(4)
    if isinstance(base_pose, tuple | list) and len(base_pose) == 2:
        return pose_to_matrix(*base_pose)
    T = np.asarray(base_pose, dtype=float)
    if T.shape != (4, 4):
        raise ValueError("base_pose must be a 4x4 transform or (position, quaternion xyzw)")
    return T


def load_hand(client_id: int, urdf_path, *, base_pose=None, fixed_base: bool = True,
              self_collision_pairs=None) -> PyBulletHand:
    """Load the hand URDF into client ``client_id`` with the palm frame at ``base_pose`` (4x4
    or (position [m], quaternion xyzw); default identity). The file's inertias are used.

    ``self_collision_pairs``: iterable of (link, link) names that may collide with each other
    (the non-adjacent pairs of :class:`dexgrasp.collision.HandCollision`); None disables
    self-collision (PyBullet's default)."""
    urdf_path = Path(urdf_path)
    if not urdf_path.is_file():
        raise FileNotFoundError(f"no URDF at {urdf_path}")
    flags = p.URDF_USE_INERTIA_FROM_FILE
    if self_collision_pairs is not None:
        flags |= p.URDF_USE_SELF_COLLISION
    body = p.loadURDF(str(urdf_path), useFixedBase=fixed_base, flags=flags,
                      physicsClientId=client_id)
    if body < 0:  # pragma: no cover - loadURDF raises on failure
        raise RuntimeError(f"PyBullet could not load {urdf_path}")
    joints, links = {}, {p.getBodyInfo(body, physicsClientId=client_id)[0].decode(): -1}
    for i in range(p.getNumJoints(body, physicsClientId=client_id)):
        info = p.getJointInfo(body, i, physicsClientId=client_id)
        joints[info[1].decode()] = i
        links[info[12].decode()] = i
    missing = [n for n in JOINT_NAMES if n not in joints]
    if missing:
        raise ValueError(f"{urdf_path} lacks hand joints: {', '.join(missing)}")
    if self_collision_pairs is not None:
        allowed = {frozenset(pair) for pair in self_collision_pairs}
        names = list(links)
        for i, a in enumerate(names):
            for b in names[i + 1:]:
                if frozenset((a, b)) not in allowed:
                    p.setCollisionFilterPair(body, body, links[a], links[b], 0,
                                             physicsClientId=client_id)
    dyn = p.getDynamicsInfo(body, -1, physicsClientId=client_id)
    hand = PyBulletHand(client_id, body, urdf_path, joints, links, pose_to_matrix(dyn[3], dyn[4]))
    set_base_pose(hand, _as_matrix(base_pose))
    return hand


def set_base_pose(hand: PyBulletHand, T_world_palm) -> None:
    """Place the palm frame at ``T_world_palm`` (4x4) [m]."""
    pos, quat = matrix_to_pose(np.asarray(T_world_palm) @ hand.T_palm_inertial)
    p.resetBasePositionAndOrientation(hand.body_id, pos, quat, physicsClientId=hand.client_id)


def set_joint_angles(hand: PyBulletHand, q20) -> None:
    """Reset the 20 joints to ``q20`` [rad] (:data:`JOINT_NAMES` order), zero velocity."""
    q = np.asarray(q20, dtype=float)
    if q.shape != (len(JOINT_NAMES),):
        raise ValueError(f"expected ({len(JOINT_NAMES)},) joint angles, got shape {q.shape}")
    for idx, v in zip(hand.joint_indices, q, strict=True):
        p.resetJointState(hand.body_id, idx, float(v), 0.0, physicsClientId=hand.client_id)


def palm_pose(hand: PyBulletHand) -> np.ndarray:
    """``T_world_palm`` (4, 4): the base link's frame (PyBullet reports its COM frame)."""
    pos, quat = p.getBasePositionAndOrientation(hand.body_id, physicsClientId=hand.client_id)
    return pose_to_matrix(pos, quat) @ np.linalg.inv(hand.T_palm_inertial)


def link_poses(hand: PyBulletHand) -> dict[str, np.ndarray]:
    """``{link name: T_world_link (4, 4)}`` of every URDF link frame, tips included."""
    cid, body = hand.client_id, hand.body_id
    out = {}
    base = palm_pose(hand)
    names = [n for n, i in hand.link_index.items() if i >= 0]
    states = p.getLinkStates(body, [hand.link_index[n] for n in names],
                             computeForwardKinematics=True, physicsClientId=cid)
    for name, idx in hand.link_index.items():
        if idx < 0:
            out[name] = base
    for name, st in zip(names, states, strict=True):
        out[name] = pose_to_matrix(st[4], st[5])
    return out
