# Fingertip force (paper Sec. Force and Load Performance, Fig. 6a-b).
# The index finger presses a rigid plate on a simulated force sensor: MCP and PIP motors flex
# at the rated 12 V, hold about 1 s, return; 8 cycles. Paper: above 6 N in every cycle.
experiment: fingertip_force
name: fingertip_force
description: Index fingertip force against a rigid plate, 8 press cycles at 12 V
seed: 0
hand:
  spec: builtin
  supply_voltage: 12.0      # [V] motor supply of the H-bridges
params:
  finger: index
  cycles: 8
  press_s: 1.6
  return_s: 1.2
