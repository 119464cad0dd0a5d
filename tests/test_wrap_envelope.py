"""The wrap envelope: the escape-sector geometry, the closing on the hand and the CLI."""

from __future__ import annotations

import json

import numpy as np
import pytest
from click.testing import CliRunner
from hypothesis import given, settings
from hypothesis import strategies as st

from dexgrasp.analysis.wrap_envelope import escape_sector, wrap_envelope
from dexgrasp.cli import cli
from dexgrasp.kinematics import HandKinematics

FAST = settings(max_examples=25, deadline=None)


def _unit(deg):
    a = np.radians(np.asarray(deg, float))
    return np.stack([np.cos(a), np.sin(a)], axis=1)


def test_three_normals_a_third_of_a_turn_apart_enclose_and_one_leaves_a_half_plane():
    # 0, 120, 240 deg: the best u lies along a normal and still meets the other two at
    # cos(120 deg) = -0.5; nothing is open
    esc, open_deg, mid = escape_sector(_unit([0, 120, 240]))
    assert esc == pytest.approx(-0.5, abs=1e-6) and open_deg == 0.0 and mid is None
    # one normal: the half plane it faces is open, its middle is the normal itself
    esc, open_deg, mid = escape_sector(_unit([30]))
    assert esc == pytest.approx(1.0) and open_deg == pytest.approx(180.0, abs=0.5)
    assert mid == pytest.approx(30.0, abs=0.3)
    # two at right angles: a quarter turn open around their bisector, escape cos(45 deg)
    esc, open_deg, mid = escape_sector(_unit([0, 90]))
    assert esc == pytest.approx(np.cos(np.radians(45)), abs=1e-4)
    assert open_deg == pytest.approx(90.0, abs=0.5) and mid == pytest.approx(45.0, abs=0.3)
    # antipodal: no open sector, yet not enclosed (it slides along the contact line)
    esc, open_deg, _ = escape_sector(_unit([0, 180]))
    assert esc == pytest.approx(0.0, abs=1e-9) and open_deg == 0.0
    assert escape_sector(np.zeros((0, 2))) == (1.0, 360.0, None)


@FAST
@given(st.lists(st.floats(0, 360), min_size=1, max_size=6), st.floats(0, 360),
       st.floats(0.1, 10.0))
def test_escape_sector_turns_with_the_normals_and_ignores_their_length(angles, turn, scale):
    esc, open_deg, mid = escape_sector(_unit(angles))
    esc2, open2, mid2 = escape_sector(scale * _unit(np.asarray(angles) + turn))
    assert esc2 == pytest.approx(esc, abs=1e-9)        # exact: normals and bisectors
    assert open2 == pytest.approx(open_deg, abs=1.0)  # sampled every 0.25 deg
    if mid is not None and open_deg > 2.0:
        assert ((mid2 - mid - turn + 180.0) % 360.0 - 180.0) == pytest.approx(0.0, abs=0.6)


@pytest.fixture(scope="module")
def kin():
    return HandKinematics.default()


def test_a_bar_over_the_heel_of_the_palm_touches_only_the_palm_and_leaves_it_open(kin):
    """Negative control: at 20 mm along the palm no finger reaches the bar; only the palm
    touches and the whole half plane away from it is open."""
    (b,) = wrap_envelope(kin, diameters_mm=(20.0,), z_mm=(20.0,), lift_mm=(0.0,)).placements
    assert b.contact_links == ("palm",) and not b.enclosed
    assert b.open_deg == pytest.approx(180.0, abs=1.0)
    assert abs((b.open_middle_deg + 180.0) % 360.0 - 180.0) < 10.0     # away from the palm


def test_the_fixed_hook_leaves_the_bar_a_way_out_towards_the_wrist(kin):
    """A 20 mm bar seated on the straight fingers' proximal phalanges (the fixed hook): the
    middle phalanges curl over it but nothing closes the side towards the palm, so it is not
    enclosed and the open sector points wrist-wards (between 180 and 360 deg)."""
    (b,) = wrap_envelope(kin, diameters_mm=(20.0,), z_mm=(125.0,), lift_mm=(0.0,)).placements
    assert not b.enclosed and b.open_deg > 30.0
    assert 180.0 < b.open_middle_deg < 360.0
    assert {"index_middle", "middle_middle"} <= set(b.contact_links)
    assert not any(ln.startswith("thumb") for ln in b.contact_links)


def test_best_placement_is_the_most_enclosed_and_the_run_is_deterministic(kin):
    res = wrap_envelope(kin, diameters_mm=(30.0,), z_mm=(20.0, 90.0), lift_mm=(0.0, 8.0))
    (best,) = res.best
    assert best.escape == min(b.escape for b in res.placements)
    assert best.z_mm == 90.0 and "palm" in best.contact_links
    assert len(best.contact_links) > 3
    again = wrap_envelope(kin, diameters_mm=(30.0,), z_mm=(20.0, 90.0), lift_mm=(0.0, 8.0))
    assert again.to_dict() == res.to_dict()
    with pytest.raises(ValueError):
        wrap_envelope(kin, diameters_mm=(0.0,))


def test_the_opposed_thumb_closes_the_side_the_fingers_leave_open():
    """Paired with the thumb-less case at the same placement: a 20 mm bar on the palm at
    the MCP knuckles (z = 100 mm) is left open away from the palm by the fingers alone
    (their proximal phalanges stop on it); the opposed thumb curling over it encloses it."""
    from dexgrasp.hand.spec import HandSpec
    kin = HandKinematics(HandSpec.load("dexgrasp/hand/data/dexlink_opposed_thumb.yaml"))
    kw = dict(diameters_mm=(20.0,), z_mm=(100.0,), lift_mm=(0.0,))
    (alone,) = wrap_envelope(kin, **kw).placements
    (with_thumb,) = wrap_envelope(kin, **kw, thumb=True, thumb_abd_deg=(-30.0,)).placements
    assert not alone.enclosed and alone.open_deg > 45.0
    assert abs((alone.open_middle_deg + 180.0) % 360.0 - 180.0) < 60.0   # away from the palm
    assert with_thumb.enclosed and with_thumb.epsilon > 0.0
    assert any(ln.startswith("thumb") for ln in with_thumb.contact_links)
    assert "thumb_abd" in with_thumb.actuators_deg and "thumb_abd" not in alone.actuators_deg


def test_cli_wrap_json_and_bad_diameter():
    r = CliRunner().invoke(cli, ["hand", "wrap", "--diameter-mm", "30", "--json"])
    assert r.exit_code == 0, r.output
    d = json.loads(r.output)
    assert [b["diameter_mm"] for b in d["best"]] == [30.0] and "placements" not in d
    assert set(d["best"][0]) >= {"z_mm", "x_mm", "escape", "enclosed", "open_deg",
                                 "open_middle_deg", "epsilon", "contact_links",
                                 "actuators_deg"}
    bad = CliRunner().invoke(cli, ["hand", "wrap", "--diameter-mm", "0"])
    assert bad.exit_code == 2 and "diameter-mm" in bad.output
