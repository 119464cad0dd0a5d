# yaml-language-server: $schema=../schema/posture.schema.json
# Feix #26 Sphere 4 Finger on the opposed-thumb variant (dexgrasp/hand/data/dexlink_opposed_thumb.yaml):
# ported from grasp_library/feix by `dexgrasp plan thumb`, `plan pad` and `plan tune --spec`;
# judge it with that hand (`library check --spec ...`). Frames and units: grasp_library/README.md.
feix: {id: 26, name: Sphere 4 Finger, category: power, opposition: pad, virtual_fingers: "2-4", thumb: abducted}
object: prim_sphere_70
hand_pose:            # the palm frame in the object frame
  position_mm: [-90.71, -9.39, -101.64]
  rpy_deg: [0.0, 0.0, 0.0]
approach:
  offset_mm: [-40.0, 0.0, 0.0]
  duration_s: 0.5
keyframes:
  - {stage: pregrasp, duration_s: 0.6, actuators_deg: {thumb_abd: 60.0, thumb_cmc: 0.0, thumb_mcp: 0.0, thumb_ip: 0.0, index_abd: -0.0, index_mcp: 93.49, index_pip: 0.0, middle_abd: -0.0, middle_mcp: 80.03, middle_pip: 0.0, ring_abd: 0.0, ring_mcp: 81.32, ring_pip: 0.0, little_abd: 0.0, little_mcp: 120.0, little_pip: 89.02}}
  - {stage: grasp, duration_s: 1.0, actuators_deg: {thumb_abd: 60.0, thumb_cmc: 3.84, thumb_mcp: 4.96, thumb_ip: 23.89, index_abd: -0.0, index_mcp: 118.49, index_pip: 3.39, middle_abd: -0.0, middle_mcp: 105.03, middle_pip: 3.76, ring_abd: 0.0, ring_mcp: 106.32, ring_pip: 3.82, little_abd: 0.0, little_mcp: 120.0, little_pip: 89.02}}
  - {stage: squeeze, duration_s: 0.5, actuators_deg: {thumb_abd: 60.0, thumb_cmc: 15.84, thumb_mcp: 16.96, thumb_ip: 35.89, index_abd: -0.0, index_mcp: 120.0, index_pip: 15.39, middle_abd: -0.0, middle_mcp: 117.03, middle_pip: 15.76, ring_abd: 0.0, ring_mcp: 118.32, ring_pip: 15.82, little_abd: 0.0, little_mcp: 120.0, little_pip: 89.02}}
expected_contacts:
  - {vf: 1, links: [thumb_metacarpal, thumb_proximal, thumb_distal], min: 1}
  - {vf: 2, links: [index_proximal, index_middle, index_distal, middle_proximal, middle_middle, middle_distal, ring_proximal, ring_middle, ring_distal], min: 3, min_digits: 3}
notes: >-
  Feix #26 Sphere 4 Finger: pad grasp planned by `dexgrasp plan pad` (seed 0; kinematic,
  python-fcl): pads {'thumb': 1.0, 'index': 1.01, 'middle': 1.02, 'ring': 1.01} mm from the
  object's surface (target 1), pad normals {'thumb': 22.1, 'index': 31.7, 'middle': 4.9,
  'ring': 32.9} deg off the direction to it, worst penetration 0 mm, opposition gap 0.193, the
  other fingers curled; pregrasp opened 25 deg, approach offset [-40, 0, 0] mm (least sweep
  clearance 1.6 mm), squeeze 12 deg past the grasp. Tuned by `dexgrasp plan tune` (protocol
  dexgrasp, seed 0, hand dexgrasp/hand/data/dexlink_opposed_thumb.yaml, 16 screened rollouts):
  squeeze file deg, offset (4.0, 0.0, 0.0) mm, finger abduction x0, thumb_abd +12 deg;
  full-protocol result FAIL: VF2: 2 of ['index_proximal', 'index_middle', 'index_distal',
  'middle_proximal', 'middle_middle', 'middle_distal', 'ring_proximal', 'ring_middle',
  'ring_distal'] touch the object (middle_distal, ring_distal; digits middle, ring), need 3
  link(s) on 3 digit(s); disturbance +x: object prim_sphere_70 flu.
