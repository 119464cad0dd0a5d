# yaml-language-server: $schema=../schema/posture.schema.json
# Feix #32 Ventral on the opposed-thumb variant (dexgrasp/hand/data/dexlink_opposed_thumb.yaml):
# ported from grasp_library/feix by `dexgrasp plan thumb` and `plan approach --spec`;
# judge it with that hand (`library check --spec ...`). Frames and units: grasp_library/README.md.
feix: {id: 32, name: Ventral, category: intermediate, opposition: side, virtual_fingers: "2", thumb: adducted}
object: prim_stick
hand_pose:            # the palm frame in the object frame
  position_mm: [-6.27, -91.04, -196.55]
  rpy_deg: [24.7, -57.8, -114.5]
approach:
  offset_mm: [-40, 0, 0]
  duration_s: 0.5
keyframes:
  - {stage: pregrasp, duration_s: 0.6, actuators_deg: {index_abd: -0.0, index_mcp: 21.52, index_pip: 34.33, middle_abd: -0.0, middle_mcp: 32.92, middle_pip: 25.44, ring_abd: 0.0, ring_mcp: 110, ring_pip: 85, little_abd: 0.0, little_mcp: 110, little_pip: 85, thumb_abd: -45.28, thumb_cmc: 0.0, thumb_mcp: 0.0, thumb_ip: 30.15}}
  - {stage: grasp, duration_s: 1.0, actuators_deg: {index_mcp: 30.5, index_pip: 48.7, middle_mcp: 110.0, middle_pip: 85.0, thumb_abd: -45.65, thumb_cmc: 0.0, thumb_mcp: 0.0, thumb_ip: 45.81}}
  - {stage: squeeze, duration_s: 0.5, actuators_deg: {index_mcp: 55.5, index_pip: 73.7, middle_mcp: 110.0, middle_pip: 85.0, thumb_abd: 22.14, thumb_cmc: 27.08, thumb_mcp: 9.36, thumb_ip: 77.67}}
expected_contacts:
  - {vf: 1, links: [thumb_metacarpal, thumb_proximal, thumb_distal], min: 1}
  - {vf: 2, links: [index_proximal, index_middle, index_distal], min: 1, min_digits: 1}
notes: >-
  Ventral: a 12 mm stick pressed by the adducted thumb against the radial side of the index,
  running along the finger; the other fingers curled away. Ported from grasp_library/feix by
  `dexgrasp plan thumb` (the thumb's four actuators re-solved for this hand so its pad lands
  where the built-in thumb put it: worst keyframe pad error 6.2 mm, pad normal 68.5 deg, thumb
  penetration 1.61 mm; the fingers, palm pose and object kept). Approach cleared by `dexgrasp
  plan approach` (margin 1.6 mm, palm 0.5 mm; closest -13.6 mm before, +1.6 mm after): opened
  the pregrasp thumb x0.66. `dexgrasp library check --spec` (protocol dexgrasp): FAIL: VF1: 0
  of ['thumb_metacarpal', 'thumb_proximal', 'thumb_distal'] touch the object (none; digits
  none), need 1 link(s) on 1 digit(s); VF2: 0 of ['index_proximal', 'index_middle',
  'index_distal'] touch the object (none; digits none), need 1 link(s) on 1 ...
