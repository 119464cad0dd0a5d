"""Self-collision and contact queries (FCL) on the hand's collision meshes."""

from __future__ import annotations

import numpy as np
import pytest
import trimesh

from dexgrasp.collision import HandCollision
from dexgrasp.kinematics import HandKinematics

KIN = HandKinematics.default()
HC = HandCollision(KIN.spec)
OPEN = KIN.forward_actuators(KIN.open_pose())


def _pose(**deg):
    return KIN.forward_actuators(KIN.actuator_vector(deg))


def _pairs(hits):
    return {frozenset((h.link_a, h.link_b)) for h in hits}


def test_links_and_adjacency():
    assert "palm" in HC.links and not any(n.endswith("_knuckle") for n in HC.links)
    assert len(HC.links) == 16
    # knuckles have no geometry and count as part of their joint
    assert HC.is_adjacent("palm", "index_proximal")
    assert HC.is_adjacent("palm", "thumb_metacarpal")
    assert HC.is_adjacent("index_proximal", "index_middle")
    assert HC.is_adjacent("thumb_proximal", "thumb_distal")
    assert not HC.is_adjacent("index_proximal", "middle_proximal")
    assert not HC.is_adjacent("palm", "thumb_proximal")
    assert not HC.is_adjacent("index_proximal", "index_distal")
    assert len(HC.adjacent) == 15
    assert len(HC.pairs) == 16 * 15 // 2 - 15
    assert all(not HC.is_adjacent(a, b) for a, b in HC.pairs)


def test_open_fingers_clear():
    """Negative control: the flat hand's fingers and palm touch nothing they should not."""
    hits = [h for h in HC.check(OPEN) if not (h.link_a.startswith("thumb")
                                              or h.link_b.startswith("thumb"))]
    assert hits == []
    d = HC.min_distance(OPEN, pairs=[p for p in HC.pairs if not any(
        n.startswith("thumb") for n in p)])
    assert 1.5e-3 < float(d) < 2.5e-3            # the 2 mm gap between neighbouring fingers


def test_open_hand_not_in_self_collision():
    """Negative control: the flat open hand, thumb included, is collision-free."""
    assert HC.check(OPEN) == []
    assert float(HC.min_distance(OPEN)) > 0.0


def test_index_folded_into_middle_detected():
    hits = HC.check(_pose(index_abd=-60.0))       # index swung ulnar, through the middle
    assert frozenset(("index_proximal", "middle_proximal")) in _pairs(hits)
    depth = {frozenset((h.link_a, h.link_b)): h.depth for h in hits}
    assert depth[frozenset(("index_proximal", "middle_proximal"))] > 5e-3


def test_thumb_into_palm_detected():
    hits = HC.check(_pose(thumb_abd=-60.0, thumb_cmc=60.0))   # flexed dorsally, into the palm
    palm = [h for h in hits if "palm" in (h.link_a, h.link_b)]
    assert palm and max(h.depth for h in palm) > 5e-3


def test_adjacent_pairs_never_reported():
    a = KIN.sample_actuators(20, seed=3)
    for i in range(len(a)):
        for h in HC.check(KIN.forward_actuators(a[i])):
            assert not HC.is_adjacent(h.link_a, h.link_b)


def test_signed_distance_apart_and_overlapping():
    T = np.eye(4)
    T2 = np.eye(4)
    T2[1, 3] = 0.020                       # 20 mm apart sideways; sections are 17 mm wide
    assert HC.distance("index_middle", T, "middle_middle", T2) == pytest.approx(3e-3, abs=2e-4)
    T2[1, 3] = 0.012                       # 5 mm overlap
    d = HC.distance("index_middle", T, "middle_middle", T2)
    assert d == pytest.approx(-5e-3, abs=3e-4)
    hits = HC.check({"index_middle": T, "middle_middle": T2},
                    pairs=[("index_middle", "middle_middle")])
    assert hits[0].depth == pytest.approx(-d)


def test_pair_distances_and_min_distance_batch():
    pds = {(p.link_a, p.link_b): p for p in HC.pair_distances(OPEN)}
    assert set(pds) == set(HC.pairs)
    p = pds[("index_proximal", "middle_proximal")]
    assert p.distance == pytest.approx(2e-3, abs=2e-4)
    assert np.linalg.norm(p.point_b - p.point_a) == pytest.approx(p.distance, abs=1e-6)
    assert np.linalg.norm(p.direction) == pytest.approx(1.0)
    a = np.stack([KIN.open_pose(), KIN.actuator_vector({"index_abd": -60.0})])
    poses = KIN.forward_actuators(a)
    pairs = [("index_proximal", "middle_proximal")]
    d = HC.min_distance(poses, pairs=pairs)
    assert d.shape == (2,)
    assert d[0] == pytest.approx(2e-3, abs=2e-4) and d[1] < -5e-3


def test_penetration_external_meshes():
    box = trimesh.creation.box(extents=(0.1, 0.2, 0.2))
    box.apply_translation((0.055, 0.0, 0.0))          # occupies x in [5, 105] mm
    # the distal phalanx's palmar face is at x = 8 mm in its own frame: 3 mm deep
    assert HC.penetration("index_distal", np.eye(4), box) == pytest.approx(3e-3, abs=2e-4)
    away = trimesh.transformations.translation_matrix((0.01, 0.0, 0.0))
    assert HC.penetration("index_distal", np.eye(4), box, away) == 0.0
    T = OPEN["index_distal"]                          # same relative pose, anywhere
    assert HC.penetration("index_distal", T, box, T) == pytest.approx(3e-3, abs=2e-4)
    # a non-convex watertight object: a thick ring whose wall holds the finger's dorsal part
    ring = trimesh.creation.annulus(r_min=0.02, r_max=0.05, height=0.2)
    assert not ring.is_convex
    Tm = trimesh.transformations.translation_matrix((0.025, 0.0, 0.01))
    assert HC.penetration("index_distal", np.eye(4), ring, Tm) == pytest.approx(13.4e-3,
                                                                                 abs=5e-4)


def test_clearance_is_the_signed_distance_to_external_meshes():
    """Same box as above: the distal phalanx's palmar face (x = 8 mm) is 3 mm inside a box
    starting at x = 5 mm; moved 10 mm away the gap is 7 mm. Overlapping, the clearance is
    minus :meth:`penetration`, also for a non-convex mesh."""
    box = trimesh.creation.box(extents=(0.1, 0.2, 0.2))
    box.apply_translation((0.055, 0.0, 0.0))
    assert HC.clearance("index_distal", np.eye(4), box) == pytest.approx(-3e-3, abs=2e-4)
    away = trimesh.transformations.translation_matrix((0.01, 0.0, 0.0))
    assert HC.clearance("index_distal", np.eye(4), box, away) == pytest.approx(7e-3, abs=2e-4)
    ring = trimesh.creation.annulus(r_min=0.02, r_max=0.05, height=0.2)
    Tm = trimesh.transformations.translation_matrix((0.025, 0.0, 0.01))
    assert HC.clearance("index_distal", np.eye(4), ring, Tm) == pytest.approx(
        -HC.penetration("index_distal", np.eye(4), ring, Tm), abs=1e-9)
    far = trimesh.transformations.translation_matrix((0.3, 0.0, 0.0))
    gap = HC.clearance("index_distal", np.eye(4), ring, far)
    # the ring's outer wall (r = 50 mm about x = 300 mm) against the palmar face at x = 8 mm
    assert gap == pytest.approx(0.3 - 0.05 - 0.008, abs=1.5e-3)
