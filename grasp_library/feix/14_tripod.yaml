# yaml-language-server: $schema=../schema/posture.schema.json
# Feix #14 Tripod: kinematic first guess, tuned in simulation by
# `dexgrasp plan tune`. Frames and units: grasp_library/README.md.
feix: {id: 14, name: Tripod, category: precision, opposition: pad, virtual_fingers: "2-3", thumb: abducted}
object: prim_sphere_30
hand_pose:            # the palm frame in the object frame
  position_mm: [-61.86, -14.29, -133.7]
  rpy_deg: [0.0, 0.0, 0.0]
approach:
  offset_mm: [-40, 0, 0]
  duration_s: 0.5
keyframes:
  - {stage: pregrasp, duration_s: 0.6, actuators_deg: {thumb_abd: 42.0, thumb_cmc: 10, index_abd: -0.0, index_mcp: 20, middle_abd: -0.0, middle_mcp: 20, ring_mcp: 110, ring_pip: 85, little_mcp: 110, little_pip: 85}}
  - {stage: grasp, duration_s: 1.0, actuators_deg: {thumb_cmc: 15.5, thumb_mcp: 4.4, thumb_ip: 2.2, index_mcp: 63.8, index_pip: 26.3, middle_mcp: 50.2, middle_pip: 18.1, thumb_abd: 42.0}}
  - {stage: squeeze, duration_s: 0.5, actuators_deg: {thumb_cmc: 15.5, thumb_mcp: 4.4, thumb_ip: 2.2, index_mcp: 83.8, index_pip: 46.3, middle_mcp: 70.2, middle_pip: 38.1}}
expected_contacts:
  - {vf: 1, links: [thumb_distal], min: 1}
  - {vf: 2, links: [index_distal, middle_distal], min: 2, min_digits: 2}
notes: >-
  Tripod: a 30 mm sphere between the thumb pad and the index and middle fingertips; ring and
  little curled away. Kinematic search: links within 1 mm of the object at the grasp keyframe:
  index_distal, middle_distal, middle_middle, thumb_distal. Tuned by `dexgrasp plan tune`
  (protocol dexgrasp, seed 1, 9 screened rollouts): squeeze 20 deg, offset (0.0, 0.0, 0.0) mm,
  finger abduction x1, thumb_abd +0 deg, object centred between the tips, thumb held at its
  grasp target; full-protocol result FAIL: VF1: 0 of ['thumb_distal'] touch the object (none;
  digits none), need 1 link(s) on 1 digit(s); VF2: 0 of ['index_distal', 'middle_distal']
  touch the object (none; digits none), need 2 link(s) on 2 digit(s); disturbance +x: object
  prim_sphere_30 flung away; disturbance -x: object prim_sphere_30 flung.
