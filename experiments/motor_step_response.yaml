# Motor step response: a position step (20% -> 70% of the range) on each of the 16 actuators
# through the firmware PID (DC motors) or the servo's own loop (abduction servos).
experiment: motor_step_response
name: motor_step_response
description: Step response of every actuator, free motion, 12 V
seed: 0
hand:
  spec: builtin
  supply_voltage: 12.0      # [V]
params:
  start_fraction: 0.2
  end_fraction: 0.7
  duration_s: 2.0           # [s]
world:
  overrides:
    # a motor-level test in free motion: with 2 mm between fingers, a step on one finger's
    # abduction servo would otherwise run it into its neighbour (reported in the manifest)
    self_collision: false
