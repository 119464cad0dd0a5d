# yaml-language-server: $schema=../schema/posture.schema.json
# Feix #31 Ring: first-guess posture (kinematic contact search, not yet
# tuned in simulation). Frames and units: grasp_library/README.md.
feix: {id: 31, name: Ring, category: power, opposition: pad, virtual_fingers: "2", thumb: abducted}
object: prim_ring
hand_pose:            # the palm frame in the object frame
  position_mm: [-40, -150, 20]
  rpy_deg: [-90, 0, 0]
approach:
  offset_mm: [-40, 0, 0]
  duration_s: 0.5
keyframes:
  - {stage: pregrasp, duration_s: 0.6, actuators_deg: {thumb_abd: 30, thumb_cmc: 5, middle_mcp: 110, middle_pip: 85, ring_mcp: 110, ring_pip: 85, little_mcp: 110, little_pip: 85}}
  - {stage: grasp, duration_s: 1.0, actuators_deg: {thumb_cmc: 6.2, thumb_mcp: 0.6, thumb_ip: 0.3, index_mcp: 5.8, index_pip: 17.3}}
  - {stage: squeeze, duration_s: 0.5, actuators_deg: {thumb_cmc: 10.2, thumb_mcp: 4.6, thumb_ip: 4.3, index_mcp: 9.8, index_pip: 21.3}}
expected_contacts:
  - {vf: 1, links: [thumb_proximal, thumb_distal], min: 1}
  - {vf: 2, links: [index_proximal, index_middle, index_distal], min: 1, min_digits: 1}
notes: >-
  Ring: the 40 mm ring held between the thumb and the curled index finger (VF2 2), the other
  fingers curled away. Kinematic search: links within 1 mm of the object at the grasp
  keyframe: index_distal, index_middle, thumb_distal.
