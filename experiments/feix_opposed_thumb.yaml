# All 33 Feix types on the opposed-thumb design variant
# (dexgrasp/hand/data/dexlink_opposed_thumb.yaml, made by `dexgrasp design thumb-mount`): the
# same default protocol as experiments/feix_taxonomy.yaml, postures from
# grasp_library/feix_opposed_thumb, ported from grasp_library/feix (the 15 pad types by
# `dexgrasp plan thumb`, `plan pad` and `plan tune --spec`; the 18 palm and side types by
# `plan thumb` alone, some then `plan tune --spec` or `plan approach --spec`; #11 re-planned by
# `plan wrap --spec`; recipe in
# grasp_library/README.md). Compare type by type with feix_taxonomy (the built-in hand).
experiment: grasp_set
name: feix_opposed_thumb
description: The 33 Feix postures on the opposed-thumb variant, default protocol
seed: 0
hand:
  spec: ../dexgrasp/hand/data/dexlink_opposed_thumb.yaml   # relative to this file
  supply_voltage: 12.0      # [V]
params:
  library: grasp_library/feix_opposed_thumb
  protocol: dexgrasp
  render: true
