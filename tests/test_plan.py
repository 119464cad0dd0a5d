"""Grasp planning: posture edits of `dexgrasp plan tune`, adaptation to new objects, the daily
library's naming and contact rules (kinematic; no physics rollout here)."""

from __future__ import annotations

import dataclasses
import shutil
from pathlib import Path

import numpy as np
import pytest
import yaml
from hypothesis import given, settings
from hypothesis import strategies as st

from dexgrasp.grasping.adapt import adapt_posture, daily_assignments, support, write_adapted
from dexgrasp.grasping.plan import Candidate, apply_candidate, dump_posture_text, score
from dexgrasp.hand.names import ACTUATOR_NAMES
from dexgrasp.kinematics.chain import transform
from dexgrasp.library.posture import (
    ContactGroup,
    actuator_limits_deg,
    library_dir,
    load_posture,
    validate_file,
)

# #9 as it stood until 2026-12-18: passes `lenient`; its curled middle finger shoves the coin
SHOVING_PINCH = Path(__file__).parent / "data" / "palmar_pinch_2026-12-18" / "09_palmar_pinch.yaml"
LIB = library_dir()
FILES = sorted(LIB.glob("*.yaml"))
LARGE = LIB / "01_large_diameter.yaml"


def _write(tmp_path, data, name):
    path = tmp_path / name
    path.write_text(dump_posture_text(data))
    return path


@pytest.mark.parametrize("path", FILES[::4], ids=lambda p: p.stem)
def test_dump_round_trips_every_field(tmp_path, path):
    data = yaml.safe_load(path.read_text())
    again = yaml.safe_load(dump_posture_text(data))
    data["notes"] = " ".join(str(data.get("notes", "")).split())
    assert again == data
    assert validate_file(_write(tmp_path, data, path.name)) == []


def test_offset_moves_the_palm_in_its_own_frame(tmp_path):
    data = yaml.safe_load(LARGE.read_text())
    d = np.array([3.0, -5.0, 7.0])
    moved = load_posture(_write(tmp_path, apply_candidate(data, Candidate(offset_mm=tuple(d))),
                                LARGE.name))
    T0 = load_posture(LARGE).hand_pose_T_object_palm
    want = T0 @ transform(d * 1e-3)
    np.testing.assert_allclose(moved.hand_pose_T_object_palm, want, atol=2e-5)  # 0.01 mm


@pytest.mark.parametrize("sq", [0.0, 12.0, 40.0])
def test_squeeze_overdrive_follows_the_closing_directions_within_limits(tmp_path, sq):
    data = yaml.safe_load(LARGE.read_text())
    post0 = load_posture(LARGE)
    post = load_posture(_write(tmp_path, apply_candidate(data, Candidate(sq)), LARGE.name))
    g = np.degrees(post.keyframe("grasp").actuators)
    s = np.degrees(post.keyframe("squeeze").actuators)
    sign = np.sign(np.degrees(post0.keyframe("squeeze").actuators - post0.keyframe(
        "grasp").actuators))
    lim = actuator_limits_deg()
    for i, n in enumerate(ACTUATOR_NAMES):
        if sign[i]:
            want = np.clip(g[i] + sign[i] * sq, *lim[n])
            assert s[i] == pytest.approx(want, abs=0.01), n
    assert np.all(s >= [lim[n][0] - 1e-6 for n in ACTUATOR_NAMES])
    assert np.all(s <= [lim[n][1] + 1e-6 for n in ACTUATOR_NAMES])


def test_abduction_scale_and_thumb_shift(tmp_path):
    path = LIB / "14_tripod.yaml"
    data = yaml.safe_load(path.read_text())
    post0 = load_posture(path)
    post = load_posture(_write(tmp_path, apply_candidate(data, Candidate(
        abd_scale=0.0, thumb_abd_deg=10.0)), path.name))
    i_abd = [ACTUATOR_NAMES.index(f"{f}_abd") for f in ("index", "middle", "ring", "little")]
    t = ACTUATOR_NAMES.index("thumb_abd")
    for k0, k in zip(post0.keyframes, post.keyframes, strict=True):
        assert np.all(k.actuators[i_abd] == 0.0)
        assert np.degrees(k.actuators[t] - k0.actuators[t]) == pytest.approx(10.0, abs=0.01)


def test_score_orders_outcomes():
    from dexgrasp.grasping.check import PostureResult
    groups = (ContactGroup(1, ("thumb_distal",), 1), ContactGroup(2, ("index_distal",), 1))
    none = PostureResult("f", 1, "o", "dexgrasp", reasons=["VF1", "VF2"])
    touch = PostureResult("f", 1, "o", "dexgrasp", reasons=["disturbance +x"],
                          squeeze_contact_links={"thumb_distal": 2.0, "index_distal": 1.0},
                          contact_links={"thumb_distal": 2.0, "index_distal": 1.0})
    held = PostureResult("f", 1, "o", "dexgrasp", reasons=["disturbance -z"],
                         contact_links=touch.contact_links,
                         squeeze_contact_links=touch.squeeze_contact_links,
                         per_direction={d: {"held": True} for d in ("+x", "-x", "+y")})
    ok = PostureResult("f", 1, "o", "dexgrasp", passed=True, drift_mm=3.0, rotation_deg=2.0)
    s = [score(r, groups) for r in (none, touch, held, ok)]
    assert s == sorted(s) and len(set(s)) == 4
    # an approach that presses the fixed object costs, bounded, and a pass still beats any fail
    bumped = dataclasses.replace(ok, approach_contact_n=2000.0)
    assert score(held, groups) < score(bumped, groups) < score(ok, groups)
    assert score(ok, groups) - score(bumped, groups) == pytest.approx(100.0)
    assert score(dataclasses.replace(held, approach_contact_n=10.0), groups) == pytest.approx(
        score(held, groups) - 5.0)


def test_contact_group_needs_links_and_digits():
    g = ContactGroup(2, ("index_distal", "index_middle", "middle_distal"), 2, 2)
    assert g.unmet({"index_distal", "middle_distal"}) is None
    why = g.unmet({"index_distal", "index_middle"})        # two links, one digit
    assert why.startswith("VF2:") and "on 2 digit(s)" in why



_LINKS = ("index_distal", "index_middle", "middle_distal", "ring_proximal", "palm",
          "thumb_distal")


@settings(max_examples=300, deadline=None)
@given(forces=st.dictionaries(st.sampled_from(_LINKS),
                              st.floats(0.0, 5.0) | st.sampled_from([0.0, 1e-3, 2e-3])),
       links=st.lists(st.sampled_from(_LINKS), min_size=1, max_size=6, unique=True),
       need=st.integers(1, 4), digits=st.integers(0, 4),
       threshold=st.sampled_from([1e-3, 0.05, 1.0]))
def test_contact_margin_exceeds_the_threshold_exactly_when_the_group_is_met(
        forces, links, need, digits, threshold):
    """``ContactGroup.margin_n`` (the weakest contact a group depends on, reported as a
    check's ``contact_margin_n``) agrees with the contact rule at any threshold: the group is
    met by the links pressing above it exactly when the margin is above it."""
    g = ContactGroup(2, tuple(links), need, digits)
    touching = {ln for ln, f in forces.items() if f > threshold}
    assert (g.unmet(touching) is None) == (g.margin_n(forces) > threshold)


