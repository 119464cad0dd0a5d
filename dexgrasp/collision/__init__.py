"""Collision queries of the hand (FCL): self-collision, link distances, contact depth."""

from dexgrasp.collision.self_collision import (
    CollisionPair,
    HandCollision,
    PairDistance,
    fcl_geometry,
)

__all__ = ["HandCollision", "CollisionPair", "PairDistance", "fcl_geometry"]
