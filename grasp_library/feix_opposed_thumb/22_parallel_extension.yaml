# yaml-language-server: $schema=../schema/posture.schema.json
# Feix #22 Parallel Extension on the opposed-thumb variant (dexgrasp/hand/data/dexlink_opposed_thumb.yaml):
# the torque-limited sticky-note posture (grasp_library/daily_opposed_thumb/22_parallel_extension__sticky_notes.yaml)
# on the plate, 2026-12-24; judge it with that hand (`library check --spec ...`). Frames and units: grasp_library/README.md.
feix: {id: 22, name: Parallel Extension, category: precision, opposition: pad, virtual_fingers: "2-5", thumb: adducted}
object: prim_plate
hand_pose:            # the palm frame in the object frame
  position_mm: [-12.43, -134.56, 61.40]
  rpy_deg: [-180.00, -30.00, 90.00]
approach:
  offset_mm: [-40.0, 0.0, 0.0]
  duration_s: 0.5
keyframes:
  - {stage: pregrasp, duration_s: 0.6, actuators_deg: {thumb_abd: 48.0, thumb_cmc: 10.99, thumb_mcp: 0.0, thumb_ip: 0.0, index_abd: -0.0, index_mcp: 91.01, index_pip: 0.0, middle_abd: -0.0, middle_mcp: 92.21, middle_pip: 0.0, ring_abd: 0.0, ring_mcp: 80.03, ring_pip: 0.0, little_abd: -0.0, little_mcp: 63.04, little_pip: 0.0}}
  - {stage: grasp, duration_s: 1.0, actuators_deg: {thumb_abd: 48.0, thumb_cmc: 35.99, thumb_mcp: 0.05, thumb_ip: 0.0, index_abd: -0.0, index_mcp: 116.01, index_pip: 7.98, middle_abd: -0.0, middle_mcp: 117.21, middle_pip: 7.49, ring_abd: 0.0, ring_mcp: 105.03, ring_pip: 6.5, little_abd: -0.0, little_mcp: 88.04, little_pip: 8.21}}
  - {stage: squeeze, duration_s: 0.5, actuators_deg: {thumb_abd: 48.0, thumb_cmc: 47.99, thumb_mcp: 12.05, thumb_ip: 12.0, index_abd: -0.0, index_mcp: 120.0, index_pip: 18.0, middle_abd: -0.0, middle_mcp: 120.0, middle_pip: 18.0, ring_abd: 0.0, ring_mcp: 117.03, ring_pip: 18.0, little_abd: -0.0, little_mcp: 100.04, little_pip: 18.0}, torque_limits_nm: {index_mcp: 0.07, index_pip: 0.3, middle_mcp: 0.07, middle_pip: 0.3, ring_mcp: 0.07, ring_pip: 0.3, little_mcp: 0.07, little_pip: 0.3, thumb_cmc: 0.5, thumb_mcp: 0.5, thumb_ip: 0.1}}
expected_contacts:
  - {vf: 1, links: [thumb_distal, thumb_proximal], min: 1}
  - {vf: 2, links: [index_middle, index_distal, middle_middle, middle_distal, ring_middle, ring_distal, little_middle, little_distal], min: 4, min_digits: 4, extended: true}
