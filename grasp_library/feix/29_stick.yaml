# yaml-language-server: $schema=../schema/posture.schema.json
# Feix #29 Stick: kinematic first guess, tuned in simulation by
# `dexgrasp plan tune`. Frames and units: grasp_library/README.md.
feix: {id: 29, name: Stick, category: intermediate, opposition: side, virtual_fingers: "2", thumb: adducted}
object: prim_stick
hand_pose:            # the palm frame in the object frame
  position_mm: [-7.3, -129.5, -133.1]
  rpy_deg: [94.2, -77.2, 179.5]
approach:
  offset_mm: [-40, 0, 0]
  duration_s: 0.5
keyframes:
  - {stage: pregrasp, duration_s: 0.6, actuators_deg: {thumb_abd: 60, thumb_cmc: 0.44, index_abd: -0.0, index_mcp: 22.85, index_pip: 40.99, middle_abd: -0.0, middle_mcp: 38.4, middle_pip: 29.67, ring_abd: 0.0, ring_mcp: 110, ring_pip: 85, little_abd: 0.0, little_mcp: 110, little_pip: 85}}
  - {stage: grasp, duration_s: 1.0, actuators_deg: {thumb_cmc: 0.04, index_mcp: 8.56, index_pip: 64.1, middle_mcp: 110.0, middle_pip: 85.0, thumb_mcp: 2.34, thumb_ip: 0.0}}
  - {stage: squeeze, duration_s: 0.5, actuators_deg: {thumb_cmc: 10.04, thumb_mcp: 12.34, thumb_ip: 10.0, index_mcp: 18.56, index_pip: 74.1, middle_mcp: 110.0, middle_pip: 85.0}}
expected_contacts:
  - {vf: 1, links: [thumb_metacarpal, thumb_proximal, thumb_distal], min: 1}
  - {vf: 2, links: [index_proximal, index_middle, index_distal], min: 1, min_digits: 1}
notes: >-
  Stick: a 12 mm stick pressed by the thumb pad against the radial side of the curled index
  (as in the lateral pinch), the stick running across the hand. Kinematic search: links within
  1 mm of the object at the grasp keyframe: index_middle, thumb_distal. Approach cleared by
  `dexgrasp plan approach` (margin 2.5 mm, palm 0.5 mm; closest +0.4 mm before, +2.5 mm
  after): opened the pregrasp thumb x0.26, index x0.92, middle x0.35. Tuned by `dexgrasp plan
  tune` (protocol dexgrasp, seed 0, 5 screened rollouts): squeeze file deg, offset (0.0, 0.0,
  0.0) mm, finger abduction x1, thumb_abd +0 deg, squeeze 10 deg past where thumb_cmc,
  thumb_mcp, thumb_ip, index_mcp, index_pip stalled; full-protocol result FAIL: VF1: 0 of
  ['thumb_metacarpal', 'thumb_proximal', 'thumb_distal'] touch the object (none; digits none),
  need 1 link(s) on 1 digit(s); VF2: 0 of ['index_proximal', 'index_middle', 'index_distal']
  touch the object (none; digits none), need 1 link(s) on 1 digit(s); disturbance +x: object
  prim_stick .... Pregrasp cleared by `dexgrasp plan pregrasp` (clearance 0.5 mm; the first
  keyframe put thumb_distal-index_proximal into each other, deepest 0.59 mm): index_mcp 25.69
  -> 22.85 deg.
