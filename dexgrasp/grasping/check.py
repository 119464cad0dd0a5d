"""Run one posture through a validation protocol (see :mod:`dexgrasp.grasping.protocol`).

``check_posture(posture, protocol)`` builds the scene (object at the world origin, hand on the
virtual arm at the posture's pose), runs the staged keyframes through the motor layer, and
returns a :class:`PostureResult` with ``passed``, every failure ``reason``, drift, rotation,
penetration, contacts and grasp quality. Frames: world z up; the object frame is its URDF's
(bounding-box centre, see objects/README.md); drift and rotation are measured in the palm
frame, so a grasp that holds while the arm sags still passes.

``motors`` (a negative control, default ``"on"``) cuts the hand's motor supply: ``"off"`` for
the whole rollout, ``"off-after-grasp"`` from the moment the object is released. Unpowered, the
H-bridges output 0 V and the servos get no power (:meth:`MotorLayer.set_powered
<dexgrasp.actuation.motor_layer.MotorLayer.set_powered>`), so the hand holds only by what its
drivetrain model resists: the self-locking worms (PIP, thumb CMC/MCP/IP) up to their tooth
strength, the spur-geared MCPs their gearbox friction, the abduction servos a fraction of their
stall torque.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, field
from functools import lru_cache

import numpy as np
import pybullet as p

from dexgrasp.grasping.protocol import Protocol, get_protocol
from dexgrasp.hand.names import ACTUATOR_NAMES

__all__ = ["PostureResult", "check_posture", "planned_object_in_palm", "OBJECT_HEIGHT_M",
           "MOTOR_MODES"]

OBJECT_HEIGHT_M = 0.5   # the object's origin in the world [m] (free space, no table)
CONTACT_FORCE_N = 1e-3  # a link "touches" when its summed normal force exceeds this [N]
#: ``check_posture(motors=...)``: motor supply on throughout; off throughout; off from release
MOTOR_MODES = ("on", "off", "off-after-grasp")


@dataclass
class PostureResult:
    """Outcome of a validation rollout; lengths in mm, angles in degrees (as reported)."""

    file: str
    feix_id: int | None
    object: str
    protocol: str
    passed: bool = False
    reasons: list[str] = field(default_factory=list)
    drift_mm: float | None = None
    rotation_deg: float | None = None
    penetration_mm: float | None = None
    self_collisions: list = field(default_factory=list)
    contact_links: dict[str, float] = field(default_factory=dict)
    tip_contact_links: dict[str, float] = field(default_factory=dict)  # [N], distal links' tips
    epsilon: float | None = None
    gws_volume: float | None = None
    per_direction: dict = field(default_factory=dict)
    max_current_a: float | None = None
    lift_rise_mm: float | None = None
    motors: str = "on"               # the motor-supply mode of the rollout (MOTOR_MODES)
    squeeze_contact_links: dict[str, float] = field(default_factory=dict)  # [N], object fixed
    hand_self_contact_n: float | None = None  # PyBullet hand-hand normal force at squeeze [N]
    #: the same per pair of links, ``"link_a/link_b"`` (names sorted) -> [N], strongest first:
    #: which digits press each other at the end of the squeeze (a digit stopped by its
    #: neighbour, or a servo abduction back-driven by it, rather than by the object)
    hand_self_contact_pairs_n: dict[str, float] = field(default_factory=dict)
    #: net force of the hand on the object [N] in the palm frame, at the instant the fixture
    #: lets go (normal and friction forces of every contact summed): what the fixture was
    #: carrying. With only digits touching it is their imbalance, which pushes the object away
    #: on release; where the palm presses, the wrist's virtual arm adds its push, which an
    #: enclosing wrap absorbs (a diagnostic, not a pass criterion)
    release_net_force_palm_n: list[float] | None = None
    release_net_force_n: float | None = None
    #: the same at the same instant per digit (``thumb`` ... ``little``, ``palm``): the force
    #: [N] and the torque about the object's centre of mass [N m] its contacts put on the
    #: object, in the palm frame: which digits the fixture was holding the object against,
    #: and whether any digit opposes them (#21 Tripod Variation on the opposed thumb: ring and
    #: thumb both push along palm -y, so no squeeze of theirs balances) (None: no fixture)
    release_digit_force_palm_n: dict[str, list[float]] | None = None
    release_digit_torque_palm_nm: dict[str, list[float]] | None = None
    #: peak summed hand-object normal force [N] during the pregrasp stage (the palm's approach),
    #: and the links that touched then: an approach that runs into the object. The fixture
    #: carries it, so ``dexgrasp`` fails it above ``Protocol.max_approach_contact_n``; a free
    #: object, as under ``dexgraspbench``, is knocked away by it
    approach_contact_n: float | None = None
    approach_contact_links: list[str] = field(default_factory=list)
    #: a guarded approach (``Protocol.approach_guard_n``) that stopped on contact: how far short
    #: of the posture's palm pose the arm stopped [mm], the grasp running from there (None: not
    #: guarded, or the guard never tripped)
    approach_stop_mm: float | None = None
    #: the measured actuator angles [deg, actuator coordinates] at the end of the squeeze
    #: (object still fixed): where each motor stalled on the object, or reached its target.
    #: ``dexgrasp plan tune``'s contact-relative squeeze drives each digit a set angle past this
    squeeze_actuators_deg: dict[str, float] = field(default_factory=dict)
    #: the same at the end of the settle, the object free (what an ``extended`` contact group
    #: is judged on: :meth:`dexgrasp.library.posture.ContactGroup.bent`)
    settled_actuators_deg: dict[str, float] = field(default_factory=dict)
    #: the weakest contact the posture's expected contacts depend on, once the grasp settled
    #: [N] (the lowest :meth:`ContactGroup.margin_n` over its groups): the contact rule passes
    #: above ``CONTACT_FORCE_N``, so a margin near it is a pass by a thread (None: no groups)
    contact_margin_n: float | None = None
    #: how far the object moved in the palm frame between the instant the fixture let go and
    #: the end of the settle [mm] and how far it turned [deg]: a staged grasp holds the object
    #: where the squeeze left it, while a grasp the object only falls into (pushed by a digit
    #: that jammed against the fixed object, say) moves it a long way here. A diagnostic, not
    #: a pass criterion (None: no fixture, or the rollout failed before the settle)
    release_shift_mm: float | None = None
    release_rotation_deg: float | None = None
    #: where the grasp settled, as a posture's ``hand_pose``: the palm frame in the object
    #: frame at the end of the settle, ``{"position_mm": [x, y, z], "rpy_deg": [roll, pitch,
    #: yaw]}`` (URDF fixed-axis roll-pitch-yaw). Staging the posture there puts the fixed
    #: object where the grasp holds it (``dexgrasp plan settle``). None: the settle not reached
    settled_hand_pose: dict | None = None
    #: the posture's own commands, before any physics: non-adjacent hand links that overlap
    #: (python-fcl, the true link bodies) at a keyframe's actuator targets, as ``[stage,
    #: link_a, link_b, depth_mm]``, for every keyframe before the last squeeze (a squeeze
    #: commands past contact by design). A pregrasp listed here starts the rollout with the hand
    #: teleported into itself (PyBullet pushes the links apart); a grasp, a target the digits
    #: can only reach through each other. A diagnostic, not a pass criterion
    keyframe_self_collisions: list = field(default_factory=list)
    #: the control of a failed disturbance test: the same hold for as long as one push
    #: (``Protocol.disturb_s``) from the same settled grasp with no push at all, the drift
    #: [mm] and rotation [deg] it ends with in the palm frame, from the settled grasp (under
    #: ``drift_reference: initial`` too, where the pushes measure from the pose before it).
    #: Beyond the protocol's limits the grasp is lost at rest (the pads squirt the object out,
    #: a digit yields): the push is not what lost it, and a stronger squeeze or a better
    #: placement is what it needs, not more friction. Run only when some push fails (None
    #: otherwise, and under a lift test)
    rest_drift_mm: float | None = None
    rest_rotation_deg: float | None = None
    #: under a protocol whose drift is measured from the object's pose before the grasp
    #: (``drift_reference: initial``, as DexGraspBench's): how far the closing hand had
    #: already moved the free object by the settled grasp [mm] and turned it [deg], in the
    #: palm frame. Past the protocol's limits every push fails by that offset alone, and the
    #: reasons say so (``moved while closing``). None under the other protocols
    closing_shift_mm: float | None = None
    closing_rotation_deg: float | None = None

    def to_dict(self) -> dict:
        return asdict(self)


def _rot_deg(Ra, Rb) -> float:
    c = (np.trace(Ra.T @ Rb) - 1.0) / 2.0
    return float(np.degrees(np.arccos(np.clip(c, -1.0, 1.0))))


def _offset(Ta, Tb) -> tuple[float, float]:
    """Distance [mm] and rotation [deg] from pose ``Ta`` to ``Tb`` (4x4, same frame)."""
    return (float(np.linalg.norm(Tb[:3, 3] - Ta[:3, 3]) * 1e3),
            _rot_deg(Ta[:3, :3], Tb[:3, :3]))


def planned_object_in_palm(posture) -> np.ndarray:
    """The object's pose in the palm frame (4x4) as the posture places it, before any motion."""
    return np.linalg.inv(posture.hand_pose_T_object_palm)


