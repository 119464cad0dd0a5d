"""The fingertip contact region: a tip pinch (Feix #24) must touch with the fingertips, and a
pad pinch (#33's shape) must not pass for one."""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import yaml

from dexgrasp.hand.geometry import (
    TIP_REGION_ELEVATION_DEG,
    in_tip_region,
    link_collision_meshes,
    tip_dome,
)
from dexgrasp.hand.names import FINGERS
from dexgrasp.hand.spec import HandSpec
from dexgrasp.library.posture import ContactGroup, validate_file

ROOT = Path(__file__).parents[1]
VARIANT = ROOT / "dexgrasp" / "hand" / "data" / "dexlink_opposed_thumb.yaml"


@pytest.fixture(scope="module")
def spec():
    return HandSpec.default()


def _on_dome(spec, digit, elevation_deg):
    """The point (3,) [m, distal link frame] of ``digit``'s tip dome ``elevation_deg`` up from
    its palmar equator (0: the pad, 90: the digit's end), on its mid-plane, and the outward
    normal there."""
    c, rt = tip_dome(spec, digit)
    a = np.radians(elevation_deg)
    n = np.array([np.cos(a), 0.0, np.sin(a)])
    return c + rt * n, n


@pytest.mark.parametrize("digit", FINGERS)
def test_tip_dome_lies_on_the_distal_mesh_and_faces_out(spec, digit):
    """Over the dome's elevations the points of `tip_dome`'s sphere are on the distal
    phalanx's collision surface (to the icosphere's tessellation) and the sphere's normal is
    the outward surface normal there: a step along it leaves the solid, a step against it
    enters it."""
    import trimesh
    mesh = link_collision_meshes(spec)[f"{digit}_distal"]
    pq = trimesh.proximity.ProximityQuery(mesh)
    for el in np.linspace(0.0, 90.0, 10):
        p, n = _on_dome(spec, digit, el)
        assert abs(pq.signed_distance([p])[0]) < 0.1e-3, el        # on the surface
        assert pq.signed_distance([p + 0.5e-3 * n])[0] < 0 < pq.signed_distance([p - 0.5e-3 * n])[0]
        assert np.isclose(np.linalg.norm(n), 1.0)


@pytest.mark.parametrize("digit", FINGERS)
def test_tip_region_starts_30_deg_up_the_dome_and_excludes_the_pad(spec, digit):
    from dexgrasp.kinematics.chain import HandChain
    above = _on_dome(spec, digit, TIP_REGION_ELEVATION_DEG + 1.0)[0]
    below = _on_dome(spec, digit, TIP_REGION_ELEVATION_DEG - 1.0)[0]
    end = _on_dome(spec, digit, 90.0)[0]
    assert in_tip_region(spec, digit, above) and in_tip_region(spec, digit, end)
    assert not in_tip_region(spec, digit, below)
    # the pad frame the pad planner aims with ({digit}_tip) is not on the fingertip
    tip = next(t for t in HandChain(spec).tips if t.name == f"{digit}_tip")
    assert not in_tip_region(spec, digit, tip.origin[:3, 3])


def test_a_tip_group_counts_only_fingertip_contacts():
    g = ContactGroup(2, ("index_distal",), 1, region="tip")
    assert g.unmet({"index_distal"}, set()) is not None            # pressed with the pad only
    assert "with their fingertips" in g.unmet({"index_distal"}, set())
    assert g.unmet({"index_distal"}, {"index_distal"}) is None
    assert g.margin_n({"index_distal": 5.0}, {"index_distal": 0.3}) == pytest.approx(0.3)
    assert g.margin_n({"index_distal": 5.0}, {}) == 0.0
    anywhere = ContactGroup(2, ("index_distal",), 1)
    assert anywhere.unmet({"index_distal"}, set()) is None
    assert anywhere.margin_n({"index_distal": 5.0}, {}) == pytest.approx(5.0)


def test_a_tip_group_on_a_link_without_a_fingertip_is_an_input_error(tmp_path):
    src = (ROOT / "grasp_library" / "feix" / "24_tip_pinch.yaml").read_text()
    lines = src.splitlines()
    i = next(k for k, ln in enumerate(lines) if "links: [index_distal]" in ln)
    j = next(k for k, ln in enumerate(lines) if "links: [thumb_distal]" in ln)
    lines[i] = "  - {vf: 2, links: [index_middle], min: 1, min_digits: 1, region: tip}"
    lines[j] = "  - {vf: 1, links: [thumb_distal], min: 1, region: nail}"
    f = tmp_path / "24_tip_pinch.yaml"
    f.write_text("\n".join(lines) + "\n")
    errs = [str(e) for e in validate_file(f)]
    assert any(e.startswith(f"{f}:{i + 1}:") and "expected_contacts[1].links[0]" in e and
               "no fingertip" in e for e in errs), errs
    assert any(e.startswith(f"{f}:{j + 1}:") and "expected_contacts[0].region" in e
               for e in errs), errs


