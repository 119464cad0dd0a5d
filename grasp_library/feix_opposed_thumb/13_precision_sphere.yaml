# yaml-language-server: $schema=../schema/posture.schema.json
# Feix #13 Precision Sphere on the opposed-thumb variant (dexgrasp/hand/data/dexlink_opposed_thumb.yaml):
# ported from grasp_library/feix by `dexgrasp plan thumb`, `plan pad` and `plan tune --spec`;
# judge it with that hand (`library check --spec ...`). Frames and units: grasp_library/README.md.
feix: {id: 13, name: Precision Sphere, category: precision, opposition: pad, virtual_fingers: "2-5", thumb: abducted}
object: prim_sphere_40
hand_pose:            # the palm frame in the object frame
  position_mm: [-85.02, -12.34, -130.5]
  rpy_deg: [0.0, 0.0, 0.0]
approach:
  offset_mm: [-40.0, 0.0, 0.0]
  duration_s: 0.5
keyframes:
  - {stage: pregrasp, duration_s: 0.6, actuators_deg: {thumb_abd: 60.0, thumb_cmc: 8.33, thumb_mcp: 0.0, thumb_ip: 0.0, index_abd: -0.0, index_mcp: 60.41, index_pip: 0.0, middle_abd: -0.0, middle_mcp: 51.84, middle_pip: 0.0, ring_abd: -0.0, ring_mcp: 56.91, ring_pip: 0.0, little_abd: -0.0, little_mcp: 74.61, little_pip: 0.0}}
  - {stage: grasp, duration_s: 1.0, actuators_deg: {thumb_abd: 60.0, thumb_cmc: 33.33, thumb_mcp: 0.0, thumb_ip: 0.0, index_abd: -0.0, index_mcp: 85.41, index_pip: 4.36, middle_abd: -0.0, middle_mcp: 76.84, middle_pip: 5.25, ring_abd: -0.0, ring_mcp: 81.91, ring_pip: 5.13, little_abd: -0.0, little_mcp: 99.61, little_pip: 2.35}}
  - {stage: squeeze, duration_s: 0.5, actuators_deg: {thumb_cmc: 53.33, thumb_mcp: 20.0, thumb_ip: 20.0, index_mcp: 105.41, index_pip: 24.36, middle_mcp: 96.84, middle_pip: 25.25, ring_mcp: 101.91, ring_pip: 25.13, little_mcp: 119.61, little_pip: 22.35}}
expected_contacts:
  - {vf: 1, links: [thumb_distal], min: 1}
  - {vf: 2, links: [index_distal, middle_distal, ring_distal, little_distal], min: 4, min_digits: 4}
notes: >-
  Feix #13 Precision Sphere: pad grasp planned by `dexgrasp plan pad` (seed 0; kinematic,
  python-fcl): pads {'thumb': 0.42, 'index': 1.66, 'middle': 1.48, 'ring': 3.62, 'little':
  12.41} mm from the object's surface (target 1), pad normals {'thumb': 10.8, 'index': 42.1,
  'middle': 15.7, 'ring': 61.4, 'little': 103.5} deg off the direction to it, worst
  penetration 7.97 mm, opposition gap 0.002, the other fingers open; pregrasp opened 25 deg,
  approach offset [-40, 0, 0] mm (least sweep clearance 3.1 mm), squeeze 12 deg past the
  grasp. Tuned by `dexgrasp plan tune` (protocol dexgrasp, seed 0, hand
  dexgrasp/hand/data/dexlink_opposed_thumb.yaml, 16 screened rollouts): squeeze 20 deg, offset
  (0.0, 0.0, 0.0) mm, finger abduction x0, thumb_abd +0 deg; full-protocol result FAIL: VF2: 3
  of ['index_distal', 'middle_distal', 'ring_distal', 'little_distal'] touch the object
  (index_distal, middle_distal, ring_distal; digits index, middle, ring), need 4 link(s) on 4
  digit(s).
