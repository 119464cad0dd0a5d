# yaml-language-server: $schema=../schema/posture.schema.json
# Feix #29 Stick on the opposed-thumb variant (dexgrasp/hand/data/dexlink_opposed_thumb.yaml):
# ported from grasp_library/feix by `dexgrasp plan thumb`;
# judge it with that hand (`library check --spec ...`). Frames and units: grasp_library/README.md.
feix: {id: 29, name: Stick, category: intermediate, opposition: side, virtual_fingers: "2", thumb: adducted}
object: prim_stick
hand_pose:            # the palm frame in the object frame
  position_mm: [-7.3, -129.5, -133.1]
  rpy_deg: [94.2, -77.2, 179.5]
approach:
  offset_mm: [-40, 0, 0]
  duration_s: 0.5
keyframes:
  - {stage: pregrasp, duration_s: 0.6, actuators_deg: {index_abd: -0.0, index_mcp: 25.69, index_pip: 40.99, middle_abd: -0.0, middle_mcp: 38.4, middle_pip: 29.67, ring_abd: 0.0, ring_mcp: 110, ring_pip: 85, little_abd: 0.0, little_mcp: 110, little_pip: 85, thumb_abd: 60.0, thumb_cmc: 54.95, thumb_mcp: 0.0, thumb_ip: 70.11}}
  - {stage: grasp, duration_s: 1.0, actuators_deg: {index_mcp: 30.4, index_pip: 48.5, middle_mcp: 110.0, middle_pip: 85.0, thumb_abd: -45.52, thumb_cmc: 0.0, thumb_mcp: 0.0, thumb_ip: 46.17}}
  - {stage: squeeze, duration_s: 0.5, actuators_deg: {index_mcp: 55.4, index_pip: 73.5, middle_mcp: 110.0, middle_pip: 85.0, thumb_abd: 60.0, thumb_cmc: 20.22, thumb_mcp: 23.66, thumb_ip: 80.0}}
expected_contacts:
  - {vf: 1, links: [thumb_metacarpal, thumb_proximal, thumb_distal], min: 1}
  - {vf: 2, links: [index_proximal, index_middle, index_distal], min: 1, min_digits: 1}
notes: >-
  Stick: a 12 mm stick pressed by the thumb pad against the radial side of the curled index
  (as in the lateral pinch), the stick running across the hand. Ported from grasp_library/feix
  by `dexgrasp plan thumb` (the thumb's four actuators re-solved for this hand so its pad
  lands where the built-in thumb put it: worst keyframe pad error 37.2 mm, pad normal 121.3
  deg, thumb penetration 0.51 mm; the fingers, palm pose and object kept). `dexgrasp library
  check --spec` (protocol dexgrasp): FAIL: VF1: 0 of ['thumb_metacarpal', 'thumb_proximal',
  'thumb_distal'] touch the object (none; digits none), need 1 link(s) on 1 digit(s); VF2: 0
  of ['index_proximal', 'index_middle', 'index_distal'] touch the object (none; digits none),
  need 1 link(s) on 1 ...
