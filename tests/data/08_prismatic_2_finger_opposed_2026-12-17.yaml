# yaml-language-server: $schema=../schema/posture.schema.json
# Test data (tests/test_thumb.py): grasp_library/feix_opposed_thumb/08_prismatic_2_finger.yaml as
# committed at 3fb0590, before the opposition refinement of `plan pad` re-planned it.
# Feix #8 Prismatic 2 Finger on the opposed-thumb variant (dexgrasp/hand/data/dexlink_opposed_thumb.yaml):
# ported from grasp_library/feix by `dexgrasp plan thumb`, `plan pad` and `plan tune --spec`;
# judge it with that hand (`library check --spec ...`). Frames and units: grasp_library/README.md.
feix: {id: 8, name: Prismatic 2 Finger, category: precision, opposition: pad, virtual_fingers: "2-3", thumb: abducted}
object: prim_cylinder_prismatic
hand_pose:            # the palm frame in the object frame
  position_mm: [-86.08, -122.32, 14.03]
  rpy_deg: [-90.0, 0.0, 0.0]
approach:
  offset_mm: [-40.0, 0.0, 0.0]
  duration_s: 0.5
keyframes:
  - {stage: pregrasp, duration_s: 0.6, actuators_deg: {thumb_abd: 47.99, thumb_cmc: 10.37, thumb_mcp: 0.0, thumb_ip: 0.0, index_abd: -0.0, index_mcp: 95.0, index_pip: 0.0, middle_abd: 0.0, middle_mcp: 94.2, middle_pip: 0.0, ring_abd: 0.0, ring_mcp: 0.0, ring_pip: 0.0, little_abd: 0.0, little_mcp: 0.0, little_pip: 0.0}}
  - {stage: grasp, duration_s: 1.0, actuators_deg: {thumb_abd: 47.99, thumb_cmc: 35.37, thumb_mcp: 0.44, thumb_ip: 1.05, index_abd: -0.0, index_mcp: 120.0, index_pip: 2.75, middle_abd: 0.0, middle_mcp: 119.2, middle_pip: 3.3, ring_abd: 0.0, ring_mcp: 0.0, ring_pip: 0.0, little_abd: 0.0, little_mcp: 0.0, little_pip: 0.0}}
  - {stage: squeeze, duration_s: 0.5, actuators_deg: {thumb_cmc: 60.37, thumb_mcp: 25.44, thumb_ip: 26.05, index_mcp: 120.0, index_pip: 27.75, middle_mcp: 120.0, middle_pip: 28.3}}
expected_contacts:
  - {vf: 1, links: [thumb_distal], min: 1}
  - {vf: 2, links: [index_distal, middle_distal], min: 2, min_digits: 2}
notes: >-
  Feix #8 Prismatic 2 Finger: pad grasp planned by `dexgrasp plan pad` (seed 0; kinematic,
  python-fcl): pads {'thumb': 0.99, 'index': 1.0, 'middle': 1.0} mm from the object's surface
  (target 1), pad normals {'thumb': 22.8, 'index': 1.4, 'middle': 2.3} deg off the direction
  to it, worst penetration 0 mm, opposition gap 0.215, the other fingers open; pregrasp opened
  25 deg, approach offset [-40, 0, 0] mm (least sweep clearance 3.5 mm), squeeze 12 deg past
  the grasp. Tuned by `dexgrasp plan tune` (protocol dexgrasp, seed 0, hand
  dexgrasp/hand/data/dexlink_opposed_thumb.yaml, 16 screened rollouts): squeeze 25 deg, offset
  (0.0, 0.0, 0.0) mm, finger abduction x0, thumb_abd -12 deg; full-protocol result FAIL:
  disturbance +x: object prim_cylinder_prismatic flung away; disturbance -x: drift 69.4 mm,
  rot 70.3 deg; disturbance +y: object prim_cylinder_prismatic flung away; disturbance -y:
  drift 83.0 mm, rot 158.4 deg; disturbance +z: object prim_cylinder_prismatic flung away;
  disturbance -z: object prim_cyli.
