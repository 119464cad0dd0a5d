# yaml-language-server: $schema=../schema/posture.schema.json
# Feix #19 Distal Type: first-guess posture (kinematic contact search, not yet
# tuned in simulation). Frames and units: grasp_library/README.md.
feix: {id: 19, name: Distal Type, category: power, opposition: pad, virtual_fingers: "2-5", thumb: abducted}
object: prim_scissors_large
hand_pose:            # the palm frame in the object frame
  position_mm: [-16, 50, -146]
  rpy_deg: [0, 0, -90]
approach:
  offset_mm: [-40, 0, 0]
  duration_s: 0.5
keyframes:
  - {stage: pregrasp, duration_s: 0.6, actuators_deg: {thumb_abd: 45, thumb_cmc: 5, index_mcp: 10, middle_mcp: 10, ring_mcp: 10, little_mcp: 10}}
  - {stage: grasp, duration_s: 1.0, actuators_deg: {thumb_cmc: 12.6, thumb_mcp: 3.8, thumb_ip: 1.9, index_mcp: 19, index_pip: 17.9, middle_mcp: 22.6, middle_pip: 12.6, ring_mcp: 44.2, ring_pip: 68.4, little_mcp: 109, little_pip: 89}}
  - {stage: squeeze, duration_s: 0.5, actuators_deg: {thumb_cmc: 16.6, thumb_mcp: 7.8, thumb_ip: 5.9, index_mcp: 23, index_pip: 21.9, middle_mcp: 26.6, middle_pip: 16.6, ring_mcp: 48.2, ring_pip: 72.4, little_mcp: 113, little_pip: 89}}
expected_contacts:
  - {vf: 1, links: [thumb_metacarpal, thumb_proximal, thumb_distal], min: 1}
  - {vf: 2, links: [index_middle, index_distal, middle_middle, middle_distal, ring_middle, ring_distal, little_middle, little_distal], min: 4, min_digits: 4}
notes: >-
  Distal type (scissors): first guess only holds the scissors' ring handles between the
  thumb and finger pads; threading thumb and fingers through the rings needs tuning in
  simulation. Kinematic search: links within 1 mm of the object at the grasp keyframe:
  index_distal, little_distal, middle_distal, ring_distal, ring_middle, thumb_distal,
  thumb_proximal.
