# yaml-language-server: $schema=../schema/posture.schema.json
# Feix #21 Tripod Variation: kinematic first guess, tuned in simulation by
# `dexgrasp plan tune`. Frames and units: grasp_library/README.md.
feix: {id: 21, name: Tripod Variation, category: intermediate, opposition: side, virtual_fingers: "3-4", thumb: abducted}
object: prim_rod_pen
hand_pose:            # the palm frame in the object frame
  position_mm: [-3.2, -109.6, -56.3]
  rpy_deg: [-40.8, 22.1, 47.9]
approach:
  offset_mm: [-40, 0, 0]
  duration_s: 0.5
keyframes:
  - {stage: pregrasp, duration_s: 0.6, actuators_deg: {thumb_abd: 40, thumb_cmc: 2, thumb_mcp: 12, index_mcp: 30, index_pip: 30, middle_abd: -10, middle_mcp: 16, middle_pip: 24, ring_abd: 10, ring_mcp: 16, ring_pip: 30, little_mcp: 110, little_pip: 85}}
  - {stage: grasp, duration_s: 1.0, actuators_deg: {thumb_cmc: 18.3, thumb_mcp: 30.0, middle_mcp: 62.5, middle_pip: 85.8, ring_mcp: 36.9, ring_pip: 55.2, thumb_ip: 16.0}}
  - {stage: squeeze, duration_s: 0.5, actuators_deg: {thumb_cmc: 30.3, thumb_mcp: 42.0, thumb_ip: 28.0, middle_mcp: 74.5, middle_pip: 89.02, ring_mcp: 48.9, ring_pip: 67.2}}
expected_contacts:
  - {vf: 1, links: [thumb_distal, thumb_proximal], min: 1}
  - {vf: 2, links: [middle_middle, middle_distal, ring_middle, ring_distal], min: 2, min_digits: 2}
notes: >-
  Tripod variation: a pen held between the thumb pad and the middle and ring fingers (VF2
  3-4), the index resting on top; little curled away. Weak first guess: the thumb does not
  reach the pen kinematically. Kinematic search: links within 1 mm of the object at the grasp
  keyframe: middle_distal, ring_distal, ring_middle. Not reached kinematically: VF1 (to tune
  in simulation). Tuned by `dexgrasp plan tune` (protocol dexgrasp, seed 3, 6 screened
  rollouts): squeeze file deg, offset (0.0, 0.0, 0.0) mm, finger abduction x1, thumb_abd +0
  deg, middle+ring+thumb closed +16 deg further; full-protocol result FAIL: VF1: 0 of
  ['thumb_distal', 'thumb_proximal'] touch the object (none; digits none), need 1 link(s) on 1
  digit(s); VF2: 0 of ['middle_middle', 'middle_distal', 'ring_middle', 'ring_distal'] touch
  the object (none; digits none), need 2 link(s) on 2 digit(s); disturbance +x: object
  prim_rod_pen flung aw.