def test_contact_margin_is_the_weakest_needed_link():
    g = ContactGroup(2, ("index_distal", "index_middle", "middle_distal"), 2, 2)
    # two digits needed: the middle's 0.02 N is what the group hangs on, not the index's 3 N
    assert g.margin_n({"index_distal": 3.0, "index_middle": 1.0,
                       "middle_distal": 0.02}) == pytest.approx(0.02)
    assert g.margin_n({"index_distal": 3.0, "index_middle": 1.0}) == 0.0   # one digit only
    assert ContactGroup(1, ("palm",), 1).margin_n({"palm": 0.4}) == pytest.approx(0.4)

# ---- adaptation to other objects ---------------------------------------------------------------
def test_support_function_of_a_sphere_is_its_radius():
    from dexgrasp.grasping.adapt import _parts
    meshes, _ = _parts("prim_sphere_40")
    for d in np.eye(3):
        h = max(support(m, d) for m in meshes)
        assert h == pytest.approx(0.020, abs=0.5e-3)


def _box_part(lo_mm, hi_mm):
    import trimesh
    lo, hi = np.array(lo_mm) * 1e-3, np.array(hi_mm) * 1e-3
    return trimesh.creation.box(extents=hi - lo, transform=transform((lo + hi) / 2))


def test_near_extent_counts_only_what_the_hand_can_meet():
    """The palm frame parallel to the object's (normal +x), 50 mm on the object's -x side:
    a 32 mm bar across the palm (along y) reaches 16 mm towards it; a 130 mm block beyond
    the palm's side does not count, one over the palm does; with nothing in the footprint,
    the plain support."""
    from dexgrasp.grasping.adapt import near_extent
    box = (-0.043, 0.043, -0.005, 0.195)            # y_lo, y_hi, z_lo, z_hi [m]
    T = np.eye(4)
    T[:3, 3] = (-0.050, 0.0, -0.050)                # the bar 50 mm up the palm's z
    bar = _box_part((-16, -150, -16), (16, 150, 16))
    head_out = _box_part((-65, 120, -14), (65, 150, 14))     # palm y 120-150 mm
    head_in = _box_part((-65, 20, -14), (65, 40, 14))        # palm y 20-40 mm
    assert near_extent([bar], T, box) == pytest.approx(0.016, abs=1e-9)
    assert near_extent([bar, head_out], T, box) == pytest.approx(0.016, abs=1e-9)
    assert near_extent([bar, head_in], T, box) == pytest.approx(0.065, abs=1e-9)
    assert max(support(m, [-1, 0, 0]) for m in (bar, head_out)) == pytest.approx(0.065)
    far = T.copy()
    far[:3, 3] = (-0.050, -0.5, -0.050)             # palm 0.5 m along y: nothing in its prism
    assert near_extent([bar, head_out], far, box) == pytest.approx(0.065, abs=1e-9)


@settings(max_examples=25, deadline=None)
@given(st.floats(-np.pi, np.pi), st.floats(-0.03, 0.03), st.floats(-0.03, 0.03))
def test_near_extent_of_an_object_inside_the_footprint_is_its_support(yaw, dy, dz):
    """A sphere whose point nearest the palm lies inside the prism: clipping changes nothing
    (any turn of the palm about its normal, any shift across it within the footprint)."""
    from dexgrasp.grasping.adapt import _parts, near_extent
    meshes, _ = _parts("prim_sphere_40")
    box = (-0.043, 0.043, -0.005, 0.195)
    T = transform(rpy=(yaw, 0.0, 0.0))              # turned about the palm normal, +x
    T[:3, 3] = np.array([-0.05, 0.0, 0.0]) - T[:3, :3] @ np.array([0.0, dy, 0.09 + dz])
    h = near_extent(meshes, T, box)
    assert h == pytest.approx(max(support(m, -T[:3, 0]) for m in meshes), abs=1e-7)


def test_adapting_a_wrap_to_a_hammer_ignores_its_head():
    """#2 Small Diameter onto the hammer: the palm keeps the template's gap to the 32 mm handle
    (3.5 mm back from the 25 mm primitive's, (32 - 25) / 2), not to the 130 mm head beyond
    the palm's side, which had put it 52.5 mm back, out of the fingers' reach."""
    tpl = LIB / "02_small_diameter.yaml"
    post = load_posture(tpl)
    n = post.hand_pose_T_object_palm[:3, 0]
    data = adapt_posture(tpl, "hammer")
    assert "palm moved 3.5 mm along its normal" in data["notes"]
    moved = np.array(data["hand_pose"]["position_mm"]) * 1e-3 - \
        post.hand_pose_T_object_palm[:3, 3]
    if "backed off" not in data["notes"]:
        assert moved @ n == pytest.approx(-0.0035, abs=0.2e-3)


def test_adapting_to_the_template_object_keeps_the_pose():
    post = load_posture(LARGE)
    data = adapt_posture(LARGE, post.object)
    np.testing.assert_allclose(np.array(data["hand_pose"]["position_mm"]) * 1e-3,
                               post.hand_pose_T_object_palm[:3, 3], atol=1.5e-3)


def test_adapting_to_a_thinner_cylinder_moves_the_palm_in(tmp_path):
    post = load_posture(LARGE)
    n = post.hand_pose_T_object_palm[:3, 0]             # palm normal in the object frame
    data = adapt_posture(LARGE, "soda_can")             # 66 mm against the template's 75 mm
    moved = np.array(data["hand_pose"]["position_mm"]) * 1e-3 - \
        post.hand_pose_T_object_palm[:3, 3]
    if "backed off" not in data["notes"]:
        assert moved @ n == pytest.approx(0.0045, abs=0.6e-3)
    path = write_adapted(LARGE, "soda_can", tmp_path)
    assert path.name == "01_large_diameter__soda_can.yaml"
    assert load_posture(path).object == "soda_can"


def test_daily_file_name_must_name_its_object(tmp_path):
    path = write_adapted(LIB / "10_power_disk.yaml", "jar_lid", tmp_path)
    assert validate_file(path) == []
    wrong = tmp_path / "10_power_disk__bottle_cap.yaml"
    shutil.copy(path, wrong)
    (e,) = validate_file(wrong)
    assert e.field == "object" and "does not match the file name" in e.message


def test_every_daily_object_gets_a_listed_type():
    from dexgrasp.objects.catalog import load_catalog
    cat = load_catalog()
    pairs = daily_assignments()
    assert len(pairs) >= 46
    assert {o for o, _ in pairs} == {n for n, s in cat.items() if s.category == "daily"}
    for o, i in pairs:
        assert i == cat[o].feix[0]


DAILY = sorted((LIB.parent / "daily").glob("*.yaml"))
DAILY_OPPOSED = sorted((LIB.parent / "daily_opposed_thumb").glob("*.yaml"))


@pytest.mark.parametrize("path", DAILY + DAILY_OPPOSED,
                         ids=lambda p: f"{p.parent.name}/{p.stem}")
def test_every_daily_file_validates(path):
    assert validate_file(path) == []


@pytest.mark.parametrize("files", [DAILY, DAILY_OPPOSED], ids=["builtin", "opposed_thumb"])
def test_daily_library_covers_the_daily_objects(files):
    """One posture per daily object of the catalog, on each hand; every one of a grasp type
    its catalog entry lists, in a file named after that type."""
    from dexgrasp.library.feix import feix_grasp
    from dexgrasp.objects.catalog import load_catalog
    cat = load_catalog()
    daily = {n for n, s in cat.items() if s.category == "daily"}
    assert {p.stem.split("__")[1] for p in files} == daily
    for p in files:
        post = load_posture(p)
        assert post.feix.id in cat[post.object].feix, p.name
        assert p.stem.split("__")[0] == feix_grasp(post.feix.id).file_stem