def _object_in_palm(r, body) -> np.ndarray:
    from dexgrasp.sim.pybullet_hand import palm_pose, pose_to_matrix
    pos, quat = p.getBasePositionAndOrientation(body, physicsClientId=r.cid)
    return np.linalg.inv(palm_pose(r.hand)) @ pose_to_matrix(pos, quat)


def _contact_points(r, body):
    """PyBullet's contact points of the hand on ``body`` (one query, shared below)."""
    return p.getContactPoints(bodyA=r.hand.body_id, bodyB=body, physicsClientId=r.cid)


def _contacts(r, body, cps=None):
    """Normal force [N] per hand link on ``body``, and the contact points (on the object) and
    normals (into it); ``cps``: the contact points if already queried."""
    links, pts, nrm = {}, [], []
    names = r.hand.link_name
    for c in (_contact_points(r, body) if cps is None else cps):
        if c[9] <= 0:
            continue
        name = names.get(c[3], str(c[3]))
        links[name] = links.get(name, 0.0) + c[9]
        pts.append(c[6])                    # on the object
        nrm.append(-np.asarray(c[7]))       # contactNormalOnB points B -> A; into the object
    return links, np.array(pts).reshape(-1, 3), np.array(nrm).reshape(-1, 3)


def _tip_forces(r, cps, spec) -> dict[str, float]:
    """Normal force [N] each distal link presses the object with its fingertip, from the
    object's contact points ``cps`` (:func:`_contact_points`; those whose point on the hand
    lies in :func:`dexgrasp.hand.geometry.in_tip_region` of the link)."""
    from dexgrasp.hand.geometry import in_tip_region
    from dexgrasp.sim.pybullet_hand import pose_to_matrix
    names = r.hand.link_name
    out: dict[str, float] = {}
    frames: dict[int, np.ndarray] = {}
    for c in cps:
        name = names.get(c[3], "")
        if c[9] <= 0 or not name.endswith("_distal"):
            continue
        if c[3] not in frames:
            st = p.getLinkState(r.hand.body_id, c[3], computeForwardKinematics=True,
                                physicsClientId=r.cid)
            frames[c[3]] = np.linalg.inv(pose_to_matrix(st[4], st[5]))
        p_link = frames[c[3]][:3, :3] @ np.asarray(c[5]) + frames[c[3]][:3, 3]
        if in_tip_region(spec, name.split("_")[0], p_link):
            out[name] = out.get(name, 0.0) + c[9]
    return out


