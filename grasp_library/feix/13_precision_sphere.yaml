# yaml-language-server: $schema=../schema/posture.schema.json
# Feix #13 Precision Sphere: first-guess posture (kinematic contact search, not yet
# tuned in simulation). Frames and units: grasp_library/README.md.
feix: {id: 13, name: Precision Sphere, category: precision, opposition: pad, virtual_fingers: "2-5", thumb: abducted}
object: prim_sphere_40
hand_pose:            # the palm frame in the object frame
  position_mm: [-60, 15, -130]
  rpy_deg: [0, 0, 0]
approach:
  offset_mm: [-40, 0, 0]
  duration_s: 0.5
keyframes:
  - {stage: pregrasp, duration_s: 0.6, actuators_deg: {thumb_abd: 30, thumb_cmc: 10, index_abd: 25, index_mcp: 20, middle_abd: 8, middle_mcp: 20, ring_abd: 8, ring_mcp: 20, little_abd: 25, little_mcp: 20}}
  - {stage: grasp, duration_s: 1.0, actuators_deg: {thumb_cmc: 17.3, thumb_mcp: 5.8, thumb_ip: 2.9, index_mcp: 120, index_pip: 89, middle_mcp: 57.8, middle_pip: 26.5, ring_mcp: 38, ring_pip: 12.6, little_mcp: 42.4, little_pip: 15.7}}
  - {stage: squeeze, duration_s: 0.5, actuators_deg: {thumb_cmc: 21.3, thumb_mcp: 9.8, thumb_ip: 6.9, index_mcp: 120, index_pip: 89, middle_mcp: 61.8, middle_pip: 30.5, ring_mcp: 42, ring_pip: 16.6, little_mcp: 46.4, little_pip: 19.7}}
expected_contacts:
  - {vf: 1, links: [thumb_distal], min: 1}
  - {vf: 2, links: [index_distal, middle_distal, ring_distal, little_distal], min: 3}
notes: >-
  Precision sphere: a 40 mm sphere held by the fingertips and the thumb tip, clear of the
  palm. Kinematic search: links within 1 mm of the object at the grasp keyframe:
  little_distal, middle_distal, middle_middle, ring_distal, ring_middle, thumb_distal.
