"""Torque-limited channels: the firmware caps a DC channel's duty where its stall torque equals
a limit (`MotorLayer.set_torque_limits`), a posture keyframe sets it (`torque_limits_nm`), and
the digit then presses with that torque instead of with the PID's output for an angle error."""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from dexgrasp.actuation.motor_layer import DRIVE, MotorLayer
from dexgrasp.hand.names import ACTUATOR_NAMES
from dexgrasp.hand.spec import HandSpec
from dexgrasp.library.posture import load_posture, validate_file

ROOT = Path(__file__).parents[1]
SPEC = HandSpec.default()
ML = MotorLayer(SPEC)
STEP = 1.0 / (2 ** ML.bridge.duty_bits - 1)   # one PWM register step of duty


def _stalled_drive(limits, target_deg=60.0):
    """The drive law of a layer with ``limits``, its actuators stalled at 0 far from their
    targets (the firmware's first update): the torque each channel pushes with."""
    ml = MotorLayer(SPEC)
    ml.reset(np.zeros(16))
    ml.set_targets(np.minimum(np.radians(np.full(16, target_deg)), ml.hi))
    ml.set_torque_limits(limits)
    return ml, ml.step(0.0, np.zeros(16), np.zeros(16), np.zeros(16))


@settings(max_examples=60, deadline=None)
@given(st.lists(st.floats(0.005, 1.0), min_size=16, max_size=16))
def test_capped_stall_torque_is_the_limit_within_one_pwm_step(lims):
    """Round trip: the duty cap inverts the stall-torque line; the truncating PWM register
    puts the stall at or below the limit, by less than one register step's torque."""
    lims = np.array(lims)
    ml, d = _stalled_drive(lims)
    dc = ml.dc & (d.mode == DRIVE)
    full = ml.stall_torque()
    # the stall torque is affine in duty above the bridge's drop: its slope times one step
    per_step = (ml.stall_torque(np.full(16, 0.9)) - ml.stall_torque(np.full(16, 0.8))) / 0.1 \
        * STEP * 1.001
    want = np.minimum(lims, full)
    assert np.all(d.f_max[dc] <= want[dc] + 1e-9)
    assert np.all(d.f_max[dc] >= want[dc] - per_step[dc] - 1e-9)


def test_no_limit_and_a_limit_above_full_stall_change_nothing():
    _, free = _stalled_drive(np.inf)
    _, high = _stalled_drive(ML.stall_torque() * 2.0)
    np.testing.assert_array_equal(free.duty, high.duty)
    np.testing.assert_allclose(free.f_max, high.f_max)


def test_the_cap_limits_drive_not_the_worms_hold_and_survives_a_snapshot():
    ml, d = _stalled_drive(0.05)
    worm = ml.has_worm
    assert np.all(d.f_max[worm] <= 0.05 + 1e-9)
    # a load above the cap back-drives a powered self-locking worm: it holds at its teeth
    load = np.where(worm, 0.3, 0.0)
    for k in range(1, 4):
        d = ml.step(k * 1e-3, np.zeros(16), np.where(worm, -0.1, 0.0), load)
    assert np.all(d.f_max[worm] == pytest.approx(ml.hold_torque[worm]))
    snap = ml.snapshot()
    ml.set_torque_limits(np.inf)
    ml.restore(snap)
    np.testing.assert_array_equal(ml.duty_cap, snap["duty_cap"])
    assert np.all(ml.duty_cap[ml.dc] < 1.0) and np.all(ml.duty_cap[ml.is_servo] == 1.0)


def test_negative_limit_is_refused():
    with pytest.raises(ValueError):
        MotorLayer(SPEC).set_torque_limits(-1.0)


# ---- posture files -------------------------------------------------------------------------

SRC = ROOT / "grasp_library" / "feix" / "22_parallel_extension.yaml"


def _with_squeeze_limits(tmp_path, text):
    lines = SRC.read_text().splitlines()
    i = next(k for k, ln in enumerate(lines) if "stage: squeeze" in ln)
    lines[i] = lines[i].rstrip()[:-1] + f", torque_limits_nm: {{{text}}}}}"
    f = tmp_path / SRC.name
    f.write_text("\n".join(lines) + "\n")
    return f, i + 1


