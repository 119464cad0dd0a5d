# yaml-language-server: $schema=../schema/posture.schema.json
# Feix #24 Tip Pinch: first-guess posture (kinematic contact search, not yet
# tuned in simulation). Frames and units: grasp_library/README.md.
feix: {id: 24, name: Tip Pinch, category: precision, opposition: pad, virtual_fingers: "2", thumb: abducted}
object: prim_bead_6
hand_pose:            # the palm frame in the object frame
  position_mm: [-31.8, -91.1, -97.1]
  rpy_deg: [-17.1, -53.6, -69.1]
approach:
  offset_mm: [-40, 0, 0]
  duration_s: 0.5
keyframes:
  - {stage: pregrasp, duration_s: 0.6, actuators_deg: {thumb_abd: 60, thumb_ip: 6, index_mcp: 4, index_pip: 30, middle_mcp: 110, middle_pip: 85, ring_mcp: 110, ring_pip: 85, little_mcp: 110, little_pip: 85}}
  - {stage: grasp, duration_s: 1.0, actuators_deg: {thumb_ip: 15.3, index_mcp: 9.7, index_pip: 73}}
  - {stage: squeeze, duration_s: 0.5, actuators_deg: {thumb_ip: 19.3, index_mcp: 13.7, index_pip: 77}}
expected_contacts:
  - {vf: 1, links: [thumb_distal], min: 1}
  - {vf: 2, links: [index_distal], min: 1}
notes: >-
  Tip pinch: a 6 mm bead between the thumb tip and the tip of the strongly curled index
  finger; other fingers curled away. Kinematic search: links within 1 mm of the object at
  the grasp keyframe: index_distal, thumb_distal.
