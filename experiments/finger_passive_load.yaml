# Finger passive load (paper Fig. 6c): motors unpowered, a pull on the middle phalanx rising
# until the finger gives way. Paper: about 65 N. The first scenario (MCP straight against its
# end stop, PIP flexed 45 deg, pull in extension) is the reported max_held_force_n; the others
# show what holds with the MCP flexed.
experiment: finger_passive_load
name: finger_passive_load
description: Unpowered index finger under a rising pull on the middle phalanx
seed: 0
hand:
  spec: builtin
params:
  finger: index
  rate_n_s: 25.0            # [N/s]
  max_force_n: 200.0        # [N]
  give_way_deg: 3.0         # [deg]
