# yaml-language-server: $schema=../schema/posture.schema.json
# Feix #12 Precision Disk on the opposed-thumb variant (dexgrasp/hand/data/dexlink_opposed_thumb.yaml):
# ported from grasp_library/feix by `dexgrasp plan thumb`, `plan pad` and `plan tune --spec`;
# judge it with that hand (`library check --spec ...`). Frames and units: grasp_library/README.md.
feix: {id: 12, name: Precision Disk, category: precision, opposition: pad, virtual_fingers: "2-5", thumb: abducted}
object: prim_disc_40
hand_pose:            # the palm frame in the object frame
  position_mm: [134.87, -6.47, -94.86]
  rpy_deg: [0.0, -90.0, 0.0]
approach:
  offset_mm: [-40.0, 0.0, 0.0]
  duration_s: 0.5
keyframes:
  - {stage: pregrasp, duration_s: 0.6, actuators_deg: {thumb_abd: 59.36, thumb_cmc: 8.69, thumb_mcp: 0.0, thumb_ip: 0.0, index_abd: -0.0, index_mcp: 87.03, index_pip: 0.0, middle_abd: 0.0, middle_mcp: 91.26, middle_pip: 0.0, ring_abd: -0.0, ring_mcp: 93.28, ring_pip: 0.0, little_abd: -0.0, little_mcp: 78.2, little_pip: 0.0}}
  - {stage: grasp, duration_s: 1.0, actuators_deg: {thumb_abd: 59.36, thumb_cmc: 33.69, thumb_mcp: 1.49, thumb_ip: 0.21, index_abd: -0.0, index_mcp: 112.03, index_pip: 5.95, middle_abd: 0.0, middle_mcp: 116.26, middle_pip: 5.71, ring_abd: -0.0, ring_mcp: 118.28, ring_pip: 6.92, little_abd: -0.0, little_mcp: 103.2, little_pip: 0.02}}
  - {stage: squeeze, duration_s: 0.5, actuators_deg: {thumb_abd: 59.36, thumb_cmc: 45.69, thumb_mcp: 13.49, thumb_ip: 12.21, index_abd: -0.0, index_mcp: 120.0, index_pip: 17.95, middle_abd: 0.0, middle_mcp: 120.0, middle_pip: 17.71, ring_abd: -0.0, ring_mcp: 120.0, ring_pip: 18.92, little_abd: -0.0, little_mcp: 115.2, little_pip: 12.02}}
expected_contacts:
  - {vf: 1, links: [thumb_distal], min: 1}
  - {vf: 2, links: [index_distal, middle_distal, ring_distal, little_distal], min: 4, min_digits: 4}
notes: >-
  Feix #12 Precision Disk: pad grasp planned by `dexgrasp plan pad` (seed 0; kinematic,
  python-fcl): pads {'thumb': 1.78, 'index': 7.68, 'middle': 7.02, 'ring': 6.76, 'little':
  15.11} mm from the object's surface (target 1), pad normals {'thumb': 44.4, 'index': 70.7,
  'middle': 68.9, 'ring': 71.4, 'little': 78.8} deg off the direction to it, worst penetration
  4.78 mm, opposition gap 0.653, the other fingers open; pregrasp opened 25 deg, approach
  offset [-40, 0, 0] mm (least sweep clearance 3.7 mm), squeeze 12 deg past the grasp. Tuned
  by `dexgrasp plan tune` (protocol dexgrasp, seed 0, hand
  dexgrasp/hand/data/dexlink_opposed_thumb.yaml, 16 screened rollouts): squeeze file deg,
  offset (0.0, 0.0, 0.0) mm, finger abduction x0, thumb_abd +0 deg; full-protocol result FAIL:
  VF1: 0 of ['thumb_distal'] touch the object (none; digits none), need 1 link(s) on 1
  digit(s); VF2: 0 of ['index_distal', 'middle_distal', 'ring_distal', 'little_distal'] touch
  the object (none; digits none), need 4 link(s) on 4 digit(s); disturbance +x: object
  prim_disc_40 flung away; disturbance -.
