# yaml-language-server: $schema=../schema/posture.schema.json
# Feix #12 Precision Disk: kinematic first guess, tuned in simulation by
# `dexgrasp plan tune`. Frames and units: grasp_library/README.md.
feix: {id: 12, name: Precision Disk, category: precision, opposition: pad, virtual_fingers: "2-5", thumb: abducted}
object: prim_disc_40
hand_pose:            # the palm frame in the object frame
  position_mm: [110.0, 15.0, -60.0]
  rpy_deg: [0.0, -90.0, 0.0]
approach:
  offset_mm: [-40, 0, 0]
  duration_s: 0.5
keyframes:
  - {stage: pregrasp, duration_s: 0.6, actuators_deg: {thumb_abd: 42.0, thumb_cmc: 10, index_abd: 0.0, index_mcp: 20, middle_abd: 0.0, middle_mcp: 20, ring_abd: 0.0, ring_mcp: 20, little_abd: 0.0, little_mcp: 20}}
  - {stage: grasp, duration_s: 1.0, actuators_deg: {thumb_cmc: 21.8, thumb_mcp: 9.4, thumb_ip: 4.7, index_mcp: 120, index_pip: 89, middle_mcp: 78.4, middle_pip: 40.9, ring_mcp: 55.8, ring_pip: 25, little_mcp: 56.6, little_pip: 25.6, thumb_abd: 42.0}}
  - {stage: squeeze, duration_s: 0.5, actuators_deg: {thumb_cmc: 33.8, thumb_mcp: 21.4, thumb_ip: 16.7, index_mcp: 120.0, index_pip: 89.02, middle_mcp: 90.4, middle_pip: 52.9, ring_mcp: 67.8, ring_pip: 37.0, little_mcp: 68.6, little_pip: 37.6}}
expected_contacts:
  - {vf: 1, links: [thumb_distal], min: 1}
  - {vf: 2, links: [index_distal, middle_distal, ring_distal, little_distal], min: 4, min_digits: 4}
notes: >-
  Precision disk: a 40 mm disc held on its rim by the fingertips and the opposed thumb tip,
  clear of the palm. Kinematic search: links within 1 mm of the object at the grasp keyframe:
  little_distal, middle_distal, ring_distal, ring_middle, thumb_distal. Tuned by `dexgrasp
  plan tune` (protocol dexgrasp, seed 1, 9 screened rollouts): squeeze 12 deg, offset (0.0,
  0.0, 0.0) mm, finger abduction x1, thumb_abd +0 deg; full-protocol result FAIL: VF1: 0 of
  ['thumb_distal'] touch the object (none; digits none), need 1 link(s) on 1 digit(s); VF2: 0
  of ['index_distal', 'middle_distal', 'ring_distal', 'little_distal'] touch the object (none;
  digits none), need 4 link(s) on 4 digit(s); disturbance +x: object prim_disc_40 flung away;
  disturbance -.