def test_the_pad_pinch_of_33_does_not_pass_as_a_tip_pinch(tmp_path, variant):
    """Negative control of the fingertip rule. The opposed-thumb library's #33 Inferior Pincer
    holds the 20 mm sphere between the thumb and index pads (it passes its own check, as
    `experiments/feix_opposed_thumb.yaml` reports). Asked for fingertip contacts, the same
    rollout fails on them, although both distal links press the sphere."""
    from dexgrasp.grasping.check import check_posture
    from dexgrasp.library.posture import load_posture
    data = yaml.safe_load((ROOT / "grasp_library" / "feix_opposed_thumb" /
                           "33_inferior_pincer.yaml").read_text())
    for g in data["expected_contacts"]:
        g["region"] = "tip"
    f = tmp_path / "33_inferior_pincer.yaml"
    f.write_text(yaml.safe_dump(data, sort_keys=False))
    res = check_posture(load_posture(f), kin=variant)
    assert not res.passed
    assert any("with their fingertips" in r for r in res.reasons), res.reasons
    assert res.contact_links.get("thumb_distal", 0) > 0.05 < res.contact_links.get(
        "index_distal", 0), res.contact_links
    assert not {"thumb_distal", "index_distal"} <= {
        k for k, v in res.tip_contact_links.items() if v > 0.05}, res.tip_contact_links


def _nearest_on_link(kin, data, stage, link):
    """At keyframe ``stage`` of raw posture ``data``: the signed distance [m] of ``link`` to
    the object (negative: inside it) and the link's vertex nearest the object, in the link's
    own frame (trimesh, independent of the planner's fcl model)."""
    import trimesh

    from dexgrasp.grasping.check import object_collision_parts
    from dexgrasp.grasping.plan import effective_actuators, last_stage
    from dexgrasp.hand.names import ACTUATOR_NAMES
    from dexgrasp.library.posture import hand_pose_matrix
    e = effective_actuators(data["keyframes"])[last_stage(data["keyframes"], stage)]
    P = kin.forward(kin.actuators_to_joints(np.radians([e[n] for n in ACTUATOR_NAMES]),
                                            check=False))
    T = hand_pose_matrix(data["hand_pose"]) @ P[link]           # link -> object frame
    v = np.asarray(link_collision_meshes(kin.spec)[link].vertices)
    v_obj = v @ T[:3, :3].T + T[:3, 3]
    inside = np.max([trimesh.proximity.signed_distance(m, v_obj)
                     for m in object_collision_parts(data["object"])], axis=0)
    k = int(np.argmax(inside))                   # trimesh: positive inside the object
    return -float(inside[k]), v[k]


@pytest.fixture(scope="module")
def variant():
    from dexgrasp.experiments.kinds.common import kinematics_from_config
    return kinematics_from_config({"hand": {"spec": str(VARIANT)}})


def test_plan_pad_puts_tip_groups_on_the_fingertips_and_squeezes_them_in(variant):
    """`plan pad` on a tip pinch (`region: tip`) of the 20 mm sphere: at the grasp keyframe
    the thumb's and index's distal links come nearest the sphere on their fingertips, about
    the standoff (1 mm, to 1.5 mm) off it, and the squeeze drives the pinch into the sphere
    without backing either tip off it (the closing follows each tip's Jacobian, not every
    joint alike; the thumb, which meets the sphere across its flexion plane, may only hold).
    Control: the same file without `region: tip` is planned on the pads, which are not the
    fingertips."""
    import copy

    from dexgrasp.grasping.thumb import synthesize_pad_grasp
    data = yaml.safe_load((ROOT / "grasp_library" / "feix_opposed_thumb" /
                           "24_tip_pinch.yaml").read_text())
    data["object"] = "prim_sphere_20"
    for g in data["expected_contacts"]:
        g["region"] = "tip"
    pad = copy.deepcopy(data)
    for g in pad["expected_contacts"]:
        g.pop("region")
    out, fit = synthesize_pad_grasp(data, variant, seed=0)
    assert fit.penetration_mm == 0
    closed = 0.0
    for d in ("thumb", "index"):
        dist, v = _nearest_on_link(variant, out, "grasp", f"{d}_distal")
        assert abs(dist - 1e-3) < 1.5e-3, (d, dist)           # the 1 mm standoff
        assert in_tip_region(variant.spec, d, v), (d, v)
        squeezed, _ = _nearest_on_link(variant, out, "squeeze", f"{d}_distal")
        assert squeezed < dist + 0.5e-3, (d, dist, squeezed)   # no tip backs off the sphere
        closed += dist - squeezed
    assert closed > 2e-3, closed          # and the squeeze drives the pinch into the sphere
    out_pad, _ = synthesize_pad_grasp(pad, variant, seed=0)
    on_tips = [in_tip_region(variant.spec, d, _nearest_on_link(variant, out_pad, "grasp",
                                                               f"{d}_distal")[1])
               for d in ("thumb", "index")]
    assert not all(on_tips), on_tips
