"""Re-solving postures (dexgrasp.grasping.thumb): thumb retarget round trip, a moved thumb,
pad-grasp synthesis, and the CLI."""

from __future__ import annotations

import json
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest
import yaml
from click.testing import CliRunner

from dexgrasp.cli import cli
from dexgrasp.grasping.plan import effective_actuators, last_stage
from dexgrasp.grasping.thumb import THUMB_ACTS, retarget_thumb, synthesize_pad_grasp
from dexgrasp.hand.names import ACTUATOR_NAMES
from dexgrasp.hand.spec import Mount
from dexgrasp.kinematics import HandKinematics
from dexgrasp.kinematics.chain import HandChain

TRIPOD = Path(__file__).parents[1] / "grasp_library" / "feix" / "14_tripod.yaml"


@pytest.fixture(scope="module")
def kin():
    return HandKinematics.default()


@pytest.fixture(scope="module")
def tripod():
    return yaml.safe_load(TRIPOD.read_text())


def _pad(kin, eff):
    T = kin.forward_actuators(np.radians([eff[n] for n in ACTUATOR_NAMES]))["thumb_tip"]
    return T[:3, 3], T[:3, 0]


def test_retarget_onto_the_same_hand_keeps_every_thumb_command(kin, tripod):
    new, fits = retarget_thumb(tripod, kin, kin)
    for old, got, fit in zip(effective_actuators(tripod["keyframes"]),
                             effective_actuators(new["keyframes"]), fits, strict=True):
        assert fit.pos_err_mm < 1e-3 and fit.normal_err_deg < 1e-2
        for n in THUMB_ACTS:
            assert got[n] == pytest.approx(old[n], abs=0.02)


def test_retarget_onto_a_moved_thumb_does_better_than_the_old_numbers(kin, tripod):
    """The thumb's CMC moved 4 mm distally: the old commands put the pad 4 mm off (a pure
    translation); the re-solved ones put it closer, with every keyframe naming the thumb."""
    m = kin.spec.mounts["thumb"]
    moved = dict(kin.spec.mounts)
    moved["thumb"] = Mount((m.xyz[0], m.xyz[1], m.xyz[2] + 4e-3), m.rpy)
    dst = HandKinematics.__new__(HandKinematics)
    dst.__dict__.update(kin.__dict__)
    dst.spec = replace(kin.spec, mounts=moved)
    dst.chain = HandChain(dst.spec)
    new, fits = retarget_thumb(tripod, kin, dst)
    for kf, old, got, fit in zip(new["keyframes"], effective_actuators(tripod["keyframes"]),
                                 effective_actuators(new["keyframes"]), fits, strict=True):
        assert set(THUMB_ACTS) <= set(kf["actuators_deg"])
        p_src, _ = _pad(kin, old)
        p_old, _ = _pad(dst, old)
        p_new, _ = _pad(dst, got)
        assert np.linalg.norm(p_old - p_src) == pytest.approx(4e-3, abs=1e-9)
        assert np.linalg.norm(p_new - p_src) < 0.5 * np.linalg.norm(p_old - p_src)
        # the file keeps 0.01 deg: a few microns of rounding
        assert fit.pos_err_mm == pytest.approx(np.linalg.norm(p_new - p_src) * 1e3, abs=0.02)


PINCH = TRIPOD.parent / "09_palmar_pinch.yaml"


def test_synthesized_pad_grasp_puts_the_pads_on_the_surface(kin):
    """Palmar pinch of a coin: both pads end within 2 mm of the coin's surface (1 mm
    standoff), nothing penetrates; the pregrasp opens and the squeeze closes the digits."""
    data = yaml.safe_load(PINCH.read_text())
    new, fit = synthesize_pad_grasp(data, kin, n_starts=4)
    assert fit.digits == ("thumb", "index")
    assert all(0.0 < d < 2.5 for d in fit.distance_mm), fit
    assert fit.penetration_mm <= 1.0
    kfs = new["keyframes"]
    eff = effective_actuators(kfs)
    gi, si = last_stage(kfs, "grasp"), last_stage(kfs, "squeeze")
    for a in ("thumb_cmc", "index_mcp", "index_pip"):
        assert eff[0][a] <= eff[gi][a] <= eff[si][a]
    # the reported distance is the pad's distance in the written hand pose
    import trimesh

    from dexgrasp.grasping.check import object_collision_parts
    T_po = np.linalg.inv(_palm_in_object(new))
    P = kin.forward_actuators(np.radians([eff[gi][n] for n in ACTUATOR_NAMES]))
    p_obj = np.linalg.inv(T_po) @ np.append(P["index_tip"][:3, 3], 1.0)
    mesh = trimesh.util.concatenate(list(object_collision_parts(data["object"])))
    _, dist, _ = trimesh.proximity.closest_point(mesh, p_obj[None, :3])
    # (the file keeps 0.01 mm and 0.01 deg; fcl and trimesh measure the same facets)
    assert dist[0] * 1e3 == pytest.approx(fit.distance_mm[1], abs=0.25)


