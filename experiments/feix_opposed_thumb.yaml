# The pad-opposition Feix types on the opposed-thumb design variant
# (dexgrasp/hand/data/dexlink_opposed_thumb.yaml, made by `dexgrasp design thumb-mount`): the
# same default protocol as experiments/feix_taxonomy.yaml, postures from
# grasp_library/feix_opposed_thumb (ported from grasp_library/feix by `dexgrasp plan thumb`,
# `dexgrasp plan pad` and `dexgrasp plan tune --spec`; recipe in grasp_library/README.md).
# Compare with the same types on the built-in hand in feix_taxonomy.
experiment: grasp_set
name: feix_opposed_thumb
description: Pad-opposition Feix postures on the opposed-thumb variant, default protocol
seed: 0
hand:
  spec: ../dexgrasp/hand/data/dexlink_opposed_thumb.yaml   # relative to this file
  supply_voltage: 12.0      # [V]
params:
  library: grasp_library/feix_opposed_thumb
  protocol: dexgrasp
  render: true
