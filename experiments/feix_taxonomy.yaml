# All 33 Feix grasp types (Feix et al., IEEE THMS 2016) through the default validation protocol
# (grasp_library/README.md): staged keyframes through the motor layer, python-fcl collision
# check, expected contacts per virtual finger, m g disturbances along six directions.
# The paper claims all 33; a miss is reported with its reason.
experiment: grasp_set
name: feix_taxonomy
description: The 33 Feix postures of grasp_library/feix, default protocol
seed: 0
hand:
  spec: builtin
  supply_voltage: 12.0      # [V]
params:
  library: grasp_library/feix
  protocol: dexgrasp
  render: true
