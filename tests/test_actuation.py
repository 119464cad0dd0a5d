"""The motor layer on its own (pure numpy): drivetrain formulas, PID, encoder, drive modes."""

from __future__ import annotations

import numpy as np
import pytest

from dexgrasp.actuation.drivetrain import GearMotor, HBridge, WormStage
from dexgrasp.actuation.motor_layer import DRIVE, HOLD, SERVO, MotorLayer
from dexgrasp.hand.spec import HandSpec

SPEC = HandSpec.default()


def test_worm_efficiencies_match_the_reference_table():
    """actuators.md Sec. 5: m0.5, d1 = 6 mm, mu = 0.10 -> eta_f 0.44, eta_r -0.27 (locking)."""
    w = WormStage.from_spec(SPEC.worm)
    assert np.degrees(w.lead_angle) == pytest.approx(4.76, abs=0.01)
    assert w.eta_forward == pytest.approx(0.44, abs=0.01)
    assert w.eta_reverse == pytest.approx(-0.27, abs=0.01)
    assert w.self_locking
    slick = WormStage.from_spec({**SPEC.worm, "friction_coefficient": 0.02})
    assert not slick.self_locking and slick.eta_forward > w.eta_forward


def test_worm_tooth_strength_is_the_lewis_formula():
    w = SPEC.worm
    m = w["module_mm"] * 1e-3
    F = w["allowable_bending_stress_mpa"] * 1e6 * w["face_width_mm"] * 1e-3 * m * \
        w["lewis_form_factor"]
    assert WormStage.from_spec(w).holding_torque_nm == pytest.approx(F * m * w["wheel_teeth"] / 2)


def test_hbridge_drop_and_quantisation():
    b = HBridge.from_spec(SPEC.driver)
    assert b.drive_voltage(np.array(0.05)) == 0.0           # 0.6 V is below the 1 V drop
    assert b.drive_voltage(np.array(1.0)) == pytest.approx(11.0)
    assert b.drive_voltage(np.array(-1.0)) == pytest.approx(-11.0)
    q = b.quantize(np.array(0.123456789))
    assert 0 <= 0.123456789 - q < 1.0 / (2 ** 12 - 1)  # truncated towards zero
    assert q * (2 ** 12 - 1) == pytest.approx(round(q * (2 ** 12 - 1)))


def test_gearmotor_stall_and_no_load_consistent_with_the_datasheet():
    """Pololu HPCB 12 V 100:1: 1.3 kg-cm stall (0.127 N m) at the motor's 12 V terminals."""
    m = GearMotor.from_specs([SPEC.motors["n20_100"]])
    i_stall = 12.0 / m.resistance_ohm[0]
    tau = m.output_torque(np.array([i_stall]))[0]
    assert tau == pytest.approx(0.127, rel=0.15)
    # no-load current's friction is what the no-load speed leaves over
    w_nl = (12.0 - m.no_load_current_a[0] * m.resistance_ohm[0]) / m.ke[0] / m.gear_ratio[0]
    assert w_nl * 60 / (2 * np.pi) == pytest.approx(330, rel=0.05)  # [rpm] datasheet 330


def _layer(**kw):
    ml = MotorLayer(SPEC, **kw)
    ml.reset(np.zeros(16))
    return ml


def test_unpowered_worm_holds_up_to_its_tooth_strength_servo_does_not():
    ml = _layer()
    ml.set_powered(False)
    d = ml.step(0.0, np.zeros(16), np.zeros(16), np.zeros(16))
    worm = ml.has_worm
    assert np.all(d.mode[worm] == HOLD) and np.all(d.v_target[worm] == 0)
    np.testing.assert_allclose(d.f_max[worm], WormStage.from_spec(SPEC.worm).holding_torque_nm)
    assert np.all(d.mode[ml.is_servo] == SERVO)
    assert np.all(d.f_max[ml.is_servo] < ml.servo_stall)
    spur = ~worm & ~ml.is_servo  # MCP: only gearbox friction
    assert np.all(d.f_max[spur] < 0.2 * d.f_max[worm].min())


def test_powered_drive_torque_and_speed_scale_with_supply():
    hi, lo = _layer(supply_voltage=12.0), _layer(supply_voltage=6.0)
    target = np.radians(np.full(16, 40.0))
    for ml in (hi, lo):
        ml.set_targets(np.minimum(target, ml.hi))
    dh = hi.step(0.0, np.zeros(16), np.zeros(16), np.zeros(16))
    dl = lo.step(0.0, np.zeros(16), np.zeros(16), np.zeros(16))
    dc = hi.dc
    assert np.all(dh.mode[dc] == DRIVE)
    assert np.all(dl.f_max[dc] < dh.f_max[dc]) and np.all(dl.v_target[dc] < dh.v_target[dc])
    assert np.all(dh.f_max[dc] > 0)


def test_pid_anti_windup_keeps_the_integral_bounded():
    ml = _layer()
    ml.set_targets(ml.hi)
    for k in range(2000):  # 4 s of saturated error at 500 Hz, actuator stuck at 0
        ml.step(k * 1e-3, np.zeros(16), np.zeros(16), np.zeros(16))
    assert np.all(np.abs(ml.integral * ml.ki) <= ml.i_limit + 1e-12)
    assert np.all(np.abs(ml.duty[ml.dc]) <= ml.duty_limit[ml.dc])


def test_encoder_quantises_at_counts_times_ratio():
    ml = _layer()
    a = np.full(16, 0.123456)
    d = ml.step(0.0, a, np.zeros(16), np.zeros(16))
    step = 1.0 / ml.counts_per_rad
    assert np.all(np.abs(d.a_measured - a) <= step / 2 + 1e-15)
    # 28 counts x 100.37 x 20 per PIP crank revolution
    i = ml.names.index("index_pip")
    assert ml.counts_per_rad[i] * 2 * np.pi == pytest.approx(28 * 100.37 * 20)


def test_firmware_runs_at_its_own_rate():
    ml = _layer()
    ml.set_targets(np.radians(np.full(16, 30.0)).clip(ml.lo, ml.hi))
    duties = []
    for k in range(10):  # 1 kHz physics, 500 Hz firmware: duty changes every other step
        a = np.full(16, 1e-3 * k)
        duties.append(ml.step(k * 1e-3, a, np.zeros(16), np.zeros(16)).duty.copy())
    same = [np.array_equal(duties[k], duties[k + 1]) for k in range(0, 9, 2)]
    assert all(same)