notes: >-
  Feix #22 Parallel Extension with the fingers kept straight (`extended: true`) and the
  squeeze torque-limited. Made on 2026-12-24 from the sticky-note posture
  (grasp_library/daily_opposed_thumb/22_parallel_extension__sticky_notes.yaml), whose history
  follows: both came from this file's earlier version by `dexgrasp plan adapt` (seed 1, the
  pad planner re-planning the fingers with their PIPs at 6.5-8.2 deg), so their palm poses in
  the object frame differed by 0.8-3.7 mm; the sticky-note pose and keyframes are kept as
  they are on the plate (150 x 100 x 8 mm, 148.6 g, against the pad's 76 x 76 x 10 mm, 43
  g). The file it replaces passed with its ring finger's PIP crank at 49 deg once settled (a
  grasp keyframe commanding 42.7 deg), which the extended-finger rule now fails. `library
  check --spec`: PASS, drift 5.4 mm, rotation 12.1 deg, 4 fingertips and the thumb on; 5 of
  5 with the palm as planned and moved 1 mm along palm +-x and +-y (drift 5.2-5.7 mm,
  11.6-12.8 deg). The sticky-note posture's notes:
  Feix #22 Parallel Extension on sticky_notes by `dexgrasp plan adapt`, re-planned by the pad
  planner (seed 1), whose notes follow; the template-path fit it replaced: Feix #22 Parallel
  Extension adapted from 22_parallel_extension.yaml (prim_plate) to sticky_notes by `dexgrasp
  plan adapt`: palm moved -9.9 mm along its normal; auto-grasp closing fraction per digit
  {'thumb': 1.04, 'index': 0.76, 'middle': 0.68, 'ring': 0.88, 'little': 0.76} (1 = the
  template's grasp, 1.8 = never touched); squeeze 12 deg past contact. Pad planner: Feix #22
  Parallel Extension: pad grasp planned by `dexgrasp plan pad` (seed 1; kinematic,
  python-fcl): pads {'thumb': 1.02, 'index': 1.01, 'middle': 1.01, 'ring': 1.0, 'little': 1.0}
  mm from the object's surface (target 1), pad normals {'thumb': 30.0, 'index': 13.4,
  'middle': 12.8, 'ring': 7.6, 'little': 5.5} deg off the direction to it, worst penetration 0
  mm, opposition gap 0; pregrasp opened 25 deg, approach offset [-40.0, 0.0, 0.0] mm (least
  sweep clearance 4.2 mm), squeeze 12 deg past the grasp. Pregrasp cleared by `dexgrasp plan
  pregrasp` (clearance 0.5 mm; the first keyframe put ring_distal-little_distal into each
  other, deepest 0.21 mm): little_abd -3.39 -> -1.82 deg. Tuned by `dexgrasp plan tune`
  (protocol dexgrasp, seed 1, hand dexgrasp/hand/data/dexlink_opposed_thumb.yaml, 16 screened
  rollouts): squeeze file deg, offset (0.0, 0.0, 0.0) mm, finger abduction x0, thumb_abd -12
  deg; full-protocol result FAIL: VF2: 3 of ['index_middle', 'index_distal', 'middle_middle',
  'middle_distal', 'ring_middle', 'ring_distal', 'little_middle', 'little_distal'] touch the
  object (index_distal, middle_distal, ring_distal; digits index, middle, ring), need 4
  link(s) on 4 digit(s).
  Then edited by hand (2026-12-24): the palm moved 8 mm along the palm's -x (away from the
  pad), and the squeeze torque-limited (`torque_limits_nm`): each finger's MCP crank 0.07 N m
  and PIP crank 0.3 N m, the thumb's CMC and MCP 0.5 N m and IP 0.1 N m. Without the limits
  the four fingertips press 7.5-8.6 N each against the thumb's 7.6 N and the pad moves 12.4 mm
  at release (2 of 4 fingers on once settled). The thumb's limit was swept with the fingers'
  fixed, each judged at the palm as planned and moved 1 mm along palm +-x and +-y: 0.3 and
  0.4 N m 0/5 pass, 0.5 N m 5/5, 0.65 N m 3/5, no thumb limit 3/5; the fingers' MCP limit
  (thumb unlimited): 0.05 fail, 0.06, 0.07 and 0.09 pass, 0.12 fail. Those failures with the
  fingers at 0.07 N m held the pad (drift 0.7-4.2 mm) with 2 or 3 of the 4 fingers on.
  On the plate, as on the pad, the squeeze's four PIP targets are 18 deg, so the fingers
  settle under the extended rule's 20 deg; the weakest expected contact presses 0.08 N once
  settled (`library check`), a thin margin.
