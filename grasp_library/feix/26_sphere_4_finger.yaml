# yaml-language-server: $schema=../schema/posture.schema.json
# Feix #26 Sphere 4 Finger: first-guess posture (kinematic contact search, not yet
# tuned in simulation). Frames and units: grasp_library/README.md.
feix: {id: 26, name: Sphere 4 Finger, category: power, opposition: pad, virtual_fingers: "2-4", thumb: abducted}
object: prim_sphere_70
hand_pose:            # the palm frame in the object frame
  position_mm: [-78, 4, -130]
  rpy_deg: [0, 0, 0]
approach:
  offset_mm: [-40, 0, 0]
  duration_s: 0.5
keyframes:
  - {stage: pregrasp, duration_s: 0.6, actuators_deg: {thumb_abd: 45, thumb_cmc: 5, index_mcp: 10, middle_mcp: 10, ring_mcp: 10, little_mcp: 110, little_pip: 85}}
  - {stage: grasp, duration_s: 1.0, actuators_deg: {thumb_cmc: 11.5, thumb_mcp: 3.3, thumb_ip: 1.6, index_mcp: 26, index_pip: 43.3, middle_mcp: 55, ring_mcp: 47.6}}
  - {stage: squeeze, duration_s: 0.5, actuators_deg: {thumb_cmc: 15.5, thumb_mcp: 7.3, thumb_ip: 5.6, index_mcp: 30, index_pip: 47.3, middle_mcp: 59, ring_mcp: 51.6}}
expected_contacts:
  - {vf: 1, links: [thumb_metacarpal, thumb_proximal, thumb_distal], min: 1}
  - {vf: 2, links: [index_proximal, index_middle, index_distal, middle_proximal, middle_middle, middle_distal, ring_proximal, ring_middle, ring_distal], min: 3}
notes: >-
  Sphere 4 finger: a 70 mm sphere held by thumb, index, middle and ring (pads and
  phalanges), clear of the palm; the little finger curled away. Kinematic search: links
  within 1 mm of the object at the grasp keyframe: index_distal, middle_distal,
  middle_middle, ring_distal, ring_middle, thumb_distal.
