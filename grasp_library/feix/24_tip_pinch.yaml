# yaml-language-server: $schema=../schema/posture.schema.json
# Feix #24 Tip Pinch: kinematic first guess, tuned in simulation by
# `dexgrasp plan tune`. Frames and units: grasp_library/README.md.
feix: {id: 24, name: Tip Pinch, category: precision, opposition: pad, virtual_fingers: "2", thumb: abducted}
object: prim_bead_6
hand_pose:            # the palm frame in the object frame
  position_mm: [-31.8, -91.1, -97.1]
  rpy_deg: [-17.1, -53.6, -69.1]
approach:
  offset_mm: [-40, 0, 0]
  duration_s: 0.5
keyframes:
  - {stage: pregrasp, duration_s: 0.6, actuators_deg: {thumb_abd: 36.0, thumb_ip: 6, index_mcp: 4, index_pip: 30, middle_mcp: 110, middle_pip: 85, ring_mcp: 110, ring_pip: 85, little_mcp: 110, little_pip: 85}}
  - {stage: grasp, duration_s: 1.0, actuators_deg: {thumb_ip: 15.3, index_mcp: 7.97, index_pip: 72.36, thumb_abd: 36.0}}
  - {stage: squeeze, duration_s: 0.5, actuators_deg: {thumb_mcp: 0.0, thumb_ip: 15.3, index_mcp: 17.97, index_pip: 82.36}}
expected_contacts:
  - {vf: 1, links: [thumb_distal], min: 1, region: tip}
  - {vf: 2, links: [index_distal], min: 1, min_digits: 1, region: tip}
notes: >-
  Tip pinch: a 6 mm bead between the thumb tip and the tip of the strongly curled index
  finger; other fingers curled away. Kinematic search: links within 1 mm of the object at the
  grasp keyframe: index_distal, thumb_distal. Tuned by `dexgrasp plan tune` (protocol
  dexgrasp, seed 0, 5 screened rollouts): squeeze file deg, offset (0.0, 0.0, 0.0) mm, finger
  abduction x1, thumb_abd +0 deg, squeeze 10 deg past where index_mcp, index_pip stalled;
  full-protocol result FAIL: VF1: 0 of ['thumb_distal'] touch the object (none; digits none),
  need 1 link(s) on 1 digit(s); VF2: 0 of ['index_distal'] touch the object (none; digits
  none), need 1 link(s) on 1 digit(s); disturbance +x: object prim_bead_6 flung away;
  disturbance -x: object prim_bead_6 flung away; disturbance .... Both contact groups are
  `region: tip` since 2026-12-18 (the fingertips, not the pads, must touch). `dexgrasp plan
  pad` on the fingertips loses the bead (seed 0) and the 20 mm sphere (seeds 0-2) here: the
  index presses, the thumb never does; the file is kept as it was planned.