def _last_actuators_deg(tr) -> dict[str, float]:
    """The actuator angles [deg] at the end of rollout trace ``tr`` ({} when it recorded
    none)."""
    if not len(tr.channels.get("a", ())):
        return {}
    return {n: round(float(np.degrees(v)), 3) for n, v in
            zip(ACTUATOR_NAMES, tr["a"][-1], strict=True)}


def _contact_force(c) -> np.ndarray:
    """The force [N, world] one PyBullet contact point of the hand (body A) puts on the object
    (body B): its normal force (along ``contactNormalOnB``, from the object towards the hand,
    reversed) plus its two friction forces (PyBullet reports them as acting on body A, the
    hand; the object gets the reaction)."""
    return -c[9] * np.asarray(c[7]) - c[10] * np.asarray(c[11]) - c[12] * np.asarray(c[13])


def _digit_wrenches_palm(r, body) -> tuple[dict, dict]:
    """Per digit (``digit_of`` its link; the palm is one), the force [N] and the torque about
    the object's centre of mass [N m] its contacts put on ``body``, both in the palm frame
    (arrays; they sum to the hand's net force and torque on the object)."""
    from dexgrasp.library.posture import digit_of
    from dexgrasp.sim.pybullet_hand import palm_pose
    R = palm_pose(r.hand)[:3, :3]
    com = _object_com(r, body)
    names = r.hand.link_name
    F: dict[str, np.ndarray] = {}
    T: dict[str, np.ndarray] = {}
    for c in _contact_points(r, body):
        d = digit_of(names.get(c[3], "palm"))
        f = _contact_force(c)
        F[d] = F.get(d, np.zeros(3)) + f
        T[d] = T.get(d, np.zeros(3)) + np.cross(np.asarray(c[6]) - com, f)
    return ({d: R.T @ f for d, f in sorted(F.items())},
            {d: R.T @ t for d, t in sorted(T.items())})


def _contact_n(r, body) -> float:
    """Summed PyBullet contact normal force [N] now between the hand and ``body``: the object
    (what a wrist force sensor feels) or the hand itself (its links pressing each other)."""
    return float(sum(c[9] for c in p.getContactPoints(bodyA=r.hand.body_id, bodyB=body,
                                                        physicsClientId=r.cid)))


