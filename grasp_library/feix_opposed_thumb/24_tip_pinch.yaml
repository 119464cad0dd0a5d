# yaml-language-server: $schema=../schema/posture.schema.json
# Feix #24 Tip Pinch on the opposed-thumb variant (dexgrasp/hand/data/dexlink_opposed_thumb.yaml):
# ported from grasp_library/feix by `dexgrasp plan thumb`, `plan pad` and `plan tune --spec`;
# judge it with that hand (`library check --spec ...`). Frames and units: grasp_library/README.md.
feix: {id: 24, name: Tip Pinch, category: precision, opposition: pad, virtual_fingers: "2", thumb: abducted}
object: prim_bead_6
hand_pose:            # the palm frame in the object frame
  position_mm: [-35.35, -59.74, -132.04]
  rpy_deg: [-17.1, -53.6, -69.1]
approach:
  offset_mm: [-40.0, 0.0, 0.0]
  duration_s: 0.5
keyframes:
  - {stage: pregrasp, duration_s: 0.6, actuators_deg: {thumb_abd: 41.65, thumb_cmc: 4.41, thumb_mcp: 0.0, thumb_ip: 0.0, index_abd: -59.77, index_mcp: 94.8, index_pip: 0.0, middle_abd: 0.0, middle_mcp: 0.0, middle_pip: 0.0, ring_abd: 0.0, ring_mcp: 0.0, ring_pip: 0.0, little_abd: 0.0, little_mcp: 0.0, little_pip: 0.0}}
  - {stage: grasp, duration_s: 1.0, actuators_deg: {thumb_abd: 41.65, thumb_cmc: 29.41, thumb_mcp: 0.07, thumb_ip: 0.03, index_abd: -59.77, index_mcp: 119.8, index_pip: 4.04, middle_abd: 0.0, middle_mcp: 0.0, middle_pip: 0.0, ring_abd: 0.0, ring_mcp: 0.0, ring_pip: 0.0, little_abd: 0.0, little_mcp: 0.0, little_pip: 0.0}}
  - {stage: squeeze, duration_s: 0.5, actuators_deg: {thumb_cmc: 54.41, thumb_mcp: 25.07, thumb_ip: 25.03, index_mcp: 120.0, index_pip: 29.04}}
expected_contacts:
  - {vf: 1, links: [thumb_distal], min: 1}
  - {vf: 2, links: [index_distal], min: 1, min_digits: 1}
notes: >-
  Feix #24 Tip Pinch: pad grasp planned by `dexgrasp plan pad` (seed 0; kinematic, python-
  fcl): pads {'thumb': 1.0, 'index': 1.0} mm from the object's surface (target 1), pad normals
  {'thumb': 4.8, 'index': 1.4} deg off the direction to it, worst penetration 0 mm, opposition
  gap 0.233, the other fingers open; pregrasp opened 25 deg, approach offset [-40, 0, 0] mm
  (least sweep clearance 4.4 mm), squeeze 12 deg past the grasp. Tuned by `dexgrasp plan tune`
  (protocol dexgrasp, seed 0, hand dexgrasp/hand/data/dexlink_opposed_thumb.yaml, 16 screened
  rollouts): squeeze 25 deg, offset (4.0, 0.0, 0.0) mm, finger abduction x1, thumb_abd +12
  deg; full-protocol result FAIL: VF1: 0 of ['thumb_distal'] touch the object (none; digits
  none), need 1 link(s) on 1 digit(s); VF2: 0 of ['index_distal'] touch the object (none;
  digits none), need 1 link(s) on 1 digit(s); disturbance +x: object prim_bead_6 flung away;
  disturbance -x: object prim_bead_6 flung away; disturbance +y: .