def test_cli_adapt_writes_a_valid_file_and_rejects_unknown_objects(tmp_path, capsys):
    from dexgrasp.cli import main
    assert main(["plan", "adapt", "soda_can", "--type", "1", "--out-dir", str(tmp_path),
                 "--no-tune"]) == 0
    assert validate_file(tmp_path / "01_large_diameter__soda_can.yaml") == []
    assert main(["plan", "adapt", "soda_cann", "--type", "1", "--out-dir", str(tmp_path),
                 "--no-tune"]) == 2
    assert "soda_can" in capsys.readouterr().err


def test_cli_adapt_from_an_objects_posture_keeps_its_type_and_orientation(tmp_path, capsys):
    """``plan adapt OBJECT --from FILE``: any posture file is a template, here the soda can's
    #1 (a daily file, NN_name__soda_can.yaml). The result is named by its grasp type, not by
    the template's stem; the palm keeps the template's orientation in the object frame (step
    1), and adapting a file to its own object leaves the palm where it was (the gap change is
    h(-n) - h(-n) = 0). Usage errors exit 2: neither --type nor --from, or a --type that is
    not the file's."""
    from dexgrasp.cli import main
    from dexgrasp.library.posture import hand_pose_matrix
    root = Path(__file__).resolve().parents[1]
    src = root / "grasp_library" / "daily" / "01_large_diameter__soda_can.yaml"
    assert main(["plan", "adapt", "spray_can", "--from", str(src), "--out-dir", str(tmp_path),
                 "--no-tune"]) == 0
    out = tmp_path / "01_large_diameter__spray_can.yaml"
    assert validate_file(out) == [] and sorted(p.name for p in tmp_path.iterdir()) == [out.name]
    assert "# grasp_library/daily/01_large_diameter__soda_can.yaml." in out.read_text()
    T_src = hand_pose_matrix(yaml.safe_load(src.read_text())["hand_pose"])
    T_out = hand_pose_matrix(yaml.safe_load(out.read_text())["hand_pose"])
    assert np.allclose(T_out[:3, :3], T_src[:3, :3], atol=1e-3)
    assert main(["plan", "adapt", "soda_can", "--from", str(src), "--type", "large diameter",
                 "--out-dir", str(tmp_path / "same"), "--no-tune"]) == 0
    same = yaml.safe_load((tmp_path / "same" / "01_large_diameter__soda_can.yaml").read_text())
    assert np.allclose(hand_pose_matrix(same["hand_pose"])[:3, 3], T_src[:3, 3], atol=1e-4)
    capsys.readouterr()
    assert main(["plan", "adapt", "spray_can", "--out-dir", str(tmp_path), "--no-tune"]) == 2
    assert "--type" in capsys.readouterr().err
    assert main(["plan", "adapt", "spray_can", "--from", str(src), "--type", "2",
                 "--out-dir", str(tmp_path), "--no-tune"]) == 2
    err = capsys.readouterr().err
    assert "is Feix #1 Large Diameter, not #2 Small Diameter" in err and "Traceback" not in err


def test_adapting_for_another_hand_closes_its_digits_onto_the_object(tmp_path):
    """``plan adapt --spec``: the auto-grasp closes each digit until *that* hand's links touch
    (python-fcl, within touch_mm = 0.3 mm), and the file's header names its template."""
    from dexgrasp.cli import main
    from dexgrasp.collision.self_collision import HandCollision
    from dexgrasp.experiments.kinds.common import kinematics_from_config
    from dexgrasp.grasping.adapt import _DIGIT_ACTS, _link_distance, _parts
    from dexgrasp.grasping.plan import effective_actuators, last_stage
    root = Path(__file__).resolve().parents[1]
    spec = root / "dexgrasp" / "hand" / "data" / "dexlink_opposed_thumb.yaml"
    tpl = root / "grasp_library" / "feix_opposed_thumb" / "01_large_diameter.yaml"
    assert main(["plan", "adapt", "soda_can", "--type", "1", "--library", str(tpl.parent),
                 "--spec", str(spec), "--out-dir", str(tmp_path), "--no-tune"]) == 0
    path = tmp_path / "01_large_diameter__soda_can.yaml"
    assert validate_file(path) == []
    assert "grasp_library/feix_opposed_thumb/01_large_diameter.yaml" in path.read_text()
    assert "# Hand: dexgrasp/hand/data/dexlink_opposed_thumb.yaml" in path.read_text()
    assert "# Hand:" not in write_adapted(LARGE, "soda_can", tmp_path / "b").read_text()
    data = yaml.safe_load(path.read_text())
    kin = kinematics_from_config({"hand": {"spec": str(spec)}})
    hc = HandCollision(kin.spec)
    _, objs = _parts("soda_can")
    post = load_posture(path)
    a = effective_actuators(data["keyframes"])[last_stage(data["keyframes"], "grasp")]
    fk = kin.forward_actuators(np.radians([a[k] for k in ACTUATOR_NAMES]))
    closed = yaml.safe_load(data["notes"].split("per digit ")[1].split(" (1 =")[0])
    touched = [d for d, s in closed.items() if s < 1.8]
    assert touched and "thumb" in closed
    for d in touched:
        dist = min(_link_distance(hc, ln, post.hand_pose_T_object_palm @ fk[ln], objs)
                   for ln in hc.links if ln.startswith(d + "_"))
        assert dist <= 0.3e-3, (d, dist)
    assert set(closed) <= set(_DIGIT_ACTS)


def _stub_pad_planner(monkeypatch, fit_kw, calls):
    """``synthesize_pad_grasp`` replaced by a stub returning a marked copy and a PadFit."""
    import dexgrasp.grasping.thumb as thumb

    def stub(data, kin, hc=None, *, seed=0, **kw):
        calls.append(seed)
        new = dict(data, notes="PLANNED", hand_pose={"position_mm": [1.0, 2.0, 3.0],
                                                     "rpy_deg": [0.0, 0.0, 0.0]})
        return new, thumb.PadFit(("thumb", "index"), **fit_kw)
    monkeypatch.setattr(thumb, "synthesize_pad_grasp", stub)


PINCH = LIB / "09_palmar_pinch.yaml"


@pytest.mark.parametrize("fit_kw, used", [
    ({"distance_mm": (1.0, 1.2), "normal_deg": (10, 20), "penetration_mm": 0.0}, True),
    ({"distance_mm": (1.0, 1.2), "normal_deg": (10, 20), "penetration_mm": 1.5}, False),
    ({"distance_mm": (1.0, 3.5), "normal_deg": (10, 20), "penetration_mm": 0.0}, False),
], ids=["clear_and_on", "penetrating", "pad_off"])
def test_adapt_replans_pad_types_only_with_a_clear_pad_fit(monkeypatch, fit_kw, used):
    """Step 4 of dexgrasp.grasping.adapt: a pad-opposition type's adapted grasp is the pad
    planner's when no link penetrates more than 1 mm and every pad is within 3 mm of the
    surface; otherwise the template-path fit is kept and its notes say why."""
    from dexgrasp.grasping.adapt import PAD_MAX_DISTANCE_MM, PAD_MAX_PENETRATION_MM
    calls = []
    _stub_pad_planner(monkeypatch, fit_kw, calls)
    assert load_posture(PINCH).feix.opposition == "pad"
    data = adapt_posture(PINCH, "credit_card", seed=7)
    assert calls == [7]
    kept = ((fit_kw["penetration_mm"] <= PAD_MAX_PENETRATION_MM)
            and max(fit_kw["distance_mm"]) <= PAD_MAX_DISTANCE_MM)
    assert kept is used
    if used:
        assert data["hand_pose"]["position_mm"] == [1.0, 2.0, 3.0]
        assert data["notes"].endswith("Pad planner: PLANNED")
        assert "never touched" in data["notes"] or "closing fraction" in data["notes"]
    else:
        assert data["hand_pose"]["position_mm"] != [1.0, 2.0, 3.0]
        assert "pad planner's grasp (seed 7) was not used" in data["notes"]


