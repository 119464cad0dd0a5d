# The everyday objects of objects/catalog.yaml (category daily, 57 of them; the paper grasps
# 46) on the opposed-thumb design variant (dexgrasp/hand/data/dexlink_opposed_thumb.yaml, made
# by `dexgrasp design thumb-mount`): the same protocol and objects as
# experiments/daily_objects.yaml (the built-in hand). Postures: grasp_library/daily_opposed_thumb,
# built by `dexgrasp plan daily --spec dexgrasp/hand/data/dexlink_opposed_thumb.yaml --library
# grasp_library/feix_opposed_thumb --prefer-passing RUN` (each object gets the first of its
# catalog types whose posture passed in a feix_opposed_thumb run, adapted from that library and
# tuned for this hand; the round fruit and balls re-planned by `plan wrap --spec`; recipe in
# grasp_library/README.md). Compare with daily_objects by `dexgrasp compare RUN_A RUN_B --by
# object` (without --by object it pairs trials by file name, i.e. only where both hands grasp
# an object with the same type).
experiment: grasp_set
name: daily_opposed_thumb
description: Everyday objects on the opposed-thumb variant, default protocol
seed: 0
hand:
  spec: ../dexgrasp/hand/data/dexlink_opposed_thumb.yaml   # relative to this file
  supply_voltage: 12.0      # [V]
params:
  library: grasp_library/daily_opposed_thumb
  protocol: dexgrasp
  render: true
  pose_noise_mm: 2.0