_HC: dict[int, tuple] = {}


def _self_contacts(r) -> tuple[float, dict[str, float]]:
    """Hand-hand PyBullet normal force [N] now: the sum (:func:`_contact_n` of the hand on
    itself) and per pair of links (``"a/b"``, names sorted), strongest first, leaving out
    pairs under 1 mN; one query for both."""
    names = r.hand.link_name
    total, out = 0.0, {}
    for c in p.getContactPoints(bodyA=r.hand.body_id, bodyB=r.hand.body_id,
                                physicsClientId=r.cid):
        total += c[9]
        if c[9] <= 0:
            continue
        a, b = sorted((names.get(c[3], str(c[3])), names.get(c[4], str(c[4]))))
        out[f"{a}/{b}"] = out.get(f"{a}/{b}", 0.0) + c[9]
    return total, {k: round(v, 4) for k, v in sorted(out.items(), key=lambda kv: -kv[1])
                   if v >= 1e-3}


def _hand_collision(spec):
    from dexgrasp.collision.self_collision import HandCollision
    hit = _HC.get(id(spec))
    if hit is None or hit[0] is not spec:
        hit = _HC[id(spec)] = (spec, HandCollision(spec))
    return hit[1]


@lru_cache(maxsize=128)
def object_collision_parts(name: str) -> tuple:
    """The object's convex collision parts (trimesh, object frame [m]), as its URDF uses."""
    import trimesh

    from dexgrasp.objects.catalog import object_urdf
    folder = object_urdf(name).parent
    return tuple(trimesh.load(f, force="mesh") for f in sorted(folder.glob("collision*.obj")))


@lru_cache(maxsize=128)
def _object_mesh(name: str):
    """The object's collision geometry (its convex parts joined) in the object frame [m]."""
    import trimesh
    parts = object_collision_parts(name)
    return trimesh.util.concatenate(list(parts)) if len(parts) > 1 else parts[0]


def keyframe_self_collision_hits(posture, kin) -> list[tuple[int, str, str, str, float]]:
    """``(keyframe index, stage, link_a, link_b, depth_mm)`` for every non-adjacent pair of
    hand links that overlap (python-fcl) at the actuator targets of each keyframe of
    ``posture`` before its last squeeze keyframe."""
    hc = _hand_collision(kin.spec)
    kfs = list(posture.keyframes)
    last_sq = max((i for i, k in enumerate(kfs) if k.stage == "squeeze"), default=len(kfs))
    out = []
    for i, k in enumerate(kfs[:last_sq]):
        P = kin.forward(kin.actuators_to_joints(k.actuators))
        out += [(i, k.stage, c.link_a, c.link_b, round(c.depth * 1e3, 3))
                for c in hc.check({n: P[n] for n in hc.links})]
    return out


def keyframe_self_collisions(posture, kin) -> list[list]:
    """:attr:`PostureResult.keyframe_self_collisions`: ``[stage, link_a, link_b, depth_mm]``
    of :func:`keyframe_self_collision_hits`."""
    return [list(h[1:]) for h in keyframe_self_collision_hits(posture, kin)]


def _penetration_mm(r, obj_name, body) -> tuple[float, list]:
    """Deepest hand-object penetration [mm] and non-adjacent self-collisions (python-fcl)."""
    from dexgrasp.sim.pybullet_hand import pose_to_matrix
    hc = _hand_collision(r.kin.spec)
    world = r.link_poses()
    palm_inv = np.linalg.inv(world["palm"])
    poses = {k: palm_inv @ v for k, v in world.items()}
    selfc = [(c.link_a, c.link_b, round(c.depth * 1e3, 3)) for c in hc.check(poses)]
    pos, quat = p.getBasePositionAndOrientation(body, physicsClientId=r.cid)
    T_obj = palm_inv @ pose_to_matrix(pos, quat)
    mesh = _object_mesh(obj_name)
    depth = max((hc.penetration(link, poses[link], mesh, T_obj) for link in hc.links),
                default=0.0)
    return float(depth * 1e3), selfc


