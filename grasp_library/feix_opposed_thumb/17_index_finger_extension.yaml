# yaml-language-server: $schema=../schema/posture.schema.json
# Feix #17 Index Finger Extension on the opposed-thumb variant (dexgrasp/hand/data/dexlink_opposed_thumb.yaml):
# ported from grasp_library/feix by `dexgrasp plan thumb`;
# judge it with that hand (`library check --spec ...`). Frames and units: grasp_library/README.md.
feix: {id: 17, name: Index Finger Extension, category: power, opposition: palm, virtual_fingers: "3-5", thumb: adducted, vf3: "2"}
object: prim_tool_handle
hand_pose:            # the palm frame in the object frame
  position_mm: [-35.5, 40.4, -35.8]
  rpy_deg: [35.0, 0.0, 0.0]
approach:
  offset_mm: [-40, 0, 0]
  duration_s: 0.5
keyframes:
  - {stage: pregrasp, duration_s: 0.6, actuators_deg: {index_abd: -0.0, middle_mcp: 10, ring_mcp: 10, little_mcp: 10, thumb_abd: -52.91, thumb_cmc: 0.0, thumb_mcp: 0.0, thumb_ip: 35.45}}
  - {stage: grasp, duration_s: 1.0, actuators_deg: {index_mcp: 46, middle_mcp: 106.1, middle_pip: 84.5, ring_mcp: 120, ring_pip: 88.6, little_mcp: 120, little_pip: 89, thumb_abd: -52.91, thumb_cmc: 0.0, thumb_mcp: 0.0, thumb_ip: 35.45}}
  - {stage: squeeze, duration_s: 0.5, actuators_deg: {index_mcp: 50, middle_mcp: 110.1, middle_pip: 88.5, ring_mcp: 120, ring_pip: 89, little_mcp: 120, little_pip: 89, thumb_abd: -44.11, thumb_cmc: 0.0, thumb_mcp: 0.0, thumb_ip: 56.98}}
expected_contacts:
  - {vf: 1, links: [palm, thumb_metacarpal, thumb_proximal, thumb_distal], min: 1}
  - {vf: 2, links: [middle_proximal, middle_middle, middle_distal, ring_proximal, ring_middle, ring_distal, little_proximal, little_middle, little_distal], min: 3, min_digits: 3}
  - {vf: 3, links: [index_proximal, index_middle, index_distal], min: 1, min_digits: 1}
notes: >-
  Index finger extension: a 25 mm handle held diagonally by middle, ring and little against
  the palm, the index extended along the handle (VF3) and the thumb on its side. Weak first
  guess: the kinematic search did not bring the index or the palm onto the handle. Ported from
  grasp_library/feix by `dexgrasp plan thumb` (the thumb's four actuators re-solved for this
  hand so its pad lands where the built-in thumb put it: worst keyframe pad error 13.5 mm, pad
  normal 45.8 deg, thumb penetration 11.85 mm; the fingers, palm pose and object kept).
  `dexgrasp library check --spec` (protocol dexgrasp): FAIL: VF1: 0 of ['palm',
  'thumb_metacarpal', 'thumb_proximal', 'thumb_distal'] touch the object (none; digits none),
  need 1 link(s) on 1 digit(s); VF2: 0 of ['middle_proximal', 'middle_middle',
  'middle_distal', 'ring_proximal', 'ring_middle', 'ring_distal' ...
