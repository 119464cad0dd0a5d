# yaml-language-server: $schema=../schema/posture.schema.json
# Feix #31 Ring on the opposed-thumb variant (dexgrasp/hand/data/dexlink_opposed_thumb.yaml):
# ported from grasp_library/feix by `dexgrasp plan thumb`, `plan pad` and `plan tune --spec`;
# judge it with that hand (`library check --spec ...`). Frames and units: grasp_library/README.md.
feix: {id: 31, name: Ring, category: power, opposition: pad, virtual_fingers: "2", thumb: abducted}
object: prim_ring
hand_pose:            # the palm frame in the object frame
  position_mm: [-89.77, -117.37, 19.89]
  rpy_deg: [-90.0, 0.0, 0.0]
approach:
  offset_mm: [-40.0, 0.0, 0.0]
  duration_s: 0.5
keyframes:
  - {stage: pregrasp, duration_s: 0.6, actuators_deg: {thumb_abd: 50.65, thumb_cmc: 0.0, thumb_mcp: 0.0, thumb_ip: 0.0, index_abd: -25.75, index_mcp: 87.31, index_pip: 0.0, middle_abd: 0.0, middle_mcp: 0.0, middle_pip: 0.0, ring_abd: 0.0, ring_mcp: 0.0, ring_pip: 0.0, little_abd: 0.0, little_mcp: 0.0, little_pip: 0.0}}
  - {stage: grasp, duration_s: 1.0, actuators_deg: {thumb_abd: 50.65, thumb_cmc: 18.44, thumb_mcp: 13.5, thumb_ip: 2.65, index_abd: -59.39, index_mcp: 112.31, index_pip: 1.63, middle_abd: 0.0, middle_mcp: 0.0, middle_pip: 0.0, ring_abd: 0.0, ring_mcp: 0.0, ring_pip: 0.0, little_abd: 0.0, little_mcp: 0.0, little_pip: 0.0}}
  - {stage: squeeze, duration_s: 0.5, actuators_deg: {thumb_cmc: 43.44, thumb_mcp: 38.5, thumb_ip: 27.65, index_mcp: 120.0, index_pip: 26.63, index_abd: -59.39}}
expected_contacts:
  - {vf: 1, links: [thumb_proximal, thumb_distal], min: 1}
  - {vf: 2, links: [index_proximal, index_middle, index_distal], min: 1, min_digits: 1}
notes: >-
  Feix #31 Ring: pad grasp planned by `dexgrasp plan pad` (seed 0; kinematic, python-fcl):
  pads {'thumb': 1.01, 'index': 1.0} mm from the object's surface (target 1), pad normals
  {'thumb': 9.7, 'index': 2.6} deg off the direction to it, worst penetration 0 mm, opposition
  gap 0.176, the other fingers open; pregrasp opened 25 deg, approach offset [-40.0, 0.0, 0.0]
  mm (least sweep clearance 2.7 mm), squeeze 12 deg past the grasp. Tuned by `dexgrasp plan
  tune` (protocol dexgrasp, seed 0, hand dexgrasp/hand/data/dexlink_opposed_thumb.yaml, 16
  screened rollouts): squeeze 25 deg, offset (0.0, 0.0, 0.0) mm, finger abduction x1,
  thumb_abd +0 deg; full-protocol result FAIL: VF1: 0 of ['thumb_proximal', 'thumb_distal']
  touch the object (none; digits none), need 1 link(s) on 1 digit(s); VF2: 0 of
  ['index_proximal', 'index_middle', 'index_distal'] touch the object (none; digits none),
  need 1 link(s) on 1 digit(s); disturbance +x: object prim_ring flung away; disturbance -.
  Pregrasp cleared by `dexgrasp plan pregrasp` (clearance 0.5 mm; the first keyframe put
  index_proximal-middle_proximal into each other, deepest 0.84 mm): index_abd -59.39 -> -25.75
  deg.
