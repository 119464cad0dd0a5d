"""DC gearmotor, H-bridge and worm stage models (pure numpy, vectorised over channels).

Everything is in the actuator coordinate of :mod:`dexgrasp.kinematics` (crank or worm-wheel
angle [rad], torque about it [N m]) unless the name says ``motor``. Conventions:

* H-bridge (L9110S class): ``V_motor = duty * V_supply - sign(duty) * (V_drop + R_drop * |i|)``
  while driving; below the drop nothing flows. So the motor current is
  ``i = (duty V_s - sign V_drop - K_e w_m) / (R + R_drop)``.
* Motor: ``tau_m = K_t i - K_t I_0 sign(w)``; the gearbox multiplies by ``N_g eta_g``.
  The electrical time constant (L/R ~ 0.1 ms) is far below the firmware period and is
  neglected; rotor inertia is reported, not simulated (the drive is quasi-static, see
  :mod:`dexgrasp.actuation.motor_layer`).
* Worm stage: lead angle ``tan(lambda) = m / d_1`` (single start); forward efficiency
  ``eta_f = (cos phi_n - mu tan lambda) / (cos phi_n + mu cot lambda)``, back-drive efficiency
  ``eta_r = (cos phi_n - mu cot lambda) / (cos phi_n + mu tan lambda)``; ``eta_r <= 0`` means
  self-locking (shared/reference/actuators.md Sec. 5). Its holding limit is the wheel's tooth
  bending strength (Lewis): ``F_t = sigma b m Y`` at the wheel's pitch radius ``m z / 2``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

__all__ = ["HBridge", "GearMotor", "WormStage"]


@dataclass(frozen=True)
class HBridge:
    """PWM H-bridge. ``supply_v`` [V], ``duty_bits``, drop model [V], [ohm], limit [A]."""

    supply_v: float
    duty_bits: int
    drop_v: float
    drop_ohm: float
    current_limit_a: float

    @classmethod
    def from_spec(cls, d: dict, supply_voltage: float | None = None) -> HBridge:
        return cls(supply_voltage if supply_voltage is not None else d["supply_voltage_v"],
                   int(d["duty_bits"]), d["drop_v"], d["drop_ohm"], d["current_limit_a"])

    def quantize(self, duty):
        """Duty in [-1, 1] to the PWM register: ``2**bits - 1`` steps per direction, truncated
        towards zero (an integer compare register never exceeds the requested duty)."""
        steps = 2 ** self.duty_bits - 1
        d = np.clip(duty, -1.0, 1.0) * steps
        return np.sign(d) * np.floor(np.abs(d) + 1e-9) / steps

    def drive_voltage(self, duty):
        """Open-circuit drive voltage ``duty V_s - sign(duty) V_drop`` [V], 0 below the drop."""
        v = duty * self.supply_v
        return np.where(np.abs(v) > self.drop_v, v - np.sign(v) * self.drop_v, 0.0)


@dataclass(frozen=True)
class GearMotor:
    """Brushed DC motor + spur/planetary gearbox; arrays of channels are allowed."""

    resistance_ohm: np.ndarray
    kt: np.ndarray          # [N m / A]
    ke: np.ndarray          # [V s / rad]
    no_load_current_a: np.ndarray
    rotor_inertia: np.ndarray
    gear_ratio: np.ndarray
    gear_efficiency: np.ndarray
    gearbox_limit_nm: np.ndarray

    @classmethod
    def from_specs(cls, specs: list[dict]) -> GearMotor:
        def col(k):
            return np.array([s[k] for s in specs], dtype=float)
        return cls(col("resistance_ohm"), col("torque_constant_nm_per_a"),
                   col("back_emf_v_s_per_rad"), col("no_load_current_a"),
                   col("rotor_inertia_kg_m2"), col("gear_ratio"), col("gear_efficiency"),
                   col("gearbox_torque_limit_nm"))

    def current(self, v_drive, w_motor, bridge: HBridge):
        """Motor current [A] for drive voltage [V] and motor speed [rad/s]."""
        i = (v_drive - self.ke * w_motor) / (self.resistance_ohm + bridge.drop_ohm)
        return np.where(v_drive == 0.0, 0.0, i)

    @property
    def friction_torque(self):
        """Brush and bearing friction at the motor shaft [N m]: ``K_t I_0``."""
        return self.kt * self.no_load_current_a

    def output_torque(self, current):
        """Gearbox output torque [N m] from motor current, friction subtracted."""
        tau_m = self.kt * current
        tau_m = np.sign(tau_m) * np.maximum(np.abs(tau_m) - self.friction_torque, 0.0)
        return tau_m * self.gear_ratio * self.gear_efficiency

    def backdrive_torque(self):
        """Static torque at the gearbox output that back-drives the unpowered motor [N m].

        Back-driving must overcome the motor friction through the reverse gear train, whose
        efficiency we take equal to the forward one: ``K_t I_0 N / eta``.
        """
        return self.friction_torque * self.gear_ratio / self.gear_efficiency


@dataclass(frozen=True)
class WormStage:
    """Single-start worm and wheel: ratio, efficiencies and holding strength."""

    ratio: float
    eta_forward: float
    eta_reverse: float
    holding_torque_nm: float
    lead_angle: float

    @classmethod
    def from_spec(cls, w: dict) -> WormStage:
        m = w["module_mm"] * 1e-3
        lam = np.arctan(m / (w["worm_pitch_diameter_mm"] * 1e-3))
        phi = np.radians(w["pressure_angle_deg"])
        mu = w["friction_coefficient"]
        eta_f = (np.cos(phi) - mu * np.tan(lam)) / (np.cos(phi) + mu / np.tan(lam))
        eta_r = (np.cos(phi) - mu / np.tan(lam)) / (np.cos(phi) + mu * np.tan(lam))
        force = (w["allowable_bending_stress_mpa"] * 1e6 * w["face_width_mm"] * 1e-3 * m
                 * w["lewis_form_factor"])
        hold = force * m * w["wheel_teeth"] / 2.0
        return cls(float(w["wheel_teeth"]), float(eta_f), float(eta_r), float(hold), float(lam))

    @property
    def self_locking(self) -> bool:
        return self.eta_reverse <= 0.0
