# The everyday objects of objects/catalog.yaml (category daily, 57 of them; the paper grasps
# 46), each with the first Feix type its catalog entry lists. Postures: grasp_library/daily,
# built by `dexgrasp plan daily` (each adapted from its type's posture in grasp_library/feix,
# then tuned in simulation). Protocol: the default one of grasp_library/README.md. Each
# posture runs `trials` times: repeat 0 at the nominal palm pose, the others with the palm
# shifted by seeded Gaussian noise (pose_noise_mm per palm axis), so the report gives a
# success rate per object and per grasp type.
experiment: grasp_set
name: daily_objects
description: Everyday objects, each with its typical Feix grasp type, default protocol
seed: 0
trials: 2
hand:
  spec: builtin
  supply_voltage: 12.0      # [V]
params:
  library: grasp_library/daily
  protocol: dexgrasp
  render: true
  pose_noise_mm: 2.0
