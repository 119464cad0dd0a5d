# yaml-language-server: $schema=../schema/posture.schema.json
# Feix #10 Power Disk: first-guess posture (kinematic contact search, not yet
# tuned in simulation). Frames and units: grasp_library/README.md.
feix: {id: 10, name: Power Disk, category: power, opposition: palm, virtual_fingers: "2-5", thumb: abducted}
object: prim_disc_70
hand_pose:            # the palm frame in the object frame
  position_mm: [92.5, 0, -25.1]
  rpy_deg: [0, -90, 0]
approach:
  offset_mm: [-40, 0, 0]
  duration_s: 0.5
keyframes:
  - {stage: pregrasp, duration_s: 0.6, actuators_deg: {thumb_abd: 30, thumb_cmc: 90, index_abd: 25, index_mcp: 10, middle_abd: 8, middle_mcp: 10, ring_abd: 8, ring_mcp: 10, little_abd: 25, little_mcp: 10}}
  - {stage: grasp, duration_s: 1.0, actuators_deg: {thumb_cmc: 45.9, thumb_ip: 80, index_mcp: 26.2, index_pip: 89, middle_mcp: 16.5, middle_pip: 89, ring_mcp: 13.9, ring_pip: 67.5, little_mcp: 18.2, little_pip: 87.2}}
  - {stage: squeeze, duration_s: 0.5, actuators_deg: {thumb_cmc: 41.9, thumb_ip: 80, index_mcp: 30.2, index_pip: 89, middle_mcp: 20.5, middle_pip: 89, ring_mcp: 17.9, ring_pip: 71.5, little_mcp: 22.2, little_pip: 89}}
expected_contacts:
  - {vf: 1, links: [palm, thumb_metacarpal, thumb_proximal, thumb_distal], min: 2}
  - {vf: 2, links: [index_proximal, index_middle, index_distal, middle_proximal, middle_middle, middle_distal, ring_proximal, ring_middle, ring_distal, little_proximal, little_middle, little_distal], min: 4, min_digits: 4}
notes: >-
  Power disk: a 70 mm disc flat on the palm, the spread fingers curl over its rim and press
  the outer face; the abducted thumb braces the rim on the proximal-radial side. Kinematic
  search: links within 1 mm of the object at the grasp keyframe: index_proximal,
  little_middle, little_proximal, middle_distal, middle_middle, middle_proximal, palm,
  ring_middle, ring_proximal, thumb_metacarpal, thumb_proximal.