def test_adapt_leaves_power_types_and_no_pad_to_the_template_path(monkeypatch):
    """The pad step runs for pad-opposition types by default, never for a palm type unless
    asked, and not at all with ``pad=False`` (the result is then the template-path fit)."""
    calls = []
    _stub_pad_planner(monkeypatch, {"distance_mm": (1.0, 1.0), "normal_deg": (0, 0),
                                    "penetration_mm": 0.0}, calls)
    assert load_posture(LARGE).feix.opposition == "palm"
    adapt_posture(LARGE, "soda_can")
    assert calls == []
    plain = adapt_posture(PINCH, "credit_card", pad=False)
    assert calls == [] and "pad planner" not in plain["notes"]
    adapt_posture(LARGE, "soda_can", pad=True)
    assert calls == [0]


def test_adapt_as_another_type_takes_that_types_contacts(tmp_path, capsys):
    """``plan adapt --type 20 --as-type 21``: #20 Writing Tripod's posture is only the start;
    the file is #21 Tripod Variation's (name, attributes, expected contacts), so the ring
    finger, a VF2 digit of #21 and not of #20, is one of the digits that close; the header
    and notes name both files. An unknown --as-type exits 2; a written type whose expected
    contacts are the template's is flagged on stderr, and only then."""
    from dexgrasp.cli import main
    assert main(["plan", "adapt", "prim_rod_pen", "--type", "20", "--as-type", "21",
                 "--no-pad", "--no-tune", "--out-dir", str(tmp_path)]) == 0
    path = tmp_path / "21_tripod_variation__prim_rod_pen.yaml"
    assert validate_file(path) == []
    typed = yaml.safe_load((LIB / "21_tripod_variation.yaml").read_text())
    data = yaml.safe_load(path.read_text())
    assert data["feix"] == typed["feix"]
    assert data["expected_contacts"] == typed["expected_contacts"]
    closed = yaml.safe_load(data["notes"].split("per digit ")[1].split(" (1 =")[0])
    assert "ring" in closed
    template = yaml.safe_load((LIB / "20_writing_tripod.yaml").read_text())
    assert not any(ln.startswith("ring_") for g in template["expected_contacts"]
                   for ln in g["links"])
    text = path.read_text()
    assert "grasp_library/feix/20_writing_tripod.yaml, as the grasp type of" in text
    assert "#20 Writing Tripod's posture as the starting shape" in data["notes"]
    assert "expect the same contacts" not in capsys.readouterr().err
    assert main(["plan", "adapt", "prim_rod_pen", "--type", "20", "--as-type", "99",
                 "--no-pad", "--no-tune", "--out-dir", str(tmp_path)]) == 2
    assert "99" in capsys.readouterr().err
    # #29 Stick and #32 Ventral expect the same links on the same stick: the user is told
    # that the validation cannot tell the written type from the start's shape
    assert main(["plan", "adapt", "prim_stick", "--type", "29", "--as-type", "32",
                 "--no-pad", "--no-tune", "--out-dir", str(tmp_path)]) == 0
    err = capsys.readouterr().err
    assert "#29 Stick and #32 Ventral expect the same contacts" in err


def test_adapt_as_another_type_runs_the_pad_step_by_that_type(monkeypatch):
    """Whether step 4 runs follows the written type's opposition, not the template's: a palm
    template written as a pad type is re-planned; a pad template written as a palm type is
    not."""
    calls = []
    _stub_pad_planner(monkeypatch, {"distance_mm": (1.0, 1.0), "normal_deg": (0, 0),
                                    "penetration_mm": 0.0}, calls)
    adapt_posture(LARGE, "soda_can", as_type=PINCH)
    assert calls == [0]
    adapt_posture(PINCH, "credit_card", as_type=LARGE)
    assert calls == [0]


def test_cli_tune_keeps_a_passing_file(tmp_path, capsys):
    """A posture that passes as it is ends the search at its first rollout and is not
    rewritten (one full-protocol rollout, ~20 s; #9 passes the ``lenient`` protocol)."""
    import json

    from dexgrasp.cli import main
    src = SHOVING_PINCH
    path = tmp_path / src.name
    shutil.copy(src, path)
    capsys.readouterr()
    assert main(["plan", "tune", str(path), "--budget", "3", "--write", "--json",
                 "--protocol", "lenient"]) == 0
    (row,) = json.loads(capsys.readouterr().out)
    assert row["passed"] and row["screened"] == 1 and row["written"] is None
    assert path.read_text() == src.read_text()


def test_reach_closes_the_named_digits_from_the_grasp_on_within_limits(tmp_path):
    path = LIB / "02_small_diameter.yaml"
    data = yaml.safe_load(path.read_text())
    post0 = load_posture(path)
    post = load_posture(_write(tmp_path, apply_candidate(data, Candidate(
        reach_deg=10.0, reach_digits=("ring", "thumb"))), path.name))
    lim = actuator_limits_deg()
    moved = ["ring_mcp", "ring_pip", "thumb_cmc", "thumb_mcp", "thumb_ip"]
    gi = [k.stage for k in post.keyframes].index("grasp")
    for j, (k0, k) in enumerate(zip(post0.keyframes, post.keyframes, strict=True)):
        d = np.degrees(k.actuators - k0.actuators)
        for i, n in enumerate(ACTUATOR_NAMES):
            if n in moved and j >= gi:
                want = min(np.degrees(k0.actuators[i]) + 10.0, lim[n][1])
                assert np.degrees(k.actuators[i]) == pytest.approx(want, abs=0.01), n
            else:
                assert d[i] == pytest.approx(0.0, abs=1e-9), (j, n)


def test_reach_closes_further_past_a_contact_relative_squeeze(tmp_path):
    """A short digit that also stalled (on a neighbour, say) closes ``reach_deg`` past its
    rebased targets: the contact-relative squeeze sets those outright and must not erase the
    reach (it did until 2026-12-18, so ``plan tune`` tried #22's ring at +8 and +16 deg and
    screened the same rollout three times)."""
    path = LIB / "02_small_diameter.yaml"
    data = yaml.safe_load(path.read_text())
    kf = data["keyframes"]
    from dexgrasp.grasping.plan import effective_actuators, last_stage
    sq = effective_actuators(kf)[last_stage(kf, "squeeze")]
    stall = (("ring_mcp", round(sq["ring_mcp"] - 20.0, 2)), ("index_mcp", sq["index_mcp"] - 5))
    lim = actuator_limits_deg()
    only = _write(tmp_path, apply_candidate(data, Candidate(
        stall_deg=stall, stall_squeeze_deg=10.0)), path.name)
    a = load_posture(only)
    both = apply_candidate(data, Candidate(stall_deg=stall, stall_squeeze_deg=10.0,
                                           reach_deg=8.0, reach_digits=("ring",)))
    b = load_posture(_write(tmp_path, both, path.name))
    gi = [k.stage for k in b.keyframes].index("grasp")
    for j in range(gi, len(b.keyframes)):
        before = dict(zip(ACTUATOR_NAMES, np.degrees(a.keyframes[j].actuators), strict=True))
        after = dict(zip(ACTUATOR_NAMES, np.degrees(b.keyframes[j].actuators), strict=True))
        for n in ACTUATOR_NAMES:
            v = after[n] - before[n]
            if n in ("ring_mcp", "ring_pip"):
                want = min(before[n] + 8.0, lim[n][1]) - before[n]
                assert v == pytest.approx(want, abs=0.01), (j, n)
                assert v > 0.0 or n == "ring_pip", (j, n)   # the PIP may sit at its limit
            else:
                assert v == pytest.approx(0.0, abs=1e-9), (j, n)


