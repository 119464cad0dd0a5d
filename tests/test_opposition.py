"""Pad-to-pad pinch opposition: the angle geometry, the solver's constraint and the CLI."""

from __future__ import annotations

import json

import numpy as np
import pytest
from click.testing import CliRunner

from dexgrasp.analysis.opposition import _angles, pinch_opposition
from dexgrasp.cli import cli
from dexgrasp.kinematics import HandKinematics


def test_facing_pads_have_zero_angles_and_a_tilt_shows_up_on_its_side():
    pt, nt = np.zeros(3), np.array([0.0, 0.0, 1.0])
    pf, nf = np.array([0.0, 0.0, 0.02]), np.array([0.0, 0.0, -1.0])
    L, at, af = _angles(pt, nt, pf, nf)
    assert (L, at, af) == pytest.approx((0.02, 0.0, 0.0), abs=1e-9)
    c, s = np.cos(np.radians(30)), np.sin(np.radians(30))
    L, at, af = _angles(pt, np.array([s, 0.0, c]), pf, nf)   # thumb pad tilted 30 deg
    assert at == pytest.approx(30.0, abs=1e-6) and af == pytest.approx(0.0, abs=1e-6)


@pytest.fixture(scope="module")
def index_pinch():
    return pinch_opposition(HandKinematics.default(), gaps_mm=(20.0,), fingers=("index",),
                            n_starts=3, seed=0)


def test_pinch_meets_its_gap_and_reports_the_margin(index_pinch):
    (pr,) = index_pinch.pinches
    assert pr.achieved_gap_mm == pytest.approx(20.0, abs=0.5)
    assert pr.worst_angle_deg == max(pr.thumb_angle_deg, pr.finger_angle_deg)
    assert pr.margin_deg == pytest.approx(index_pinch.cone_half_angle_deg - pr.worst_angle_deg,
                                          abs=0.02)
    assert index_pinch.cone_half_angle_deg == pytest.approx(np.degrees(np.arctan(0.8)))
    assert set(pr.actuators_deg) == {"thumb_abd", "thumb_cmc", "thumb_mcp", "thumb_ip",
                                     "index_abd", "index_mcp", "index_pip"}


def test_pinch_is_deterministic_for_a_seed(index_pinch):
    again = pinch_opposition(HandKinematics.default(), gaps_mm=(20.0,), fingers=("index",),
                             n_starts=3, seed=0)
    assert again.to_dict() == index_pinch.to_dict()


def test_cli_opposition_json_and_bad_gap():
    r = CliRunner().invoke(cli, ["hand", "opposition", "--gap-mm", "20", "--starts", "1",
                                 "--json"])
    assert r.exit_code == 0, r.output
    d = json.loads(r.output)
    assert [p["finger"] for p in d["pinches"]] == ["index", "middle", "ring", "little"]
    bad = CliRunner().invoke(cli, ["hand", "opposition", "--gap-mm", "0"])
    assert bad.exit_code == 2 and "gap-mm" in bad.output


def test_builtin_thumb_plane_contains_its_abduction_axis_so_facing_stays_near_palm_z():
    """The derivation in the module docstring, checked on the model: the built-in thumb's
    abduction axis is its own long axis (hand file: cmc_abd_axis [0, 0, 1], flexion axes +y),
    so the thumb's distal flexion axis is perpendicular to that palm-fixed axis in every
    configuration, and the exact-facing axis of thumb and finger pads stays near the palm's +z
    (measured 24.6-30.5 deg at most over 2000 samples; the fingers' abduction, 30-40 deg of
    range, is what lets it lean). The opposed-thumb variant's oblique axis frees it (95th
    percentile 56-59 deg)."""
    from pathlib import Path

    from dexgrasp.analysis.opposition import facing_axes
    from dexgrasp.hand.spec import HandSpec
    from dexgrasp.kinematics.chain import transform

    kin = HandKinematics.default()
    m = kin.spec.mounts["thumb"]
    a = transform(m.xyz, m.rpy)[:3, :3] @ np.array(kin.spec.thumb_cmc_abd_axis)
    A = kin.sample_actuators(200, 3)
    y = kin.forward(kin.actuators_to_joints(A, check=False))["thumb_tip"][:, :3, 1]
    assert np.abs(y @ a).max() < 1e-9
    built = facing_axes(kin, n_samples=500, seed=0)
    assert all(v["max_deg"] < 35.0 for v in built.values())
    variant = facing_axes(HandKinematics(HandSpec.load(
        Path(__file__).parents[1] / "dexgrasp" / "hand" / "data" / "dexlink_opposed_thumb.yaml")),
        n_samples=500, seed=0)
    assert all(v["p95_deg"] > 45.0 for v in variant.values())
    assert facing_axes(kin, n_samples=500, seed=0) == built          # seeded
