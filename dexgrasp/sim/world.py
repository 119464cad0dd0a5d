"""The PyBullet world every experiment shares: one configuration, named overrides only.

Frames: the world frame is z-up; unless a rollout moves it, the hand's palm frame coincides
with the world frame shifted to ``hand_origin`` (so the fingers point up, +z).
Quaternions are (x, y, z, w) as PyBullet uses them.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field

import numpy as np
import pybullet as p

from dexgrasp.errors import InputError

__all__ = ["WorldConfig", "World"]


@dataclass(frozen=True)
class WorldConfig:
    """Physics settings shared by all experiments. Units: SI.

    time_step_s: fixed physics step [s] (1 kHz: stiff finger contacts stay stable).
    solver_iterations: PyBullet's numSolverIterations.
    gravity_m_s2: world z gravity [m/s^2].
    friction: lateral (Coulomb) friction coefficient of every contact (hand pads on printed
        or rubbered surfaces: 0.8); PyBullet combines two bodies' coefficients by product,
        so each body gets sqrt(friction) and a pair gets ``friction``.
    spinning_friction, rolling_friction: torsional and rolling friction coefficients [m], per
        body. Bullet combines a pair's spinning friction as ``s0 * f1 + s1 * f0``, with ``f``
        each body's lateral coefficient (``sqrt(friction)`` here; btManifoldResult::
        calculateCombinedSpinningFriction), so 0.002 m per body gives a contact pair
        ``2 * 0.002 * sqrt(0.8)`` = 3.6 mm, not 2 mm.
    restitution: 0 (no bounce).
    contact_erp, joint_erp: error reduction of contacts and of joint constraints.
    collision_margin_m: Bullet's convex-shape margin [m] for base bodies (the palm and the
        objects; PyBullet ignores it on multibody links, which keep 1 mm). The default 1 mm per
        shape would make an object touch 2 mm early; 0.1 mm keeps python-fcl's and PyBullet's
        contact geometry within ~1 mm of each other. It does not reach an object of several
        collision parts either (a compound shape: ``changeDynamics`` sets the compound's
        margin, not its parts'), which keeps 1 mm and so touches 0.9 mm earlier than a
        one-part object; ``dexgrasp plan approach`` counts that
        (:func:`dexgrasp.grasping.approach.object_envelope_mm`).
    link_margin_inset_m: how much smaller [m] the phalanges' collision meshes are loaded.
        PyBullet's URDF loader pads every multibody link's convex hull by Bullet's URDF
        default margin, 1 mm (``gUrdfDefaultCollisionMargin``; measured: two phalanges
        python-fcl puts 1.02 mm apart overlap by 0.98 mm in ``getContactPoints``), and
        ``collision_margin_m`` does not reach them; so by default (0) each phalanx is 1 mm
        fatter in PyBullet than the body the planners and the python-fcl check use: every
        digit meets an object 1 mm early, and neighbouring fingers at zero abduction (2 mm
        apart) already touch. 1e-3 loads meshes shrunk by the margin
        (:func:`dexgrasp.hand.geometry.link_contact_meshes`), whose contact surface is the
        true body (the ``exact`` protocol). The library was tuned with 0; with 1e-3 13 of the
        opposed-thumb variant's 23 passes and 5 of the built-in hand's 9 fail
        (grasp_library/JOURNAL.md, "The 1 mm Bullet margin on the phalanges").
    self_collision: non-adjacent hand links collide with each other (the fcl checker's
        pairs). A motor-level experiment in free motion may switch it off by a named override.
    """

    time_step_s: float = 1e-3
    solver_iterations: int = 150
    gravity_m_s2: float = -9.81
    friction: float = 0.8
    spinning_friction: float = 0.002
    rolling_friction: float = 0.0
    restitution: float = 0.0
    contact_erp: float = 0.2
    joint_erp: float = 0.2
    collision_margin_m: float = 1e-4
    link_margin_inset_m: float = 0.0
    self_collision: bool = True
    overrides: tuple = field(default=(), compare=False)

    def with_overrides(self, overrides: dict | None) -> WorldConfig:
        """A copy with named overrides applied; unknown names are an input error."""
        if not overrides:
            return self
        names = {f.name for f in dataclasses.fields(self) if f.name != "overrides"}
        for k in overrides:
            if k not in names:
                raise InputError(f"world.overrides: unknown setting '{k}'; valid: "
                                 f"{', '.join(sorted(names))}")
        cfg = dataclasses.replace(self, **{k: type(getattr(self, k))(v)
                                           for k, v in overrides.items()})
        from dexgrasp.hand.geometry import PHALANX_EDGE_RADIUS
        if not 0.0 <= cfg.link_margin_inset_m < PHALANX_EDGE_RADIUS:
            raise InputError(f"world.overrides.link_margin_inset_m: {cfg.link_margin_inset_m:g} "
                             f"m outside [0, {PHALANX_EDGE_RADIUS:g}) m")
        return dataclasses.replace(cfg, overrides=tuple(sorted(overrides.items())))

    def to_dict(self) -> dict:
        d = dataclasses.asdict(self)
        d["overrides"] = dict(self.overrides)
        return d


class World:
    """A DIRECT (or GUI) PyBullet client configured by a :class:`WorldConfig`."""

    def __init__(self, config: WorldConfig | None = None, *, gui: bool = False):
        self.config = config or WorldConfig()
        self.cid = p.connect(p.GUI if gui else p.DIRECT)
        c = self.config
        p.resetSimulation(physicsClientId=self.cid)
        p.setGravity(0, 0, c.gravity_m_s2, physicsClientId=self.cid)
        p.setPhysicsEngineParameter(fixedTimeStep=c.time_step_s,
                                    numSolverIterations=c.solver_iterations,
                                    erp=c.joint_erp, contactERP=c.contact_erp,
                                    frictionERP=c.contact_erp, deterministicOverlappingPairs=1,
                                    physicsClientId=self.cid)
        self.t = 0.0

    @property
    def dt(self) -> float:
        return self.config.time_step_s

    def set_contact_properties(self, body: int, links) -> None:
        """Apply the shared friction model to ``links`` of ``body``."""
        c = self.config
        mu = float(np.sqrt(c.friction))
        for link in links:
            p.changeDynamics(body, link, lateralFriction=mu,
                             spinningFriction=c.spinning_friction,
                             rollingFriction=c.rolling_friction, restitution=c.restitution,
                             collisionMargin=c.collision_margin_m, physicsClientId=self.cid)

    def add_box(self, half_extents, pos, *, mass: float = 0.0, rgba=(0.6, 0.6, 0.65, 1),
                quat=(0, 0, 0, 1)) -> int:
        """A box body [m, kg]; mass 0 makes it static."""
        col = p.createCollisionShape(p.GEOM_BOX, halfExtents=half_extents,
                                     physicsClientId=self.cid)
        vis = p.createVisualShape(p.GEOM_BOX, halfExtents=half_extents, rgbaColor=rgba,
                                  physicsClientId=self.cid)
        b = p.createMultiBody(mass, col, vis, pos, quat, physicsClientId=self.cid)
        self.set_contact_properties(b, [-1])
        return b

    def add_cylinder(self, radius, length, pos, *, mass: float = 0.0, quat=(0, 0, 0, 1),
                     rgba=(0.5, 0.5, 0.55, 1)) -> int:
        """A cylinder body along its local z [m, kg]."""
        col = p.createCollisionShape(p.GEOM_CYLINDER, radius=radius, height=length,
                                     physicsClientId=self.cid)
        vis = p.createVisualShape(p.GEOM_CYLINDER, radius=radius, length=length,
                                  rgbaColor=rgba, physicsClientId=self.cid)
        b = p.createMultiBody(mass, col, vis, pos, quat, physicsClientId=self.cid)
        self.set_contact_properties(b, [-1])
        return b

    def step(self) -> None:
        p.stepSimulation(physicsClientId=self.cid)
        self.t += self.config.time_step_s

    def close(self) -> None:
        if p.isConnected(self.cid):
            p.disconnect(self.cid)

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()
