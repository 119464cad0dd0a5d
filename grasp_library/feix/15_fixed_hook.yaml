# yaml-language-server: $schema=../schema/posture.schema.json
# Feix #15 Fixed Hook: kinematic first guess, tuned in simulation by
# `dexgrasp plan tune`. Frames and units: grasp_library/README.md.
feix: {id: 15, name: Fixed Hook, category: power, opposition: palm, virtual_fingers: "2-5", thumb: adducted}
object: prim_hook_bar
hand_pose:            # the palm frame in the object frame
  position_mm: [-20.0, -125.0, 0.0]
  rpy_deg: [-90.0, 0.0, 0.0]
approach:
  offset_mm: [-40, 0, 0]
  duration_s: 0.5
keyframes:
  - {stage: pregrasp, duration_s: 0.6, actuators_deg: {thumb_cmc: 60}}
  - {stage: grasp, duration_s: 1.0, actuators_deg: {index_pip: 82.3, middle_pip: 82.72, ring_pip: 55.69, little_pip: 24.51, index_mcp: 0.65, middle_mcp: 0.46, ring_mcp: 0.01, little_mcp: 0.0}}
  - {stage: squeeze, duration_s: 0.5, actuators_deg: {index_mcp: 5.65, index_pip: 87.3, middle_mcp: 5.46, middle_pip: 87.72, ring_mcp: 5.01, ring_pip: 60.69, little_mcp: 5.0, little_pip: 29.51}}
expected_contacts:
  - {vf: 2, links: [index_middle, index_distal, middle_middle, middle_distal, ring_middle, ring_distal, little_middle, little_distal], min: 4, min_digits: 4}
notes: >-
  Fixed hook: a 20 mm bar hangs in the flexed middle and distal phalanges (MCPs extended,
  PIP/DIP flexed), palm and thumb free; the thumb is tucked across the palm below the bar. The
  bar would hang under gravity: the squeeze only tightens the hook. Kinematic search: links
  within 1 mm of the object at the grasp keyframe: index_distal, index_middle, little_middle,
  middle_distal, middle_middle, ring_middle. Tuned by `dexgrasp plan tune` (protocol dexgrasp,
  seed 0, 5 screened rollouts): squeeze file deg, offset (0.0, 0.0, 0.0) mm, finger abduction
  x1, thumb_abd +0 deg, squeeze 5 deg past where index_mcp, index_pip, middle_mcp, middle_pip,
  ring_mcp, ring_pip, little_mcp, little_pip stalled; full-protocol result FAIL: VF2: 0 of
  ['index_middle', 'index_distal', 'middle_middle', 'middle_distal', 'ring_middle',
  'ring_distal', 'little_middle', 'little_distal'] touch the object (none; digits none), need
  4 link(s) on 4 digit(s); disturbance +x: object prim_hook_bar flung away; disturbance -x:
  object prim_hook_bar ....
