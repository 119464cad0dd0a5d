"""Self-collision and contact queries of the hand with FCL (the only module importing ``fcl``).

Geometry: the link bodies of :func:`dexgrasp.hand.geometry.link_collision_meshes` (meshes in
each link's frame [m]). They are convex, so each becomes an ``fcl.Convex`` and FCL's GJK/EPA
gives exact (up to the mesh facets) separation distances and penetration depths. A non-convex
mesh (an external object) becomes an ``fcl.BVHModel``.

Adjacency: two links are adjacent when one is the other's parent in the chain, counting links
without geometry (the ``{finger}_knuckle`` abduction stages) as part of their joint: so
``palm``-``index_proximal`` and ``palm``-``thumb_metacarpal`` are adjacent. Adjacent links
share a joint and are allowed to overlap there; every other pair is checked.

Poses are ``{link: T_palm_link}`` 4x4 transforms as returned by
:meth:`dexgrasp.kinematics.HandKinematics.forward`. Every length here is in [m]; signed
distances are positive when apart and minus the penetration depth when overlapping.
"""

from __future__ import annotations

from typing import NamedTuple

import fcl
import numpy as np

from dexgrasp.hand.names import LINK_NAMES

__all__ = ["HandCollision", "CollisionPair", "PairDistance", "fcl_geometry"]


class CollisionPair(NamedTuple):
    """Two links in collision and their penetration depth [m] (EPA, > 0)."""

    link_a: str
    link_b: str
    depth: float


class PairDistance(NamedTuple):
    """Signed distance [m] between two posed links and its witness points (palm frame, [m]).

    ``direction`` is the unit vector along which moving ``link_b`` increases the distance
    (from a to b when apart; the separating direction when overlapping); zero if undefined.
    """

    link_a: str
    link_b: str
    distance: float
    point_a: np.ndarray
    point_b: np.ndarray
    direction: np.ndarray


def fcl_geometry(mesh):
    """An FCL geometry for a trimesh ``mesh`` [m]: ``Convex`` if convex, else ``BVHModel``."""
    v = np.asarray(mesh.vertices, dtype=float)
    f = np.asarray(mesh.faces, dtype=np.int64)
    if mesh.is_convex:
        faces = np.hstack([np.full((len(f), 1), 3, dtype=np.int64), f]).ravel()
        return fcl.Convex(v, len(f), faces)
    bvh = fcl.BVHModel()
    bvh.beginModel(len(v), len(f))
    bvh.addSubModel(v, f)
    bvh.endModel()
    return bvh


def _tf(T) -> fcl.Transform:
    T = np.asarray(T, dtype=float)
    return fcl.Transform(T[:3, :3], T[:3, 3])


def _link_meshes(spec):
    from dexgrasp.hand.geometry import link_collision_meshes
    return link_collision_meshes(spec)


