# Hand payload (paper Fig. 6d): the hand hooks a dumbbell handle, the motors are switched off,
# and the mass grows in steps to 10 kg and beyond (one trial per mass, so --workers helps).
# Paper: 10 kg without noticeable opening or slip.
experiment: hand_payload
name: hand_payload
description: Unpowered hook grasp of a dumbbell handle, 0.5 to 20 kg
seed: 0
hand:
  spec: builtin
  supply_voltage: 12.0      # [V] for closing; the hold is unpowered
params:
  masses_kg: [0.5, 1.0, 2.0, 4.0, 6.0, 8.0, 10.0, 12.0, 15.0, 20.0]
  handle_diameter_mm: 28.0
  max_opening_deg: 5.0
  max_slip_mm: 5.0