def check_posture(posture, protocol: Protocol | str = "dexgrasp", *, kin=None,
                  world_config=None, keep_open: bool = False, motors: str = "on",
                  supply_voltage: float | None = None):
    """Validate ``posture`` (a :class:`dexgrasp.library.posture.Posture`). Never raises on a
    physics failure: the result says why it failed. With ``keep_open`` the rollout is returned
    too (for rendering) and the caller closes it; it stands at the grasped state, and
    ``rollout.grasp_snapshot`` (for :meth:`Rollout.restore`, absent if the rollout failed
    before) holds the end of the staged keyframes, the object still fixed, so a picture can
    show the attempt when the object was lost.

    ``kin`` is the hand (default: the built-in one), ``world_config`` the world before the
    protocol's overrides, ``supply_voltage`` [V] the motor supply (default: the hand spec's).

    ``motors`` switches the hand's motor supply (all 16 channels; the virtual arm is not a
    motor of the hand), a negative control of the validator:

    ``"on"`` (default)
        powered throughout, as the protocol describes.
    ``"off"``
        unpowered from the start: the hand is placed at the first keyframe's pose and the
        palm approaches, but the fingers never close.
    ``"off-after-grasp"``
        powered through the staged keyframes while the object is held fixed; the supply is
        cut at the end of the last keyframe, the instant the object is released, so settling,
        the contact check and the disturbances (or the lift) run unpowered.

    Unpowered channels have zero duty (the H-bridges output 0 V) and each holds by its
    drivetrain alone (see the module docstring). ``result.motors`` records the mode.
    """
    from dexgrasp.kinematics import HandKinematics
    from dexgrasp.objects.catalog import load_catalog, object_urdf
    from dexgrasp.sim.rollout import Keyframe, Rollout
    from dexgrasp.sim.world import WorldConfig

    proto = get_protocol(protocol) if isinstance(protocol, str) else protocol
    if motors not in MOTOR_MODES:
        from dexgrasp.errors import InputError
        raise InputError(f"unknown motors mode '{motors}'; valid: {', '.join(MOTOR_MODES)}")
    grasp_power, hold_power = motors != "off", motors == "on"
    kin = kin or HandKinematics.default()
    cfg = (world_config or WorldConfig()).with_overrides(dict(proto.world_overrides))
    spec = load_catalog()[posture.object]
    feix = getattr(posture, "feix", None)
    res = PostureResult(str(getattr(posture, "path", "")), getattr(feix, "id", None),
                        posture.object, proto.name, motors=motors)
    res.keyframe_self_collisions = keyframe_self_collisions(posture, kin)
    T_w_obj = np.eye(4)
    T_w_obj[2, 3] = OBJECT_HEIGHT_M
    T_w_palm = T_w_obj @ posture.hand_pose_T_object_palm
    T_start = T_w_palm.copy()
    T_start[:3, 3] = T_w_palm[:3, :3] @ posture.approach_offset + T_w_palm[:3, 3]
    r = Rollout(kin, world_config=cfg, base_pose=T_start, fixed_base=False, record_hz=100.0,
                supply_voltage=supply_voltage)
    if not proto.gravity:
        p.setGravity(0, 0, 0, physicsClientId=r.cid)
    try:
        body = p.loadURDF(str(object_urdf(posture.object)), T_w_obj[:3, 3].tolist(),
                          physicsClientId=r.cid)
        r.world.set_contact_properties(body, [-1])
        r.add_object(posture.object, body)
        fix = None
        if proto.release != "start":   # "start": the object is free from the first step
            fix = p.createConstraint(body, -1, -1, -1, p.JOINT_FIXED, [0, 0, 0], [0, 0, 0],
                                     T_w_obj[:3, 3].tolist(), physicsClientId=r.cid)
        kf = posture.keyframes
        r.set_pose(kf[0].actuators)
        frames = []
        for i, k in enumerate(kf):
            wrist = T_w_palm if i == 0 else None
            move = min(posture.approach_duration_s, k.duration_s) if i == 0 else k.duration_s
            frames.append(Keyframe(k.actuators, k.duration_s, move_s=move, wrist=wrist,
                                   powered=grasp_power, label=k.stage,
                                   torque_limits=getattr(k, "torque_limits", None)))
        cut = len(frames)
        if proto.release not in ("settle", "start"):   # the fixture lets go as it begins
            cut = next((i for i, k in enumerate(kf) if k.stage == proto.release), cut)
        if proto.approach_guard_n is not None:   # the arm stops on its wrist force sensor
            guard = proto.approach_guard_n
            r.wrist_guard = lambda rr: _contact_n(rr, body) > guard
        t0 = r.world.t
        tr = r.run(frames[:cut])
        if r.wrist_stopped_t is not None:
            res.approach_stop_mm = round(float(np.linalg.norm(
                T_w_palm[:3, 3] - r.wrist_T[:3, 3])) * 1e3, 3)
        _record_approach(res, r, tr, t0 + kf[0].duration_s)
        cap = proto.max_approach_contact_n
        if cap is not None and (res.approach_contact_n or 0.0) > cap:
            res.reasons.append(f"approach presses the object with {res.approach_contact_n:.1f} "
                               f"N > {cap:g} N ({', '.join(res.approach_contact_links)})")
        if tr.status == "ok" and fix is not None and cut < len(frames):
            if keep_open:   # the grasp as released, for a picture if the object is lost
                r.grasp_snapshot = r.save()
            _record_release(res, r, body)
            p.removeConstraint(fix, physicsClientId=r.cid)
            fix = None
            tr = r.run(frames[cut:])
        if tr.status != "ok":
            res.reasons.append(f"rollout: {tr.reason}")
            return (res, r) if keep_open else res
        links, _, _ = _contacts(r, body)   # end of the squeeze: what it presses on
        res.squeeze_contact_links = {k: round(v, 4) for k, v in sorted(links.items())}
        res.squeeze_actuators_deg = _last_actuators_deg(tr)
        total, res.hand_self_contact_pairs_n = _self_contacts(r)
        res.hand_self_contact_n = round(float(total), 4)
        if keep_open:   # the end of the squeeze, before release: see ``keep_open``
            r.grasp_snapshot = r.save()
        T_release = None
        squeeze = kf[-1].actuators
        if fix is not None:
            _record_release(res, r, body)
            T_release = _object_in_palm(r, body)
            if proto.release_ramp_s > 0:
                tr = _ramp_release(r, fix, squeeze, proto.release_ramp_s,
                                   res.release_net_force_n, hold_power)
                if tr.status != "ok":
                    res.reasons.append(f"release: {tr.reason}")
                    return (res, r) if keep_open else res
            p.removeConstraint(fix, physicsClientId=r.cid)
        tr = r.run([Keyframe(squeeze, proto.settle_s, powered=hold_power, label="settle")])
        if tr.status != "ok":
            res.reasons.append(f"settle: {tr.reason}")
            return (res, r) if keep_open else res
        T_settled = _object_in_palm(r, body)
        from dexgrasp.library.posture import hand_pose_mapping
        res.settled_hand_pose = hand_pose_mapping(np.linalg.inv(T_settled))
        if T_release is not None:
            shift, turn = _offset(T_release, T_settled)
            res.release_shift_mm, res.release_rotation_deg = round(shift, 3), round(turn, 3)
        res.max_current_a = float(np.abs(tr["current_a"]).max())
        cps = _contact_points(r, body)
        links, pts, nrm = _contacts(r, body, cps)
        res.contact_links = {k: round(v, 4) for k, v in sorted(links.items())}
        tips = _tip_forces(r, cps, kin.spec)
        res.tip_contact_links = {k: round(v, 4) for k, v in sorted(tips.items())}
        if posture.expected_contacts:
            res.contact_margin_n = round(min(vf.margin_n(links, tips)
                                             for vf in posture.expected_contacts), 4)
        res.epsilon, res.gws_volume = _quality(pts, nrm, cfg.friction, _object_com(r, body))
        res.penetration_mm, res.self_collisions = _penetration_mm(r, posture.object, body)
        if res.penetration_mm > proto.max_penetration_mm:
            res.reasons.append(f"penetration {res.penetration_mm:.2f} mm > "
                               f"{proto.max_penetration_mm:g} mm")
        if proto.check_self_collision and res.self_collisions:
            res.reasons.append("self-collision: " + ", ".join(f"{a}-{b}" for a, b, _ in
                                                               res.self_collisions))
        failed_before_contacts = bool(res.reasons)
        touching = {ln for ln, f in links.items() if f > CONTACT_FORCE_N}
        tip_touching = {ln for ln, f in tips.items() if f > CONTACT_FORCE_N}
        res.settled_actuators_deg = _last_actuators_deg(tr)
        if proto.check_contacts:
            for vf in posture.expected_contacts:
                why = vf.unmet(touching, tip_touching) or \
                    vf.bent(res.settled_actuators_deg)
                if why:
                    res.reasons.append(why)
        if proto.fail_fast and (failed_before_contacts or (res.reasons and not touching)):
            # screening (dexgrasp plan): the grasp already failed; skip the disturbances. A
            # grasp that touches the object but misses an expected contact still runs them
            # (to the first it fails), so a search can tell a hold from a loss
            pass
        elif proto.lift_m > 0:
            _lift(r, body, squeeze, proto, res, powered=hold_power)
        else:
            T_ref = (planned_object_in_palm(posture) if proto.drift_reference == "initial"
                     else None)
            _disturb(r, body, squeeze, proto, res, spec.mass_kg, powered=hold_power,
                     T_ref=T_ref)
        res.passed = not res.reasons
        return (res, r) if keep_open else res
    finally:
        if not keep_open:
            r.close()