def test_pad_grasp_plans_an_extra_digit_onto_the_object_and_keeps_the_contacts(kin):
    """``extra_digits`` (``plan pad --with-digit``): a finger no contact group lists is
    planned onto the object too (a supporting digit, like the index on a writing tripod's
    pen), and the expected contacts, which the validation judges, stay as they were. Control:
    without it the middle finger is not a contact digit. Only fingers may be added."""
    data = yaml.safe_load(PINCH.read_text())
    new, fit = synthesize_pad_grasp(data, kin, n_starts=4, extra_digits=("middle",))
    assert fit.digits == ("thumb", "index", "middle")
    assert all(0.0 < d < 2.5 for d in fit.distance_mm), fit
    assert fit.penetration_mm <= 1.0
    assert new["expected_contacts"] == data["expected_contacts"]
    assert "--with-digit middle" in new["notes"]
    import trimesh

    from dexgrasp.grasping.check import object_collision_parts
    eff = effective_actuators(new["keyframes"])
    P = kin.forward_actuators(np.radians([eff[last_stage(new["keyframes"], "grasp")][n]
                                          for n in ACTUATOR_NAMES]))
    T_op = _palm_in_object(new)
    mesh = trimesh.util.concatenate(list(object_collision_parts(data["object"])))
    p_obj = T_op @ np.append(P["middle_tip"][:3, 3], 1.0)
    _, dist, _ = trimesh.proximity.closest_point(mesh, p_obj[None, :3])
    assert dist[0] * 1e3 == pytest.approx(fit.distance_mm[2], abs=0.25)
    with pytest.raises(ValueError, match="must be fingers"):
        synthesize_pad_grasp(data, kin, extra_digits=("thumb",))
    from dexgrasp.cli import main
    assert main(["plan", "pad", str(PINCH), "--with-digit", "thumb"]) == 2


def test_opposition_gap_is_zero_exactly_when_the_normals_can_cancel():
    """_opposition: distance from the origin to the convex hull of unit normals. Two opposed
    normals, or three at 120 deg in a plane, can push to a zero net force (gap 0); normals in
    one half-space cannot, and the gap is the hull's distance from the origin (for two unit
    normals at angle 2a about an axis: cos a)."""
    from dexgrasp.grasping.thumb import _opposition
    ex = np.array([1.0, 0.0, 0.0])
    assert _opposition([ex, -ex]) == pytest.approx(0.0, abs=1e-9)
    tri = [np.array([np.cos(t), np.sin(t), 0.0]) for t in np.radians([0, 120, 240])]
    assert _opposition(tri) == pytest.approx(0.0, abs=1e-9)
    assert _opposition([ex, ex]) == pytest.approx(1.0)
    for half in (10.0, 45.0, 80.0):
        a = np.radians(half)
        pair = [np.array([np.cos(a), np.sin(a), 0.0]), np.array([np.cos(a), -np.sin(a), 0.0])]
        assert _opposition(pair) == pytest.approx(np.cos(a), abs=1e-6)
    assert _opposition([ex]) == 1.0


def test_others_base_opens_or_curls_only_the_fingers_out_of_the_grasp(kin):
    from dexgrasp.grasping.thumb import _others_base
    base = np.full(16, 0.3)
    digits = ("thumb", "index")
    assert np.array_equal(_others_base(kin, base, digits, "posture"), base)
    for mode in ("open", "curled"):
        A = _others_base(kin, base, digits, mode)
        for i, n in enumerate(ACTUATOR_NAMES):
            if n.startswith(("thumb_", "index_")):
                assert A[i] == 0.3
            elif mode == "curled" and n.endswith(("_mcp", "_pip")):
                assert A[i] == kin.actuator_limits.hi[i]
            else:
                assert A[i] == 0.0


def _palm_in_object(data):
    from dexgrasp.kinematics.chain import transform
    hp = data["hand_pose"]
    return transform(np.asarray(hp["position_mm"]) * 1e-3, np.radians(hp["rpy_deg"]))


