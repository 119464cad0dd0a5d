# yaml-language-server: $schema=../schema/posture.schema.json
# Feix #16 Lateral on the opposed-thumb variant (dexgrasp/hand/data/dexlink_opposed_thumb.yaml):
# ported from grasp_library/feix by `dexgrasp plan thumb` and `plan approach --spec`;
# judge it with that hand (`library check --spec ...`). Frames and units: grasp_library/README.md.
feix: {id: 16, name: Lateral, category: intermediate, opposition: side, virtual_fingers: "2", thumb: adducted}
object: prim_card
hand_pose:            # the palm frame in the object frame
  position_mm: [-78.22, 122.51, -11.99]
  rpy_deg: [93.6, 12.8, 6.1]
approach:
  offset_mm: [-40, 0, 0]
  duration_s: 0.5
keyframes:
  - {stage: pregrasp, duration_s: 0.6, actuators_deg: {index_abd: -0.0, index_mcp: 4.26, index_pip: 6.8, middle_abd: -0.0, middle_mcp: 110, middle_pip: 85, ring_abd: 0.0, ring_mcp: 110, ring_pip: 85, little_abd: 0.0, little_mcp: 110, little_pip: 85, thumb_abd: -46.15, thumb_cmc: 0.0, thumb_mcp: 0.0, thumb_ip: 24.4}}
  - {stage: grasp, duration_s: 1.0, actuators_deg: {index_mcp: 30.9, index_pip: 49.2, thumb_abd: -44.98, thumb_cmc: 0.0, thumb_mcp: 0.0, thumb_ip: 49.04}}
  - {stage: squeeze, duration_s: 0.5, actuators_deg: {index_mcp: 70.9, index_pip: 89.02, thumb_abd: -60.0, thumb_cmc: 29.13, thumb_mcp: 85.44, thumb_ip: 49.29}}
expected_contacts:
  - {vf: 1, links: [thumb_metacarpal, thumb_proximal, thumb_distal], min: 1}
  - {vf: 2, links: [index_proximal, index_middle, index_distal], min: 1, min_digits: 1}
notes: >-
  Lateral pinch: a card pinched between the thumb pad and the radial side of the curled index
  finger's middle phalanx (the index is adducted towards the middle finger and curled, as in
  Kapandji location 1); the card sticks out palmar-distally. Ported from grasp_library/feix by
  `dexgrasp plan thumb` (the thumb's four actuators re-solved for this hand so its pad lands
  where the built-in thumb put it: worst keyframe pad error 54.8 mm, pad normal 60.1 deg,
  thumb penetration 0.32 mm; the fingers, palm pose and object kept). Approach cleared by
  `dexgrasp plan approach` (margin 1.6 mm, palm 0.5 mm; closest -4.0 mm before, +1.6 mm
  after): opened the pregrasp thumb x0.59. `dexgrasp library check --spec` (protocol
  dexgrasp): FAIL: VF1: 0 of ['thumb_metacarpal', 'thumb_proximal', 'thumb_distal'] touch the
  object (none; digits none), need 1 link(s) on 1 digit(s); VF2: 0 of ['index_proximal',
  'index_middle', 'index_distal'] touch the object (none; digits none), need 1 link(s) on 1
  ...
