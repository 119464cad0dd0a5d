# yaml-language-server: $schema=../schema/posture.schema.json
# Feix #14 Tripod: first-guess posture (kinematic contact search, not yet
# tuned in simulation). Frames and units: grasp_library/README.md.
feix: {id: 14, name: Tripod, category: precision, opposition: pad, virtual_fingers: "2-3", thumb: abducted}
object: prim_sphere_30
hand_pose:            # the palm frame in the object frame
  position_mm: [-60, 0, -130]
  rpy_deg: [0, 0, 0]
approach:
  offset_mm: [-40, 0, 0]
  duration_s: 0.5
keyframes:
  - {stage: pregrasp, duration_s: 0.6, actuators_deg: {thumb_abd: 30, thumb_cmc: 10, index_abd: -20, index_mcp: 20, middle_abd: -20, middle_mcp: 20, ring_mcp: 110, ring_pip: 85, little_mcp: 110, little_pip: 85}}
  - {stage: grasp, duration_s: 1.0, actuators_deg: {thumb_cmc: 15.5, thumb_mcp: 4.4, thumb_ip: 2.2, index_mcp: 63.8, index_pip: 26.3, middle_mcp: 50.2, middle_pip: 18.1}}
  - {stage: squeeze, duration_s: 0.5, actuators_deg: {thumb_cmc: 19.5, thumb_mcp: 8.4, thumb_ip: 6.2, index_mcp: 67.8, index_pip: 30.3, middle_mcp: 54.2, middle_pip: 22.1}}
expected_contacts:
  - {vf: 1, links: [thumb_distal], min: 1}
  - {vf: 2, links: [index_distal, middle_distal], min: 2}
notes: >-
  Tripod: a 30 mm sphere between the thumb pad and the index and middle fingertips; ring and
  little curled away. Kinematic search: links within 1 mm of the object at the grasp
  keyframe: index_distal, middle_distal, middle_middle, thumb_distal.
