# yaml-language-server: $schema=../schema/posture.schema.json
# Feix #6 Prismatic 4 Finger on the opposed-thumb variant (dexgrasp/hand/data/dexlink_opposed_thumb.yaml):
# ported from grasp_library/feix by `dexgrasp plan thumb`, `plan pad` and `plan tune --spec`;
# judge it with that hand (`library check --spec ...`). Frames and units: grasp_library/README.md.
feix: {id: 6, name: Prismatic 4 Finger, category: precision, opposition: pad, virtual_fingers: "2-5", thumb: abducted}
object: prim_cylinder_prismatic
hand_pose:            # the palm frame in the object frame
  position_mm: [-88.29, -122.01, 13.67]
  rpy_deg: [-90.0, 0.0, 0.0]
approach:
  offset_mm: [-40.0, 0.0, 0.0]
  duration_s: 0.5
keyframes:
  - {stage: pregrasp, duration_s: 0.6, actuators_deg: {thumb_abd: 60.0, thumb_cmc: 11.6, thumb_mcp: 0.0, thumb_ip: 0.0, index_abd: 2.05, index_mcp: 89.44, index_pip: 0.0, middle_abd: 6.06, middle_mcp: 95.0, middle_pip: 0.0, ring_abd: -0.53, ring_mcp: 84.88, ring_pip: 0.0, little_abd: -3.95, little_mcp: 76.4, little_pip: 0.0}}
  - {stage: grasp, duration_s: 1.0, actuators_deg: {thumb_abd: 60.0, thumb_cmc: 31.46, thumb_mcp: 8.04, thumb_ip: 0.0, index_abd: 2.05, index_mcp: 96.47, index_pip: 11.32, middle_abd: 10.11, middle_mcp: 101.57, middle_pip: 8.74, ring_abd: -0.53, ring_mcp: 69.27, ring_pip: 26.17, little_abd: -7.47, little_mcp: 85.66, little_pip: 7.74}}
  - {stage: squeeze, duration_s: 0.5, actuators_deg: {thumb_abd: 60.0, thumb_cmc: 36.46, thumb_mcp: 13.04, thumb_ip: 5.0, index_abd: 2.05, index_mcp: 101.47, index_pip: 16.32, middle_abd: 10.11, middle_mcp: 106.57, middle_pip: 13.74, ring_abd: -0.53, ring_mcp: 74.27, ring_pip: 31.17, little_abd: -7.47, little_mcp: 90.66, little_pip: 12.74}}
expected_contacts:
  - {vf: 1, links: [thumb_distal], min: 1}
  - {vf: 2, links: [index_distal, middle_distal, ring_distal, little_distal], min: 4, min_digits: 4}
notes: >-
  Feix #6 Prismatic 4 Finger: pad grasp planned by `dexgrasp plan pad` (seed 0; kinematic,
  python-fcl): pads {'thumb': 0.71, 'index': 1.0, 'middle': 0.71, 'ring': 1.02, 'little':
  1.34} mm from the object's surface (target 1), pad normals {'thumb': 28.0, 'index': 7.4,
  'middle': 6.9, 'ring': 21.6, 'little': 49.8} deg off the direction to it, worst penetration
  0 mm, opposition gap 0, the other fingers open; pregrasp opened 25 deg, approach offset
  [-40, 0, 0] mm (least sweep clearance 2.4 mm), squeeze 12 deg past the grasp. Tuned by
  `dexgrasp plan tune` (protocol dexgrasp, seed 0, hand
  dexgrasp/hand/data/dexlink_opposed_thumb.yaml, 6 screened rollouts): squeeze file deg,
  offset (-1.2, 0.4, 2.7) mm, finger abduction x1, thumb_abd +0 deg, squeeze 5 deg past where
  thumb_cmc, thumb_mcp, thumb_ip, index_mcp, index_pip, middle_mcp, middle_pip, ring_mcp,
  ring_pip, little_mcp, little_pip stalled; full-protocol result FAIL: VF2: 3 of
  ['index_distal', 'middle_distal', 'ring_distal', 'little_distal'] touch the object
  (index_distal, middle_distal, little_distal; digits index, little, middle), need 4 link(s)
  on 4 digit(s).
