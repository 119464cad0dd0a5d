"""Negative controls for the grasp validation protocol (each must fail, for the right reason)."""

from __future__ import annotations

import dataclasses
from pathlib import Path

import numpy as np
import pytest
import yaml

from dexgrasp.grasping.check import MOTOR_MODES, check_posture
from dexgrasp.grasping.protocol import DRIFT_REFERENCES, PROTOCOLS, RELEASES, get_protocol
from dexgrasp.hand.names import ACTUATOR_NAMES
from dexgrasp.library.posture import library_dir, load_posture

BASE = library_dir() / "01_large_diameter.yaml"
# #9 Palmar Pinch as it stood until 2026-12-18 (tests/data; the library's file has since been
# re-made without the shove). VF1 thumb_distal, VF2 index_distal. It passes the ``lenient``
# protocol (the default without the approach criterion): its curled middle finger presses
# the fixed coin with 190 N on the way in and holds it in the pinch, which the default
# protocol fails. The validator's other negative controls below are each checked against
# this lenient pass, so each changes one thing.
PINCH = Path(__file__).parent / "data" / "palmar_pinch_2026-12-18" / "09_palmar_pinch.yaml"


@pytest.fixture(scope="module")
def base():
    return load_posture(BASE)


@pytest.fixture(scope="module")
def pinch():
    return load_posture(PINCH)


@pytest.fixture(scope="module")
def pinch_result(pinch):
    """The positive control: the unmodified palmar pinch through the ``lenient`` protocol."""
    return check_posture(pinch, "lenient")


def _middle_does_the_index_work(src, folder):
    """Copy posture file ``src`` into ``folder``: the middle finger gets the index's targets in
    every keyframe, the index stays open (0), ``expected_contacts`` unchanged."""
    data = yaml.safe_load(src.read_text())
    for kf in data["keyframes"]:
        acts = kf["actuators_deg"]
        new = {k: v for k, v in acts.items() if not k.startswith(("index_", "middle_"))}
        new.update({"middle_" + k.removeprefix("index_"): v for k, v in acts.items()
                    if k.startswith("index_")})
        kf["actuators_deg"] = new
    out = folder / src.name  # same file name: it must agree with the feix block
    out.write_text(yaml.safe_dump(data, sort_keys=False))
    return out


def test_an_open_hand_fails_the_grasp_check(base):
    opened = dataclasses.replace(base, keyframes=tuple(
        dataclasses.replace(k, actuators=np.zeros(16)) for k in base.keyframes))
    res = check_posture(opened, "dexgrasp")
    assert not res.passed
    # nothing holds the released object: it is lost while settling, or the contacts are missing
    assert any(r.startswith(("VF", "settle", "disturbance")) for r in res.reasons), res.reasons


def test_screening_still_pushes_a_grasp_that_only_misses_a_contact(base):
    """The fail-fast screen of ``dexgrasp plan`` skips the disturbances once a grasp has
    failed, except when its only failure is an expected contact and the hand still touches
    the object: then the pushes run (to the first that fails), so a search can tell a grasp
    that holds from one that loses the object. #1 holds its cylinder; an extra contact group
    that cannot be met (two links of a one-link list) makes the contacts its only failure.
    An open hand, which touches nothing, is still cut short."""
    from dexgrasp.grasping.check import CONTACT_FORCE_N
    from dexgrasp.library.posture import ContactGroup
    screen = dataclasses.replace(get_protocol("dexgrasp"), fail_fast=True,
                                 directions=("-y", "+z"))
    unmeetable = ContactGroup(vf=9, links=("palm",), min=2)
    missing = dataclasses.replace(base, expected_contacts=base.expected_contacts + (unmeetable,))
    res = check_posture(missing, screen)
    assert not res.passed
    assert [r for r in res.reasons if not r.startswith("disturbance")] == [
        unmeetable.unmet(set(res.contact_links))], res.reasons
    assert any(f > CONTACT_FORCE_N for f in res.contact_links.values())
    assert set(res.per_direction) == {"-y", "+z"}
    assert res.contact_margin_n == 0.0   # the unmeetable group hangs on a link that is absent
    assert all(d["held"] for d in res.per_direction.values()), res.per_direction
    opened = dataclasses.replace(base, keyframes=tuple(
        dataclasses.replace(k, actuators=np.zeros(16)) for k in base.keyframes))
    res = check_posture(opened, screen)
    assert not res.passed and res.per_direction == {}, (res.reasons, res.per_direction)