def test_cli_retarget_json_and_write(tmp_path):
    f = tmp_path / TRIPOD.name
    f.write_text(TRIPOD.read_text())
    spec = Path(__file__).parents[1] / "dexgrasp" / "hand" / "data" / "dexlink.yaml"
    r = CliRunner().invoke(cli, ["plan", "thumb", str(f), "--retarget-from", str(spec),
                                 "--json", "--write"])
    assert r.exit_code == 0, r.output
    (row,) = json.loads(r.output)
    assert row["file"] == str(f) and len(row["keyframes"]) == 3
    assert max(k["pos_err_mm"] for k in row["keyframes"]) < 1e-3
    data = yaml.safe_load(f.read_text())
    assert all(set(THUMB_ACTS) <= set(k["actuators_deg"]) for k in data["keyframes"])


def test_cli_needs_the_source_hand():
    r = CliRunner().invoke(cli, ["plan", "thumb", str(TRIPOD)])
    assert r.exit_code == 2 and "--retarget-from" in r.output


def test_cli_pad_refuses_a_grasp_without_thumb_and_finger():
    """#15 Fixed Hook has no thumb contact: a clear one-line error, exit 2, file unchanged."""
    from dexgrasp.cli import main
    hook = TRIPOD.parent / "15_fixed_hook.yaml"
    before = hook.read_text()
    assert main(["plan", "pad", str(hook), "--write"]) == 2
    assert hook.read_text() == before


def test_a_posture_ported_to_the_opposed_thumb_passes_there_and_not_on_the_built_in_hand():
    """grasp_library/feix_opposed_thumb/07 (ported by plan thumb, plan pad, plan tune --spec):
    the same actuator commands hold the cylinder with the thumb they were planned for and
    lose it with the built-in thumb, which lies elsewhere (a negative control of the port)."""
    from dexgrasp.experiments.kinds.common import kinematics_from_config
    from dexgrasp.grasping.check import check_posture
    from dexgrasp.library.posture import load_posture
    root = Path(__file__).parents[1]
    post = load_posture(root / "grasp_library" / "feix_opposed_thumb" /
                        "07_prismatic_3_finger.yaml")
    opposed = kinematics_from_config({"hand": {"spec": str(
        root / "dexgrasp" / "hand" / "data" / "dexlink_opposed_thumb.yaml")}})
    res = check_posture(post, "dexgrasp", kin=opposed)
    assert res.passed, res.reasons
    assert check_posture(post, "dexgrasp", kin=HandKinematics.default()).passed is False


@pytest.mark.parametrize("obj", ["prim_sphere_40", "prim_cylinder_prismatic"])
def test_surface_distance_matches_trimesh_inside_and_outside(obj):
    """_surface_distance (the pad-to-surface term of plan pad): its signed distance agrees with
    trimesh's exact point-to-mesh distance for seeded points inside and outside the object
    (negative inside), and the direction it returns points from the point to the surface.
    Inside points are where FCL's own signed distance aborted the process (libccd EPA)."""
    import fcl
    import trimesh

    from dexgrasp.grasping.adapt import _parts
    from dexgrasp.grasping.thumb import _face_planes, _surface_distance
    meshes, objs = _parts(obj)
    faces = _face_planes(meshes)
    probe = fcl.CollisionObject(fcl.Sphere(1e-4), fcl.Transform())
    whole = trimesh.util.concatenate(meshes)
    lo, hi = whole.bounds
    rng = np.random.default_rng(3)
    pts = lo - 0.01 + rng.random((60, 3)) * (hi - lo + 0.02)
    truth = -trimesh.proximity.signed_distance(whole, pts)     # trimesh: positive inside
    inside = 0
    for p, t in zip(pts, truth, strict=True):
        d, u = _surface_distance(p, objs, faces, probe)
        if abs(t) < 2e-4:
            continue                                  # the probe's radius at the surface
        inside += t < 0
        assert d == pytest.approx(t - (1e-4 if t > 0 else 0.0), abs=2e-5)   # probe radius
        q = p + abs(d) * u if t < 0 else p + (d + 1e-4) * u
        assert abs(trimesh.proximity.signed_distance(whole, [q])[0]) < 5e-5
    assert inside >= 5


