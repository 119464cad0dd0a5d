# yaml-language-server: $schema=../schema/posture.schema.json
# Feix #25 Lateral Tripod: kinematic first guess, tuned in simulation by
# `dexgrasp plan tune`. Frames and units: grasp_library/README.md.
feix: {id: 25, name: Lateral Tripod, category: intermediate, opposition: side, virtual_fingers: "3", thumb: abducted}
object: prim_rod_pen
hand_pose:            # the palm frame in the object frame
  position_mm: [-78.45, -88.12, -66.5]
  rpy_deg: [-49.7, 2.2, -18.3]
approach:
  offset_mm: [-40, 0, 0]
  duration_s: 0.5
keyframes:
  - {stage: pregrasp, duration_s: 0.6, actuators_deg: {thumb_abd: 32.0, thumb_mcp: 6, index_mcp: 4, index_pip: 30, middle_abd: -2.5, middle_mcp: 8, middle_pip: 35.6, ring_mcp: 110, ring_pip: 85, little_mcp: 110, little_pip: 85}}
  - {stage: grasp, duration_s: 1.0, actuators_deg: {thumb_mcp: 7.53, index_mcp: 9.17, index_pip: 70.08, middle_mcp: 6.38, middle_pip: 52.49, thumb_abd: 32.0, thumb_cmc: 8.0, thumb_ip: 0.05}}
  - {stage: squeeze, duration_s: 0.5, actuators_deg: {thumb_mcp: 12.53, thumb_ip: 5.05, index_mcp: 14.17, index_pip: 75.08, middle_mcp: 11.38, middle_pip: 57.49, thumb_cmc: 8.0}}
expected_contacts:
  - {vf: 1, links: [thumb_distal, thumb_proximal], min: 1}
  - {vf: 2, links: [middle_middle, middle_distal], min: 1, min_digits: 1}
notes: >-
  Lateral tripod: a pen pressed by the thumb pad against the middle finger (VF2), index on
  top; ring and little curled away. First guess: the same posture as #20 (the kinematic search
  found no collision-free variant with the pen held more laterally); to be differentiated when
  tuned in simulation. Kinematic search: links within 1 mm of the object at the grasp
  keyframe: index_distal, middle_distal, thumb_distal. Approach cleared by `dexgrasp plan
  approach` (margin 2.5 mm, palm 0.5 mm; closest +0.0 mm before, +2.5 mm after): moved the
  grasp pose 2.5 mm back along the approach. Tuned by `dexgrasp plan tune` (protocol dexgrasp,
  seed 0, 5 screened rollouts): squeeze file deg, offset (0.0, 0.0, 0.0) mm, finger abduction
  x1, thumb_abd +0 deg, middle+thumb closed +8 deg further, squeeze 5 deg past where
  thumb_mcp, thumb_ip, index_mcp, index_pip, middle_mcp, middle_pip stalled; full-protocol
  result FAIL: VF1: 0 of ['thumb_distal', 'thumb_proximal'] touch the object (none; digits
  none), need 1 link(s) on 1 digit(s); VF2: 0 of ['middle_middle', 'middle_distal'] touch the
  object (none; digits none), need 1 link(s) on 1 digit(s); disturbance +x: object
  prim_rod_pen flung away; disturbance -x: .... On 2026-12-18 #20 was re-planned (`plan pad
  --with-digit index`, then tuned) and passes; this file keeps the old first guess, which #20
  shared until then: the same recipe on this file (seeds 0, 2 and 3, each tuned with `plan
  tune --budget 10`) lost the pen.
