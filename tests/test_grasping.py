"""Negative controls for the grasp validation protocol (each must fail, for the right reason)."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from dexgrasp.grasping.check import check_posture
from dexgrasp.grasping.protocol import PROTOCOLS, get_protocol
from dexgrasp.library.posture import library_dir, load_posture

BASE = library_dir() / "01_large_diameter.yaml"


@pytest.fixture(scope="module")
def base():
    return load_posture(BASE)


def test_an_open_hand_fails_the_grasp_check(base):
    opened = dataclasses.replace(base, keyframes=tuple(
        dataclasses.replace(k, actuators=np.zeros(16)) for k in base.keyframes))
    res = check_posture(opened, "dexgrasp")
    assert not res.passed
    # nothing holds the released object: it is lost while settling, or the contacts are missing
    assert any(r.startswith(("VF", "settle", "disturbance")) for r in res.reasons), res.reasons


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


def test_protocol_presets_are_named_and_differ_from_the_default():
    assert set(PROTOCOLS) == {"dexgrasp", "dexgraspbench", "dexgraspnet2", "hard"}
    assert get_protocol("dexgraspbench").max_drift_mm == 50.0
    assert get_protocol("hard").world_overrides == (("friction", 0.4),)
    assert get_protocol("dexgraspnet2").lift_m == pytest.approx(0.20)
    from dexgrasp.errors import InputError
    with pytest.raises(InputError, match="unknown protocol"):
        get_protocol("nope")
