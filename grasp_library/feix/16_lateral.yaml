# yaml-language-server: $schema=../schema/posture.schema.json
# Feix #16 Lateral: kinematic first guess, tuned in simulation by
# `dexgrasp plan tune`. Frames and units: grasp_library/README.md.
feix: {id: 16, name: Lateral, category: intermediate, opposition: side, virtual_fingers: "2", thumb: adducted}
object: prim_card
hand_pose:            # the palm frame in the object frame
  position_mm: [-78.22, 122.51, -11.99]
  rpy_deg: [93.6, 12.8, 6.1]
approach:
  offset_mm: [-40, 0, 0]
  duration_s: 0.5
keyframes:
  - {stage: pregrasp, duration_s: 0.6, actuators_deg: {thumb_abd: 60, thumb_cmc: 0.56, index_abd: -0.0, index_mcp: 4.26, index_pip: 6.8, middle_abd: -0.0, middle_mcp: 110, middle_pip: 85, ring_abd: 0.0, ring_mcp: 110, ring_pip: 85, little_abd: 0.0, little_mcp: 110, little_pip: 85}}
  - {stage: grasp, duration_s: 1.0, actuators_deg: {thumb_cmc: 2.7, index_mcp: 30.9, index_pip: 49.2}}
  - {stage: squeeze, duration_s: 0.5, actuators_deg: {thumb_cmc: 42.7, thumb_mcp: 40.0, thumb_ip: 40.0, index_mcp: 70.9, index_pip: 89.02}}
expected_contacts:
  - {vf: 1, links: [thumb_metacarpal, thumb_proximal, thumb_distal], min: 1}
  - {vf: 2, links: [index_proximal, index_middle, index_distal], min: 1, min_digits: 1}
notes: >-
  Lateral pinch: a card pinched between the thumb pad and the radial side of the curled index
  finger's middle phalanx (the index is adducted towards the middle finger and curled, as in
  Kapandji location 1); the card sticks out palmar-distally. Kinematic search: links within 1
  mm of the object at the grasp keyframe: index_middle, index_proximal, thumb_distal. Tuned by
  `dexgrasp plan tune` (protocol dexgrasp, seed 0, 9 screened rollouts): squeeze 40 deg,
  offset (4.0, 0.0, 0.0) mm, finger abduction x0, thumb_abd +0 deg; full-protocol result PASS.
  Approach cleared by `dexgrasp plan approach` (margin 2.5 mm, palm 0.5 mm; closest -25.9 mm
  before, +2.5 mm after): opened the pregrasp thumb x0.34, index x0.15.