class HandCollision:
    """FCL bodies of the hand's links. Build with ``HandCollision(spec)`` (or ``meshes=`` to
    supply ``{link: trimesh}`` in link frames [m]); :meth:`default` for the DexLink hand."""

    def __init__(self, spec, meshes=None):
        from dexgrasp.kinematics.chain import HandChain

        self.spec = spec
        meshes = _link_meshes(spec) if meshes is None else meshes
        self.links: tuple[str, ...] = tuple(n for n in LINK_NAMES if n in meshes)
        self.meshes = {n: meshes[n] for n in self.links}
        self._objects = {n: fcl.CollisionObject(fcl_geometry(m), fcl.Transform())
                         for n, m in self.meshes.items()}
        # local AABB corners (8, 3) for a cheap broad phase
        self._corners = {n: np.array([[x, y, z] for x in b[:, 0] for y in b[:, 1]
                                      for z in b[:, 2]]) for n, b in
                         ((n, np.asarray(m.bounds)) for n, m in self.meshes.items())}
        self._corner_stack = np.stack([self._corners[n] for n in self.links])
        parent = {j.child: j.parent for j in HandChain(spec).joints}

        def body_parent(link):
            p = parent.get(link)
            while p is not None and p not in self.meshes:
                p = parent.get(p)
            return p

        adj = set()
        for n in self.links:
            p = body_parent(n)
            if p is not None:
                adj.add(frozenset((n, p)))
        self.adjacent: frozenset[frozenset[str]] = frozenset(adj)
        self.pairs: tuple[tuple[str, str], ...] = tuple(
            (a, b) for i, a in enumerate(self.links) for b in self.links[i + 1:]
            if frozenset((a, b)) not in self.adjacent)
        self._ext_cache: dict[int, tuple[object, list]] = {}

    @classmethod
    def default(cls) -> HandCollision:
        from dexgrasp.hand.spec import HandSpec
        return cls(HandSpec.default())

    def is_adjacent(self, link_a: str, link_b: str) -> bool:
        return frozenset((link_a, link_b)) in self.adjacent

    # ---- single-configuration queries ------------------------------------------------------
    def _place(self, link: str, pose) -> fcl.CollisionObject:
        obj = self._objects[link]
        obj.setTransform(_tf(pose))
        return obj

    def _pose_all(self, poses, links) -> None:
        for n in links:
            self._place(n, poses[n])

    def _pairs(self, pairs):
        return self.pairs if pairs is None else tuple(tuple(p) for p in pairs)

    def check(self, poses, *, pairs=None, min_depth: float = 0.0) -> list[CollisionPair]:
        """Non-adjacent link pairs in collision at ``poses`` (one configuration, each 4x4).

        Returns ``[(link_a, link_b, penetration_depth [m])]`` in :attr:`pairs` order, keeping
        pairs deeper than ``min_depth`` [m]. ``pairs`` restricts the pairs checked.
        """
        pairs = self._pairs(pairs)
        self._pose_all(poses, {n for p in pairs for n in p})
        req = fcl.CollisionRequest(num_max_contacts=1, enable_contact=True)
        out = []
        for a, b in pairs:
            res = fcl.CollisionResult()
            if fcl.collide(self._objects[a], self._objects[b], req, res):
                depth = max((c.penetration_depth for c in res.contacts), default=0.0)
                if depth > min_depth:
                    out.append(CollisionPair(a, b, float(depth)))
        return out

    def _signed(self, oa, ob, *, witness: bool):
        req = fcl.DistanceRequest(enable_nearest_points=witness, enable_signed_distance=True)
        res = fcl.DistanceResult()
        d = float(fcl.distance(oa, ob, req, res))
        return d, res

    def distance(self, link_a: str, pose_a, link_b: str, pose_b) -> float:
        """Signed distance [m] between two links at poses ``pose_a``, ``pose_b`` (4x4):
        the gap when apart, minus the penetration depth (EPA) when overlapping."""
        if link_a == link_b:
            raise ValueError("distance of a link to itself")
        oa = self._place(link_a, pose_a)
        ob = self._place(link_b, pose_b)
        req = fcl.CollisionRequest(num_max_contacts=1, enable_contact=True)
        res = fcl.CollisionResult()
        if fcl.collide(oa, ob, req, res):
            return -float(max((c.penetration_depth for c in res.contacts), default=0.0))
        return self._signed(oa, ob, witness=False)[0]

    def _near(self, poses, pairs, cutoff: float) -> list[tuple[str, str]]:
        """Broad phase: the ``pairs`` whose posed bounding boxes are within ``cutoff`` [m]."""
        if not np.isfinite(cutoff):
            return list(pairs)
        idx = {n: i for i, n in enumerate(self.links)}
        T = np.stack([np.asarray(poses[n], dtype=float) for n in self.links])
        w = np.einsum("lij,lkj->lki", T[:, :3, :3], self._corner_stack) + T[:, None, :3, 3]
        lo, hi = w.min(axis=1), w.max(axis=1)
        ia = np.array([idx[a] for a, _ in pairs])
        ib = np.array([idx[b] for _, b in pairs])
        ok = np.all(lo[ia] <= hi[ib] + cutoff, axis=1) & np.all(lo[ib] <= hi[ia] + cutoff, axis=1)
        return [p for p, k in zip(pairs, ok, strict=True) if k]

    def pair_distances(self, poses, *, pairs=None, cutoff: float = np.inf) -> list[PairDistance]:
        """Signed distances [m] with witness points for the (non-adjacent) ``pairs`` at one
        configuration; overlapping pairs carry minus their EPA depth (as :meth:`check`), both
        witness points at the contact point and ``direction`` the contact normal. Pairs whose
        bounding boxes are farther apart than ``cutoff`` [m] are skipped (broad phase), so
        only pairs closer than ``cutoff`` are guaranteed listed."""
        pairs = self._near(poses, self._pairs(pairs), cutoff)
        self._pose_all(poses, {n for p in pairs for n in p})
        creq = fcl.CollisionRequest(num_max_contacts=1, enable_contact=True)
        out = []
        for a, b in pairs:
            oa, ob = self._objects[a], self._objects[b]
            cres = fcl.CollisionResult()
            if fcl.collide(oa, ob, creq, cres) and cres.contacts:
                # overlapping: EPA depth and normal (from a to b), as in :meth:`check`
                c = max(cres.contacts, key=lambda c: c.penetration_depth)
                p = np.array(c.pos, dtype=float)
                n = np.array(c.normal, dtype=float)
                out.append(PairDistance(a, b, -float(c.penetration_depth), p, p.copy(),
                                        n / max(np.linalg.norm(n), 1e-12)))
                continue
            d, res = self._signed(oa, ob, witness=True)
            pa, pb = (np.array(p, dtype=float) for p in res.nearest_points)
            v = pb - pa
            nv = np.linalg.norm(v)
            u = v / nv if nv > 1e-12 else np.zeros(3)
            out.append(PairDistance(a, b, max(d, 0.0), pa, pb, u))
        return out

    def min_distance(self, poses, *, pairs=None) -> np.ndarray:
        """Smallest signed distance [m] over ``pairs`` (default: every non-adjacent pair),
        for poses with any leading batch shape ``(..., 4, 4)``; returns shape ``(...)``."""
        pairs = self._pairs(pairs)
        links = sorted({n for p in pairs for n in p})
        batch = np.asarray(poses[links[0]]).shape[:-2]
        flat = {n: np.asarray(poses[n], dtype=float).reshape(-1, 4, 4) for n in links}
        out = np.empty(int(np.prod(batch, dtype=int)))
        for i in range(out.size):
            pose_i = {n: flat[n][i] for n in links}
            collided = self.check(pose_i, pairs=pairs)
            if collided:
                out[i] = -max(c.depth for c in collided)
            else:
                out[i] = min(p.distance for p in self.pair_distances(pose_i, pairs=pairs))
        return out.reshape(batch)

    # ---- hand vs external mesh ---------------------------------------------------------------
    def _external(self, mesh):
        """Cached FCL pieces of an external mesh: one ``(component, CollisionObject)`` per
        connected component (``Convex`` when convex, else ``BVHModel``)."""
        key = id(mesh)
        hit = self._ext_cache.get(key)
        if hit is None or hit[0] is not mesh:
            parts = [mesh] if mesh.is_convex else list(mesh.split(only_watertight=False))
            hit = (mesh, [(c, fcl.CollisionObject(fcl_geometry(c), fcl.Transform()))
                          for c in (parts or [mesh])])
            self._ext_cache[key] = hit
        return hit[1]

    def penetration(self, link: str, pose, mesh, mesh_pose=None) -> float:
        """Penetration depth [m] of ``link`` at ``pose`` (4x4) into ``mesh`` (trimesh [m])
        at ``mesh_pose`` (4x4, default identity); 0 when apart.

        Per connected component of ``mesh``: exact (FCL EPA) for a convex component; for a
        non-convex (watertight) one, the deepest vertex of either body inside the other
        (``trimesh.proximity.signed_distance``), which equals the penetration depth for
        shallow contacts. The result is the largest over the components.
        """
        T_mesh = np.eye(4) if mesh_pose is None else np.asarray(mesh_pose, dtype=float)
        link_obj = self._place(link, pose)
        tf = _tf(T_mesh)
        depth = 0.0
        for comp, obj in self._external(mesh):
            obj.setTransform(tf)
            d = self._depth(link, link_obj, pose, comp, obj, T_mesh)
            depth = max(depth, 0.0 if d is None else d)
        return depth

    def clearance(self, link: str, pose, mesh, mesh_pose=None) -> float:
        """Signed distance [m] of ``link`` at ``pose`` (4x4) to ``mesh`` (trimesh [m]) at
        ``mesh_pose`` (4x4, default identity): the gap when apart (FCL distance), minus the
        penetration depth (as :meth:`penetration`) when overlapping; the smallest over the
        mesh's connected components."""
        T_mesh = np.eye(4) if mesh_pose is None else np.asarray(mesh_pose, dtype=float)
        link_obj = self._place(link, pose)
        tf = _tf(T_mesh)
        out = np.inf
        for comp, obj in self._external(mesh):
            obj.setTransform(tf)
            d = self._depth(link, link_obj, pose, comp, obj, T_mesh)
            out = min(out, -d if d is not None else self._signed(link_obj, obj,
                                                                  witness=False)[0])
        return float(out)

    def _depth(self, link, link_obj, pose, comp, obj, T_mesh) -> float | None:
        """Penetration depth [m] of the placed ``link_obj`` into one placed mesh component,
        ``None`` when they do not collide (see :meth:`penetration`)."""
        import trimesh

        req = fcl.CollisionRequest(num_max_contacts=1, enable_contact=True)
        res = fcl.CollisionResult()
        if not fcl.collide(link_obj, obj, req, res):
            return None
        if comp.is_convex:
            return max((c.penetration_depth for c in res.contacts), default=0.0)
        T_rel = np.linalg.solve(T_mesh, np.asarray(pose, dtype=float))  # link in mesh
        lv = self.meshes[link].vertices @ T_rel[:3, :3].T + T_rel[:3, 3]
        cv = (comp.vertices - T_rel[:3, 3]) @ T_rel[:3, :3]            # mesh in link
        return max(float(np.max(trimesh.proximity.signed_distance(comp, lv))),
                   float(np.max(trimesh.proximity.signed_distance(self.meshes[link], cv))),
                   0.0)