def test_short_digits_and_push_offset_read_the_screened_result():
    from types import SimpleNamespace

    from dexgrasp.grasping.check import PostureResult
    from dexgrasp.grasping.plan import _push_offset_mm, _short_digits
    path = LIB / "14_tripod.yaml"
    post = load_posture(path)
    res = PostureResult("f", 14, "o", "dexgrasp", reasons=["VF2"],
                        contact_links={"thumb_distal": 1.0, "index_distal": 2.0},
                        release_net_force_palm_n=[0.0, 6.0, -8.0], release_net_force_n=10.0)
    ev = SimpleNamespace(data=yaml.safe_load(path.read_text()), results={Candidate(): res},
                         groups=post.expected_contacts)
    assert _short_digits(ev, Candidate()) == ("middle",)   # VF2 needs index and middle
    np.testing.assert_allclose(_push_offset_mm(ev, Candidate()), [0.0, -1.8, 2.4])
    from dexgrasp.grasping.plan import _palm_short
    assert not _palm_short(ev, Candidate())               # #14 lists no palm
    tool = LIB / "05_light_tool.yaml"
    no_palm = PostureResult("f", 5, "o", "dexgrasp", reasons=["VF1"],
                            contact_links={"index_distal": 1.0})
    ev_tool = SimpleNamespace(data=yaml.safe_load(tool.read_text()),
                              results={Candidate(): no_palm},
                              groups=load_posture(tool).expected_contacts)
    assert _palm_short(ev_tool, Candidate())
    weak = PostureResult("f", 14, "o", "dexgrasp", reasons=["VF2"], release_net_force_n=1.0,
                         release_net_force_palm_n=[1.0, 0.0, 0.0])
    ev.results = {Candidate(): weak}
    assert _push_offset_mm(ev, Candidate()) is None       # below the 2 N threshold


@pytest.mark.parametrize("spec", [None, "opposed"])
def test_centring_puts_the_object_at_the_pads_of_the_hand_it_is_given(spec):
    """Candidate(centre=True) shifts the palm so the object's origin lands on the centroid of
    the contact digits' pads, computed with the hand passed in (the opposed-thumb file puts
    the thumb pad elsewhere, so the shift differs between the hands)."""
    from pathlib import Path

    from dexgrasp.experiments.kinds.common import kinematics_from_config
    from dexgrasp.grasping.plan import effective_actuators, last_stage
    path = None if spec is None else str(Path(__file__).parents[1] / "dexgrasp" / "hand" /
                                         "data" / "dexlink_opposed_thumb.yaml")
    kin = kinematics_from_config({"hand": {"spec": path}} if path else {})
    data = yaml.safe_load((LIB / "14_tripod.yaml").read_text())
    out = apply_candidate(data, Candidate(centre=True), kin)
    g = effective_actuators(out["keyframes"])[last_stage(out["keyframes"], "grasp")]
    fk = kin.forward_actuators(np.radians([g[n] for n in ACTUATOR_NAMES]))
    pads = np.mean([fk[f"{d}_tip"][:3, 3] for d in ("thumb", "index", "middle")], axis=0)
    hp = out["hand_pose"]
    T = transform(np.asarray(hp["position_mm"]) * 1e-3, np.radians(hp["rpy_deg"]))
    # the object's origin in the palm frame; positions are written to 0.01 mm
    assert np.linalg.norm(np.linalg.inv(T)[:3, 3] - pads) < 2e-5


def test_clear_candidate_is_the_cleared_approach_and_tune_notes_keep_it():
    """``Candidate(clear=True)`` applies `dexgrasp plan approach --retreat` first; a new tune
    note replaces an old one but keeps the approach sentence."""
    from dexgrasp.grasping.approach import clear_approach
    from dexgrasp.grasping.plan import _without_tune_note
    data = yaml.safe_load(SHOVING_PINCH.read_text())
    cleared, _ = clear_approach(data, retreat=True)
    assert apply_candidate(data, Candidate(clear=True)) == cleared
    assert "approach cleared" in Candidate(clear=True).label()
    notes = ("Pinch. Tuned by `dexgrasp plan tune` (protocol dexgrasp): squeeze 12 deg; "
             "full-protocol result FAIL: VF1: 0 of ['thumb_distal']. Approach cleared by "
             "`dexgrasp plan approach` (margin 2.5 mm): opened the pregrasp middle x0.27.")
    assert _without_tune_note(notes) == ("Pinch. Approach cleared by `dexgrasp plan approach` "
                                         "(margin 2.5 mm): opened the pregrasp middle x0.27.")
    assert _without_tune_note("Pinch. Tuned by `dexgrasp plan tune` (seed 1): x.") == "Pinch."
    # sentences after the tune note (another tool's, a user's) stay; a clipped reason's
    # ellipsis and the decimals inside the note do not end it early
    notes = ("Tripod. Tuned by `dexgrasp plan tune` (protocol dexgrasp, seed 0, 6 screened "
             "rollouts): squeeze 12 deg, offset (0.1, 1.9, 2.4) mm; full-protocol result FAIL: "
             "disturbance +x: drift 6.5 mm, rot 20.3 deg; object ...; 1 of 2 repeats with the "
             "palm shifted by N(0, 0.5 mm) per axis pass. Fragile: passes 1 of 4. Pregrasp "
             "cleared by `dexgrasp plan pregrasp` (clearance 0.5 mm): thumb_cmc 0 -> 6.36 deg. "
             "`library check`: PASS.")
    assert _without_tune_note(notes) == (
        "Tripod. Fragile: passes 1 of 4. Pregrasp cleared by `dexgrasp plan pregrasp` "
        "(clearance 0.5 mm): thumb_cmc 0 -> 6.36 deg. `library check`: PASS.")


def test_tune_notes_cut_long_reasons_at_a_word():
    from dexgrasp.grasping.plan import _clip
    text = "VF2: 4 of ['index_proximal', 'ring_distal'] touch the object (ring_proximal, " \
           "ring_distal; digits little, ring), need 4 link(s) on 4 digit(s)"
    assert _clip(text, 500) == text
    cut = _clip(text, 80)
    assert len(cut) <= 80 and cut.endswith(" ...")
    assert text.startswith(cut[:-4]) and text[len(cut) - 4] in " ,;("   # whole words only


