# yaml-language-server: $schema=../schema/posture.schema.json
# Feix #13 Precision Sphere: kinematic first guess, tuned in simulation by
# `dexgrasp plan tune`. Frames and units: grasp_library/README.md.
feix: {id: 13, name: Precision Sphere, category: precision, opposition: pad, virtual_fingers: "2-5", thumb: abducted}
object: prim_sphere_40
hand_pose:            # the palm frame in the object frame
  position_mm: [-62.0, 20.6, -129.6]
  rpy_deg: [0.0, 0.0, 0.0]
approach:
  offset_mm: [-40, 0, 0]
  duration_s: 0.5
keyframes:
  - {stage: pregrasp, duration_s: 0.6, actuators_deg: {thumb_abd: 30, thumb_cmc: 10, index_abd: 12.5, index_mcp: 20, middle_abd: 4.0, middle_mcp: 20, ring_abd: 4.0, ring_mcp: 20, little_abd: 12.5, little_mcp: 20}}
  - {stage: grasp, duration_s: 1.0, actuators_deg: {thumb_cmc: 17.3, thumb_mcp: 5.8, thumb_ip: 2.9, index_mcp: 120, index_pip: 89, middle_mcp: 57.8, middle_pip: 26.5, ring_mcp: 38, ring_pip: 12.6, little_mcp: 42.4, little_pip: 15.7}}
  - {stage: squeeze, duration_s: 0.5, actuators_deg: {thumb_cmc: 29.3, thumb_mcp: 17.8, thumb_ip: 14.9, index_mcp: 120.0, index_pip: 89.02, middle_mcp: 69.8, middle_pip: 38.5, ring_mcp: 50.0, ring_pip: 24.6, little_mcp: 54.4, little_pip: 27.7}}
expected_contacts:
  - {vf: 1, links: [thumb_distal], min: 1}
  - {vf: 2, links: [index_distal, middle_distal, ring_distal, little_distal], min: 4, min_digits: 4}
notes: >-
  Precision sphere: a 40 mm sphere held by the fingertips and the thumb tip, clear of the
  palm. Kinematic search: links within 1 mm of the object at the grasp keyframe:
  little_distal, middle_distal, middle_middle, ring_distal, ring_middle, thumb_distal. Tuned
  by `dexgrasp plan tune` (protocol dexgrasp, seed 3, 6 screened rollouts): squeeze file deg,
  offset (-2.0, 5.6, 0.4) mm, finger abduction x1, thumb_abd +0 deg; full-protocol result
  FAIL: VF1: 0 of ['thumb_distal'] touch the object (none; digits none), need 1 link(s) on 1
  digit(s); VF2: 0 of ['index_distal', 'middle_distal', 'ring_distal', 'little_distal'] touch
  the object (none; digits none), need 4 link(s) on 4 digit(s); disturbance +x: object
  prim_sphere_40 flung away; disturbance.