#: a guarded approach that stops: the touchdown is left out of the approach force for this
#: long [s]. In the step the palm first touches, the virtual arm's stiff constraint (which
#: leads the palm by ~0.4 mm on the move) and the rigid contact fight, and PyBullet reports a
#: one-step spike (645 N for #1 with its palm 2 mm in); the guard then holds the palm where
#: it was the step before, and what the hand presses from then on counts again
GUARD_IMPACT_S = 0.01


def _record_approach(res, r, tr, t_end) -> None:
    """Peak hand-object contact force [N] and touching links up to ``t_end`` (the end of the
    pregrasp stage; a guarded stop's touchdown left out, :data:`GUARD_IMPACT_S`).
    ``link_force_n`` sums contacts with other bodies: here the object only."""
    t = np.asarray(tr.channels.get("t", []))
    if not len(t):   # the rollout failed before its first record (tr.reason says why)
        return
    F = np.asarray(tr.channels.get("link_force_n", [])).reshape(len(t), -1)
    w = t <= t_end + 1e-9
    ts = r.wrist_stopped_t
    if ts is not None:
        w &= ~((t >= ts - r.world.dt - 1e-9) & (t <= ts + GUARD_IMPACT_S + 1e-9))
    if not np.any(w):
        return
    Fw = F[w]
    res.approach_contact_n = round(float(Fw.sum(axis=1).max()), 4)
    res.approach_contact_links = [ln for ln, f in zip(r.link_order, Fw.max(axis=0), strict=True)
                                  if f > CONTACT_FORCE_N]