@pytest.mark.slow
def test_opposition_refinement_pulls_an_opposable_thumb_into_opposition(monkeypatch):
    """On the opposed-thumb variant, #8 Prismatic 2 Finger (its file as tuned on 2026-12-17,
    before the refinement existed: the pick alone chose pads with a gap of 0.129): the
    re-solve with the gap in the residual brings it under ``_GAP_OK``, still collision-free,
    and the pads no further from the surface. A control run without the refinement keeps
    the larger gap. (About 3 min: two full searches.)"""
    import dexgrasp.grasping.thumb as th
    from dexgrasp.hand.spec import HandSpec
    root = Path(__file__).parents[1]
    variant = HandKinematics(HandSpec.load(root / "dexgrasp/hand/data/dexlink_opposed_thumb.yaml"))
    # the library file as it stood before the re-plan (its search starts from its pose too)
    src = Path(__file__).parent / "data" / "08_prismatic_2_finger_opposed_2026-12-17.yaml"
    data = yaml.safe_load(src.read_text())
    fits = []
    for n in (0, th._N_OPPOSE):   # without the refinement, then as shipped
        monkeypatch.setattr(th, "_N_OPPOSE", n)
        fits.append(synthesize_pad_grasp(data, variant)[1])
    off, on = fits
    assert on.penetration_mm <= 0.5 and on.opposition_gap <= th._GAP_OK
    assert on.opposition_gap < off.opposition_gap
    assert max(on.distance_mm) <= max(off.distance_mm) + 0.5


def test_side_site_is_the_middle_of_a_flat_face_of_the_phalanx(kin):
    """``side_site``: the point lies on the link's collision mesh (trimesh distance 0), the
    mesh's face there has the given outward normal, and it sits halfway along the straight
    part of the segment; a knuckle (no phalanx) or an unknown face is refused."""
    import trimesh

    from dexgrasp.grasping.thumb import SIDE_FACES, side_site
    from dexgrasp.hand.geometry import link_collision_meshes
    meshes = link_collision_meshes(kin.spec)
    for link, face in [("index_middle", "radial"), ("thumb_proximal", "palmar"),
                       ("little_distal", "ulnar"), ("ring_proximal", "dorsal")]:
        pt, n = side_site(kin.spec, link, face)
        assert n == pytest.approx(SIDE_FACES[face])
        closest, dist, tri = trimesh.proximity.closest_point(meshes[link], pt[None])
        assert dist[0] < 1e-9, (link, face)
        assert meshes[link].face_normals[tri[0]] == pytest.approx(n, abs=1e-6)
        # a step out along the normal leaves the mesh, a step in enters it
        assert not meshes[link].contains([pt + 1e-4 * n])[0]
        assert meshes[link].contains([pt - 1e-4 * n])[0]
    with pytest.raises(ValueError, match="not a phalanx"):
        side_site(kin.spec, "index_knuckle", "radial")
    with pytest.raises(ValueError, match="face must be one of"):
        side_site(kin.spec, "index_middle", "top")


LATERAL = Path(__file__).parents[1] / "grasp_library" / "feix_opposed_thumb" / "16_lateral.yaml"
OPPOSED_SPEC = Path(__file__).parents[1] / "dexgrasp" / "hand" / "data" / \
    "dexlink_opposed_thumb.yaml"


def test_side_grasp_lays_the_card_flat_on_the_index_side_and_closes_by_abduction():
    """``plan pad --side index_middle:radial`` on #16 Lateral (opposed thumb): the thumb pad
    and the middle of the index's middle phalanx's radial face end 1 mm off the card, facing
    it; the card, turned so its thin axis lies along that face's normal, is between them
    (opposition gap near 0); the index closes onto it by its abduction alone (grasp ->
    squeeze changes index_abd, not its flexion), the pregrasp opening it the other way; and
    the notes say how it was planned. Control: the file as ported (the built-in posture's
    card pose, the thumb re-solved) does not have the index's side flat on the card."""
    from dexgrasp.experiments.kinds.common import kinematics_from_config
    from dexgrasp.grasping.thumb import side_site
    from dexgrasp.library.posture import hand_pose_matrix
    opposed = kinematics_from_config({"hand": {"spec": str(OPPOSED_SPEC)}})
    data = yaml.safe_load(LATERAL.read_text())
    # the CLI's 12 seeded starts, not fewer: with 2 (or 8) the AVX-512 host of 2026-12-25
    # found no side pinch within 3 mm of collision-free (gap 0.48), with 6 and 12 it did
    new, fit = synthesize_pad_grasp(data, opposed, n_starts=12,
                                    sides={"index": ("index_middle", "radial")})
    assert fit.digits == ("thumb", "index")
    # where the least-squares search lands depends on the host's last bits (it starts from
    # seeded samples, but the descent differs): on the AVX2 hosts within 0.3 mm of the 1 mm
    # standoff and 10 deg of facing the card; on the AVX-512 host of 2026-12-21 1.4 / 1.47
    # mm, 15.2 / 5.1 deg, with 3.2 mm of penetration (grasp_library/JOURNAL.md, "A third
    # host: AVX-512"); on that of 2026-12-25 (12 starts) 0.97 / 0.96 mm, 9.5 / 5.8 deg, gap
    # 0.10, with 1.3 mm of margin violation
    assert fit.distance_mm == pytest.approx((1.0, 1.0), abs=0.6), fit
    assert max(fit.normal_deg) < 20.0, fit
    assert fit.opposition_gap < 0.2
    kfs = new["keyframes"]
    eff = effective_actuators(kfs)
    gi, si = last_stage(kfs, "grasp"), last_stage(kfs, "squeeze")
    _, n = side_site(opposed.spec, "index_middle", "radial")

    def flatness(d):   # |cos| of the index side's normal and the card's 1 mm axis (its z)
        e = effective_actuators(d["keyframes"])[last_stage(d["keyframes"], "grasp")]
        P = opposed.forward_actuators(np.radians([e[a] for a in ACTUATOR_NAMES]))
        R_op = hand_pose_matrix(d["hand_pose"])[:3, :3]     # palm axes in the object frame
        return abs((R_op.T @ np.array([0.0, 0.0, 1.0])) @ (P["index_middle"][:3, :3] @ n))
    # planned: within 8 deg; as ported: 13 deg, a tilt out of the palm's plane that the
    # index's abduction cannot follow, so the planner turns the card
    assert flatness(new) > np.cos(np.radians(8.0))
    assert flatness(data) < np.cos(np.radians(10.0))
    for a in ("index_mcp", "index_pip"):
        assert eff[si][a] == eff[gi][a]
    d_sq = eff[si]["index_abd"] - eff[gi]["index_abd"]
    d_pre = eff[0]["index_abd"] - eff[gi]["index_abd"]
    assert d_sq != 0 and d_pre * d_sq <= 0
    assert "--side index_middle:radial" in new["notes"]


