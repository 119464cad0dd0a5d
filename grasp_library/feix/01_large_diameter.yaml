# yaml-language-server: $schema=../schema/posture.schema.json
# Feix #1 Large Diameter: first-guess posture (kinematic contact search, not yet
# tuned in simulation). Frames and units: grasp_library/README.md.
feix: {id: 1, name: Large Diameter, category: power, opposition: palm, virtual_fingers: "2-5", thumb: abducted}
object: prim_cylinder_large
hand_pose:            # the palm frame in the object frame
  position_mm: [-55.1, -85, 0]
  rpy_deg: [-90, 0, 0]
approach:
  offset_mm: [-40, 0, 0]
  duration_s: 0.5
keyframes:
  - {stage: pregrasp, duration_s: 0.6, actuators_deg: {thumb_abd: 60, thumb_cmc: 90, index_mcp: 10, middle_mcp: 10, ring_mcp: 10, little_mcp: 10}}
  - {stage: grasp, duration_s: 1.0, actuators_deg: {thumb_cmc: 74.6, thumb_ip: 80, index_mcp: 69.6, index_pip: 38.9, middle_mcp: 69.6, middle_pip: 38.9, ring_mcp: 52.2, ring_pip: 39.8, little_mcp: 37.5, little_pip: 38.6}}
  - {stage: squeeze, duration_s: 0.5, actuators_deg: {thumb_cmc: 70.6, thumb_ip: 80, index_mcp: 73.6, index_pip: 42.9, middle_mcp: 73.6, middle_pip: 42.9, ring_mcp: 56.2, ring_pip: 43.8, little_mcp: 41.5, little_pip: 42.6}}
expected_contacts:
  - {vf: 1, links: [palm, thumb_metacarpal, thumb_proximal, thumb_distal], min: 2}
  - {vf: 2, links: [index_proximal, index_middle, index_distal, middle_proximal, middle_middle, middle_distal, ring_proximal, ring_middle, ring_distal, little_proximal, little_middle, little_distal], min: 4, min_digits: 4}
notes: >-
  Power wrap of a 75 mm cylinder lying across the palm (axis along the palm's radial-ulnar
  direction). The four fingers wrap from the distal side with proximal, middle and distal
  phalanges; the abducted thumb comes from below (flexed out in front of the palm, CMC
  opening back onto the object) and closes the wrap on the proximal side. Kinematic search:
  links within 1 mm of the object at the grasp keyframe: index_distal, index_middle,
  index_proximal, little_distal, little_middle, little_proximal, middle_distal,
  middle_middle, middle_proximal, palm, ring_distal, ring_proximal, thumb_proximal.