#: steps of a gradual release (``Protocol.release_ramp_s``): the fixture's force limit is
#: lowered this many times, evenly
RAMP_STEPS = 20


def _ramp_release(r, fix, squeeze, ramp_s, force_n, powered):
    """Let the fixture go over ``ramp_s``: its force limit falls in :data:`RAMP_STEPS` even
    steps from the force it carried at release (``force_n`` [N], at least 0.1 N) to 0, the
    digits held at their squeeze targets; the rollout's result of the last piece."""
    from dexgrasp.sim.rollout import Keyframe
    f0 = max(float(force_n or 0.0), 0.1)
    tr = None
    for i in range(RAMP_STEPS):
        p.changeConstraint(fix, maxForce=f0 * (1.0 - i / RAMP_STEPS), physicsClientId=r.cid)
        tr = r.run([Keyframe(squeeze, ramp_s / RAMP_STEPS, powered=powered, label="release")])
        if tr.status != "ok":
            break
    return tr


def _record_release(res, r, body) -> None:
    Fd, Td = _digit_wrenches_palm(r, body)
    F = sum(Fd.values(), np.zeros(3))
    res.release_net_force_palm_n = [round(float(v), 4) for v in F]
    res.release_net_force_n = round(float(np.linalg.norm(F)), 4)
    res.release_digit_force_palm_n = {d: [round(float(v), 4) for v in f] for d, f in Fd.items()}
    res.release_digit_torque_palm_nm = {d: [round(float(v), 6) for v in t]
                                        for d, t in Td.items()}


def _quality(pts, nrm, mu, com):
    """Ferrari-Canny epsilon (L1) and GWS volume of the contacts (None when unavailable)."""
    try:
        from dexgrasp.metrics.grasp_quality import contacts_from_points, grasp_quality
    except ImportError:  # pragma: no cover - metrics package missing
        return None, None
    if len(pts) == 0:
        return 0.0, 0.0
    merged = contacts_from_points(pts, nrm)
    q = grasp_quality(merged.points, merged.normals, mu, com)
    return q.epsilon_l1, q.volume_l1


def _object_com(r, body) -> np.ndarray:
    pos, _ = p.getBasePositionAndOrientation(body, physicsClientId=r.cid)
    return np.asarray(pos, dtype=float)


#: the reason's opening when the no-push control of a failed disturbance test loses the
#: object too (PostureResult.rest_drift_mm)
LOST_AT_REST = "lost at rest"
#: the reason's prefix when, under ``drift_reference: initial``, the settled grasp already
#: sits past the limits from the object's pose before the grasp (PostureResult.closing_shift_mm)
MOVED_WHILE_CLOSING = "moved while closing"


def closing_offset_reason(T_ref, T_grasp, proto) -> tuple[float, float, str | None]:
    """``(shift [mm], rotation [deg], reason or None)`` of the settled grasp ``T_grasp`` from
    the object's pose before the grasp ``T_ref`` (both the object in the palm frame): the
    reason when either is past ``proto``'s drift or rotation limit."""
    d, rot = _offset(np.asarray(T_ref, float), np.asarray(T_grasp, float))
    why = None
    if d > proto.max_drift_mm or rot > proto.max_rotation_deg:
        why = (f"{MOVED_WHILE_CLOSING}: the closing hand moved the free object {d:.1f} mm, "
               f"{rot:.1f} deg from its pose before the grasp (limits "
               f"{proto.max_drift_mm:g} mm, {proto.max_rotation_deg:g} deg), so every push "
               "is judged from there")
    return d, rot, why