def test_a_hand_pose_inside_the_object_is_caught(base):
    T = base.hand_pose_T_object_palm.copy()
    # drive the palm 30 mm into the object along the palm normal (+x palm)
    T[:3, 3] += T[:3, 0] * 0.030
    inside = dataclasses.replace(base, hand_pose_T_object_palm=T,
                                 approach_offset=np.zeros(3))
    res = check_posture(inside, "dexgrasp")
    assert not res.passed
    assert any(k in r for r in res.reasons for k in ("penetration", "rollout", "settle",
                                                    "disturbance")), res.reasons
    # the palm starts inside the fixed object: the approach criterion sees it press
    assert res.approach_contact_n is not None and res.approach_contact_n > 1.0
    assert "palm" in res.approach_contact_links
    assert any(r.startswith("approach presses the object") and "palm" in r
               for r in res.reasons), res.reasons


def _palm_in(posture, mm: float):
    """``posture`` with its palm pose moved ``mm`` palmar (palm +x): towards the object."""
    T = posture.hand_pose_T_object_palm.copy()
    T[:3, 3] += T[:3, 0] * mm * 1e-3
    return dataclasses.replace(posture, hand_pose_T_object_palm=T)


def test_a_guarded_approach_stops_a_palm_that_errs_into_the_object(base):
    """#1's palm lands 0.5 mm from the cylinder; 2 mm further in (an arm's error, as the
    palm noise of ``trials: 3`` makes), the default protocol's virtual arm drives it into the
    fixed object, which the approach criterion fails. Under ``guarded`` the arm stops on first
    contact, short of the planned pose by about the error, and the grasp holds from there."""
    err = _palm_in(base, 2.0)
    quick = dict(directions=("-y",))
    res = check_posture(err, dataclasses.replace(get_protocol("dexgrasp"), fail_fast=True))
    assert res.approach_contact_n > 100.0 and res.approach_stop_mm is None
    assert any(r.startswith("approach presses the object") for r in res.reasons)
    g = check_posture(err, dataclasses.replace(get_protocol("guarded"), **quick))
    assert g.approach_stop_mm is not None and 1.0 < g.approach_stop_mm < 3.0
    assert g.approach_contact_n <= 1.0 and g.passed, g.reasons
    # the nominal pose never touches on the way in: the guard does not trip, nothing changes
    n = check_posture(base, dataclasses.replace(get_protocol("guarded"), **quick))
    d = check_posture(base, dataclasses.replace(get_protocol("dexgrasp"), **quick))
    assert n.approach_stop_mm is None and n.passed
    assert (n.drift_mm, n.rotation_deg, n.contact_links) == (d.drift_mm, d.rotation_deg,
                                                             d.contact_links)