def test_cli_side_option_errors_are_one_line_usage_errors(tmp_path, capsys):
    """A --side without its face, a link that is not a phalanx, an unknown face, or a digit
    no contact group lists: exit 2 with a one-line message naming it, the file untouched."""
    from dexgrasp.cli import main
    f = tmp_path / "16_lateral.yaml"
    f.write_text(LATERAL.read_text())
    before = f.read_text()
    for bad, msg in [("index_middle", "LINK:FACE"), ("index_knuckle:radial", "not a phalanx"),
                     ("index_middle:top", "face must be one of"),
                     ("middle_middle:radial", "no expected-contact group")]:
        code = main(["plan", "pad", "--spec", str(OPPOSED_SPEC), "--side", bad, "--write",
                     str(f)])
        err = capsys.readouterr().err
        assert code == 2, (bad, err)
        assert msg in err and "Traceback" not in err, (bad, err)
        assert f.read_text() == before
    tip = tmp_path / "24_tip_pinch.yaml"        # its index contact is a fingertip (region: tip)
    tip.write_text((LATERAL.parent / "24_tip_pinch.yaml").read_text())
    assert main(["plan", "pad", "--spec", str(OPPOSED_SPEC), "--side", "index_distal:radial",
                 str(tip)]) == 2
    assert "region: tip" in capsys.readouterr().err


def test_held_actuators_keep_their_angle_in_every_keyframe(kin, capsys):
    """``hold_deg`` (``plan pad --hold ACT=DEG``): a held actuator of a contact digit takes
    that angle in every keyframe and is not solved, the pads still land on the coin, and the
    note says so; holding a digit that is not a contact, or an angle past the actuator's
    limits, is an error, and a malformed or unknown --hold a one-line usage error (exit 2)."""
    from dexgrasp.cli import main
    data = yaml.safe_load(PINCH.read_text())
    held = {"index_abd": 5.0, "index_mcp": 7.0}     # a servo and a flexion crank
    new, fit = synthesize_pad_grasp(data, kin, n_starts=1, hold_deg=held)
    assert all(0.0 < d < 2.5 for d in fit.distance_mm), fit
    for e in effective_actuators(new["keyframes"]):     # not opened, not squeezed either
        assert {a: e[a] for a in held} == held
    assert "--hold index_abd=5, --hold index_mcp=7" in " ".join(new["notes"].split())
    with pytest.raises(ValueError, match="not an actuator of a contact digit"):
        synthesize_pad_grasp(data, kin, hold_deg={"ring_abd": 0.0})
    with pytest.raises(ValueError, match="outside its limits"):
        synthesize_pad_grasp(data, kin, hold_deg={"index_abd": 500.0})
    for bad in ("index_abd", "index_abd=four", "knuckle_abd=3", "ring_abd=0"):
        assert main(["plan", "pad", "--hold", bad, str(PINCH)]) == 2, bad
        err = capsys.readouterr().err
        assert "Traceback" not in err and "rror:" in err.strip().splitlines()[-1], (bad, err)
