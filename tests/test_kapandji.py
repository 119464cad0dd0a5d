"""The kinematic Kapandji test: targets, negative controls, determinism, result format."""

from __future__ import annotations

import json
import time

import numpy as np
import pytest
import trimesh

from dexgrasp.analysis.kapandji import (
    DEFAULT_TOL_MM,
    MAX_PENETRATION_M,
    kapandji_targets,
    kapandji_test,
)
from dexgrasp.collision import HandCollision
from dexgrasp.kinematics import HandKinematics

KIN = HandKinematics.default()
HC = HandCollision(KIN.spec)
TARGETS = kapandji_targets(KIN.spec, HC.meshes)


def _pad_target_distance(a, target):
    P = KIN.forward_actuators(a)
    T = P[target.link]
    return float(np.linalg.norm(P["thumb_tip"][:3, 3] - (T[:3, :3] @ target.point + T[:3, 3])))


def test_ten_targets_on_the_link_surfaces():
    assert [t.index for t in TARGETS] == list(range(1, 11))
    assert [t.link for t in TARGETS] == [
        "index_middle", "index_distal", "index_distal", "middle_distal", "ring_distal",
        "little_distal", "little_middle", "little_proximal", "little_proximal", "palm"]
    for t in TARGETS:
        mesh = HC.meshes[t.link]
        _, dist, _ = trimesh.proximity.closest_point(mesh, t.point[None])
        assert dist[0] < 1e-6, t.name
        assert np.linalg.norm(t.normal) == pytest.approx(1.0)
    # 1-2 face radially (+y), the rest palmar (+x) in their link frames
    assert TARGETS[0].normal[1] > 0.99 and TARGETS[1].normal[1] > 0.99
    assert all(t.normal[0] > 0.99 for t in TARGETS[2:])
    # 10 lies on the palm's palmar face, on the ulnar side, proximal of the ring/little MCPs
    p10 = TARGETS[9].point
    assert p10[1] < 0 and p10[2] < KIN.spec.mounts["little"].xyz[2]
    # the tip targets are the finger pads (the ``{finger}_tip`` frames)
    tip = KIN.forward_actuators(KIN.open_pose())
    for t, f in zip(TARGETS[2:6], ("index", "middle", "ring", "little"), strict=True):
        T = tip[t.link]
        np.testing.assert_allclose(T[:3, :3] @ t.point + T[:3, 3], tip[f"{f}_tip"][:3, 3],
                                   atol=2e-4)


def test_open_hand_does_not_reach_location_3():
    """Negative control: with every actuator at zero the thumb is far from the index pad."""
    assert _pad_target_distance(KIN.open_pose(), TARGETS[2]) > 0.03


def test_location_result_is_deterministic_and_consistent():
    r1 = kapandji_test(KIN, seed=0, locations=[3], n_starts=2, collision=HC)
    r2 = kapandji_test(KIN, seed=0, locations=[3], n_starts=2, collision=HC)
    assert r1.to_dict() == r2.to_dict()
    assert r1.locations[0].actuators_deg == r2.locations[0].actuators_deg
    loc = r1.locations[0]
    a = KIN.actuator_vector(loc.actuators_deg)
    # the reported distance is the pad-target distance of the reported configuration
    assert _pad_target_distance(a, TARGETS[2]) * 1e3 == pytest.approx(loc.distance_mm, abs=1e-6)
    KIN.check_actuators(a)                                     # within limits
    assert loc.reached == (loc.distance_mm <= DEFAULT_TOL_MM
                           and loc.max_penetration_mm <= MAX_PENETRATION_M * 1e3)
    assert loc.contact_depth_mm <= loc.max_penetration_mm + 1e-12


def test_to_dict_format_and_score_rule():
    r = kapandji_test(KIN, seed=0, locations=[1, 2], n_starts=1, collision=HC)
    d = json.loads(json.dumps(r.to_dict()))
    assert set(d) == {"score", "tolerance_mm", "locations"}
    assert d["tolerance_mm"] == DEFAULT_TOL_MM
    assert [set(x) for x in d["locations"]] == [{"index", "name", "distance_mm", "reached"}] * 2
    expect = 0
    for x in d["locations"]:
        if not x["reached"]:
            break
        expect = x["index"]
    assert d["score"] == expect


def test_tighter_tolerance_never_scores_higher():
    loose = kapandji_test(KIN, seed=0, locations=[3], n_starts=1, collision=HC)
    tight = kapandji_test(KIN, seed=0, locations=[3], n_starts=1, collision=HC, tol_mm=0.01)
    assert tight.score <= loose.score
    assert tight.locations[0].distance_mm == pytest.approx(loose.locations[0].distance_mm)


@pytest.mark.slow
def test_full_kapandji_runs_under_a_minute_and_is_deterministic():
    t0 = time.process_time()                  # CPU time: robust to a loaded machine
    r = kapandji_test(KIN, seed=0)
    assert time.process_time() - t0 < 60.0
    assert len(r.locations) == 10
    assert 0 <= r.score <= 10
    assert kapandji_test(KIN, seed=0).to_dict() == r.to_dict()