def test_protocol_presets_are_named_and_differ_from_the_default():
    assert set(PROTOCOLS) == {"dexgrasp", "dexgraspbench", "dexgraspnet2", "hard", "lenient",
                              "guarded", "gentle", "exact"}
    # ``exact`` is the default with the phalanges' 1 mm Bullet margin compensated, nothing else
    assert dataclasses.replace(get_protocol("exact"), name="dexgrasp",
                               description=get_protocol("dexgrasp").description,
                               world_overrides=()) == get_protocol("dexgrasp")
    # ``gentle`` is the default with a fixture that lets go gradually, nothing else
    assert dataclasses.replace(get_protocol("gentle"), name="dexgrasp",
                               description=get_protocol("dexgrasp").description,
                               release_ramp_s=0.0) == get_protocol("dexgrasp")
    assert get_protocol("gentle").release_ramp_s > 0
    with pytest.raises(ValueError, match="release_ramp_s"):   # a ramp needs a fixture to ramp
        dataclasses.replace(get_protocol("dexgraspbench"), release_ramp_s=0.5)
    assert dataclasses.replace(get_protocol("guarded"), name="dexgrasp",
                               description=get_protocol("dexgrasp").description,
                               approach_guard_n=None) == get_protocol("dexgrasp")
    assert get_protocol("guarded").approach_guard_n < get_protocol(
        "guarded").max_approach_contact_n
    # the approach may press the fixed object with at most 1 N, except where the object is
    # free (DexGraspBench: the physics judges) and in the pre-2026-12-17 ``lenient`` default
    assert get_protocol("dexgrasp").max_approach_contact_n == 1.0
    assert get_protocol("hard").max_approach_contact_n == 1.0
    assert get_protocol("dexgraspbench").max_approach_contact_n is None
    assert get_protocol("dexgraspnet2").max_approach_contact_n is None   # its hand is placed
    assert dataclasses.replace(get_protocol("lenient"), name="dexgrasp",
                               description=get_protocol("dexgrasp").description,
                               max_approach_contact_n=1.0) == get_protocol("dexgrasp")
    assert get_protocol("dexgraspbench").max_drift_mm == 50.0
    # DexGraspBench (fc_mocap.py): no fixture while the hand closes, drift from the start pose
    assert get_protocol("dexgraspbench").release == "start"
    assert get_protocol("dexgraspbench").drift_reference == "initial"
    assert (get_protocol("dexgrasp").release, get_protocol("dexgrasp").drift_reference) == (
        "settle", "grasped")
    assert all(p.release in RELEASES and p.drift_reference in DRIFT_REFERENCES
               for p in PROTOCOLS.values())
    with pytest.raises(ValueError, match="release 'later'"):
        dataclasses.replace(get_protocol("dexgrasp"), release="later")
    assert get_protocol("hard").world_overrides == (("friction", 0.4),)
    assert get_protocol("dexgraspnet2").lift_m == pytest.approx(0.20)
    from dexgrasp.errors import InputError
    with pytest.raises(InputError, match="unknown protocol"):
        get_protocol("nope")


def test_the_palmar_pinch_passes_as_the_positive_control(pinch_result):
    assert pinch_result.passed, pinch_result.reasons
    assert pinch_result.motors == "on"
    assert pinch_result.contact_links.get("index_distal", 0.0) > 0.0
    # the weakest expected contact: the lower of its thumb and index pads, above the threshold
    from dexgrasp.grasping.check import CONTACT_FORCE_N
    links = pinch_result.contact_links
    assert pinch_result.contact_margin_n == pytest.approx(
        min(links["thumb_distal"], links["index_distal"]), abs=1e-4)
    assert pinch_result.contact_margin_n > CONTACT_FORCE_N


def test_an_approach_that_shoves_the_object_fails_the_default_protocol(pinch, pinch_result):
    """Negative control of the approach criterion: the same rollout as the lenient pass (the
    protocols differ in nothing else), failed for the 190 N its middle finger puts on the coin
    while the palm moves in, and for nothing else."""
    res = check_posture(pinch, "dexgrasp")
    assert res.approach_contact_n == pytest.approx(pinch_result.approach_contact_n)
    assert res.approach_contact_n > 100.0
    assert not res.passed
    assert len(res.reasons) == 1 and res.reasons[0].startswith(
        "approach presses the object with"), res.reasons
    assert "middle_" in res.reasons[0]


def test_contacts_on_the_wrong_virtual_finger_fail_naming_it(pinch, pinch_result, tmp_path):
    """The palmar pinch with the middle finger doing the index's job (the index stays open,
    expected contacts still thumb_distal + index_distal) must fail naming VF2, while the
    unmodified file passes. The middle finger, beside the index, does not reach the coin, so the
    grasp is lost too (VF1, disturbances): VF2 is not the only reason. (A literal swap of the
    index_* and middle_* targets curls the index, like the original middle, into the coin and
    the rollout ends on "joint index_pip far past its limit", which names no virtual finger.)"""
    wrong = load_posture(_middle_does_the_index_work(PINCH, tmp_path))
    assert wrong.keyframes[-1].actuators[ACTUATOR_NAMES.index("index_pip")] == 0.0
    assert np.allclose(wrong.keyframes[-1].actuators[ACTUATOR_NAMES.index("middle_pip")],
                       pinch.keyframes[-1].actuators[ACTUATOR_NAMES.index("index_pip")])
    assert wrong.expected_contacts == pinch.expected_contacts
    res = check_posture(wrong, "lenient")
    assert pinch_result.passed, pinch_result.reasons        # the check discriminates
    assert not res.passed
    assert any(r.startswith("VF2:") and "index_distal" in r for r in res.reasons), res.reasons


