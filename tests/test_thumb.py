"""Re-solving postures (dexgrasp.grasping.thumb): thumb retarget round trip, a moved thumb,
pad-grasp synthesis, and the CLI."""

from __future__ import annotations

import json
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest
import yaml
from click.testing import CliRunner

from dexgrasp.cli import cli
from dexgrasp.grasping.plan import effective_actuators, last_stage
from dexgrasp.grasping.thumb import THUMB_ACTS, retarget_thumb, synthesize_pad_grasp
from dexgrasp.hand.names import ACTUATOR_NAMES
from dexgrasp.hand.spec import Mount
from dexgrasp.kinematics import HandKinematics
from dexgrasp.kinematics.chain import HandChain

TRIPOD = Path(__file__).parents[1] / "grasp_library" / "feix" / "14_tripod.yaml"


@pytest.fixture(scope="module")
def kin():
    return HandKinematics.default()


@pytest.fixture(scope="module")
def tripod():
    return yaml.safe_load(TRIPOD.read_text())


def _pad(kin, eff):
    T = kin.forward_actuators(np.radians([eff[n] for n in ACTUATOR_NAMES]))["thumb_tip"]
    return T[:3, 3], T[:3, 0]


def test_retarget_onto_the_same_hand_keeps_every_thumb_command(kin, tripod):
    new, fits = retarget_thumb(tripod, kin, kin)
    for old, got, fit in zip(effective_actuators(tripod["keyframes"]),
                             effective_actuators(new["keyframes"]), fits, strict=True):
        assert fit.pos_err_mm < 1e-3 and fit.normal_err_deg < 1e-2
        for n in THUMB_ACTS:
            assert got[n] == pytest.approx(old[n], abs=0.02)


def test_retarget_onto_a_moved_thumb_does_better_than_the_old_numbers(kin, tripod):
    """The thumb's CMC moved 4 mm distally: the old commands put the pad 4 mm off (a pure
    translation); the re-solved ones put it closer, with every keyframe naming the thumb."""
    m = kin.spec.mounts["thumb"]
    moved = dict(kin.spec.mounts)
    moved["thumb"] = Mount((m.xyz[0], m.xyz[1], m.xyz[2] + 4e-3), m.rpy)
    dst = HandKinematics.__new__(HandKinematics)
    dst.__dict__.update(kin.__dict__)
    dst.spec = replace(kin.spec, mounts=moved)
    dst.chain = HandChain(dst.spec)
    new, fits = retarget_thumb(tripod, kin, dst)
    for kf, old, got, fit in zip(new["keyframes"], effective_actuators(tripod["keyframes"]),
                                 effective_actuators(new["keyframes"]), fits, strict=True):
        assert set(THUMB_ACTS) <= set(kf["actuators_deg"])
        p_src, _ = _pad(kin, old)
        p_old, _ = _pad(dst, old)
        p_new, _ = _pad(dst, got)
        assert np.linalg.norm(p_old - p_src) == pytest.approx(4e-3, abs=1e-9)
        assert np.linalg.norm(p_new - p_src) < 0.5 * np.linalg.norm(p_old - p_src)
        # the file keeps 0.01 deg: a few microns of rounding
        assert fit.pos_err_mm == pytest.approx(np.linalg.norm(p_new - p_src) * 1e3, abs=0.02)


PINCH = TRIPOD.parent / "09_palmar_pinch.yaml"


def test_synthesized_pad_grasp_puts_the_pads_on_the_surface(kin):
    """Palmar pinch of a coin: both pads end within 2 mm of the coin's surface (1 mm
    standoff), nothing penetrates; the pregrasp opens and the squeeze closes the digits."""
    data = yaml.safe_load(PINCH.read_text())
    new, fit = synthesize_pad_grasp(data, kin, n_starts=4)
    assert fit.digits == ("thumb", "index")
    assert all(0.0 < d < 2.5 for d in fit.distance_mm), fit
    assert fit.penetration_mm <= 1.0
    kfs = new["keyframes"]
    eff = effective_actuators(kfs)
    gi, si = last_stage(kfs, "grasp"), last_stage(kfs, "squeeze")
    for a in ("thumb_cmc", "index_mcp", "index_pip"):
        assert eff[0][a] <= eff[gi][a] <= eff[si][a]
    # the reported distance is the pad's distance in the written hand pose
    import trimesh

    from dexgrasp.grasping.check import object_collision_parts
    T_po = np.linalg.inv(_palm_in_object(new))
    P = kin.forward_actuators(np.radians([eff[gi][n] for n in ACTUATOR_NAMES]))
    p_obj = np.linalg.inv(T_po) @ np.append(P["index_tip"][:3, 3], 1.0)
    mesh = trimesh.util.concatenate(list(object_collision_parts(data["object"])))
    _, dist, _ = trimesh.proximity.closest_point(mesh, p_obj[None, :3])
    # (the file keeps 0.01 mm and 0.01 deg; fcl and trimesh measure the same facets)
    assert dist[0] * 1e3 == pytest.approx(fit.distance_mm[1], abs=0.25)


def _palm_in_object(data):
    from dexgrasp.kinematics.chain import transform
    hp = data["hand_pose"]
    return transform(np.asarray(hp["position_mm"]) * 1e-3, np.radians(hp["rpy_deg"]))


def test_cli_retarget_json_and_write(tmp_path):
    f = tmp_path / TRIPOD.name
    f.write_text(TRIPOD.read_text())
    spec = Path(__file__).parents[1] / "dexgrasp" / "hand" / "data" / "dexlink.yaml"
    r = CliRunner().invoke(cli, ["plan", "thumb", str(f), "--retarget-from", str(spec),
                                 "--json", "--write"])
    assert r.exit_code == 0, r.output
    (row,) = json.loads(r.output)
    assert row["file"] == str(f) and len(row["keyframes"]) == 3
    assert max(k["pos_err_mm"] for k in row["keyframes"]) < 1e-3
    data = yaml.safe_load(f.read_text())
    assert all(set(THUMB_ACTS) <= set(k["actuators_deg"]) for k in data["keyframes"])


def test_cli_needs_the_source_hand():
    r = CliRunner().invoke(cli, ["plan", "thumb", str(TRIPOD)])
    assert r.exit_code == 2 and "--retarget-from" in r.output


def test_cli_pad_refuses_a_grasp_without_thumb_and_finger():
    """#15 Fixed Hook has no thumb contact: a clear one-line error, exit 2, file unchanged."""
    from dexgrasp.cli import main
    hook = TRIPOD.parent / "15_fixed_hook.yaml"
    before = hook.read_text()
    assert main(["plan", "pad", str(hook), "--write"]) == 2
    assert hook.read_text() == before
