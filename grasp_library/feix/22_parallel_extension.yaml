# yaml-language-server: $schema=../schema/posture.schema.json
# Feix #22 Parallel Extension: kinematic first guess, tuned in simulation by
# `dexgrasp plan tune`. Frames and units: grasp_library/README.md.
feix: {id: 22, name: Parallel Extension, category: precision, opposition: pad, virtual_fingers: "2-5", thumb: adducted}
object: prim_plate
hand_pose:            # the palm frame in the object frame
  position_mm: [15.0, -147.01, 88.33]
  rpy_deg: [-180.0, -30.0, 90.0]
approach:
  offset_mm: [-40, 0, 0]
  duration_s: 0.5
keyframes:
  - {stage: pregrasp, duration_s: 0.6, actuators_deg: {thumb_abd: -10, index_mcp: 22.77, middle_mcp: 30, ring_mcp: 30, little_mcp: 30}}
  - {stage: grasp, duration_s: 1.0, actuators_deg: {middle_mcp: 56.8, ring_mcp: 46.03, little_mcp: 36.88, thumb_mcp: 0.06, thumb_ip: 0.0, index_mcp: 18.98, index_pip: 10.16, middle_pip: 9.28, ring_pip: 9.18, little_pip: 8.72}}
  - {stage: squeeze, duration_s: 0.5, actuators_deg: {thumb_mcp: 10.06, thumb_ip: 10.0, index_mcp: 28.98, index_pip: 20.16, middle_mcp: 66.8, middle_pip: 19.28, ring_mcp: 56.03, ring_pip: 19.18, little_mcp: 46.88, little_pip: 18.72}}
expected_contacts:
  - {vf: 1, links: [thumb_distal, thumb_proximal], min: 1}
  - {vf: 2, links: [index_middle, index_distal, middle_middle, middle_distal, ring_middle, ring_distal, little_middle, little_distal], min: 4, min_digits: 4, extended: true}
notes: >-
  Parallel extension: a plate edge held between the thumb pad (adducted, under) and the pads
  of the four fingers, which are flexed mainly at the MCPs with nearly straight PIPs. In the
  kinematic model the thumb tip overlaps the index proximal phalanx by about 2 mm at the grasp
  keyframe: to be tuned. Kinematic search: links within 1 mm of the object at the grasp
  keyframe: little_middle, middle_middle, middle_proximal, ring_middle, thumb_distal. The
  search found no posture free of self-collision or approach collision; tune before use.
  Approach cleared by `dexgrasp plan approach` (margin 2.5 mm, palm 0.5 mm; closest -0.6 mm
  before, +2.5 mm after): moved the grasp pose 3.1 mm back along the approach. Tuned by
  `dexgrasp plan tune` (protocol dexgrasp, seed 0, 5 screened rollouts): squeeze file deg,
  offset (0.0, 0.0, 0.0) mm, finger abduction x1, thumb_abd +0 deg, squeeze 10 deg past where
  thumb_mcp, thumb_ip, index_mcp, index_pip, middle_mcp, middle_pip, ring_mcp, ring_pip,
  little_mcp, little_pip stalled; full-protocol result FAIL: VF1: 0 of ['thumb_distal',
  'thumb_proximal'] touch the object (none; digits none), need 1 link(s) on 1 digit(s); VF2: 0
  of ['index_middle', 'index_distal', 'middle_middle', 'middle_distal', 'ring_middle',
  'ring_distal', 'little_middle', 'little_distal'] touch the object (none; digits none) ....
  Pregrasp cleared by `dexgrasp plan pregrasp` (clearance 0.5 mm; the first keyframe put
  thumb_distal-index_proximal into each other, deepest 1.92 mm): index_mcp 30 -> 22.77 deg.
