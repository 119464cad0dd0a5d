# The everyday objects of objects/catalog.yaml (category daily, 57 of them; the paper grasps
# 46), each with the first Feix type its catalog entry lists. Postures: grasp_library/daily,
# built by `dexgrasp plan daily` (each adapted from its type's posture in grasp_library/feix,
# then tuned in simulation). Protocol: the default one of grasp_library/README.md. The report
# gives the success rate per object and per grasp type. One trial per object at the nominal
# palm pose (about 47 min on two cores: 5576 CPU-s measured 2026-12-17); `--set trials=3` runs each posture three times,
# repeats 1 and 2 with the palm shifted by seeded Gaussian noise (pose_noise_mm per palm axis),
# for a robustness rate per object; run those with `--set params.protocol=guarded`, whose arm
# stops on contact (the default's drives a palm shifted into the object in with up to 2000 N,
# see grasp_library/README.md, "Validation protocol").
experiment: grasp_set
name: daily_objects
description: Everyday objects, each with its typical Feix grasp type, default protocol
seed: 0
hand:
  spec: builtin
  supply_voltage: 12.0      # [V]
params:
  library: grasp_library/daily
  protocol: dexgrasp
  render: true
  pose_noise_mm: 2.0