def _disturb(r, body, squeeze, proto, res, mass_kg, powered=True, T_ref=None) -> None:
    """The six pushes, each from the settled grasp. Drift and rotation are measured in the
    palm frame from ``T_ref`` (the object in the palm frame; default: the settled grasp; when
    given, the settled grasp's own offset from it is recorded first). The no-push control
    measures from the settled grasp either way: what moves the object with no push."""
    from dexgrasp.sim.rollout import Keyframe
    base = r.save()
    T_grasp = _object_in_palm(r, body)
    T0 = T_grasp if T_ref is None else np.asarray(T_ref, dtype=float)
    if T_ref is not None:
        d, rot, why = closing_offset_reason(T0, T_grasp, proto)
        res.closing_shift_mm, res.closing_rotation_deg = round(d, 3), round(rot, 3)
        if why:
            res.reasons.append(why)
    force = proto.force_scale * mass_kg * 9.81
    axes = {"x": 0, "y": 1, "z": 2}
    worst_d, worst_r = 0.0, 0.0

    def hold(label, hooks=(), ref=T0):
        """The settled grasp held for one push's time with ``hooks`` on every step: the
        rollout's result, drift [mm] and rotation [deg] from ``ref``, and whether it held."""
        r.restore(base)
        r.step_hooks = list(hooks)
        tr = r.run([Keyframe(squeeze, proto.disturb_s, powered=powered, label=label)])
        r.step_hooks = []
        drift, rot = _offset(ref, _object_in_palm(r, body))
        return tr, drift, rot, (tr.status == "ok" and drift <= proto.max_drift_mm
                                and rot <= proto.max_rotation_deg)

    for d in proto.directions:
        vec = np.zeros(3)
        vec[axes[d[1]]] = force if d[0] == "+" else -force

        def push(rr, t, vec=vec):
            pos, _ = p.getBasePositionAndOrientation(body, physicsClientId=rr.cid)
            p.applyExternalForce(body, -1, vec.tolist(), pos, p.WORLD_FRAME,
                                 physicsClientId=rr.cid)
        tr, drift, rot, ok = hold(f"disturb{d}", [push])
        res.per_direction[d] = {"drift_mm": round(drift, 3), "rotation_deg": round(rot, 3),
                                "held": bool(ok)}
        worst_d, worst_r = max(worst_d, drift), max(worst_r, rot)
        if not ok:
            why = tr.reason if tr.status != "ok" else f"drift {drift:.1f} mm, rot {rot:.1f} deg"
            res.reasons.append(f"disturbance {d}: {why}")
            if proto.fail_fast:
                break
    res.drift_mm, res.rotation_deg = round(worst_d, 3), round(worst_r, 3)
    if not proto.fail_fast and any(not v["held"] for v in res.per_direction.values()):
        # the control: the same hold with no push, from the settled grasp
        # (PostureResult.rest_drift_mm)
        _, drift, rot, ok = hold("rest", ref=T_grasp)
        res.rest_drift_mm, res.rest_rotation_deg = round(drift, 3), round(rot, 3)
        if not ok:
            res.reasons.append(f"{LOST_AT_REST}: with no push the object also moves "
                               f"{res.rest_drift_mm:.1f} mm, {res.rest_rotation_deg:.1f} deg "
                               f"in {proto.disturb_s:g} s")
    r.restore(base)   # leave the rollout at the grasped state (what a picture should show)


def _lift(r, body, squeeze, proto, res, powered=True) -> None:
    from dexgrasp.sim.pybullet_hand import palm_pose
    from dexgrasp.sim.rollout import Keyframe
    z0 = p.getBasePositionAndOrientation(body, physicsClientId=r.cid)[0][2]
    T = palm_pose(r.hand)
    T[2, 3] += proto.lift_m
    tr = r.run([Keyframe(squeeze, proto.lift_s, move_s=proto.lift_s, wrist=T, powered=powered,
                         label="lift"),
                Keyframe(squeeze, 0.5, powered=powered, label="hold")])
    z1 = p.getBasePositionAndOrientation(body, physicsClientId=r.cid)[0][2]
    res.lift_rise_mm = round((z1 - z0) * 1e3, 3)
    if tr.status != "ok" or z1 - z0 <= proto.min_rise_m:
        res.reasons.append(f"lift: object rose {res.lift_rise_mm:.1f} mm, need > "
                           f"{proto.min_rise_m * 1e3:.0f} mm")
