# yaml-language-server: $schema=../schema/posture.schema.json
# Feix #8 Prismatic 2 Finger: first-guess posture (kinematic contact search, not yet
# tuned in simulation). Frames and units: grasp_library/README.md.
feix: {id: 8, name: Prismatic 2 Finger, category: precision, opposition: pad, virtual_fingers: "2-3", thumb: abducted}
object: prim_cylinder_prismatic
hand_pose:            # the palm frame in the object frame
  position_mm: [-65, -125, 10]
  rpy_deg: [-90, 0, 0]
approach:
  offset_mm: [-40, 0, 0]
  duration_s: 0.5
keyframes:
  - {stage: pregrasp, duration_s: 0.6, actuators_deg: {thumb_abd: 60, thumb_cmc: 10, index_mcp: 20, middle_mcp: 20, ring_mcp: 110, ring_pip: 85, little_mcp: 110, little_pip: 85}}
  - {stage: grasp, duration_s: 1.0, actuators_deg: {thumb_cmc: 17.3, thumb_mcp: 5.9, thumb_ip: 2.9, index_mcp: 71.2, index_pip: 20.5, middle_mcp: 71.2, middle_pip: 20.5}}
  - {stage: squeeze, duration_s: 0.5, actuators_deg: {thumb_cmc: 21.3, thumb_mcp: 9.9, thumb_ip: 6.9, index_mcp: 75.2, index_pip: 24.5, middle_mcp: 75.2, middle_pip: 24.5}}
expected_contacts:
  - {vf: 1, links: [thumb_distal], min: 1}
  - {vf: 2, links: [index_distal, middle_distal], min: 2}
notes: >-
  Prismatic 2 finger: as #6 with index and middle; ring and little curled out of the way.
  Kinematic search: links within 1 mm of the object at the grasp keyframe: index_distal,
  middle_distal, thumb_distal.
