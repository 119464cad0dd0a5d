"""CLI smoke tests: the commands a new user runs, their JSON and their error handling."""

from __future__ import annotations

import json

import pytest

from dexgrasp.cli import main


def run(capsys, *argv):
    rc = main(list(argv))
    out, err = capsys.readouterr()
    return rc, out, err


def test_hand_rom_json_is_derived_and_within_5_deg(capsys):
    rc, out, _ = run(capsys, "hand", "rom", "--json")
    assert rc == 0
    rows = json.loads(out)
    assert {r["joint"] for r in rows} >= {"thumb_cmc_abd", "index_pip", "little_dip"}
    assert all({"joint", "model_deg", "paper_deg", "human_deg"} <= set(r) for r in rows)
    assert all(r["within_tolerance"] for r in rows), [r for r in rows if not r["within_tolerance"]]


def test_hand_rom_text_has_totals(capsys):
    rc, out, _ = run(capsys, "hand", "rom")
    assert rc == 0 and "total thumb" in out and "total index" in out


def test_hand_linkages_reports_decoupling(capsys, tmp_path):
    png = tmp_path / "l.png"
    rc, out, _ = run(capsys, "hand", "linkages", "--json", "--plot", str(png))
    assert rc == 0
    rep = json.loads(out)
    sph = rep["spherical_fourbar"]
    assert 55 <= sph["flexion_range_deg"] <= 65
    assert sph["max_flexion_change_over_abduction_deg"] < 5
    assert png.stat().st_size > 1000


def test_hand_info_json_contract(capsys):
    rc, out, _ = run(capsys, "hand", "info", "--json")
    assert rc == 0
    info = json.loads(out)
    assert len(info["actuators"]) == 16 and len(info["joints"]) == 20
    assert set(info["actuators"][0]) >= {"name", "type", "min_deg", "max_deg"}
    assert set(info["joints"][0]) >= {"name", "min_deg", "max_deg"}
    assert set(info["dimensions_mm"]) == {"length", "width", "depth"}
    assert info["cost_usd"]["total"] == pytest.approx(390.0)
    assert abs(info["mass_g"] - 320) <= 16


def test_design_fit_linkage_reproduces_the_shipped_parameters(capsys):
    rc, out, _ = run(capsys, "design", "fit-linkage", "--seed", "7", "--json")
    assert rc == 0
    res = json.loads(out)
    assert res["matches_spec"], res
    assert abs(res["pip_range_deg"] - 90) < 1 and abs(res["dip_range_deg"] - 50) < 1
    assert res["shape_rms_deg"] < 1.0


def test_bad_spec_file_is_one_line_and_exit_2(capsys, tmp_path):
    p = tmp_path / "h.yaml"
    p.write_text("name: x\npalm: {length_mm: 1}\n")
    rc, out, err = run(capsys, "hand", "--spec", str(p), "rom")
    assert rc == 2
    assert err.count("\n") == 1 and err.startswith("error: ") and str(p) in err
    assert "Traceback" not in err


def test_out_of_range_actuator_is_exit_2_naming_it(capsys, tmp_path):
    rc, _, err = run(capsys, "hand", "render", "-a", "index_pip=200", "-o",
                     str(tmp_path / "x.png"))
    assert rc == 2
    assert "index_pip" in err and "200.000" in err and err.count("\n") == 1


def test_unknown_actuator_and_bad_syntax_exit_2(capsys, tmp_path):
    rc, _, err = run(capsys, "hand", "render", "-a", "pinky_pip=10", "-o", str(tmp_path / "x.png"))
    assert rc == 2 and "unknown actuator 'pinky_pip'" in err
    rc, _, err = run(capsys, "hand", "render", "-a", "index_pip", "-o", str(tmp_path / "x.png"))
    assert rc == 2 and "NAME=DEG" in err
    rc, _, _ = run(capsys, "hand", "nonsense")
    assert rc == 2