def test_unknown_motor_mode_is_an_input_error(pinch):
    from dexgrasp.errors import InputError
    with pytest.raises(InputError, match="unknown motors mode"):
        check_posture(pinch, "dexgrasp", motors="sleepy")
    assert MOTOR_MODES == ("on", "off", "off-after-grasp")


def test_motors_off_from_the_start_fail_the_grasp_check(pinch):
    """Required negative control: unpowered from t = 0 (H-bridges at 0 V, servos unpowered)
    the fingers stay at the pregrasp pose, nothing touches the coin and it is lost."""
    res = check_posture(pinch, "lenient", motors="off")
    assert not res.passed and res.reasons
    assert res.motors == "off"
    assert res.max_current_a == 0.0
    assert any(r.startswith("VF2:") for r in res.reasons), res.reasons


def test_motors_off_after_the_grasp_lose_the_contacts(pinch_result, pinch):
    """What the physics gives when the supply is cut the instant the coin is released: the
    worm channels (PIP, thumb) self-lock and the joints do not move, but the model holds a
    *position* (rigid links, no compliance to store the squeeze), so the grip force is gone
    once the contacts' penetration is resolved: after the 0.3 s settle no expected link
    touches the coin and the m g disturbances carry it off. The powered grasp passes.

    Under ``dexgraspnet2`` (gravity, 20 cm lift) the unpowered hand lifts the 5.7 g coin too
    (0.05 N left on index_proximal and thumb_distal, the coin resting on the locked fingers):
    a lift does not tell a powered from an unpowered grasp of a light object, which is why the
    default protocol pushes with m g in six directions instead."""
    res = check_posture(pinch, "lenient", motors="off-after-grasp")
    assert pinch_result.passed, pinch_result.reasons
    assert not res.passed
    assert res.max_current_a == 0.0  # measured during the (unpowered) settle
    assert any(r.startswith("VF") for r in res.reasons), res.reasons
    assert any(r.startswith("disturbance") for r in res.reasons), res.reasons
    # the no-push control of the failed pushes: with nothing pressing it and gravity off the
    # coin floats where the grasp left it (0.3 mm on 2026-12-21; it may turn past 15 deg with
    # the spin the contacts left it), while the pushes carry it off; a passing check does not
    # run the control
    assert res.rest_drift_mm is not None and res.rest_drift_mm < 20.0, res.rest_drift_mm
    assert pinch_result.rest_drift_mm is None and pinch_result.rest_rotation_deg is None


def test_the_no_push_control_finds_a_pinch_that_squirts_the_object_out_at_rest():
    """A thumb-index pad pinch of an AA cell on the opposed-thumb hand (tests/data: what
    `dexgrasp plan adapt aa_battery --type 9 --library grasp_library/feix_opposed_thumb
    --spec dexgrasp/hand/data/dexlink_opposed_thumb.yaml --no-tune` planned on 2026-12-21).
    Both pads press the cell with ~8 N once settled, and every m g push loses it; but the
    0.23 N pushes are not the cause: the index sits at the edge of its workspace (index_mcp
    119.8 of 120 deg), the worm-geared thumb out-pushes it (at release 8 N against 3 N) and
    the cylinder squirts out between the pads about 0.1 s after the settle with no push at
    all (503 mm in 1.5 s on 2026-12-21). The check says so ("lost at rest", its own failure
    mode in the experiment summaries) beside the pushes' reasons."""
    from dexgrasp.experiments.kinds.common import kinematics_from_config
    from dexgrasp.experiments.kinds.grasp_set import failure_mode
    opposed = kinematics_from_config({"hand": {"spec": str(
        Path(__file__).parents[1] / "dexgrasp" / "hand" / "data" / "dexlink_opposed_thumb.yaml")}})
    f = (Path(__file__).parent / "data" / "aa_battery_squirts_2026-12-21" /
         "09_palmar_pinch__aa_battery.yaml")
    res = check_posture(load_posture(f), "dexgrasp", kin=opposed)
    assert not res.passed
    assert {"thumb_distal", "index_distal"} <= set(res.contact_links)   # held once settled
    assert any(r.startswith("disturbance") for r in res.reasons), res.reasons
    assert res.rest_drift_mm > 20.0, res.rest_drift_mm
    assert any(r.startswith("lost at rest") for r in res.reasons), res.reasons
    rec = {"trial_id": "aa", "status": "ok", "passed": False, "metrics": res.to_dict()}
    assert failure_mode(rec) == "lost at rest"