def test_keyframe_limits_load_accumulate_and_reach_the_rollout_keyframes(tmp_path):
    f, _ = _with_squeeze_limits(tmp_path, "index_mcp: 0.07, thumb_cmc: 0.5")
    p = load_posture(f)
    assert p.keyframes[0].limited == {} and p.keyframes[-2].limited == {}
    assert p.keyframes[-1].limited == {"index_mcp": 0.07, "thumb_cmc": 0.5}
    tl = p.keyframes[-1].torque_limits
    assert np.isinf(tl[ACTUATOR_NAMES.index("middle_mcp")])
    assert p.to_dict()["keyframes"][-1]["torque_limits_nm"]["index_mcp"] == 0.07


@pytest.mark.parametrize("text,needle", [
    ("index_abd: 0.1", "'index_abd' is a servo, which takes no torque limit"),
    ("index_mcp: 5.0", "above the stall torque of 'index_mcp'"),
    ("index_mpc: 0.1", "unknown actuator 'index_mpc'"),
    ("index_mcp: 0", "torque_limits_nm"),
])
def test_bad_limits_are_one_line_errors_with_file_and_line(tmp_path, text, needle):
    f, line = _with_squeeze_limits(tmp_path, text)
    errs = [str(e) for e in validate_file(f)]
    assert len(errs) == 1 and needle in errs[0], errs
    assert errs[0].startswith(f"{f}:{line}: keyframes[")


def test_cli_validate_exits_2_on_a_servo_limit(tmp_path):
    from click.testing import CliRunner

    from dexgrasp.cli import cli
    f, line = _with_squeeze_limits(tmp_path, "thumb_abd: 0.1")
    r = CliRunner().invoke(cli, ["library", "validate", str(f)])
    assert r.exit_code == 2 and f":{line}: " in r.output and "servo" in r.output
    assert "Traceback" not in r.output


# ---- end to end: a four-finger pad pinch that holds only torque-limited ----------------------

STICKY = ROOT / "grasp_library" / "daily_opposed_thumb" / "22_parallel_extension__sticky_notes.yaml"
OPPOSED = ROOT / "dexgrasp" / "hand" / "data" / "dexlink_opposed_thumb.yaml"


def _check(path):
    from dexgrasp.experiments.kinds.common import kinematics_from_config
    from dexgrasp.grasping.check import check_posture
    kin = kinematics_from_config({"hand": {"spec": str(OPPOSED)}})
    return check_posture(load_posture(path), kin=kin)


def test_sticky_notes_pass_torque_limited_and_fail_without_the_limits(tmp_path):
    """The shipped #22 file passes; the same file with its ``torque_limits_nm`` removed (the
    squeeze's angle targets unchanged) presses the fingertips more than twice as hard in all and
    fails: the limit, not the angles, is what holds it. (Summed over the four fingers, because
    which finger ends lightest differs from host to host: on one the free index pressed
    several times harder, on another 0.3 N while the other three pressed 3.5 times harder.)"""
    limited = _check(STICKY)
    assert limited.passed, limited.reasons
    lines = STICKY.read_text().splitlines()
    i = next(k for k, ln in enumerate(lines) if "stage: squeeze" in ln)
    lines[i] = lines[i][:lines[i].index(", torque_limits_nm")] + "}"
    f = tmp_path / STICKY.name
    f.write_text("\n".join(lines).replace("$schema=../schema/", "$schema=") + "\n")
    free = _check(f)
    assert not free.passed
    sq_l, sq_f = limited.squeeze_contact_links, free.squeeze_contact_links
    tips = [f"{d}_distal" for d in ("index", "middle", "ring", "little")]
    assert sum(sq_f.get(t, 0.0) for t in tips) > 2.0 * sum(sq_l[t] for t in tips)


def test_library_show_lists_a_files_torque_limits_under_its_keyframe():
    from click.testing import CliRunner

    from dexgrasp.cli import cli
    r = CliRunner().invoke(cli, ["library", "show", str(STICKY)])
    assert r.exit_code == 0, r.output
    lines = r.output.splitlines()
    i = next(k for k, ln in enumerate(lines) if " squeeze " in ln)
    assert lines[i + 1].strip().startswith("torque limits ") and "index_mcp=0.07 N m" in \
        lines[i + 1]
    r = CliRunner().invoke(cli, ["library", "show", "31", "--library",
                                 str(ROOT / "grasp_library" / "feix_opposed_thumb")])
    assert r.exit_code == 0 and "feix_opposed_thumb/31_ring.yaml" in r.output
