# yaml-language-server: $schema=../schema/posture.schema.json
# Feix #11 Power Sphere: first-guess posture (kinematic contact search, not yet
# tuned in simulation). Frames and units: grasp_library/README.md.
feix: {id: 11, name: Power Sphere, category: power, opposition: palm, virtual_fingers: "2-5", thumb: abducted}
object: prim_sphere_70
hand_pose:            # the palm frame in the object frame
  position_mm: [-52.6, 12.5, -72.5]
  rpy_deg: [0, 0, 0]
approach:
  offset_mm: [-40, 0, 0]
  duration_s: 0.5
keyframes:
  - {stage: pregrasp, duration_s: 0.6, actuators_deg: {thumb_abd: 30, thumb_cmc: 90, index_abd: 25, index_mcp: 10, middle_abd: 8, middle_mcp: 10, ring_abd: 8, ring_mcp: 10, little_abd: 25, little_mcp: 10}}
  - {stage: grasp, duration_s: 1.0, actuators_deg: {thumb_cmc: 83, thumb_ip: 80, index_mcp: 120, index_pip: 75.3, middle_mcp: 120, middle_pip: 45.7, ring_mcp: 91.1, ring_pip: 40.1, little_mcp: 82.2, little_pip: 41}}
  - {stage: squeeze, duration_s: 0.5, actuators_deg: {thumb_cmc: 79, thumb_ip: 80, index_mcp: 120, index_pip: 79.3, middle_mcp: 120, middle_pip: 49.7, ring_mcp: 95.1, ring_pip: 44.1, little_mcp: 86.2, little_pip: 45}}
expected_contacts:
  - {vf: 1, links: [palm, thumb_metacarpal, thumb_proximal, thumb_distal], min: 2}
  - {vf: 2, links: [index_proximal, index_middle, index_distal, middle_proximal, middle_middle, middle_distal, ring_proximal, ring_middle, ring_distal, little_proximal, little_middle, little_distal], min: 4, min_digits: 4}
notes: >-
  Power sphere: a 70 mm sphere in the palm, fingers spread and wrapped around it, the
  abducted thumb closing from below. Kinematic search: links within 1 mm of the object at
  the grasp keyframe: index_distal, little_distal, little_middle, little_proximal,
  middle_distal, palm, ring_distal, ring_middle, ring_proximal, thumb_proximal.
