"""Fingertip workspaces: sampling, hull volumes, opposition volumes, figures and JSON."""

from __future__ import annotations

import json

import numpy as np
import pytest

from dexgrasp.analysis.workspace import (
    hull_intersection,
    opposition_volumes,
    run_workspace,
    sample_workspace,
    workspace_volumes,
)
from dexgrasp.hand.names import FINGERS, LONG_FINGERS
from dexgrasp.kinematics import HandKinematics

KIN = HandKinematics.default()
N = 3000


@pytest.fixture(scope="module")
def points():
    return sample_workspace(KIN, N, seed=0)


def test_sampling_shape_and_determinism(points):
    assert set(points) == set(FINGERS)
    assert all(p.shape == (N, 3) and np.all(np.isfinite(p)) for p in points.values())
    again = sample_workspace(KIN, N, seed=0)
    for f in FINGERS:
        np.testing.assert_array_equal(points[f], again[f])
    other = sample_workspace(KIN, N, seed=1)
    assert not np.allclose(points["index"], other["index"])


def test_samples_are_reachable_tips(points):
    a = KIN.sample_actuators(N, seed=0)[:5]
    P = KIN.forward_actuators(a)
    for f in FINGERS:
        np.testing.assert_allclose(points[f][:5], P[f"{f}_tip"][:, :3, 3])
    # fingertips stay within the finger's reach of its MCP [m]
    reach = sum(KIN.spec.finger.lengths) + KIN.spec.finger.thickness
    for f in LONG_FINGERS:
        mcp = np.array(KIN.spec.mounts[f].xyz)
        assert np.max(np.linalg.norm(points[f] - mcp, axis=1)) < reach


def test_volumes_positive_and_opposition_bounded(points):
    vol = workspace_volumes(points)
    assert set(vol) == set(FINGERS) and all(v > 0 for v in vol.values())
    assert all(1e-6 < v < 2e-3 for v in vol.values())          # between 1 and 2000 cm^3
    opp = opposition_volumes(points)
    assert set(opp) == set(LONG_FINGERS)
    for f, v in opp.items():
        assert 0.0 <= v <= min(vol["thumb"], vol[f]) + 1e-12


def test_hull_intersection_exact():
    rng = np.random.default_rng(0)
    cube = np.array([[x, y, z] for x in (0, 1) for y in (0, 1) for z in (0, 1)], float)
    cube = np.vstack([cube, rng.random((20, 3))])              # interior points are ignored
    assert hull_intersection(cube, cube + [0.5, 0, 0]) == pytest.approx(0.5)
    assert hull_intersection(cube, cube + [0.25, 0.5, 0.5]) == pytest.approx(0.75 * 0.25)
    assert hull_intersection(cube, cube + [2.0, 0, 0]) == 0.0
    assert hull_intersection(cube, 0.5 * cube + 0.25) == pytest.approx(0.125)


def test_run_workspace_writes_pngs_and_json(tmp_path):
    res = run_workspace(KIN, 600, 0, tmp_path)
    data = json.loads((tmp_path / "workspace.json").read_text())
    assert data == res
    assert set(data["volumes_cm3"]) == set(FINGERS)
    assert all(v > 0 for v in data["volumes_cm3"].values())
    for f, v in data["opposition_volumes_cm3"].items():
        assert v <= min(data["volumes_cm3"]["thumb"], data["volumes_cm3"][f]) + 1e-3
    assert len(data["files"]) == 3
    for name in data["files"]:
        png = tmp_path / name
        assert png.suffix == ".png" and png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