def test_lift_protocol_lifts_from_the_grasp_pose(pinch):
    """``dexgraspnet2``: the wrist ramps up 20 cm from where the palm is (a regression: the
    ramp once started from the approach pose, so every lift failed)."""
    res = check_posture(pinch, "dexgraspnet2")
    assert res.lift_rise_mm is not None and res.lift_rise_mm > 30.0, res.reasons
    assert res.passed, res.reasons


def test_net_force_at_release_is_the_sum_of_the_contact_forces(pinch_result):
    """The recorded net force is the vector the fixture carried when it let go; its norm is
    reported beside the palm-frame vector, and it is bounded by the summed contact forces
    (the squeeze forces of the same instant; friction adds at most mu times the normal)."""
    F = np.asarray(pinch_result.release_net_force_palm_n)
    assert F.shape == (3,) and np.all(np.isfinite(F))
    assert pinch_result.release_net_force_n == pytest.approx(np.linalg.norm(F), abs=1e-3)
    total = sum(pinch_result.squeeze_contact_links.values())
    assert pinch_result.release_net_force_n <= (1.0 + 0.8) * total + 1e-6
    # per digit, force and torque: the forces sum to the net force (the same contacts), and
    # only digits that touch appear
    Fd = pinch_result.release_digit_force_palm_n
    assert set(Fd) <= {"thumb", "index", "middle", "ring", "little", "palm"} and Fd
    np.testing.assert_allclose(np.sum([v for v in Fd.values()], axis=0), F, atol=2e-3)
    assert set(pinch_result.release_digit_torque_palm_nm) == set(Fd)


def test_closing_offset_is_judged_from_the_pose_before_the_grasp():
    """Under ``drift_reference: initial`` the settled grasp's own offset from the object's pose
    before the grasp is measured first: a 20 deg turn while closing is past DexGraspBench's
    15 deg (so every push would fail by it alone, and the reason says so), a 10 mm shift
    within its 50 mm is not."""
    from dexgrasp.grasping.check import MOVED_WHILE_CLOSING, closing_offset_reason
    from dexgrasp.kinematics.chain import transform
    proto = get_protocol("dexgraspbench")
    T_ref = transform([0.01, 0.02, 0.03])
    assert closing_offset_reason(T_ref, T_ref, proto) == (0.0, 0.0, None)
    a = np.radians(20.0)
    turned = T_ref.copy()
    turned[:3, :3] = np.array([[np.cos(a), -np.sin(a), 0], [np.sin(a), np.cos(a), 0],
                               [0, 0, 1]]) @ T_ref[:3, :3]
    d, rot, why = closing_offset_reason(T_ref, turned, proto)
    assert d == pytest.approx(0.0, abs=1e-9) and rot == pytest.approx(20.0, abs=1e-6)
    assert why.startswith(MOVED_WHILE_CLOSING) and "20.0 deg" in why
    shifted = T_ref.copy()
    shifted[:3, 3] += [0.0, 0.0, 0.010]
    d, rot, why = closing_offset_reason(T_ref, shifted, proto)
    assert d == pytest.approx(10.0) and why is None


