# yaml-language-server: $schema=../schema/posture.schema.json
# Feix #7 Prismatic 3 Finger on the opposed-thumb variant (dexgrasp/hand/data/dexlink_opposed_thumb.yaml):
# ported from grasp_library/feix by `dexgrasp plan thumb`, `plan pad` and `plan tune --spec`;
# judge it with that hand (`library check --spec ...`). Frames and units: grasp_library/README.md.
feix: {id: 7, name: Prismatic 3 Finger, category: precision, opposition: pad, virtual_fingers: "2-4", thumb: abducted}
object: prim_cylinder_prismatic
hand_pose:            # the palm frame in the object frame
  position_mm: [-87.09, -121.71, 13.87]
  rpy_deg: [-90.0, 0.0, 0.0]
approach:
  offset_mm: [-40.0, 0.0, 0.0]
  duration_s: 0.5
keyframes:
  - {stage: pregrasp, duration_s: 0.6, actuators_deg: {thumb_abd: 60.0, thumb_cmc: 11.6, thumb_mcp: 0.0, thumb_ip: 0.0, index_abd: 2.05, index_mcp: 89.44, index_pip: 0.0, middle_abd: 6.06, middle_mcp: 95.0, middle_pip: 0.0, ring_abd: -0.53, ring_mcp: 84.88, ring_pip: 0.0, little_abd: 0.0, little_mcp: 0.0, little_pip: 0.0}}
  - {stage: grasp, duration_s: 1.0, actuators_deg: {thumb_abd: 60.0, thumb_cmc: 36.6, thumb_mcp: 0.0, thumb_ip: 0.0, index_abd: 2.05, index_mcp: 114.44, index_pip: 3.25, middle_abd: 10.11, middle_mcp: 120.0, middle_pip: 2.04, ring_abd: -0.53, ring_mcp: 109.88, ring_pip: 0.0, little_abd: 0.0, little_mcp: 0.0, little_pip: 0.0}}
  - {stage: squeeze, duration_s: 0.5, actuators_deg: {thumb_abd: 60.0, thumb_cmc: 48.6, thumb_mcp: 12.0, thumb_ip: 12.0, index_abd: 2.05, index_mcp: 120.0, index_pip: 15.25, middle_abd: 10.11, middle_mcp: 120.0, middle_pip: 14.04, ring_abd: -0.53, ring_mcp: 120.0, ring_pip: 12.0, little_abd: 0.0, little_mcp: 0.0, little_pip: 0.0}}
expected_contacts:
  - {vf: 1, links: [thumb_distal], min: 1}
  - {vf: 2, links: [index_distal, middle_distal, ring_distal], min: 3, min_digits: 3}
notes: >-
  Feix #7 Prismatic 3 Finger: pad grasp planned by `dexgrasp plan pad` (seed 0; kinematic,
  python-fcl): pads {'thumb': 0.71, 'index': 1.0, 'middle': 0.71, 'ring': 1.02} mm from the
  object's surface (target 1), pad normals {'thumb': 28.0, 'index': 7.4, 'middle': 6.9,
  'ring': 21.6} deg off the direction to it, worst penetration 0 mm, opposition gap 0, the
  other fingers open; pregrasp opened 25 deg, approach offset [-40, 0, 0] mm (least sweep
  clearance 2.9 mm), squeeze 12 deg past the grasp. Tuned by `dexgrasp plan tune` (protocol
  dexgrasp, seed 0, hand dexgrasp/hand/data/dexlink_opposed_thumb.yaml, 4 screened rollouts):
  squeeze file deg, offset (0.0, 0.2, 3.0) mm, finger abduction x1, thumb_abd +0 deg;
  full-protocol result PASS. Pregrasp cleared by `dexgrasp plan pregrasp` (clearance 0.5 mm;
  the first keyframe put index_distal-middle_distal, index_middle-middle_middle into each
  other, deepest 1.00 mm): middle_abd 10.11 -> 6.06 deg.
