"""The 16-channel motor layer: firmware PID, encoders, H-bridges, gearmotors, worms, servos.

Pure numpy; the simulator (:mod:`dexgrasp.sim`) asks it, every physics step, how each actuator
drives its mechanism. The answer is a *drive law* per actuator, in actuator coordinates:

``v_target`` [rad/s] and ``f_max`` [N m]
    a velocity-controlled constraint: the mechanism moves at ``v_target`` unless that takes
    more than ``f_max``; then it stalls. For a DC channel ``f_max`` is the gearmotor's stall
    torque at the present duty and ``v_target`` the speed on its linear torque-speed line for
    the load it carried in the last step (quasi-static), so stall at contact is limited by the
    motor through the linkage, and the speed falls with load.
``mode``
    ``DRIVE``, or ``HOLD``: ``v_target = 0`` with ``f_max`` the holding limit. A worm channel
    holds whenever it is unpowered or its load would back-drive it (self-locking: the load is
    held up to the wheel's tooth strength, whatever the motor does). A spur-geared channel
    (MCP) unpowered holds only its gearbox friction; a servo is back-driven above its stall
    torque.

The firmware runs at ``controller.firmware_rate_hz``, separate from the physics step: the PID
sees the encoder count (quantised at ``encoder_counts_per_motor_rev x gear ratio``) and its
duty is held between updates (zero-order hold), as on the ESP32.

Torque-limited channels (:meth:`MotorLayer.set_torque_limits`): the firmware caps a DC
channel's duty so that its stall torque at the actuator (motor current at zero speed,
``(duty V_s - V_drop) / (R + R_drop)``, through the gearbox and the worm) is at most the
limit. A digit then presses with at most that torque wherever it stalls, instead of with the
PID's output for an angle error, which is what a pinch of a light object needs. The cap is
open loop on the motor model: the L9110S bridges sense no current, so on the hand the figure
is as good as the motor's resistance (copper: +0.39 %/K) and the bridge's drop. A worm channel
still holds a load that would back-drive it up to its tooth strength; the cap limits what it
pushes with, not what it holds. Servos take no torque command.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from dexgrasp.actuation.drivetrain import GearMotor, HBridge, WormStage
from dexgrasp.hand.names import ACTUATOR_NAMES

__all__ = ["MotorLayer", "Drive", "DRIVE", "HOLD", "SERVO"]

DRIVE, HOLD, SERVO = 0, 1, 2
_SERVO_GAIN = 115.0  # [1/s] servo's internal P loop: speed limit reached beyond ~5 deg error
_SERVO_UNPOWERED_HOLD = 0.2  # [estimate] fraction of stall torque an unpowered servo resists
_EPS_V = 0.02        # [rad/s] "moving backwards" threshold for the back-drive test


@dataclass
class Drive:
    """What the motor layer asks of the mechanisms this step (arrays of 16, actuator space)."""

    v_target: np.ndarray
    f_max: np.ndarray
    mode: np.ndarray
    duty: np.ndarray
    current_a: np.ndarray
    a_measured: np.ndarray


class MotorLayer:
    """All 16 actuators. ``step`` once per physics step; ``set_targets`` any time."""

    def __init__(self, spec, *, supply_voltage: float | None = None, powered: bool = True):
        acts = spec.actuators
        self.names = ACTUATOR_NAMES
        self.is_servo = np.array([a.type == "servo" for a in acts])
        self.has_worm = np.array([a.type == "dc_motor_worm" for a in acts])
        self.dc = ~self.is_servo
        dc_specs = [spec.motors[a.motor] if a.motor else spec.motors[next(iter(spec.motors))]
                    for a in acts]
        self.motor = GearMotor.from_specs(dc_specs)
        self.bridge = HBridge.from_spec(spec.driver, supply_voltage)
        self.worm = WormStage.from_spec(spec.worm)
        c = spec.controller
        self.rate_hz = c["firmware_rate_hz"]
        self.kp, self.ki, self.kd = c["kp_duty_per_rad"], c["ki_duty_per_rad_s"], \
            c["kd_duty_s_per_rad"]
        self.i_limit = c["integral_limit_duty"]
        self.duty_limit = np.array([c["duty_limit_phi6"] if a.motor and "phi6" in a.motor
                                    else c["duty_limit"] for a in acts])
        # ratios from actuator to motor shaft, and worm factors
        n_w = np.where(self.has_worm, self.worm.ratio, 1.0)
        self.ratio = self.motor.gear_ratio * n_w
        self.eta_stage = np.where(self.has_worm, self.worm.eta_forward, 1.0)
        cpr = np.array([s["encoder_counts_per_motor_rev"] for s in dc_specs])
        self.counts_per_rad = cpr * self.ratio / (2 * np.pi)
        s = spec.servo
        self.servo_stall = s["stall_torque_nm_at_8v4"] * s["supply_voltage_v"] / 8.4
        self.servo_speed = s["speed_rad_s"]
        self.servo_deadband = np.radians(s["deadband_us"] / s["us_per_deg"])
        # unpowered holding limit: a self-locking worm holds up to its tooth strength; a
        # back-drivable one only the gearmotor's friction through the reverse worm efficiency
        if self.worm.self_locking:
            worm_hold = self.worm.holding_torque_nm
        else:
            worm_hold = np.minimum(self.motor.backdrive_torque() * self.worm.ratio /
                                   self.worm.eta_reverse, self.worm.holding_torque_nm)
        hold = np.where(self.has_worm, worm_hold, self.motor.backdrive_torque())
        self.hold_torque = np.where(self.is_servo, self.servo_stall, hold)
        self._stage = np.where(self.has_worm, self.worm.ratio * self.worm.eta_forward, 1.0)
        self._r_total = self.motor.resistance_ohm + self.bridge.drop_ohm
        self._v_fric = self.motor.kt * self.motor.no_load_current_a * self._r_total
        self._ke_ratio = self.motor.ke * self.ratio
        self.lo = np.array([a.min for a in acts])
        self.hi = np.array([a.max for a in acts])
        self.powered = np.full(16, bool(powered))
        self.duty_cap = np.ones(16)
        self.reset(np.zeros(16))

    # ---- state ---------------------------------------------------------------------------
    def reset(self, a0) -> None:
        a0 = np.asarray(a0, dtype=float)
        self.target = np.clip(a0.copy(), self.lo, self.hi)
        self.integral = np.zeros(16)
        self.prev_meas = self._encoder(a0)
        self.duty = np.zeros(16)
        self.mode = np.full(16, DRIVE)
        self.mode[self.is_servo] = SERVO
        self._t_next = 0.0

    _STATE = ("target", "integral", "prev_meas", "duty", "mode", "_t_next", "powered",
              "duty_cap")

    def snapshot(self) -> dict:
        """The firmware and drive state, to :meth:`restore` later (with a simulator state)."""
        return {k: np.copy(getattr(self, k)) for k in self._STATE}

    def restore(self, snap: dict) -> None:
        for k in self._STATE:
            v = np.copy(snap[k])
            setattr(self, k, float(v) if k == "_t_next" else v)

    def set_targets(self, a_target) -> None:
        """Actuator targets [rad], clipped to the actuator limits (as the firmware does)."""
        self.target = np.clip(np.asarray(a_target, dtype=float), self.lo, self.hi)

    def set_powered(self, powered) -> None:
        """Power per channel (bool or array of 16); an unpowered channel has zero duty."""
        self.powered = np.broadcast_to(np.asarray(powered, dtype=bool), (16,)).copy()

    def stall_torque(self, duty=None) -> np.ndarray:
        """Actuator-space stall torque [N m] of each channel: a DC channel's zero-speed
        current at ``duty`` (16, or broadcast; default its duty limit) through the gearbox and
        the worm; a servo's stall torque at its supply."""
        d = self.duty_limit if duty is None else np.broadcast_to(
            np.asarray(duty, dtype=float), (16,))
        return np.where(self.is_servo, self.servo_stall,
                        self._dc_stall(self.bridge.drive_voltage(d)))

    def _dc_stall(self, v_drive) -> np.ndarray:
        """DC stall torque [N m] at the actuator for drive voltage ``v_drive`` [V]."""
        return np.abs(self.motor.output_torque(v_drive / self._r_total)) * self._stage

    def set_torque_limits(self, limits) -> None:
        """Per-channel drive torque limits [N m] at the actuator (16; ``inf`` or NaN: none).

        Each DC channel's duty is capped where its stall torque equals the limit (the
        inverse of :meth:`stall_torque`, then the PWM register's truncation keeps it at or
        below); a limit at or above the channel's stall torque at its duty limit changes
        nothing. Servo channels ignore it (see the module docstring)."""
        lim = np.broadcast_to(np.asarray(limits, dtype=float), (16,))
        lim = np.where(np.isnan(lim), np.inf, lim)
        if np.any(lim < 0):
            raise ValueError("torque limits must be >= 0")
        gear = self.motor.gear_ratio * self.motor.gear_efficiency * self._stage
        i = np.where(np.isfinite(lim), lim / gear + self.motor.friction_torque, 0.0) \
            / self.motor.kt
        duty = (i * self._r_total + self.bridge.drop_v) / self.bridge.supply_v
        self.duty_cap = np.where(np.isfinite(lim) & self.dc, np.minimum(duty, 1.0), 1.0)

    def _encoder(self, a):
        return np.round(a * self.counts_per_rad) / self.counts_per_rad

    # ---- firmware --------------------------------------------------------------------------
    def _firmware(self, a_meas) -> None:
        dt = 1.0 / self.rate_hz
        err = self.target - a_meas
        deriv = (a_meas - self.prev_meas) / dt
        self.prev_meas = a_meas
        i_max = self.i_limit / self.ki
        integral = np.clip(self.integral + err * dt, -i_max, i_max)
        u = self.kp * err + self.ki * integral - self.kd * deriv
        limit = np.minimum(self.duty_limit, self.duty_cap)
        sat = np.abs(u) > limit
        # conditional integration (anti-windup): freeze the integral while saturated onwards
        keep = ~(sat & (np.sign(u) == np.sign(err)))
        self.integral = np.where(keep, integral, self.integral)
        duty = np.clip(u, -limit, limit)
        self.duty = np.where(self.powered & self.dc, self.bridge.quantize(duty), 0.0)

    # ---- per physics step ----------------------------------------------------------------
    def step(self, t: float, a, a_dot, applied_torque) -> Drive:
        """Drive law at time ``t`` [s] from the mechanism state (actuator space).

        ``a`` [rad], ``a_dot`` [rad/s]: true actuator angles and speeds; ``applied_torque``
        [N m]: the torque the drive applied about each actuator coordinate in the last step
        (from the simulator), used for the worm's stuck/driving decision.
        """
        a = np.asarray(a, dtype=float)
        a_meas = self._encoder(a)
        if t + 1e-12 >= self._t_next:
            self._firmware(a_meas)
            self._t_next += 1.0 / self.rate_hz
        duty = self.duty
        w_motor = a_dot * self.ratio
        v_drive = self.bridge.drive_voltage(duty)
        i = self.motor.current(v_drive, w_motor, self.bridge)
        # stall torque at this duty (speed 0), and the no-load speed, in actuator space
        stall = self._dc_stall(v_drive)
        s = np.sign(v_drive)
        v_nl = np.where(s != 0, (v_drive - s * self._v_fric) / self._ke_ratio, 0.0)
        v_nl = np.where(np.sign(v_nl) == s, v_nl, 0.0)
        # the operating point on the torque-speed line for the load the drive carried in the
        # last step (quasi-static: the rotor's ~50 ms mechanical time constant is neglected)
        load = np.clip(applied_torque * s, 0.0, None)
        frac = np.clip(1.0 - load / np.where(stall > 0, stall, 1.0), 0.0, 1.0)
        powered = s != 0
        mode = np.where(powered, DRIVE, HOLD)
        if self.worm.self_locking:
            # a load that back-drives a powered worm channel is held (self-locking)
            was_hold = self.mode == HOLD
            saturated = load >= 0.999 * stall
            backdriven = (saturated & (a_dot * s < -_EPS_V)) | (was_hold & (load > stall))
            mode = np.where(self.has_worm & powered & backdriven, HOLD, mode)
        v_target = np.where(mode == DRIVE, v_nl * frac, 0.0)
        f_max = np.where(mode == DRIVE, stall, self.hold_torque)
        # servos: position loop inside the servo, speed- and torque-limited
        err = self.target - a
        v_servo = np.clip(_SERVO_GAIN * err, -self.servo_speed, self.servo_speed)
        v_servo = np.where(np.abs(err) < self.servo_deadband, 0.0, v_servo)
        servo_on = self.is_servo & self.powered
        v_target = np.where(self.is_servo, np.where(servo_on, v_servo, 0.0), v_target)
        # an unpowered servo is back-driven through its gear train's friction [estimate]
        f_max = np.where(self.is_servo, np.where(servo_on, self.servo_stall,
                                                 _SERVO_UNPOWERED_HOLD * self.servo_stall), f_max)
        mode = np.where(self.is_servo, SERVO, mode)
        self.mode = mode
        i = np.where(self.is_servo, 0.0, i)
        return Drive(v_target, f_max, mode, duty.copy(), i, a_meas)