def test_dexgraspbench_closes_on_a_free_object(base):
    """Under ``dexgraspbench`` nothing holds the cylinder while the hand closes (no fixture, so
    no net force at release is recorded) and drift is measured from its pose before the grasp.
    The large-diameter wrap holds it (one push, +z, to keep the suite short): the positive
    control of the preset."""
    proto = dataclasses.replace(get_protocol("dexgraspbench"), directions=("+z",))
    res = check_posture(base, proto)
    assert res.release_net_force_n is None and res.release_net_force_palm_n is None
    assert res.passed, res.reasons
    # the closing moved the free cylinder, and by less than the limits
    assert res.closing_shift_mm is not None and res.closing_shift_mm < proto.max_drift_mm
    assert res.closing_rotation_deg < proto.max_rotation_deg
    assert set(res.per_direction) == {"+z"}
    assert res.approach_contact_n is not None


def test_gentle_release_lets_the_fixture_go_gradually(base):
    """``gentle``: the fixture's force limit ramps to 0 over ``release_ramp_s`` while the
    digits hold the squeeze. The large-diameter wrap holds the cylinder through it and under
    the push (one push, +z, to keep the suite short), the release moves it a few mm at most,
    and the check records the digits' forces at the start of the ramp. Whether the palm still
    touches the cylinder afterwards is the chaotic part and not asserted: on the AVX2 hosts it
    did (a full pass), on the AVX-512 host of 2026-12-21 the cylinder settled 6.1 mm off the
    palm, held by the four fingertips against the thumb (only the contact rule failed)."""
    proto = dataclasses.replace(get_protocol("gentle"), directions=("+z",))
    res = check_posture(base, proto)
    assert res.per_direction["+z"]["held"], res.per_direction
    assert res.per_direction["+z"]["drift_mm"] < 5.0, res.per_direction
    assert not [r for r in res.reasons if not r.startswith("VF1:")], res.reasons
    assert res.release_shift_mm is not None and res.release_shift_mm < 10.0
    assert "palm" in res.release_digit_force_palm_n


def test_a_lost_object_is_pictured_before_release(pinch):
    """``keep_open`` leaves a snapshot of the end of the squeeze on the rollout; the grasp_set
    picture restores it when the object ended far from the hand, so a failed tile shows the
    attempt, not an empty hand."""
    import pybullet as p

    from dexgrasp.experiments.kinds.grasp_set import _object_lost
    from dexgrasp.grasping.check import OBJECT_HEIGHT_M
    res, r = check_posture(pinch, "lenient", keep_open=True)
    try:
        body = r.objects[pinch.object]
        assert r.grasp_snapshot is not None
        assert not _object_lost(r, pinch)           # the pinch holds the coin
        p.resetBasePositionAndOrientation(body, [0.0, 0.0, OBJECT_HEIGHT_M + 1.0], [0, 0, 0, 1],
                                          physicsClientId=r.cid)
        assert _object_lost(r, pinch)
        r.restore(r.grasp_snapshot)
        pos = np.asarray(p.getBasePositionAndOrientation(body, physicsClientId=r.cid)[0])
        assert np.linalg.norm(pos - [0.0, 0.0, OBJECT_HEIGHT_M]) < 1e-3   # held by the fixture
        assert not _object_lost(r, pinch)
    finally:
        r.close()


def test_release_shift_tells_a_staged_pinch_from_one_the_object_falls_into():
    """Two palmar pinches of the coin that both squeeze it between the thumb and index pads. The
    jammed one (tests/data, a full-protocol pass of 2026-12-18 on that day's machine) curls its
    middle finger into the fixed coin during the grasp stage; when the fixture lets go the coin
    jumps (>10 mm): into the pinch on that machine, out of the hand on a CPU whose numpy
    rounds a few last bits differently (2026-12-20), so where it lands is not asserted. The
    library's file places the coin where that pinch holds it and keeps the middle finger away:
    the coin stays where the squeeze left it (<3 mm) and on the pads. The shift is the object's
    displacement in the palm frame from release to the end of the settle."""
    jammed = Path(__file__).parent / "data" / "palmar_pinch_jammed_2026-12-18" / PINCH.name
    a = check_posture(load_posture(jammed), "dexgrasp")
    b = check_posture(load_posture(library_dir() / PINCH.name), "dexgrasp")
    for res in (a, b):
        assert {"thumb_distal", "index_distal"} <= set(res.squeeze_contact_links)
        assert res.release_rotation_deg is not None and res.release_rotation_deg >= 0.0
        # the per-pair breakdown is the same PyBullet contacts, each reported once
        pairs = res.hand_self_contact_pairs_n
        assert sum(pairs.values()) == pytest.approx(res.hand_self_contact_n,
                                                    abs=1e-3 * (1 + len(pairs)))
        assert all(k.split("/") == sorted(k.split("/")) for k in pairs)
        assert list(pairs.values()) == sorted(pairs.values(), reverse=True)
    assert a.hand_self_contact_n > 0.0 or b.hand_self_contact_n > 0.0
    assert {"thumb_distal", "index_distal"} <= set(b.contact_links)
    assert a.squeeze_contact_links.get("middle_middle", 0.0) > 5.0   # jammed on the coin
    assert "middle_middle" not in b.squeeze_contact_links
    assert a.release_shift_mm > 10.0 > 3.0 > b.release_shift_mm


