# yaml-language-server: $schema=../schema/posture.schema.json
# Feix #28 Sphere 3 Finger: kinematic first guess, tuned in simulation by
# `dexgrasp plan tune`. Frames and units: grasp_library/README.md.
feix: {id: 28, name: Sphere 3 Finger, category: power, opposition: pad, virtual_fingers: "2-3", thumb: abducted}
object: prim_sphere_40
hand_pose:            # the palm frame in the object frame
  position_mm: [-69.0, -10.0, -136.0]
  rpy_deg: [0.0, 0.0, 0.0]
approach:
  offset_mm: [-40, 0, 0]
  duration_s: 0.5
keyframes:
  - {stage: pregrasp, duration_s: 0.6, actuators_deg: {thumb_abd: 45, thumb_cmc: 10, index_abd: 10, index_mcp: 10, middle_mcp: 10, ring_mcp: 110, ring_pip: 85, little_mcp: 110, little_pip: 85}}
  - {stage: grasp, duration_s: 1.0, actuators_deg: {thumb_cmc: 13.9, thumb_mcp: 3.2, thumb_ip: 1.6, index_mcp: 72.4, middle_mcp: 60.2}}
  - {stage: squeeze, duration_s: 0.5, actuators_deg: {thumb_cmc: 25.9, thumb_mcp: 15.2, thumb_ip: 13.6, index_mcp: 84.4, index_pip: 12.0, middle_mcp: 72.2, middle_pip: 12.0}}
expected_contacts:
  - {vf: 1, links: [thumb_metacarpal, thumb_proximal, thumb_distal], min: 1}
  - {vf: 2, links: [index_proximal, index_middle, index_distal, middle_proximal, middle_middle, middle_distal], min: 2, min_digits: 2}
notes: >-
  Sphere 3 finger: a 40 mm sphere held by the thumb, index and middle, clear of the palm; ring
  and little curled away. Kinematic search: links within 1 mm of the object at the grasp
  keyframe: index_distal, index_middle, middle_distal, middle_middle, thumb_distal. Tuned by
  `dexgrasp plan tune` (protocol dexgrasp, seed 0, 9 screened rollouts): squeeze 12 deg,
  offset (0.0, 0.0, 0.0) mm, finger abduction x1, thumb_abd +0 deg; full-protocol result FAIL:
  VF1: 0 of ['thumb_metacarpal', 'thumb_proximal', 'thumb_distal'] touch the object (none;
  digits none), need 1 link(s) on 1 digit(s); VF2: 0 of ['index_proximal', 'index_middle',
  'index_distal', 'middle_proximal', 'middle_middle', 'middle_distal'] touch the object (none;
  digits none), need 2 link(s) .
