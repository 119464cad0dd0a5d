"""PyBullet rollouts through the motor layer, and the physics experiments' directions.

The experiment tests run shortened versions of the shipped experiments (fewer cycles, one
scenario, one mass) and check that every figure moves the way the models say it must: a lower
supply voltage or a weaker motor gives less fingertip force; a back-drivable worm lets the
unpowered finger and hand give way.

"Back-drivable" needs the whole drivetrain: with only the worm made back-drivable (mu = 0.02,
eta_r = 0.74) the 100:1 spur gearbox behind it still resists, its friction reflected through
the worm (0.04 N m x 20 / 0.74 = 1.07 N m at the wheel) exceeding the tooth strength, so the
model (rightly) still holds. We therefore also take the gearmotor's friction (its no-load
current) down 16-fold, to 0.07 N m at the wheel.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pybullet as p
import pytest

from dexgrasp.experiments.registry import TrialSpec, get_kind
from dexgrasp.kinematics import HandKinematics
from dexgrasp.sim.rollout import Keyframe, Rollout

KIN = HandKinematics.default()
BACKDRIVABLE = {"worm.friction_coefficient": 0.02, "motors.n20_100.no_load_current_a": 0.005}


def test_free_motion_reaches_targets_with_coupled_dip():
    # the thumb lies in front of the index in the open pose: move it out of the way first
    thumb_out = KIN.actuator_vector({"thumb_abd": 60, "thumb_cmc": 95})
    target = KIN.actuator_vector({"thumb_abd": 60, "thumb_cmc": 95, "index_mcp": 90,
                                  "index_pip": 60, "little_abd": 30, "ring_pip": 45})
    with Rollout(KIN) as r:
        tr = r.run([Keyframe(thumb_out, 1.2), Keyframe(target, 1.5)])
    assert tr.status == "ok"
    err = np.degrees(np.abs(tr["a"][-1] - target))
    assert err.max() < 1.5, dict(zip(KIN.ACTUATOR_NAMES, err.round(2), strict=True))
    q = tr["q"][-1]
    pip = q[KIN.joint_index("index_pip")]
    dip_coupled = KIN.pip_linkage.dip_from_pip(pip)
    assert abs(np.degrees(q[KIN.joint_index("index_dip")] - dip_coupled)) < 0.2


def test_self_collision_is_physical_between_non_adjacent_links_only():
    target = KIN.actuator_vector({"index_mcp": 90, "index_pip": 60})
    with Rollout(KIN) as r:
        r.run([Keyframe(target, 0.6)])
        names = {v: k for k, v in r.hand.link_index.items()}
        pairs = {frozenset((names[c[3]], names[c[4]])) for c in p.getContactPoints(
            bodyA=r.hand.body_id, bodyB=r.hand.body_id, physicsClientId=r.cid)}
    assert any({"index_proximal"} < set(pr) and any(n.startswith("thumb") for n in pr)
               for pr in pairs), pairs           # the flexing index meets the thumb
    from dexgrasp.collision.self_collision import HandCollision
    adjacent = HandCollision(KIN.spec).adjacent
    assert not (pairs & adjacent)                # joints' own overlaps are filtered out


def test_blow_up_ends_the_trial_with_a_reason_not_an_exception():
    with Rollout(KIN) as r:
        box = r.add_object("box", r.world.add_box([0.01] * 3, [0.2, 0.0, 0.1], mass=0.01))

        def fling(rr, t):
            p.applyExternalForce(box, -1, [1e3, 0, 0], [0.2, 0, 0.1], p.WORLD_FRAME,
                                 physicsClientId=rr.cid)
        r.step_hooks.append(fling)
        tr = r.run([Keyframe(np.zeros(16), 0.5)])
    assert tr.status == "failed" and "flung" in tr.reason
    with Rollout(KIN) as r:
        def corrupt(rr, t):
            if t > 0.05:
                p.resetJointState(rr.hand.body_id, rr.hand.joint_indices[5], float("nan"),
                                  physicsClientId=rr.cid)
        r.step_hooks.append(corrupt)
        tr = r.run([Keyframe(np.zeros(16), 0.3)])
    assert tr.status == "failed" and "non-finite" in tr.reason


def _config(kind, **params):
    k = get_kind(kind)
    base = {name: spec[1] for name, spec in k.params_schema.items()}
    base.update(params)
    return {"experiment": kind, "hand": {"spec": "builtin", "supply_voltage": 12.0,
                                         "overrides": {}}, "world": {"overrides": {}},
            "params": base}


def _run(kind, cfg, trial, tmp_path):
    k = get_kind(kind)
    trials = k.make_trials(cfg)
    tr = next(t for t in trials if t.trial_id == trial) if trial else trials[0]
    d = Path(tmp_path) / tr.trial_id
    d.mkdir(parents=True, exist_ok=True)
    rec = k.run_trial(cfg, tr, 0, d)
    assert rec.get("reason") is None or "min peak" in rec["reason"] or rec["passed"] is False
    return rec["metrics"]


@pytest.fixture(scope="module")
def force_12v(tmp_path_factory):
    cfg = _config("fingertip_force", cycles=1, press_s=1.2, return_s=0.3)
    return _run("fingertip_force", cfg, None, tmp_path_factory.mktemp("f12"))


def test_fingertip_force_exceeds_paper_and_drops_with_voltage(force_12v, tmp_path):
    assert force_12v["min_peak_force_n"] > 6.0
    cfg = _config("fingertip_force", cycles=1, press_s=1.2, return_s=0.3)
    cfg["hand"]["supply_voltage"] = 6.0
    low = _run("fingertip_force", cfg, None, tmp_path)
    assert low["min_peak_force_n"] < 0.8 * force_12v["min_peak_force_n"]


def test_fingertip_force_drops_with_a_weaker_gear_motor(force_12v, tmp_path):
    cfg = _config("fingertip_force", cycles=1, press_s=1.2, return_s=0.3)
    cfg["hand"]["overrides"] = {"motors.n20_100.torque_constant_nm_per_a": 0.0015,
                                "motors.n20_298.torque_constant_nm_per_a": 0.0015}
    weak = _run("fingertip_force", cfg, None, tmp_path)
    assert weak["min_peak_force_n"] < 0.8 * force_12v["min_peak_force_n"]


def test_passive_load_collapses_with_a_back_drivable_worm(tmp_path):
    cfg = _config("finger_passive_load", rate_n_s=60.0, max_force_n=90.0)
    name = cfg["params"]["scenarios"][0]["name"]
    locked = _run("finger_passive_load", cfg, name, tmp_path / "a")
    cfg["hand"]["overrides"] = BACKDRIVABLE
    slick = _run("finger_passive_load", cfg, name, tmp_path / "b")
    assert locked["max_held_force_n"] > 30.0
    assert slick["max_held_force_n"] < 0.2 * locked["max_held_force_n"]
    assert slick["gave_way_joint"] == "index_pip"


def test_payload_collapses_with_a_back_drivable_worm(tmp_path):
    cfg = _config("hand_payload", masses_kg=[4.0], hold_s=1.0, ramp_s=0.3, close_s=1.3)
    ok = _run("hand_payload", cfg, None, tmp_path / "a")
    cfg["hand"]["overrides"] = BACKDRIVABLE
    bad = _run("hand_payload", cfg, None, tmp_path / "b")
    assert ok["held"] and ok["opening_deg"] < 5.0
    assert not bad["held"] and bad["opening_deg"] > 10.0


def test_step_response_metrics_on_a_synthetic_first_order_step():
    from dexgrasp.experiments.kinds.step_response import step_metrics
    t = np.linspace(0, 2, 2001)
    tau = 0.1
    y = 10 + 20 * (1 - np.exp(-t / tau))
    m = step_metrics(t, y, 10.0, 30.0, band_frac=0.02, band_min=0.0, steady_s=0.2)
    assert m["rise_time_s"] == pytest.approx(tau * np.log(9), abs=2e-3)   # 10-90 %
    assert m["settling_time_s"] == pytest.approx(tau * np.log(50), abs=2e-3)  # 2 % band
    assert m["overshoot_pct"] == pytest.approx(0.0, abs=1e-9)
    assert abs(m["steady_state_error_deg"]) < 1e-6
    TrialSpec  # noqa: B018 - the kinds use it; imported to keep the public path tested