def test_library_check_says_what_the_no_push_control_found(monkeypatch):
    """``library check`` prints the no-push control's result under a failed push test: a
    "lost at rest" reason when the grasp lets go with no push, else a line saying the object
    stayed put and the pushes lost it; nothing when the control did not run."""
    from types import SimpleNamespace

    from click.testing import CliRunner

    import dexgrasp.grasping.check as check
    from dexgrasp.cli import cli
    from dexgrasp.grasping.check import PostureResult
    held = PostureResult("f", 9, "coin_us_quarter", "dexgrasp", passed=False,
                         reasons=["disturbance -y: object coin_us_quarter flung away"],
                         rest_drift_mm=0.3, rest_rotation_deg=9.2)
    lost = dataclasses.replace(held, reasons=held.reasons + [
        "lost at rest: with no push the object also moves 503.4 mm, 29.9 deg in 1.5 s"],
        rest_drift_mm=503.4, rest_rotation_deg=29.9)
    none = dataclasses.replace(held, rest_drift_mm=None, rest_rotation_deg=None)
    # under dexgraspbench: the closing's offset, not the pushes, fails a grasp held at rest
    moved = dataclasses.replace(held, protocol="dexgraspbench", reasons=[
        "moved while closing: the closing hand moved the free object 18.1 mm, 20.9 deg from "
        "its pose before the grasp (limits 50 mm, 15 deg), so every push is judged from there",
        "disturbance +x: drift 19.3 mm, rot 20.7 deg"], rest_drift_mm=1.6,
        rest_rotation_deg=3.4)
    f = str(library_dir() / "09_palmar_pinch.yaml")
    for res, want, unwanted in ((held, "no-push control: held within 0.3 mm, 9.2 deg of the "
                                 "settled grasp (the pushes lost it)", "lost at rest"),
                                (lost, "lost at rest: with no push", "no-push"),
                                (none, "flung away", "no-push"),
                                (moved, "held within 1.6 mm, 3.4 deg of the settled grasp (the "
                                 "offset the closing made fails it)", "pushes lost")):
        monkeypatch.setattr(check, "check_posture", lambda *a, res=res, **kw: (
            res, SimpleNamespace(close=lambda: None)))
        out = CliRunner().invoke(cli, ["library", "check", f])
        assert out.exit_code == 1, out.output
        assert want in out.output and unwanted not in out.output, out.output


def test_library_check_names_the_digits_that_pushed_the_object_at_release():
    """A failing ``library check`` line names what the fixture held the object against when it
    let go, strongest digit first, so that two digits pushing the same way (no opposition)
    show; nothing below 2 N, and nothing for a digit that did not push."""
    from dexgrasp.cli_grasp import _release_push_line
    from dexgrasp.grasping.check import PostureResult
    res = PostureResult("f", 21, "o", "dexgrasp", release_net_force_n=31.1,
                        release_digit_force_palm_n={"middle": [3.4, -3.6, -0.1],
                                                    "ring": [5.8, -12.2, -10.3],
                                                    "thumb": [6.3, -8.5, -1.3],
                                                    "palm": [0.0, 0.0, 0.0]})
    line = _release_push_line(res)
    assert line.startswith("at release the hand pushed the object with 31.1 N")
    assert line.index("ring (5.8, -12.2, -10.3)") < line.index("thumb") < line.index("middle")
    assert "palm (" not in line
    assert _release_push_line(dataclasses.replace(res, release_net_force_n=1.5)) is None
    assert _release_push_line(dataclasses.replace(res, release_net_force_n=None)) is None