def test_contact_relative_squeeze_rebases_only_the_stalled_actuators(tmp_path):
    """A digit that stalled on the object (measured angle short of its squeeze target by more
    than 1 deg) gets its grasp target at the stall angle and its squeeze that plus the set
    overdrive along its closing direction; an actuator that reached its target is untouched."""
    from types import SimpleNamespace

    from dexgrasp.grasping.check import PostureResult
    from dexgrasp.grasping.plan import _closing_dirs, _stalled, effective_actuators, last_stage
    path = LIB / "05_light_tool.yaml"
    data = yaml.safe_load(path.read_text())
    kf = data["keyframes"]
    sq = effective_actuators(kf)[last_stage(kf, "squeeze")]
    dirs = _closing_dirs(data)
    assert dirs["index_mcp"] == 1.0 and dirs["thumb_cmc"] == -1.0   # the file's closing signs
    at = dict(sq) | {"index_mcp": sq["index_mcp"] - 30.0,        # flexion stalled short
                     "thumb_cmc": sq["thumb_cmc"] + 12.0,        # closes downwards: short
                     "ring_pip": sq["ring_pip"] - 0.5}           # within 1 deg: reached
    res = PostureResult("f", 5, "o", "dexgrasp", reasons=["VF1"], squeeze_actuators_deg=at)
    ev = SimpleNamespace(data=data, results={Candidate(): res})
    stall = _stalled(ev, Candidate())
    assert dict(stall) == {"index_mcp": pytest.approx(sq["index_mcp"] - 30.0),
                           "thumb_cmc": pytest.approx(sq["thumb_cmc"] + 12.0)}
    out = apply_candidate(data, Candidate(stall_deg=stall, stall_squeeze_deg=10.0))
    post = load_posture(_write(tmp_path, out, path.name))   # validates: within limits
    post0 = load_posture(path)
    gi = [k.stage for k in post.keyframes].index("grasp")
    si = [k.stage for k in post.keyframes].index("squeeze")
    lim = actuator_limits_deg()
    for i, n in enumerate(ACTUATOR_NAMES):
        g = np.degrees(post.keyframes[gi].actuators[i])
        s = np.degrees(post.keyframes[si].actuators[i])
        if n in dict(stall):
            a = dict(stall)[n]
            assert g == pytest.approx(a, abs=0.01)
            assert s == pytest.approx(np.clip(a + 10.0 * dirs[n], *lim[n]), abs=0.01)
        else:
            for j in (gi, si):
                assert post.keyframes[j].actuators[i] == pytest.approx(
                    post0.keyframes[j].actuators[i], abs=1e-9), (j, n)
    assert "squeeze 10 deg past where thumb_cmc, index_mcp stalled" in \
        Candidate(stall_deg=stall, stall_squeeze_deg=10.0).label()
    # no stall data (a result from before the field, or no rollout): no candidate
    ev.results = {Candidate(): PostureResult("f", 5, "o", "dexgrasp")}
    assert _stalled(ev, Candidate()) == ()


@pytest.mark.slow
def test_contact_relative_squeeze_evens_the_squeeze_forces(tmp_path):
    """#18 Extension Type as it stood on 2026-12-17 (tests/data): its ring meets the plate
    early and presses it with ~29 N while index and middle press ~2.4 N, and the fixture
    carries a net ~34 N. Squeezing 10 deg past where each digit stalled (the candidate built
    from the file's own rollout, as ``plan tune`` builds it) brings the net force at release
    under half and the strongest digit's squeeze force under a quarter of what it was. (About
    4 min: two checks.)"""
    from types import SimpleNamespace

    from dexgrasp.grasping.check import check_posture
    from dexgrasp.grasping.plan import _stalled
    src = Path(__file__).parent / "data" / "18_extension_type_2026-12-17.yaml"
    data = yaml.safe_load(src.read_text())
    path = _write(tmp_path, data, "18_extension_type.yaml")
    before = check_posture(load_posture(path), "dexgrasp")
    stall = _stalled(SimpleNamespace(data=data, results={Candidate(): before}), Candidate())
    assert {n for n, _ in stall} >= {"index_mcp", "middle_mcp", "ring_pip"}
    out = apply_candidate(data, Candidate(stall_deg=stall, stall_squeeze_deg=10.0))
    after = check_posture(load_posture(_write(tmp_path, out, "18_extension_type.yaml")),
                          "dexgrasp")

    def digit_forces(res):
        f = {}
        for ln, v in res.squeeze_contact_links.items():
            if ln.split("_")[0] in ("index", "middle", "ring"):
                f[ln.split("_")[0]] = f.get(ln.split("_")[0], 0.0) + v
        return f

    fb, fa = digit_forces(before), digit_forces(after)
    assert max(fb.values()) > 8 * min(fb.values())          # the imbalance it starts from
    assert max(fa.values()) < 0.25 * max(fb.values())
    assert after.release_net_force_n < 0.5 * before.release_net_force_n


class _FakeResult:
    """Just what ``plan tune`` reads of a PostureResult (a stand-in for a rollout)."""

    def __init__(self, passed):
        self.passed, self.drift_mm, self.rotation_deg, self.epsilon = passed, 1.0, 1.0, 0.1
        self.approach_contact_n = self.hand_self_contact_n = 0.0
        self.per_direction, self.reasons = {}, ([] if passed else ["disturbance +x: slipped"])
        self.squeeze_contact_links, self.contact_links, self.tip_contact_links = {}, {}, {}
        self.squeeze_actuators_deg = self.release_net_force_n = None

    def to_dict(self):
        return {"passed": self.passed, "reasons": self.reasons, "drift_mm": self.drift_mm,
                "epsilon": self.epsilon}


@pytest.mark.parametrize("tolerant", [True, False])
def test_robust_tuning_counts_a_pass_only_if_the_shifted_repeats_pass(tmp_path, monkeypatch,
                                                                      tolerant):
    """With stand-in rollouts (no physics): a grasp that passes wherever the palm is passes
    ``--robust 2`` at the file itself (1 candidate, 2 repeats); one that passes only at its
    exact pose passes every candidate that keeps the palm, fails every shifted repeat, and so
    is no pass after the whole budget (repeats not counted in it). The repeats approach
    guarded (the default protocol's own rollouts do not). The shifts are seeded and the same
    for every candidate."""
    import dexgrasp.grasping.check as check
    from dexgrasp.grasping.plan import robust_shifts_mm, tune_posture

    path = tmp_path / LARGE.name
    shutil.copy(LARGE, path)
    p0 = load_posture(path).hand_pose_T_object_palm[:3, 3].copy()
    calls = []

    def fake(posture, protocol, kin=None):
        moved = np.linalg.norm(posture.hand_pose_T_object_palm[:3, 3] - p0) * 1e3
        calls.append((moved, protocol.approach_guard_n))
        return _FakeResult(tolerant or moved < 0.01)

    monkeypatch.setattr(check, "check_posture", fake)
    r = tune_posture(path, budget=4, robust_repeats=2, robust_noise_mm=0.5, seed=1)
    assert r.robust["repeats"] == 2 and r.robust["shifts_mm"] == [
        [round(v, 4) for v in d] for d in robust_shifts_mm(1, 2, 0.5)]
    screened = [t for t in r.trials if not t["full_protocol"] and t["palm_shift_mm"] is None]
    if tolerant:
        assert r.passed and r.robust["passed"] == 2 and len(screened) == 1 and len(calls) == 3
    else:
        assert not r.passed and r.robust["passed"] == 0
        assert len(screened) == 4                       # the budget, repeats not counted
    for t, (moved, guard) in zip(r.trials, calls, strict=True):
        shifted = t["palm_shift_mm"] is not None     # a repeat: moved, and approaching guarded
        assert (moved > 0.01 and guard is not None) if shifted else guard is None
    assert robust_shifts_mm(1, 2, 0.5) == robust_shifts_mm(1, 2, 0.5) != robust_shifts_mm(2, 2, 0.5)


