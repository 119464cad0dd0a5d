# yaml-language-server: $schema=../schema/posture.schema.json
# Feix #14 Tripod on the opposed-thumb variant (dexgrasp/hand/data/dexlink_opposed_thumb.yaml):
# ported from grasp_library/feix by `dexgrasp plan thumb`, `plan pad` and `plan tune --spec`;
# judge it with that hand (`library check --spec ...`). Frames and units: grasp_library/README.md.
feix: {id: 14, name: Tripod, category: precision, opposition: pad, virtual_fingers: "2-3", thumb: abducted}
object: prim_sphere_30
hand_pose:            # the palm frame in the object frame
  position_mm: [-94.45, -11.88, -123.36]
  rpy_deg: [0.0, 0.0, 0.0]
approach:
  offset_mm: [-40.0, 0.0, 0.0]
  duration_s: 0.5
keyframes:
  - {stage: pregrasp, duration_s: 0.6, actuators_deg: {thumb_abd: 60.0, thumb_cmc: 6.84, thumb_mcp: 0.0, thumb_ip: 0.0, index_abd: -10.59, index_mcp: 87.56, index_pip: 0.0, middle_abd: 1.89, middle_mcp: 69.98, middle_pip: 0.0, ring_abd: 0.0, ring_mcp: 0.0, ring_pip: 0.0, little_abd: 0.0, little_mcp: 0.0, little_pip: 0.0}}
  - {stage: grasp, duration_s: 1.0, actuators_deg: {thumb_abd: 60.0, thumb_cmc: 31.84, thumb_mcp: 0.01, thumb_ip: 0.0, index_abd: -10.59, index_mcp: 112.56, index_pip: 5.37, middle_abd: 1.89, middle_mcp: 94.98, middle_pip: 0.53, ring_abd: 0.0, ring_mcp: 0.0, ring_pip: 0.0, little_abd: 0.0, little_mcp: 0.0, little_pip: 0.0}}
  - {stage: squeeze, duration_s: 0.5, actuators_deg: {thumb_cmc: 56.84, thumb_mcp: 25.01, thumb_ip: 25.0, index_mcp: 120.0, index_pip: 30.37, middle_mcp: 119.98, middle_pip: 25.53}}
expected_contacts:
  - {vf: 1, links: [thumb_distal], min: 1}
  - {vf: 2, links: [index_distal, middle_distal], min: 2, min_digits: 2}
notes: >-
  Feix #14 Tripod: pad grasp planned by `dexgrasp plan pad` (seed 0; kinematic, python-fcl):
  pads {'thumb': 1.62, 'index': 3.83, 'middle': 8.27} mm from the object's surface (target 1),
  pad normals {'thumb': 28.8, 'index': 66.3, 'middle': 10.9} deg off the direction to it,
  worst penetration 1.16 mm, opposition gap 0.349, the other fingers open; pregrasp opened 25
  deg, approach offset [-40, 0, 0] mm (least sweep clearance 2.3 mm), squeeze 12 deg past the
  grasp. Tuned by `dexgrasp plan tune` (protocol dexgrasp, seed 0, hand
  dexgrasp/hand/data/dexlink_opposed_thumb.yaml, 16 screened rollouts): squeeze 25 deg, offset
  (0.0, 0.0, 4.0) mm, finger abduction x1, thumb_abd +0 deg; full-protocol result FAIL: VF2: 1
  of ['index_distal', 'middle_distal'] touch the object (middle_distal; digits middle), need 2
  link(s) on 2 digit(s); disturbance -x: drift 359.7 mm, rot 112.0 deg; disturbance +y: object
  prim_sphere_30 flung away; disturbance -y: object prim_sphere_30 flung away; disturbance +z:
  drift 176.6 mm.