def test_library_check_names_the_links_that_press_each_other():
    """A failing ``library check`` names the hand's own links that press each other at the
    squeeze, strongest pair first, three at most; nothing under 10 N in all."""
    from dexgrasp.cli_grasp import _self_press_line
    from dexgrasp.grasping.check import PostureResult
    pairs = {"middle_proximal/ring_proximal": 61.2, "index_proximal/middle_proximal": 44.3,
             "little_proximal/ring_proximal": 20.4, "index_distal/middle_distal": 0.5}
    res = PostureResult("f", 6, "o", "dexgrasp", hand_self_contact_pairs_n=pairs)
    line = _self_press_line(res)
    assert line.startswith("at the squeeze the hand's links press each other with 126.4 N")
    assert line.index("middle_proximal-ring_proximal 61.2 N") < line.index("index_proximal")
    assert line.endswith("and 1 more")
    assert _self_press_line(dataclasses.replace(
        res, hand_self_contact_pairs_n={"index_proximal/middle_proximal": 9.9})) is None
    assert _self_press_line(dataclasses.replace(res, hand_self_contact_pairs_n={})) is None


def test_a_rollout_that_fails_before_its_first_record_is_a_failed_check_not_a_crash():
    """A rollout that stops at its very first step (a physics blow-up or a flung object before
    anything is recorded) returns a trace with no samples; the approach record then has
    nothing to read and leaves the approach force unset (the check fails on the trace's
    reason) instead of raising on the empty arrays (it did: a ValueError traceback from
    ``library check``)."""
    from types import SimpleNamespace

    from dexgrasp.grasping.check import PostureResult, _record_approach
    from dexgrasp.sim.rollout import Trace
    res = PostureResult("x.yaml", 16, "prim_card", "dexgrasp")
    tr = Trace(channels={"t": np.zeros(0), "link_force_n": np.zeros(0)}, status="failed",
               reason="physics blow-up: non-finite joint state")
    _record_approach(res, SimpleNamespace(wrist_stopped_t=None, link_order=[]), tr, 0.6)
    assert res.approach_contact_n is None and res.approach_contact_links == []


def test_keyframe_self_collisions_list_what_the_posture_commands_not_the_squeeze(tmp_path):
    """Opposed #9 as shipped until 2026-12-21 (before `plan pregrasp` turned its pregrasp index
    back to -27.4 deg) commands its index (abducted 60 deg ulnar, flexed 93 deg) into the
    straight middle finger's proximal phalanx at the pregrasp, 0.67 mm deep by python-fcl
    (0.09 mm at the grasp); its squeeze, which drives the thumb 10 mm into the index where
    the coin stops it, is not listed. The same file with every finger open lists nothing."""
    from dexgrasp.grasping.check import keyframe_self_collisions
    from dexgrasp.hand.spec import HandSpec
    from dexgrasp.kinematics import HandKinematics
    root = library_dir().parent
    kin = HandKinematics.from_spec(HandSpec.load(
        root.parent / "dexgrasp/hand/data/dexlink_opposed_thumb.yaml"))
    shipped = root / "feix_opposed_thumb" / "09_palmar_pinch.yaml"
    path = tmp_path / "old" / shipped.name
    path.parent.mkdir()
    path.write_text(shipped.read_text().replace("index_abd: -27.4,", "index_abd: -60.0,", 1))
    hits = keyframe_self_collisions(load_posture(path), kin)
    assert {h[0] for h in hits} == {"pregrasp", "grasp"}
    pre = {(a, b): d for st, a, b, d in hits if st == "pregrasp"}
    assert pre == {("index_proximal", "middle_proximal"): pytest.approx(0.67, abs=0.02)}
    data = yaml.safe_load(path.read_text())
    for kf in data["keyframes"]:
        kf["actuators_deg"] = {n: 0.0 for n in kf["actuators_deg"]}
    open_hand = tmp_path / path.name
    open_hand.write_text(yaml.safe_dump(data))
    assert keyframe_self_collisions(load_posture(open_hand), kin) == []
