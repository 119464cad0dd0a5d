# yaml-language-server: $schema=../schema/posture.schema.json
# Feix #27 Quadpod on the opposed-thumb variant (dexgrasp/hand/data/dexlink_opposed_thumb.yaml):
# ported from grasp_library/feix by `dexgrasp plan thumb`, `plan pad` and `plan tune --spec`;
# judge it with that hand (`library check --spec ...`). Frames and units: grasp_library/README.md.
feix: {id: 27, name: Quadpod, category: precision, opposition: pad, virtual_fingers: "2-4", thumb: abducted}
object: prim_sphere_20
hand_pose:            # the palm frame in the object frame
  position_mm: [-53.41, -7.22, -101.38]
  rpy_deg: [0.0, 0.0, 0.0]
approach:
  offset_mm: [-40.0, 0.0, 0.0]
  duration_s: 0.5
keyframes:
  - {stage: pregrasp, duration_s: 0.6, actuators_deg: {little_mcp: 110, little_pip: 85, thumb_abd: 60.0, thumb_cmc: 0.0, thumb_mcp: 2.96, thumb_ip: 50.3, index_abd: -0.0, index_mcp: 31.39, index_pip: 49.85, middle_abd: -0.0, middle_mcp: 21.07, middle_pip: 43.87, ring_abd: 0.0, ring_mcp: 42.41, ring_pip: 45.87}}
  - {stage: grasp, duration_s: 1.0, actuators_deg: {thumb_abd: 60.0, thumb_cmc: 24.78, thumb_mcp: 27.96, thumb_ip: 75.3, index_abd: -0.0, index_mcp: 56.39, index_pip: 74.85, middle_abd: -0.0, middle_mcp: 46.07, middle_pip: 68.87, ring_abd: 0.0, ring_mcp: 67.41, ring_pip: 70.87}}
  - {stage: squeeze, duration_s: 0.5, actuators_deg: {thumb_cmc: 64.78, thumb_mcp: 67.96, thumb_ip: 80.0, index_mcp: 96.39, index_pip: 89.02, middle_mcp: 86.07, middle_pip: 89.02, ring_mcp: 107.41, ring_pip: 89.02}}
expected_contacts:
  - {vf: 1, links: [thumb_distal], min: 1}
  - {vf: 2, links: [index_distal, middle_distal, ring_distal], min: 3, min_digits: 3}
notes: >-
  Feix #27 Quadpod: pad grasp planned by `dexgrasp plan pad` (seed 0; kinematic, python-fcl):
  pads {'thumb': 1.92, 'index': 8.8, 'middle': 3.72, 'ring': 9.19} mm from the object's
  surface (target 1), pad normals {'thumb': 55.2, 'index': 79.1, 'middle': 32.5, 'ring': 75.6}
  deg off the direction to it, worst penetration 4.3 mm, opposition gap 0.257; pregrasp opened
  25 deg, approach offset [-40, 0, 0] mm (least sweep clearance 4.3 mm), squeeze 12 deg past
  the grasp. Tuned by `dexgrasp plan tune` (protocol dexgrasp, seed 0, hand
  dexgrasp/hand/data/dexlink_opposed_thumb.yaml, 16 screened rollouts): squeeze 40 deg, offset
  (-4.0, 0.0, 0.0) mm, finger abduction x0, thumb_abd +12 deg; full-protocol result FAIL: VF1:
  0 of ['thumb_distal'] touch the object (none; digits none), need 1 link(s) on 1 digit(s);
  VF2: 0 of ['index_distal', 'middle_distal', 'ring_distal'] touch the object (none; digits
  none), need 3 link(s) on 3 digit(s); disturbance +x: object prim_sphere_20 flung away;
  disturbance -x: object prim_.