def test_spread_turns_colliding_neighbours_apart_in_every_keyframe(tmp_path):
    """The index and middle pressing on each other: the index turns radially and the middle
    ulnarly by the same servo angle in every keyframe (a ring that no pair names stays), so
    the python-fcl gap between their proximal phalanges grows at the grasp."""
    from types import SimpleNamespace

    from dexgrasp.collision.self_collision import HandCollision
    from dexgrasp.grasping.check import PostureResult
    from dexgrasp.grasping.plan import _colliding_neighbours
    from dexgrasp.kinematics import HandKinematics
    path = LIB / "14_tripod.yaml"
    data = yaml.safe_load(path.read_text())
    res = PostureResult("f", 14, "o", "dexgrasp", reasons=["self-collision"],
                        self_collisions=[["middle_proximal", "index_proximal", 0.01],
                                         ["thumb_distal", "middle_distal", 0.02],   # not a pair
                                         ["index_distal", "ring_distal", 0.01]])    # not neighbours
    ev = SimpleNamespace(data=data, results={Candidate(): res})
    pairs = _colliding_neighbours(ev, Candidate())
    assert pairs == (("index", "middle"),)
    post0 = load_posture(path)
    post = load_posture(_write(tmp_path, apply_candidate(data, Candidate(
        spread_deg=4.0, spread_pairs=pairs)), path.name))
    kin = HandKinematics.default()
    hc = HandCollision(kin.spec)
    tip = {}
    for k0, k in zip(post0.keyframes, post.keyframes, strict=True):
        d = np.degrees(k.actuators - k0.actuators)
        moved = {n: round(float(v), 6) for n, v in zip(ACTUATOR_NAMES, d, strict=True) if v}
        assert set(moved) <= {"index_abd", "middle_abd"} and moved, moved
        for P, key in ((kin.forward(kin.actuators_to_joints(k0.actuators)), 0),
                       (kin.forward(kin.actuators_to_joints(k.actuators)), 1)):
            tip[key] = (P["index_tip"][1, 3], P["middle_tip"][1, 3],
                        hc.distance("index_proximal", P["index_proximal"], "middle_proximal",
                                    P["middle_proximal"]))
        assert tip[1][0] > tip[0][0] and tip[1][1] < tip[0][1]   # index radial, middle ulnar
        assert tip[1][2] > tip[0][2]
    lim = actuator_limits_deg()
    assert all(lim["index_abd"][0] <= np.degrees(k.actuators[ACTUATOR_NAMES.index(
        "index_abd")]) <= lim["index_abd"][1] for k in post.keyframes)
    assert "index-middle spread 4 deg apart" in Candidate(
        spread_deg=4.0, spread_pairs=pairs).label()
    # a passing result names no pairs
    assert _colliding_neighbours(SimpleNamespace(results={Candidate(): PostureResult(
        "f", 14, "o", "dexgrasp")}), Candidate()) == ()


@pytest.mark.slow
def test_adapting_a_pinch_to_a_card_on_the_opposed_thumb_holds_it(tmp_path):
    """End to end (about 2 min): `plan adapt credit_card --type 9` on the opposed-thumb
    variant. The template-path fit never touches the card (both digits' closing fraction
    1.8); the pad step re-plans it, and the result passes the default protocol without
    tuning (drift 2.9 mm on the AVX-512 host, 2026-12-21)."""
    from dexgrasp.cli import main
    from dexgrasp.experiments.kinds.common import kinematics_from_config
    from dexgrasp.grasping.check import check_posture
    root = Path(__file__).resolve().parents[1]
    spec = root / "dexgrasp" / "hand" / "data" / "dexlink_opposed_thumb.yaml"
    assert main(["plan", "adapt", "credit_card", "--type", "9", "--library",
                 str(root / "grasp_library" / "feix_opposed_thumb"), "--spec", str(spec),
                 "--out-dir", str(tmp_path), "--no-tune"]) == 0
    path = tmp_path / "09_palmar_pinch__credit_card.yaml"
    notes = yaml.safe_load(path.read_text())["notes"]
    assert "re-planned by the pad planner" in notes and "'index': 1.8" in notes
    res = check_posture(load_posture(path), "dexgrasp",
                        kin=kinematics_from_config({"hand": {"spec": str(spec)}}))
    assert res.passed, res.reasons


def _stub_search(monkeypatch, passing):
    """``search_daily_types`` with adapting, loading and checking stubbed: type N "passes"
    when N is in ``passing``; each candidate file holds its type id."""
    from types import SimpleNamespace

    import dexgrasp.grasping.adapt as adapt
    import dexgrasp.grasping.check as check
    import dexgrasp.library.posture as posture

    def write(template_path, obj, out_dir, **kw):
        Path(out_dir).mkdir(parents=True, exist_ok=True)
        path = Path(out_dir) / f"{Path(template_path).stem}__{obj}.yaml"
        path.write_text(str(real(template_path).feix.id))
        return path
    monkeypatch.setattr(adapt, "write_adapted", write)
    monkeypatch.setattr(adapt, "_note_search", lambda path, tried, protocol: path.write_text(
        f"{path.read_text()} {tried[-1]['feix_id']}"))   # the kept file is marked
    real = posture.load_posture

    def load(p):                       # the templates (find_posture) load for real
        text = Path(p).read_text()
        return SimpleNamespace(fid=int(text)) if text.isdigit() else real(p)
    monkeypatch.setattr(posture, "load_posture", load)
    monkeypatch.setattr(check, "check_posture", lambda post, proto, kin=None: SimpleNamespace(
        passed=post.fid in passing, drift_mm=1.0, reasons=[] if post.fid in passing
        else ["VF1: none"]))


@pytest.mark.parametrize("passing, kept, held", [
    ({14}, "14_tripod__marker.yaml", True),          # the second listed type holds it
    ({2, 14}, "02_small_diameter__marker.yaml", True),   # the first that passes wins
    (set(), "20_writing_tripod__marker.yaml", False),    # none: the old file stays
])
def test_daily_type_search_keeps_the_first_passing_type(monkeypatch, tmp_path, passing, kept,
                                                        held):
    """`plan daily --search`: the object's types are tried in order until one passes; the
    folder then holds that type's file only. When none passes, the object's existing file
    is left as it was (it may have been tuned), and the search stops at nothing."""
    from dexgrasp.grasping.adapt import search_daily_types
    _stub_search(monkeypatch, passing)
    old = tmp_path / "20_writing_tripod__marker.yaml"
    old.write_text("hand-tuned")
    r = search_daily_types("marker", [2, 14, 20], tmp_path)
    assert r["kept"] == kept and r["passed"] is held
    assert [t["feix_id"] for t in r["tried"]] == [2, 14, 20][:len(r["tried"])]
    assert [p.name for p in tmp_path.glob("*__marker.yaml")] == [kept]
    assert r["tried"][-1]["passed"] is held
    if held:                                   # the kept file's notes say it was chosen
        fid = r["tried"][-1]["feix_id"]
        assert (tmp_path / kept).read_text() == f"{fid} {fid}"
    else:
        assert old.read_text() == "hand-tuned" and len(r["tried"]) == 3


def test_daily_type_search_writes_the_first_type_for_a_new_object(monkeypatch, tmp_path):
    from dexgrasp.grasping.adapt import search_daily_types
    _stub_search(monkeypatch, set())
    r = search_daily_types("marker", [2, 14], tmp_path / "new")
    assert r["kept"] == "02_small_diameter__marker.yaml" and not r["passed"]
    assert (tmp_path / "new" / r["kept"]).read_text() == "2"


def test_cli_daily_search_reports_each_object_and_rejects_unknown_ones(monkeypatch, tmp_path,
                                                                        capsys):
    from dexgrasp.cli import main
    _stub_search(monkeypatch, {14})
    assert main(["plan", "daily", "--search", "--no-tune", "--only", "marker",
                 "--out-dir", str(tmp_path)]) == 0
    out = capsys.readouterr().out
    assert "PASS  marker: #2 FAIL (drift 1.0 mm), #14 PASS (drift 1.0 mm); kept " \
           "14_tripod__marker.yaml" in out and "1/1 objects held" in out
    assert main(["plan", "daily", "--search", "--only", "markr"]) == 2
    assert "unknown daily object 'markr'" in capsys.readouterr().err


