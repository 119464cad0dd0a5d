# yaml-language-server: $schema=../schema/posture.schema.json
# Feix #17 Index Finger Extension: kinematic first guess, tuned in simulation by
# `dexgrasp plan tune`. Frames and units: grasp_library/README.md.
feix: {id: 17, name: Index Finger Extension, category: power, opposition: palm, virtual_fingers: "3-5", thumb: adducted, vf3: "2"}
object: prim_tool_handle
hand_pose:            # the palm frame in the object frame
  position_mm: [-35.5, 40.4, -35.8]
  rpy_deg: [35.0, 0.0, 0.0]
approach:
  offset_mm: [-40, 0, 0]
  duration_s: 0.5
keyframes:
  - {stage: pregrasp, duration_s: 0.6, actuators_deg: {thumb_abd: -8.0, index_abd: -0.0, middle_mcp: 10, ring_mcp: 10, little_mcp: 10}}
  - {stage: grasp, duration_s: 1.0, actuators_deg: {index_mcp: 46, middle_mcp: 106.1, middle_pip: 84.5, ring_mcp: 120, ring_pip: 88.6, little_mcp: 120, little_pip: 89, thumb_abd: -8.0}}
  - {stage: squeeze, duration_s: 0.5, actuators_deg: {index_mcp: 50, middle_mcp: 110.1, middle_pip: 88.5, ring_mcp: 120, ring_pip: 89, little_mcp: 120, little_pip: 89, thumb_abd: -8.0}}
expected_contacts:
  - {vf: 1, links: [palm, thumb_metacarpal, thumb_proximal, thumb_distal], min: 1}
  - {vf: 2, links: [middle_proximal, middle_middle, middle_distal, ring_proximal, ring_middle, ring_distal, little_proximal, little_middle, little_distal], min: 3, min_digits: 3}
  - {vf: 3, links: [index_proximal, index_middle, index_distal], min: 1, min_digits: 1}
notes: >-
  Index finger extension: a 25 mm handle held diagonally by middle, ring and little against
  the palm, the index extended along the handle (VF3) and the thumb on its side. Weak first
  guess: the kinematic search did not bring the index or the palm onto the handle. Kinematic
  search: links within 1 mm of the object at the grasp keyframe: middle_distal,
  middle_proximal, ring_distal. Not reached kinematically: VF1, VF3 (to tune in simulation).
  Tuned by `dexgrasp plan tune` (protocol dexgrasp, seed 0, 9 screened rollouts): squeeze file
  deg, offset (0.0, 0.0, 0.0) mm, finger abduction x0, thumb_abd +12 deg; full-protocol result
  FAIL: VF1: 0 of ['palm', 'thumb_metacarpal', 'thumb_proximal', 'thumb_distal'] touch the
  object (none; digits none), need 1 link(s) on 1 digit(s); VF2: 0 of ['middle_proximal',
  'middle_middle', 'middle_distal', 'ring_proximal', 'ring_middle', 'ring_distal',
  'little_proximal', 'little_middle', 'little_dist.
