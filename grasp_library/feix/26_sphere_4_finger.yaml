# yaml-language-server: $schema=../schema/posture.schema.json
# Feix #26 Sphere 4 Finger: kinematic first guess, tuned in simulation by
# `dexgrasp plan tune`. Frames and units: grasp_library/README.md.
feix: {id: 26, name: Sphere 4 Finger, category: power, opposition: pad, virtual_fingers: "2-4", thumb: abducted}
object: prim_sphere_70
hand_pose:            # the palm frame in the object frame
  position_mm: [-78.0, 4.0, -130.0]
  rpy_deg: [0.0, 0.0, 0.0]
approach:
  offset_mm: [-40, 0, 0]
  duration_s: 0.5
keyframes:
  - {stage: pregrasp, duration_s: 0.6, actuators_deg: {thumb_abd: 45, thumb_cmc: 5, index_mcp: 10, middle_mcp: 10, ring_mcp: 10, little_mcp: 110, little_pip: 85}}
  - {stage: grasp, duration_s: 1.0, actuators_deg: {thumb_cmc: 11.5, thumb_mcp: 3.3, thumb_ip: 1.6, index_mcp: 26, index_pip: 43.3, middle_mcp: 55, ring_mcp: 47.6}}
  - {stage: squeeze, duration_s: 0.5, actuators_deg: {thumb_cmc: 23.5, thumb_mcp: 15.3, thumb_ip: 13.6, index_mcp: 38.0, index_pip: 55.3, middle_mcp: 67.0, middle_pip: 12.0, ring_mcp: 59.6, ring_pip: 12.0}}
expected_contacts:
  - {vf: 1, links: [thumb_metacarpal, thumb_proximal, thumb_distal], min: 1}
  - {vf: 2, links: [index_proximal, index_middle, index_distal, middle_proximal, middle_middle, middle_distal, ring_proximal, ring_middle, ring_distal], min: 3, min_digits: 3}
notes: >-
  Sphere 4 finger: a 70 mm sphere held by thumb, index, middle and ring (pads and phalanges),
  clear of the palm; the little finger curled away. Kinematic search: links within 1 mm of the
  object at the grasp keyframe: index_distal, middle_distal, middle_middle, ring_distal,
  ring_middle, thumb_distal. Tuned by `dexgrasp plan tune` (protocol dexgrasp, seed 0, 9
  screened rollouts): squeeze 12 deg, offset (0.0, 0.0, 0.0) mm, finger abduction x1,
  thumb_abd +0 deg; full-protocol result FAIL: VF1: 0 of ['thumb_metacarpal',
  'thumb_proximal', 'thumb_distal'] touch the object (none; digits none), need 1 link(s) on 1
  digit(s); VF2: 0 of ['index_proximal', 'index_middle', 'index_distal', 'middle_proximal',
  'middle_middle', 'middle_distal', 'ring_proximal', 'ring_middle', 'ring_distal'] touch .
