# yaml-language-server: $schema=../schema/posture.schema.json
# Feix #27 Quadpod: kinematic first guess, tuned in simulation by
# `dexgrasp plan tune`. Frames and units: grasp_library/README.md.
feix: {id: 27, name: Quadpod, category: precision, opposition: pad, virtual_fingers: "2-4", thumb: abducted}
object: prim_sphere_20
hand_pose:            # the palm frame in the object frame
  position_mm: [-39.13, -8.42, -107.92]
  rpy_deg: [0.0, 0.0, 0.0]
approach:
  offset_mm: [-40, 0, 0]
  duration_s: 0.5
keyframes:
  - {stage: pregrasp, duration_s: 0.6, actuators_deg: {thumb_abd: 42.0, thumb_cmc: 4, thumb_mcp: 6, index_abd: -20, index_mcp: 8, index_pip: 30, middle_abd: -30, middle_mcp: 4, middle_pip: 24, ring_abd: 17.75, ring_mcp: 24.13, ring_pip: 30, little_mcp: 110, little_pip: 85}}
  - {stage: grasp, duration_s: 1.0, actuators_deg: {thumb_cmc: 4.8, thumb_mcp: 7.2, index_mcp: 17.9, index_pip: 67.2, middle_mcp: 10.6, middle_pip: 63.9, ring_mcp: 120, ring_pip: 89, thumb_abd: 42.0, ring_abd: 10.0}}
  - {stage: squeeze, duration_s: 0.5, actuators_deg: {thumb_cmc: 29.8, thumb_mcp: 32.2, thumb_ip: 25.0, index_mcp: 42.9, index_pip: 89.02, middle_mcp: 35.6, middle_pip: 88.9, ring_mcp: 120.0, ring_pip: 89.02, thumb_abd: 42.0, ring_abd: 10.0}}
expected_contacts:
  - {vf: 1, links: [thumb_distal], min: 1}
  - {vf: 2, links: [index_distal, middle_distal, ring_distal], min: 3, min_digits: 3}
notes: >-
  Quadpod: a 20 mm sphere between the thumb tip and the index, middle and ring fingertips;
  little curled away. Kinematic search: links within 1 mm of the object at the grasp keyframe:
  index_distal, middle_distal, thumb_distal. Tuned by `dexgrasp plan tune` (protocol dexgrasp,
  seed 3, 6 screened rollouts): squeeze file deg, offset (4.1, 0.1, 8.1) mm, finger abduction
  x1, thumb_abd +0 deg; full-protocol result FAIL: VF2: 0 of ['index_distal', 'middle_distal',
  'ring_distal'] touch the object (none; digits none), need 3 link(s) on 3 digit(s);
  disturbance +x: object prim_sphere_20 flung away; disturbance +y: object prim_sphere_20
  flung away; disturbance -z: object prim_sphere_20 flung away. Pregrasp cleared by `dexgrasp
  plan pregrasp` (clearance 0.5 mm; the first keyframe put middle_middle-ring_middle,
  middle_proximal-ring_proximal, middle_proximal-ring_middle into each other, deepest 2.87
  mm): ring_abd 10 -> 17.75, ring_mcp 16 -> 24.13 deg.