def _fake_run(tmp_path, rows) -> Path:
    """A run directory whose trials.jsonl holds ``(file, object, feix_id, passed)`` rows."""
    import json
    run = tmp_path / "run"
    run.mkdir()
    (run / "trials.jsonl").write_text("".join(json.dumps(
        {"trial_id": Path(f).stem, "passed": ok, "metrics": {"file": str(f), "object": o,
                                                               "feix_id": i}}) + "\n"
        for f, o, i, ok in rows))
    return run


def test_transfer_templates_are_other_objects_passes_of_the_listed_types_nearest_first(
        tmp_path):
    """``plan daily --search --transfer-from RUN``: the candidates are the run's passing
    postures of the object's listed types on other objects, per type the nearest in size
    (sorted bounding-box extents, log ratio) first. The object's own trial, failed trials and
    other types are left out; a file recorded in another checkout is found by its path from
    grasp_library/."""
    from dexgrasp.grasping.adapt import _size_distance, transfer_templates
    lib = Path(__file__).resolve().parents[1] / "grasp_library" / "daily_opposed_thumb"
    f = {n: lib / n for n in ("14_tripod__egg.yaml", "14_tripod__golf_ball.yaml",
                              "14_tripod__ping_pong_ball.yaml", "09_palmar_pinch__die.yaml",
                              "14_tripod__lipstick.yaml", "11_power_sphere__apple.yaml")}
    elsewhere = Path("/elsewhere/checkout/grasp_library/daily_opposed_thumb")
    run = _fake_run(tmp_path, [
        (f["14_tripod__egg.yaml"], "egg", 14, True),
        (elsewhere / "14_tripod__golf_ball.yaml", "golf_ball", 14, True),
        (f["14_tripod__ping_pong_ball.yaml"], "ping_pong_ball", 14, False),   # failed
        (f["09_palmar_pinch__die.yaml"], "die", 9, True),
        (f["14_tripod__lipstick.yaml"], "lipstick", 14, True),               # itself
        (f["11_power_sphere__apple.yaml"], "apple", 11, True),               # not listed
        (elsewhere / "14_tripod__gone.yaml", "bottle_cap", 14, True),        # no such file
    ])
    got = transfer_templates("lipstick", (14, 21), run, top=5)
    assert [c["object"] for c in got] == sorted(
        ["egg", "golf_ball"], key=lambda o: _size_distance("lipstick", o))
    assert all(c["feix_id"] == 14 and c["file"].is_file() for c in got)
    assert got[[c["object"] for c in got].index("golf_ball")]["file"] == \
        f["14_tripod__golf_ball.yaml"]
    assert len(transfer_templates("lipstick", (14,), run, top=1)) == 1
    assert _size_distance("egg", "egg") == 0.0
    assert _size_distance("egg", "lipstick") == pytest.approx(_size_distance("lipstick", "egg"))


def test_daily_type_search_tries_transfers_after_the_library_kinematically(monkeypatch,
                                                                           tmp_path, capsys):
    """The library's templates first (their grasps fail here), then the transfers, each
    adapted without the pad planner; the first that passes is kept and its notes name
    the object its template held. On the CLI the line says "#14 from egg PASS"."""
    from types import SimpleNamespace

    import dexgrasp.grasping.adapt as adapt
    import dexgrasp.grasping.check as check
    import dexgrasp.library.posture as posture
    from dexgrasp.cli import main
    lib = Path(__file__).resolve().parents[1] / "grasp_library" / "daily_opposed_thumb"
    calls = []

    def write(template_path, obj, out_dir, **kw):
        transfer = "__" in Path(template_path).stem
        calls.append((Path(template_path).name, kw.get("pad")))
        Path(out_dir).mkdir(parents=True, exist_ok=True)
        path = Path(out_dir) / f"{Path(template_path).stem.split('__')[0]}__{obj}.yaml"
        path.write_text("T" if transfer else "L")
        return path
    monkeypatch.setattr(adapt, "write_adapted", write)
    monkeypatch.setattr(adapt, "_note_search", lambda path, tried, protocol: path.write_text(
        adapt.search_note(tried, protocol)))
    real = posture.load_posture
    monkeypatch.setattr(posture, "load_posture", lambda p: SimpleNamespace(
        kind=Path(p).read_text()) if Path(p).read_text() in "TL" else real(p))
    monkeypatch.setattr(check, "check_posture", lambda post, proto, kin=None: SimpleNamespace(
        passed=post.kind == "T", drift_mm=2.9, reasons=[]))
    run = _fake_run(tmp_path, [(lib / "14_tripod__egg.yaml", "egg", 14, True)])
    out = tmp_path / "lib"
    assert main(["plan", "daily", "--search", "--no-tune", "--only", "lipstick",
                 "--transfer-from", str(run), "--out-dir", str(out)]) == 0
    assert calls == [("14_tripod.yaml", None), ("21_tripod_variation.yaml", None),
                     ("14_tripod__egg.yaml", False)]
    line = capsys.readouterr().out
    assert "PASS  lipstick: #14 FAIL (drift 2.9 mm), #21 FAIL (drift 2.9 mm), #14 from egg " \
           "PASS (drift 2.9 mm); kept 14_tripod__lipstick.yaml" in line
    assert "#14 from egg passed (adapted from the posture that holds egg, kinematically)" in \
        (out / "14_tripod__lipstick.yaml").read_text()
    assert main(["plan", "daily", "--only", "lipstick", "--transfer-from", str(run)]) == 2
    assert "--transfer-from needs --search" in capsys.readouterr().err
    assert main(["plan", "daily", "--search", "--only", "lipstick", "--transfer-from",
                 str(tmp_path)]) == 2
    assert "holds no trials.jsonl" in capsys.readouterr().err


def test_the_eggs_tripod_carried_to_the_lipstick_holds_it(tmp_path):
    """End to end, the transfer `plan daily --search --transfer-from` found on the opposed
    thumb: the egg's #14 Tripod adapted kinematically (`plan adapt --from --no-pad`) to the
    lipstick passes the default protocol, while the library's #14 (pad re-planned) loses it
    (grasp_library/JOURNAL.md, "A grasp that holds one object, carried to another"). The
    lipstick's pass held under all six 1 mm palm shifts, so it is not a knife-edge here."""
    from dexgrasp.cli import main
    from dexgrasp.experiments.kinds.common import kinematics_from_config
    from dexgrasp.grasping.check import check_posture
    root = Path(__file__).resolve().parents[1]
    spec = root / "dexgrasp" / "hand" / "data" / "dexlink_opposed_thumb.yaml"
    src = root / "grasp_library" / "daily_opposed_thumb" / "14_tripod__egg.yaml"
    assert main(["plan", "adapt", "lipstick", "--from", str(src), "--spec", str(spec),
                 "--no-pad", "--no-tune", "--out-dir", str(tmp_path)]) == 0
    res = check_posture(load_posture(tmp_path / "14_tripod__lipstick.yaml"), "dexgrasp",
                        kin=kinematics_from_config({"hand": {"spec": str(spec)}}))
    assert res.passed, res.reasons
    assert res.drift_mm < 5.0


def test_search_note_names_the_types_that_failed_and_the_one_kept():
    from dexgrasp.grasping.adapt import search_note
    tried = [{"feix_id": 7, "passed": False, "drift_mm": 500.0},
             {"feix_id": 8, "passed": False, "drift_mm": None},
             {"feix_id": 9, "passed": True, "drift_mm": 1.09}]
    assert search_note(tried, "dexgrasp") == (
        "Chosen by `dexgrasp plan daily --search` (protocol dexgrasp): the object's listed "
        "types #7, #8 failed first; #9 passed (drift 1.1 mm).")
    assert search_note(tried[2:], "hard").endswith("(protocol hard): #9 passed (drift 1.1 mm).")
