# yaml-language-server: $schema=../schema/posture.schema.json
# Feix #6 Prismatic 4 Finger: kinematic first guess, tuned in simulation by
# `dexgrasp plan tune`. Frames and units: grasp_library/README.md.
feix: {id: 6, name: Prismatic 4 Finger, category: precision, opposition: pad, virtual_fingers: "2-5", thumb: abducted}
object: prim_cylinder_prismatic
hand_pose:            # the palm frame in the object frame
  position_mm: [-61.1, -122.0, 0.0]
  rpy_deg: [-90.0, 0.0, 0.0]
approach:
  offset_mm: [-40, 0, 0]
  duration_s: 0.5
keyframes:
  - {stage: pregrasp, duration_s: 0.6, actuators_deg: {thumb_abd: 60.0, thumb_cmc: 10, index_mcp: 20, middle_mcp: 20, ring_mcp: 20, little_mcp: 20}}
  - {stage: grasp, duration_s: 1.0, actuators_deg: {thumb_cmc: 1.11, thumb_mcp: 23.97, thumb_ip: 0.0, index_mcp: 45.09, index_pip: 42.57, middle_mcp: 46.48, middle_pip: 41.73, ring_mcp: 46.0, ring_pip: 32.79, little_mcp: 34.78, little_pip: 31.17, thumb_abd: 60.0}}
  - {stage: squeeze, duration_s: 0.5, actuators_deg: {thumb_cmc: 6.11, thumb_mcp: 28.97, thumb_ip: 5.0, index_mcp: 50.09, index_pip: 47.57, middle_mcp: 51.48, middle_pip: 46.73, ring_mcp: 51.0, ring_pip: 37.79, little_mcp: 39.78, little_pip: 36.17, thumb_abd: 60.0}}
expected_contacts:
  - {vf: 1, links: [thumb_distal], min: 1}
  - {vf: 2, links: [index_distal, middle_distal, ring_distal, little_distal], min: 4, min_digits: 4}
notes: >-
  Prismatic 4 finger: a 15 mm rod held between the four fingertips and the thumb tip, away
  from the palm; MCPs flexed, PIPs moderately flexed so the pads face the thumb. Kinematic
  search: links within 1 mm of the object at the grasp keyframe: index_distal, little_distal,
  middle_distal, ring_distal, thumb_distal. Tuned by `dexgrasp plan tune` (protocol dexgrasp,
  seed 0, 5 screened rollouts): squeeze file deg, offset (0.0, 0.0, 0.0) mm, finger abduction
  x1, thumb_abd +0 deg, squeeze 5 deg past where thumb_cmc, thumb_mcp, thumb_ip, index_mcp,
  index_pip, middle_mcp, middle_pip, ring_mcp, ring_pip, little_mcp, little_pip stalled;
  full-protocol result FAIL: VF1: 0 of ['thumb_distal'] touch the object (none; digits none),
  need 1 link(s) on 1 digit(s); VF2: 0 of ['index_distal', 'middle_distal', 'ring_distal',
  'little_distal'] touch the object (none; digits none), need 4 link(s) on 4 digit(s);
  disturbance +x: object prim_cylinder_prismatic flung ....
